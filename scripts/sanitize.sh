#!/usr/bin/env bash
# scripts/sanitize.sh [--all]: builds into build-asan with AddressSanitizer and
# UndefinedBehaviorSanitizer (-DBPLBM_SANITIZE=ON) and runs under them:
#   default: the bplbm executable's tests (every bad-input case of our styles, the fuzz corpus
#            replay on 1 and 2 ranks, the style registration) and a short coupled bonded run
#            (tests/fix/reliability/in.soak: 67 bonded discs spinning in a closed box of fluid,
#            2000 DEM steps, on 1 and 2 ranks);
#   --all:   also every unit and MPI test executable (a much longer build: the kernels of every
#            test are compiled with the sanitizers).
# Any sanitizer report fails the run. Writes the JSON line `sanitizer_suite` to $BPLBM_JSONL
# (default build-asan/sanitizer.jsonl).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build-asan"
all=0
[ "${1:-}" = "--all" ] && all=1
"$root/scripts/install_deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBPLBM_SANITIZE=ON \
      -DBPLBM_BUILD_BENCHMARKS=OFF
if [ $all -eq 1 ]; then
  cmake --build "$build" -j "$(nproc)"
else
  cmake --build "$build" -j "$(nproc)" --target bplbm compare_numbers
fi
jsonl=${BPLBM_JSONL:-$build/sanitizer.jsonl}
# Open MPI keeps allocations until exit: leaks are checked by valgrind (scripts/valgrind.sh).
# LIGGGHTS's own use-after-free in Error::all's "tip of the day" is suppressed (asan-liggghts.supp).
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:halt_on_error=1:suppressions=$root/scripts/asan-liggghts.supp
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
start=$(date +%s)
status=0
if [ $all -eq 1 ]; then
  selection=(-L "unit|mpi" -LE heavy)
  what="ctest -L 'unit|mpi' -LE heavy"
else
  selection=(-R "fix_lb_imb_error_|hydrofrac_bad_|bplbm_registration|fuzz_replay")
  what="the bplbm tests (bad input, fuzz replay, registration)"
fi
(cd "$build" && ctest --output-on-failure "${selection[@]}") || status=1
work="$build/sanitize_coupled"
rm -rf "$work" && mkdir -p "$work"
: > "$work/rss.sh"  # the soak script's memory probe, not needed here
for np in 1 2; do
  launch=()
  [ "$np" -gt 1 ] && launch=(mpirun --allow-run-as-root --oversubscribe -np "$np")
  if ! (cd "$work" && "${launch[@]}" "$build/bplbm" -in "$root/tests/fix/reliability/in.soak" \
          -var steps 2000 -log none > "coupled_np$np.txt" 2>&1); then
    echo "sanitize: coupled run on $np rank(s) failed:"; tail -n 30 "$work/coupled_np$np.txt"
    status=1
  fi
  if grep -qE "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:" "$work/coupled_np$np.txt"; then
    echo "sanitize: sanitizer report in the coupled run on $np rank(s)"; status=1
  fi
done
pass=$([ $status -eq 0 ] && echo true || echo false)
echo "{\"case\":\"sanitizer_suite\",\"quantity\":\"failures\",\"value\":$status,\"pass\":$pass,\"wall_s\":$(( $(date +%s) - start )),\"command\":\"scripts/sanitize.sh${1:+ $1}\",\"source\":\"ASan+UBSan: $what; in.soak 2000 steps on 1 and 2 ranks\"}" | tee -a "$jsonl"
exit $status
