target_sources(manikin_obj PRIVATE error_capi.cpp mesh_capi.cpp population_capi.cpp eval_capi.cpp)
