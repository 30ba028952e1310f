#!/usr/bin/env bash
# Installs every build and test dependency of Scree on Debian 12 (bookworm). Safe to run twice.
# CUDA is not installed here: the CUDA backend builds when nvcc is present (/usr/local/cuda).
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  catch2 libtinyxml2-dev libmuparser-dev zlib1g-dev libeigen3-dev libopenmpi-dev openmpi-bin
  libassimp-dev libcgal-dev libgmp-dev libmpfr-dev
  libopenvdb-dev libboost-iostreams-dev libtbb-dev libblosc-dev
  libvtk9-dev gnuplot-nox python3-matplotlib python3-numpy
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
