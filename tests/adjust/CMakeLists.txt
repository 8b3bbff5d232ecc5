manikin_add_gtest(adjust_tests template_adjust_test.cpp primitives_adjust_test.cpp hostile_input_test.cpp
                  self_intersection_test.cpp adjust_capi_test.cpp adjust_fixture.cpp)
