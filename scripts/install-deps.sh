#!/usr/bin/env bash
# Installs every Debian 12 package annsph needs. Idempotent: a second run installs nothing.
# Run as root (CI and fresh machines are root); uses sudo when not root and sudo exists.
set -euo pipefail

PKGS=(
  build-essential cmake make pkg-config git
  libeigen3-dev
  libhdf5-dev hdf5-tools
  nlohmann-json3-dev
  libcli11-dev
  libfmt-dev libssl-dev
  libgtest-dev libgmock-dev googletest
  libbenchmark-dev
  openmpi-bin libopenmpi-dev libhdf5-openmpi-dev
  lammps liblammps-dev lammps-data
  liblbfgspp-dev
  python3 python3-numpy python3-matplotlib python3-h5py
  gfortran python3-dev pybind11-dev python3-pybind11
  clang libclang-rt-14-dev libomp-dev
)

# ParaView's pvpython for the test solver_snapshots_in_paraview: about 140 packages, 0.7 GB installed,
# minutes to install, so only on request (the test is reported skipped without it).
if [ "${ANNSPH_WITH_PARAVIEW:-0}" = 1 ]; then
  PKGS+=(python3-paraview)
fi

SUDO=""
if [ "$(id -u)" != 0 ]; then
  command -v sudo >/dev/null && SUDO="sudo" || { echo "install-deps: run as root" >&2; exit 1; }
fi

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
