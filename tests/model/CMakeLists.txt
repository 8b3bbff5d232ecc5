manikin_add_gtest(model_tests xxhash64_test.cpp float_codec_test.cpp model_test_util.cpp model_file_test.cpp
                  model_corruption_test.cpp model_capi_test.cpp)
