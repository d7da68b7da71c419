"""Filter Bank Features (defaults, 50 arrays) and a Forest Classifier on a Synthetic Scene, run
under mpiexec (or on one process): prints the wall time of the bank and forest, the slabs every
rank streamed (StreamedSlabs) and the mean Dice of the gathered labels against the scene's
truth; under pvbatch --symmetric every rank prints its peak RSS and the CPU seconds it spent in
the bank and forest (user and system: on a machine other jobs share, the wall time depends on
their load, the CPU time less so; MPI's waiting polls, so it counts too). Prints figures; not a
test.

    mpiexec --allow-run-as-root --oversubscribe -np 2 -x OMP_NUM_THREADS=1 pvbatch --symmetric \\
        Testing/Benchmarks/MPIStreamedClassification.py \\
        --plugin build/lib/paraview-5.11/plugins/SparseVR/SparseVR.so --size 128 --stream-voxels 262144
"""

import os
import resource
import sys
import time

import numpy as np
from paraview import servermanager
from paraview.simple import *
from vtkmodules.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_volume import dice_per_class, dimensions, peak_rss_gib, volume_arguments  # noqa: E402

parser = volume_arguments(__doc__)
parser.add_argument("--trees", type=int, default=100)
parser.add_argument("--stream-voxels", type=int, default=0, help="the forest's StreamVoxels (0: its automatic choice)")
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())
process = servermanager.vtkProcessModule.GetProcessModule()
ranks = max(1, servermanager.ActiveConnection.GetNumberOfDataPartitions())
me = process.GetPartitionId() if process.GetSymmetricMPIMode() else 0

dims = dimensions(args.size)
scene = SyntheticScene(Scene=args.scene, Dimensions=dims, NoiseLevel=args.noise)
seeds = SeedsFromLabels(Input=scene)
seeds.UpdatePipeline()
forest = ForestClassifier(Input=FilterBankFeatures(Input=scene), Seeds=seeds, NumberOfTrees=args.trees,
                          StreamVoxels=args.stream_voxels)


def cpu_seconds():
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


start, cpu = time.perf_counter(), cpu_seconds()
forest.UpdatePipeline()
seconds = time.perf_counter() - start
print("rank %d: peak RSS %.2f GiB after the bank and forest, %.1f s CPU in them" % (me, peak_rss_gib(), cpu_seconds() - cpu),
      flush=True)
slabs = []
labels = np.zeros(dims[::-1], dtype=np.int32)
truth = np.zeros(dims[::-1], dtype=np.int32)
for rank in range(ranks):
    for proxy, target, name in ((forest, labels, "Label"), (scene, truth, "TrueLabel")):
        piece = servermanager.Fetch(proxy, rank)
        e = piece.GetExtent()
        if piece.GetNumberOfPoints() == 0:
            continue
        values = vtk_to_numpy(piece.GetPointData().GetArray(name)).reshape(e[5] - e[4] + 1, e[3] - e[2] + 1, e[1] - e[0] + 1)
        target[e[4]:e[5] + 1, e[2]:e[3] + 1, e[0]:e[1] + 1] = values
        if proxy is forest:
            a = piece.GetFieldData().GetArray("StreamedSlabs")
            slabs.append(a.GetValue(0) if a else None)
if me == 0:  # (fetched data reaches rank 0 only)
    dice = dice_per_class(labels.ravel(), truth.ravel(), background=0)
    print("%d rank(s), %s, StreamVoxels %d: bank and forest %.1f s, StreamedSlabs per rank %s, mean Dice %.4f"
          % (ranks, "x".join(map(str, dims)), args.stream_voxels, seconds, slabs, float(np.mean(dice))))
