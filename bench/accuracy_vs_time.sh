#!/usr/bin/env bash
# bench/accuracy_vs_time.sh [--quick] [--out DIR] [--threads T] [--bin DIR]: runs build/bench/accuracy_vs_time
# and plots it (bench/study.sh; BENCHMARKS.md).
exec "$(dirname "${BASH_SOURCE[0]}")/study.sh" accuracy_vs_time "$@"
