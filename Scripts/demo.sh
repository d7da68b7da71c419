#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the end-to-end demo on a synthetic
# scene, writing a rendered PNG and a metrics file (JSON) into build/demo/.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/Scripts/setup-debian12.sh"
"$top/Scripts/build.sh"
build="${SPARSEVR_BUILD_DIR:-$top/build}"
out="${SPARSEVR_DEMO_DIR:-$build/demo}"
mkdir -p "$out"
plugin="$build/lib/paraview-5.11/plugins/SparseVR/SparseVR.so"
"$top/Scripts/with-xvfb.sh" pvbatch --dr "$top/Scripts/demo.py" --plugin "$plugin" --output "$out" "$@"
echo "demo: wrote $out/sparsevr-demo.png, $out/sparsevr-atoms.png and $out/metrics.json"
