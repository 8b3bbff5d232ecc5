target_sources(manikin_obj PRIVATE method.cpp subjects.cpp scenarios.cpp metrics.cpp linear_fit.cpp ols_baseline.cpp
               body_measure.cpp pca_baseline.cpp evaluation.cpp report.cpp baselines.cpp
               synth_method.cpp)
