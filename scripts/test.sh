#!/usr/bin/env bash
# The whole test suite: build, every CTest test (unit, C API, header, install, ABI, CLI, SDK
# example), then each libFuzzer target for MANIKIN_FUZZ_SECONDS (default 60) seconds.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=${MANIKIN_BUILD_DIR:-$src/build}
"$src/scripts/build.sh"
(cd "$build" && ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" --timeout 900)
if [ -x "$src/fuzz/run-fuzzers.sh" ]; then
  "$src/fuzz/run-fuzzers.sh" "${MANIKIN_FUZZ_SECONDS:-60}"
fi
