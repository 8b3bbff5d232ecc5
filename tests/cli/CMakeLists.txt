# MANIKIN_RELEASE_STAGE_TESTS: a model build and a synthesis through the tool, on the CHOLMOD
# backend, and the heavy cases that the ASan stage leaves out (asan_skip in
# scripts/test-sanitizers.sh), so that each runs somewhere; every other case runs in the ASan tree.
if(MANIKIN_RELEASE_STAGE_TESTS)
  set(cli_generate_cases generate_stl build_small gltf_export)
else()
  set(cli_generate_cases generate_stl generate_json generate_batch generate_bad_rows generate_errors build_small
      generate_seated gltf_export)
endif()
# The `manikin` tool end to end (tests/cli/cli_test.cmake): one CTest per case.
if(MANIKIN_RELEASE_STAGE_TESTS)
  set(cli_cases)
else()
  set(cli_cases info_body convert_chain exit_codes eval_ols spectrum_body info_lenient_and_empty)
endif()
foreach(case ${cli_cases})
  add_test(NAME cli_${case}
    COMMAND ${CMAKE_COMMAND} -DCASE=${case} -DMANIKIN=$<TARGET_FILE:manikin_cli>
            -DSHARED_DIR=${MANIKIN_SHARED_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work_${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
  set_tests_properties(cli_${case} PROPERTIES
    ENVIRONMENT "MANIKIN_SHARED_DIR=${MANIKIN_SHARED_DIR}" SKIP_REGULAR_EXPRESSION "manikin-cli-test-skipped")
endforeach()

# `manikin generate` / `manikin build` on the small shape model (tests/cli/generate_test.cmake).
foreach(case ${cli_generate_cases})
  add_test(NAME cli_${case}
    COMMAND ${CMAKE_COMMAND} -DCASE=${case} -DMANIKIN=$<TARGET_FILE:manikin_cli> -DMODEL=${MANIKIN_TEST_SHAPE_MODEL}
            -DPOPULATION=${MANIKIN_TEST_SHAPE_POPULATION} -DVALIDATE=${PROJECT_SOURCE_DIR}/scripts/validate-gltf.js
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work_${case} -P ${CMAKE_CURRENT_SOURCE_DIR}/generate_test.cmake)
  set_tests_properties(cli_${case} PROPERTIES FIXTURES_REQUIRED shape_model_file
    ENVIRONMENT "MANIKIN_SHARED_DIR=${MANIKIN_SHARED_DIR}" SKIP_REGULAR_EXPRESSION "manikin-cli-test-skipped")
endforeach()

# Full disk and unwritable output of `manikin build` and `generate --batch`
# (tests/cli/crash_safety_test.cmake).
if(MANIKIN_RELEASE_STAGE_TESTS)
  set(cli_crash_safety_cases build_disk_full)
else()
  set(cli_crash_safety_cases build_unwritable build_disk_full batch_disk_full batch_summary_disk_full)
endif()
foreach(case ${cli_crash_safety_cases})
  add_test(NAME cli_${case}
    COMMAND ${CMAKE_COMMAND} -DCASE=${case} -DMANIKIN=$<TARGET_FILE:manikin_cli> -DMODEL=${MANIKIN_TEST_SHAPE_MODEL}
            -DPOPULATION=${MANIKIN_TEST_SHAPE_POPULATION}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work_${case} -P ${CMAKE_CURRENT_SOURCE_DIR}/crash_safety_test.cmake)
  set_tests_properties(cli_${case} PROPERTIES FIXTURES_REQUIRED shape_model_file
    ENVIRONMENT "MANIKIN_SHARED_DIR=${MANIKIN_SHARED_DIR}")
endforeach()

if(MANIKIN_RELEASE_STAGE_TESTS)
  return()
endif()

# `manikin pose` (tests/cli/pose_test.cmake).
add_test(NAME cli_pose
  COMMAND ${CMAKE_COMMAND} -DMANIKIN=$<TARGET_FILE:manikin_cli> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work_pose
          -P ${CMAKE_CURRENT_SOURCE_DIR}/pose_test.cmake)
set_tests_properties(cli_pose PROPERTIES ENVIRONMENT "MANIKIN_SHARED_DIR=${MANIKIN_SHARED_DIR}")
