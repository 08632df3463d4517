#!/usr/bin/env bash
# compare_ranks.sh --mpiexec M --ranks "1 2 4" --output FILE --rtol R --compare TOOL
#                  --workdir DIR -- command args...
# Runs the command under `M -np N` for each rank count N in DIR/npN and compares FILE of every
# run with the first run's (compare_numbers, relative tolerance R; "thermo:FILE" compares only
# the thermo blocks of a LIGGGHTS log).
set -euo pipefail
mpiexec="" ranks="1 2 4" output="" rtol=0 compare="" workdir=""
while [ $# -gt 0 ]; do
  case "$1" in
    --mpiexec) mpiexec=$2; shift 2 ;;
    --ranks) ranks=$2; shift 2 ;;
    --output) output=$2; shift 2 ;;
    --rtol) rtol=$2; shift 2 ;;
    --compare) compare=$2; shift 2 ;;
    --workdir) workdir=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "compare_ranks: unknown option $1" >&2; exit 2 ;;
  esac
done
[ $# -gt 0 ] && [ -n "$output" ] && [ -n "$workdir" ] || { echo "compare_ranks: missing arguments" >&2; exit 2; }
mode=()
if [[ "$output" == thermo:* ]]; then mode=(--thermo); output=${output#thermo:}; fi

first=""
for n in $ranks; do
  dir="$workdir/np$n"
  rm -rf "$dir" && mkdir -p "$dir"
  echo "compare_ranks: $n rank(s): $*"
  if ! (cd "$dir" && "$mpiexec" --allow-run-as-root --oversubscribe -np "$n" "$@" > stdout.txt 2>&1); then
    echo "compare_ranks: run on $n rank(s) failed; last lines:" >&2
    tail -n 20 "$dir/stdout.txt" >&2
    exit 1
  fi
  [ -f "$dir/$output" ] || { echo "compare_ranks: $n rank(s) wrote no $output" >&2; exit 1; }
  if [ -z "$first" ]; then
    first="$dir/$output"
  else
    "$compare" "$first" "$dir/$output" --rtol "$rtol" "${mode[@]}"
  fi
done
