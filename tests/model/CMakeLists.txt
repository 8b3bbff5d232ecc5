manikin_add_gtest(model_tests xxhash64_test.cpp float_codec_test.cpp model_test_util.cpp model_reseal.cpp model_file_test.cpp
                  model_corruption_test.cpp model_capi_test.cpp sample_basis_test.cpp
                  low_memory_test.cpp)
target_compile_definitions(model_tests PRIVATE MANIKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The small model as a file, for tests/capi/model_test.c (fixture "model_file").
add_executable(model_fixture model_fixture.cpp model_test_util.cpp model_reseal.cpp)
target_link_libraries(model_fixture PRIVATE manikin_test_support GTest::gtest manikin_warnings)
set(MANIKIN_TEST_MODEL ${PROJECT_BINARY_DIR}/tests/small-test-model.mnk CACHE INTERNAL "")
add_test(NAME model.fixture COMMAND model_fixture ${MANIKIN_TEST_MODEL})
set_tests_properties(model.fixture PROPERTIES FIXTURES_SETUP model_file)

# The CLI's model-info on the same file.
add_test(NAME cli_model_info COMMAND manikin_cli model-info ${MANIKIN_TEST_MODEL})
set_tests_properties(cli_model_info PROPERTIES FIXTURES_REQUIRED model_file
  PASS_REGULAR_EXPRESSION "format +1\\.0.*checksums +ok.*template\\.vertices +f64 +\\[42, 3\\] +1008 bytes.*build\\.k = 500")

# The model build and the synthesis on a small model fitted from ../shared (about a minute).
manikin_add_gtest(shape_model_tests shape_model_test.cpp small_model_fixture.cpp)

# The committed default model matches the current code and ../shared (format, revision,
# options, data fingerprint).
manikin_add_gtest(default_model_tests default_model_test.cpp)
target_compile_definitions(default_model_tests PRIVATE MANIKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
