#!/usr/bin/env bash
# expect_error.sh EXE SCRIPT MESSAGE [RANKS]: EXE -in SCRIPT must fail and print MESSAGE.
set -uo pipefail
exe=$1 script=$2 message=$3
out=$("$exe" -in "$script" -log none 2>&1)
status=$?
if [ $status -eq 0 ]; then echo "expected failure, got exit 0:"; echo "$out" | tail -n 5; exit 1; fi
grep -qF -- "$message" <<<"$out" || { echo "expected '$message' in:"; echo "$out" | tail -n 5; exit 1; }
echo "got expected error: $(grep -F -- "$message" <<<"$out" | head -n 1)"
