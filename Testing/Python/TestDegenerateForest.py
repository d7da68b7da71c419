"""A forest that cannot split is refused or reported, never silent: MinSamplesLeaf above half the
seeds used to give every voxel class 1 and MeanTreeDepth 0 without a message; the advice given
leads to a forest that splits."""

import re

from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())
catcher = T.ErrorCatcher()
scene = SyntheticScene(Scene="Alphabet", Dimensions=[24, 24, 24])
features = IntensityFeatures(Input=scene)
seeds = SeedsFromLabels(Input=scene, NumberOfSlices=2, MaxSeedsPerClassAndSlice=40)

catcher.clear()
forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=5, MinSamplesLeaf=100000)
forest.UpdatePipeline()
text = catcher.text()
match = re.search(r"MinSamplesLeaf 100000 is more than half of the (\d+) seed voxels, so no tree could split and "
                  r"every voxel would get the same class\. Use MinSamplesLeaf (\d+) or less", text)
T.check(match is not None, text)
T.check(servermanager.Fetch(forest).GetPointData().GetArray("Label") is None, "a degenerate result was output")

# following the advice works
catcher.clear()
forest.MinSamplesLeaf = int(match.group(2))
forest.UpdatePipeline()
T.check(not catcher.text(), catcher.text())
depth = T.field_array(servermanager.Fetch(forest), "MeanTreeDepth")[0]
T.check(depth > 0, "MeanTreeDepth %g after following the advice" % depth)

# features that cannot tell the classes apart: the forest runs, and says it could not split
flat = Calculator(Input=scene, ResultArrayName="Flat", Function="1")
flat_features = IntensityFeatures(Input=flat, IntensityArray="Flat")
catcher.clear()
stuck = ForestClassifier(Input=flat_features, Seeds=seeds, NumberOfTrees=3,
                         FeatureArrays=["Tzeng11_Intensity", "Tzeng11_GradientMagnitude"])
stuck.UpdatePipeline()
T.check("No tree found a split (MeanTreeDepth 0)" in catcher.text(), catcher.text())
catcher.restore()
print("degenerate forests are refused or reported")
