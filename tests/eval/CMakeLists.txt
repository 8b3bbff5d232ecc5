manikin_add_gtest(eval_tests metrics_test.cpp scenarios_test.cpp ols_test.cpp ci_run_test.cpp eval_capi_test.cpp)
