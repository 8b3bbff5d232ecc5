manikin_add_gtest(io_tests obj_format_test.cpp ply_format_test.cpp stl_format_test.cpp off_format_test.cpp
                  mesh_io_test.cpp target_format_test.cpp fuzz_corpus_test.cpp ansur_table_test.cpp csv_reader_test.cpp
                  atomic_file_test.cpp)
target_compile_definitions(io_tests PRIVATE MANIKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
