#!/bin/bash
# A/B of two versions of lbm::imb::sphere_cell_fraction in ONE process (development tool, not in
# scripts/bench.sh): bench/imb/sphere_fraction_ab.sh BEFORE_INCLUDE_DIR [AFTER_INCLUDE_DIR [PAIRS]]
# An include dir holds lbm/imb/solid_fraction.hpp (e.g. `git archive COMMIT lbm_lib/include | tar
# -x -C DIR`, then DIR/lbm_lib/include); AFTER defaults to this checkout's lbm_lib/include.
# One thread; prints ns per partial cell of each (bench/imb/sphere_fraction_ab.cpp).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
before=${1:?usage: sphere_fraction_ab.sh BEFORE_INCLUDE_DIR [AFTER_INCLUDE_DIR [PAIRS]]}
after=${2:-$root/lbm_lib/include}
pairs=${3:-7}
for dir in "$before" "$after"; do
  [ -f "$dir/lbm/imb/solid_fraction.hpp" ] ||
    { echo "sphere_fraction_ab.sh: $dir has no lbm/imb/solid_fraction.hpp" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
flags="-O3 -DNDEBUG -march=native -std=c++17 -Wall -Wextra"  # as the Release build
g++ $flags -DSPHERE_AB_VARIANT=before -I"$before" -c "$here/sphere_fraction_ab.cpp" -o "$work/b.o"
g++ $flags -DSPHERE_AB_VARIANT=after -I"$after" -c "$here/sphere_fraction_ab.cpp" -o "$work/a.o"
g++ $flags "$here/sphere_fraction_ab.cpp" "$work/b.o" "$work/a.o" -o "$work/ab"
"$work/ab" "$pairs"
