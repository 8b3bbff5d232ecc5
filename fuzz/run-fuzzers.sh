#!/bin/sh
# Builds the libFuzzer targets with clang and runs each for SECONDS (default 60) on a temporary
# copy of its seed corpus (fuzz/corpus/<format>/). Prints the executions per fuzzer and exits
# non-zero if any of them finds a crash, sanitizer report, leak, timeout or oversized allocation;
# the reproducer is kept in $BUILD/fuzz-findings/.
#   usage: fuzz/run-fuzzers.sh [SECONDS]      (MANIKIN_FUZZ_BUILD_DIR overrides build-fuzz/)
set -eu
seconds=${1:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${MANIKIN_FUZZ_BUILD_DIR:-$root/build-fuzz}
fuzzers="obj ply stl off target model landmarks"

CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DMANIKIN_BUILD_FUZZERS=ON -DMANIKIN_BUILD_TESTS=OFF \
  -DMANIKIN_BUILD_BENCHMARKS=OFF -DMANIKIN_SPARSE_BACKEND=EIGEN >/dev/null
targets=""
for f in $fuzzers; do targets="$targets ${f}_fuzzer"; done
# shellcheck disable=SC2086
cmake --build "$build" -j2 --target $targets >/dev/null

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
findings="$build/fuzz-findings"
status=0
for f in $fuzzers; do
  mkdir -p "$work/$f" "$work/$f-out"
  cp "$root/fuzz/corpus/$f/"* "$work/$f/"
  log="$work/$f.log"
  # Inputs are small, so any single allocation above 64 MB means a count was trusted.
  if "$build/fuzz/${f}_fuzzer" -max_total_time="$seconds" -timeout=10 -malloc_limit_mb=64 -rss_limit_mb=2048 \
       -print_final_stats=1 -artifact_prefix="$work/$f-out/" "$work/$f" >"$log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "${f}_fuzzer: ok, $runs executions in ${seconds} s, corpus $(find "$work/$f" -type f | wc -l) inputs"
  else
    echo "${f}_fuzzer: FINDING"
    tail -n 40 "$log"
    mkdir -p "$findings"
    cp "$work/$f-out/"* "$findings/" 2>/dev/null || true
    status=1
  fi
done
[ "$status" -eq 0 ] || echo "reproducers: $findings"
exit "$status"
