target_sources(manikin_obj PRIVATE version.cpp)
