"""SparseVR's end-to-end demo, run by Scripts/demo.sh under pvbatch.

Synthetic Scene -> Hierarchical CSC Features -> Seeds From Labels (simulated strokes) -> Forest
Classifier -> Classification Accuracy -> Probabilistic Volume rendering, and the paper's baseline
(Tzeng11 intensity features with the same forest) for comparison. Writes, in --output:

    sparsevr-demo.png    the classified scene as a Probabilistic Volume
    sparsevr-atoms.png   middle slices of a few learned atoms of every level
    metrics.json         settings, timings, memory, seeds and Dice per class

Every stage is the plugin's own filter, driven exactly as a user's pvpython script would drive it.
"""

import argparse
import json
import os
import time

from paraview import servermanager
from paraview.simple import CreateView, LoadPlugin, SaveScreenshot

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--plugin", required=True, help="path of the built SparseVR plugin library")
parser.add_argument("--output", required=True, help="folder for the images and the metrics file")
parser.add_argument("--scene", default="BallsAndRods", help="Synthetic Scene to classify")
parser.add_argument("--size", type=int, default=64, help="voxels per axis")
parser.add_argument("--noise", type=float, default=0.3, help="noise level relative to contrast")
parser.add_argument("--trees", type=int, default=100, help="trees of the forest")
parser.add_argument("--auto", action="store_true",
                    help="let CSC Auto choose levels, atoms and filter sizes, and the forest its size")
args = parser.parse_args()

LoadPlugin(args.plugin, remote=False, ns=globals())
import sparsevr_volume  # noqa: E402  (ships inside the plugin)

os.makedirs(args.output, exist_ok=True)
metrics = {"scene": args.scene, "dimensions": [args.size] * 3, "noise": args.noise, "seconds": {}}


def timed(stage, proxy):
    start = time.perf_counter()
    proxy.UpdatePipeline()
    metrics["seconds"][stage] = round(time.perf_counter() - start, 3)
    return proxy


def field(data, name):
    array = data.GetFieldData().GetAbstractArray(name)
    return [array.GetVariantValue(i).ToString() if array.IsA("vtkStringArray") else array.GetTuple1(i)
            for i in range(array.GetNumberOfValues() if array.IsA("vtkStringArray") else array.GetNumberOfTuples())]


scene = timed("scene", SyntheticScene(Scene=args.scene, Dimensions=[args.size] * 3, NoiseLevel=args.noise))
features = timed("csc_features", HierarchicalCSCFeatures(Input=scene, Auto=int(args.auto)))
# the paper's "voxel selection (N slices)": every voxel one voxel inside its class on 3 slices
seeds = timed("seeds", SeedsFromLabels(Input=scene, NumberOfSlices=3, ErosionRadius=1,
                                       MaxSeedsPerClassAndSlice=0))
trees = 0 if args.auto else args.trees
forest = timed("forest", ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=trees))
accuracy = timed("accuracy", ClassificationAccuracy(Input=forest))

metrics["csc"] = {p: features.GetPropertyValue(p) for p in
                  ("Levels", "AtomsPerLevel", "Lambda", "LearningIterations", "CodingIterations",
                   "BlackoutFraction")}
metrics["csc"]["FilterSizes"] = [int(v) for v in features.FilterSizes]
metrics["csc"]["Boundary"] = features.GetProperty("Boundary").GetData()
forest_data = servermanager.Fetch(forest)
if args.auto:
    # what Auto chose, not the (ignored) properties
    reasons = field(forest_data, "AutoModel")
    metrics["csc"]["AutoModel"] = reasons
    chosen = servermanager.Fetch(features, idx=1)  # the dictionary: one block of atoms per level
    metrics["csc"]["Levels"] = chosen.GetNumberOfBlocks()
    metrics["csc"]["FilterSizes"] = [chosen.GetBlock(m).GetDimensions()[0] for m in range(chosen.GetNumberOfBlocks())]
    metrics["csc"]["AtomsPerLevel"] = chosen.GetBlock(0).GetPointData().GetNumberOfArrays()
