#!/usr/bin/env bash
# Speed against accuracy and stability: runs the evaluation grid (Testing/Benchmarks/Evaluation)
# and writes results.csv, pareto.png, stability-*.png and summary.md into build/evaluation/
# (or build/evaluation-quick/ with --quick, a grid that fits in a few minutes).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/Scripts/setup-debian12.sh"
"$top/Scripts/build.sh"
build="${SPARSEVR_BUILD_DIR:-$top/build}"
out="$build/evaluation"
for a in "$@"; do [ "$a" = "--quick" ] && out="$build/evaluation-quick"; done
plugin="$build/lib/paraview-5.11/plugins/SparseVR/SparseVR.so"
"$top/Scripts/with-xvfb.sh" /usr/bin/python3 "$top/Testing/Benchmarks/Evaluation/evaluate.py" \
  --plugin "$plugin" --output "$out" --data-dir "$top/../shared/data" "$@"
