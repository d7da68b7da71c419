"""pvbatch --symmetric on 2 ranks: every rank runs this script and the pipelines; rank 0
compares with one rank's results (mpi_pipeline.compare)."""

import os

import numpy as np

import sparsevr_testing as T
import mpi_pipeline

T.load_plugin(globals())
T.check(T.number_of_ranks() > 1, "run under mpiexec with --symmetric")
got = mpi_pipeline.results(globals(), os.path.join(T.temp_dir(), "TestMPISymmetric.svrf"))
if T.symmetric_rank() == 0:
    mpi_pipeline.compare(got, dict(np.load(mpi_pipeline.reference_path())))
    print("pvbatch --symmetric: one rank's results")
