"""One run of the distributed pipeline benchmark: Synthetic Scene -> Hierarchical CSC Features
(default model unless told) -> Seeds From Labels -> Forest Classifier -> Classification Accuracy,
on however many ranks it is started on. Run it with pvbatch --symmetric (every rank then prints
its own figures) under mpiexec, or with plain pvbatch for one process:

    mpiexec -np 2 pvbatch --symmetric DistributedPipeline.py --plugin <SparseVR.so> --size 128

Each rank prints one line "RANK <json>": rank, ranks, its piece, the seconds of the CSC features
and of the forest (wall, this rank), its peak resident memory (VmHWM) after the features and at
the end; rank 0 also prints "RESULT <json>" with the settings and the mean Dice. --features-only
stops after the features (peak memory of the CSC stage alone).
"""

import argparse
import json
import sys
import time

from paraview import servermanager
from paraview.simple import LoadPlugin
from vtkmodules.vtkParallelCore import vtkMultiProcessController

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--size", type=int, default=128)
parser.add_argument("--scene", default="BallsAndRods")
parser.add_argument("--noise", type=float, default=0.3)
parser.add_argument("--block-voxels", type=int, default=0)
parser.add_argument("--block-halo", type=float, default=2.0)
parser.add_argument("--distributed-coding", choices=["slabs", "blocks"], default="slabs",
                    help="how N ranks code (DistributedCoding); one process ignores it")
parser.add_argument("--levels", type=int, default=3)
parser.add_argument("--atoms", type=int, default=12)
parser.add_argument("--filter-sizes", default="7,15,31")
parser.add_argument("--trees", type=int, default=50)
parser.add_argument("--features-only", action="store_true")
parser.add_argument("--feature-folder", default="", help="keep the feature arrays in files there (FeatureFolder)")
args, _ = parser.parse_known_args()
LoadPlugin(args.plugin, remote=False, ns=globals())

controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId() if controller else 0
ranks = controller.GetNumberOfProcesses() if controller else 1


def peak_rss_mib():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


sizes = [int(s) for s in args.filter_sizes.split(",")]
scene = SyntheticScene(Scene=args.scene, Dimensions=[args.size] * 3, NoiseLevel=args.noise)
features = HierarchicalCSCFeatures(Input=scene, Levels=args.levels, AtomsPerLevel=args.atoms,
                                   FilterSizes=sizes, BlockVoxels=args.block_voxels, BlockHalo=args.block_halo,
                                   DistributedCoding=0 if args.distributed_coding == "slabs" else 1,
                                   FeatureFolder=args.feature_folder)
start = time.time()
features.UpdatePipeline()
feature_seconds = time.time() - start
feature_peak = peak_rss_mib()
piece = features.GetClientSideObject().GetOutputDataObject(0).GetExtent()
blocks = features.GetClientSideObject().GetOutputDataObject(0).GetFieldData().GetArray("CSC_Blocks")
line = dict(rank=rank, ranks=ranks, piece=list(piece), features_s=round(feature_seconds, 2),
            features_peak_mib=round(feature_peak, 1), blocks=int(blocks.GetValue(0)) if blocks else -1)
mean_dice = float("nan")
if not args.features_only:
    seeds = SeedsFromLabels(Input=scene, NumberOfSlices=3)
    forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=args.trees)
    accuracy = ClassificationAccuracy(Input=forest)
    start = time.time()
    accuracy.UpdatePipeline()
    line["forest_s"] = round(time.time() - start, 2)
    table = accuracy.GetClientSideObject().GetOutputDataObject(0)
    mean_dice = table.GetFieldData().GetArray("MeanDice").GetValue(0)
line["peak_mib"] = round(peak_rss_mib(), 1)
print("RANK " + json.dumps(line), flush=True)
if rank == 0:
    print("RESULT " + json.dumps(dict(size=args.size, scene=args.scene, noise=args.noise, ranks=ranks,
                                      block_voxels=args.block_voxels, block_halo=args.block_halo,
                                      distributed_coding=args.distributed_coding,
                                      feature_folder=bool(args.feature_folder),
                                      levels=args.levels, atoms=args.atoms, filter_sizes=sizes,
                                      trees=args.trees, mean_dice=mean_dice)), flush=True)
sys.stdout.flush()
