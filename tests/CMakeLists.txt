# Tests mirror src/: tests/<capability>/ holds the tests of src/<capability>/.
include(GoogleTest)

add_library(manikin_test_support STATIC support/test_meshes.cpp support/makehuman_bodies.cpp)
target_link_libraries(manikin_test_support PUBLIC manikin_static)
target_include_directories(manikin_test_support PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(manikin_test_support PUBLIC MANIKIN_DEFAULT_SHARED_DIR="${MANIKIN_SHARED_DIR}")

# manikin_add_gtest(NAME src1.cpp ...): a GoogleTest program against the static library, with
# the core's internal headers visible. Tests find ../shared through MANIKIN_SHARED_DIR.
function(manikin_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE manikin_test_support GTest::gtest GTest::gtest_main manikin_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "MANIKIN_SHARED_DIR=${MANIKIN_SHARED_DIR}")
endfunction()

# The small shape model (and its population) that tests/capi's fixture "shape_model_file"
# builds; the synthesis tests of capi, cli and eval read them.
set(MANIKIN_TEST_SHAPE_MODEL ${PROJECT_BINARY_DIR}/tests/small-shape-model.mnk)
# CI's ASan stage (scripts/test-sanitizers.sh) gives the Release tree's population here: fitting
# its 80 bodies took 882 s under ASan against 20 s in Release. The fixture then only builds the
# model from it (mnk_model_build, under the sanitizers); the population build itself has its own
# tests under ASan (PopulationBuilder.*, PopulationCrashSafety.*). The file is only read.
set(MANIKIN_TEST_SHAPE_POPULATION_FROM "" CACHE FILEPATH
    "An existing population file for the small shape model's fixture to read instead of fitting one")
if(MANIKIN_TEST_SHAPE_POPULATION_FROM)
  if(NOT EXISTS "${MANIKIN_TEST_SHAPE_POPULATION_FROM}")
    message(FATAL_ERROR "MANIKIN_TEST_SHAPE_POPULATION_FROM: no file ${MANIKIN_TEST_SHAPE_POPULATION_FROM}")
  endif()
  set(MANIKIN_TEST_SHAPE_POPULATION ${MANIKIN_TEST_SHAPE_POPULATION_FROM})
else()
  set(MANIKIN_TEST_SHAPE_POPULATION ${PROJECT_BINARY_DIR}/tests/small-shape-population.mnkp)
endif()
set(MANIKIN_TEST_SHAPE_POPULATION ${MANIKIN_TEST_SHAPE_POPULATION} PARENT_SCOPE)  # bindings/csharp's progress test
set(MANIKIN_TEST_SHAPE_MODEL ${MANIKIN_TEST_SHAPE_MODEL} PARENT_SCOPE)  # bench/'s synth.resident_memory_stays_flat

# MANIKIN_RELEASE_STAGE_TESTS: CI runs everything else in the ASan tree (docs/testing.md); here
# what needs the Release library or the CHOLMOD backend (the ASan tree is Eigen-only):
# the sparse solvers, the model build and the synthesis end to end (tests/capi's fixtures and
# synthesis test, a few CLI cases), the low-memory model open (it cannot run under a
# sanitizer), install and the ABI guard; the bindings, SDK examples and the memory benchmark
# come from the top-level CMakeLists.txt.
# The programs of the heavy tests the ASan stage leaves out (asan_skip in
# scripts/test-sanitizers.sh, each with its reason) are built here too, and run here:
# tests/population, tests/eval, tests/adjust, tests/scan, tests/spectrum and tests/model's
# shape_model_tests.
if(MANIKIN_RELEASE_STAGE_TESTS)
  add_subdirectory(linalg)
  add_subdirectory(spectrum)
  add_subdirectory(scan)
  add_subdirectory(model)
  add_subdirectory(population)
  add_subdirectory(eval)
  add_subdirectory(adjust)
  add_subdirectory(capi)
  add_subdirectory(cli)
  add_subdirectory(install)
  add_subdirectory(abi)
  return()
endif()

# The ThreadSanitizer tree (the tsan preset) runs only the tests that start threads
# (scripts/test-sanitizers.sh tsan): their source files are compiled into one program here, so
# that the other 100-odd test files are not compiled under TSan for nothing (ten whole test
# programs took 757 s of CPU to compile there; docs/testing.md). Each file keeps its home in
# its capability's folder and its place in that folder's program in the other trees.
if(MANIKIN_SANITIZE_THREAD)
  manikin_add_gtest(threaded_tests model/model_file_test.cpp model/model_test_util.cpp model/model_reseal.cpp
                    model/lazy_float_matrix_test.cpp linalg/symmetric_eigs_test.cpp iic/decode_test.cpp measure/robustness_test.cpp
                    population/population_builder_test.cpp synth/gaussian_completion_test.cpp
                    core/retryable_once_test.cpp)
  target_compile_definitions(threaded_tests PRIVATE MANIKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(threaded_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/iic)
  add_subdirectory(model)  # model_fixture: the small model file the C API tests read
  add_subdirectory(capi)   # the C API's threaded tests and the shape model's fixture
  return()
endif()

add_subdirectory(core)
add_subdirectory(mesh)
add_subdirectory(io)
add_subdirectory(linalg)
add_subdirectory(spectrum)
add_subdirectory(body)
add_subdirectory(skeleton)
add_subdirectory(pose)
add_subdirectory(measure)
add_subdirectory(render)
add_subdirectory(model)
add_subdirectory(makehuman)
add_subdirectory(fit)
add_subdirectory(population)
add_subdirectory(eval)
add_subdirectory(synth)
add_subdirectory(tetra)
add_subdirectory(gltf)
add_subdirectory(families)
add_subdirectory(adjust)
add_subdirectory(scan)
add_subdirectory(capi)
add_subdirectory(header)
add_subdirectory(cli)
if(NOT MANIKIN_SANITIZE AND NOT MANIKIN_SANITIZE_THREAD)  # the consumer would need the sanitizer runtime too
  add_subdirectory(install)
endif()
add_subdirectory(abi)
add_subdirectory(manifold)
add_subdirectory(reparam)
add_subdirectory(iic)
