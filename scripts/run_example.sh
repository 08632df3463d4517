#!/usr/bin/env bash
# scripts/run_example.sh [name] [bplbm options...]: installs missing dependencies, builds into
# build/ and runs examples/<name> with bplbm (default: the default example below) in
# out/<name>/. Prints where the ParaView-readable output went.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
default_example=hydraulic_fracture
name=${1:-$default_example}
[ $# -gt 0 ] && shift

dir="$root/examples/$name"
scripts=("$dir"/in.*)
if [ ! -d "$dir" ] || [ ! -f "${scripts[0]}" ]; then
  echo "run_example: no example '$name'. Available:" >&2
  (cd "$root/examples" && ls -d */in.* */*/in.* 2>/dev/null | xargs -n1 dirname | sort -u | sed 's/^/  /') >&2
  exit 1
fi
"$root/scripts/build.sh"

out="$root/out/$name"
mkdir -p "$out"
cd "$out"
ranks=${BPLBM_RANKS:-1}
echo "run_example: $name (${scripts[0]##*/}) on $ranks rank(s) in $out"
if [ "$ranks" -gt 1 ]; then
  mpirun --allow-run-as-root --oversubscribe -np "$ranks" "$root/build/bplbm" -in "${scripts[0]}" "$@"
else
  "$root/build/bplbm" -in "${scripts[0]}" "$@"
fi
echo
echo "run_example: finished. ParaView-readable output in $out:"
pvd=$(find "$out" -name '*.pvd' | sed "s|^$out/||" | sort)
[ -n "$pvd" ] && echo "$pvd" | sed 's/^/  fluid time series (open in ParaView): /'
find "$out" -name '*.vtp' | sed "s|^$out/||; s|_[0-9]*\.vtp$|_*.vtp|" | sort | uniq -c |
  awk '{ printf "  VTK PolyData (particles, bonds; open in ParaView): %s (%d file%s)\n", $2, $1, ($1 > 1 ? "s" : "") }'
true
