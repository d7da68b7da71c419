"""Hierarchical CSC Features refuses bad input with messages that say what is wrong and what to
do, and never outputs features then: non-image input, a missing or multi-component scalar array,
non-finite values, a constant volume, Levels/FilterSizes mismatch, more atoms than voxels, a
Lambda above lambda_max, a Dictionary input that does not match, values whose sums a float cannot hold with Normalize off, and settings needing more memory
than the machine has."""

from paraview.simple import *
from paraview import servermanager

import sparsevr_testing as T

T.load_plugin(globals())

catcher = T.ErrorCatcher()


def expect_error(proxy, fragments, what):
    start = len(catcher.text())  # (the captured text only grows)
    proxy.UpdatePipeline()
    text = catcher.text()[start:]
    for fragment in fragments:
        T.check(fragment in text, "%s: expected %r in the error, got: %s" % (what, fragment, text))
    data = servermanager.Fetch(proxy)
    arrays = [data.GetPointData().GetArrayName(i) for i in range(data.GetPointData().GetNumberOfArrays())] \
        if data and data.GetPointData() else []
    # (no any(): the Programmable Filter's script replaces it in this namespace with numpy's)
    features = [a for a in arrays if a.startswith("CSC_")]
    T.check(not features, "%s: features were output anyway: %s" % (what, features))


small = dict(Levels=1, AtomsPerLevel=4, FilterSizes=[5], LearningIterations=3, CodingIterations=3)
scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[20, 20, 20])

expect_error(HierarchicalCSCFeatures(Input=Sphere(), **small), ["vtkImageData"], "polydata input")
expect_error(HierarchicalCSCFeatures(Input=scene, Scalars="Density", **small),
             ["has no array 'Density' (Scalars)", "Its point arrays: Intensity, TrueLabel",
              "Point arrays that would work: Intensity"], "missing array")

vector = Calculator(Input=scene, ResultArrayName="Vector", Function="Intensity*iHat + jHat")
expect_error(HierarchicalCSCFeatures(Input=vector, Scalars="Vector", **small),
             ["has 3 components", "one value per voxel", "Point arrays that would work: Intensity"], "vector array")

nan = ProgrammableFilter(Input=scene, Script="""
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
source = self.GetInputDataObject(0, 0)
out = self.GetOutputDataObject(0)
out.ShallowCopy(source)
values = vtk_to_numpy(source.GetPointData().GetArray("Intensity")).copy()
values[123] = np.nan
broken = numpy_to_vtk(values, deep=1)
broken.SetName("Broken")
out.GetPointData().AddArray(broken)
""")
expect_error(HierarchicalCSCFeatures(Input=nan, Scalars="Broken", **small),
             ["non-finite value (NaN or infinity) at voxel 123"], "NaN values")

constant = Calculator(Input=scene, ResultArrayName="Flat", Function="2.5")
expect_error(HierarchicalCSCFeatures(Input=constant, Scalars="Flat", **small),
             ["The volume is constant"], "constant volume")

expect_error(HierarchicalCSCFeatures(Input=scene, Levels=3, AtomsPerLevel=4, FilterSizes=[5, 9]),
             ["Levels is 3 but FilterSizes lists 2 size(s)", "one filter size per level"], "levels/sizes")

tiny = SyntheticScene(Scene="Alphabet", Dimensions=[4, 4, 1])
expect_error(HierarchicalCSCFeatures(Input=tiny, Levels=1, AtomsPerLevel=24, FilterSizes=[3]),
             ["24 atoms per level are more than the 16 voxels", "AtomsPerLevel 9 or less"], "too many atoms")

expect_error(HierarchicalCSCFeatures(Input=scene, Lambda=1e6, **small),
             ["is at least lambda_max", "use a Lambda well below"], "Lambda too large")

learned = HierarchicalCSCFeatures(Input=scene, **small)
learned.UpdatePipeline()
mismatch = HierarchicalCSCFeatures(Input=scene, Dictionary=OutputPort(learned, 1), Levels=1, AtomsPerLevel=4,
                                   FilterSizes=[7], LearningIterations=3, CodingIterations=3)
expect_error(mismatch, ["Dictionary level 1 has atoms of 5x5x5 voxels but FilterSizes is 7",
                        "set FilterSizes to the dictionary's sizes (5 at level 1)"], "dictionary sizes")
wrong_count = HierarchicalCSCFeatures(Input=scene, Dictionary=OutputPort(learned, 1), Levels=1, AtomsPerLevel=6,
                                      FilterSizes=[5], LearningIterations=3, CodingIterations=3)
expect_error(wrong_count, ["has 4 atoms but AtomsPerLevel is 6"], "dictionary atoms")
two_levels = HierarchicalCSCFeatures(Input=scene, Dictionary=OutputPort(learned, 1), Levels=2, AtomsPerLevel=4,
                                     FilterSizes=[5, 9], LearningIterations=3, CodingIterations=3)
expect_error(two_levels, ["Dictionary input has 1 level(s) but Levels is 2"], "dictionary levels")
not_atoms = HierarchicalCSCFeatures(Input=scene, Dictionary=scene, **small)
expect_error(not_atoms, ["has no point arrays Atom_0"], "dictionary without atoms")

# Normalize off on values near float's limit: the coder's sums would overflow (lambda_max came out
# as 0 and the refusal asked for "a Lambda well below 0"); refused naming the range and a remedy
huge = Calculator(Input=scene, ResultArrayName="Huge", Function="Intensity*1e38")
expect_error(HierarchicalCSCFeatures(Input=huge, Scalars="Huge", Normalize=0, **small),
             ["With Normalize off, CSC codes the scalars as they are", "would overflow", "Turn Normalize on",
              "multiply them by"], "Normalize off on huge values")

# far more than this machine has: refused before allocating, with settings that would fit
big = SyntheticScene(Scene="BallsAndRods", Dimensions=[256, 256, 128], NoiseLevel=0.0)
expect_error(HierarchicalCSCFeatures(Input=big, Levels=8, AtomsPerLevel=100, FilterSizes=[5] * 8),
             ["Hierarchical CSC Features needs about", "for the feature arrays", "is available",
              "Settings that would fit: AtomsPerLevel"], "memory guard")

catcher.restore()
print("Hierarchical CSC Features: bad input refused with clear messages")
