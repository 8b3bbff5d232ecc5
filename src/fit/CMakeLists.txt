target_sources(manikin_obj PRIVATE fit_space.cpp bounded_step.cpp body_fitter.cpp)
