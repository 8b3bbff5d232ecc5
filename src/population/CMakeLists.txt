target_sources(manikin_obj PRIVATE ansur_items.cpp)
