"""One z slice of the classification through Extract Subset from a fresh pipeline, as the painting
panel's overlay asks for it: a Synthetic Scene, Seeds From Labels on one z slice (the slice shown),
Filter Bank Features (its defaults, the default features of a volume this large) and a Forest
Classifier (its defaults: StreamVoxels 0, KeepStreamedCodes on). Prints the wall time of each
step, the slabs the forest trained on and computed, the process's peak RSS and the slice's Dice
against the scene's truth:

1. the slice from the fresh pipeline (the scene and seeds generated before, and not counted);
2. other seeds on the same slice (Seeds From Labels' RandomSeed: another random part of each
   class's interior there, as another stroke on the slice shown; the seeds' update over the whole
   volume is timed apart: the painting panel's Seed Editor writes only the stroke's box);
3. another forest (the forest's RandomSeed) on the same seeds.

One size per process, so the peak RSS is that size's; SPARSEVR_MEMORY_LIMIT in front bounds the
memory the forest plans with. Prints figures; not a test.

    Scripts/with-xvfb.sh pvbatch Testing/Benchmarks/StreamedSlice.py \\
        --plugin build/lib/paraview-5.11/plugins/SparseVR/SparseVR.so --size 512
"""

import os
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from paraview.simple import *

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_volume import dice_per_class, dimensions, peak_rss_gib, volume_arguments  # noqa: E402

args = volume_arguments(__doc__).parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())


def field(data, name):
    a = data.GetFieldData().GetArray(name)
    return a.GetValue(0) if a else float("nan")


def load():
    return " ".join("%.1f" % l for l in os.getloadavg())


dims = dimensions(args.size)
scene = SyntheticScene(Scene=args.scene, Dimensions=dims, NoiseLevel=args.noise)
seeds = SeedsFromLabels(Input=scene, NumberOfSlices=1)
start = time.perf_counter()
seeds.UpdatePipeline()
seeded = seeds.GetClientSideObject().GetOutputDataObject(0)
z = int(seeded.GetFieldData().GetArray("SeedSlices").GetValue(0))
print("%s %s, noise %s: Filter Bank Features (defaults) + Forest Classifier (defaults), one z slice (%d, the seeded "
      "one) through Extract Subset; SPARSEVR_MEMORY_LIMIT %s" % (args.scene, "x".join(map(str, dims)), args.noise, z,
                                                                 os.environ.get("SPARSEVR_MEMORY_LIMIT", "unset")))
print("  scene and seeds (whole volume, not counted) %.1f s, peak RSS %.2f GiB" % (time.perf_counter() - start, peak_rss_gib()))
bank = FilterBankFeatures(Input=scene)
forest = ForestClassifier(Input=bank, Seeds=seeds)
subset = ExtractSubset(Input=forest, VOI=[0, dims[0] - 1, 0, dims[1] - 1, z, z])
truth = vtk_to_numpy(scene.GetClientSideObject().GetOutputDataObject(0).GetPointData().GetArray("TrueLabel"))
truth = truth.reshape(dims[2], dims[1], dims[0])[z].ravel().copy()


def step(what):
    before = time.perf_counter()
    subset.UpdatePipeline()
    seconds = time.perf_counter() - before
    out = forest.GetClientSideObject().GetOutputDataObject(0)
    label = vtk_to_numpy(subset.GetClientSideObject().GetOutputDataObject(0).GetPointData().GetArray("Label"))
    dice = dice_per_class(label, truth, background=0)
    print("  %-58s %7.2f s  peak RSS %5.2f GiB  slabs trained %g, computed %g, kept planes %g; slice Dice %.4f; load %s"
          % (what, seconds, peak_rss_gib(), field(out, "TrainedSlabs"), field(out, "ComputedSlabs"),
             field(out, "KeptCodePlanes"), float(np.mean(dice)), load()))
    sys.stdout.flush()


step("1. the slice, fresh pipeline")
seeds.RandomSeed = 1
before = time.perf_counter()
seeds.UpdatePipeline()
print("  (Seeds From Labels again over the whole volume, not counted: %.2f s)" % (time.perf_counter() - before))
step("2. other seeds on the same slice")
forest.RandomSeed = 1
step("3. another forest, the same seeds")
