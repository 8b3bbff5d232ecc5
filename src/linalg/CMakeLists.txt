target_sources(manikin_obj PRIVATE sparse_cholesky.cpp sparse_ldlt.cpp symmetric_eigs.cpp cholmod_glue.cpp)
