target_sources(manikin_obj PRIVATE tet_mesh.cpp tetgen_files.cpp tetrahedralize.cpp)
