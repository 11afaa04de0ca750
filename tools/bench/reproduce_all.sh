#!/usr/bin/env bash
# Everything docs/performance.md reports, in one command: builds (Release), installs what it needs, then runs
# the benchmark scenes (run_all.sh), the LAMMPS side by side (side_by_side.sh), the cost against N (scaling.sh)
# and the dt sweeps
# (dt_sweep.py, the three of tools/bench/results/dt_sweep/README.md). About 15 + 10 + 6 + 20 minutes on 2 cores;
# run it on an otherwise idle machine.
#
# Usage: tools/bench/reproduce_all.sh --lammps-peer DIR [--work DIR]
#   --lammps-peer DIR  the LAMMPS peer decks (see side_by_side.sh), or $FPK_LAMMPS_PEER
#   --work DIR         where the dt sweeps keep their runs (default: a new temporary folder)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
peer="${FPK_LAMMPS_PEER:-}" work=""
while [ $# -gt 0 ]; do
  case "$1" in
    --lammps-peer) [ $# -ge 2 ] || { echo "reproduce_all.sh: --lammps-peer needs a directory" >&2; exit 2; }; peer="$2"; shift ;;
    --work) [ $# -ge 2 ] || { echo "reproduce_all.sh: --work needs a directory" >&2; exit 2; }; work="$2"; shift ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "reproduce_all.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$peer" ] || { echo "reproduce_all.sh: give --lammps-peer DIR (the LAMMPS peer decks)" >&2; exit 2; }
[ -n "$work" ] || work="$(mktemp -d)"
cd "$root"
apt-get update && apt-get install -y --no-install-recommends g++ cmake make lammps liblammps-dev python3-matplotlib python3-numpy
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2 --target fillerpack_cli fillerpack_bench fillerpack_scaling
tools/bench/run_all.sh --build build --repeat 2
tools/bench/side_by_side.sh --lammps-peer "$peer" --build build --repeat 2
tools/bench/scaling.sh --build build
/usr/bin/python3 tools/bench/dt_sweep.py --build build --scene examples/cubes125.scene --work "$work/cubes"
/usr/bin/python3 tools/bench/dt_sweep.py --build build --scene examples/cubes125.scene --label cubes125_large_dt \
  --dts 0.03,0.04,0.05,0.06,0.08 --initial-state "$work/cubes/equil.ckpt" --seed 901 --work "$work/cubes_large"
/usr/bin/python3 tools/bench/dt_sweep.py --build build --scene examples/validation_monodisperse.scene \
  --label fluid4000 --time 20 --discard 2 --equil-time 20 --work "$work/fluid"
echo "results: tools/bench/results/ (tables, plots); docs/performance.md explains them"
