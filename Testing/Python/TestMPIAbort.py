"""Abort under MPI (pvbatch --symmetric on 2 ranks, Hierarchical CSC Features coding in slabs):
rank 0 alone aborts the filter, as the GUI's abort button does on the client's rank; every rank
stops at the same stage with empty outputs and no error, none is left waiting in the slabs'
transposes; once the flag is cleared, the next update runs in full on every rank."""

from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())
T.check(T.number_of_ranks() == 2, "run under mpiexec -np 2 with --symmetric")
rank = T.symmetric_rank()

scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[32, 32, 32], NoiseLevel=0.3)
# a tolerance no run meets, so that every level codes all its iterations
features = HierarchicalCSCFeatures(Input=scene, Levels=2, AtomsPerLevel=8, FilterSizes=[5, 9],
                                   LearningIterations=6, CodingIterations=40, Tolerance=1e-9)
algorithm = features.GetClientSideObject()
watch = T.AbortAt(features, 0.5 if rank == 0 else None)
with T.ErrorCatcher() as errors:
    features.UpdatePipeline()
    text = errors.text()
watch.remove()
T.check(text == "", "rank %d: an abort must not report an error:\n%s" % (rank, text))
T.check(algorithm.GetOutputDataObject(0).GetNumberOfPoints() == 0,
        "rank %d: the aborted features must be empty on every rank" % rank)
reached = [v for v in watch.values if 0.0 < v < 1.0]
T.check(reached and max(reached) < 0.75,
        "rank %d: coding went on after rank 0's abort (progress reached %s)" % (rank, max(reached) if reached else None))

T.clear_abort(features)
with T.ErrorCatcher() as errors:
    features.UpdatePipeline()
    text = errors.text()
T.check(text == "", "rank %d: the update after the abort failed:\n%s" % (rank, text))
points = algorithm.GetOutputDataObject(0).GetNumberOfPoints()
T.check(points > 0 and algorithm.GetOutputDataObject(0).GetPointData().GetArray("CSC_L2_07") is not None,
        "rank %d: the next update must compute its piece's features (%d points)" % (rank, points))
print("rank %d: aborted at progress %.2f, then %d points" % (rank, max(reached), points))
