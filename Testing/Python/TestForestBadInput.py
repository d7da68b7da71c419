"""Forest Classifier with bad seeds and bad features, in pvbatch: every case gives a clear error
(captured and asserted, never a crash) or its documented behaviour: no seeds, one class only,
negative labels, labels above 255, non-integer labels, whole-valued float labels (accepted),
seeds on another grid, a missing seed array, a class with a single seed voxel (trains, warns),
a class without seeds (probability 0, warns), NaN features, no feature arrays at all, and a
multi-component feature array."""

from paraview.simple import *
from paraview import servermanager

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import sparsevr_testing as T

T.load_plugin(globals())

scene = SyntheticScene(Scene="Alphabet", Dimensions=[24, 24, 24], NoiseLevel=0.2)
features = IntensityFeatures(Input=scene, Method="Kniss3")


def seeds_from(expression, kind="Int"):
    return Calculator(Input=scene, Function=expression, ResultArrayName="Seeds", ResultArrayType=kind)


def run(forest):
    catcher = T.ErrorCatcher()
    forest.UpdatePipeline()
    text = catcher.text()
    catcher.restore()
    return text


def refused(forest, *expected):
    text = run(forest)
    for e in expected:
        T.check(e in text, "expected %r in the error, got %r" % (e, text))
    T.check(forest.PointData.GetArray("Label") is None, "a refused classification must not produce a Label")
    return text


refused(ForestClassifier(Input=features, Seeds=seeds_from("0")),
        "labels no voxel", "Draw strokes of at least two classes")
refused(ForestClassifier(Input=features, Seeds=seeds_from("2*(coordsZ==12)*(TrueLabel==2)")),
        "only one class (2,", "Add strokes of another class")
refused(ForestClassifier(Input=features, Seeds=seeds_from("(coordsZ==12)*(TrueLabel-2)")),
        "holds the label -1 at voxel")
refused(ForestClassifier(Input=features, Seeds=seeds_from("(coordsZ==12)*TrueLabel*100")),
        "holds the label 400 at voxel 6965", "classes 1..255")
refused(ForestClassifier(Input=features, Seeds=seeds_from("(coordsZ==12)*TrueLabel*0.5", "Double")),
        "must be whole numbers")
other_grid = SeedsFromLabels(Input=SyntheticScene(Scene="Alphabet", Dimensions=[20, 24, 24]))
refused(ForestClassifier(Input=features, Seeds=other_grid), "is not on the Input's grid", "extent 0..23 0..23 0..23",
        "extent 0..19 0..23 0..23")
shifted = SeedsFromLabels(Input=SyntheticScene(Scene="Alphabet", Dimensions=[24, 24, 24], Spacing=[2, 1, 1]))
refused(ForestClassifier(Input=features, Seeds=shifted), "is not on the Input's grid", "spacing 2 1 1")
refused(ForestClassifier(Input=features, Seeds=SeedsFromLabels(Input=scene), SeedArray="Strokes"),
        "has no array 'Strokes' (SeedArray)", "Seeds")

# whole-valued float labels are accepted (label volumes saved as float by other tools)
float_seeds = ForestClassifier(Input=features, Seeds=seeds_from("(coordsZ==12)*TrueLabel", "Double"), NumberOfTrees=5)
T.check(run(float_seeds) == "", "float labels with whole values must be accepted")
T.check(float_seeds.PointData.GetArray("Label") is not None, "no output for float labels")

# a class with a single seed voxel: trains, with a warning
single = seeds_from("(coordsZ==12)*((TrueLabel==1) + (coordsX==12)*(coordsY==5)*(2 - (TrueLabel==1)))")
forest = ForestClassifier(Input=features, Seeds=single, NumberOfTrees=10)
text = run(forest)
T.check("Only one seed voxel for class(es) a" in text, "warning: %r" % text)
T.check("ERR|" not in text, "a single-voxel class is not an error: %r" % text)
data = servermanager.Fetch(forest)
p = np.stack([vtk_to_numpy(data.GetPointData().GetArray("Probability_" + n)) for n in ["background", "a"]], axis=1)
T.check(np.abs(p.sum(axis=1) - 1).max() < 1e-5, "probabilities with a single-voxel class")
per_class = list(T.field_array(data, "SeedsPerClass"))
T.check(len(per_class) == 2 and per_class[0] > 100 and per_class[1] == 1, "seeds per class %s" % per_class)

# classes without seeds (labels 1 and 3 only): probability 0 for class 2, with a warning
gap = seeds_from("(coordsZ==12)*((TrueLabel==1) + 3*(TrueLabel==3))")
forest = ForestClassifier(Input=features, Seeds=gap, NumberOfTrees=10)
text = run(forest)
T.check("No seeds for class(es) a" in text, "warning: %r" % text)
data = servermanager.Fetch(forest)
T.check(T.field_array(data, "LabelNames") == ["background", "a", "c"], "LabelNames %s" % T.field_array(data, "LabelNames"))
T.check(np.all(vtk_to_numpy(data.GetPointData().GetArray("Probability_a")) == 0), "unseeded class has probability 0")
T.check(not np.any(vtk_to_numpy(data.GetPointData().GetArray("Label")) == 2), "unseeded class predicted")

# NaN in a feature array that is selected explicitly
broken = ProgrammableFilter(Input=features)
broken.Script = """
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
values = np.ones(out.GetNumberOfPoints(), dtype=np.float32)
values[123] = np.nan
a = numpy_to_vtk(values, deep=1)
a.SetName("Bad")
out.GetPointData().AddArray(a)
v = numpy_to_vtk(np.ones((out.GetNumberOfPoints(), 3), dtype=np.float32), deep=1)
v.SetName("Vector")
out.GetPointData().AddArray(v)
"""
refused(ForestClassifier(Input=broken, Seeds=SeedsFromLabels(Input=scene), FeatureArrays=["Kniss3_Intensity", "Bad"]),
        "Feature array 'Bad' is NaN at voxel 123")
refused(ForestClassifier(Input=broken, Seeds=SeedsFromLabels(Input=scene), FeatureArrays=["Vector"]),
        "'Vector' has 3 components")
refused(ForestClassifier(Input=broken, Seeds=SeedsFromLabels(Input=scene), FeatureArrays=["Nope"]),
        "The input has no point array 'Nope'", "Kniss3_GradientMagnitude")
# no feature arrays at all (the raw scene): the forest does not fall back on Intensity/TrueLabel
refused(ForestClassifier(Input=scene, Seeds=SeedsFromLabels(Input=scene)),
        "has no feature arrays", "Intensity Features or Hierarchical CSC Features")
print("Forest Classifier: bad seeds and bad features refused or handled as documented")
