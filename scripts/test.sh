#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run):
#   1. the Release build and the tests that need it: bindings, SDK examples, install, ABI guard,
#      the memory test, the CHOLMOD backend's solvers and end-to-end tests, and the programs of
#      the heavy numeric tests that the ASan stage leaves out (MANIKIN_RELEASE_STAGE_TESTS,
#      tests/CMakeLists.txt; asan_skip in scripts/test-sanitizers.sh);
#   2. every other CTest test (unit, C API, header, CLI) once, under AddressSanitizer + UBSan with
#      leak checking, in the clang debug-asan build, Eigen-only backend
#      (scripts/test-sanitizers.sh asan), on the population stage 1 fitted;
#   3. each libFuzzer target, synthesis request included, for MANIKIN_FUZZ_SECONDS (default 30)
#      seconds, two at a time, on that same ASan build (fuzz/run-fuzzers.sh);
#   4. the threaded tests under ThreadSanitizer (scripts/test-sanitizers.sh tsan).
# MANIKIN_SANITIZERS=0 leaves out 2 and 4 and runs the whole suite in the Release tree instead
# (a quicker local check). The default, 1, is what CI runs: the first such CI run took 2,735 s
# of its 2,700 s (45 minutes); the fuzzers' 30 s and the ASan tree's instrumented units took
# about 260 s off since, and the whole uncached run took 2,286 s on the 2-core development
# machine after them (docs/testing.md).
# docs/testing.md lists the stages, what each leaves out and why, and their times.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=${MANIKIN_BUILD_DIR:-$src/build}
sanitizers=${MANIKIN_SANITIZERS:-1}
SECONDS=0
release_stage_only=ON
[ "$sanitizers" != 0 ] || release_stage_only=OFF  # no ASan stage: the Release tree runs every test
"$src/scripts/build.sh" -DMANIKIN_RELEASE_STAGE_TESTS=$release_stage_only
(cd "$build" && ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" --timeout 900)
echo "release build and tests: $SECONDS s"
[ "$sanitizers" = 0 ] || "$src/scripts/test-sanitizers.sh" asan
"$src/fuzz/run-fuzzers.sh" "${MANIKIN_FUZZ_SECONDS:-30}"
[ "$sanitizers" = 0 ] || "$src/scripts/test-sanitizers.sh" tsan
echo "scripts/test.sh: $SECONDS s in all"
