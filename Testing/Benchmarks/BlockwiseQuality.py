"""Blockwise CSC coding against whole-volume coding, by what the user sees: the forest's mean Dice.
For each scene the default CSC features are computed once whole and once in blocks (BlockVoxels,
BlockHalo). A forest's Dice moves by a few hundredths with its random seed alone (its quantile
bins and trees follow any change of the features), so the comparison is made two ways for each of
several forest seeds on the same seeds (Seeds From Labels):
- applied: the forest trained on the whole-volume features classifies the blockwise features
  (Apply Forest: the same trees, only the features differ), against the same forest on the
  whole-volume features; meaningful with --same-dictionary (the blockwise run codes with the
  whole run's dictionary, so each atom's feature means the same): it measures the coding alone;
- trained: a forest trained on the blockwise features, against one trained on the whole-volume
  features with the same seed: the whole effect, with dictionaries learned blockwise (levels 2
  and up learn from blockwise reconstructions, so their atoms differ, and atom k's feature is
  another feature: only retrained forests compare).

    pvbatch BlockwiseQuality.py --plugin <SparseVR.so> --size 128

prints "RESULT <json>" per scene and halo and a summary per halo.
"""

import argparse
import json
import os
import tempfile
import time

import numpy as np
from paraview import servermanager
from paraview.simple import Delete, LoadPlugin, OutputPort
from vtkmodules.util.numpy_support import vtk_to_numpy

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--size", type=int, default=128)
parser.add_argument("--scenes", default="BallsAndRods,Tubes,Alphabet,NoisySpiral")
parser.add_argument("--noise", type=float, default=0.3)
parser.add_argument("--block-voxels", type=int, default=0, help="0: half the volume (two blocks, as two ranks)")
parser.add_argument("--block-halos", default="1,2")
parser.add_argument("--forest-seeds", type=int, default=3)
parser.add_argument("--trees", type=int, default=50)
parser.add_argument("--same-dictionary", action="store_true")
args, _ = parser.parse_known_args()
LoadPlugin(args.plugin, remote=False, ns=globals())

block_voxels = args.block_voxels or args.size ** 3 // 2
halos = [float(h) for h in args.block_halos.split(",")]
model = os.path.join(tempfile.mkdtemp(), "quality.svrf")


def dice(proxy):
    accuracy = ClassificationAccuracy(Input=proxy)
    accuracy.UpdatePipeline()
    value = accuracy.GetClientSideObject().GetOutputDataObject(0).GetFieldData().GetArray("MeanDice").GetValue(0)
    Delete(accuracy)
    return value


def labels(proxy):
    return vtk_to_numpy(proxy.GetClientSideObject().GetOutputDataObject(0).GetPointData().GetArray("Label")).copy()


summary = {h: {"applied": [], "trained": []} for h in halos}
for name in args.scenes.split(","):
    scene = SyntheticScene(Scene=name, Dimensions=[args.size] * 3, NoiseLevel=args.noise)
    seeds = SeedsFromLabels(Input=scene, NumberOfSlices=3)
    whole = HierarchicalCSCFeatures(Input=scene)
    start = time.time()
    whole.UpdatePipeline()
    whole_seconds = time.time() - start
    for halo in halos:
        blocked = HierarchicalCSCFeatures(Input=scene, BlockVoxels=block_voxels, BlockHalo=halo)
        if args.same_dictionary:
            blocked.Dictionary = OutputPort(whole, 1)
        start = time.time()
        blocked.UpdatePipeline()
        seconds = time.time() - start
        blocks = blocked.GetClientSideObject().GetOutputDataObject(0).GetFieldData().GetArray("CSC_Blocks").GetValue(0)
        rows = []
        for s in range(args.forest_seeds):
            forest = ForestClassifier(Input=whole, Seeds=seeds, NumberOfTrees=args.trees, RandomSeed=s, ModelFileName=model)
            whole_dice = dice(forest)
            applied = ApplyForest(Input=blocked, ModelFileName=model)
            applied_dice = dice(applied) if args.same_dictionary else float("nan")
            agree = float(np.mean(labels(forest) == labels(applied))) if args.same_dictionary else float("nan")
            retrained = ForestClassifier(Input=blocked, Seeds=seeds, NumberOfTrees=args.trees, RandomSeed=s)
            trained_dice = dice(retrained)
            rows.append((whole_dice, applied_dice, trained_dice, agree))
            for p in (retrained, applied, forest):
                Delete(p)
        w, a, t, g = (float(np.mean([r[i] for r in rows])) for i in range(4))
        summary[halo]["applied"].append(a - w)
        summary[halo]["trained"].append(t - w)
        print("RESULT " + json.dumps(dict(scene=name, size=args.size, noise=args.noise, blocks=blocks, halo=halo,
                                          same_dictionary=args.same_dictionary,
                                          whole_dice=round(w, 4), applied_dice=round(a, 4), trained_dice=round(t, 4),
                                          applied_difference=round(a - w, 4), trained_difference=round(t - w, 4),
                                          label_agreement=round(g, 4), whole_s=round(whole_seconds, 1),
                                          block_s=round(seconds, 1), per_seed=[[round(v, 4) for v in r] for r in rows])),
              flush=True)
        Delete(blocked)
    Delete(whole)
for halo, d in summary.items():
    print("SUMMARY halo %.2f over %d scenes: mean Dice difference (blocks - whole) applied %+.4f (largest |d| %.4f), "
          "trained %+.4f (largest |d| %.4f)" % (halo, len(d["applied"]), np.mean(d["applied"]), np.max(np.abs(d["applied"])),
                                                 np.mean(d["trained"]), np.max(np.abs(d["trained"]))), flush=True)
