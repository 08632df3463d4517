#!/usr/bin/env bash
# bench/stability.sh [--quick] [--out DIR] [--threads T] [--bin DIR] [--bplbm BIN]: the stability
# envelope (BENCHMARKS.md, "Stability envelope"). Runs the lid-driven cavity sweeps of
# build/bench/stability (bench/study.sh, case stability_cavity), then the coupled sweeps of
# bench/stability.py through build/bplbm (stability_density_ratio, stability_dem_timestep,
# stability_injection_rate), and plots each (bench/plot_studies.py). Default DIR build/studies.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out="$root/build/studies" bplbm="$root/build/bplbm" cavity=() coupled=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) cavity+=(--quick); coupled+=(--quick); shift ;;
    --out) out=${2:?--out needs a directory}; shift 2 ;;
    --threads | --bin) cavity+=("$1" "${2:?$1 needs a value}"); shift 2 ;;
    --bplbm) bplbm=${2:?--bplbm needs the bplbm executable}; shift 2 ;;
    *) echo "stability.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
"$root/bench/study.sh" stability "${cavity[@]}" --out "$out"
/usr/bin/python3 "$root/bench/stability.py" "${coupled[@]}" --out "$out" --bplbm "$bplbm"
/usr/bin/python3 "$root/bench/plot_studies.py" stability_coupled "$out"
