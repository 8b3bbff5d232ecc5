# The glTF tests write their files into tests/gltf-out and run the Khronos validator
# (scripts/validate-gltf.js, installed by scripts/install-deps.sh) on each: 0 errors.
find_package(nlohmann_json 3 REQUIRED)
manikin_add_gtest(gltf_tests gltf_test.cpp)
target_link_libraries(gltf_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(gltf_tests PRIVATE MANIKIN_GLTF_OUT="${PROJECT_BINARY_DIR}/tests/gltf-out"
                           MANIKIN_GLTF_VALIDATE="${PROJECT_SOURCE_DIR}/scripts/validate-gltf.js")

# `manikin_validate_gltf(NAME FILE FIXTURE)`: a CTest that validates a file another test writes.
function(manikin_validate_gltf name file fixture)
  add_test(NAME ${name} COMMAND node ${PROJECT_SOURCE_DIR}/scripts/validate-gltf.js ${file})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED ${fixture} PASS_REGULAR_EXPRESSION ": 0 errors")
endfunction()

# Bodies exported through the C API (manikin/gltf.h), read back and validated.
manikin_add_gtest(gltf_body_export_tests body_export_test.cpp)
target_link_libraries(gltf_body_export_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(gltf_body_export_tests PRIVATE MANIKIN_GLTF_OUT="${PROJECT_BINARY_DIR}/tests/gltf-out"
                           MANIKIN_GLTF_VALIDATE="${PROJECT_SOURCE_DIR}/scripts/validate-gltf.js"
                           MANIKIN_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/default.mnk")
