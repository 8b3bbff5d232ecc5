#!/bin/sh
# The C side of the drift tests: the probe's functions, struct layouts and constants (as the C
# compiler sees the public headers), then every mnk_* symbol libmanikin.so exports.
#   c-layout.sh PROBE LIBMANIKIN.so OUT.txt
set -eu
probe=$1 lib=$2 out=$3
{
  "$probe"
  nm -D --defined-only "$lib" | awk '$2 == "T" { sub(/@.*/, "", $3); if ($3 ~ /^mnk_/) print "export", $3 }' | sort -u
} > "$out.tmp"
mv "$out.tmp" "$out"
echo "C layout: $(grep -c '^function' "$out") functions, $(grep -c '^export' "$out") exported," \
     "$(grep -c '^struct' "$out") structs, $(grep -c '^constant' "$out") constants -> $out"
