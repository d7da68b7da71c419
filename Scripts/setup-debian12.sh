#!/usr/bin/env bash
# Installs what SparseVR needs on Debian 12 (bookworm), from Debian's own packages only.
# Idempotent: installs only what is missing, and does nothing when everything is there.
set -euo pipefail

packages=(
  # compilers and build tools
  build-essential cmake ninja-build pkg-config
  # ParaView 5.11 with its development package and Python
  paraview paraview-dev python3-paraview
  # what ParaView's CMake package looks for but paraview-dev does not pull in
  qtbase5-dev qttools5-dev libqt5svg5-dev qtxmlpatterns5-dev-tools libqt5x11extras5-dev
  libqt5opengl5-dev libutfcpp-dev libdouble-conversion-dev zlib1g-dev libtiff-dev libtheora-dev
  python3-dev libpng-dev libgl-dev libnetcdf-dev libopenmpi-dev libxml2-dev liblzma-dev
  liblz4-dev libjpeg-dev libhdf5-dev libglew-dev libgl2ps-dev libgdal-dev libfreetype-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libeigen3-dev libexpat1-dev
  libboost-dev libx11-dev python3-mpi4py
  # the kernels: FFTW3 (single precision, with its OpenMP and threads variants)
  libfftw3-dev
  # tests and benchmarks (openmpi-bin: mpiexec for the MPI tests)
  openmpi-bin libgtest-dev libbenchmark-dev xvfb xauth python3-numpy python3-scipy python3-matplotlib python3-sklearn
  # the GUI abort test clicks through the X server
  xdotool
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages are installed"
  exit 0
fi

echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: run as root (or install sudo)" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
