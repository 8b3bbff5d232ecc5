target_sources(manikin_obj PRIVATE mesh_io.cpp text_scan.cpp obj_format.cpp target_format.cpp ansur_table.cpp)
