manikin_add_gtest(measure_tests template_values_test.cpp primitives_test.cpp robustness_test.cpp symmetry_test.cpp
                  measure_capi_test.cpp)
