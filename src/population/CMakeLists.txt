target_sources(manikin_obj PRIVATE ansur_items.cpp float_codec.cpp population_file.cpp population_builder.cpp fit_report.cpp tape_measure.cpp scan_population.cpp protocol_adjustment.cpp)
