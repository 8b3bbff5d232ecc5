manikin_add_gtest(io_tests obj_format_test.cpp)
