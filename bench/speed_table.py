#!/usr/bin/env python3
"""The issue 20 speed figures of two builds, run in interleaved pairs (docs/speed.md).

usage: bench/speed_table.py BEFORE_BENCH_DIR AFTER_BENCH_DIR [PAIRS] [--model FILE]

Each directory holds the benchmark programs of one build (build/bench of a worktree). The
pairs alternate the two builds and swap their order every pair, so that the machine's drift
(up to 1.5x within minutes) hits both alike. Printed per benchmark: each build's run medians
(CPU time), their median, and the median of the per-pair ratios after / before. Then
model_open_bench of the after build runs 10 fresh processes against the before build's.
"""
import os
import re
import statistics
import subprocess
import sys

BENCHES = [
    ("synth_bench", "Synthesize(Iic|LinearBlendBaseline)/"),
    ("iic_bench", "DecodeWarm/[01]$"),
    ("spectrum_bench", "MdsSliced/k:(100|500)/s:0/tol:0/"),
]
MEDIAN = re.compile(r"^(BM_\S+)_median\s+\S+ \S+\s+(\S+) (ms|us|s)\b")
SCALE = {"us": 1e-3, "ms": 1.0, "s": 1e3}


def run_medians(binary, pattern):
    """{benchmark name: CPU ms} of one run of 3 repetitions."""
    out = subprocess.run([binary, "--benchmark_filter=" + pattern, "--benchmark_repetitions=3",
                          "--benchmark_report_aggregates_only=true"],
                         check=True, capture_output=True, text=True).stdout
    found = {}
    for line in out.splitlines():
        m = MEDIAN.match(line)
        if m:
            found[m.group(1)] = float(m.group(2)) * SCALE[m.group(3)]
    if not found:
        sys.exit(f"{binary}: no benchmark matched {pattern!r}")
    return found


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--model")]
    model = next((a.split("=", 1)[1] for a in sys.argv[1:] if a.startswith("--model=")), None)
    if len(args) < 2:
        sys.exit(__doc__)
    dirs = {"before": args[0], "after": args[1]}
    pairs = int(args[2]) if len(args) > 2 else 5
    for d in dirs.values():
        for name, _ in BENCHES + [("model_open_bench", "")]:
            if not os.access(os.path.join(d, name), os.X_OK):
                sys.exit(f"{d}: no executable {name}")
    runs = {}  # (build, benchmark) -> [ms per pair]
    for p in range(pairs):
        order = ["before", "after"] if p % 2 == 0 else ["after", "before"]
        for name, pattern in BENCHES:
            for build in order:
                for bench, ms in run_medians(os.path.join(dirs[build], name), pattern).items():
                    runs.setdefault((build, bench), []).append(ms)
        print(f"pair {p + 1} of {pairs} done", file=sys.stderr)
    benches = sorted({b for _, b in runs})
    print("| benchmark | before: runs | median | after: runs | median | ratio per pair |")
    print("|---|---|---:|---|---:|---:|")
    for b in benches:
        before, after = runs.get(("before", b), []), runs.get(("after", b), [])
        if len(before) != len(after) or not before:
            continue
        ratio = statistics.median(a / x for a, x in zip(after, before))
        fmt = lambda v: ", ".join(f"{x:.3g}" for x in v)
        print(f"| {b} | {fmt(before)} | {statistics.median(before):.3g} ms | {fmt(after)} | "
              f"{statistics.median(after):.3g} ms | {ratio:.3f} |")
    for build in ("before", "after"):
        small, large = runs.get((build, "BM_DecodeWarm/0"), []), runs.get((build, "BM_DecodeWarm/1"), [])
        if small and len(small) == len(large):
            growth = [l / s for s, l in zip(small, large)]
            print(f"decode growth 1x -> 4x, {build}: " + ", ".join(f"{g:.2f}" for g in growth) +
                  f" (median {statistics.median(growth):.2f})")
    open_cmd = [os.path.join(dirs["after"], "model_open_bench"), "--processes", "10", "--baseline",
                os.path.join(dirs["before"], "model_open_bench")]
    if model:
        open_cmd += ["--model", model]
    print(subprocess.run(open_cmd, check=True, capture_output=True, text=True).stdout.split("\n\n", 1)[-1])


if __name__ == "__main__":
    main()
