target_sources(manikin_obj PRIVATE error_capi.cpp mesh_capi.cpp iic_capi.cpp)
