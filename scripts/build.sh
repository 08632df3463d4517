#!/usr/bin/env bash
# scripts/build.sh [cmake options...]: installs missing dependencies, configures and builds into
# build/ (Release, -march=native unless -DBPLBM_NATIVE=OFF is given). Used by the other scripts.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/install_deps.sh"
cmake -S "$root" -B "$root/build" "$@"
cmake --build "$root/build" -j "$(nproc)"
