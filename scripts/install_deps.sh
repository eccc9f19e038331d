#!/usr/bin/env bash
# Installs the Debian packages bendcap needs, only those that are missing.
# Used by demo.sh and test.sh; safe to run repeatedly.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libgsl-dev libboost-dev
  libgtest-dev libgmock-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  liblapack-dev libopenblas0-pthread  # bendcap-bench's spectra: LAPACK dgeev on an optimised BLAS
  python3 python3-matplotlib python3-numpy
  python3-vtk9  # the test that reads the 3D snapshots with VTK's own reader
  slurmctld slurmd slurm-client munge  # the test of --engine slurm starts a one-node cluster
)
# EXTRA_PACKAGES: what one script needs beyond these (scripts/fuzz.sh: clang).
read -r -a extra <<< "${EXTRA_PACKAGES:-}"
packages+=("${extra[@]}")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "bendcap: installing missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
