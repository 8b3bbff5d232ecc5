# libFuzzer targets, one per reader: obj_fuzzer, ply_fuzzer, stl_fuzzer, off_fuzzer, target_fuzzer,
# model_fuzzer, csv_fuzzer (people files: the CSV reader behind mnk_table_read), ansur_fuzzer,
# population_fuzzer, landmarks_fuzzer (the scan landmark CSV). Needs clang; fuzz/run-fuzzers.sh
# configures, builds and runs them.
#
# synth_request_fuzzer (the synthesis request through the C API) needs the whole library, which
# the clang debug-asan build (MANIKIN_SANITIZE) already has with ASan and UBSan: it is defined
# there, linked against that build's static library, instead of compiling everything a second
# time here. The library then has no coverage instrumentation: libFuzzer is guided by the
# request decoder's branches only, and the sanitizers and invariants find the faults.
if(MANIKIN_SANITIZE AND NOT MANIKIN_BUILD_FUZZERS)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_executable(synth_request_fuzzer synth_request_fuzzer.cpp)
    target_link_libraries(synth_request_fuzzer PRIVATE manikin_static)
    target_compile_options(synth_request_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(synth_request_fuzzer PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(synth_request_fuzzer PRIVATE
                               MANIKIN_FUZZ_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/default.mnk")
  endif()
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MANIKIN_BUILD_FUZZERS needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()

# The readers and the mesh core, compiled again with coverage instrumentation and sanitizers.
# Assertions stay on (-UNDEBUG) so that Eigen's and libstdc++'s bounds checks count as findings.
get_target_property(manikin_sources manikin_obj SOURCES)
list(FILTER manikin_sources INCLUDE REGEX "/src/(io|mesh|model)/[^/]*\\.cpp$|/src/population/(population_file|float_codec)\\.cpp$|/src/scan/landmark_csv\\.cpp$")
set(fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g
               -UNDEBUG -D_GLIBCXX_ASSERTIONS)
add_library(manikin_fuzz_core STATIC ${manikin_sources})
target_include_directories(manikin_fuzz_core PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/include
                                                    ${PROJECT_BINARY_DIR}/include)
target_link_libraries(manikin_fuzz_core PUBLIC Eigen3::Eigen PkgConfig::XXHASH ZLIB::ZLIB)
target_compile_options(manikin_fuzz_core PUBLIC ${fuzz_flags} PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(manikin_fuzz_core PUBLIC -fsanitize=address,undefined)

function(manikin_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE manikin_fuzz_core)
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
target_link_libraries(population_seeds PRIVATE manikin_fuzz_core)

