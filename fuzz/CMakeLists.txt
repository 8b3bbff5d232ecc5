# libFuzzer targets, one per reader: obj_fuzzer, ply_fuzzer, stl_fuzzer, off_fuzzer, target_fuzzer,
# model_fuzzer, csv_fuzzer (people files: the CSV reader behind mnk_table_read), ansur_fuzzer,
# population_fuzzer, landmarks_fuzzer (the scan landmark CSV). Needs clang; fuzz/run-fuzzers.sh
# configures, builds and runs them.
#
# They live in the clang debug-asan build (MANIKIN_SANITIZE, the preset turns MANIKIN_BUILD_FUZZERS
# on), which compiles the library once with ASan + UBSan for the test suite and for the fuzzers
# alike: every fuzzer links that build's static library. The readers (and the C API the synthesis
# fuzzer enters through) also get libFuzzer's coverage instrumentation, so that it is guided by
# their branches; the numeric core stays without it and runs the sanitized test suite at full
# -O1 speed. Assertions are on (Debug, and _GLIBCXX_ASSERTIONS from the preset), so Eigen's and
# libstdc++'s bounds checks count as findings.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MANIKIN_BUILD_FUZZERS needs clang (libFuzzer): use the debug-asan preset")
endif()
if(NOT MANIKIN_SANITIZE)
  message(FATAL_ERROR "MANIKIN_BUILD_FUZZERS needs MANIKIN_SANITIZE=ON: use the debug-asan preset")
endif()

get_target_property(manikin_sources manikin_obj SOURCES)
list(FILTER manikin_sources INCLUDE REGEX
     "/src/(io|mesh|model|capi)/[^/]*\\.cpp$|/src/population/(population_file|float_codec)\\.cpp$|/src/scan/landmark_csv\\.cpp$")
set_source_files_properties(${manikin_sources} TARGET_DIRECTORY manikin_obj
                            PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)

function(manikin_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE manikin_static)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE ${ARGN})
endfunction()

manikin_add_fuzzer(obj_fuzzer mesh_fuzzer.cpp MANIKIN_FUZZ_FORMAT=Obj)
manikin_add_fuzzer(ply_fuzzer mesh_fuzzer.cpp MANIKIN_FUZZ_FORMAT=Ply)
manikin_add_fuzzer(stl_fuzzer mesh_fuzzer.cpp MANIKIN_FUZZ_FORMAT=Stl)
manikin_add_fuzzer(off_fuzzer mesh_fuzzer.cpp MANIKIN_FUZZ_FORMAT=Off)
manikin_add_fuzzer(target_fuzzer target_fuzzer.cpp)
manikin_add_fuzzer(landmarks_fuzzer landmark_csv_fuzzer.cpp)
manikin_add_fuzzer(model_fuzzer model_file_fuzz.cpp)
manikin_add_fuzzer(csv_fuzzer csv_fuzzer.cpp)
manikin_add_fuzzer(ansur_fuzzer ansur_fuzzer.cpp)
target_sources(model_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/tests/model/model_reseal.cpp)
target_include_directories(model_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/tests)
manikin_add_fuzzer(population_fuzzer population_fuzzer.cpp)
# The seed corpus of population_fuzzer, written by the real writer (fuzz/run-fuzzers.sh runs it).
add_executable(population_seeds population_seeds.cpp)
target_link_libraries(population_seeds PRIVATE manikin_static)
target_include_directories(population_seeds PRIVATE ${PROJECT_SOURCE_DIR}/src)

manikin_add_fuzzer(synth_request_fuzzer synth_request_fuzzer.cpp
                   MANIKIN_FUZZ_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/default.mnk")
