manikin_add_gtest(scan_tests scan_cloud_test.cpp landmark_csv_test.cpp alignment_test.cpp proxy_binding_test.cpp
                  scan_fitter_test.cpp)
target_compile_definitions(scan_tests PRIVATE MANIKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
