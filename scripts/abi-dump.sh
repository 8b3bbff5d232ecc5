#!/usr/bin/env bash
# Writes the ABI description of a built libmanikin.so (libabigail's abidw), restricted to the
# types of the public headers, without source locations so that it does not depend on paths.
# usage: scripts/abi-dump.sh BUILD_DIR OUT_FILE
set -euo pipefail
build=${1:?build dir}; out=${2:?output file}
src=$(cd "$(dirname "$0")/.." && pwd)
lib=$(ls "$build"/src/libmanikin.so.*.*.* | head -n 1)
abidw --headers-dir "$src/include/manikin" --header-file "$build/include/manikin/version.h" \
      --drop-private-types --no-show-locs --no-corpus-path --suppressions "$src/abi/internal.suppr" \
      --out-file "$out" "$lib"
