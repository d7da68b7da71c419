"""Atoms that end up unused are reported: more atoms than an atom has voxels is refused (500
atoms of 5^3 gave 500 all-zero feature arrays without a word), and atoms the coding leaves
unused are counted in a warning that names what to change."""

import re

import numpy as np
from paraview import servermanager
from paraview.simple import *
from vtkmodules.util.numpy_support import vtk_to_numpy

import sparsevr_testing as T

T.load_plugin(globals())
catcher = T.ErrorCatcher()
scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[16, 16, 16])
scene.UpdatePipeline()

for atoms in (500, 200):
    catcher.clear()
    HierarchicalCSCFeatures(Input=scene, Levels=1, AtomsPerLevel=atoms, FilterSizes=[5]).UpdatePipeline()
    text = catcher.text()
    T.check("%d atoms per level are more than the 125 voxels of an atom at level 1 (5x5x5)" % atoms in text, text)
    T.check("Use AtomsPerLevel 125 or less" in text, text)

catcher.clear()
many = HierarchicalCSCFeatures(Input=scene, Levels=1, AtomsPerLevel=100, FilterSizes=[5], LearningIterations=3,
                               CodingIterations=3)
many.UpdatePipeline()
text = catcher.text()
data = servermanager.Fetch(many)
zero = sum(1 for k in range(100) if not np.any(vtk_to_numpy(data.GetPointData().GetArray("CSC_L1_%02d" % k))))
T.check(zero > 0, "this setting is meant to leave atoms unused")
match = re.search(r"(\d+) of the 100 atoms are unused: their feature arrays are zero everywhere", text)
T.check(match is not None and int(match.group(1)) == zero, "warning %r for %d zero arrays" % (text, zero))
T.check("Use fewer AtomsPerLevel" in text and "smaller Lambda (now 1)" in text, text)

# the default model on the same volume uses every atom: no warning
catcher.clear()
HierarchicalCSCFeatures(Input=scene, Levels=1, AtomsPerLevel=8, FilterSizes=[5], LearningIterations=3,
                        CodingIterations=3).UpdatePipeline()
T.check("unused" not in catcher.text(), catcher.text())
catcher.restore()
print("unused atoms are refused or counted")
