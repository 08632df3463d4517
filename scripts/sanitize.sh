#!/usr/bin/env bash
# scripts/sanitize.sh [ctest options...]: builds into build-asan with AddressSanitizer and
# UndefinedBehaviorSanitizer (-DBPLBM_SANITIZE=ON) and runs the unit and MPI tests and a short
# coupled bonded run (tests/fix/reliability/in.soak: a bonded patch of 67 discs spinning in a
# closed box of fluid, 2000 DEM steps, on 1 and 2 ranks) under them. Any sanitizer report fails the run. Writes the JSON line `sanitizer_suite` to
# $BPLBM_JSONL (default build-asan/sanitizer.jsonl).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build-asan"
"$root/scripts/install_deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBPLBM_SANITIZE=ON \
      -DBPLBM_BUILD_BENCHMARKS=OFF
cmake --build "$build" -j "$(nproc)"
jsonl=${BPLBM_JSONL:-$build/sanitizer.jsonl}
# Open MPI keeps allocations until exit: leaks are checked by valgrind (scripts/valgrind.sh).
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
start=$(date +%s)
status=0
(cd "$build" && ctest -L "unit|mpi" -LE heavy --output-on-failure "$@") || status=1
work="$build/sanitize_coupled"
rm -rf "$work" && mkdir -p "$work"
for np in 1 2; do
  launch=()
  [ "$np" -gt 1 ] && launch=(mpirun --allow-run-as-root --oversubscribe -np "$np")
  : > "$work/rss.sh"  # the soak script's memory probe, not needed here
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
echo "{\"case\":\"sanitizer_suite\",\"quantity\":\"failures\",\"value\":$status,\"pass\":$pass,\"wall_s\":$(( $(date +%s) - start )),\"command\":\"scripts/sanitize.sh\",\"source\":\"ASan+UBSan: ctest -L 'unit|mpi' -LE heavy, in.soak 2000 steps on 1 and 2 ranks\"}" | tee -a "$jsonl"
exit $status
