#!/usr/bin/env bash
# The ABI guard: (1) abidiff against the committed baseline must find no incompatible change;
# (2) the library exports exactly the functions that the public headers declare, all mnk_*.
# usage: check_abi.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=${1:?source dir}; build=${2:?build dir}
lib=$(ls "$build"/src/libmanikin.so.*.*.* | head -n 1)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# (2) exported symbols vs declarations
nm -D --defined-only "$lib" | awk '$2 ~ /^[TDBRVW]$/ {print $3}' | sed 's/@.*//' | sort -u > "$tmp/exported"
grep -h '^MNK_API' "$src"/include/manikin/*.h | sed -E 's/^[^(]*[ *]([a-z_0-9]+)\(.*/\1/' | sort -u > "$tmp/declared"
echo "exported symbols: $(wc -l < "$tmp/exported"), declared functions: $(wc -l < "$tmp/declared")"
status=0
if grep -v '^mnk_' "$tmp/exported" | grep -q .; then
  echo "FAIL: symbols outside the mnk_ prefix are exported:"; grep -v '^mnk_' "$tmp/exported" | head -20; status=1
fi
if comm -23 "$tmp/exported" "$tmp/declared" | grep -q .; then
  echo "FAIL: exported but not declared in include/manikin/*.h:"; comm -23 "$tmp/exported" "$tmp/declared"; status=1
fi
if comm -13 "$tmp/exported" "$tmp/declared" | grep -q .; then
  echo "FAIL: declared but not exported (missing definition or MNK_API):"; comm -13 "$tmp/exported" "$tmp/declared"; status=1
fi

# (1) abidiff against the baseline. Exit bits: 1 error, 2 usage, 4 ABI change, 8 incompatible.
"$src/scripts/abi-dump.sh" "$build" "$tmp/current.abi"
set +e
abidiff --no-show-locs --suppressions "$src/abi/internal.suppr" "$src/abi/libmanikin.abi" "$tmp/current.abi" > "$tmp/diff.txt"
rc=$?
set -e
cat "$tmp/diff.txt"
if (( rc & 1 || rc & 2 )); then echo "FAIL: abidiff could not compare (exit $rc)"; status=1; fi
# abidiff flags only removals as "incompatible" (bit 8); a changed struct layout or signature is
# bit 4 like a harmless addition. Our rule: additions pass, any removal or change fails.
broken=$( { grep -E 'changes summary' "$tmp/diff.txt" || true; } | { grep -oE '[0-9]+ (Removed|Changed)' || true; } | awk '{s += $1} END {print s + 0}' || true)
if (( rc & 8 )) || (( broken > 0 )); then
  echo "FAIL: incompatible ABI change against abi/libmanikin.abi (see above)."
  echo "If it is deliberate, bump the major version and run scripts/refresh-abi-baseline.sh."
  status=1
elif (( rc & 4 )); then
  echo "note: compatible additions against the baseline; refresh it with scripts/refresh-abi-baseline.sh when releasing."
fi
[ $status -eq 0 ] && echo "ABI guard passed"
exit $status
