"""Abort of the Forest Classifier streamed on 2 MPI ranks (pvbatch --symmetric): rank 0 alone
aborts it mid-stream, as the GUI's abort button does on the client's rank; every rank stops at
the same step with an empty output and no error, none is left waiting in the upstream filters'
collectives; once the flag is cleared, the next update streams in full on every rank."""

from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())
T.check(T.number_of_ranks() == 2, "run under mpiexec -np 2 with --symmetric")
rank = T.symmetric_rank()
N = 32
scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[N, N, N], NoiseLevel=0.3)
seeds = SeedsFromLabels(Input=scene)
forest = ForestClassifier(Input=FilterBankFeatures(Input=scene, Scales=[0.7, 1.6]), Seeds=seeds, NumberOfTrees=10,
                          StreamVoxels=2 * N * N)
algorithm = forest.GetClientSideObject()
watch = T.AbortAt(forest, 0.3 if rank == 0 else None)
with T.ErrorCatcher() as errors:
    forest.UpdatePipeline()
    text = errors.text()
watch.remove()
T.check(text == "", "rank %d: an abort must not report an error:\n%s" % (rank, text))
out = algorithm.GetOutputDataObject(0)
T.check(out.GetNumberOfPoints() == 0, "rank %d: the aborted classification must be empty on every rank" % rank)
reached = [v for v in watch.values if 0.0 < v < 1.0]
T.check(reached and max(reached) < 0.5,
        "rank %d: the stream went on after rank 0's abort (progress reached %s)" % (rank, max(reached) if reached else None))

T.clear_abort(forest)
with T.ErrorCatcher() as errors:
    forest.UpdatePipeline()
    text = errors.text()
T.check(text == "", "rank %d: the update after the abort failed:\n%s" % (rank, text))
out = algorithm.GetOutputDataObject(0)
slabs = out.GetFieldData().GetArray("StreamedSlabs")
T.check(out.GetNumberOfPoints() > 0 and out.GetPointData().GetArray("Label") is not None and slabs is not None,
        "rank %d: the next update must stream and classify its piece (%d points)" % (rank, out.GetNumberOfPoints()))
print("rank %d: aborted at progress %.2f, then %d points in %g slabs" % (rank, max(reached), out.GetNumberOfPoints(),
                                                                          slabs.GetValue(0)))
