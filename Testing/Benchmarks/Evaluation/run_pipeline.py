"""One evaluation run, executed by pvbatch in a process of its own (so that its peak memory is
its own): volume -> features -> forest trained on seeds -> Classification Accuracy.

    pvbatch run_pipeline.py --plugin <SparseVR.so> --spec '<json>'

prints one line "RESULT <json>" with the spec, the stage timings, the peak resident memory and
the Dice of every class. The spec's keys are documented in evaluate.py (RunSpec).
"""

import argparse
import json
import math
import os
import statistics
import sys
import time

from paraview import servermanager
from paraview.simple import LoadPlugin, TrivialProducer, XMLImageDataReader

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--spec", required=True)
parser.add_argument("--data-dir", default="")
args = parser.parse_args()
spec = json.loads(args.spec)
LoadPlugin(args.plugin, remote=False, ns=globals())  # SyntheticScene, ForestClassifier, ...


def peak_rss_mib():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def field_value(data, name, default=float("nan")):
    array = data.GetFieldData().GetAbstractArray(name)
    if array is None or array.GetNumberOfValues() == 0:
        return default
    return array.GetVariantValue(0).ToDouble()


def numpy_of(data, name):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    return vtk_to_numpy(data.GetPointData().GetArray(name))


def producer_of(image):
    """A pipeline source holding an image built in this script (builtin session only)."""
    source = TrivialProducer()
    source.GetClientSideObject().SetOutput(image)
    source.UpdatePipeline()
    return source


