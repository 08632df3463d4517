#!/usr/bin/env bash
# install_into.sh LIGGGHTS_SRC_DIR: make a LIGGGHTS-PUBLIC 3.8.0 source tree build with g++ 12 and
# VTK 9 (patches/liggghts-3.8.0/*.patch, each applied once), copy bplbm's styles and lbm_lib into
# its src/ and the machine makefile to src/MAKE/Makefile.bplbm. Then: cd DIR/src && make bplbm.
# Safe to run again after a `git pull` of bplbm: the files of the previous install are replaced.
set -euo pipefail

usage() { echo "usage: $0 LIGGGHTS_SRC_DIR   (the LIGGGHTS-PUBLIC checkout, or its src/)" >&2; }
[ $# -eq 1 ] || { usage; exit 2; }
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(dirname "$here")

tree=$1
[ -f "$tree/Make.sh" ] && tree=$tree/..  # given src/ itself
tree=$(cd "$tree" && pwd)
src=$tree/src
if [ ! -f "$src/Make.sh" ] || [ ! -d "$src/MAKE" ] || [ ! -f "$src/version_liggghts.txt" ]; then
  echo "ERROR: $1 is not a LIGGGHTS source tree (no src/Make.sh, src/MAKE/, src/version_liggghts.txt)" >&2
  exit 1
fi
version=$(cat "$src/version_liggghts.txt")
[ "$version" = 3.8.0 ] || echo "WARNING: LIGGGHTS version $version, these patches were made for 3.8.0" >&2

# True when none of the lines PATCH removes is left in its file: the tree (e.g. Debian's source
# package, which carries its own patches) fixed that code another way.
fixed_otherwise() {
  local file
  file=$tree/$(sed -n 's|^+++ b/||p' "$1" | head -n 1)
  [ -f "$file" ] || return 1
  awk 'FNR == NR { if (/^-([^-]|$)/) { l = substr($0, 2); gsub(/[ \t]/, "", l); if (l != "") removed[l] = 1 }
                   next }
       { l = $0; gsub(/[ \t]/, "", l); if (l in removed) left = 1 }
       END { exit left }' "$1" "$file"
}

# 1. Fixes for the compiler: skip a patch already in the tree (e.g. an earlier run).
for p in "$here"/liggghts-3.8.0/*.patch; do
  name=$(basename "$p")
  if patch -p1 -d "$tree" -R --dry-run -s -f <"$p" >/dev/null 2>&1; then
    echo "already applied: $name"
  elif patch -p1 -d "$tree" --dry-run -s -f <"$p" >/dev/null 2>&1; then
    patch -p1 -d "$tree" -s -f --no-backup-if-mismatch <"$p"
    echo "applied: $name"
  elif fixed_otherwise "$p"; then
    echo "not needed (the tree already changed that code): $name"
  else
    echo "ERROR: $name applies neither forward nor backward to $tree: see its first line for" \
      "what it fixes and fix that by hand, or start from a clean LIGGGHTS-PUBLIC 3.8.0" >&2
    exit 1
  fi
done

# 2. Our sources: every style and helper of liggghts_fix/ except the bplbm executable's own
#    registration (bplbm_main.cpp, style_registry.*, styles.h), and all of lbm_lib.
sources=()
for f in "$repo"/liggghts_fix/*.h "$repo"/liggghts_fix/*.cpp "$repo"/lbm_lib/src/*.cpp; do
  case $(basename "$f") in
  bplbm_main.cpp | style_registry.* | styles.h) ;;
  *) sources+=("$f") ;;
  esac
done

manifest=$src/.bplbm_installed  # what the previous run copied: replaced, never a LIGGGHTS file
previous=()
[ -f "$manifest" ] && mapfile -t previous <"$manifest"
for f in "${sources[@]}"; do
  name=$(basename "$f")
  if [ -e "$src/$name" ] && ! printf '%s\n' "${previous[@]}" | grep -qxF "$name"; then
    echo "ERROR: $src/$name exists and is not from an earlier install_into.sh: not overwriting it" >&2
    exit 1
  fi
done
if [ -e "$src/lbm" ] && ! printf '%s\n' "${previous[@]}" | grep -qxF lbm; then
  echo "ERROR: $src/lbm exists and is not from an earlier install_into.sh: not overwriting it" >&2
  exit 1
fi
for name in "${previous[@]}"; do rm -rf "${src:?}/$name"; done

cp "${sources[@]}" "$src/"
cp -r "$repo/lbm_lib/include/lbm" "$src/lbm"
cp "$here/Makefile.bplbm" "$src/MAKE/Makefile.bplbm"
{
  for f in "${sources[@]}"; do basename "$f"; done
  echo lbm
  echo MAKE/Makefile.bplbm
} >"$manifest"

echo "installed ${#sources[@]} source files, lbm/ and MAKE/Makefile.bplbm into $src"
echo "next: cd $src && make -j4 bplbm   (builds $src/lmp_bplbm)"
