#!/bin/sh
# Study 2 of docs/studies.md, from the repository root, after building the CLI (build/tools/fillerpack):
#   sh docs/data/run_study2.sh [OUTDIR]      (default build/studies; resumable: rerun the same line)
# 1. the d/l sweep of 125 cubes + 125 spheres at p* = 20 (d/l = 2 stops at step 344 in this scene: the
#    compression overshoots below twice the cutoff; the sweep then reports the point failed and goes on);
# 2. the pure-sphere reference at the same p*; 3. d/l = 2 again from a denser lattice start (box 45 l).
# The pure-cube reference is study 1's p* = 20 point (docs/data/study1_cubes125.scene).
FPK=${FPK:-build/tools/fillerpack}
OUT=${1:-build/studies}
mkdir -p "$OUT"
nice -n 19 "$FPK" sweep docs/data/study2_cube_sphere_mix.scene --param d/l \
  --values 0.3,0.5,0.75,1,1.25,1.5,2 --jobs 1 --threads 1 -o "$OUT/study2" --resume
nice -n 19 "$FPK" sweep docs/data/study2_pure_spheres.scene --param seed --values 804 \
  --jobs 1 --threads 1 -o "$OUT/study2_pure_spheres" --resume
nice -n 19 "$FPK" sweep docs/data/study2_cube_sphere_mix_d2.scene --param d/l --values 2 \
  --jobs 1 --threads 1 -o "$OUT/study2_d2" --resume