def run(spec):
    result = dict(spec)
    timings = {}

    # --- the volume ---------------------------------------------------------------------------------
    start = time.perf_counter()
    if spec["scene"].startswith("file:"):
        path = os.path.join(args.data_dir, spec["scene"][len("file:"):])
        volume = XMLImageDataReader(FileName=[path])
        volume.UpdatePipeline()
    else:
        volume = SyntheticScene(Scene=spec["scene"], Dimensions=spec["size"] if isinstance(spec["size"], list) else [spec["size"]] * 3,
                                NoiseLevel=spec["noise"], RandomSeed=spec.get("scene_seed", 0))
        volume.UpdatePipeline()
    timings["volume_s"] = time.perf_counter() - start

    # --- the seeds ----------------------------------------------------------------------------------
    seeding = spec.get("seeding", {})
    if seeding.get("given"):
        seeds = volume  # the file carries a Seeds array drawn by the team
    else:
        seeds = SeedsFromLabels(Input=volume, NumberOfSlices=seeding.get("slices", 3),
                                MaxSeedsPerClassAndSlice=seeding.get("max_per_class", 300),
                                ErosionRadius=seeding.get("erosion", 2),
                                RandomSeed=seeding.get("seed", 0))
        seeds.UpdatePipeline()
        imbalance = seeding.get("imbalance", 1.0)
        if imbalance != 1.0:
            # keep all background seeds and 1/imbalance of every other class's (strokes are unbalanced)
            import numpy as np
            from vtkmodules.vtkCommonDataModel import vtkImageData
            from vtkmodules.util.numpy_support import numpy_to_vtk
            data = servermanager.Fetch(seeds)
            s = numpy_of(data, "Seeds").copy()
            rng = np.random.default_rng(seeding.get("seed", 0) + 1000)
            foreground = np.nonzero(s > 1)[0]
            drop = rng.choice(foreground, size=int(round(len(foreground) * (1 - 1 / imbalance))), replace=False)
            s[drop] = 0
            image = vtkImageData()
            image.ShallowCopy(data)
            array = numpy_to_vtk(s.astype(np.int32), deep=1)
            array.SetName("Seeds")
            image.GetPointData().RemoveArray("Seeds")
            image.GetPointData().AddArray(array)
            seeds = producer_of(image)
    seed_data = servermanager.Fetch(seeds)
    seed_values = numpy_of(seed_data, "Seeds")
    result["seed_count"] = int((seed_values > 0).sum())

    # --- features -----------------------------------------------------------------------------------
    # Tzeng11 | Kniss3: intensity features; FilterBank: Filter Bank Features (defaults); CSC-*: CSC on
    # the volume alone; Bank+CSC: the default pipeline (Filter Bank Features, then Hierarchical CSC
    # Features chained); Auto: the same chain with CSC Auto and the seeds on its Seeds port.
    # CSC properties absent from the spec keep the filter's defaults.
    method = spec["method"]


    def csc_filter(upstream):
        csc = spec.get("csc", {})
        features = HierarchicalCSCFeatures(Input=upstream)
        for key, prop in (("levels", "Levels"), ("atoms", "AtomsPerLevel"), ("filter_sizes", "FilterSizes"),
                          ("blackout", "BlackoutFraction"), ("learning_iterations", "LearningIterations"),
                          ("coding_iterations", "CodingIterations"), ("seed", "RandomSeed"),
                          ("learning_voxels", "LearningVoxels"), ("tolerance", "Tolerance"),
                          ("level_resolution", "LevelResolution")):
            if key in csc:
                setattr(features, prop, csc[key])
        if "responses" in csc:
            features.Responses = csc["responses"]
        if not csc.get("hierarchical", True):
            features.Hierarchical = 0
        if method == "Auto":
            features.Auto = csc.get("auto", 1)  # Hierarchical CSC Features' Auto mode (evaluate.py, AUTO_MODES)
            features.Seeds = seeds
        return features


    start = time.perf_counter()
    # the process's CPU time (all threads) beside the wall time: on a machine shared with other
    # jobs the wall time of a run follows their load, its CPU time much less
    cpu_start = time.process_time()
    if method in ("Tzeng11", "Kniss3"):
        features = IntensityFeatures(Input=volume, Method=method)
    elif method == "FilterBank":
        features = FilterBankFeatures(Input=volume)
    elif method in ("Bank+CSC", "Auto"):
        bank = FilterBankFeatures(Input=volume)
        bank.UpdatePipeline()
        timings["bank_s"] = time.perf_counter() - start
        timings["bank_cpu_s"] = time.process_time() - cpu_start
        features = csc_filter(bank)
    else:
        features = csc_filter(volume)
    features.UpdatePipeline()
    timings["feature_s"] = time.perf_counter() - start
    timings["feature_cpu_s"] = time.process_time() - cpu_start
    if "csc" in spec or method in ("Bank+CSC", "Auto"):
        # the model actually used (Auto's choice, or the filter's defaults), so that the run is
        # charted and listed with its model size
        feature_data = features.GetClientSideObject().GetOutputDataObject(0)  # builtin session: no copy
        if method == "Auto":
            for key, name in (("auto_model", "AutoModel"), ("auto_features", "AutoFeatures"),
                              ("auto_feature_scores", "AutoFeatureScores"),
                              ("auto_level_resolution", "AutoLevelResolution"),
                              ("auto_feature_confidence", "AutoFeatureConfidence")):
                array = feature_data.GetFieldData().GetAbstractArray(name)
                if array is not None:
                    result[key] = [array.GetVariantValue(i).ToString() if array.IsA("vtkStringArray")
                                   else array.GetVariantValue(i).ToDouble() for i in range(array.GetNumberOfValues())]
        names = [feature_data.GetPointData().GetArrayName(a) for a in range(feature_data.GetPointData().GetNumberOfArrays())]
        levels = len([n for n in names if n.startswith("CSC_L") and n.endswith("_00")])
        atoms = len([n for n in names if n.startswith("CSC_L1_") and not n.endswith("_Pooled")])
        if atoms == 0:
            atoms = len([n for n in names if n.startswith("CSC_L1_")])
        sizes = []
        if levels:
            dictionary = features.GetClientSideObject().GetOutputDataObject(1)
            sizes = [dictionary.GetBlock(m).GetDimensions()[0] for m in range(dictionary.GetNumberOfBlocks())]
        result["csc"] = dict(spec.get("csc", {}), levels=levels, atoms=atoms, filter_sizes=sizes,
                             blackout=features.BlackoutFraction)
        result["feature_count"] = len([n for n in names if n.startswith(("CSC_", "FB_", "Position_"))])

    # --- forest -------------------------------------------------------------------------------------
    forest_spec = spec.get("forest", {})
    start = time.perf_counter()
    cpu_forest = time.process_time()
    forest = ForestClassifier(Input=features, Seeds=seeds)
    forest.NumberOfTrees = forest_spec.get("trees", 100)
    forest.RandomSeed = forest_spec.get("seed", 0)
    if "max_depth" in forest_spec:
        forest.MaxDepth = forest_spec["max_depth"]
    if "min_samples_leaf" in forest_spec:
        forest.MinSamplesLeaf = forest_spec["min_samples_leaf"]
    forest.UpdatePipeline()
    timings["forest_s"] = time.perf_counter() - start
    timings["forest_cpu_s"] = time.process_time() - cpu_forest
    forest_data = servermanager.Fetch(forest)
    for key, name in (("train_s", "TrainSeconds"), ("predict_s", "PredictSeconds"),
                      ("oob_accuracy", "OOBAccuracy"), ("trees_used", "NumberOfTrees")):
        result[key] = field_value(forest_data, name)

    # --- accuracy -----------------------------------------------------------------------------------
    accuracy = ClassificationAccuracy(Input=forest)
    table = servermanager.Fetch(accuracy)
    names = [table.GetColumnByName("Name").GetValue(r) for r in range(table.GetNumberOfRows())]
    dice = [table.GetColumnByName("Dice").GetValue(r) for r in range(table.GetNumberOfRows())]
    result["class_names"] = names
    result["dice"] = {n: (None if math.isnan(d) else d) for n, d in zip(names, dice)}
    result["mean_dice"] = field_value(table, "MeanDice")
    # more forests on the same features and seeds (spec forest.extra_seeds): one forest's Dice
    # moves by 0.003-0.040 per case with its RandomSeed, more than the differences a 0.01 target
    # asks about; the run then reports the mean over all its forests and their spread (the
    # per-class Dice, the labels and the timings stay the first forest's)
    extra = forest_spec.get("extra_seeds", [])
    if extra:
        values = [result["mean_dice"]]
        for forest_seed in extra:
            forest.RandomSeed = forest_seed
            values.append(field_value(servermanager.Fetch(accuracy), "MeanDice"))
        forest.RandomSeed = forest_spec.get("seed", 0)
        result["mean_dice_first_forest"] = values[0]
        result["mean_dice"] = statistics.mean(values)
        result["mean_dice_std"] = statistics.stdev(values)
        result["forest_seeds"] = len(values)
    labels = numpy_of(forest_data, "Label")
    result["predicted_classes"] = int(len(set(labels.tolist())))
    finite = True
    for a in range(forest_data.GetPointData().GetNumberOfArrays()):
        name = forest_data.GetPointData().GetArrayName(a)
        if name.startswith("Probability_") or name.startswith("CSC_"):
            import numpy as np
            finite = finite and bool(np.isfinite(numpy_of(forest_data, name)).all())
    result["finite"] = finite
    result.update({k: round(v, 4) for k, v in timings.items()})
    # what a user waits for once the volume is loaded: features, then the forest (train + predict)
    result["total_s"] = round(timings["feature_s"] + timings["forest_s"], 4)
    # the same in CPU seconds (all threads): what compares runs made while other jobs load the machine
    result["total_cpu_s"] = round(timings["feature_cpu_s"] + timings["forest_cpu_s"], 4)
    result["peak_rss_mib"] = round(peak_rss_mib(), 1)
    return result


def delete_all():
    """Frees a run's proxies before the next run in the same process."""
    from paraview.simple import Delete, GetSources
    for _ in range(10):
        sources = list(GetSources().values())
        if not sources:
            return
        for source in sources:
            try:
                Delete(source)
            except Exception:
                pass  # still used by a downstream filter: deleted in the next round


# one spec per process for the main grid (its peak RSS is its own); a list runs in one process
# (the stability sweeps: Dice only, without a pvbatch start for every run)
specs = spec if isinstance(spec, list) else [spec]
for one in specs:
    result = run(one)
    if len(specs) > 1:
        result["peak_rss_mib"] = None  # the process's, not the run's
    print("RESULT " + json.dumps(result))
    sys.stdout.flush()
    delete_all()
