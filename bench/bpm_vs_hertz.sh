#!/usr/bin/env bash
# bpm_vs_hertz.sh [--quick] [--bplbm PATH]
# Cost per particle-step of pair_style bpm/contact (every contact bonded, Hertz contact law)
# against LIGGGHTS's pair_style gran model hertz tangential history, on the same 10192-sphere
# packing, measured one after the other in one bplbm process (bench/bpm/bpm_vs_hertz.in).
# Prints one JSON line (also appended to $BPLBM_JSONL when set).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bplbm="${BPLBM:-$here/../build/bplbm}"
steps=1000
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) steps=100; shift ;;
    --bplbm) bplbm=$2; shift 2 ;;
    *) echo "bpm_vs_hertz: unknown option $1 (allowed: --quick, --bplbm PATH)" >&2; exit 2 ;;
  esac
done
[ -x "$bplbm" ] || { echo "bpm_vs_hertz: no bplbm executable at $bplbm (use --bplbm PATH)" >&2; exit 2; }
bplbm=$(realpath "$bplbm")

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && "$bplbm" -in "$here/bpm/bpm_vs_hertz.in" -var steps "$steps" > log.txt 2>&1) || {
  echo "bpm_vs_hertz: bplbm failed; last lines:" >&2; tail -n 20 "$work/log.txt" >&2; exit 1; }

# Loop time lines: hertz warm-up, hertz, bpm warm-up, bpm.
line=$(awk '/^Loop time of/ { t[++n] = $4; s[n] = $9; a[n] = $12 }
  END {
    if (n != 4) { print "error"; exit }
    h = t[2] / (s[2] * a[2]) * 1e9; b = t[4] / (s[4] * a[4]) * 1e9
    printf "{\"case\":\"bpm_vs_hertz\",\"ratio\":%.4g,\"ns_per_particle_step_bpm\":%.4g,", b / h, b
    printf "\"ns_per_particle_step_hertz\":%.4g,\"particles\":%d,\"steps\":%d}\n", h, a[4], s[4]
  }' "$work/log.txt")
[ "$line" != "error" ] || { echo "bpm_vs_hertz: unexpected log" >&2; exit 1; }
echo "$line"
if [ -n "${BPLBM_JSONL:-}" ]; then echo "$line" >> "$BPLBM_JSONL"; fi
