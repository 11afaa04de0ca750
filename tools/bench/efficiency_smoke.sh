#!/usr/bin/env bash
# ctest scaling_thread_efficiency_smoke: fillerpack_scaling's thread comparison on the smoke scene, one-thread
# rounds pinned to the first two CPUs this process may run on (a container may not own CPUs 0 and 1).
# Exit 77 (skipped) with fewer than two. Usage: efficiency_smoke.sh FILLERPACK_SCALING SCENE
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench_common.sh"
bin="$1" scene="$2"
cpus=()
while read -r cpu; do cpus+=("$cpu"); done < <(allowed_cpus)
[ "${#cpus[@]}" -ge 2 ] || { echo "fewer than two CPUs to pin to: skipped"; exit 77; }
exec "$bin" --rounds 2 --round-seconds 1 --min-steps 5 --warmup 10 --threads 2 "$scene" \
  --threads 1 --cpu "${cpus[0]}" "$scene" --cpu "${cpus[1]}" "$scene"
