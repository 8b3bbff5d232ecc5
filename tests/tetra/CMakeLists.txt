manikin_add_gtest(tetra_tests tetrahedralize_test.cpp tetgen_files_test.cpp)

# The CLI end to end: the template body to VTK + TetGen files; and the error without tetgen.
set(tetra_cli_dir ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${tetra_cli_dir})
add_test(NAME cli_tetra_template COMMAND manikin_cli tetra ${PROJECT_BINARY_DIR}/tests/measure/cli/template.obj
         -o ${tetra_cli_dir}/template.vtk --keep-surface --json)
set_tests_properties(cli_tetra_template PROPERTIES FIXTURES_REQUIRED template_obj
  PASS_REGULAR_EXPRESSION "\"relative_difference\": -?[0-9.]+e-(0[4-9]|[1-9][0-9])")
add_test(NAME cli_tetra_without_tetgen COMMAND ${CMAKE_COMMAND} -E env PATH=/nonexistent
         $<TARGET_FILE:manikin_cli> tetra ${PROJECT_BINARY_DIR}/tests/measure/cli/template.obj -o ${tetra_cli_dir}/none.vtk)
set_tests_properties(cli_tetra_without_tetgen PROPERTIES FIXTURES_REQUIRED template_obj
  PASS_REGULAR_EXPRESSION "tetgen' was not found \\(install Debian's tetgen package")
