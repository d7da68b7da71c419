"""One z slice of Filter Bank Features (its defaults: 50 arrays, scales 0.7 1 1.6 3.5 5) through
Extract Subset from a fresh pipeline on a Synthetic Scene: wall time, the bank's own seconds,
the voxels it computed and read (its field data counts) and the process's peak RSS. One size
per process, so the peak RSS is that size's. Prints figures; not a test.

    Scripts/with-xvfb.sh pvbatch Testing/Benchmarks/FilterBankSlice.py \
        --plugin build/lib/paraview-5.11/plugins/SparseVR/SparseVR.so --size 512
"""

import os
import sys
import time

from paraview.simple import *

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_volume import dimensions, peak_rss_gib, volume_arguments  # noqa: E402

args = volume_arguments(__doc__).parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())
dims = dimensions(args.size)
z = dims[2] // 2
before = peak_rss_gib()
start = time.perf_counter()
scene = SyntheticScene(Scene=args.scene, Dimensions=dims, NoiseLevel=args.noise)
bank = FilterBankFeatures(Input=scene)
subset = ExtractSubset(Input=bank, VOI=[0, dims[0] - 1, 0, dims[1] - 1, z, z])
subset.UpdatePipeline()
wall = time.perf_counter() - start
# the bank's output as the subset requested it: the field data counts are the bank's
out = bank.GetClientSideObject().GetOutputDataObject(0)
field = out.GetFieldData()
whole = dims[0] * dims[1] * dims[2]
read = int(field.GetArray("FilterBankReadVoxels").GetValue(0))
print("one z slice (%d) of Filter Bank Features (defaults, %d arrays) through Extract Subset, fresh pipeline, %s %s, "
      "noise %s" % (z, len([a for a in subset.PointData.keys() if a.startswith("FB_")]), args.scene, "x".join(map(str, dims)),
                    args.noise))
print("  wall %.2f s (the bank %.2f s, the rest the scene's generation of what the bank read)"
      % (wall, field.GetArray("FilterBankSeconds").GetValue(0)))
print("  computed %d voxels (output extent %s), read %d (%.1f%% of the %d of the volume)"
      % (int(field.GetArray("FilterBankComputedVoxels").GetValue(0)), list(out.GetExtent()), read, 100.0 * read / whole, whole))
print("  peak RSS %.2f GiB (%.2f GiB before the pipeline)" % (peak_rss_gib(), before))
