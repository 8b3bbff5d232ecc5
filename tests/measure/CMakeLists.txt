manikin_add_gtest(measure_tests template_values_test.cpp primitives_test.cpp robustness_test.cpp symmetry_test.cpp
                  measure_capi_test.cpp makehuman_bodies_test.cpp definition_text_test.cpp
                  protocol_items_test.cpp gradient_test.cpp)

# The CLI end to end: write the template, measure it, render it.
set(cli_dir ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${cli_dir})
add_test(NAME cli_template COMMAND manikin_cli template -o ${cli_dir}/template.obj)
add_test(NAME cli_measure COMMAND manikin_cli measure ${cli_dir}/template.obj --json)
add_test(NAME cli_measure_items COMMAND manikin_cli measure ${cli_dir}/template.obj --items stature,weight)
add_test(NAME cli_measure_unknown_item COMMAND manikin_cli measure ${cli_dir}/template.obj --items nope)
add_test(NAME cli_render COMMAND manikin_cli render ${cli_dir}/template.obj -o ${cli_dir}/side.png --landmarks --view side)
set_tests_properties(cli_template PROPERTIES FIXTURES_SETUP template_obj)
set_tests_properties(cli_measure cli_measure_items cli_measure_unknown_item cli_render PROPERTIES FIXTURES_REQUIRED template_obj)
set_tests_properties(cli_template cli_measure cli_measure_items cli_measure_unknown_item cli_render PROPERTIES
                     ENVIRONMENT "MANIKIN_SHARED_DIR=${MANIKIN_SHARED_DIR}")
set_tests_properties(cli_measure PROPERTIES PASS_REGULAR_EXPRESSION "\"id\": \"stature\",[ \n]*\"name\": \"stature\",[ \n]*\"unit\": \"mm\",[ \n]*\"ansur\": \"stature\",[ \n]*\"iso_class\": \"height\",[ \n]*\"iso_limit\": 4(\\.0)?,[ \n]*\"posture\": \"standing\",[ \n]*\"instrument\": \"anthropometer\",[ \n]*\"aliases\": \"\",[ \n]*\"grade\": \"P\",[ \n]*\"how\": \"floor to the top of the head\",[ \n]*\"value\": 1665\\.89")
set_tests_properties(cli_measure_items PROPERTIES PASS_REGULAR_EXPRESSION "weightkg +54\\.9 kg")
set_tests_properties(cli_measure_unknown_item PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_measure_list COMMAND manikin_cli measure --list --table thesis)
set_tests_properties(cli_measure_list PROPERTIES ENVIRONMENT "MANIKIN_SHARED_DIR=${MANIKIN_SHARED_DIR}"
                     PASS_REGULAR_EXPRESSION "hip_circumference +mm +buttockcircumference +large girth +9")
add_test(NAME cli_measure_list_protocol COMMAND manikin_cli measure --list)
set_tests_properties(cli_measure_list_protocol PROPERTIES ENVIRONMENT "MANIKIN_SHARED_DIR=${MANIKIN_SHARED_DIR}"
                     PASS_REGULAR_EXPRESSION "buttockcircumference +mm +buttockcircumference +large girth +9 standing +tape")
