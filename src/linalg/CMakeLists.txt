target_sources(manikin_obj PRIVATE sparse_cholesky.cpp symmetric_eigs.cpp)
