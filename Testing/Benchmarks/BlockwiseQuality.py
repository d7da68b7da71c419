"""Blockwise CSC coding against whole-volume coding, by what the user sees: the forest's mean Dice.
For each scene, the default CSC features are computed once whole and once in blocks (BlockVoxels,
BlockHalo), and forests with several random seeds are trained on the same seeds (Seeds From Labels)
from each; a forest's Dice varies with its seed, so the comparison is between the means.

    pvbatch BlockwiseQuality.py --plugin <SparseVR.so> --size 128 --block-voxels 1048576

prints one line per scene and a summary, "RESULT <json>" lines for the README.
"""

import argparse
import json
import time

from paraview.simple import Delete, LoadPlugin

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--size", type=int, default=128)
parser.add_argument("--scenes", default="BallsAndRods,Tubes,Alphabet,NoisySpiral")
parser.add_argument("--noise", type=float, default=0.3)
parser.add_argument("--block-voxels", type=int, default=0, help="0: half the volume")
parser.add_argument("--block-halos", default="2")
parser.add_argument("--forest-seeds", type=int, default=3)
parser.add_argument("--trees", type=int, default=50)
args, _ = parser.parse_known_args()
LoadPlugin(args.plugin, remote=False, ns=globals())

block_voxels = args.block_voxels or args.size ** 3 // 2
halos = [float(h) for h in args.block_halos.split(",")]


def dice_of(features, seeds):
    values = []
    for s in range(args.forest_seeds):
        forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=args.trees, RandomSeed=s)
        accuracy = ClassificationAccuracy(Input=forest)
        accuracy.UpdatePipeline()
        values.append(accuracy.GetClientSideObject().GetOutputDataObject(0).GetFieldData().GetArray("MeanDice").GetValue(0))
        Delete(accuracy)
        Delete(forest)
    return sum(values) / len(values), values


summary = {h: [] for h in halos}
for name in args.scenes.split(","):
    scene = SyntheticScene(Scene=name, Dimensions=[args.size] * 3, NoiseLevel=args.noise)
    seeds = SeedsFromLabels(Input=scene, NumberOfSlices=3)
    whole = HierarchicalCSCFeatures(Input=scene)
    start = time.time()
    whole.UpdatePipeline()
    whole_seconds = time.time() - start
    whole_dice, whole_values = dice_of(whole, seeds)
    Delete(whole)
    for halo in halos:
        blocked = HierarchicalCSCFeatures(Input=scene, BlockVoxels=block_voxels, BlockHalo=halo)
        start = time.time()
        blocked.UpdatePipeline()
        seconds = time.time() - start
        blocks = blocked.GetClientSideObject().GetOutputDataObject(0).GetFieldData().GetArray("CSC_Blocks").GetValue(0)
        dice, values = dice_of(blocked, seeds)
        Delete(blocked)
        summary[halo].append(dice - whole_dice)
        print("RESULT " + json.dumps(dict(scene=name, size=args.size, noise=args.noise, blocks=blocks, halo=halo,
                                          whole_dice=round(whole_dice, 4), block_dice=round(dice, 4),
                                          difference=round(dice - whole_dice, 4), whole_s=round(whole_seconds, 1),
                                          block_s=round(seconds, 1), whole_dices=[round(v, 4) for v in whole_values],
                                          block_dices=[round(v, 4) for v in values])), flush=True)
for halo, differences in summary.items():
    mean = sum(differences) / len(differences)
    print("SUMMARY halo %.2f: mean Dice difference (blocks - whole) %+.4f over %d scenes, largest |difference| %.4f"
          % (halo, mean, len(differences), max(abs(d) for d in differences)), flush=True)
