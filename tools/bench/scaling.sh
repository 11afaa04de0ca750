#!/usr/bin/env bash
# The cost per sphere-step from 4000 to 10^6 spheres (docs/performance.md, "Cost against N"): spheres4000,
# spheres32000 and spheres1M timed by fillerpack_scaling in interleaved rounds, on 1 and 2 threads; then two
# threads against one on spheres32000, the one-thread runs pinned to each CPU in turn, in the same rounds
# (the parallel efficiency). Writes tools/bench/results/<machine>/scaling.md. About 9 minutes on 2 cores; run
# it on an otherwise idle machine. The one-thread runs are pinned (taskset, where there is one): the two vCPUs
# of the machine these results come from differ in speed from minute to minute, and a process moved between
# them mid-round blurs that round.
#
# Usage: tools/bench/scaling.sh [--rounds R] [--build DIR] [--out DIR]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench_common.sh"
rounds=8 build="" out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) [ $# -ge 2 ] && [[ "$2" =~ ^([2-9]|[1-9][0-9]+)$ ]] || die "--rounds needs a count >= 2"; rounds="$2"; shift ;;
    --build) [ $# -ge 2 ] || die "--build needs a directory"; build="$2"; shift ;;
    --out) [ $# -ge 2 ] || die "--out needs a directory"; out="$2"; shift ;;
    -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
  shift
done
dir=$(resolve_build_dir "$build")
bin="$dir/tools/bench/fillerpack_scaling"
[ -x "$bin" ] || die "'$bin' is missing: build it with 'cmake --build $dir --target fillerpack_scaling'"
[ -n "$out" ] || out="$FPK_BENCH_DIR/results/$(machine_label)"
mkdir -p "$out"
md="$out/scaling.md"
# Warmups as in bench_common.sh's plan: the lattice of spheres4000 and spheres32000 melts and equilibrates;
# spheres1M starts at random at their equilibrium packing fraction.
warmup() { plan_of "$1" full | cut -d' ' -f1; }
{
  echo "# Cost per sphere-step against N ($(machine_label))"
  echo
  echo "- started $(date -u '+%Y-%m-%d %H:%M UTC'), load average $(load_average)"
  echo "- $(source_version "$bin" | sed 's/fillerpack_bench/fillerpack_scaling/')"
  echo "- machine: $(cpu_model), $(nproc) logical CPUs (nproc)"
  echo "- tools/bench/scaling.sh --rounds $rounds"
  echo
  cpus=()
  while read -r cpu; do cpus+=("$cpu"); done < <(allowed_cpus)
  for t in 1 2; do
    pin=()
    if [ "$t" = 1 ] && [ "${#cpus[@]}" -ge 1 ]; then
      cpu=${cpus[0]}  # the first CPU this shell may run on
      pin=(taskset -c "$cpu")
      echo "- one thread: pinned to CPU $cpu (taskset -c $cpu)"
      echo
    fi
    echo '```'
    (cd "$FPK_BENCH_DIR/scenes" && "${pin[@]}" "$bin" --threads "$t" --rounds "$rounds" --round-seconds 3 \
      --warmup "$(warmup spheres4000)" spheres4000.scene --warmup "$(warmup spheres32000)" spheres32000.scene \
      --warmup "$(warmup spheres1M)" spheres1M.scene)
    echo '```'
    echo
  done
  if [ "${#cpus[@]}" -ge 2 ]; then  # two threads against one on each of the first two CPUs
    echo "- two threads against one thread on CPU ${cpus[0]} and on CPU ${cpus[1]}, interleaved:"
    echo
    echo '```'
    (cd "$FPK_BENCH_DIR/scenes" && "$bin" --rounds $((2 * rounds)) --round-seconds 1 \
      --warmup "$(warmup spheres32000)" --threads 2 spheres32000.scene \
      --threads 1 --cpu "${cpus[0]}" spheres32000.scene --cpu "${cpus[1]}" spheres32000.scene)
    echo '```'
  fi
} > "$md.tmp"
mv "$md.tmp" "$md"
echo "wrote $md" >&2
