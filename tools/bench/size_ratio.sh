#!/usr/bin/env bash
# Broad size ratios against the monodisperse fluid, two builds interleaved: what a sphere-step costs in the
# polydisperse bench scenes (binary10to1, lognormal05) relative to spheres4000 and spheres32000 at the same
# p* = 1, on one and two threads, before and after a change.
#
#   tools/bench/size_ratio.sh BASE_BENCH NEW_BENCH [ROUNDS] [OUT_PREFIX]
#
# Each round runs every scene on 1 and 2 threads with 300 warm-up steps, base and new back to back, the order
# swapped every round. binary20to1 is not run: it stops at the 8192-neighbour limit (see its header).
# Writes OUT_PREFIX.csv (default size_ratio: one fillerpack_bench CSV row per run, the round first) and prints
# a markdown table: per scene, thread count and build the median sphere-steps/s, its ratio to spheres4000's and
# spheres32000's median (same build and threads; > 1 means more costly per sphere-step), pair and neighbour
# us/step and the peak bytes per sphere.
set -euo pipefail
source "$(dirname "$0")/bench_common.sh"
[ $# -ge 2 ] || die "usage: size_ratio.sh BASE_BENCH NEW_BENCH [ROUNDS] [OUT_PREFIX]"
base=$1 new=$2 rounds=${3:-3} out=${4:-size_ratio}
interleaved_rounds "$base" "$new" "$rounds" "$out.csv" spheres4000:3000 spheres32000:400 binary10to1:600 lognormal05:200
python3 - "$out.csv" <<'PY'
import collections, csv, statistics, sys
runs = collections.defaultdict(list)
for r in csv.DictReader(open(sys.argv[1])):
    who, scene, threads = r["label"].split("-", 2)
    runs[(scene, threads, who)].append(r)
def med(rows, key):
    return statistics.median(float(r[key]) for r in rows)
print("| scene | threads | build | sphere-steps/s (median, range) | cost / spheres4000 | cost / spheres32000 | pair us/step | neighbour us/step | peak B/sphere |")
print("|---|---|---|---|---|---|---|---|---|")
for scene in ("spheres4000", "spheres32000", "binary10to1", "lognormal05"):
    for threads in ("t1", "t2"):
        for who in ("base", "new"):
            rows = runs[(scene, threads, who)]
            rate = med(rows, "sphere_steps_per_s")
            lo = min(float(r["sphere_steps_per_s"]) for r in rows)
            hi = max(float(r["sphere_steps_per_s"]) for r in rows)
            r4 = med(runs[("spheres4000", threads, who)], "sphere_steps_per_s") / rate
            r32 = med(runs[("spheres32000", threads, who)], "sphere_steps_per_s") / rate
            print(f"| {scene} | {threads[1:]} | {who} | {rate:.3g} ({lo:.3g}-{hi:.3g}) | {r4:.2f} | {r32:.2f} | "
                  f"{med(rows, 'pair_us_per_step'):.0f} | {med(rows, 'neighbour_us_per_step'):.0f} | "
                  f"{med(rows, 'peak_rss_B_per_sphere'):.0f} |")
PY
