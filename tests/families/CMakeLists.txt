manikin_add_gtest(families_tests families_test.cpp)

# The CLI on the default model: 20,000 drawn people per gender follow the population (marginal
# means and sds within 2 %, correlations within 0.05), then a few bodies and both families on
# the test suite's small model.
foreach(g female male)
  add_test(NAME cli_sample_statistics_${g} COMMAND manikin_cli sample --gender ${g} --n 20000 --seed 1
           --out-dir ${CMAKE_CURRENT_BINARY_DIR}/sample-${g} --sizes-only --model ${PROJECT_SOURCE_DIR}/models/default.mnk)
  set_tests_properties(cli_sample_statistics_${g} PROPERTIES
    PASS_REGULAR_EXPRESSION "means within [01]\\.[0-9]+%, sds within [01]\\.[0-9]+%, correlations within 0\\.0[0-4]")
endforeach()
add_test(NAME cli_sample_bodies COMMAND manikin_cli sample --gender male --n 2 --seed 5 --threads 2
         --out-dir ${CMAKE_CURRENT_BINARY_DIR}/sample-bodies --model ${MANIKIN_TEST_SHAPE_MODEL})
add_test(NAME cli_family_percentile COMMAND manikin_cli family percentile --gender both --items stature
         --percentiles 5,95 --out-dir ${CMAKE_CURRENT_BINARY_DIR}/percentile --model ${MANIKIN_TEST_SHAPE_MODEL})
add_test(NAME cli_family_boundary COMMAND manikin_cli family boundary --gender female --items stature,weight
         --accommodation 90 --out-dir ${CMAKE_CURRENT_BINARY_DIR}/boundary --model ${MANIKIN_TEST_SHAPE_MODEL})
set_tests_properties(cli_sample_bodies cli_family_percentile cli_family_boundary PROPERTIES
  FIXTURES_REQUIRED shape_model_file ENVIRONMENT "MANIKIN_SHARED_DIR=${MANIKIN_SHARED_DIR}")
set_tests_properties(cli_sample_bodies PROPERTIES PASS_REGULAR_EXPRESSION "2 of 2 bodies written")
set_tests_properties(cli_family_percentile PROPERTIES PASS_REGULAR_EXPRESSION "4 of 4 manikins written")
set_tests_properties(cli_family_boundary PROPERTIES PASS_REGULAR_EXPRESSION "4 of 4 manikins written")
