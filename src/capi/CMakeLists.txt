target_sources(manikin_obj PRIVATE error_capi.cpp mesh_capi.cpp spectrum_capi.cpp)
