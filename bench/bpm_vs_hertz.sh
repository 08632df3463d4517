#!/usr/bin/env bash
# bpm_vs_hertz.sh [--quick] [--bplbm PATH]
# Cost per particle-step of pair_style bpm/contact (every contact bonded, Hertz contact law)
# against LIGGGHTS's pair_style gran model hertz tangential history, on the same 10192-sphere
# packing, measured alternately in one bplbm process (bench/bpm/bpm_vs_hertz.in): three rounds
# of 1000 steps each (--quick: one round of 100), the fastest round of each counts (the machine
# is shared). Prints one JSON line (also appended to $BPLBM_JSONL when set).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bplbm="${BPLBM:-$here/../build/bplbm}"
steps=1000
rounds="0 1 0 1 0 1"
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) steps=100; rounds="0 1"; shift ;;
    --bplbm) bplbm=$2; shift 2 ;;
    *) echo "bpm_vs_hertz: unknown option $1 (allowed: --quick, --bplbm PATH)" >&2; exit 2 ;;
  esac
done
[ -x "$bplbm" ] || { echo "bpm_vs_hertz: no bplbm executable at $bplbm (use --bplbm PATH)" >&2; exit 2; }
bplbm=$(realpath "$bplbm")

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && "$bplbm" -in "$here/bpm/bpm_vs_hertz.in" -var steps "$steps" -var model $rounds > log.txt 2>&1) || {
  echo "bpm_vs_hertz: bplbm failed; last lines:" >&2; tail -n 20 "$work/log.txt" >&2; exit 1; }

# Loop time lines: per round a warm-up and a timed run, hertz and bpm alternating.
line=$(awk -v rounds="$rounds" '
  BEGIN { n_models = split(rounds, model, " ") }
  /^Loop time of/ { ++n; if (n % 2 == 0) { c = model[n / 2]; t = $4 / ($9 * $12) * 1e9
                    if (!(c in best) || t < best[c]) best[c] = t; atoms = $12; steps = $9 } }
  END {
    if (n != 2 * n_models) { print "error"; exit }
    printf "{\"case\":\"bpm_vs_hertz\",\"ratio\":%.4g,\"ns_per_particle_step_bpm\":%.4g,", best[1] / best[0], best[1]
    printf "\"ns_per_particle_step_hertz\":%.4g,\"particles\":%d,\"steps\":%d,\"rounds\":%d}\n", best[0], atoms, steps, n_models / 2
  }' "$work/log.txt")
[ "$line" != "error" ] || { echo "bpm_vs_hertz: unexpected log" >&2; exit 1; }
echo "$line"
if [ -n "${BPLBM_JSONL:-}" ]; then echo "$line" >> "$BPLBM_JSONL"; fi
