"""A pvpython client against a pvserver on 2 MPI ranks (started here): the pipelines run on the
server's ranks and give one rank's results (mpi_pipeline.compare)."""

import os

import numpy as np

import sparsevr_testing as T

with T.pvserver_session("TestMPIClientServer", globals(), ranks=2) as port:
    import mpi_pipeline
    T.check(T.number_of_ranks() == 2, "the pvserver runs on %d ranks" % T.number_of_ranks())
    got = mpi_pipeline.results(globals(), os.path.join(T.temp_dir(), "TestMPIClientServer.svrf"))
    mpi_pipeline.compare(got, dict(np.load(mpi_pipeline.reference_path())))
    print("client and a 2-rank pvserver on port %d: one rank's results" % port)
T.exit_without_cleanup()
