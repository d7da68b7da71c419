"""Filter Bank Features (defaults, 50 arrays) and a Forest Classifier on a Synthetic Scene too
large for the whole volume's features: the forest streams them in z-slabs (StreamVoxels 0, the
default, chooses it); with --csc-first, Hierarchical CSC Features (defaults) before the bank, which
then streams from CSC's whole-volume output. Prints the wall time of each stage, the slabs, the process's peak RSS and
the Dice of each class against the scene's truth; then one more stroke (the seeds change), and
one z slice through Extract Subset after it. One size per process. --precision sets the forest's
ProbabilityPrecision and the run prints the classification arrays' types and bytes; --first-only
stops after the first classification. Prints figures; not a test.

    Scripts/with-xvfb.sh pvbatch Testing/Benchmarks/StreamedClassification.py \\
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

parser = volume_arguments(__doc__)
parser.add_argument("--trees", type=int, default=100)
parser.add_argument("--stream-voxels", type=int, default=0, help="the forest's StreamVoxels (0: its automatic choice)")
parser.add_argument("--keep-codes", type=int, default=1, help="the forest's KeepStreamedCodes")
parser.add_argument("--precision", default="Automatic", choices=["Float", "8-bit", "Automatic"],
                    help="the forest's ProbabilityPrecision (the classification arrays in float or 8 bits)")
parser.add_argument("--first-only", action="store_true", help="stop after the first classification")
parser.add_argument("--csc-first", action="store_true",
                    help="Hierarchical CSC Features (defaults) before the bank: CSC codes the whole volume once, "
                         "the bank streams from it")
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())


def field(data, name):
    a = data.GetFieldData().GetArray(name)
    return a.GetValue(0) if a else float("nan")


def timed(what, proxy):
    start = time.perf_counter()
    proxy.UpdatePipeline()
    seconds = time.perf_counter() - start
    print("  %-44s %8.1f s   peak RSS %.2f GiB" % (what, seconds, peak_rss_gib()))
    return seconds


dims = dimensions(args.size)
print("%sFilter Bank Features + Forest Classifier (%d trees), %s %s, noise %s, StreamVoxels %d, KeepStreamedCodes %d"
      % ("Hierarchical CSC Features + " if args.csc_first else "", args.trees, args.scene, "x".join(map(str, dims)),
         args.noise, args.stream_voxels, args.keep_codes))
scene = SyntheticScene(Scene=args.scene, Dimensions=dims, NoiseLevel=args.noise)
seeds = SeedsFromLabels(Input=scene)
timed("scene and seeds (whole volume)", seeds)
volume = scene
if args.csc_first:
    volume = HierarchicalCSCFeatures(Input=scene)
    timed("CSC features, whole volume", volume)
bank = FilterBankFeatures(Input=volume)
forest = ForestClassifier(Input=bank, Seeds=seeds, NumberOfTrees=args.trees, StreamVoxels=args.stream_voxels,
                          KeepStreamedCodes=args.keep_codes, ProbabilityPrecision=args.precision)
total = timed("bank and forest, whole volume", forest)
out = forest.GetClientSideObject().GetOutputDataObject(0)
print("  slabs: %g to train, %g computed, %g planes of codes kept; quantise %.2f s, train %.2f s, predict %.2f s"
      % (field(out, "TrainedSlabs"), field(out, "ComputedSlabs"), field(out, "KeptCodePlanes"), field(out, "QuantiseSeconds"),
         field(out, "TrainSeconds"), field(out, "PredictSeconds")))
pd = out.GetPointData()
classification = [pd.GetArray(i) for i in range(pd.GetNumberOfArrays())
                  if pd.GetArrayName(i).startswith("Probability_") or pd.GetArrayName(i) in ("Label", "Confidence", "Uncertainty")]
print("  classification arrays (ProbabilityPrecision %s): %s, %.3f GiB"
      % (args.precision, ", ".join("%s %s" % (a.GetName(), a.GetDataTypeAsString()) for a in classification),
         sum(a.GetNumberOfValues() * a.GetDataTypeSize() for a in classification) / 2.0 ** 30))
label = vtk_to_numpy(out.GetPointData().GetArray("Label"))
truth = vtk_to_numpy(scene.GetClientSideObject().GetOutputDataObject(0).GetPointData().GetArray("TrueLabel"))
dice = dice_per_class(label, truth, background=0)
print("  Dice per class %s, mean %.4f" % (" ".join("%.4f" % d for d in dice), float(np.mean(dice))))
del label, truth
if args.first_only:
    sys.exit(0)

# one more stroke: other seeds (one more slice of the label volume)
seeds.NumberOfSlices = seeds.GetPropertyValue("NumberOfSlices") + 1
timed("one more slice of seeds, whole volume again", forest)
out = forest.GetClientSideObject().GetOutputDataObject(0)
print("  slabs: %g to train, %g computed" % (field(out, "TrainedSlabs"), field(out, "ComputedSlabs")))
z = dims[2] // 2
forest.RandomSeed = 1  # another forest, so that the slice is predicted, not cut from the volume
subset = ExtractSubset(Input=forest, VOI=[0, dims[0] - 1, 0, dims[1] - 1, z, z])
timed("another forest, one z slice (Extract Subset)", subset)
out = forest.GetClientSideObject().GetOutputDataObject(0)
print("  slabs: %g to train, %g computed; output extent %s" % (field(out, "TrainedSlabs"), field(out, "ComputedSlabs"),
                                                               list(out.GetExtent())))
