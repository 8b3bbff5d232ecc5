manikin_add_gtest(pose_tests posture_test.cpp pose_test.cpp pose_derivative_test.cpp)
