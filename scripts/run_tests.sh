#!/usr/bin/env bash
# scripts/run_tests.sh [ctest options...]: installs missing dependencies, builds into build/ and
# runs the test suite (`ctest --output-on-failure`; e.g. `-L unit` for the fast subset), all but the
# in-tree LIGGGHTS build unless a selection (-L, -LE, -R, -E) is given.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/build.sh"
cd "$root/build"
# The in-tree LIGGGHTS build (label intree, about an hour) runs only when asked for: by
# scripts/validate.sh, or a selection here such as `-L intree`.
select=(-LE intree)
for a in "$@"; do
  case $a in -L* | -R* | -E* | --label-* | --tests-regex* | --exclude-regex*) select=() ;; esac
done
ctest --output-on-failure --timeout 1500 "${select[@]}" "$@"
