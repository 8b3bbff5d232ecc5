#!/bin/sh
# Builds the libFuzzer targets and runs each for SECONDS (default 60) on a temporary copy of its
# seed corpus (fuzz/corpus/<name>/; the population seeds are written by the real writer,
# fuzz/population_seeds.cpp), as many at once as there are cores. Prints the executions per
# fuzzer and exits non-zero if any of them finds a crash, sanitizer report, leak, timeout or
# oversized allocation; the reproducer is kept in $BUILD/fuzz-findings/.
# The fuzzers are targets of the debug-asan build (build-asan/, configured here if missing), on
# the same ASan + UBSan library the sanitizer test stage runs (fuzz/CMakeLists.txt): CI builds
# the library once for both.
#   usage: fuzz/run-fuzzers.sh [SECONDS]      (MANIKIN_FUZZ_BUILD_DIR overrides build-asan/)
# Environment: MANIKIN_SHARED_DIR (default ../shared), for configuring.
set -eu
seconds=${1:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${MANIKIN_FUZZ_BUILD_DIR:-$root/build-asan}
fuzzers="obj ply stl off target model csv ansur population landmarks synth_request"
jobs=$(nproc 2>/dev/null || echo 2)

if [ ! -f "$build/CMakeCache.txt" ]; then
  shared=$(cd "${MANIKIN_SHARED_DIR:-$root/../shared}" && pwd)
  (cd "$root" && cmake --preset debug-asan -B "$build" -DMANIKIN_SHARED_DIR="$shared" >/dev/null)
fi
targets="population_seeds"
for f in $fuzzers; do targets="$targets ${f}_fuzzer"; done
# shellcheck disable=SC2086
cmake --build "$build" -j"$jobs" --target $targets >/dev/null

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
findings="$build/fuzz-findings"

# One fuzzer: its result line goes to $work/$f.result, its reproducers to $work/$f-out/.
run_one() {
  f=$1
  mkdir -p "$work/$f" "$work/$f-out"
  case $f in
    population) "$build/fuzz/population_seeds" "$work/$f" ;;
    *) cp "$root/fuzz/corpus/$f/"* "$work/$f/" ;;
  esac
  log="$work/$f.log"
  # Inputs are small, so any single allocation above 64 MB means a count was trusted; the
  # synthesis fuzzer opens the default model, whose sample basis is one larger block.
  malloc_limit=64 timeout=10
  [ "$f" = synth_request ] && malloc_limit=512 timeout=60
  if "$build/fuzz/${f}_fuzzer" -max_total_time="$seconds" -timeout=$timeout -malloc_limit_mb=$malloc_limit \
       -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/$f-out/" "$work/$f" >"$log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "${f}_fuzzer: ok, $runs executions in ${seconds} s, corpus $(find "$work/$f" -type f | wc -l) inputs" \
      >"$work/$f.result"
  else
    { echo "${f}_fuzzer: FINDING"; tail -n 40 "$log"; } >"$work/$f.result"
  fi
}

# $jobs at once (each fuzzer is one process on one core; all run equally long).
running=0
for f in $fuzzers; do
  run_one "$f" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait
    running=0
  fi
done
wait

status=0
for f in $fuzzers; do
  cat "$work/$f.result"
  if grep -q FINDING "$work/$f.result"; then
    mkdir -p "$findings"
    cp "$work/$f-out/"* "$findings/" 2>/dev/null || true
    status=1
  fi
done
[ "$status" -eq 0 ] || echo "reproducers: $findings"
exit "$status"
