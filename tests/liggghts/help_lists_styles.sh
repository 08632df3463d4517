#!/usr/bin/env bash
# help_lists_styles.sh BPLBM STYLES_H: `bplbm -h` prints LIGGGHTS's help and every style of styles.h.
set -euo pipefail
bplbm=$1 styles_h=$2
out=$("$bplbm" -h || true)  # like liggghts -h, exits 1 after the help
grep -q "Command line options" <<<"$out" || { echo "no LIGGGHTS help in bplbm -h"; exit 1; }
grep -q "bplbm styles" <<<"$out" || { echo "no bplbm style list in bplbm -h"; exit 1; }
n=0
for name in $(grep -oE 'BPLBM_(PAIR|FIX|COMPUTE)\("[^"]+"' "$styles_h" | sed 's/.*("//; s/"$//' || true); do
  grep -qE "^  (pair_style|fix|compute) +$name " <<<"$out" || { echo "bplbm -h does not list $name"; exit 1; }
  n=$((n + 1))
done
[ $n -gt 0 ] || { echo "no styles found in $styles_h"; exit 1; }
echo "bplbm -h lists all $n bplbm styles"
