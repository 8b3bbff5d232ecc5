# The `manikin` command-line tool. It uses the public C API only, and links the shared library
# as a CAD host would; the one exception is the library's atomic file writer
# (src/io/atomic_file.cpp), compiled into the tool for its reports (report_file.cpp), the only
# two sources that see src/. Options are parsed by CLI11 and JSON is written with
# nlohmann/json (both header-only Debian packages).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(manikin_cli
  main.cpp
  body_batch.cpp
  body_output.cpp
  pose_options.cpp
  adjust_command.cpp
  build_command.cpp
  cli_common.cpp
  convert_command.cpp
  eval_command.cpp
  family_command.cpp
  fit_scan_command.cpp
  generate_batch.cpp
  generate_command.cpp
  generate_support.cpp
  info_command.cpp
  measure_command.cpp
  model_info_command.cpp
  population_command.cpp
  pose_command.cpp
  render_command.cpp
  report_file.cpp
  ${PROJECT_SOURCE_DIR}/src/io/atomic_file.cpp
  sample_command.cpp
  spectrum_command.cpp
  template_command.cpp
  tetra_command.cpp
)
set_target_properties(manikin_cli PROPERTIES OUTPUT_NAME manikin)
set_source_files_properties(report_file.cpp ${PROJECT_SOURCE_DIR}/src/io/atomic_file.cpp
                            PROPERTIES INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(manikin_cli PRIVATE manikin manikin_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(manikin_cli PRIVATE MANIKIN_DEFAULT_SHARED_DIR="${MANIKIN_SHARED_DIR}"
                           MANIKIN_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/default.mnk")
target_include_directories(manikin_cli PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)
set_target_properties(manikin_cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
