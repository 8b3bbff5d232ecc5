#!/bin/sh
# Binding overhead: the C benchmark and each binding's, in interleaved rounds (so that load from
# other work on the machine hits all of them alike), then the median of each figure over the
# rounds and the overhead against C.
#   bindings/bench/run-overhead.sh BUILD_DIR [ROUNDS=3] [SWEEPS=10000] [GENERATES=5]
set -eu
build=$(cd "$1" && pwd)
rounds=${2:-3} sweeps=${3:-10000} generates=${4:-5}
src=$(cd "$(dirname "$0")/../.." && pwd)
model=${MANIKIN_MODEL:-$src/models/default.mnk}
lib=$build/src
export LD_LIBRARY_PATH="$lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
r=1
while [ "$r" -le "$rounds" ]; do
  "$build/bindings/manikin_overhead_c" "$model" "$sweeps" "$generates" | tee -a "$log"
  mono "$build/bindings/csharp/Overhead.exe" "$model" "$sweeps" "$generates" | tee -a "$log"
  java -Djna.library.path="$lib" -cp "$build/bindings/java/manikin-overhead.jar:$build/bindings/java/manikin-0.1.0.jar:/usr/share/java/jna.jar" \
    manikin.Overhead "$model" "$sweeps" "$generates" | tee -a "$log"
  "$build/bindings/rust/target/release/examples/overhead" "$model" "$sweeps" "$generates" | tee -a "$log"
  r=$((r + 1))
done
echo
echo "medians over $rounds interleaved rounds ($sweeps sweeps over the body's items; generate: median of $generates"
echo "per round, the fastest single generate of all rounds, and the generating thread's CPU time)"
awk '
  { lang = $1; for (i = 2; i <= 5; ++i) { split($i, kv, "="); v[lang, kv[1], ++n[lang, kv[1]]] = kv[2] } langs[lang] = 1 }
  function least(lang, key,   m, i, x) {
    m = n[lang, key]; x = v[lang, key, 1]; for (i = 2; i <= m; ++i) if (v[lang, key, i] + 0 < x + 0) x = v[lang, key, i]
    return x
  }
  function median(lang, key,   m, i, j, t, a) {
    m = n[lang, key]; for (i = 1; i <= m; ++i) a[i] = v[lang, key, i]
    for (i = 1; i <= m; ++i) for (j = i + 1; j <= m; ++j) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
    return a[int((m + 1) / 2)]
  }
  END {
    ci = median("c", "items_us_per_sweep"); cg = median("c", "generate_ms_median"); cm = least("c", "generate_ms_min")
    cc = median("c", "generate_cpu_ms_median")
    printf "| language | items: us per sweep | vs C | generate: median ms | vs C | fastest ms | vs C | thread CPU ms | vs C |\n"
    printf "|---|---|---|---|---|---|---|---|---|\n"
    split("c csharp java rust", order, " ")
    for (k = 1; k <= 4; ++k) { l = order[k]; if (!(l in langs)) continue
      it = median(l, "items_us_per_sweep"); g = median(l, "generate_ms_median"); gm = least(l, "generate_ms_min")
      gc = median(l, "generate_cpu_ms_median")
      printf "| %s | %.2f | %.1fx | %.1f | %+.1f%% | %.1f | %+.1f%% | %.1f | %+.1f%% |\n", l, it, it / ci, g, 100 * (g - cg) / cg,
             gm, 100 * (gm - cm) / cm, gc, 100 * (gc - cc) / cc }
  }' "$log"
