#!/usr/bin/env bash
# scripts/valgrind.sh: builds a portable binary into build-valgrind (-DBPLBM_NATIVE=OFF:
# valgrind cannot decode AVX-512) and runs a short coupled bonded run (tests/fix/reliability/
# in.soak: a bonded patch of 67 discs spinning in a closed box of fluid, 100 DEM steps, one
# rank) under valgrind's memcheck. Fails on any memcheck
# error or a definite leak; Open MPI's own allocations in MPI_Init/MPI_Finalize, which it never
# frees, are suppressed (scripts/valgrind-openmpi.supp and Open MPI's own suppression file), and
# allocations still reachable at exit are not a failure. Writes the JSON line `valgrind_clean`
# to $BPLBM_JSONL (default build-valgrind/valgrind.jsonl).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build-valgrind"
"$root/scripts/install_deps.sh"
command -v valgrind > /dev/null || { echo "valgrind.sh: install Debian package valgrind" >&2; exit 1; }
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBPLBM_NATIVE=OFF \
      -DBPLBM_BUILD_TESTS=OFF -DBPLBM_BUILD_BENCHMARKS=OFF
cmake --build "$build" -j "$(nproc)" --target bplbm
jsonl=${BPLBM_JSONL:-$build/valgrind.jsonl}
work="$build/memcheck"
rm -rf "$work" && mkdir -p "$work"
start=$(date +%s)
steps=${BPLBM_VALGRIND_STEPS:-100}
: > "$work/rss.sh"  # the soak script's memory probe, not needed here
suppressions=(--suppressions="$root/scripts/valgrind-openmpi.supp")
[ -f /usr/share/openmpi/openmpi-valgrind.supp ] &&
  suppressions+=(--suppressions=/usr/share/openmpi/openmpi-valgrind.supp)
(cd "$work" && OMP_NUM_THREADS=1 valgrind --tool=memcheck --error-exitcode=3 "${suppressions[@]}" \
   --leak-check=full --errors-for-leak-kinds=definite --show-leak-kinds=definite \
   --track-origins=yes --log-file=memcheck.txt \
   "$build/bplbm" -in "$root/tests/fix/reliability/in.soak" -var steps "$steps" \
   -log none > screen.txt 2>&1) && status=0 || status=$?
errors=$(awk '/ERROR SUMMARY/ {print $4; exit}' "$work/memcheck.txt")
definite=$(awk '/definitely lost:/ {gsub(",", "", $4); print $4; exit}' "$work/memcheck.txt")
definite=${definite:-0}
pass=$([ "$status" -eq 0 ] && [ "${errors:-1}" = 0 ] && [ "$definite" = 0 ] && echo true || echo false)
echo "{\"case\":\"valgrind_clean\",\"quantity\":\"memcheck_errors\",\"value\":${errors:-null},\"definitely_lost_bytes\":$definite,\"pass\":$pass,\"wall_s\":$(( $(date +%s) - start )),\"command\":\"scripts/valgrind.sh\",\"source\":\"memcheck of tests/fix/reliability/in.soak, $steps DEM steps, 1 rank, portable build\"}" | tee -a "$jsonl"
[ "$pass" = true ] || { echo "valgrind.sh: see $work/memcheck.txt"; exit 1; }
