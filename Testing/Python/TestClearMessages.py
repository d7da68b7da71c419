"""Refusals say what is really wrong and their advice leads to something that works: a 21^3
dictionary on a 16^3 volume is larger than the volume (FilterSizes are clamped to it), a
one-voxel volume has nothing to code, the atom advice of a tiny volume passes when followed, and
an array present only as cell data is reported as cell data."""

from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())
catcher = T.ErrorCatcher()


def message(proxy):
    catcher.clear()
    proxy.UpdatePipeline()
    return catcher.text()


big = SyntheticScene(Scene="BallsAndRods", Dimensions=[21, 21, 21])
learned = HierarchicalCSCFeatures(Input=big, Levels=1, AtomsPerLevel=4, FilterSizes=[21], LearningIterations=1,
                                  CodingIterations=1)
learned.UpdatePipeline()
small = SyntheticScene(Scene="BallsAndRods", Dimensions=[16, 16, 16])
text = message(HierarchicalCSCFeatures(Input=small, Dictionary=OutputPort(learned, 1), Levels=1, AtomsPerLevel=4,
                                       FilterSizes=[21]))
T.check("Dictionary level 1 has atoms of 21x21x21 voxels, larger than this 16x16x16 volume" in text, text)
T.check("FilterSizes are clamped to the volume's size, here to 16x16x16" in text, text)
T.check("set FilterSizes to the dictionary's sizes" not in text, text)

one = SyntheticScene(Dimensions=[1, 1, 1])
text = message(HierarchicalCSCFeatures(Input=one))
T.check("The volume has a single voxel" in text and "AtomsPerLevel" not in text, text)

# the advice of a too-small volume, followed, works
tiny = SyntheticScene(Scene="Alphabet", Dimensions=[4, 4, 1], NoiseLevel=0.3)
text = message(HierarchicalCSCFeatures(Input=tiny, Levels=1, AtomsPerLevel=24, FilterSizes=[3]))
T.check("use AtomsPerLevel 9 or less (the 9 voxels of an atom at level 1 (3x3x1)" in text, text)
followed = HierarchicalCSCFeatures(Input=tiny, Levels=1, AtomsPerLevel=9, FilterSizes=[3], LearningIterations=2,
                                   CodingIterations=2)
text = message(followed)
T.check("must" not in text and "more than" not in text and "ERROR" not in text, text)
T.check(servermanager.Fetch(followed).GetPointData().GetArray("CSC_L1_08") is not None, "no features after the advice")

cells = PointDatatoCellData(Input=small)
cells.PassPointData = 0
text = message(HierarchicalCSCFeatures(Input=cells, Scalars="Intensity", Levels=1, AtomsPerLevel=2, FilterSizes=[3]))
T.check("The array 'Intensity' (Scalars) is cell data (one value per cell), not point data" in text and
        "Cell Data to Point Data" in text, text)
catcher.restore()
print("messages say what is wrong and lead somewhere")
