#!/usr/bin/env bash
# thermo_match.sh LIGGGHTS BPLBM COMPARE SCRIPT WORKDIR
# Runs SCRIPT with Debian's liggghts and with bplbm (same flags: -in -var -log -echo) and
# requires identical thermo output.
set -euo pipefail
liggghts=$1 bplbm=$2 compare=$3 script=$4 work=$5
rm -rf "$work" && mkdir -p "$work"/liggghts "$work"/bplbm
for exe in liggghts bplbm; do
  (cd "$work/$exe" && "${!exe}" -in "$script" -var nsteps 8000 -echo none -log log.txt > screen.txt 2>&1) ||
    { echo "thermo_match: $exe failed:"; tail -n 20 "$work/$exe/screen.txt"; exit 1; }
done
"$compare" --thermo "$work/liggghts/log.txt" "$work/bplbm/log.txt"
