#!/usr/bin/env bash
# Install bplbm's build and test dependencies from Debian bookworm packages.
# Idempotent: installs only what is missing, runs `apt-get update` only then,
# works as root without sudo. Nothing is downloaded from anywhere but Debian.
set -euo pipefail

packages=(
  liggghts libliggghts-dev
  openmpi-bin libopenmpi-dev
  libeigen3-dev libvtk9-dev
  libgtest-dev libbenchmark-dev
  python3-matplotlib
  cmake g++ make
  patch dpkg-dev  # patches/install_into.sh; dpkg-source for the in-tree test's source package
  python3-matplotlib python3-vtk9  # plots of examples/hydraulic_fracture (VTK files read with VTK)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install_deps: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
