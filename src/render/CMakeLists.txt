target_sources(manikin_obj PRIVATE raster.cpp)
