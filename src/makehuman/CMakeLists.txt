target_sources(manikin_obj PRIVATE macro_weights.cpp local_modifiers.cpp target_library.cpp body_model.cpp proxy_binding.cpp)
