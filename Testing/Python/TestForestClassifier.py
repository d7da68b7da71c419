"""Forest Classifier in pvbatch: documented properties and defaults, the output arrays (names,
ranges, probabilities summing to 1, Label/Confidence/Uncertainty consistent with them), field
data, the default feature selection (only arrays marked as features), the input left untouched,
the caches (new seeds re-train without re-quantising; a new ModelFileName neither re-trains nor
re-predicts), the automatic forest size, and class names made into array names. Dice scores are checked in
TestForestDice.py."""

import os

from paraview.simple import *
from paraview import servermanager

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkDataObject

import sparsevr_testing as T

T.load_plugin(globals())

# documentation and defaults
pxm = servermanager.ProxyManager()
for name in ["ForestClassifier", "ApplyForest", "IntensityFeatures"]:
    proxy = pxm.NewProxy("filters", name)
    T.check(proxy is not None and len(proxy.GetDocumentation().GetDescription() or "") > 40,
            "proxy %s is missing or undocumented" % name)
    it = proxy.NewPropertyIterator()
    it.Begin()
    while not it.IsAtEnd():
        prop = it.GetProperty()
        if not prop.GetInformationOnly() and prop.GetPanelVisibility() != "never":
            doc = prop.GetDocumentation()
            T.check(doc is not None and len(doc.GetDescription().strip()) > 10,
                    "property %s of %s has no documentation" % (it.GetKey(), name))
        it.Next()

scene = SyntheticScene(Scene="Alphabet", Dimensions=[40, 40, 40], NoiseLevel=0.25)
features = IntensityFeatures(Input=scene, Method="Tzeng11")
seeds = SeedsFromLabels(Input=scene)
forest = ForestClassifier(Input=features, Seeds=seeds)
expected_defaults = {"SeedArray": "Seeds", "NumberOfTrees": 100, "MaxDepth": 16, "MinSamplesLeaf": 1,
                     "FeaturesPerSplit": 0, "BalanceClasses": 0, "RandomSeed": 0, "ModelFileName": ""}
for name, value in expected_defaults.items():
    got = forest.GetPropertyValue(name)
    T.check(got == value, "default %s is %r, expected %r" % (name, got, value))

forest.NumberOfTrees = 30
forest.UpdatePipeline()
data = servermanager.Fetch(forest)
pd = data.GetPointData()
fd = data.GetFieldData()
names = ["background", "a", "c", "g", "h"]
T.check(T.field_array(data, "LabelNames") == names, "LabelNames %s" % T.field_array(data, "LabelNames"))
probability = np.stack([vtk_to_numpy(pd.GetArray("Probability_" + n)) for n in names], axis=1)
T.check(probability.dtype == np.float32, "probabilities must be float")
T.check(probability.min() >= 0.0 and probability.max() <= 1.0, "probabilities outside [0, 1]")
T.check(np.abs(probability.sum(axis=1) - 1.0).max() < 1e-5, "probabilities do not sum to 1")
label = vtk_to_numpy(pd.GetArray("Label"))
T.check(pd.GetArray("Label").GetDataTypeAsString() == "int", "Label must be int")
T.check(np.array_equal(label, np.argmax(probability, axis=1) + 1), "Label is not the most probable class")
confidence = vtk_to_numpy(pd.GetArray("Confidence"))
T.check(np.array_equal(confidence, probability.max(axis=1)), "Confidence is not the top probability")
top2 = np.sort(probability, axis=1)[:, -2:]
uncertainty = vtk_to_numpy(pd.GetArray("Uncertainty"))
T.check(np.abs(uncertainty - (1.0 - (top2[:, 1] - top2[:, 0]))).max() < 1e-6, "Uncertainty formula")
T.check(uncertainty.min() >= 0.0 and uncertainty.max() <= 1.0, "Uncertainty outside [0, 1]")

# field data
tzeng = ["Tzeng11_Intensity", "Tzeng11_GradientMagnitude", "Tzeng11_NeighborXMinus", "Tzeng11_NeighborXPlus",
         "Tzeng11_NeighborYMinus", "Tzeng11_NeighborYPlus", "Tzeng11_NeighborZMinus", "Tzeng11_NeighborZPlus",
         "Position_X", "Position_Y", "Position_Z"]
