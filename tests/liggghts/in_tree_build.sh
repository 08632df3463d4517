#!/usr/bin/env bash
# in_tree_build.sh BPLBM COMPARE MPIEXEC WORKDIR
# The in-tree route of patches/README.md, end to end: take Debian's LIGGGHTS 3.8.0 source package
# (`apt-get source liggghts`; a deb-src entry for bookworm main is added if missing) or the
# LIGGGHTS-PUBLIC tree named by $BPLBM_LIGGGHTS_TREE (copied, never changed), install our styles
# with patches/install_into.sh, build lmp_bplbm with `make bplbm` (ccache when installed;
# $BPLBM_IN_TREE_JOBS parallel jobs, default 2), check that `lmp_bplbm -h` lists every
# *Style(...) name, and require the thermo output of a settling disc and a bonded sample to be
# identical, to the last printed digit, to bplbm's on 1 and 2 ranks.
# Prints {"case":"in_tree_build",...} (also appended to $BPLBM_JSONL when set).
set -euo pipefail
bplbm=$1 compare=$2 mpiexec=$3 work=$4
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
start=$(date +%s)
mkdir -p "$work"
tree=$work/liggghts
rm -rf "$tree"

# The first of its arguments that is a file (an unmatched glob gives nothing).
first_file() {
  local f
  for f in "$@"; do [ -f "$f" ] && { echo "$f"; return; }; done
  return 0
}

# True when some apt source already serves deb-src (one-line or deb822 format).
have_deb_src() {
  grep -qsE '^[[:space:]]*(deb-src[[:space:]]|Types:.*deb-src)' /etc/apt/sources.list \
    /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources
}

# The mirror the machine's sources already use for bookworm main.
bookworm_mirror() {
  {
    awk '$1 == "deb" && / bookworm / && / main/ { for (i = 2; i <= NF; ++i) if ($i ~ /^[a-z]+:\/\//) { print $i; exit } }' \
      /etc/apt/sources.list 2>/dev/null
    awk 'BEGIN { RS = ""; FS = "\n" }
         /Suites:[^\n]*bookworm([ \n]|$)/ && /Components:[^\n]*main/ && /Types:[^\n]*deb/ {
           for (i = 1; i <= NF; ++i) if ($i ~ /^URIs:/) { split($i, w, " "); print w[2]; exit } }' \
      /etc/apt/sources.list.d/*.sources 2>/dev/null
  } | head -n 1
}

# Debian's source package into $tree: with its debian/patches applied when the whole package
# could be fetched, else the verified upstream tarball of the package alone.
debian_source() {
  local apt=$work/apt
  mkdir -p "$apt"
  if [ -z "$(first_file "$apt"/liggghts_*.dsc)" ]; then
    if ! have_deb_src; then
      local mirror
      mirror=$(bookworm_mirror)
      [ -n "$mirror" ] || { echo "in_tree_build: no apt source for bookworm main to add deb-src for" >&2; exit 1; }
      [ "$(id -u)" = 0 ] || { echo "in_tree_build: no deb-src entry; as root add one for $mirror bookworm main and run apt-get update" >&2; exit 1; }
      echo "in_tree_build: adding /etc/apt/sources.list.d/bplbm-deb-src.sources (deb-src $mirror bookworm main)"
      printf 'Types: deb-src\nURIs: %s\nSuites: bookworm\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
        "$mirror" >/etc/apt/sources.list.d/bplbm-deb-src.sources
      apt-get update -qq
    fi
    (cd "$apt" && apt-get source -q --download-only liggghts) ||
      echo "in_tree_build: apt-get source could not fetch every file of the package"
  fi
  local dsc orig debian
  dsc=$(first_file "$apt"/liggghts_*.dsc)
  orig=$(first_file "$apt"/liggghts_*.orig.tar.*)
  debian=$(first_file "$apt"/liggghts_*.debian.tar.*)
  [ -n "$dsc" ] && [ -n "$orig" ] ||
    { echo "in_tree_build: apt-get source liggghts fetched no .dsc or no source tarball" >&2; exit 1; }
  # The tarballs as the package's .dsc lists them (apt checks this on download; we reuse files).
  local f
  for f in "$orig" $debian; do
    grep -q "^ $(sha256sum "$f" | cut -d' ' -f1) [0-9]* $(basename "$f")\$" "$dsc" ||
      { echo "in_tree_build: $f does not match the SHA-256 in $dsc" >&2; exit 1; }
  done
  if [ -n "$debian" ]; then
    dpkg-source -x "$dsc" "$tree" >/dev/null
    source_kind="debian source package $(basename "$dsc" .dsc) with its patches"
  else
    echo "in_tree_build: NOTE: Debian's debian.tar of $(basename "$dsc") could not be fetched:" \
      "building its upstream tarball $(basename "$orig") (LIGGGHTS-PUBLIC 3.8.0) without Debian's patches"
    mkdir -p "$tree"
    tar -xf "$orig" -C "$tree" --strip-components=1
    source_kind="upstream tarball $(basename "$orig") of Debian's source package"
  fi
}

