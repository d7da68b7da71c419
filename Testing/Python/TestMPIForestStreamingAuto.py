"""The Forest Classifier's automatic choice (StreamVoxels 0, the default) on N MPI ranks under a
memory limit (SPARSEVR_MEMORY_LIMIT, set by the test on every rank): each rank's piece of the
whole-volume path would not fit, so every rank streams its own piece, in slabs of the same
thickness, says so once (from rank 0), and gives the explicitly streamed result (TestMPIForestStreaming.py proves that equal
to one rank's whole-volume path)."""

import os

from paraview import servermanager

import numpy as np

import sparsevr_testing as T

T.load_plugin(globals())
ranks = T.number_of_ranks()
T.check(ranks > 1, "run under mpiexec (one rank here)")
T.check(os.environ.get("SPARSEVR_MEMORY_LIMIT") == "12M", "the test runs under SPARSEVR_MEMORY_LIMIT=12M")
N = 64
OUTPUTS = ["Label", "Probability_background", "Probability_balls", "Probability_rods"]
scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[N, N, N], NoiseLevel=0.3)
seeds = SeedsFromLabels(Input=scene)


def slabs_of(forest):
    values = []
    for rank in range(ranks):
        a = servermanager.Fetch(forest, rank).GetFieldData().GetArray("StreamedSlabs")
        values.append(a.GetValue(0) if a else None)
    return values


auto = ForestClassifier(Input=FilterBankFeatures(Input=scene), Seeds=seeds, NumberOfTrees=10)
with T.ErrorCatcher() as errors:
    auto.UpdatePipeline()
    text = errors.text()
T.check(text.count("streams them on %d ranks in z-slabs of" % ranks) == 1, "the automatic choice says so once: %r" % text)
planes = int(text.split("z-slabs of ")[1].split(" ")[0])
slabs = slabs_of(auto)
print("%d ranks: slabs of %d planes, StreamedSlabs %s" % (ranks, planes, slabs))
# (each rank its own piece: about N / ranks planes, in slabs for prediction and for training)
T.check(all(s is not None and s >= -(-(N // ranks) // planes) for s in slabs), "every rank streamed: %s" % slabs)
got, _ = T.gather_point_arrays(auto, OUTPUTS)

explicit = ForestClassifier(Input=FilterBankFeatures(Input=scene), Seeds=seeds, NumberOfTrees=10,
                            StreamVoxels=planes * N * N)
with T.ErrorCatcher():
    explicit.UpdatePipeline()
reference, _ = T.gather_point_arrays(explicit, OUTPUTS)
for name in OUTPUTS:
    T.check(np.array_equal(got[name], reference[name]),
            "%s differs from the explicit stream's at %d voxels" % (name, int(np.sum(got[name] != reference[name]))))
print("%d ranks: StreamVoxels 0 streams under the limit and gives the streamed result" % ranks)
