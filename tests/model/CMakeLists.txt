# The small model as a file, for tests/capi/model_test.c (fixture "model_file").
add_executable(model_fixture model_fixture.cpp model_test_util.cpp model_reseal.cpp)
target_link_libraries(model_fixture PRIVATE manikin_test_support GTest::gtest manikin_warnings)
set(MANIKIN_TEST_MODEL ${PROJECT_BINARY_DIR}/tests/small-test-model.mnk CACHE INTERNAL "")
add_test(NAME model.fixture COMMAND model_fixture ${MANIKIN_TEST_MODEL})
set_tests_properties(model.fixture PROPERTIES FIXTURES_SETUP model_file)
# The model open under a low RLIMIT_AS, alone: it cannot run under a sanitizer (it skips itself
# there), so CI runs it in the Release tree (MANIKIN_RELEASE_STAGE_TESTS).
manikin_add_gtest(model_low_memory_tests low_memory_test.cpp)
target_compile_definitions(model_low_memory_tests PRIVATE MANIKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The model build and the synthesis on a small model built from the population of tests/capi's
# fixture "shape_model_file" (40 train subjects per gender, as small_model_fixture.cpp would fit
# them): each test is its own process, so each would fit that population again otherwise.
# In the Release stage too, and not in the ASan tree: CI's ASan stage leaves all four of its
# heavy tests out (asan_skip in scripts/test-sanitizers.sh).
if(NOT MANIKIN_SANITIZE)
  add_executable(shape_model_tests shape_model_test.cpp small_model_fixture.cpp)
  target_link_libraries(shape_model_tests PRIVATE manikin_test_support GTest::gtest GTest::gtest_main manikin_warnings)
  gtest_discover_tests(shape_model_tests DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "MANIKIN_SHARED_DIR=${MANIKIN_SHARED_DIR}" FIXTURES_REQUIRED shape_model_file
               ENVIRONMENT_MODIFICATION "MANIKIN_TEST_POPULATION=set:${MANIKIN_TEST_SHAPE_POPULATION}")
endif()

if(MANIKIN_RELEASE_STAGE_TESTS)
  return()
endif()

manikin_add_gtest(model_tests xxhash64_test.cpp float_codec_test.cpp model_test_util.cpp model_reseal.cpp model_file_test.cpp
                  model_corruption_test.cpp model_capi_test.cpp sample_basis_test.cpp lazy_float_matrix_test.cpp
                  shape_model_in_place_test.cpp)
target_compile_definitions(model_tests PRIVATE MANIKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The CLI's model-info on the same file.
add_test(NAME cli_model_info COMMAND manikin_cli model-info ${MANIKIN_TEST_MODEL})
set_tests_properties(cli_model_info PROPERTIES FIXTURES_REQUIRED model_file
  PASS_REGULAR_EXPRESSION "format +1\\.0.*checksums +ok.*template\\.vertices +f64 +\\[42, 3\\] +1008 bytes.*build\\.k = 500")

# The committed default model matches the current code and ../shared (format, revision,
# options, data fingerprint).
manikin_add_gtest(default_model_tests default_model_test.cpp)
target_compile_definitions(default_model_tests PRIVATE MANIKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `manikin info` on model files says what they are (the small model: sections only; the committed
# default model: a shape model with its 28 size items), verified.
add_test(NAME cli_info_model COMMAND manikin_cli info ${MANIKIN_TEST_MODEL})
set_tests_properties(cli_info_model PROPERTIES FIXTURES_REQUIRED model_file
  PASS_REGULAR_EXPRESSION "format +1\\.0\nchecksums +ok\nholds +no shape model.*template\\.vertices +f64")
add_test(NAME cli_info_default_model COMMAND manikin_cli info ${PROJECT_SOURCE_DIR}/models/default.mnk)
set_tests_properties(cli_info_default_model PROPERTIES
  PASS_REGULAR_EXPRESSION "checksums +ok\nholds +a shape model: 28 size items.*provenance\n.*build\\.revision = ")
