target_sources(manikin_obj PRIVATE rbf_kernel.cpp)
