#!/usr/bin/env python3
"""Would the adjuster bring percentile manikins' completed items onto their conditional means?

For each manikin of a `manikin family percentile` summary.csv, runs `manikin adjust` on its body
with every completed item's conditional mean (the summary's targets; weight left free, the
adjuster's thesis tape has no gender density) and the percentile items as targets, and prints
how many completed items are within their ISO 20685 limit of the conditional mean before and
after, whether the adjuster reached its request (crossings included), and the CPU time.

usage: bench/percentile_adjust_eval.py DIR [--manikin CLI] [--tolerance FRACTION] [NAME ...]
  DIR: the --out-dir of `manikin family percentile` (docs/families.md)
"""
import argparse
import csv
import json
import os
import resource
import subprocess
import sys

NOT_COMPLETED = ("weight", "gender", "age")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("names", nargs="*", help="manikins to adjust (default: all)")
    ap.add_argument("--manikin", default="build/bin/manikin")
    ap.add_argument("--tolerance", default="0.25", help="adjust's target tolerance, a fraction of the ISO limit")
    a = ap.parse_args()
    rows = list(csv.DictReader(open(os.path.join(a.dir, "summary.csv"))))
    if not rows:
        sys.exit("no manikins in summary.csv")
    ids = [k[: -len("_target")] for k in rows[0] if k.endswith("_target")]
    totals = [0, 0, 0]
    for r in rows:
        if a.names and r["manikin"] not in a.names:
            continue
        out = os.path.join(a.dir, r["manikin"] + "-adjusted.obj")
        args = [a.manikin, "adjust", r["file"], "--table", "thesis", "--allow-partial", "--json",
                "--tolerance", a.tolerance, "--free", "weight", "-o", out]
        for i in ids:
            if i != "weight" and r[i + "_target"] != "":
                args += ["--" + i.replace("_", "-"), r[i + "_target"]]
        t0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        p = subprocess.run(args, capture_output=True, text=True)
        t1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = t1.ru_utime - t0.ru_utime + t1.ru_stime - t0.ru_stime
        if not p.stdout.strip().startswith("{"):
            print(f"{r['manikin']}: adjust failed: {p.stderr.strip()[-300:]}")
            continue
        j = json.loads(p.stdout)
        before = after = n = 0
        for it in j["items"]:
            # Completed items: those with an ISO limit that the percentile request did not give.
            if it["id"] in NOT_COMPLETED or it["id"] == "stature" or it["target"] is None or not it["tolerance"]:
                continue
            limit = it["tolerance"] / float(a.tolerance)
            n += 1
            before += abs(it["before"] - it["target"]) <= limit
            after += abs(it["after"] - it["target"]) <= limit
        totals = [totals[0] + before, totals[1] + after, totals[2] + n]
        print(f"{r['manikin']}: completed items within ISO of the conditional mean {before}/{n} -> {after}/{n}; "
              f"reached {j['reached']}, {j['iterations']} steps, largest move {j['max_displacement_mm']:.1f} mm, "
              f"{j['intersections_introduced']} crossing triangle pairs; CPU {cpu:.2f} s", flush=True)
    print(f"all: {totals[0]}/{totals[2]} -> {totals[1]}/{totals[2]} within ISO")


if __name__ == "__main__":
    main()
