#!/usr/bin/env bash
# expect_warning.sh [--np N --mpiexec M] EXE SCRIPT MESSAGE [bplbm args...]
# EXE -in SCRIPT (on N MPI ranks) must run to its end (exit 0) and print "WARNING: " MESSAGE
# exactly once.
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/run_script.sh" "$@"
if [ $status -ne 0 ]; then echo "expected a run to its end, got status $status:"; echo "$out" | tail -n 5; exit 1; fi
count=$(grep -cF -- "WARNING: $message" <<<"$out")
[ "$count" -eq 1 ] || { echo "expected 'WARNING: $message' once, found it $count times in:"; echo "$out" | tail -n 8; exit 1; }
echo "got the expected warning on $np rank(s): $(grep -F -- "WARNING: $message" <<<"$out")"
