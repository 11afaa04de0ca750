#!/usr/bin/env bash
# Times every benchmark scene with fillerpack_bench on 1 and 2 threads, one process per (scene, threads)
# so that each row's peak memory is that scene's alone, and writes DIR/fillerpack.csv and DIR/fillerpack.md.
#
# Usage: tools/bench/run_all.sh [--quick] [--threads "1 2"] [--scenes "NAME ..."] [--repeat N] [--out DIR] [--build DIR]
#   --quick          a few seconds per scene (a check that everything runs, not a measurement);
#                    skips the scenes marked '-' in bench_common.sh and writes to DIR/quick by default
#   --threads LIST   thread counts to time (default "1 2")
#   --scenes LIST    scene names from tools/bench/scenes/ (default: all in bench_common.sh's plan)
#   --repeat N       N rounds, each timing every scene and thread count once (interleaved, so that a slow
#                    stretch of the machine hits all rows alike); the table keeps each row's fastest round,
#                    DIR/fillerpack_rounds.csv every round (default 1)
#   --out DIR        where the results go (default tools/bench/results/MACHINE, MACHINE from the CPU
#                    model, family, model number and core count, e.g. amd-epyc-f25m1-2cpu)
#   --build DIR      the build directory (default $FPK_BUILD, else build/ under the repository root)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench_common.sh"

usage() { sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; }

quick=0 threads="1 2" scenes="" out="" build="" repeat=1
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --threads) [ $# -ge 2 ] || die "--threads needs a list such as \"1 2\""; threads="$2"; shift ;;
    --scenes) [ $# -ge 2 ] || die "--scenes needs a list of scene names"; scenes="$2"; shift ;;
    --repeat) [ $# -ge 2 ] && [[ "$2" =~ ^[1-9][0-9]*$ ]] || die "--repeat needs a round count >= 1"; repeat="$2"; shift ;;
    --out) [ $# -ge 2 ] || die "--out needs a directory"; out="$2"; shift ;;
    --build) [ $# -ge 2 ] || die "--build needs a directory"; build="$2"; shift ;;
    -h|--help) usage; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
  shift
done
for t in $threads; do
  [[ "$t" =~ ^[1-9][0-9]*$ ]] || die "--threads: '$t' is not a thread count"
done
[ -n "$threads" ] || die "--threads: empty list"

bench=$(find_bench_binary "$(resolve_build_dir "$build")")
mode=full; [ $quick = 1 ] && mode=quick
label=$(machine_label)
if [ -z "$out" ]; then
  out="$FPK_BENCH_DIR/results/$label"
  [ $quick = 1 ] && out="$out/quick"
fi
mkdir -p "$out"
[ -n "$scenes" ] || scenes=$(plan_scenes)

csv="$out/fillerpack.csv" md="$out/fillerpack.md" rounds_csv="$out/fillerpack_rounds.csv"
load_before=$(load_average)
version=$(source_version "$bench")  # before the run: the tree may change while it runs
started=$(date -u '+%Y-%m-%d %H:%M UTC')
"$bench" --csv-header > "$csv.tmp"
for round in $(seq 1 "$repeat"); do
[ "$repeat" -gt 1 ] && echo "round $round of $repeat" >&2
for name in $scenes; do
  scene="$FPK_BENCH_DIR/scenes/$name.scene"
  [ -f "$scene" ] || die "no scene tools/bench/scenes/$name.scene"
  plan=$(plan_of "$name" "$mode")
  [ "$plan" != "?" ] || die "scene '$name' has no warmup/steps in bench_common.sh's plan"
  if [ "$plan" = "-" ]; then
    echo "skipping $name in --quick mode (see bench_common.sh)" >&2
    continue
  fi
  read -r warmup steps <<< "$plan"
  for t in $threads; do
    echo "$name: $t thread(s), $warmup warmup + $steps timed steps" >&2
    # Run from the scenes folder so that nothing but the file name reaches the row.
    (cd "$FPK_BENCH_DIR/scenes" && "$bench" "$name.scene" --threads "$t" --warmup "$warmup" --steps "$steps" \
       --label "$name" --csv) >> "$csv.tmp"
    tail -n 1 "$csv.tmp" | awk -F, '{ printf "  %s steps/s, %s sphere-steps/s\n", $9, $10 }' >&2
  done
done
done
if [ "$repeat" -gt 1 ]; then
  cp "$csv.tmp" "$rounds_csv"
  # the fastest round of each (label, threads), in the order the rows first ran
  awk -F, 'NR == 1 { print; next }
           { k = $1 "," $5; if (!(k in best)) order[++n] = k; if (!(k in best) || $10 + 0 > speed[k]) { best[k] = $0; speed[k] = $10 + 0 } }
           END { for (i = 1; i <= n; ++i) print best[order[i]] }' "$csv.tmp" > "$csv"
  rm -f "$csv.tmp"
else
  mv "$csv.tmp" "$csv"
fi
load_after=$(load_average)

{
  echo "# fillerpack benchmarks ($mode run)"
  echo
  echo "- date: $started"
  echo "- machine: $(cpu_model), $(nproc) logical CPUs (nproc), label $label"
  echo "- load average (1, 5, 15 min): $load_before before, $load_after after"
  echo "- fillerpack: $version; tools/bench/run_all.sh$([ $quick = 1 ] && echo ' --quick') --threads \"$threads\" --repeat $repeat"
  [ $quick = 1 ] && echo "- QUICK run: too short to measure anything; only shows that every scene runs"
  echo
  [ "$repeat" -gt 1 ] && echo "Each row is the fastest of $repeat interleaved rounds (every round: fillerpack_rounds.csv)." && echo
  echo "Each row is one process: the scene's warmup steps untimed, then its timed steps. Microseconds per step"
  echo "are split by Simulation::phase_times() (integrator = the rest of the step); xi and T_trans are at the end;"
  echo "peak memory is the process's VmHWM. Scenes: tools/bench/scenes/, described in docs/performance.md."
  echo
  csv_to_markdown < "$csv"
} > "$md"
echo "wrote $csv and $md" >&2
