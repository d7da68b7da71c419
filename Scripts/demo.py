"""SparseVR's end-to-end demo, run by Scripts/demo.sh under pvbatch.

Synthetic Scene -> Filter Bank Features -> Hierarchical CSC Features (the default pipeline: both
feature sets chained) -> Forest Classifier on simulated strokes (Seeds From Labels) ->
Classification Accuracy -> Probabilistic Volume rendering; with the same seeds and forest, the
filter bank alone, CSC alone and the paper's baseline (Tzeng11 intensity features) for
comparison. Writes, in --output:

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
                    help="let CSC Auto decide from the seeds whether CSC adds to the bank and with which "
                         "model, and the forest its size")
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


def mean_dice(forest):
    table = servermanager.Fetch(ClassificationAccuracy(Input=forest))
    return table, round(table.GetFieldData().GetArray("MeanDice").GetValue(0), 4)


scene = timed("scene", SyntheticScene(Scene=args.scene, Dimensions=[args.size] * 3, NoiseLevel=args.noise))
# the paper's "voxel selection (N slices)": every voxel one voxel inside its class on 3 slices
seeds = timed("seeds", SeedsFromLabels(Input=scene, NumberOfSlices=3, ErosionRadius=1,
                                       MaxSeedsPerClassAndSlice=0))
# the default pipeline: the filter bank, then CSC on the same volume (each passes its input's
# arrays through), and the forest on all of them; --auto lets CSC decide from the seeds whether it
# adds anything to the bank, and which model, and the forest its size
bank = timed("bank_features", FilterBankFeatures(Input=scene))
features = HierarchicalCSCFeatures(Input=bank)
if args.auto:
    features.Auto = 1
    features.Seeds = seeds
timed("csc_features", features)
metrics["seconds"]["features"] = round(metrics["seconds"]["bank_features"] + metrics["seconds"]["csc_features"], 3)
trees = 0 if args.auto else args.trees
forest = timed("forest", ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=trees))
accuracy = timed("accuracy", ClassificationAccuracy(Input=forest))

metrics["pipeline"] = "FilterBankFeatures -> HierarchicalCSCFeatures%s -> ForestClassifier" % (
    " (Auto, Seeds)" if args.auto else "")
metrics["csc"] = {p: features.GetPropertyValue(p) for p in
                  ("Levels", "AtomsPerLevel", "Lambda", "LearningIterations", "CodingIterations",
                   "BlackoutFraction")}
metrics["csc"]["FilterSizes"] = [int(v) for v in features.FilterSizes]
metrics["csc"]["Boundary"] = features.GetProperty("Boundary").GetData()
metrics["csc"]["Responses"] = features.GetProperty("Responses").GetData()
forest_data = servermanager.Fetch(forest)
if args.auto:
    # what Auto chose, not the (ignored) properties
    for name in ("AutoModel", "AutoFeatures", "AutoFeatureScores"):
        if forest_data.GetFieldData().GetAbstractArray(name) is not None:
            metrics["csc"][name] = field(forest_data, name)
    chosen = servermanager.Fetch(features, idx=1)  # the dictionary: one block of atoms per level
    metrics["csc"]["Levels"] = chosen.GetNumberOfBlocks()
    metrics["csc"]["FilterSizes"] = [chosen.GetBlock(m).GetDimensions()[0] for m in range(chosen.GetNumberOfBlocks())]
    metrics["csc"]["AtomsPerLevel"] = (chosen.GetBlock(0).GetPointData().GetNumberOfArrays()
                                       if chosen.GetNumberOfBlocks() else 0)
names = field(forest_data, "LabelNames")
metrics["classes"] = names
metrics["features"] = len(field(forest_data, "FeatureNames"))
metrics["seeds_per_class"] = dict(zip(names, [int(v) for v in field(forest_data, "SeedsPerClass")]))
metrics["forest"] = {"trees": int(field(forest_data, "NumberOfTrees")[0]),
                     "oob_accuracy": round(field(forest_data, "OOBAccuracy")[0], 4),
                     "train_s": round(field(forest_data, "TrainSeconds")[0], 3),
                     "predict_s": round(field(forest_data, "PredictSeconds")[0], 3)}
table, metrics["mean_dice"] = mean_dice(forest)
dice = table.GetColumnByName("Dice")
metrics["dice"] = {names[r]: round(dice.GetValue(r), 4) for r in range(table.GetNumberOfRows())}

# the alternatives side by side, same seeds and forest: the bank alone, CSC alone (its defaults,
# on the volume) and the paper's baseline, Tzeng et al.'s intensity features
metrics["comparison"] = {"Bank+CSC" if not args.auto else "Auto": {
    "features_s": metrics["seconds"]["features"], "forest_s": metrics["seconds"]["forest"],
    "mean_dice": metrics["mean_dice"]}}
csc_alone = None
for name, make in (("FilterBank", lambda: bank),
                   ("CSC", lambda: HierarchicalCSCFeatures(Input=scene)),
                   ("Tzeng11", lambda: IntensityFeatures(Input=scene, Method="Tzeng11"))):
    alternative = make()
    start = time.perf_counter()
    alternative.UpdatePipeline()
    seconds = metrics["seconds"]["bank_features"] if name == "FilterBank" else time.perf_counter() - start
    start = time.perf_counter()
    alternative_forest = ForestClassifier(Input=alternative, Seeds=seeds, NumberOfTrees=trees)
    alternative_forest.UpdatePipeline()
    forest_seconds = time.perf_counter() - start
    metrics["comparison"][name] = {"features_s": round(seconds, 3), "forest_s": round(forest_seconds, 3),
                                   "mean_dice": mean_dice(alternative_forest)[1]}
    if name == "CSC":
        csc_alone = alternative
metrics["tzeng11_mean_dice"] = metrics["comparison"]["Tzeng11"]["mean_dice"]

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

# the default pipeline's dictionary (CSC alone's when Auto computed no CSC)
dictionary = servermanager.Fetch(features, idx=1)
if dictionary.GetNumberOfBlocks() == 0:
    dictionary = servermanager.Fetch(csc_alone, idx=1)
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
