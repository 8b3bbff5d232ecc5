#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run):
#   1. the Release build and every CTest test (unit, C API, header, install, ABI, CLI, bindings,
#      SDK examples);
#   2. the suite again under AddressSanitizer + UBSan with leak checking, in the clang
#      debug-asan build (scripts/test-sanitizers.sh asan);
#   3. each libFuzzer target, synthesis request included, for MANIKIN_FUZZ_SECONDS (default 60)
#      seconds, two at a time, on that same ASan build (fuzz/run-fuzzers.sh);
#   4. the threaded tests under ThreadSanitizer (scripts/test-sanitizers.sh tsan).
# MANIKIN_SANITIZERS=1 runs 2 and 4 too; the default, 0, leaves them out until their CI time is
# known to fit (docs/testing.md).
# docs/testing.md lists the stages, what each leaves out and why, and their times.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=${MANIKIN_BUILD_DIR:-$src/build}
sanitizers=${MANIKIN_SANITIZERS:-0}
SECONDS=0
"$src/scripts/build.sh"
(cd "$build" && ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" --timeout 900)
echo "release build and tests: $SECONDS s"
[ "$sanitizers" = 0 ] || "$src/scripts/test-sanitizers.sh" asan
"$src/fuzz/run-fuzzers.sh" "${MANIKIN_FUZZ_SECONDS:-60}"
[ "$sanitizers" = 0 ] || "$src/scripts/test-sanitizers.sh" tsan
echo "scripts/test.sh: $SECONDS s in all"
