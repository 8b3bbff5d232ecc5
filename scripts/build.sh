#!/usr/bin/env bash
# Configures (once, or again when given CMake options) and builds manikin in build/ as Release.
#   usage: scripts/build.sh [-DOPTION=VALUE...]
# Environment: MANIKIN_SHARED_DIR (default ../shared), MANIKIN_BUILD_DIR (default build).
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=${MANIKIN_BUILD_DIR:-$src/build}
shared=${MANIKIN_SHARED_DIR:-$src/../shared}
jobs=$(nproc 2>/dev/null || echo 2)
if [ ! -f "$build/CMakeCache.txt" ] || [ $# -gt 0 ]; then
  cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMANIKIN_SHARED_DIR="$(cd "$shared" && pwd)" "$@"
fi
cmake --build "$build" -j"$jobs"
