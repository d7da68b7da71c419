"""Repeated class names (LabelNames "bg, same, same") never merge two classes: the forest, its
LabelNames and Classification Accuracy's rows and columns all call class 3 "same_3", with a
warning. Before, the accuracy table had one "Predicted same" column and class 2's was lost."""

import numpy as np
from paraview import servermanager
from paraview.simple import *
from vtkmodules.util.numpy_support import vtk_to_numpy

import sparsevr_testing as T

T.load_plugin(globals())
catcher = T.ErrorCatcher()
scene = SyntheticScene(Scene="Tubes", Dimensions=[24, 24, 24])
seeds = SeedsFromLabels(Input=scene, NumberOfSlices=3, MaxSeedsPerClassAndSlice=100)
named = T.with_label_names(seeds, ("bg", "same", "same"))

features = IntensityFeatures(Input=scene)
forest = ForestClassifier(Input=features, Seeds=named, NumberOfTrees=10)
catcher.clear()
forest.UpdatePipeline()
T.check("class 3 'same' is called 'same_3'" in catcher.text(), catcher.text())
out = servermanager.Fetch(forest)
arrays = [out.GetPointData().GetArrayName(i) for i in range(out.GetPointData().GetNumberOfArrays())]
for a in ("Probability_bg", "Probability_same", "Probability_same_3"):
    T.check(a in arrays, "%s missing from %s" % (a, arrays))
T.check(T.field_array(out, "LabelNames") == ["bg", "same", "same_3"], T.field_array(out, "LabelNames"))

# the accuracy of a volume that still says "same" twice (its own LabelNames) keeps every column
truth_named = T.with_label_names(forest, ("bg", "same", "same"))
accuracy = ClassificationAccuracy(Input=truth_named)
catcher.clear()
accuracy.UpdatePipeline()
T.check("'same_3'" in catcher.text(), catcher.text())
table = servermanager.Fetch(accuracy)
columns = [table.GetColumnName(i) for i in range(table.GetNumberOfColumns())]
T.check("Predicted same" in columns and "Predicted same_3" in columns and "Predicted bg" in columns, columns)
label = vtk_to_numpy(out.GetPointData().GetArray("Label"))
truth = vtk_to_numpy(out.GetPointData().GetArray("TrueLabel"))
for c, name in ((2, "Predicted same"), (3, "Predicted same_3")):
    column = vtk_to_numpy(table.GetColumnByName(name))
    T.check(column.sum() == np.count_nonzero((label == c) & (truth > 0)), "%s counts %d" % (name, column.sum()))
catcher.restore()
print("repeated class names keep every class")
