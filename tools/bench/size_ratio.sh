#!/usr/bin/env bash
# Broad size ratios against the monodisperse fluid, two builds interleaved: what a sphere-step costs in the
# polydisperse bench scenes (binary10to1, binary20to1, lognormal05) relative to spheres4000 and spheres32000 at
# the same p* = 1, on one and two threads, before and after a change.
#
#   tools/bench/size_ratio.sh BASE_BENCH NEW_BENCH [ROUNDS] [OUT_PREFIX]
#
# The same build as BASE_BENCH and NEW_BENCH measures that build alone, its runs pooled (2 x ROUNDS per scene).
# Each round runs every scene on 1 and 2 threads with 300 warm-up steps, base and new back to back, the order
# swapped every round. Writes OUT_PREFIX.csv (default size_ratio: one fillerpack_bench CSV row per run, the
# round first) and prints a markdown table: per scene, thread count and build the best sphere-steps/s of the
# rounds (and the range), its ratio to spheres4000's and spheres32000's best (same build and threads; > 1 means
# more costly per sphere-step), the best run's pair and neighbour us/step, its peak bytes per sphere (VmHWM over
# the spheres), and the simulation's own bytes per sphere: the peak less that of the same build on smoke.scene
# (216 spheres: the program, its libraries and thread stacks, ~4.5 MiB, which no sphere adds to). Best,
# not median: a shared virtual machine runs some stretches ~1.4x slower than others (the same binary and scene,
# back to back), and the best of each scene is the run that met none of them.
set -euo pipefail
source "$(dirname "$0")/bench_common.sh"
[ $# -ge 2 ] || die "usage: size_ratio.sh BASE_BENCH NEW_BENCH [ROUNDS] [OUT_PREFIX]"
base=$1 new=$2 rounds=${3:-3} out=${4:-size_ratio}
interleaved_rounds "$base" "$new" "$rounds" "$out.csv" spheres4000:3000 spheres32000:400 binary10to1:600 lognormal05:200 binary20to1:200
for who in base new; do
  bin=$base; [ "$who" = new ] && bin=$new
  for threads in 1 2; do
    echo "0,$("$bin" "$FPK_BENCH_DIR/scenes/smoke.scene" --threads "$threads" --warmup 10 --steps 10 --label "$who-smoke-t$threads" --csv | tail -1)" >> "$out.csv"
  done
done
same=0; [ "$base" -ef "$new" ] && same=1  # one build given twice: its runs pooled, one row per scene
python3 - "$out.csv" "$same" <<'PY'
import collections, csv, sys
runs = collections.defaultdict(list)
same = sys.argv[2] == "1" 
for r in csv.DictReader(open(sys.argv[1])):
    who, scene, threads = r["label"].split("-", 2)
    runs[(scene, threads, "new" if same else who)].append(r)
def best(rows):
    return max(rows, key=lambda r: float(r["sphere_steps_per_s"]))
def own(row, threads, who):
    program = float(runs[("smoke", threads, who)][0]["peak_rss_MiB"])
    return (float(row["peak_rss_MiB"]) - program) * 1048576 / float(row["spheres"])
print("| scene | threads | build | sphere-steps/s (best, range) | cost / spheres4000 | cost / spheres32000 | pair us/step | neighbour us/step | peak B/sphere | own B/sphere |")
print("|---|---|---|---|---|---|---|---|---|---|")
for scene in ("spheres4000", "spheres32000", "binary10to1", "binary20to1", "lognormal05"):
    for threads in ("t1", "t2"):
        for who in (("new",) if same else ("base", "new")):
            rows = runs[(scene, threads, who)]
            top = best(rows)
            rate = float(top["sphere_steps_per_s"])
            lo = min(float(r["sphere_steps_per_s"]) for r in rows)
            hi = max(float(r["sphere_steps_per_s"]) for r in rows)
            r4 = float(best(runs[("spheres4000", threads, who)])["sphere_steps_per_s"]) / rate
            r32 = float(best(runs[("spheres32000", threads, who)])["sphere_steps_per_s"]) / rate
            print(f"| {scene} | {threads[1:]} | {who} | {rate:.3g} ({lo:.3g}-{hi:.3g}) | {r4:.2f} | {r32:.2f} | "
                  f"{float(top['pair_us_per_step']):.0f} | {float(top['neighbour_us_per_step']):.0f} | "
                  f"{float(top['peak_rss_B_per_sphere']):.0f} | {own(top, threads, who):.0f} |")
PY
