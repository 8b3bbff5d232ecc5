target_sources(manikin_obj PRIVATE gaussian_completion.cpp convex_weights.cpp synthesizer.cpp rigid_align.cpp)
