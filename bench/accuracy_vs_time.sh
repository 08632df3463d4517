#!/usr/bin/env bash
# bench/accuracy_vs_time.sh [--quick] [--out DIR] [--threads T] [--bin DIR] [--bplbm BIN]: run
# time against error (BENCHMARKS.md, "Run time against error").
#  1. The quick hydraulic-fracture case of tests/hydrofrac (examples/hydraulic_fracture, 600
#     grains, the example's stresses) through BIN (default build/bplbm), one rank, one thread:
#     breakdown pressure and crack angle against the lattice spacing dx (tau fixed: dt ~ dx^2,
#     DEM step = LB step) and against the LB-to-DEM step ratio N = dt_lb / dt_dem (dx and either
#     the DEM step or the LB step fixed), each against the finest run of its sweep. Writes
#     DIR/accuracy_vs_time_hydrofrac.csv and the JSON lines pareto_hydrofrac_dx (field `sweep`).
#  2. build/bench/accuracy_vs_time (the library-level cases) and the plots (bench/study.sh).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out="$root/build/studies" bplbm="$root/build/bplbm" quick=0 study_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1; study_args+=(--quick); shift ;;
    --out) out=${2:?--out needs a directory}; study_args+=(--out "$out"); shift 2 ;;
    --threads | --bin) study_args+=("$1" "${2:?$1 needs a value}"); shift 2 ;;
    --bplbm) bplbm=${2:?--bplbm needs the bplbm executable}; shift 2 ;;
    *) echo "accuracy_vs_time.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ -x "$bplbm" ] || { echo "accuracy_vs_time.sh: $bplbm not built (cmake --build build --target bplbm)" >&2; exit 2; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
example="$root/examples/hydraulic_fracture"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1

# The sample of tests/hydrofrac: a box of 290 cells of 2e-4 m (0.058 m), which every dx below
# divides.
(cd "$work" && "$bplbm" -in "$example/in.prepare" -var n_grains 600 -log none > prepare.txt 2>&1) ||
  { tail -n 20 "$work/prepare.txt" >&2; exit 1; }

d_medium=1.3e-3 dt_default=2.0e-5 dx_default=2.0e-4
csv="$work/hydrofrac.csv"
echo "sweep,dx,cells_per_diameter,dt_dem,dt_lb,ratio,tau,wall_s,p_peak,p_peak_5ms,peak_density_deviation,t_peak,angle_deg,broken" > "$csv"
# fracture SWEEP DX DT_DEM RATIO: one quick-case run; appends its row (p_peak and the crack
# angle from in.hydrofrac's closing line "hydrofrac_cracks broken N ... angle A ... peak P t_peak T").
fracture() {
  local sweep=$1 dx=$2 dt_dem ratio=$4 dir dt_lb start
  dt_dem=$(awk -v d="$3" 'BEGIN { printf "%.6g", d }')
  dt_lb=$(awk -v d="$dt_dem" -v n="$ratio" 'BEGIN { printf "%.6g", d * n }')
  dir="$work/run_${dx}_${dt_dem}_${dt_lb}"  # a run two sweeps share is run once
  if [ ! -f "$dir/wall_s" ]; then
    mkdir -p "$dir"
    start=$EPOCHREALTIME
    (cd "$dir" && "$bplbm" -in "$example/in.hydrofrac" -var sample "$work/sample.restart" \
       -var q 1.0e-3 -var t_confine 0.04 -var t_inject 0.04 -var out_every 100000 \
       -var dx "$dx" -var dt_dem "$dt_dem" -var dt_lb "$dt_lb" \
       -log none > screen.txt 2>&1) || { tail -n 20 "$dir/screen.txt" >&2; exit 1; }
    awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }' > "$dir/wall_s"
  fi
  # the peak of the borehole pressure's 5 ms running mean (breaks.txt: t, p, ...): the breakdown
  # without the ringing of a stiff (small dt_lb) fluid
  p_mean_peak=$(awk '!/^#/ { n++; t[n] = $1; p[n] = $2; sum += $2
      while (t[first + 1] <= $1 - 0.005) sum -= p[++first]
      if ($1 >= 0.005 && sum / (n - first) > best) best = sum / (n - first) }
    END { print best }' "$dir/breaks.txt")
  awk -v sweep="$sweep" -v dx="$dx" -v dt="$dt_dem" -v dtl="$dt_lb" -v n="$ratio" -v d="$d_medium" \
      -v wall="$(cat "$dir/wall_s")" -v p_mean_peak="$p_mean_peak" '
    /^hydrofrac groups:/ { tau = $NF; rho_cs2 = $(NF - 2) }
    /^hydrofrac_cracks/ { for (k = 2; k < NF; k += 2) v[$k] = $(k + 1) }
    END { printf "%s,%g,%.4g,%g,%g,%d,%.4g,%.3f,%.6g,%.6g,%.4g,%.6g,%.4g,%d\n", sweep, dx, d / dx, dt, dtl, n,
                 tau, wall, v["peak"], p_mean_peak, v["peak"] / rho_cs2, v["t_peak"], v["angle"], v["broken"] }' \
      "$dir/screen.txt" | tee -a "$csv"
}
# dx sweep at tau 2 (the example's): dt = 2e-5 (dx / 2e-4)^2, finest last.
dxs=(2.0e-4 1.3333333333333e-4 1.0e-4)
[ $quick -eq 1 ] || dxs+=(8.0e-5)
for dx in "${dxs[@]}"; do
  fracture dx "$dx" "$(awk -v dx="$dx" -v t="$dt_default" -v d0="$dx_default" 'BEGIN { printf "%.6g", t * (dx / d0)^2 }')" 1
