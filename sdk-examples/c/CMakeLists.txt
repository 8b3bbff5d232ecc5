# The SDK example is built against the shared library and run by the tests.
add_executable(mesh_report_example mesh_report.c)
set_target_properties(mesh_report_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(mesh_report_example PRIVATE manikin manikin_warnings)
add_test(NAME sdk_example.c_mesh_report
  COMMAND mesh_report_example ${MANIKIN_SHARED_DIR}/data/makehuman-hm08/base.obj body
          ${CMAKE_CURRENT_BINARY_DIR}/body.ply)
set_tests_properties(sdk_example.c_mesh_report PROPERTIES PASS_REGULAR_EXPRESSION "watertight: yes")

# A body from measurements; the C#, Java and Rust examples are the same program. Run by
# bindings/CMakeLists.txt (sdk_example.c_make_body) beside theirs.
add_executable(make_body_example make_body.c)
set_target_properties(make_body_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(make_body_example PRIVATE manikin manikin_warnings m)
