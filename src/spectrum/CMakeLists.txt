target_sources(manikin_obj PRIVATE operators.cpp ritz_merge.cpp sliced_eigensolver.cpp spectrum.cpp)
