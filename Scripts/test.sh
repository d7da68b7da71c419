#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, and runs every CTest test (unit tests,
# pvbatch tests, baseline-image tests) under a virtual X display. CI runs exactly this.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/Scripts/setup-debian12.sh"
"$top/Scripts/build.sh"
build="${SPARSEVR_BUILD_DIR:-$top/build}"
cd "$build"
"$top/Scripts/with-xvfb.sh" ctest --output-on-failure -j "$(nproc)" "$@"
