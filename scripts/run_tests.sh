#!/usr/bin/env bash
# scripts/run_tests.sh [ctest options...]: installs missing dependencies, builds into build/ and
# runs the whole test suite (`ctest --output-on-failure`; e.g. `-L unit` for the fast subset).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/build.sh"
cd "$root/build"
ctest --output-on-failure --timeout 1500 "$@"
