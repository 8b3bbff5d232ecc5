manikin_add_gtest(iic_tests makehuman_bodies_test.cpp round_trip_test.cpp encode_test.cpp blend_test.cpp decode_test.cpp isometric_test.cpp deform_test.cpp iic_capi_test.cpp)
