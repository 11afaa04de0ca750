#!/bin/sh
# Study 3 of docs/studies.md, from the repository root, after building the CLI (build/tools/fillerpack):
#   sh docs/data/run_study3.sh [OUTDIR]     (default build/studies; the run resumes if interrupted)
# Runs the demixing scene (216 cubes + 216 spheres, d/l = 1.25, p* = 20) with a trajectory frame every 1000
# steps, then analyses the early frames (steps 5000..15000, after the compression) and the late ones (the
# second half, steps 31000..60000) with fillerpack analyze, at the RDFs' own first minima and at one common
# contact distance RC (default 5.2 l, between the like and unlike first minima of study 2 at d/l = 1.25: 4.9 to 5.4 l), and plots both RDFs.
set -e
FPK=${FPK:-build/tools/fillerpack}
OUT=${1:-build/studies}/study3
RC=${RC:-5.2}
S=docs/data/study3_demixing.scene
mkdir -p "$OUT"
if [ ! -f "$OUT/run.done" ]; then
  R=""; [ -f "$OUT/run.ckpt" ] && R=--resume
  nice -n 19 "$FPK" run $S -o "$OUT/run" --threads 1 --trajectory-every 1000 $R > "$OUT/run.log" 2>&1
  touch "$OUT/run.done"
fi
# early frames: the first 16 frames (steps 0..15000) of the trajectory, of which the first 5 are skipped
N=$(head -1 "$OUT/run.xyz")
head -n $((16 * (N + 2))) "$OUT/run.xyz" > "$OUT/early.xyz"
RMAX=${RMAX:-12}
nice -n 19 "$FPK" analyze $S "$OUT/early.xyz" --skip 5 --rmax $RMAX --out "$OUT/early" > "$OUT/early.txt"
nice -n 19 "$FPK" analyze $S "$OUT/run.xyz" --skip 31 --rmax $RMAX --out "$OUT/late" > "$OUT/late.txt"
nice -n 19 "$FPK" analyze $S "$OUT/early.xyz" --skip 5 --rmax $RMAX --contact $RC --out "$OUT/early_rc" > "$OUT/early_rc.txt"
nice -n 19 "$FPK" analyze $S "$OUT/run.xyz" --skip 31 --rmax $RMAX --contact $RC --out "$OUT/late_rc" > "$OUT/late_rc.txt"
/usr/bin/python3 tools/plot/plot_analysis.py "$OUT/early"
/usr/bin/python3 tools/plot/plot_analysis.py "$OUT/late"
/usr/bin/python3 docs/data/plot_studies.py rdf2 "$OUT/early_rdf.csv" "$OUT/late_rdf.csv" "$OUT/rdf_early_late.png"
