#!/usr/bin/env bash
# LAMMPS side by side: the three speed rows of the LAMMPS peer's 'run_all.sh C' stage (4000 and 32000 soft
# spheres at p* = 1, 125 rigid 26-sphere cubes at p* = 20; 1 and 2 MPI ranks) against fillerpack_bench on
# the matching scenes (tools/bench/scenes/spheres4000, spheres32000, cubes125; 1 and 2 threads), and the
# 10:1 binary mixture of tools/bench/peer_decks/in.binary10to1 (neighbor multi) against binary10to1.scene.
#
# Usage: tools/bench/side_by_side.sh --lammps-peer DIR [--out DIR] [--build DIR] [--repeat N] [--quick]
#   --lammps-peer DIR  the peer deck folder (README.md, run_all.sh, in.spheres, in.cubes, src/), or
#                      $FPK_LAMMPS_PEER; it is copied to a temporary folder first (it may be read-only)
#   --out DIR          where side_by_side.md and side_by_side.csv go (default tools/bench/results/MACHINE)
#   --build DIR        fillerpack's build directory (default $FPK_BUILD, else build/ under the repository root)
#   --repeat N         N rounds (default 1); each round runs every LAMMPS deck and then the same fillerpack
#                      scene right after it, so that a machine whose speed drifts slows both alike; the table
#                      keeps the best round of each side (the least disturbed) and the CSV every round
#   --quick            a tenth of the steps on both sides: checks the plumbing, measures nothing
#   --only SCENE       only this row (spheres4000, spheres32000, cubes125 or binary10to1)
# Needs the Debian packages lammps and liblammps-dev (apt-get install -y lammps liblammps-dev).
# One round takes about 7 minutes for LAMMPS plus 2 for fillerpack; run it on an otherwise idle machine.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench_common.sh"

usage() { sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; }

peer="${FPK_LAMMPS_PEER:-}" out="" build="" quick=0 repeat=1 only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --lammps-peer) [ $# -ge 2 ] || die "--lammps-peer needs a directory"; peer="$2"; shift ;;
    --out) [ $# -ge 2 ] || die "--out needs a directory"; out="$2"; shift ;;
    --build) [ $# -ge 2 ] || die "--build needs a directory"; build="$2"; shift ;;
    --repeat) [ $# -ge 2 ] || die "--repeat needs a count"; repeat="$2"; shift
      [[ "$repeat" =~ ^[1-9][0-9]*$ ]] || die "--repeat: '$repeat' is not a positive whole number" ;;
    --quick) quick=1 ;;
    --only) [ $# -ge 2 ] || die "--only needs a scene"; only="$2"; shift ;;
    -h|--help) usage; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
  shift
done
[ -n "$peer" ] || die "give the LAMMPS peer folder: --lammps-peer DIR (or set FPK_LAMMPS_PEER)"
[ -f "$peer/run_all.sh" ] && [ -f "$peer/in.spheres" ] && [ -f "$peer/in.cubes" ] ||
  die "'$peer' does not look like the LAMMPS peer folder (no run_all.sh, in.spheres, in.cubes)"
missing=""
for p in lammps liblammps-dev; do
  dpkg-query -W -f '${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing="$missing $p"
done
[ -z "$missing" ] || die "missing Debian package(s):$missing; install them with: apt-get install -y lammps liblammps-dev"
command -v mpirun > /dev/null || die "mpirun not found (it comes with liblammps-dev's MPI: apt-get install -y lammps liblammps-dev)"

bench=$(find_bench_binary "$(resolve_build_dir "$build")")
label=$(machine_label)
[ -n "$out" ] || out="$FPK_BENCH_DIR/results/$label"
[ $quick = 0 ] || [ "$out" != "$FPK_BENCH_DIR/results/$label" ] || out="$out/quick"
mkdir -p "$out"

work=$(mktemp -d -t fpk-lammps-peer.XXXXXX)
trap 'rm -rf "$work"' EXIT
cp -r "$peer/." "$work/"
cp -r "$FPK_BENCH_DIR/peer_decks/." "$work/"  # decks of rows the peer folder does not have
chmod -R u+w "$work"
rm -rf "$work/runs" "$work/build"

load_before=$(load_average)
version=$(source_version "$bench")  # before the run: the tree may change while it runs
started=$(date -u '+%Y-%m-%d %H:%M UTC')
# "Large-scale Atomic/Molecular Massively Parallel Simulator - 29 Sep 2021 - Update 2" -> "29 Sep 2021 - Update 2"
lammps_version=$( (lmp -h 2>/dev/null || true) | sed -n 's/.*Massively Parallel Simulator - /LAMMPS /p' | head -n 1)
lammps_package=$(dpkg-query -W -f '${Version}' lammps)

