manikin_add_gtest(adjust_tests template_adjust_test.cpp primitives_adjust_test.cpp hostile_input_test.cpp
                  self_intersection_test.cpp adjust_capi_test.cpp adjust_fixture.cpp)

# The CLI end to end: a reached request writes the body; a contradictory one is reported and
# writes nothing (exit status 1).
set(adjust_cli_dir ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${adjust_cli_dir})
add_test(NAME cli_adjust_template COMMAND manikin_cli template -o ${adjust_cli_dir}/template.obj)
add_test(NAME cli_adjust COMMAND manikin_cli adjust ${adjust_cli_dir}/template.obj --waist-circumference 820
         --stature 1700 -o ${adjust_cli_dir}/adjusted.obj)
add_test(NAME cli_adjust_conflict COMMAND manikin_cli adjust ${adjust_cli_dir}/template.obj --stature 1600
         --crotch-height 1650 -o ${adjust_cli_dir}/conflict.obj)
add_test(NAME cli_adjust_unknown_item COMMAND manikin_cli adjust ${adjust_cli_dir}/template.obj --waist-girth 800
         -o ${adjust_cli_dir}/unknown.obj)
set_tests_properties(cli_adjust_template PROPERTIES FIXTURES_SETUP adjust_template_obj)
set_tests_properties(cli_adjust cli_adjust_conflict cli_adjust_unknown_item PROPERTIES FIXTURES_REQUIRED adjust_template_obj)
set_tests_properties(cli_adjust_template cli_adjust cli_adjust_conflict cli_adjust_unknown_item PROPERTIES
                     ENVIRONMENT "MANIKIN_SHARED_DIR=${MANIKIN_SHARED_DIR}")
set_tests_properties(cli_adjust PROPERTIES PASS_REGULAR_EXPRESSION "waist_circumference +target +820\\.0 +784\\.1 +8(19\\.[5-9]|20\\.[0-4]).*reached after")
set_tests_properties(cli_adjust_conflict cli_adjust_unknown_item PROPERTIES WILL_FAIL TRUE)
