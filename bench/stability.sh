#!/usr/bin/env bash
# bench/stability.sh [--quick] [--out DIR] [--threads T] [--bin DIR]: runs build/bench/stability
# and plots it (bench/study.sh; BENCHMARKS.md).
exec "$(dirname "${BASH_SOURCE[0]}")/study.sh" stability "$@"
