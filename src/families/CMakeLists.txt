target_sources(manikin_obj PRIVATE distributions.cpp size_gaussian.cpp boundary.cpp)
