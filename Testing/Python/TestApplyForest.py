"""Apply Forest in pvbatch: a forest saved by the Forest Classifier and applied again to the
training volume gives the identical probabilities; applied to another noisy instance of the scene
it classifies it (accuracy measured, pinned with a margin); feature arrays the forest does not
use are ignored with a warning; mismatched features, a missing, foreign or truncated model file
and an empty file name are refused with clear messages (captured and asserted)."""

import os

from paraview.simple import *
from paraview import servermanager

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import sparsevr_testing as T

T.load_plugin(globals())

model = os.path.join(T.temp_dir(), "TestApplyForest.svrf")
if os.path.exists(model):
    os.remove(model)

scene = SyntheticScene(Scene="NoisySpiral", Dimensions=[32, 32, 32], NoiseLevel=0.3)
features = IntensityFeatures(Input=scene, Method="Tzeng11")
seeds = SeedsFromLabels(Input=scene)
forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=20, ModelFileName=model)
forest.UpdatePipeline()
T.check(os.path.exists(model), "the Forest Classifier did not save %s" % model)
trained = servermanager.Fetch(forest)

names = ["background", "spiral"]
arrays = ["Probability_" + n for n in names] + ["Label", "Confidence", "Uncertainty"]


def arrays_of(data):
    return {a: vtk_to_numpy(data.GetPointData().GetArray(a)) for a in arrays}


# the training volume again: identical results
apply = ApplyForest(Input=features, ModelFileName=model)
apply.UpdatePipeline()
applied = servermanager.Fetch(apply)
a, b = arrays_of(trained), arrays_of(applied)
for name in arrays:
    T.check(np.array_equal(a[name], b[name]), "%s differs between training and Apply Forest" % name)
T.check(T.field_array(applied, "LabelNames") == names, "LabelNames from the model")
T.check(T.field_array(applied, "NumberOfTrees")[0] == 20, "trees from the model")
T.check(T.field_array(applied, "FeatureNames") == T.field_array(trained, "FeatureNames"), "feature names")
T.check(np.array_equal(T.field_array(applied, "FeatureImportance"), T.field_array(trained, "FeatureImportance")),
        "importance from the model")
T.check(servermanager.Fetch(features).GetPointData().GetArray("Label") is None, "the input was modified")

# another noisy instance (the next "time step"): the model classifies it
other = SyntheticScene(Scene="NoisySpiral", Dimensions=[32, 32, 32], NoiseLevel=0.3, RandomSeed=7)
other_features = IntensityFeatures(Input=other, Method="Tzeng11")
apply_other = ApplyForest(Input=other_features, ModelFileName=model)
data = servermanager.Fetch(apply_other)
truth = vtk_to_numpy(data.GetPointData().GetArray("TrueLabel"))
label = vtk_to_numpy(data.GetPointData().GetArray("Label"))
agreement = float(np.mean(truth == label))
print("model applied to another noise instance: voxel accuracy %.4f" % agreement)
# measured 0.987 (the background is most of the volume)
T.check(agreement > 0.96, "accuracy on the other instance %.4f" % agreement)

# extra feature arrays are ignored (with a warning)
both = IntensityFeatures(Input=features, Method="Kniss3")
catcher = T.ErrorCatcher()
apply_both = ApplyForest(Input=both, ModelFileName=model)
apply_both.UpdatePipeline()
warning = catcher.text()
catcher.restore()
T.check("3 feature array(s) the forest was not trained on" in warning and "Kniss3_SecondDerivative" in warning,
        "warning: %r" % warning)
c = arrays_of(servermanager.Fetch(apply_both))
T.check(np.array_equal(c["Probability_spiral"], a["Probability_spiral"]), "extra arrays changed the result")


def refused(proxy, *expected):
    catcher = T.ErrorCatcher()
    proxy.UpdatePipeline()
    text = catcher.text()
    catcher.restore()
    for e in expected:
        T.check(e in text, "expected %r in the error, got %r" % (e, text))
    return text


# mismatched features: Kniss3 instead of Tzeng11
kniss = IntensityFeatures(Input=scene, Method="Kniss3")
text = refused(ApplyForest(Input=kniss, ModelFileName=model),
               "trained on 11 features but the input offers 3", "Missing (11): Position_X, Position_Y, Position_Z, Tzeng11_GradientMagnitude, Tzeng11_Intensity",
               "Not in the model (3): Kniss3_Intensity")
print("mismatch refused: " + [line for line in text.splitlines() if "trained on" in line][0].split("): ", 1)[-1])
# the same features minus the positions
no_positions = PassArrays(Input=features)
no_positions.PointDataArrays = [n for n in features.PointData.keys() if not n.startswith("Position")]
refused(ApplyForest(Input=no_positions, ModelFileName=model), "trained on 11 features but the input offers 8",
        "Missing (3): Position_X, Position_Y, Position_Z")

# bad files
refused(ApplyForest(Input=features, ModelFileName=model + ".missing"), "does not exist")
foreign = os.path.join(T.temp_dir(), "TestApplyForest-foreign.svrf")
with open(foreign, "w") as f:
    f.write("# vtk DataFile Version 3.0\nnot a forest\n")
refused(ApplyForest(Input=features, ModelFileName=foreign), "is not a valid SparseVR forest model")
truncated = os.path.join(T.temp_dir(), "TestApplyForest-truncated.svrf")
with open(model, "rb") as f:
    content = f.read()
with open(truncated, "wb") as f:
    f.write(content[: len(content) // 2])
refused(ApplyForest(Input=features, ModelFileName=truncated), "the file is truncated")
refused(ApplyForest(Input=features), "needs a model file")

# a model file that cannot be written: the classification is kept, the error names the file
unwritable = os.path.join(T.temp_dir(), "no-such-folder", "forest.svrf")
forest.ModelFileName = unwritable
refused(forest, "Cannot write the forest model to '%s'" % unwritable)
T.check(servermanager.Fetch(forest).GetPointData().GetArray("Label") is not None, "output kept")
print("Apply Forest: identical re-application, another volume, mismatches and bad files checked")