echo "building the peer's lmp_dpd (./run_all.sh build)" >&2
(cd "$work" && ./run_all.sh build > build.out 2>&1) || { cat "$work/build.out" >&2; die "the peer's build failed"; }

# The decks and -var values of the peer's C stage (run_all.sh C), or a tenth of the steps with --quick.
lammps_vars() {  # RUN -> the deck and its -var arguments
  case "$1:$quick" in
    C_spheres4000:0) echo "in.spheres -var pstar 1 -var ncell 10 -var nequil 10000 -var nprod 25000 -var nthermo 1000 -var seed 4001" ;;
    C_spheres32000:0) echo "in.spheres -var pstar 1 -var ncell 20 -var nequil 6000 -var nprod 3000 -var nthermo 500 -var seed 4002" ;;
    C_cubes:0) echo "in.cubes -var pstar 20 -var nequil 20000 -var nprod 30000 -var nthermo 1000 -var seed 4003" ;;
    C_spheres4000:1) echo "in.spheres -var pstar 1 -var ncell 10 -var nequil 1000 -var nprod 2500 -var nthermo 100 -var seed 4001" ;;
    C_spheres32000:1) echo "in.spheres -var pstar 1 -var ncell 20 -var nequil 600 -var nprod 300 -var nthermo 50 -var seed 4002" ;;
    C_cubes:1) echo "in.cubes -var pstar 20 -var nequil 2000 -var nprod 3000 -var nthermo 100 -var seed 4003" ;;
    C_binary10to1:0) echo "in.binary10to1 -var nequil 2000 -var nprod 2000 -var nthermo 100 -var seed 4010" ;;
    C_binary10to1:1) echo "in.binary10to1 -var nequil 200 -var nprod 200 -var nthermo 20 -var seed 4010" ;;
  esac
}
run_lammps() {  # RUN NP LOG
  local run=build/lmp_dpd deck vars
  [ "$2" = 2 ] && run="mpirun -np 2 --allow-run-as-root --oversubscribe build/lmp_dpd"
  read -r deck vars <<< "$(lammps_vars "$1")"
  (cd "$work" && OMP_NUM_THREADS=1 $run -in "$deck" -log "$3" -screen none $vars) > "$work/lammps.out" 2>&1 ||
    { cat "$work/lammps.out" >&2; die "LAMMPS failed on $1 with $2 rank(s)"; }
}

# "Loop time of 44.53 on 1 procs for 25000 steps with 4000 atoms" of the timed (last) run of a log, and the
# mean v_xi of that run's thermo lines: "SECONDS RANKS STEPS ATOMS XI".
lammps_row() {
  awk '
    /^Step / { for (i = 1; i <= NF; i++) if ($i == "v_xi") c = i; n = 0; s = 0; inblock = 1; next }
    /^Loop time of/ { secs = $4; ranks = $6; steps = $9; atoms = $12; xi = n ? s / n : 0; inblock = 0; next }
    inblock && c && $1 ~ /^[0-9]+$/ && NF >= c { s += $c; n++ }
    END { if (secs == "") exit 1; printf "%s %s %s %s %.4f\n", secs, ranks, steps, atoms, xi }' "$1"
}

