# The C#, Java and Rust bindings, their SDK examples, tests and overhead benchmarks.
# Each language is built when its Debian toolchain is found; otherwise a message names the
# package to install (scripts/install-deps.sh installs them all).
#
# Shared test inputs, made by CTest fixtures:
# - bindings.c_layout: what the C compiler sees (functions, struct layouts, constants) plus the
#   symbols libmanikin.so exports, for the drift tests (bindings/drift/c-layout.sh);
# - bindings.reference_body: the C API's body for the reference request, for the bit-identity tests.
set(MANIKIN_BINDINGS_MODEL ${PROJECT_SOURCE_DIR}/models/default.mnk CACHE FILEPATH
    "Model the binding tests, examples and benchmarks use")

file(GLOB manikin_public_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/manikin/*.h)
set(probe_c ${CMAKE_CURRENT_BINARY_DIR}/c_layout_probe.c)
add_custom_command(OUTPUT ${probe_c}
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/drift/make-probe.sh ${CMAKE_C_COMPILER} ${PROJECT_SOURCE_DIR}/include
          ${PROJECT_BINARY_DIR}/include ${probe_c}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/drift/make-probe.sh ${manikin_public_headers}
          ${PROJECT_BINARY_DIR}/include/manikin/version.h
  COMMENT "Generating the C layout probe from the public headers")
add_executable(manikin_c_layout_probe ${probe_c})
target_link_libraries(manikin_c_layout_probe PRIVATE manikin)

add_executable(manikin_reference_body drift/reference_body.c)
target_link_libraries(manikin_reference_body PRIVATE manikin manikin_warnings)
add_executable(manikin_overhead_c bench/overhead_c.c)
target_link_libraries(manikin_overhead_c PRIVATE manikin manikin_warnings)

set(MANIKIN_C_LAYOUT ${CMAKE_CURRENT_BINARY_DIR}/c-layout.txt)
set(MANIKIN_REFERENCE_BODY ${CMAKE_CURRENT_BINARY_DIR}/reference-body.bin)
add_test(NAME bindings.c_layout
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/drift/c-layout.sh $<TARGET_FILE:manikin_c_layout_probe>
          $<TARGET_FILE:manikin> ${MANIKIN_C_LAYOUT})
set_tests_properties(bindings.c_layout PROPERTIES FIXTURES_SETUP manikin_c_layout)
add_test(NAME bindings.reference_body
  COMMAND manikin_reference_body ${MANIKIN_BINDINGS_MODEL} ${MANIKIN_REFERENCE_BODY})
set_tests_properties(bindings.reference_body PROPERTIES FIXTURES_SETUP manikin_reference_body)

# What every binding test gets: where the library, the model and the C side's outputs are.
set(MANIKIN_BINDING_TEST_ENV
  "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:manikin>"
  "MANIKIN_MODEL=${MANIKIN_BINDINGS_MODEL}"
  "MANIKIN_C_LAYOUT=${MANIKIN_C_LAYOUT}"
  "MANIKIN_REFERENCE_BODY=${MANIKIN_REFERENCE_BODY}")
set(MANIKIN_BINDING_FIXTURES "manikin_c_layout;manikin_reference_body")
# The SDK examples all make this body and must report the mesh they wrote.
set(MANIKIN_EXAMPLE_ARGS ${MANIKIN_BINDINGS_MODEL} female)
set(MANIKIN_EXAMPLE_ITEMS age=34 stature=1640 hip_circumference=1010)
set(MANIKIN_EXAMPLE_PASS "wrote .*: 13380 vertices, 26756 triangles")

if(TARGET make_body_example)  # sdk-examples/c, built with the tests
  add_test(NAME sdk_example.c_make_body
    COMMAND make_body_example ${MANIKIN_EXAMPLE_ARGS} ${CMAKE_CURRENT_BINARY_DIR}/body-c.stl ${MANIKIN_EXAMPLE_ITEMS})
  set_tests_properties(sdk_example.c_make_body PROPERTIES PASS_REGULAR_EXPRESSION "${MANIKIN_EXAMPLE_PASS}")
endif()

add_subdirectory(csharp)
add_subdirectory(java)
add_subdirectory(rust)
