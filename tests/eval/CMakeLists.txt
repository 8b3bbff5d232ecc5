manikin_add_gtest(eval_tests metrics_test.cpp scenarios_test.cpp ols_test.cpp ci_run_test.cpp eval_capi_test.cpp)

# The synthesis in the CI-sized evaluation, on the small shape model of tests/capi (a plain
# test, not discovered, so that it can require that fixture).
add_executable(synth_eval_test synth_eval_test.cpp)
target_link_libraries(synth_eval_test PRIVATE manikin_test_support GTest::gtest GTest::gtest_main manikin_warnings)
add_test(NAME eval.synthesis_ci COMMAND synth_eval_test)
set_tests_properties(eval.synthesis_ci PROPERTIES FIXTURES_REQUIRED shape_model_file
  ENVIRONMENT "MANIKIN_SHARED_DIR=${MANIKIN_SHARED_DIR};MANIKIN_TEST_SHAPE_MODEL=${MANIKIN_TEST_SHAPE_MODEL}")
