#!/usr/bin/env bash
# bench/hydrofrac_quick.sh --bplbm BIN [--quick]: where the time of a coupled hydraulic-fracture
# run goes. Prepares the quick sample once (examples/hydraulic_fracture/in.prepare, 600 grains),
# runs the quick fracturing case (in.hydrofrac) on 1 rank with one thread and on 2 ranks, and
# prints JSON lines:
#   hydrofrac_quick   loop time and fix lb/imb's time split of the 1-rank run; pass: mapping +
#                     exchange <= 15% of the fix's time (the coupling-cost target); also the
#                     loop against the loop less mapping and exchange (target 1.5)
#   hydrofrac_2ranks  speed-up of the 2-rank run's loop time over the 1-rank run (target 1.6)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bplbm="" quick=0
while [ $# -gt 0 ]; do
  case "$1" in
    --bplbm) bplbm=$(realpath "$2"); shift 2 ;;
    --quick) quick=1; shift ;;
    *) echo "hydrofrac_quick.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -x "$bplbm" ] || { echo "hydrofrac_quick.sh: --bplbm BIN is required" >&2; exit 2; }
example="$root/examples/hydraulic_fracture"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
t_inject=$([ $quick -eq 1 ] && echo 0.01 || echo 0.04)
vars=(-var sample "$work/sample.restart" -var q 1.0e-3 -var t_confine 0.04 -var t_inject "$t_inject"
      -var out_every 100000)
(cd "$work" && "$bplbm" -in "$example/in.prepare" -var n_grains 600 -log none > prepare.txt 2>&1)
# Loop time of the injection run (the last "Loop time" line) and the time split table.
run() {  # run NAME RANKS
  local launch=()
  [ "$2" -gt 1 ] && launch=(mpirun --allow-run-as-root --oversubscribe -np "$2" -x OMP_NUM_THREADS=1)
  mkdir -p "$work/$1"
  (cd "$work/$1" && OMP_NUM_THREADS=1 "${launch[@]}" "$bplbm" -in "$example/in.hydrofrac" "${vars[@]}" \
     -log none > screen.txt 2>&1) || { tail -n 20 "$work/$1/screen.txt" >&2; exit 1; }
}
loop_time() { awk '/^Loop time of/ {t = $4} END {print t}' "$work/$1/screen.txt"; }
run one 1
run two 2
awk -v loop1="$(loop_time one)" -v loop2="$(loop_time two)" -f "$root/bench/time_split.awk" -f /dev/stdin \
  "$work/one/screen.txt" <<'AWK' | tee -a "${BPLBM_JSONL:-/dev/null}"
  END {
    fix = seconds["fix lb/imb total"]
    coupling = seconds["mapping grains"] + seconds["exchange with DEM"]
    share = (fix > 0) ? coupling / fix : 0
    printf "{\"case\":\"hydrofrac_quick\",\"quantity\":\"mapping_exchange_share_of_fix\",\"value\":%.4f,\"target\":0.15,\"pass\":%s,\"loop_s\":%s", share, (share <= 0.15 ? "true" : "false"), loop1
    printf "%s", split_fields()
    # The coupled step against the same steps with the coverage held fixed (the loop less
    # mapping and exchange): the fluid sweeps, the sources and the DEM steps they span.
    fixed = loop1 - coupling
    ratio = (fixed > 0) ? loop1 / fixed : 0
    printf ",\"coupled_step_over_fixed_coverage\":%.3f,\"coupled_step_target\":1.5,\"coupled_step_pass\":%s", ratio, (ratio > 0 && ratio <= 1.5 ? "true" : "false")
    printf ",\"grains_mapped_per_lb_step\":%s,\"lb_steps_keeping_every_pack_percent\":%s", grains_mapped, kept_percent
    printf ",\"command\":\"bench/hydrofrac_quick.sh --bplbm build/bplbm\",\"source\":\"600-grain sample, q 1e-3, 1 rank, 1 thread; the split of the last run of in.hydrofrac (injection)\"}\n"
    speedup = (loop2 > 0) ? loop1 / loop2 : 0
    printf "{\"case\":\"hydrofrac_2ranks\",\"quantity\":\"speedup_2_over_1_rank\",\"value\":%.3f,\"target\":1.6,\"pass\":%s,\"loop_1rank_s\":%s,\"loop_2ranks_s\":%s,\"command\":\"bench/hydrofrac_quick.sh --bplbm build/bplbm\",\"source\":\"the quick case on 1 and 2 ranks, one thread each (the default example is larger)\"}\n", speedup, (speedup >= 1.6 ? "true" : "false"), loop1, loop2
  }
AWK
