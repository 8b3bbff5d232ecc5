manikin_add_gtest(render_tests render_test.cpp)
