"""Bad input to the foundation filters gets a clear message, the filter fails cleanly and its
input is left as it was."""

import numpy as np
from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())

scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[24, 24, 24], NoiseLevel=0.2)
before = {name: T.point_array(scene, name).copy() for name in ("Intensity", "TrueLabel")}


def expect_error(make_proxy, *fragments):
    """Creates and updates a proxy, which must fail with a message containing every fragment.
    (paraview.simple already runs the pipeline while creating a filter, so both happen inside.)"""
    with T.ErrorCatcher() as errors:
        make_proxy().UpdatePipeline()
        text = errors.text()
    for fragment in fragments:
        T.check(fragment in text, "expected %r in the error, got:\n%s" % (fragment, text))
    return text


expect_error(lambda: SeedsFromLabels(Input=Sphere()), "vtkImageData")
expect_error(lambda: SeedsFromLabels(Input=scene, LabelArray="Nope"),
             "has no array 'Nope' (LabelArray)", "Its point arrays: Intensity, TrueLabel")
expect_error(lambda: SeedsFromLabels(Input=scene, LabelArray="Intensity"),
             "labels must be whole numbers", "Calculator")

zeros = PythonCalculator(Input=scene, ArrayName="Blank", Expression="inputs[0].PointData['TrueLabel'] * 0")
expect_error(lambda: SeedsFromLabels(Input=zeros, LabelArray="Blank"), "holds no class")

nan = PythonCalculator(Input=scene, ArrayName="NaNLabels",
                       Expression="where(inputs[0].PointData['TrueLabel'] == 2, sqrt(inputs[0].PointData['TrueLabel'] - 3.0), inputs[0].PointData['TrueLabel'])")
expect_error(lambda: SeedsFromLabels(Input=nan, LabelArray="NaNLabels"), "nan", "whole numbers")

# Scribble over a seed array that is not made of labels
fractional = PythonCalculator(Input=scene, ArrayName="Seeds", Expression="inputs[0].PointData['Intensity']")
expect_error(lambda: Scribble(Input=fractional, Strokes=[Line()], Label=2), "seed array", "whole numbers")

# strokes that miss the volume: a warning, and the seeds are all 0
with T.ErrorCatcher() as errors:
    far = Scribble(Input=scene, Strokes=[Line(Point1=[100, 100, 100], Point2=[120, 100, 100])], Label=2)
    far.UpdatePipeline()
    T.check("No stroke touched the reference grid" in errors.text(), errors.text())
T.check(np.all(T.point_array(far, "Seeds") == 0), "strokes outside the grid must leave no seed")

# (set after creation: a value equal to the XML default would be replaced by the domain's pick)
def accuracy_of_missing_label():
    missing = ClassificationAccuracy(Input=scene)
    missing.PredictedArray = "Label"
    return missing


expect_error(accuracy_of_missing_label, "has no array 'Label' (PredictedArray)", "Append Attributes")
expect_error(lambda: ClassificationAccuracy(Input=scene, PredictedArray="Intensity"), "whole numbers")

# the source refuses impossible grids (scripts are not held to the GUI's domain)
expect_error(lambda: SyntheticScene(Scene="Tubes", Dimensions=[0, 8, 8]), "Dimensions must be between 1 and 4096")

for name, values in before.items():
    T.check(np.array_equal(T.point_array(scene, name), values), "%s of the input changed" % name)
T.check(servermanager.Fetch(scene).GetPointData().GetArray("Seeds") is None, "the input gained arrays")
print("bad input is refused with clear messages")
