# Helpers shared by the bench scripts (sourced, not run).
# Nothing here may write a path or host name of the machine into a result file: results are labelled by
# the CPU model and core count only (machine_label).

# The repository root, from this file's own location.
FPK_BENCH_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
FPK_ROOT="$(cd "$FPK_BENCH_DIR/../.." && pwd)"

die() { echo "$(basename "$0"): $*" >&2; exit 2; }

cpu_model() {
  local m
  m=$(grep -m1 '^model name' /proc/cpuinfo 2>/dev/null | sed 's/^[^:]*: *//') || true
  echo "${m:-unknown CPU}"
}

# "AMD EPYC" of family 25, model 1 on 2 cores -> "amd-epyc-f25m1-2cpu": what the results directory is called.
# Virtual machines often show a bare "AMD EPYC" for CPUs of different generations (family 25 is Zen 3 or 4, 26
# Zen 5), with and without AVX-512, so the family and model numbers are part of the name. The directory
# amd-epyc-2cpu holds the results of the family-26 machine from before they were.
machine_label() {
  local s family model
  s=$(cpu_model | tr '[:upper:]' '[:lower:]' | sed -e 's/([^)]*)//g' -e 's/[^a-z0-9]\{1,\}/-/g' -e 's/^-//' -e 's/-$//')
  family=$(grep -m1 '^cpu family' /proc/cpuinfo 2>/dev/null | sed 's/^[^:]*: *//') || true
  model=$(grep -m1 '^model[[:space:]]*:' /proc/cpuinfo 2>/dev/null | sed 's/^[^:]*: *//') || true
  [[ "$family" =~ ^[0-9]+$ && "$model" =~ ^[0-9]+$ ]] && s="${s:-unknown-cpu}-f${family}m${model}"
  echo "${s:-unknown-cpu}-$(nproc)cpu"
}

load_average() { cut -d' ' -f1-3 /proc/loadavg; }

# The CPUs this shell may run on, one per line in order ("0,2-3" -> 0 2 3); nothing without taskset.
allowed_cpus() {
  taskset -cp $$ 2> /dev/null | sed 's/.*: //' | tr ',' '\n' |
    awk -F- '{ if (NF == 2) for (c = $1; c <= $2; ++c) print c; else if ($1 != "") print $1 }'
}

# What produced a result: the source tree's commit when the run started and when the benchmark binary was
# built (a commit id and a time, never a path). A binary older than the last commit shows it was not rebuilt.
source_version() {
  local bin="$1" commit dirty="" built
  commit=$(git -C "$FPK_ROOT" rev-parse --short HEAD 2>/dev/null) || commit="unknown"
  if [ "$commit" != unknown ] && [ -n "$(git -C "$FPK_ROOT" status --porcelain --untracked-files=no -- lib 2>/dev/null)" ]; then
    dirty=" with uncommitted changes in lib/"
  fi
  built=$(date -u -r "$bin" '+%Y-%m-%d %H:%M UTC' 2>/dev/null) || built="unknown"
  echo "source tree at commit $commit$dirty; fillerpack_bench built $built"
}

# The build directory: --build DIR, else $FPK_BUILD, else build/ under the repository root.
resolve_build_dir() {
  local b="${1:-${FPK_BUILD:-$FPK_ROOT/build}}"
  [ -d "$b" ] || die "build directory '$b' does not exist (configure and build first: cmake -S . -B build && cmake --build build --target fillerpack_bench)"
  (cd "$b" && pwd)
}

find_bench_binary() {
  local bin="$1/tools/bench/fillerpack_bench"
  [ -x "$bin" ] || die "'$bin' is missing: build it with 'cmake --build $1 --target fillerpack_bench'"
  echo "$bin"
}

# One scene's timed run: warmup and timed steps for a full and a --quick run, chosen so that the full timed
# run takes about 10-20 s on one core of the reference machine (docs/performance.md). Fixed counts, not a
# time budget, so that every machine times the same work.
#   name                    full warmup, steps   quick warmup, steps
FPK_BENCH_PLAN="
spheres4000             4000 10000          200 500
spheres32000            1000 1500           50 100
spheres1M               300 100             2 3
cubes125                3000 20000          500 500
cubes1000_spheres1000   3000 1200           200 50
binary6to1              500 800             0 20
binary6to1_global       0 80                -  -
binary10to1             500 1000            50 100
"

# plan_of NAME quick|full -> "WARMUP STEPS", or "-" if the scene is skipped in that mode.
plan_of() {
  echo "$FPK_BENCH_PLAN" | awk -v n="$1" -v m="$2" '$1 == n { if (m == "quick") { print ($4 == "-") ? "-" : $4 " " $5 } else print $2 " " $3; found = 1 } END { if (!found) print "?" }'
}

plan_scenes() { echo "$FPK_BENCH_PLAN" | awk 'NF { print $1 }'; }

# Markdown table of fillerpack_bench CSV rows (with the header line) on stdin.
csv_to_markdown() {
  awk -F, '
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    function v(name) { return $(col[name]) }
    FNR == 2 {
      print "| scene | spheres | threads | warmup + timed steps | wall s | steps/s | sphere-steps/s | pair us/step | neighbour us/step | loads us/step | guards us/step | integrator us/step | rebuilds /1000 steps | xi | T_trans kT | peak MiB | B/sphere |"
      print "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    }
    { printf "| %s | %s | %s | %s + %s | %.2f | %.1f | %.3g | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.4f | %.3f | %.1f | %.0f |\n",
        v("label"), v("spheres"), v("threads"), v("warmup_steps"), v("steps"), v("wall_s"), v("steps_per_s"),
        v("sphere_steps_per_s"), v("pair_us_per_step"), v("neighbour_us_per_step"), v("loads_us_per_step"),
        v("guards_us_per_step"), v("integrator_us_per_step"), v("rebuilds_per_1000_steps"), v("packing_fraction"),
        v("temperature_trans_kT"), v("peak_rss_MiB"), v("peak_rss_B_per_sphere") }'
}

# interleaved_rounds BASE_BENCH NEW_BENCH ROUNDS OUT_CSV SCENE:STEPS...: two builds of fillerpack_bench
# against each other. Each round runs every scene on one and two threads (300 warm-up steps), base and new
# back to back, the order swapped every round so that a drifting machine favours neither; OUT_CSV gets one
# fillerpack_bench CSV row per run, the round first, labelled WHO-SCENE-tTHREADS.
interleaved_rounds() {
  local base=$1 new=$2 rounds=$3 out=$4
  shift 4
  [ -x "$base" ] || die "not an executable: $base"
  [ -x "$new" ] || die "not an executable: $new"
  local scenes="$FPK_BENCH_DIR/scenes" round spec scene steps threads order who bin row
  echo "round,$("$new" --csv-header | head -1)" > "$out"
  echo "machine $(machine_label), load $(load_average) before; $rounds rounds" >&2
  for ((round = 1; round <= rounds; ++round)); do
    for spec in "$@"; do
      scene=${spec%%:*} steps=${spec##*:}
      for threads in 1 2; do
        if ((round % 2)); then order="base new"; else order="new base"; fi
        for who in $order; do
          bin=$base; [ "$who" = new ] && bin=$new
          row=$("$bin" "$scenes/$scene.scene" --threads "$threads" --warmup 300 --steps "$steps" \
                --label "$who-$scene-t$threads" --csv | tail -1)
          echo "$round,$row" >> "$out"
        done
      done
    done
    echo "round $round of $rounds done" >&2
  done
  echo "load $(load_average) after" >&2
}
