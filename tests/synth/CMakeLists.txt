manikin_add_gtest(synth_tests gaussian_completion_test.cpp convex_weights_test.cpp rigid_align_test.cpp)

# The synthesizer's stages, each on its own, and the whole against the bodies of the
# one-function synthesizer it was split from, on the committed default model.
manikin_add_gtest(synth_stage_tests synthesizer_stages_test.cpp synthesizer_regression_test.cpp)
target_compile_definitions(synth_stage_tests PRIVATE MANIKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
