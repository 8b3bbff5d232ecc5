target_sources(manikin_obj PRIVATE kernel_sweep.cpp local_rbf.cpp piecewise_rbf.cpp rbf_kernel.cpp)
