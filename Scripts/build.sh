#!/usr/bin/env bash
# Configures and builds SparseVR into build/ (Release, Ninja). Re-running rebuilds what changed.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build="${SPARSEVR_BUILD_DIR:-$top/build}"
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j "$(nproc)"
