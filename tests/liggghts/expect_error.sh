#!/usr/bin/env bash
# expect_error.sh [--np N --mpiexec M] EXE SCRIPT MESSAGE [bplbm args...]
# EXE -in SCRIPT (on N MPI ranks) must fail, print MESSAGE, and neither crash nor hang.
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/run_script.sh" "$@"
if [ $status -eq 0 ]; then echo "expected failure, got exit 0:"; echo "$out" | tail -n 5; exit 1; fi
if [ $status -eq 124 ]; then echo "hung (killed after 120 s):"; echo "$out" | tail -n 5; exit 1; fi
if [ $status -ge 128 ] && [ $status -ne 134 ]; then echo "crashed (status $status):"; echo "$out" | tail -n 5; exit 1; fi
if grep -qE "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:" <<<"$out"; then
  echo "sanitizer report:"; grep -E -A5 "Sanitizer|runtime error:" <<<"$out" | head -n 20; exit 1
fi
grep -qF -- "$message" <<<"$out" || { echo "expected '$message' in:"; echo "$out" | tail -n 5; exit 1; }
# Nothing but ERROR lines may end with the error's source location: LIGGGHTS-PUBLIC adds a
# "comment from the off" there, read from freed memory (bplbm_main.cpp, hide_public_version).
where=$(grep -m1 -E '^ERROR' <<<"$out" | grep -oE '\([^()]*:[0-9]+\)$')
if [ -n "$where" ] && grep -F -- "$where" <<<"$out" | grep -qv '^ERROR'; then
  echo "a line other than the ERROR ends with $where:"; grep -F -- "$where" <<<"$out" | head -n 3
  exit 1
fi
echo "got expected error on $np rank(s): $(grep -F -- "$message" <<<"$out" | head -n 1)"
