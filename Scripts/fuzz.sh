#!/usr/bin/env bash
# The fuzz harness (Testing/Fuzz): builds, then runs random cases against every SparseVR proxy
# on a private virtual X display. Options go to Testing/Fuzz/fuzz_sparsevr.py, e.g.
#   Scripts/fuzz.sh --cases 10000 --jobs 2 --seed 1 --report build/fuzz-report.jsonl
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/Scripts/build.sh" >/dev/null
build="${SPARSEVR_BUILD_DIR:-$top/build}"
exec "$top/Scripts/with-xvfb.sh" /usr/bin/python3 "$top/Testing/Fuzz/fuzz_sparsevr.py" \
  --plugin "$build/lib/paraview-5.11/plugins/SparseVR/SparseVR.so" "$@"
