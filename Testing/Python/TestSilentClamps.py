"""Property values outside their domain get a message naming the value, never a silent clamp:
AtomsPerLevel 0 and Levels 0 ran as 1 while the proxy showed 0, NumberOfTrees -5 silently
became automatic, and an Uncertainty of 7 with Fade gave a blank image without a word."""

from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())
catcher = T.ErrorCatcher()
scene = SyntheticScene(Scene="Alphabet", Dimensions=[16, 16, 16])
scene.UpdatePipeline()
features = IntensityFeatures(Input=scene)
seeds = SeedsFromLabels(Input=scene, NumberOfSlices=2)


def refused(proxy, fragment):
    """`proxy` or a function making it (sources check their properties already when made)."""
    catcher.clear()
    proxy = proxy() if callable(proxy) else proxy
    proxy.UpdatePipeline()
    T.check(fragment in catcher.text(), "expected %r, got:\n%s" % (fragment, catcher.text()))


csc = HierarchicalCSCFeatures(Input=scene, Levels=1, AtomsPerLevel=0, FilterSizes=[5])
refused(csc, "AtomsPerLevel must be at least 1 (the paper uses 24); got 0.")
T.check(csc.AtomsPerLevel == 0, "the proxy shows %r" % csc.AtomsPerLevel)
refused(HierarchicalCSCFeatures(Input=scene, Levels=0, AtomsPerLevel=4, FilterSizes=[]),
        "Levels must be at least 1 (the paper uses 3); got 0.")
refused(HierarchicalCSCFeatures(Input=scene, Levels=1, AtomsPerLevel=4, FilterSizes=[5], CodingIterations=0),
        "CodingIterations at least 1")
refused(HierarchicalCSCFeatures(Input=scene, Levels=1, AtomsPerLevel=4, FilterSizes=[5], LearningVoxels=0),
        "LearningVoxels must be at least 4096 (a 16x16x16 block); got 0.")
refused(ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=-5),
        "NumberOfTrees must be 0 (automatic) or a positive number of trees; got -5.")
refused(ForestClassifier(Input=features, Seeds=seeds, MinSamplesLeaf=0), "MinSamplesLeaf must be at least 1; got 0.")
refused(ForestClassifier(Input=features, Seeds=seeds, MaxDepth=-1), "MaxDepth must be 0 (unlimited) or positive; got -1.")
refused(ForestClassifier(Input=features, Seeds=seeds, FeaturesPerSplit=-2), "FeaturesPerSplit must be 0")
refused(SeedsFromLabels(Input=scene, Fraction=1.5), "Fraction must lie in (0, 1]")
refused(SeedsFromLabels(Input=scene, NumberOfSlices=0), "NumberOfSlices must be at least 1; got 0.")
refused(SeedsFromLabels(Input=scene, ErosionRadius=-1), "ErosionRadius must be 0 (no erosion) or positive; got -1.")
refused(SeedsFromLabels(Input=scene, MaxSeedsPerClassAndSlice=-1), "MaxSeedsPerClassAndSlice must be 0")
refused(Scribble(Input=scene, Strokes=[Line()], Label=-1), "Label must be 0 (erase) or a class 1, 2, ...; got -1.")
refused(Scribble(Input=scene, Strokes=[Line()], BrushRadius=-1), "BrushRadius must be 0 or positive")
refused(lambda: SyntheticScene(NoiseLevel=-1), "NoiseLevel is the standard deviation")
scene9 = SyntheticScene()
scene9.GetProperty("Scene").SetData(9)
refused(scene9, "Scene must be one of 0 (NoisySpiral)")
method = IntensityFeatures(Input=scene)
method.GetProperty("Method").SetData(5)
refused(method, "Method must be 0 (Tzeng11) or 1 (Kniss3); got 5.")
boundary = HierarchicalCSCFeatures(Input=scene, Levels=1, AtomsPerLevel=4, FilterSizes=[5])
boundary.GetProperty("Boundary").SetData(3)
refused(boundary, "Boundary must be 0 (Circular) or 1 (Padded); got 3.")

# rendering: an uncertainty outside [0, 1] and out-of-domain display settings are reported
forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=5)
seven = Calculator(Input=forest, ResultArrayName="Seven", Function="7")
view = CreateView("RenderView")
view.ViewSize = [64, 64]
display = Show(seven, view)
display.SetRepresentationType("Probabilistic Volume")
display.UncertaintyDisplay = "Fade"
display.UncertaintyArray = "Seven"
catcher.clear()
view.StillRender()
T.check("The uncertainty array Seven holds 4096 values outside [0, 1] (e.g. 7 at voxel (0, 0, 0))" in catcher.text()
        and "Fade makes such voxels fully transparent" in catcher.text(), catcher.text())
display.UncertaintyArray = "Uncertainty"
display.UncertaintyStrength = 2.0
catcher.clear()
view.StillRender()
T.check("UncertaintyStrength must lie in [0, 1] (0 = no effect, 1 = full); got 2." in catcher.text(), catcher.text())
display.UncertaintyStrength = 1.0
display.OpacityUnitDistance = float("nan")  # crashed pvbatch (endless property link, then the ray caster)
catcher.clear()
view.StillRender()
T.check("OpacityUnitDistance (Scalar Opacity Unit Distance) must be a positive, finite length" in catcher.text(),
        catcher.text())
catcher.restore()
print("out-of-domain values get a message")
