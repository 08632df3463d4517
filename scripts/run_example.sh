#!/usr/bin/env bash
# scripts/run_example.sh [name] [bplbm options...]: installs missing dependencies, builds into
# build/ and runs examples/<name> with bplbm (default: the default example below) in
# out/<name>/. An example with an in.prepare (in.prepare3d) runs it first (it writes the sample the
# main script reads); one with a plot_*.py runs it afterwards with Debian's python3 (python3-matplotlib).
# Prints where the ParaView-readable output and the PNGs went.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
default_example=hydraulic_fracture
name=${1:-$default_example}
[ $# -gt 0 ] && shift

dir="$root/examples/$name"
scripts=()
prepare=""
for s in "$dir"/in.*; do
  case "${s##*/}" in in.prepare*) prepare=$s ;; *) scripts+=("$s") ;; esac
done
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
run_bplbm() {
  echo "run_example: $name (${1##*/}) on $ranks rank(s) in $out"
  if [ "$ranks" -gt 1 ]; then
    mpirun --allow-run-as-root --oversubscribe -np "$ranks" "$root/build/bplbm" -in "$@"
  else
    "$root/build/bplbm" -in "$@"
  fi
}
[ -n "$prepare" ] && run_bplbm "$prepare" -log log.prepare
run_bplbm "${scripts[0]}" "$@"
for plot in "$dir"/plot_*.py; do
  [ -f "$plot" ] || continue
  if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
    /usr/bin/python3 "$plot" || echo "run_example: $plot failed" >&2
  else
    echo "run_example: no matplotlib for /usr/bin/python3 (scripts/install_deps.sh installs python3-matplotlib); skipped ${plot##*/}" >&2
  fi
done
echo
echo "run_example: finished. ParaView-readable output in $out:"
pvd=$(find "$out" -name '*.pvd' | sed "s|^$out/||" | sort)
[ -n "$pvd" ] && echo "$pvd" | sed 's/^/  fluid time series (open in ParaView): /'
find "$out" -name '*.vtp' | sed "s|^$out/||; s|_[0-9]*\.vtp$|_*.vtp|" | sort | uniq -c |
  awk '{ printf "  VTK PolyData (particles, bonds; open in ParaView): %s (%d file%s)\n", $2, $1, ($1 > 1 ? "s" : "") }'
find "$out" -maxdepth 1 -name '*.png' | sed "s|^$out/|  plot (PNG): |" | sort
true
