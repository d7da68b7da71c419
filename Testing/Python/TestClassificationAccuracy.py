"""Classification Accuracy: Dice 1 for identical arrays, and the exact values of a constructed
case computed independently with numpy."""

import numpy as np
from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())

scene = SyntheticScene(Scene="Tubes", Dimensions=[40, 40, 40], NoiseLevel=0.2)


def table_of(proxy):
    t = servermanager.Fetch(proxy)
    cols = {t.GetColumnName(c): t.GetColumn(c) for c in range(t.GetNumberOfColumns())}
    values = {}
    for name, col in cols.items():
        if col.IsA("vtkStringArray"):
            values[name] = [col.GetValue(i) for i in range(col.GetNumberOfValues())]
        else:
            values[name] = np.array([col.GetTuple1(i) for i in range(col.GetNumberOfTuples())])
    return t, values


same = ClassificationAccuracy(Input=scene, PredictedArray="TrueLabel", TrueArray="TrueLabel")
t, v = table_of(same)
T.check(v["Name"] == ["background", "trunk", "branches"], "class names %s" % v["Name"])
T.check(np.allclose(v["Dice"], 1.0) and np.allclose(v["Precision"], 1.0) and np.allclose(v["Recall"], 1.0),
        "identical arrays must score 1")
T.check(abs(t.GetFieldData().GetArray("MeanDice").GetValue(0) - 1.0) < 1e-12, "MeanDice must be 1")

# A constructed prediction: the truth, except that voxels of intermediate intensity (boundaries
# and noise) are given a wrong class: structures become background, background becomes trunk.
# PythonCalculator writes doubles: whole-valued float labels are accepted.
calc = PythonCalculator(Input=scene, ArrayName="Label")
calc.Expression = ("where((inputs[0].PointData['Intensity'] > 0.35) & (inputs[0].PointData['Intensity'] < 0.65), "
                   "where(inputs[0].PointData['TrueLabel'] > 1, 1, 2), inputs[0].PointData['TrueLabel'])")
acc = ClassificationAccuracy(Input=calc)
t, v = table_of(acc)
truth = T.point_array(scene, "TrueLabel")
pred = T.point_array(calc, "Label")
for c in (1, 2, 3):
    tp = np.sum((truth == c) & (pred == c))
    fp = np.sum((truth != c) & (pred == c))
    fn = np.sum((truth == c) & (pred != c))
    T.check(v["TruePositives"][c - 1] == tp and v["PredictedVoxels"][c - 1] == tp + fp and
            v["TrueVoxels"][c - 1] == tp + fn, "class %d counts" % c)
    T.check(abs(v["Dice"][c - 1] - 2 * tp / (2 * tp + fp + fn)) < 1e-12, "class %d Dice" % c)
    T.check(abs(v["Precision"][c - 1] - tp / (tp + fp)) < 1e-12, "class %d precision" % c)
    T.check(abs(v["Recall"][c - 1] - tp / (tp + fn)) < 1e-12, "class %d recall" % c)
    for p in (1, 2, 3):
        column = "Predicted " + ["background", "trunk", "branches"][p - 1]
        T.check(v[column][c - 1] == np.sum((truth == c) & (pred == p)), "confusion %d -> %d" % (c, p))
mean = t.GetFieldData().GetArray("MeanDice").GetValue(0)
T.check(abs(mean - (v["Dice"][1] + v["Dice"][2]) / 2) < 1e-12, "MeanDice is the mean over trunk and branches")
T.check(0.3 < mean < 0.99, "the constructed errors must lower the Dice (got %.3f)" % mean)
print("classification accuracy OK: constructed mean Dice %.4f" % mean)
