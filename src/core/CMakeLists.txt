target_sources(manikin_obj PRIVATE version.cpp run_program.cpp temp_dir.cpp)
