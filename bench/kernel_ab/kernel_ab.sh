#!/bin/bash
# A/B comparison of versions of the lbm kernel headers in ONE process (doc/lbm_core.md,
# "Comparing kernel versions"). Here the same binary run twice a few minutes apart can differ by
# 30% (the shared core's state moves within minutes); identical variants alternated in one
# process agreed within ~2% on the cache-resident block and within ~7 points of LES cost on
# 128^3. Repeat a comparison before trusting a difference.
#
#   bench/kernel_ab/kernel_ab.sh [--rounds N] [--features LIST] NAME=INCLUDE_DIR[:FLAGS] ...
#
# INCLUDE_DIR holds lbm/*.hpp overriding lbm_lib/include (e.g. lbm_lib/include of a
# `git worktree` of another commit, or a directory with one edited header); FLAGS: extra
# compiler flags for that variant. LIST: comma-separated among bgk_force, bgk_les, trt,
# trt_force, trt_les, trt_les_force (default bgk_les,trt_les). One thread; prints a table and
# writes the JSON lines (case, variant, feature, mlups, cost_vs_bgk, cost_min, cost_max, rounds)
# to $KERNEL_AB_JSONL (default kernel_ab.jsonl). ~10 s per variant to compile, ~0.5 s per
# variant, feature and round to run.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
rounds=9
features=bgk_les,trt_les
variants=()
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds=$2; shift 2 ;;
    --features) features=$2; shift 2 ;;
    -h|--help) sed -n 2,16p "$0"; exit 0 ;;
    *=*) variants+=("$1"); shift ;;
    *) echo "kernel_ab.sh: unknown argument '$1' (expected NAME=INCLUDE_DIR[:FLAGS])" >&2; exit 2 ;;
  esac
done
[ ${#variants[@]} -ge 1 ] || { echo "kernel_ab.sh: give at least one NAME=INCLUDE_DIR" >&2; exit 2; }
names=(bgk bgk_force bgk_les trt trt_force trt_les trt_les_force)
codes=""
for f in ${features//,/ }; do
  code=""
  for i in "${!names[@]}"; do [ "${names[$i]}" = "$f" ] && code=$i; done
  if [ -z "$code" ] || [ "$code" = 0 ]; then
    echo "kernel_ab.sh: unknown feature '$f' (allowed: ${names[*]:1})" >&2; exit 2
  fi
  codes="$codes$code"
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
flags="-O3 -DNDEBUG -march=native -std=c++17 -fopenmp -Wall -Wextra"  # as the Release build
declarations="" list="" objects=""
for v in "${variants[@]}"; do
  name=${v%%=*} rest=${v#*=}
  dir=${rest%%:*} extra=""
  [ "$rest" != "$dir" ] && extra=${rest#*:}
  [[ "$name" =~ ^[A-Za-z_][A-Za-z0-9_]*$ ]] || { echo "kernel_ab.sh: '$name' is not a C identifier" >&2; exit 2; }
  [ -d "$dir/lbm" ] || { echo "kernel_ab.sh: $dir has no lbm/ headers" >&2; exit 2; }
  # shellcheck disable=SC2086
  g++ $flags $extra -DVARIANT="kernel_ab_$name" -I"$dir" -I"$root/lbm_lib/include" \
    -c "$here/variant.cpp" -o "$work/$name.o"
  declarations="$declarations KERNEL_AB_DECLARE(kernel_ab_$name)"
  list="$list {\"$name\", kernel_ab_${name}_init, kernel_ab_${name}_steps},"
  objects="$objects $work/$name.o"
done
# shellcheck disable=SC2086
g++ $flags "-DKERNEL_AB_DECLARATIONS=$declarations" "-DKERNEL_AB_VARIANTS=$list" \
  -I"$root/tests/common" "$here/harness.cpp" $objects -o "$work/kernel_ab"
out=${KERNEL_AB_JSONL:-kernel_ab.jsonl}
OMP_NUM_THREADS=1 "$work/kernel_ab" "$rounds" "$codes" > "$out"
python3 - "$out" <<'PY'
import json, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
for r in rows:
    cost = "" if "cost_vs_bgk" not in r else "cost %+6.1f%% (%+.0f..%+.0f%%)" % (
        100 * r["cost_vs_bgk"], 100 * r["cost_min"], 100 * r["cost_max"])
    print("%-34s %-12s %-14s %7.1f MLUPS  %s" % (r["case"], r["variant"], r["feature"], r["mlups"], cost))
PY
