#!/usr/bin/env bash
# bpm_vs_hertz.sh [--quick] [--pairs N] [--steps N] [--bplbm PATH]
# Cost per particle-step of pair_style bpm/contact (every contact bonded, Hertz contact law)
# against LIGGGHTS's pair_style gran model hertz tangential history, on the same 10192-sphere
# packing, in one bplbm process (bench/bpm/bpm_vs_hertz.in). The two models run in N pairs of
# rounds (default 8 pairs of 400 steps; --quick: 2 of 100), in the order hertz bpm, bpm hertz,
# hertz bpm, ... so that a drift of the machine's speed does not favour either; each round
# builds the system afresh and runs 20 untimed steps before the timed ones.
#
# Per round three costs, in ns per particle-step: the whole time-step loop in the main thread's
# CPU time (the target's cost per particle-step; it excludes time the shared machine gave to
# other processes, but the run's set-up - one neighbor build and one force evaluation - is
# included), the loop in wall time and the pair evaluation alone (LIGGGHTS's "Pair time", wall).
# Fields: ratio = median over the pairs of rounds of bpm/hertz in CPU time; ratio_min = fastest
# bpm round over fastest hertz round (CPU); ratio_lo/ratio_hi = the extremes of the per-pair
# ratios, ratios = all of them in round order; ratio_wall and ratio_pair = medians of the
# per-pair ratios of the loop wall time and of the pair time; load = the 1-minute load average
# before and after. Prints one JSON line (also appended to $BPLBM_JSONL when set).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bplbm="${BPLBM:-$here/../build/bplbm}"
steps=400
pairs=8
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) steps=100; pairs=2; shift ;;
    --pairs) pairs=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --bplbm) bplbm=$2; shift 2 ;;
    *) echo "bpm_vs_hertz: unknown option $1 (allowed: --quick, --pairs N, --steps N, --bplbm PATH)" >&2
       exit 2 ;;
  esac
done
[ -x "$bplbm" ] || { echo "bpm_vs_hertz: no bplbm executable at $bplbm (use --bplbm PATH)" >&2; exit 2; }
[ -r /proc/self/task/$$/schedstat ] || { echo "bpm_vs_hertz: needs /proc/PID/task/TID/schedstat" >&2; exit 2; }
bplbm=$(realpath "$bplbm")

rounds=""
for ((p = 0; p < pairs; ++p)); do
  if ((p % 2 == 0)); then rounds="$rounds 0 1"; else rounds="$rounds 1 0"; fi
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
load_before=$(cut -d' ' -f1 /proc/loadavg)
# exec keeps the subshell's PID, which the input script needs to read its own CPU time.
(cd "$work" && exec "$bplbm" -in "$here/bpm/bpm_vs_hertz.in" -var pid "$BASHPID" -var steps "$steps" \
   -var model $rounds > log.txt 2>&1) || {
  echo "bpm_vs_hertz: bplbm failed; last lines:" >&2; tail -n 20 "$work/log.txt" >&2; exit 1; }
load_after=$(cut -d' ' -f1 /proc/loadavg)

line=$(awk -v rounds="$rounds" -v load="$load_before $load_after" '
  function median(a, n,    i, j, t, b) {
    for (i = 1; i <= n; ++i) b[i] = a[i]
    for (i = 2; i <= n; ++i) for (j = i; j > 1 && b[j - 1] > b[j]; --j) { t = b[j]; b[j] = b[j - 1]; b[j - 1] = t }
    return n % 2 ? b[(n + 1) / 2] : 0.5 * (b[n / 2] + b[n / 2 + 1])
  }
  BEGIN { n_rounds = split(rounds, model, " ") }
  FILENAME ~ /cpu.txt$/ { ++c; if (c % 2 == 0) cpu[c / 2] = $1 - cpu_start; else cpu_start = $1; next }
  /^Loop time of/ { ++n; if (n % 2 == 0) { wall[n / 2] = $4; per = $9 * $12; steps = $9; atoms = $12 } }
  /^Pair  time/ { ++np; if (np % 2 == 0) pair[np / 2] = $5 }
  END {
    if (n != 2 * n_rounds || np != 2 * n_rounds || c != 2 * n_rounds) { print "error"; exit }
    for (r = 1; r <= n_rounds; ++r) {
      k = int((r + 1) / 2); m = model[r]
      cost[m, k] = cpu[r] / per; cost_wall[m, k] = wall[r] * 1e9 / per; cost_pair[m, k] = pair[r] * 1e9 / per
      if (!((m, "min") in cost) || cost[m, k] < cost[m, "min"]) cost[m, "min"] = cost[m, k]
    }
    np = n_rounds / 2; list = ""; lo = 1e30; hi = 0
    for (k = 1; k <= np; ++k) {
      q[k] = cost[1, k] / cost[0, k]; qw[k] = cost_wall[1, k] / cost_wall[0, k]
      qp[k] = cost_pair[1, k] / cost_pair[0, k]; cb[k] = cost[1, k]; ch[k] = cost[0, k]
      lo = q[k] < lo ? q[k] : lo; hi = q[k] > hi ? q[k] : hi
      list = list (k > 1 ? " " : "") sprintf("%.3f", q[k])
    }
    printf "{\"case\":\"bpm_vs_hertz\",\"ratio\":%.4g,\"ratio_min\":%.4g,\"ratio_lo\":%.4g,\"ratio_hi\":%.4g,", median(q, np), cost[1, "min"] / cost[0, "min"], lo, hi
    printf "\"ratios\":\"%s\",\"ratio_wall\":%.4g,\"ratio_pair\":%.4g,", list, median(qw, np), median(qp, np)
    printf "\"ns_per_particle_step_bpm\":%.4g,\"ns_per_particle_step_hertz\":%.4g,", median(cb, np), median(ch, np)
    printf "\"clock\":\"thread_cpu\",\"particles\":%d,\"steps\":%d,\"pairs\":%d,\"load\":\"%s\"}\n", atoms, steps, np, load
  }' "$work/log.txt" "$work/cpu.txt")
[ "$line" != "error" ] || { echo "bpm_vs_hertz: unexpected log" >&2; exit 1; }
echo "$line"
if [ -n "${BPLBM_JSONL:-}" ]; then echo "$line" >> "$BPLBM_JSONL"; fi
