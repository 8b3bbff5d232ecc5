target_sources(manikin_obj PRIVATE error_capi.cpp mesh_capi.cpp measure_capi.cpp render_capi.cpp)
