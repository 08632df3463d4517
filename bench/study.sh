#!/usr/bin/env bash
# bench/study.sh NAME [--quick] [--out DIR] [--threads T] [--bin DIR]: runs the study benchmark
# build/bench/NAME (accuracy_vs_time or stability) and plots its CSV (bench/plot_studies.py,
# python3-matplotlib). Writes DIR/NAME.csv, .png, .md (default DIR: build/studies); the JSON
# lines go to stdout and to $BPLBM_JSONL when set. bench/accuracy_vs_time.sh and
# bench/stability.sh call this.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
name=${1:?usage: study.sh accuracy_vs_time|stability [--quick] [--out DIR] [--threads T] [--bin DIR]}
shift
case "$name" in
  accuracy_vs_time | stability) ;;
  *) echo "study.sh: unknown study '$name' (accuracy_vs_time or stability)" >&2; exit 2 ;;
esac
out="$root/build/studies" bin="$root/build/bench" args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) args+=(--quick); shift ;;
    --out) out=${2:?--out needs a directory}; shift 2 ;;
    --threads) args+=(--threads "${2:?--threads needs a count}"); shift 2 ;;
    --bin) bin=${2:?--bin needs the build/bench directory}; shift 2 ;;
    *) echo "study.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ -x "$bin/$name" ] || { echo "study.sh: $bin/$name not built (cmake --build build --target $name)" >&2; exit 2; }
"$bin/$name" "${args[@]}" --out "$out"
/usr/bin/python3 "$root/bench/plot_studies.py" "$name" "$out"
