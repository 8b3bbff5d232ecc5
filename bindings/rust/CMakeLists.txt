# Rust: the manikin-sys and manikin crates, their tests (cargo test, offline, std only), the SDK
# example and the overhead benchmark. MANIKIN_CARGO picks the toolchain (Debian's /usr/bin/cargo
# with rustc 1.63 on a fresh machine); rustc and rustdoc are taken from the same folder.
find_program(MANIKIN_CARGO cargo)
if(NOT MANIKIN_CARGO)
  message(WARNING "manikin: Rust binding skipped: cargo not found. On Debian 12: apt-get install cargo")
  return()
endif()
get_filename_component(cargo_dir ${MANIKIN_CARGO} DIRECTORY)
find_program(MANIKIN_RUSTC rustc HINTS ${cargo_dir} NO_DEFAULT_PATH)
find_program(MANIKIN_RUSTDOC rustdoc HINTS ${cargo_dir} NO_DEFAULT_PATH)
if(NOT MANIKIN_RUSTC OR NOT MANIKIN_RUSTDOC)
  message(WARNING "manikin: Rust binding skipped: no rustc/rustdoc beside ${MANIKIN_CARGO}. On Debian 12: apt-get install rustc")
  return()
endif()
message(STATUS "manikin: Rust binding with ${MANIKIN_CARGO} (${MANIKIN_RUSTC})")

set(target_dir ${CMAKE_CURRENT_BINARY_DIR}/target)
set(cargo ${CMAKE_COMMAND} -E env RUSTC=${MANIKIN_RUSTC} RUSTDOC=${MANIKIN_RUSTDOC} CARGO_TARGET_DIR=${target_dir}
          MANIKIN_LIB_DIR=$<TARGET_FILE_DIR:manikin> ${MANIKIN_CARGO})
set(bindings_manifest ${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml)
set(example_manifest ${PROJECT_SOURCE_DIR}/sdk-examples/rust/Cargo.toml)
# Cargo knows what is up to date; running it each build costs a fraction of a second.
add_custom_target(manikin_rust ALL
  COMMAND ${cargo} build --offline --quiet --manifest-path ${bindings_manifest} --tests
  COMMAND ${cargo} build --offline --quiet --release --manifest-path ${bindings_manifest} --example overhead
  COMMAND ${cargo} build --offline --quiet --manifest-path ${example_manifest}
  COMMENT "cargo build (Rust binding, example, benchmark)" VERBATIM)
add_dependencies(manikin_rust manikin)

add_test(NAME bindings.rust
  COMMAND ${cargo} test --offline --quiet --manifest-path ${bindings_manifest})
set_tests_properties(bindings.rust PROPERTIES ENVIRONMENT "${MANIKIN_BINDING_TEST_ENV}"
  FIXTURES_REQUIRED "${MANIKIN_BINDING_FIXTURES}" TIMEOUT 300)
add_test(NAME sdk_example.rust_make_body
  COMMAND ${target_dir}/debug/make-body ${MANIKIN_EXAMPLE_ARGS} ${CMAKE_CURRENT_BINARY_DIR}/body-rust.stl
          ${MANIKIN_EXAMPLE_ITEMS})
set_tests_properties(sdk_example.rust_make_body PROPERTIES ENVIRONMENT "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:manikin>"
  PASS_REGULAR_EXPRESSION "${MANIKIN_EXAMPLE_PASS}")