# fillerpack's side: warmup and steps from the same plan as run_all.sh.
mode=full; [ $quick = 1 ] && mode=quick
csv="$out/side_by_side.csv"
rounds="$work/rounds.csv"
header="round,scene,lammps_run,parallel,spheres,lammps_steps,lammps_loop_s,lammps_sphere_steps_per_s,lammps_xi,fillerpack_steps,fillerpack_wall_s,fillerpack_sphere_steps_per_s,fillerpack_xi,ratio"
echo "$header" > "$rounds"
mkdir -p "$work/runs"
for round in $(seq 1 "$repeat"); do
  for pair in spheres4000:C_spheres4000 spheres32000:C_spheres32000 cubes125:C_cubes binary10to1:C_binary10to1; do
    scene=${pair%%:*} run=${pair#*:}
    [ -z "$only" ] || [ "$only" = "$scene" ] || continue
    read -r warmup steps <<< "$(plan_of "$scene" "$mode")"
    for np in 1 2; do
      log="runs/${run}_np${np}_round$round.log"
      echo "round $round/$repeat: LAMMPS $run on $np rank(s), then fillerpack $scene on $np thread(s)" >&2
      run_lammps "$run" "$np" "$log"
      row=$(lammps_row "$work/$log") || die "no 'Loop time' line in the LAMMPS log $log"
      read -r l_secs l_ranks l_steps l_atoms l_xi <<< "$row"
      f=$(cd "$FPK_BENCH_DIR/scenes" && "$bench" "$scene.scene" --threads "$np" --warmup "$warmup" --steps "$steps" --csv)
      f_spheres=$(echo "$f" | cut -d, -f3) f_steps=$(echo "$f" | cut -d, -f7) f_wall=$(echo "$f" | cut -d, -f8)
      f_rate=$(echo "$f" | cut -d, -f10) f_xi=$(echo "$f" | cut -d, -f18)
      [ "$f_spheres" = "$l_atoms" ] || echo "note: $scene has $f_spheres spheres, the peer's $run $l_atoms atoms" >&2
      awk -v k="$round" -v s="$scene" -v r="${run}_np$np" -v np="$l_ranks" -v n="$l_atoms" -v ls="$l_steps" \
          -v lt="$l_secs" -v lx="$l_xi" -v fs="$f_steps" -v fw="$f_wall" -v fr="$f_rate" -v fx="$f_xi" 'BEGIN {
        lr = n * ls / lt
        printf "%s,%s,%s,%s,%s,%s,%s,%.4g,%s,%s,%s,%s,%s,%.3f\n", k, s, r, np, n, ls, lt, lr, lx, fs, fw, fr, fx, fr / lr }' >> "$rounds"
    done
  done
done
cp "$rounds" "$csv"
load_after=$(load_average)

md="$out/side_by_side.md"
{
  echo "# fillerpack against LAMMPS, side by side$([ $quick = 1 ] && echo ' (QUICK run: a tenth of the steps, not a measurement)')"
  echo
  echo "- date: $started"
  echo "- machine: $(cpu_model), $(nproc) logical CPUs (nproc), label $label"
  echo "- load average (1, 5, 15 min): $load_before before, $load_after after"
  echo "- LAMMPS: ${lammps_version:-unknown version} (Debian package lammps $lammps_package) with the peer's lmp_dpd driver; OMP_NUM_THREADS=1, 2 ranks by mpirun"
  echo "- fillerpack: $version; fillerpack_bench, 2 = two threads in one process"
  echo
  echo "LAMMPS: the timed (second) run of each deck of the peer's C stage (the same decks and -var values),"
  echo "sphere-steps/s = atoms x steps / Loop time. fillerpack: the same model on tools/bench/scenes/ (warmup untimed,"
  echo "then the timed steps), run right after the LAMMPS deck in each of $repeat round(s). Each side's figure is its best"
  echo "round; ratio = best fillerpack / best LAMMPS; the rounds' own ratios are in the last column (and in"
  echo "side_by_side.csv). xi: the mean packing fraction of the LAMMPS timed run and fillerpack's at its end (best rounds)."
  echo
  echo "| scene | ranks / threads | spheres | LAMMPS sphere-steps/s | fillerpack sphere-steps/s | ratio | ratio >= 3 | LAMMPS xi | fillerpack xi | LAMMPS steps, s | fillerpack steps, s | ratio in each round |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
  awk -F, 'NR > 1 {
      key = $2 "," $4
      if (!(key in seen)) { seen[key] = 1; order[++nk] = key; scene[key] = $2; np[key] = $4; n[key] = $5 }
      if ($8 + 0 > l[key] + 0) { l[key] = $8; lxi[key] = $9; lsteps[key] = $6; ls[key] = $7 }
      if ($12 + 0 > f[key] + 0) { f[key] = $12; fxi[key] = $13; fsteps[key] = $10; fs[key] = $11 }
      each[key] = each[key] (each[key] == "" ? "" : ", ") sprintf("%.2f", $14)
    }
    END { for (k = 1; k <= nk; k++) { key = order[k]; r = f[key] / l[key]
      printf "| %s | %s | %s | %.3g | %.3g | %.2f | %s | %.4f | %.4f | %s in %.2f s | %s in %.2f s | %s |\n",
        scene[key], np[key], n[key], l[key], f[key], r, (r >= 3 ? "yes" : "no"), lxi[key], fxi[key],
        lsteps[key], ls[key], fsteps[key], fs[key], each[key] } }' "$csv"
} > "$md"
cat "$md"
echo "wrote $md and $csv" >&2
