"""The Forest Classifier streamed on N MPI ranks (pvbatch --symmetric, every rank observing its
own filters) computes each rank's piece on that rank alone: every execution of the features
input (Filter Bank Features) on a rank is a slab of the voxels that rank owns (its forest output
piece without the layer of points it shares with lower ranks' pieces), as many as the stream
says it computed (ComputedSlabs); the source, which the seeds asked for the whole volume, is
not executed again for each slab; and every rank's piece, the shared layers that a rank
receives from their owner as codes included, holds one process's labels (the mpi.Reference
fixture's bank forest, mpi_pipeline.py). Each rank keeps the codes of its box
(KeepStreamedCodes): another stroke is trained and predicted from them, with no features
computed on any rank (the bank does not execute), and gives the whole-volume path's labels and
probabilities (one process's: mpi.Pipeline)."""

from paraview import servermanager
from vtkmodules.vtkCommonExecutionModel import vtkExtentTranslator

import numpy as np

import sparsevr_testing as T
import mpi_pipeline

T.load_plugin(globals())
ranks = T.number_of_ranks()
T.check(ranks > 1, "run under mpiexec with --symmetric (one rank here)")
rank = T.symmetric_rank()
N = mpi_pipeline.N
reference = dict(np.load(mpi_pipeline.reference_path()))

# the pipeline of mpi_pipeline.results' bank forest, streamed in slabs of at most 3 N^2 voxels
scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[N, N, N], NoiseLevel=0.3)
seeds = SeedsFromLabels(Input=scene, NumberOfSlices=3, ErosionRadius=1, Fraction=0.5,
                        MaxSeedsPerClassAndSlice=60, RandomSeed=3)
seeds.UpdatePipeline()  # (as the ranks' pieces: the stream asks for the seeds whole)
bank = FilterBankFeatures(Input=scene, Scales=[0.7, 1.6, 3.5])
forest = ForestClassifier(Input=bank, Seeds=seeds, NumberOfTrees=20, StreamVoxels=3 * N * N)

bank_extents, scene_runs = [], []
bank_algorithm = bank.GetClientSideObject()
bank_algorithm.AddObserver("EndEvent", lambda o, e: bank_extents.append(tuple(o.GetOutputDataObject(0).GetExtent())))
scene.GetClientSideObject().AddObserver("EndEvent", lambda o, e: scene_runs.append(1))
forest.UpdatePipeline()

out = forest.GetClientSideObject().GetOutputDataObject(0)
piece = out.GetExtent()
computed = out.GetFieldData().GetArray("ComputedSlabs")
T.check(computed is not None and out.GetNumberOfPoints() > 0, "rank %d: the forest streamed its piece" % rank)


def translator_piece(p):
    extent = [0] * 6
    vtkExtentTranslator().PieceToExtentThreadSafe(p, ranks, 0, [0, N - 1] * 3, extent, vtkExtentTranslator.BLOCK_MODE, 0)
    return extent


def meet(a, b):
    return all(max(a[2 * i], b[2 * i]) <= min(a[2 * i + 1], b[2 * i + 1]) for i in range(3))


pieces = [translator_piece(p) for p in range(ranks)]
T.check(list(piece) == pieces[rank], "rank %d: the output piece %s is the extent translator's %s" % (rank, piece, pieces[rank]))
print("rank %d: piece %s, the bank computed %s, the scene ran %d times" % (rank, piece, bank_extents, len(scene_runs)))
T.check(len(bank_extents) == int(computed.GetValue(0)),
        "rank %d: the bank executed %d times for %g computed slabs" % (rank, len(bank_extents), computed.GetValue(0)))
for e in bank_extents:
    inside = all(piece[2 * i] <= e[2 * i] and e[2 * i + 1] <= piece[2 * i + 1] for i in range(3))
    voxels = (e[1] - e[0] + 1) * (e[3] - e[2] + 1) * (e[5] - e[4] + 1)
    T.check(inside and voxels <= 3 * N * N, "rank %d: the bank computed %s, not a slab of this rank's piece %s" % (rank, e, piece))
    T.check(not any(meet(e, pieces[lower]) for lower in range(rank)),
            "rank %d: the bank computed %s, which meets a lower rank's piece (computed there)" % (rank, e))
T.check(len(scene_runs) <= 1, "rank %d: the source executed %d times during the stream" % (rank, len(scene_runs)))



def values(piece, name):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    e = piece.GetExtent()
    return vtk_to_numpy(piece.GetPointData().GetArray(name)).reshape(e[5] - e[4] + 1, e[3] - e[2] + 1, e[1] - e[0] + 1)


# every rank's piece whole against one process's labels (gather_point_arrays keeps the lowest
# rank's values where pieces overlap, so each piece is compared here)
fetched = [servermanager.Fetch(forest, r) for r in range(ranks)]
if rank == 0:
    whole = reference["bank_Label"].reshape(N, N, N)
    for r, p in enumerate(fetched):
        e = p.GetExtent()
        labels, expected = values(p, "Label"), whole[e[4]:e[5] + 1, e[2]:e[3] + 1, e[0]:e[1] + 1]
        T.check(np.array_equal(labels, expected),
                "rank %d's piece %s differs from one process's labels at %d voxels" % (r, e, int(np.sum(labels != expected))))
print("rank %d: each rank streamed the slabs of its own piece alone, with one process's labels" % rank)

# another stroke: trained and predicted from every rank's kept codes, no features computed
owned = [e for e in bank_extents]
kept = out.GetFieldData().GetArray("KeptCodePlanes")
planes = max(e[5] for e in owned) - min(e[4] for e in owned) + 1
T.check(kept is not None and kept.GetValue(0) == planes,
        "rank %d: the stream kept the codes of %s planes, not its box's %d" % (rank, kept and kept.GetValue(0), planes))
more_seeds = SeedsFromLabels(Input=scene, NumberOfSlices=4, ErosionRadius=1, Fraction=0.5,
                             MaxSeedsPerClassAndSlice=60, RandomSeed=3)
del bank_extents[:]
forest.Seeds = more_seeds
forest.UpdatePipeline()
out = forest.GetClientSideObject().GetOutputDataObject(0)
recomputed = out.GetFieldData().GetArray("Recomputed")
T.check(bank_extents == [] and out.GetFieldData().GetArray("ComputedSlabs").GetValue(0) == 0,
        "rank %d: another stroke computed features again: %s" % (rank, bank_extents))
T.check([recomputed.GetValue(i) for i in range(3)] == [0, 1, 1],
        "rank %d: another stroke should train and predict from the kept codes (Recomputed %s)"
        % (rank, [recomputed.GetValue(i) for i in range(3)]))
OUTPUTS = ["Label", "Probability_background", "Probability_balls", "Probability_rods", "Confidence", "Uncertainty"]
streamed = [servermanager.Fetch(forest, r) for r in range(ranks)]
whole_volume = ForestClassifier(Input=bank, Seeds=more_seeds, NumberOfTrees=20, StreamVoxels=-1)
whole_volume.UpdatePipeline()
expected = [servermanager.Fetch(whole_volume, r) for r in range(ranks)]
if rank == 0:
    for r in range(ranks):
        T.check(streamed[r].GetExtent() == expected[r].GetExtent(), "rank %d's pieces differ" % r)
        for name in OUTPUTS:
            a, b = values(streamed[r], name), values(expected[r], name)
            T.check(np.array_equal(a, b), "after another stroke, rank %d's %s differs from the whole-volume path's at %d voxels"
                    % (r, name, int(np.sum(a != b))))
print("rank %d: another stroke came from the kept codes, with the whole-volume path's results" % rank)
