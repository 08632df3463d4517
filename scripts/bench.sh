#!/usr/bin/env bash
# scripts/bench.sh [--quick]: builds and runs every benchmark, writes benchmarks.jsonl (one JSON
# object per result; speeds are ratios against a reference measured in the same run) and
# regenerates the results table in BENCHMARKS.md.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
quick=()
[ "${1:-}" = "--quick" ] && quick=(--quick)
"$root/scripts/build.sh"
export BPLBM_JSONL="$root/benchmarks.jsonl"
: > "$BPLBM_JSONL"
b="$root/build"

# Each benchmark prints its JSON lines itself (through tests/common/json_line.hpp, which also
# appends them to $BPLBM_JSONL) or, for scripts, on stdout lines starting with {"case".
benchmarks=(
  "$b/bench/lbm_roofline"                       # bandwidth probe + LBM kernels vs roofline
  "mpirun --allow-run-as-root --oversubscribe -np 2 -x OMP_NUM_THREADS=1 $b/tests/mpi/mpi_scaling_benchmark"
  "$root/bench/bpm_vs_hertz.sh --bplbm $b/bplbm"  # pair bpm/contact vs gran hertz/history
  "$b/bench/imb/imb_cover"                        # IMB sweep cost vs covered fraction
  "$b/bench/skip_features"                       # what a feature that is off costs
  "$b/bench/cavity3d 128 200"                     # lid-driven cavity 128^3 in MLUPS (all threads)
  "mpirun --allow-run-as-root --oversubscribe -np 2 -x OMP_NUM_THREADS=1 $b/bench/cavity3d 128 200"
  "$root/bench/hydrofrac_quick.sh --bplbm $b/bplbm"  # coupled run: time split, 1 vs 2 ranks
  "$root/bench/hydrofrac3d_quick.sh --bplbm $b/bplbm"  # coupled 3D run: time split
)
status=0
for cmd in "${benchmarks[@]}"; do
  echo "bench: $cmd ${quick[*]}"
  eval "$cmd ${quick[*]}" || { echo "bench: '$cmd' failed" >&2; status=1; }
done
"$root/scripts/update_results_doc.sh" benchmark "$BPLBM_JSONL" "$root/BENCHMARKS.md"
exit $status
