"""The Forest Classifier streamed on N MPI ranks (mpiexec -np N): each rank streams its own piece
in z-slabs (StreamVoxels forcing several slabs), the training sample of every rank's slabs is
gathered before the one forest is trained, and the labels equal one rank's whole-volume result
bit for bit (the mpi.Reference fixture's bank pipeline: mpi_pipeline.py), the probabilities
those of the N-rank whole-volume path (itself one rank's: mpi.Pipeline); every rank's output
says it streamed (StreamedSlabs); another stroke streams again and still matches."""

from paraview import servermanager

import numpy as np

import sparsevr_testing as T
import mpi_pipeline

T.load_plugin(globals())
ranks = T.number_of_ranks()
T.check(ranks > 1, "run under mpiexec (one rank here)")
reference = dict(np.load(mpi_pipeline.reference_path()))
N = mpi_pipeline.N

# the pipeline of mpi_pipeline.results' bank forest
scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[N, N, N], NoiseLevel=0.3)
seeds = SeedsFromLabels(Input=scene, NumberOfSlices=3, ErosionRadius=1, Fraction=0.5,
                        MaxSeedsPerClassAndSlice=60, RandomSeed=3)
OUTPUTS = ["Label", "Probability_background", "Probability_balls", "Probability_rods", "Confidence", "Uncertainty"]


def classify(stream_voxels, seeds_input):
    bank = FilterBankFeatures(Input=scene, Scales=[0.7, 1.6, 3.5])
    forest = ForestClassifier(Input=bank, Seeds=seeds_input, NumberOfTrees=20, StreamVoxels=stream_voxels)
    forest.UpdatePipeline()
    arrays, extents = T.gather_point_arrays(forest, OUTPUTS)
    pieces = [servermanager.Fetch(forest, rank) for rank in range(ranks)]
    slabs = [p.GetFieldData().GetArray("StreamedSlabs") for p in pieces]
    return forest, arrays, extents, [None if s is None else s.GetValue(0) for s in slabs]


whole_forest, whole, _, whole_slabs = classify(-1, seeds)
T.check(all(s is None for s in whole_slabs), "StreamVoxels -1 does not stream: %s" % whole_slabs)
# the automatic choice (StreamVoxels 0) with the memory of this machine: every piece fits
_, automatic, _, automatic_slabs = classify(0, seeds)
T.check(all(s is None for s in automatic_slabs), "StreamVoxels 0 streams although the pieces fit: %s" % automatic_slabs)
T.check(np.array_equal(automatic["Label"], whole["Label"]), "StreamVoxels 0 gives the whole-volume labels")
T.check(np.array_equal(whole["Label"], reference["bank_Label"]), "the N-rank whole-volume labels are one rank's")

# slabs of 3 planes of a 32 x 32 piece: at least 6 slabs for training and as many for prediction
forest, streamed, extents, slabs = classify(3 * N * N, seeds)
print("%d ranks: pieces %s, StreamedSlabs %s" % (ranks, extents, slabs))
T.check(all(s is not None and s >= 4 for s in slabs), "every rank streamed its piece in slabs: %s" % slabs)
T.check(np.array_equal(streamed["Label"], reference["bank_Label"]),
        "streamed labels differ from one rank's at %d voxels" % int(np.sum(streamed["Label"] != reference["bank_Label"])))
for name in OUTPUTS:
    T.check(np.array_equal(streamed[name], whole[name]),
            "streamed %s differs from the whole-volume path's at %d voxels" % (name, int(np.sum(streamed[name] != whole[name]))))

# another stroke: the stream trains again from the slabs that hold new voxels, the same as whole
more_seeds = SeedsFromLabels(Input=scene, NumberOfSlices=4, ErosionRadius=1, Fraction=0.5,
                             MaxSeedsPerClassAndSlice=60, RandomSeed=3)
_, whole_more, _, _ = classify(-1, more_seeds)
_, streamed_more, _, slabs_more = classify(5 * N * N, more_seeds)
T.check(all(s is not None and s >= 2 for s in slabs_more), "every rank streamed: %s" % slabs_more)
for name in OUTPUTS:
    T.check(np.array_equal(streamed_more[name], whole_more[name]),
            "after another stroke, streamed %s differs at %d voxels" % (name, int(np.sum(streamed_more[name] != whole_more[name]))))
print("%d ranks: the streamed forest gives one rank's labels and the whole-volume path's probabilities" % ranks)
