target_sources(manikin_obj PRIVATE mesh_io.cpp atomic_file.cpp text_scan.cpp mesh_builder.cpp obj_format.cpp ply_format.cpp
               stl_format.cpp off_format.cpp target_format.cpp
               ansur_table.cpp csv_reader.cpp json_object.cpp)
