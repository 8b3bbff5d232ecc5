#!/usr/bin/env bash
# The whole test suite: build, every CTest test (unit, C API, header, install, ABI, CLI, SDK
# example); the suite again under AddressSanitizer + UBSan (scripts/test-sanitizers.sh asan);
# each libFuzzer target for MANIKIN_FUZZ_SECONDS (default 60) seconds (the synthesis fuzzer
# from the ASan build); the threaded tests under ThreadSanitizer (test-sanitizers.sh tsan).
# MANIKIN_SANITIZERS=1 turns on both sanitizer stages and the synthesis fuzzer. It is 0 (off)
# until one full run on a quiet machine has shown zero reports and the CI time they add.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=${MANIKIN_BUILD_DIR:-$src/build}
"$src/scripts/build.sh"
(cd "$build" && ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" --timeout 900)
sanitizers=${MANIKIN_SANITIZERS:-0}
export MANIKIN_SANITIZERS=$sanitizers
[ "$sanitizers" = 0 ] || "$src/scripts/test-sanitizers.sh" asan
"$src/fuzz/run-fuzzers.sh" "${MANIKIN_FUZZ_SECONDS:-60}"
[ "$sanitizers" = 0 ] || "$src/scripts/test-sanitizers.sh" tsan
