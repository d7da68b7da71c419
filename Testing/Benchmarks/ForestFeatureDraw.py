"""Forest Classifier's FeaturesPerSplit 0 (floor(sqrt(F)) per split) against -1 (mixed: every other
tree draws 2 features per split, the others F/4), on the default pipeline's features and on the
filter bank's alone.

    pvbatch ForestFeatureDraw.py --plugin build/lib/paraview-5.11/plugins/SparseVR/SparseVR.so \
        [--scenes NAME,...] [--noises 0.25,0.4,0.6] [--scene-seeds 0,1] [--size 64] [--trees 100]
        [--data-dir DIR]  (adds em-membranes.vti and flair-lesion.vti of DIR with their own Seeds)
        [--draws sqrt,mixed] [--forest-seeds 0,1,2,3,4]

Per case (Synthetic Scene x noise x scene seed; Seeds From Labels with 3 slices, erosion 2, at
most 300 seeds per class and slice, its RandomSeed = the scene seed) it computes the default
pipeline once (Filter Bank Features, then Hierarchical CSC Features with their defaults) and
trains four forests on the same seeds: the bank's arrays alone and all arrays, each with both
draws. It prints one line per case, the mean Dice (Classification Accuracy) of each, and the
differences that matter: the pipeline over the bank, per draw, and how many cases fall more than
0.01 below the bank. With several --forest-seeds every forest is trained once per seed and the
Dice values are averaged; the line per case then also gives the spread (std over the forest
seeds) of the pipeline's gain over the bank, which is what one run of a case can tell apart.
"""

import argparse
import os
import statistics
import sys

from paraview import servermanager
from paraview.simple import Delete, LoadPlugin, XMLImageDataReader

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--scenes", default="Alphabet,BallsAndRods,Helix,NoisySpiral,OverlappingAlphabet,Shells,"
                                        "Textures,Tubes")
parser.add_argument("--noises", default="0.25,0.6")
parser.add_argument("--scene-seeds", default="0")
parser.add_argument("--size", type=int, default=64)
parser.add_argument("--trees", type=int, default=100)
parser.add_argument("--data-dir", default="")
parser.add_argument("--draws", default="sqrt,mixed")
parser.add_argument("--forest-seeds", default="0")
args = parser.parse_args()
FOREST_SEEDS = [int(s) for s in args.forest_seeds.split(",")]
LoadPlugin(args.plugin, remote=False, ns=globals())  # the SparseVR proxies


DRAWS = {k: v for k, v in (("sqrt", 0), ("mixed", -1)) if k in args.draws.split(",")}


def mean_dice(features, seeds, arrays, draw, forest_seed):
    forest = ForestClassifier(Input=features, Seeds=seeds, FeatureArrays=arrays, NumberOfTrees=args.trees,
                              FeaturesPerSplit=draw, RandomSeed=forest_seed)
    accuracy = ClassificationAccuracy(Input=forest)
    table = servermanager.Fetch(accuracy)
    value = table.GetFieldData().GetArray("MeanDice").GetValue(0)
    Delete(accuracy)
    Delete(forest)
    return value


def cases():
    for scene in [s for s in args.scenes.split(",") if s]:  # --scenes ,: the real volumes only
        for noise in [float(n) for n in args.noises.split(",")]:
            for seed in [int(s) for s in args.scene_seeds.split(",")]:
                volume = SyntheticScene(Scene=scene, Dimensions=[args.size] * 3, NoiseLevel=noise, RandomSeed=seed)
                seeds = SeedsFromLabels(Input=volume, NumberOfSlices=3, ErosionRadius=2,
                                        MaxSeedsPerClassAndSlice=300, RandomSeed=seed)
                yield "%s %.2f seed %d" % (scene, noise, seed), volume, seeds
    if args.data_dir:
        for name in ("em-membranes.vti", "flair-lesion.vti"):
            path = os.path.join(args.data_dir, name)
            if os.path.exists(path):
                volume = XMLImageDataReader(FileName=[path])
                yield name, volume, volume


rows = []
for name, volume, seeds in cases():
    pipeline = HierarchicalCSCFeatures(Input=FilterBankFeatures(Input=volume))
    pipeline.UpdatePipeline()
    data = servermanager.Fetch(pipeline)
    arrays = [data.GetPointData().GetArrayName(i) for i in range(data.GetPointData().GetNumberOfArrays())]
    bank = [a for a in arrays if a.startswith("FB_")]
    chain = [a for a in arrays if a.startswith(("FB_", "CSC_", "Position_"))]
    row = {"case": name}
    spread = {}
    for draw, value in DRAWS.items():
        per_seed = [(mean_dice(pipeline, seeds, bank, value, f), mean_dice(pipeline, seeds, chain, value, f))
                    for f in FOREST_SEEDS]
        row["bank " + draw] = statistics.mean([b for b, _ in per_seed])
        row["pipeline " + draw] = statistics.mean([p for _, p in per_seed])
        gains = [p - b for b, p in per_seed]
        spread[draw] = statistics.stdev(gains) if len(gains) > 1 else 0.0
    rows.append(row)
    print("%-28s %3d features  " % (name, len(chain)) + "   ".join(
        "%s: bank %.3f pipeline %.3f%s" % (draw, row["bank " + draw], row["pipeline " + draw],
                                          " (gain std %.3f)" % spread[draw] if len(FOREST_SEEDS) > 1 else "")
        for draw in DRAWS), flush=True)
    for proxy in list(servermanager.ProxyManager().GetProxiesInGroup("sources").values()):
        Delete(proxy)


print("\n%d cases, mean Dice: %s" % (len(rows), ", ".join(
    "%s %.4f" % (k, statistics.mean([r[k] for r in rows])) for k in rows[0] if k != "case")))
for draw in DRAWS:
    for base in DRAWS:
        gains = [r["pipeline " + draw] - r["bank " + base] for r in rows]
        print("pipeline %-5s - bank %-5s: mean %+.4f, worst %+.3f, cases below -0.01: %d" % (
            draw, base, statistics.mean(gains), min(gains), sum(g < -0.01 for g in gains)))