feature_names = T.field_array(data, "FeatureNames")
T.check(feature_names == sorted(tzeng), "by default every marked feature array (sorted by name), and nothing else: %s"
        % feature_names)
importance = T.field_array(data, "FeatureImportance")
T.check(len(importance) == 11 and abs(importance.sum() - 1.0) < 1e-9 and importance.min() >= 0.0,
        "importance %s" % importance)
oob = T.field_array(data, "OOBAccuracy")[0]
T.check(0.8 < oob <= 1.0, "OOB accuracy %s" % oob)
T.check(T.field_array(data, "NumberOfTrees")[0] == 30, "trees")
T.check(list(T.field_array(data, "Recomputed")) == [1, 1, 1], "first run computes everything")
for name in ["QuantiseSeconds", "TrainSeconds", "PredictSeconds", "MeanTreeDepth"]:
    T.check(T.field_array(data, name)[0] > 0.0, name)
T.check(list(T.field_array(data, "SeedsPerClass")) == list(T.field_array(servermanager.Fetch(seeds), "SeedsPerClass")),
        "seeds per class")

# the input is left alone
feature_data = servermanager.Fetch(features)
T.check(feature_data.GetPointData().GetArray("Label") is None and
        feature_data.GetPointData().GetArray("Probability_a") is None, "the input was modified")
info = forest.GetDataInformation().DataInformation
for name in ["Label", "Probability_a", "Confidence", "Uncertainty"]:
    ai = info.GetArrayInformation(name, vtkDataObject.POINT)
    T.check(ai is not None and not ai.HasInformationKey("vtkSparseVRKeys", "FEATURE_ARRAY"),
            "%s must not be marked as a feature" % name)

# the GUI's default selection (the domain, once the input is up to date) lists the marked arrays
domain = forest.GetProperty("FeatureArrays").SMProperty.FindDomain("vtkSMArrayListDomain")
listed = sorted(domain.GetString(i) for i in range(domain.GetNumberOfStrings()))
T.check(listed == sorted(tzeng), "FeatureArrays domain lists %s" % listed)

# caches: new seeds re-train and re-predict without re-quantising
seeds.RandomSeed = 5
forest.UpdatePipeline()
data2 = servermanager.Fetch(forest)
T.check(list(T.field_array(data2, "Recomputed")) == [0, 1, 1], "new seeds: %s" % T.field_array(data2, "Recomputed"))
T.check(T.field_array(data2, "QuantiseSeconds")[0] == T.field_array(data, "QuantiseSeconds")[0], "codes reused")
# saving only: nothing recomputed, the file appears
model = os.path.join(T.temp_dir(), "TestForestClassifier.svrf")
if os.path.exists(model):
    os.remove(model)
forest.ModelFileName = model
forest.UpdatePipeline()
data3 = servermanager.Fetch(forest)
T.check(list(T.field_array(data3, "Recomputed")) == [0, 0, 0], "saving: %s" % T.field_array(data3, "Recomputed"))
T.check(os.path.getsize(model) > 1000, "model file not written")
T.check(np.array_equal(vtk_to_numpy(data3.GetPointData().GetArray("Probability_a")),
                       vtk_to_numpy(data2.GetPointData().GetArray("Probability_a"))), "prediction reused")
# an explicit selection trains on those arrays only, in that order
forest.FeatureArrays = ["Tzeng11_Intensity", "Position_Z"]
forest.UpdatePipeline()
data4 = servermanager.Fetch(forest)
T.check(T.field_array(data4, "FeatureNames") == ["Position_Z", "Tzeng11_Intensity"], "explicit selection, sorted by name")
T.check(list(T.field_array(data4, "Recomputed")) == [1, 1, 1], "other features: %s" % T.field_array(data4, "Recomputed"))
forest.FeatureArrays = []

