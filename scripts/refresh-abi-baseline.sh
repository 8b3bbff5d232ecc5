#!/usr/bin/env bash
# Refreshes abi/libmanikin.abi from a build ON PURPOSE: after a deliberate, reviewed change of
# the public C API (additions are compatible; removals or changed structs need a major version).
# usage: scripts/refresh-abi-baseline.sh [BUILD_DIR]   (default: build)
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$src/build}
cmake --build "$build" --target manikin
"$src/scripts/abi-dump.sh" "$build" "$src/abi/libmanikin.abi"
echo "abi/libmanikin.abi refreshed from $build; commit it and say why in the CHANGELOG."