if [ -n "${BPLBM_LIGGGHTS_TREE:-}" ]; then
  [ -d "$BPLBM_LIGGGHTS_TREE/src" ] || { echo "in_tree_build: BPLBM_LIGGGHTS_TREE=$BPLBM_LIGGGHTS_TREE has no src/" >&2; exit 1; }
  mkdir -p "$tree"
  tar -C "$BPLBM_LIGGGHTS_TREE" --exclude='Obj_*' --exclude='lmp_*' --exclude=.git -cf - . | tar -C "$tree" -xf -
  source_kind="LIGGGHTS tree $BPLBM_LIGGGHTS_TREE"
else
  debian_source
fi
echo "in_tree_build: building $source_kind"

# The README's commands: install, then make.
"$repo/patches/install_into.sh" "$tree"
cc=mpic++
command -v ccache >/dev/null && cc="ccache mpic++"
build_start=$(date +%s)
if ! (cd "$tree/src" && CCACHE_BASEDIR=$tree nice -n 15 make -j"${BPLBM_IN_TREE_JOBS:-2}" bplbm "CC=$cc") \
  >"$work/build.log" 2>&1; then
  echo "in_tree_build: make bplbm failed; last lines of $work/build.log:" >&2
  tail -n 30 "$work/build.log" >&2
  exit 1
fi
build_s=$(($(date +%s) - build_start))
lmp=$tree/src/lmp_bplbm
echo "in_tree_build: built $lmp in $build_s s"

"$here/style_lines_in_help.sh" "$lmp" "$repo/liggghts_fix" builtin

# Number of thermo rows (lines after a "Step" header up to "Loop time") in a LIGGGHTS log.
thermo_rows() {
  awk '$1 == "Step" { inside = 1; next } /^Loop time/ { inside = 0 } inside { ++n } END { print n + 0 }' "$1"
}

runs=0 identical=0
compare_case() {  # NAME SCRIPT [ -var ... ]
  local name=$1 script=$2 np exe dir
  shift 2
  for np in 1 2; do
    for exe in bplbm lmp; do
      dir=$work/runs/$name/np$np/$exe
      rm -rf "$dir" && mkdir -p "$dir"
      if ! (cd "$dir" && OMP_NUM_THREADS=1 "$mpiexec" --allow-run-as-root --oversubscribe -np "$np" \
        "${!exe}" -in "$script" "$@" -echo none -log log.txt >screen.txt 2>&1); then
        echo "in_tree_build: $name on $np rank(s) with $exe failed:" >&2
        tail -n 20 "$dir/screen.txt" >&2
        exit 1
      fi
    done
    runs=$((runs + 1))
    local rows
    rows=$(thermo_rows "$work/runs/$name/np$np/bplbm/log.txt")
    if [ "$rows" -lt 2 ]; then
      echo "in_tree_build: $name on $np rank(s): only $rows thermo rows in bplbm's log"
    elif "$compare" --thermo "$work/runs/$name/np$np/bplbm/log.txt" "$work/runs/$name/np$np/lmp/log.txt"; then
      echo "in_tree_build: $name on $np rank(s): $rows thermo rows identical"
      identical=$((identical + 1))
    else
      echo "in_tree_build: $name on $np rank(s): thermo output differs"
    fi
  done
}
compare_case settling_disc "$repo/examples/validation/settling_disc_faxen/in.settling_disc"
compare_case bonded_sample "$repo/examples/bpm/in.bonded_sample" -var nbond 3000 -var nsteps 4000

pass=false
[ "$identical" -eq "$runs" ] && pass=true
wall_s=$(($(date +%s) - start))
line="{\"case\":\"in_tree_build\",\"quantity\":\"thermo_runs_identical_to_bplbm\",\"value\":$identical"
line+=",\"reference\":$runs,\"abs_error\":$((runs - identical)),\"tolerance\":0,\"pass\":$pass"
line+=",\"wall_s\":$wall_s,\"build_s\":$build_s,\"source\":\"bplbm thermo, 1 and 2 ranks\""
line+=",\"tree\":\"$source_kind\",\"test\":\"liggghts_in_tree_build\"}"
echo "$line"
if [ -n "${BPLBM_JSONL:-}" ]; then echo "$line" >>"$BPLBM_JSONL"; fi
[ "$pass" = true ]