done
# LB/DEM step ratio N at dx 2e-4, finest last:
#  lb_step: the DEM step 2.5e-6 fixed, dt_lb = N dt_dem (N = 8: the example's dt_lb, tau 2;
#           N = 1: tau 0.6875);
#  dem_step: the example's LB step 2e-5 (tau 2) fixed, dt_dem = dt_lb / N.
ratios=(8 4 2)
[ $quick -eq 1 ] || ratios+=(1)
for n in "${ratios[@]}"; do fracture lb_step "$dx_default" 2.5e-6 "$n"; done
for n in 1 2 $([ $quick -eq 1 ] || echo 4) 8; do
  fracture dem_step "$dx_default" "$(awk -v n="$n" -v t="$dt_default" 'BEGIN { printf "%.6g", t / n }')" "$n"
done

# Errors against the finest run of each sweep (its last row): relative breakdown pressure,
# crack angle difference in degrees (axes: modulo 180).
awk -F, -v OFS=, 'NR == 1 { print $0, "p_error", "p_5ms_error", "angle_error_deg"; next }
  { row[NR] = $0; sweep[NR] = $1; p[NR] = $9; p5[NR] = $10; a[NR] = $13; last[$1] = NR }
  function change(x, ref) { return x > ref ? (x - ref) / ref : (ref - x) / ref }
  END { for (k = 2; k <= NR; ++k) { f = last[sweep[k]]
          d = (a[k] - a[f]) % 180; if (d < 0) d = -d; if (d > 90) d = 180 - d
          print row[k], change(p[k], p[f]), change(p5[k], p5[f]), d } }' \
  "$csv" > "$out/accuracy_vs_time_hydrofrac.csv.tmp"
mv "$out/accuracy_vs_time_hydrofrac.csv.tmp" "$out/accuracy_vs_time_hydrofrac.csv"

# JSON lines: per sweep the cheapest run (not the reference) whose breakdown pressure is within
# 1% and 5% of the reference's, as are those of all its finer runs.
command="bench/accuracy_vs_time.sh"
[ $quick -eq 0 ] || command+=" --quick"
awk -F, -v command="$command" '
  NR > 1 { sweep[NR] = $1; wall[NR] = $8; p[NR] = $9; err[NR] = $15; err5[NR] = $16; angle[NR] = $17
           label[NR] = $1 == "dx" ? sprintf("dx %g m (%s cells per diameter)", $2, $3) : "N " $6
           last[$1] = NR; rows[$1] = rows[$1] " " NR }
  # the cheapest run whose error e is within target, as are those of its finer runs (later in
  # the sweep)
  function cheapest(s, target, e,   list, n, i, j, k, best, holds) {
    n = split(rows[s], list, " ")
    for (i = 1; i < n; ++i) {
      holds = 1
      for (j = i; j < n; ++j) if (e[list[j]] > target) holds = 0
      k = list[i]
      if (holds && (!best || wall[k] < wall[best])) best = k
    }
    return best
  }
  function add(tag, k, e) {
    if (!k) return sprintf(",\"setting_%s\":\"none reached\",\"wall_s_%s\":null,\"error_%s\":null", tag, tag, tag)
    return sprintf(",\"setting_%s\":\"%s\",\"wall_s_%s\":%s,\"error_%s\":%s,\"angle_error_deg_%s\":%s",
                   tag, label[k], tag, wall[k], tag, e[k], tag, angle[k])
  }
  END {
    for (s in last) {
      f = last[s]; one = cheapest(s, 0.01, err)
      printf "{\"case\":\"pareto_hydrofrac_dx\",\"sweep\":\"%s\",\"quantity\":\"wall_s_to_1pct_breakdown_pressure_change\",\"value\":%s", s, one ? wall[one] : "null"
      printf "%s%s", add("1pct", one, err), add("5pct", cheapest(s, 0.05, err), err)
      # the same for the peak of the 5 ms mean pressure
      printf "%s", add("5ms_mean_1pct", cheapest(s, 0.01, err5), err5)
      printf "%s", add("5ms_mean_5pct", cheapest(s, 0.05, err5), err5)
      printf ",\"reference\":\"%s\",\"reference_p_peak\":%s,\"reference_wall_s\":%s", label[f], p[f], wall[f]
      printf ",\"threads\":1,\"command\":\"%s\"}\n", command
    }
  }' "$out/accuracy_vs_time_hydrofrac.csv" | tee -a "${BPLBM_JSONL:-/dev/null}"

exec "$root/bench/study.sh" accuracy_vs_time "${study_args[@]}"
