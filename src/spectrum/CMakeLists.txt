target_sources(manikin_obj PRIVATE operators.cpp sliced_eigensolver.cpp spectrum.cpp)
