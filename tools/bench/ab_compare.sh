#!/usr/bin/env bash
# Two builds of fillerpack_bench against each other, interleaved: did a change slow anything down?
#
#   tools/bench/ab_compare.sh BASE_BENCH NEW_BENCH [ROUNDS] [OUT_PREFIX]
#
# BASE_BENCH, NEW_BENCH: fillerpack_bench binaries (e.g. build-base/tools/bench/fillerpack_bench). Each round
# runs spheres4000 (3000 steps), spheres32000 (400) and cubes125 (3000) on one and two threads, 300 warm-up
# steps, base and new back to back, the order swapped every round so that a drifting machine favours neither.
# Writes OUT_PREFIX.csv (default ab_compare: one fillerpack_bench CSV row per run, the round first) and
# prints, per scene and thread count, the median steps/s of each and new / base with every round's ratio.
set -euo pipefail
source "$(dirname "$0")/bench_common.sh"
[ $# -ge 2 ] || die "usage: ab_compare.sh BASE_BENCH NEW_BENCH [ROUNDS] [OUT_PREFIX]"
base=$1 new=$2 rounds=${3:-5} out=${4:-ab_compare}
interleaved_rounds "$base" "$new" "$rounds" "$out.csv" spheres4000:3000 spheres32000:400 cubes125:3000
python3 - "$out.csv" <<'PY'
import collections, csv, statistics, sys
runs = collections.defaultdict(list)
for r in csv.DictReader(open(sys.argv[1])):
    who, scene, threads = r["label"].split("-", 2)
    runs[(scene, threads, who)].append(float(r["steps_per_s"]))
print("| scene | threads | base steps/s (median, range) | new steps/s (median, range) | new / base | per round |")
print("|---|---|---|---|---|---|")
for scene in ("spheres4000", "spheres32000", "cubes125"):
    for threads in ("t1", "t2"):
        b, n = runs[(scene, threads, "base")], runs[(scene, threads, "new")]
        print(f"| {scene} | {threads[1:]} | {statistics.median(b):.1f} ({min(b):.0f}-{max(b):.0f}) | "
              f"{statistics.median(n):.1f} ({min(n):.0f}-{max(n):.0f}) | {statistics.median(n) / statistics.median(b):.3f} | "
              + " ".join(f"{x / y:.3f}" for x, y in zip(n, b)) + " |")
PY
