target_sources(manikin_obj PRIVATE error_capi.cpp mesh_capi.cpp manifold_capi.cpp reparam_capi.cpp)