names = field(forest_data, "LabelNames")
metrics["classes"] = names
metrics["features"] = len(field(forest_data, "FeatureNames"))
metrics["seeds_per_class"] = dict(zip(names, [int(v) for v in field(forest_data, "SeedsPerClass")]))
metrics["forest"] = {"trees": int(field(forest_data, "NumberOfTrees")[0]),
                     "oob_accuracy": round(field(forest_data, "OOBAccuracy")[0], 4),
                     "train_s": round(field(forest_data, "TrainSeconds")[0], 3),
                     "predict_s": round(field(forest_data, "PredictSeconds")[0], 3)}
table = servermanager.Fetch(accuracy)
dice = table.GetColumnByName("Dice")
metrics["dice"] = {names[r]: round(dice.GetValue(r), 4) for r in range(table.GetNumberOfRows())}
metrics["mean_dice"] = round(table.GetFieldData().GetArray("MeanDice").GetValue(0), 4)

# the paper's comparison method, side by side: Tzeng et al.'s intensity features, same forest
baseline = timed("tzeng11_features", IntensityFeatures(Input=scene, Method="Tzeng11"))
baseline_forest = timed("tzeng11_forest", ForestClassifier(Input=baseline, Seeds=seeds, NumberOfTrees=trees))
baseline_table = servermanager.Fetch(ClassificationAccuracy(Input=baseline_forest))
metrics["tzeng11_mean_dice"] = round(baseline_table.GetFieldData().GetArray("MeanDice").GetValue(0), 4)

# --- the rendering -------------------------------------------------------------------------------
view = CreateView("RenderView")
view.ViewSize = [900, 900]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.08, 0.08, 0.12]
display = sparsevr_volume.show(forest, view, Shading=1)
center = (args.size - 1) / 2.0
view.CameraFocalPoint = [center] * 3
view.CameraPosition = [center + 1.25 * args.size, center - 0.95 * args.size, center + 1.05 * args.size]
view.CameraViewUp = [0, 0, 1]
view.CameraViewAngle = 30
start = time.perf_counter()
SaveScreenshot(os.path.join(args.output, "sparsevr-demo.png"), view, ImageResolution=[900, 900])
metrics["seconds"]["render"] = round(time.perf_counter() - start, 3)

# --- a few learned atoms: the middle slice of the first eight atoms of each level ---------------
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

dictionary = servermanager.Fetch(features, idx=1)
levels = dictionary.GetNumberOfBlocks()
shown = 8
fig, axes = plt.subplots(levels, shown, figsize=(1.4 * shown, 1.55 * levels), squeeze=False)
for m in range(levels):
    block = dictionary.GetBlock(m)
    nx, ny, nz = block.GetDimensions()
    for k in range(shown):
        ax = axes[m][k]
        ax.axis("off")
        array = block.GetPointData().GetArray("Atom_%d" % k)
        if array is None:
            continue
        atom = vtk_to_numpy(array).reshape(nz, ny, nx)
        limit = abs(atom).max() or 1.0
        ax.imshow(atom[nz // 2], cmap="RdBu_r", vmin=-limit, vmax=limit, interpolation="nearest")
        if k == 0:
            ax.set_title("level %d (%d^3)" % (m + 1, nx), fontsize=8, loc="left")
fig.tight_layout()
fig.savefig(os.path.join(args.output, "sparsevr-atoms.png"), dpi=100)

with open("/proc/self/status") as status:
    for line in status:
        if line.startswith("VmHWM:"):
            metrics["peak_rss_mib"] = round(int(line.split()[1]) / 1024.0, 1)
with open(os.path.join(args.output, "metrics.json"), "w") as f:
    json.dump(metrics, f, indent=2)
print(json.dumps(metrics, indent=2))
