"""One rank's results of the MPI tests' pipelines (mpi_pipeline.py), saved for the tests that run
the same pipelines on 2 and 3 ranks to compare with."""

import os

import numpy as np

import sparsevr_testing as T
import mpi_pipeline

T.load_plugin(globals())
T.check(T.number_of_ranks() == 1, "the reference runs on one rank")
got = mpi_pipeline.results(globals(), os.path.join(T.temp_dir(), "TestMPIReference.svrf"))
T.check(got["tzeng_table_MeanDice"][0] > 0.3 and got["csc_table_MeanDice"][0] > 0.3,
        "the pipelines classify (mean Dice %.3f, %.3f)" % (got["tzeng_table_MeanDice"][0], got["csc_table_MeanDice"][0]))
T.check(np.count_nonzero(got["seeds"]) > 100 and np.count_nonzero(got["scribble"]) > 50, "seeds and strokes drawn")
T.check(np.count_nonzero(got["editor"] == 1) > 20 and np.count_nonzero(got["editor"] == 2) > 20,
        "the Seed Editor's brush and region grow painted (%d, %d voxels)"
        % (np.count_nonzero(got["editor"] == 1), np.count_nonzero(got["editor"] == 2)))
np.savez(mpi_pipeline.reference_path(), **got)
print("one rank: Tzeng11 mean Dice %.4f, CSC %.4f" % (got["tzeng_table_MeanDice"][0], got["csc_table_MeanDice"][0]))
