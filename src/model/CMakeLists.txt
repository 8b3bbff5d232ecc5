target_sources(manikin_obj PRIVATE float16.cpp quantize16.cpp model_format.cpp mapped_file.cpp
                                   model_file.cpp model_writer.cpp model_sections.cpp
                                   sample_basis.cpp lazy_float_matrix.cpp huge_page_buffer.cpp refinement_prior.cpp input_digest.cpp model_build.cpp model_store.cpp)