# automatic size: batches of 10 trees until the OOB accuracy levels off
forest.NumberOfTrees = 0
forest.UpdatePipeline()
data5 = servermanager.Fetch(forest)
trees = T.field_array(data5, "NumberOfTrees")[0]
curve = T.field_array(data5, "OOBAccuracyCurve")
T.check(trees % 10 == 0 and len(curve) == trees // 10 and 20 <= trees <= 200, "automatic size %d, curve %s" % (trees, curve))
T.check(curve[-1] - curve[-2] < 0.002, "stopped before the OOB accuracy levelled off: %s" % curve)
print("automatic size: %d trees, OOB curve %s" % (trees, np.round(curve, 4)))

# class names with spaces and punctuation become valid array names
named = SeedsFromLabels(Input=scene)
renamed = ProgrammableFilter(Input=named)
renamed.Script = """
from vtkmodules.vtkCommonCore import vtkStringArray
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
names = vtkStringArray()
names.SetName("LabelNames")
for n in ["back ground", "a-1", "c", "g/h", "h"]:
    names.InsertNextValue(n)
out.GetFieldData().RemoveArray("LabelNames")
out.GetFieldData().AddArray(names)
"""
forest2 = ForestClassifier(Input=features, Seeds=renamed, NumberOfTrees=5)
forest2.UpdatePipeline()
keys = forest2.PointData.keys()
for n in ["Probability_back_ground", "Probability_a_1", "Probability_c", "Probability_g_h", "Probability_h"]:
    T.check(n in keys, "%s missing from %s" % (n, keys))
# the column order is the forest's own: FeatureArrays in any order, or left empty (the marked
# features in the input's array order), give the same forest
bank = FilterBankFeatures(Input=scene, Scales=[0.7, 1.6, 3.5])
bank.UpdatePipeline()
bank_names = [n for n in bank.PointData.keys() if n.startswith("FB_")]
labels = []
for listed in ([], sorted(bank_names), list(reversed(sorted(bank_names)))):
    ordered = ForestClassifier(Input=bank, Seeds=seeds, NumberOfTrees=10, FeatureArrays=listed)
    labels.append(T.point_array(ordered, "Uncertainty"))
    used = T.field_array(ordered.GetClientSideObject().GetOutputDataObject(0), "FeatureNames")
    T.check(list(used) == sorted(bank_names), "the forest's columns are sorted by name: %r" % (list(used)[:4],))
    Delete(ordered)
for other in labels[1:]:
    T.check(np.array_equal(labels[0], other), "the same forest whatever the order of FeatureArrays")

# a Seed Editor's seeds are looked for in the box its strokes changed (LABELED_EXTENT on its
# array): the same forest as from a copy of the seeds (read whole); a seed array modified since
# (in place, then Modified) is read whole, so a seed put outside the box counts
editor = SeedEditor(Input=scene)
editor.ClassNames = ["background", "a", "b"]
editor.Strokes = [0, 1, 1.5, 2, 2, 3.0, 3.0, 20.0, 36.0, 3.0, 20.0, 0, 2, 1.5, 2, 2, 3.0, 30.0, 20.0, 36.0, 30.0, 20.0]
boxed = ForestClassifier(Input=features, Seeds=editor, NumberOfTrees=10)
copied = ForestClassifier(Input=features, NumberOfTrees=10,
                          Seeds=Calculator(Input=editor, Function="Seeds", ResultArrayName="Seeds", ResultArrayType="Int"))
T.check(np.array_equal(T.point_array(boxed, "Label"), T.point_array(copied, "Label")),
        "the seeds found in the strokes' box train the forest the whole scan trains")
T.check("Probability_b" not in boxed.PointData.keys(), "two classes painted: %s" % boxed.PointData.keys())
painted = editor.GetClientSideObject().GetOutputDataObject(0).GetPointData().GetArray("Seeds")
vtk_to_numpy(painted).reshape(40, 40, 40)[5, 35, 5] = 3  # slice 5: outside the strokes' slice 20
painted.Modified()
algorithm = boxed.GetClientSideObject()  # the proxy would not update: none of its properties changed
algorithm.Modified()
algorithm.Update()
out = algorithm.GetOutputDataObject(0).GetPointData()
names = [out.GetArrayName(a) for a in range(out.GetNumberOfArrays())]
T.check("Probability_b" in names, "a seed of class 3 put in the array since must be found: %s" % names)
print("Forest Classifier: arrays, field data, caches and selection checked")
