"""The whole pipeline under pvbatch on N MPI ranks (mpiexec -np N; the ranks' pieces uneven on
3): the same seeds, strokes, Tzeng11 features, labels, forest and accuracy table as one rank, CSC
+ forest Dice within 0.005 of it (mpi_pipeline.compare), empty pieces on thin volumes; errors of
one rank reported once, by rank 0, and no rank left waiting."""

import os

import numpy as np
from paraview.simple import ProgrammableFilter

import sparsevr_testing as T
import mpi_pipeline

T.load_plugin(globals())
ranks = T.number_of_ranks()
T.check(ranks > 1, "run under mpiexec (one rank here)")
reference = dict(np.load(mpi_pipeline.reference_path()))
got = mpi_pipeline.results(globals(), os.path.join(T.temp_dir(), "TestMPIPipeline-%d.svrf" % ranks))
mpi_pipeline.compare(got, reference)
T.check(got["thin_empty_ranks"][0] > 0, "the thin volume left no rank empty")

# a NaN in the pieces of some ranks only: one message, from rank 0, naming those ranks and the
# voxel as one rank numbers it
scene = SyntheticScene(Scene="Alphabet", Dimensions=[16, 16, 16])  # NaN at (15, 15, 14) = voxel 3839
broken = ProgrammableFilter(Input=scene, Script="""
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
source = self.GetInputDataObject(0, 0)
out = self.GetOutputDataObject(0)
out.ShallowCopy(source)
values = vtk_to_numpy(source.GetPointData().GetArray("Intensity")).copy()
e = source.GetExtent()
if e[0] <= 15 <= e[1] and e[2] <= 15 <= e[3] and e[4] <= 14 <= e[5]:
    nx, ny = e[1] - e[0] + 1, e[3] - e[2] + 1
    values[((14 - e[4]) * ny + (15 - e[2])) * nx + (15 - e[0])] = np.nan
a = numpy_to_vtk(values, deep=1)
a.SetName("Broken")
out.GetPointData().AddArray(a)
""")
with T.ErrorCatcher() as catcher:
    IntensityFeatures(Input=broken, IntensityArray="Broken").UpdatePipeline()
    text = catcher.text()
T.check(text.count("is not finite at voxel 3839") == 1, "the NaN must be reported once: %r" % text)
T.check(" of %d: The intensity array 'Broken'" % ranks in text, "the ranks are named: %r" % text)
# Auto with seeds cannot validate across stroke slices on several ranks: it says so, once, and
# computes the CSC features
auto_scene = SyntheticScene(Scene="NoisySpiral", Dimensions=[24, 24, 24], NoiseLevel=0.25)
auto_seeds = SeedsFromLabels(Input=auto_scene, NumberOfSlices=3)
auto = HierarchicalCSCFeatures(Input=FilterBankFeatures(Input=auto_scene, Scales=[0.7, 1.6]), Auto=1, Seeds=auto_seeds,
                               LearningIterations=3, CodingIterations=3)
executions = [0]
auto.GetClientSideObject().AddObserver("StartEvent", lambda o, e: executions.__setitem__(0, executions[0] + 1))
with T.ErrorCatcher() as catcher:
    auto.UpdatePipeline()
    text = catcher.text()
# ParaView updates the filter's two output ports (features, dictionary) one after the other: one
# execution serves both (it ran twice on several ranks before), and the warning comes once, from
# rank 0 (not once per rank)
T.check(executions[0] == 1, "one execution per update on %d ranks, not %d" % (ranks, executions[0]))
T.check(text.count("ranks Auto does not choose between the input's features alone and them with CSC") == 1,
        "one warning on %d ranks: %r" % (ranks, text))
arrays, _ = T.gather_point_arrays(auto, ["CSC_L1_00"])
T.check(arrays.get("CSC_L1_00") is not None, "the CSC features are computed")
print("%d ranks: the pipelines give one rank's results" % ranks)
