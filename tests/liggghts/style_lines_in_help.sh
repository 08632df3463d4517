#!/usr/bin/env bash
# style_lines_in_help.sh EXE STYLE_DIR bplbm|builtin
# Every `PairStyle(name,Class)`, `FixStyle(...)`, `ComputeStyle(...)` ... line of STYLE_DIR/*.h
# registers a name without spaces, and `EXE -h` lists that exact name: in bplbm's own style list
# (mode bplbm: the bplbm executable) or in LIGGGHTS's "* Pair styles:" ... sections (mode builtin:
# an lmp_* built in-tree, where LIGGGHTS's Make.sh turns the same lines into its style tables).
set -euo pipefail
exe=$1 dir=$2 mode=$3
case $mode in bplbm | builtin) ;; *) echo "mode must be bplbm or builtin, not '$mode'" >&2; exit 2 ;; esac
help=$("$exe" -h 2>&1 || true)  # LIGGGHTS exits 1 after the help
grep -q "Command line options" <<<"$help" || { echo "no LIGGGHTS help in $exe -h"; exit 1; }

# The names LIGGGHTS's help lists under "* KIND styles" (five names a row, padded columns).
section_names() {
  awk -v kind="$1" '
    /^\* / { inside = (tolower($2) == tolower(kind) && $3 ~ /^styles/) ; next }
    inside { for (i = 1; i <= NF; ++i) print $i }' <<<"$help"
}

n=0 failed=0
while IFS= read -r line; do
  kind=${line%%Style(*}
  name=${line#*Style(}
  name=${name%%,*}
  if [[ $name =~ [[:space:]] ]]; then
    echo "style name '$name' ($line) contains spaces: LIGGGHTS would register it as '$name'"
    failed=1
    continue
  fi
  if [ "$mode" = builtin ]; then
    section_names "$kind" | grep -qxF "$name" ||
      { echo "$exe -h does not list '$name' among its $kind styles"; failed=1; }
  else
    keyword=$(tr 'A-Z' 'a-z' <<<"$kind")
    [ "$keyword" = pair ] && keyword=pair_style
    awk -v keyword="$keyword" -v name="$name" '
      /^\* bplbm styles/ { inside = 1; next }
      inside && $1 == keyword && $2 == name { found = 1 }
      END { exit !found }' <<<"$help" ||
      { echo "$exe -h does not list '$keyword $name' in its bplbm styles"; failed=1; }
  fi
  n=$((n + 1))
done < <(grep -hE '^[A-Z][a-z]+Style\(' "$dir"/*.h)

[ $n -gt 0 ] || { echo "no *Style(...) lines in $dir/*.h"; exit 1; }
[ $failed -eq 0 ] || exit 1
echo "$exe -h lists all $n style names of the *Style(...) lines in $dir"
