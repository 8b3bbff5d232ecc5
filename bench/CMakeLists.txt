# Google Benchmark programs: `build/bench/<name>` (run them on an idle machine; they report
# medians over repetitions and an in-run baseline where the issue names one).
function(manikin_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE manikin_bench_support benchmark::benchmark manikin_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE MANIKIN_DEFAULT_SHARED_DIR="${MANIKIN_SHARED_DIR}")
endfunction()

add_library(manikin_bench_support STATIC ${PROJECT_SOURCE_DIR}/tests/support/test_meshes.cpp ${PROJECT_SOURCE_DIR}/tests/support/makehuman_bodies.cpp)
target_link_libraries(manikin_bench_support PUBLIC manikin_static)
target_include_directories(manikin_bench_support PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(manikin_bench_support PUBLIC MANIKIN_DEFAULT_SHARED_DIR="${MANIKIN_SHARED_DIR}")

manikin_add_benchmark(mesh_io_bench mesh_io_bench.cpp)
manikin_add_benchmark(measure_bench measure_bench.cpp)
manikin_add_benchmark(model_file_bench model_file_bench.cpp)
manikin_add_benchmark(manifold_bench manifold_bench.cpp)
manikin_add_benchmark(iic_bench iic_bench.cpp)
manikin_add_benchmark(makehuman_bench makehuman_bench.cpp)
manikin_add_benchmark(population_density_eval population_density_eval.cpp)
manikin_add_benchmark(population_fit_eval population_fit_eval.cpp)
manikin_add_benchmark(spectrum_bench spectrum_bench.cpp ${PROJECT_SOURCE_DIR}/tests/spectrum/spectrum_fixtures.cpp)
manikin_add_benchmark(spectrum_proportionality_eval spectrum_proportionality_eval.cpp ${PROJECT_SOURCE_DIR}/tests/spectrum/proportionality.cpp ${PROJECT_SOURCE_DIR}/tests/spectrum/spectrum_fixtures.cpp)
manikin_add_benchmark(synth_bench synth_bench.cpp)
target_compile_definitions(synth_bench PRIVATE MANIKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
manikin_add_benchmark(iic_blend_eval iic_blend_eval.cpp)
target_compile_definitions(iic_blend_eval PRIVATE MANIKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Resident memory of a 10,000-body synthesis loop (a plain program on the C API, not a Google
# Benchmark); its short form is a test: 300 bodies of the small shape model keep RSS flat.
add_executable(synth_memory synth_memory.cpp)
target_link_libraries(synth_memory PRIVATE manikin manikin_warnings)
target_include_directories(synth_memory PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(synth_memory PRIVATE MANIKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(MANIKIN_BUILD_TESTS)
  add_test(NAME synth.resident_memory_stays_flat
           COMMAND synth_memory --model ${MANIKIN_TEST_SHAPE_MODEL} --bodies 300 --interval 30 --max-growth-mb 8)
  set_tests_properties(synth.resident_memory_stays_flat PROPERTIES FIXTURES_REQUIRED shape_model_file)
endif()
manikin_add_benchmark(tape_validation_eval tape_validation_eval.cpp)
