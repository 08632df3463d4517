#!/usr/bin/env bash
# bench/hydrofrac3d_quick.sh --bplbm BIN [--quick]: where the time of a coupled 3D
# hydraulic-fracture run goes. Writes the sample of tests/hydrofrac3d (the stand-in
# in.stand_in_sample: 536 grains in a ball of 5 mm, cavity 1.6 mm, box 50^3 LB cells), runs the
# quick case of examples/hydraulic_fracture_3d/in.hydrofrac3d (to just after breakdown, 225 LB
# steps; --quick: 170 steps, before it) on 1 rank with one thread, and prints one JSON line:
#   hydrofrac3d_quick  loop time and fix lb/imb's time split; reported, no target (the 2D
#                      coupling-cost target of bench/hydrofrac_quick.sh does not hold in 3D:
#                      the grains' sphere mapping dominates once they move)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bplbm="" quick=0
while [ $# -gt 0 ]; do
  case "$1" in
    --bplbm) bplbm=$(realpath "$2"); shift 2 ;;
    --quick) quick=1; shift ;;
    *) echo "hydrofrac3d_quick.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -x "$bplbm" ] || { echo "hydrofrac3d_quick.sh: --bplbm BIN is required" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
t_inject=$([ $quick -eq 1 ] && echo 0.0034 || echo 0.0045)
(cd "$work" && "$bplbm" -in "$root/tests/hydrofrac3d/in.stand_in_sample" -var R_sample 5.0e-3 \
   -var r_cavity 1.6e-3 -log none > sample.txt 2>&1) || { tail -n 20 "$work/sample.txt" >&2; exit 1; }
(cd "$work" && OMP_NUM_THREADS=1 "$bplbm" -in "$root/examples/hydraulic_fracture_3d/in.hydrofrac3d" \
   -var sample "$work/sample3d.restart" -var dx 2.5e-4 -var t_inject "$t_inject" -var out_every 100000 -log none \
   > screen.txt 2>&1) || { tail -n 20 "$work/screen.txt" >&2; exit 1; }
awk -v t_inject="$t_inject" -f "$root/bench/time_split.awk" -f /dev/stdin \
  "$work/screen.txt" <<'AWK' | tee -a "${BPLBM_JSONL:-/dev/null}"
  /^hydrofrac3d_cracks / { broken = $3 }
  END {
    fix = seconds["fix lb/imb total"]
    share = (fix > 0) ? (seconds["mapping grains"] + seconds["exchange with DEM"]) / fix : 0
    printf "{\"case\":\"hydrofrac3d_quick\",\"quantity\":\"mapping_exchange_share_of_fix\",\"value\":%.4f,\"loop_s\":%s", share, loop
    printf "%s", split_fields()
    printf ",\"grains_mapped_per_lb_step\":%s,\"lb_steps_keeping_every_pack_percent\":%s,\"broken_bonds\":%s,\"t_inject\":%s", grains_mapped, kept_percent, broken, t_inject
    printf ",\"command\":\"bench/hydrofrac3d_quick.sh --bplbm build/bplbm\",\"source\":\"536-grain stand-in sample, box 50^3 cells, q 5e-7, 1 rank, 1 thread, reported\"}\n"
  }
AWK
