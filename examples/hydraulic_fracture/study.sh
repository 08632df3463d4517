#!/usr/bin/env bash
# Parameter study of in.hydrofrac on one prepared sample: breakdown pressure P_b (peak borehole
# pressure) against the isotropic confining stress (slope dP_b/dsigma, to compare with 2 for a
# non-penetrating fluid, Hubbert & Willis 1957, and 1/(1 - eta) in [1, 2] for a penetrating one,
# Haimson & Fairhurst 1967), the injection rate and the fluid viscosity, and the unconfined
# breakdown pressure next to the sample's Brazilian tensile strength. Writes one JSON line per
# result (case keys hydrofrac_confinement_slope, hydrofrac_rate_trend, hydrofrac_viscosity_trend,
# hydrofrac_strength)
# to study.jsonl and a table to study.txt, in the current directory. A run whose pressure is still
# rising at the end of the injection (T_INJECT, default 0.08 s) has no breakdown: its P_b is
# listed negative and fails the checks.
#
#   examples/hydraulic_fracture/study.sh [BPLBM] [n_grains]     (default: build/bplbm, 3000)
#   examples/hydraulic_fracture/study.sh build/bplbm 600         (the quick sample, ~2 minutes)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bplbm=$(realpath "${1:-$here/../../build/bplbm}")
n_grains=${2:-3000}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
t_inject=${T_INJECT:-0.08}
start=$(date +%s)

"$bplbm" -in "$here/in.prepare" -var n_grains "$n_grains" -log prepare.log > prepare.txt
sample=$(pwd)/sample.restart
solid=$(pwd)/sample_solid.restart

# peak NAME VARS...: runs in.hydrofrac in NAME/ (injecting for RUN_T_INJECT if set, else T_INJECT)
# and prints its peak borehole pressure; a
# maximum in the last 10% of the injection time is no breakdown peak: it is printed negated
peak() {
  local name=$1
  shift
  mkdir -p "$name"
  (cd "$name" && "$bplbm" -in "$here/in.hydrofrac" -var sample "$sample" -var t_inject "${RUN_T_INJECT:-$t_inject}" \
     -var out_every 100000 "$@" -log log.txt > screen.txt)
  awk '!/^#/ { n++; if ($2 > p) { p = $2; k = n } }
       END { printf "%.6g\n", (k > 0.9 * n ? -p : p) }' "$name/breaks.txt"
}

: > study.txt
sigmas=(100 200 300 400)
pbs=()
for s in "${sigmas[@]}"; do
  pbs+=("$(peak "sigma_$s" -var sigma_xx "-$s" -var sigma_yy "-$s")")
  echo "sigma $s P_b ${pbs[-1]}" >> study.txt
done
# least-squares slope of P_b against sigma
slope=$(printf '%s\n' "${sigmas[@]}" | paste - <(printf '%s\n' "${pbs[@]}") |
  awk '{ n++; sx += $1; sy += $2; sxx += $1 * $1; sxy += $1 * $2 }
       END { printf "%.4g", (n * sxy - sx * sy) / (n * sxx - sx * sx) }')
monotonic=$(printf '%s\n' "${pbs[@]}" | awk '$1 < 0 || (NR > 1 && $1 <= prev) { bad = 1 } { prev = $1 }
                                              END { print bad ? "false" : "true" }')
# the low rate injects the same volume as the high one: four times as long
q_lo=$(RUN_T_INJECT=$(awk -v t="$t_inject" 'BEGIN { print 4 * t }') peak rate_lo -var q 5.0e-4)
q_hi=$(peak rate_hi -var q 2.0e-3)
nu_lo=$(peak nu_lo -var nu 5.0e-4)
nu_hi=$(peak nu_hi -var nu 2.0e-3)
echo "q 5e-4 P_b $q_lo; q 2e-3 P_b $q_hi; nu 5e-4 P_b $nu_lo; nu 2e-3 P_b $nu_hi" >> study.txt
# strength: the unconfined breakdown pressure and the Brazilian tensile strength of the sample
# before its borehole was carved (in.hydrofrac -var brazilian 1: the same bonds)
pb_0=$(peak sigma_0 -var sigma_xx 0 -var sigma_yy 0)
mkdir -p brazilian
(cd brazilian && "$bplbm" -in "$here/in.hydrofrac" -var sample "$solid" -var brazilian 1 -log log.txt > screen.txt)
sigma_t=$(awk '$1 == "hydrofrac_brazilian" { print $7 }' brazilian/screen.txt)
echo "sigma 0 P_b $pb_0; Brazilian tensile strength $sigma_t" >> study.txt
wall=$(( $(date +%s) - start ))

awk -v slope="$slope" -v mono="$monotonic" -v qlo="$q_lo" -v qhi="$q_hi" -v nlo="$nu_lo" \
    -v nhi="$nu_hi" -v n="$n_grains" -v wall="$wall" -v pbs="${pbs[*]}" -v pb0="$pb_0" \
    -v st="$sigma_t" 'BEGIN {
  src = "\"source\":\"examples/hydraulic_fracture/study.sh\""
  # the slope must lie in [1, 2] within 15%: [0.85, 2.3]; error = distance from that band
  err = slope < 1 ? 1 - slope : (slope > 2 ? slope - 2 : 0)
  lim = slope < 1 ? 0.15 : 0.3
  ok = (err <= lim && mono == "true") ? "true" : "false"
  printf "{\"case\":\"hydrofrac_confinement_slope\",\"quantity\":\"dPb_dsigma\",\"value\":%s,\"reference\":1.5,\"abs_error\":%g,\"tolerance\":%g,\"pass\":%s,\"wall_s\":%d,\"monotonic\":%s,\"Pb\":\"%s\",\"grains\":%d,%s}\n", slope, err, lim, ok, wall, mono, pbs, n, src
  # trends: pass when the breakdown pressure rises with the rate (viscosity): ratio > 1
  ok = qhi > qlo && qlo > 0 ? "true" : "false"
  printf "{\"case\":\"hydrofrac_rate_trend\",\"quantity\":\"Pb_ratio_q_x4\",\"value\":%g,\"reference\":1,\"pass\":%s,\"wall_s\":%d,\"grains\":%d,%s}\n", qhi / qlo, ok, wall, n, src
  ok = nhi > nlo && nlo > 0 ? "true" : "false"
  printf "{\"case\":\"hydrofrac_viscosity_trend\",\"quantity\":\"Pb_ratio_nu_x4\",\"value\":%g,\"reference\":1,\"pass\":%s,\"wall_s\":%d,\"grains\":%d,%s}\n", nhi / nlo, ok, wall, n, src
  # strength, reported (elastic limit without confinement, Hubbert & Willis 1957: P_b = T)
  printf "{\"case\":\"hydrofrac_strength\",\"quantity\":\"brazilian_tensile_strength\",\"value\":%g,\"wall_s\":%d,\"grains\":%d,%s}\n", st, wall, n, src
  printf "{\"case\":\"hydrofrac_strength\",\"quantity\":\"unconfined_breakdown_pressure\",\"value\":%g,\"wall_s\":%d,\"grains\":%d,%s}\n", pb0, wall, n, src
  printf "{\"case\":\"hydrofrac_strength\",\"quantity\":\"breakdown_over_tensile_strength\",\"value\":%g,\"reference\":1,\"wall_s\":%d,\"grains\":%d,%s}\n", pb0 / st, wall, n, src
}' | tee study.jsonl
cat study.txt
