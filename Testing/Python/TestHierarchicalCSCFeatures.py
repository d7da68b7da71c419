"""Hierarchical CSC Features in pvbatch: the documented properties and defaults, the feature
arrays (names, feature key, finite values, positions), the dictionary output's shapes, the field
data histories, the Dictionary input reproducing the features, Hierarchical off, and a one-slice
input."""

from paraview.simple import *
from paraview import servermanager

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkDataObject

import sparsevr_testing as T

T.load_plugin(globals())

# defaults, as documented
default_scene = SyntheticScene(Dimensions=[8, 8, 8])
default_scene.UpdatePipeline()  # the array list picks its default from the input's arrays
defaults = HierarchicalCSCFeatures(Input=default_scene)
expected_defaults = {
    "Scalars": "Intensity", "Levels": 3, "AtomsPerLevel": 12, "FilterSizes": [7, 15, 31],
    "Responses": "Raw and Pooled", "InitialAtoms": "Patches", "SeedArray": "Seeds",
    "Rho": 0.0, "Relaxation": 1.8, "BlackoutFraction": 0.125, "Boundary": "Circular",
    "Normalize": 1, "Hierarchical": 1, "Auto": "Off", "AppendPosition": 1, "RandomSeed": 0,
}
for name, value in expected_defaults.items():
    got = defaults.GetPropertyValue(name)
    if isinstance(value, list):
        got = list(got)
    T.check(got == value, "default %s is %r, expected %r" % (name, got, value))
for name in ["Lambda", "LearningIterations", "CodingIterations", "Tolerance"]:
    T.check(defaults.GetPropertyValue(name) > 0, "default %s must be positive" % name)
Delete(defaults)

levels, atoms, sizes = 2, 6, [5, 9]
scene = SyntheticScene(Scene="Alphabet", Dimensions=[32, 32, 32])
features = HierarchicalCSCFeatures(Input=scene, Levels=levels, AtomsPerLevel=atoms, FilterSizes=sizes,
                                   LearningIterations=10, CodingIterations=10, RandomSeed=3)
features.UpdatePipeline()

raw_names = ["CSC_L%d_%02d" % (m, k) for m in range(1, levels + 1) for k in range(atoms)]
names = raw_names + [n + "_Pooled" for n in raw_names]
positions = ["Position_X", "Position_Y", "Position_Z"]
info = features.GetDataInformation().DataInformation
for name in names + positions:
    ai = info.GetArrayInformation(name, vtkDataObject.POINT)
    T.check(ai is not None, "no point array %s" % name)
    T.check(ai.HasInformationKey("vtkSparseVRKeys", "FEATURE_ARRAY"),
            "%s is not marked as a feature" % name)
for name in ["Intensity", "TrueLabel"]:
    ai = info.GetArrayInformation(name, vtkDataObject.POINT)
    T.check(ai is not None and not ai.HasInformationKey("vtkSparseVRKeys", "FEATURE_ARRAY"),
            "%s must pass through unmarked" % name)
feature_arrays = [n for n in features.PointData.keys() if n.startswith("CSC_") or n.startswith("Position_")]
T.check(sorted(feature_arrays) == sorted(names + positions), "feature arrays: %s" % feature_arrays)

data = servermanager.Fetch(features)
pd = data.GetPointData()
energy = 0.0
for name in names:
    v = vtk_to_numpy(pd.GetArray(name))
    T.check(v.dtype == np.float32 and v.shape == (32 ** 3,), "%s has shape %s" % (name, v.shape))
    T.check(np.all(np.isfinite(v)), "%s holds non-finite values" % name)
    energy += float(np.sum(v.astype(np.float64) ** 2))
T.check(energy > 0.0, "every response is zero")

# a pooled response is the raw response's magnitude smoothed by a Gaussian of a quarter of the
# atom's size (scipy.ndimage, mirrored borders, as the filter bank)
from scipy import ndimage
for m, size in ((1, sizes[0]), (2, sizes[1])):
    for k in (0, atoms - 1):
        name = "CSC_L%d_%02d" % (m, k)
        r = vtk_to_numpy(pd.GetArray(name)).reshape(32, 32, 32).astype(np.float64)
        expected = ndimage.gaussian_filter(np.abs(r), size / 4.0, mode="reflect", truncate=4.0)
        pooled = vtk_to_numpy(pd.GetArray(name + "_Pooled")).reshape(32, 32, 32)
        error = float(np.abs(pooled - expected).max() / (np.abs(expected).max() + 1e-12))
        T.check(error < 1e-5, "%s_Pooled differs from the smoothed magnitude by %.2e" % (name, error))

# one response form alone
for form, expected_names in (("Raw", raw_names), ("Pooled", [n + "_Pooled" for n in raw_names])):
    only = HierarchicalCSCFeatures(Input=scene, Levels=levels, AtomsPerLevel=atoms, FilterSizes=sizes,
                                   LearningIterations=10, CodingIterations=10, RandomSeed=3, Responses=form)
    got = sorted(n for n in only.PointData.keys() if n.startswith("CSC_"))
    T.check(got == sorted(expected_names), "Responses %s gives %s" % (form, got))
    if form == "Pooled":
        # the same coding as with both forms: the pooled arrays are equal
        p1 = T.point_array(only, "CSC_L2_01_Pooled")
        T.check(np.array_equal(p1, vtk_to_numpy(pd.GetArray("CSC_L2_01_Pooled"))), "Pooled alone differs")
    Delete(only)
x = vtk_to_numpy(pd.GetArray("Position_X"))
z = vtk_to_numpy(pd.GetArray("Position_Z"))
T.check(abs(x.min()) < 1e-7 and abs(x.max() - 1.0) < 1e-6 and abs(x[1] - 1.0 / 31) < 1e-6, "Position_X range")
T.check(abs(z[32 * 32] - 1.0 / 31) < 1e-6, "Position_Z steps per slice")

# field data: per level histories, iterations, timings, lambda_max
fd = data.GetFieldData()
for m in range(1, levels + 1):
    p = "CSC_L%d_" % m
    lo = T.field_array(data, p + "LearningObjective")
    T.check(len(lo) == 10 and np.all(np.isfinite(lo)), "%sLearningObjective %s" % (p, lo))
    for suffix in ["LearningPrimalResidual", "LearningDualResidual", "UpdateDataFidelity", "UpdatePrimalResidual",
                   "UpdateDualResidual", "LearningRho", "UpdateRho"]:
        T.check(len(T.field_array(data, p + suffix)) == 10, "%s%s" % (p, suffix))
    co = T.field_array(data, p + "CodingObjective")
    T.check(1 <= len(co) <= 10, "%sCodingObjective has %d entries" % (p, len(co)))
    for suffix in ["CodingPrimalResidual", "CodingDualResidual", "CodingRho"]:
        T.check(len(T.field_array(data, p + suffix)) == len(co), "%s%s" % (p, suffix))
    it = T.field_array(data, p + "Iterations")
    T.check(list(it) == [10, len(co)], "%sIterations %s" % (p, it))
    seconds = T.field_array(data, p + "Seconds")
    T.check(len(seconds) == 2 and min(seconds) >= 0.0, "%sSeconds %s" % (p, seconds))
    T.check(T.field_array(data, p + "LambdaMax")[0] > 0.0, "%sLambdaMax" % p)
    T.check(T.field_array(data, p + "FinalObjective")[0] > 0.0, "%sFinalObjective" % p)
    T.check(list(T.field_array(data, p + "CodingGrid")) == [32, 32, 32], "%sCodingGrid" % p)
    scale = T.field_array(data, p + "InputScale")
    T.check(len(scale) == 2 and scale[1] > 0.0, "%sInputScale %s" % (p, scale))

# the dictionary output: one image block per level, Atom_0 ... Atom_5 of s^3 voxels, unit norm
dictionary = servermanager.Fetch(features, idx=1)
T.check(dictionary.IsA("vtkMultiBlockDataSet") and dictionary.GetNumberOfBlocks() == levels,
        "dictionary output: %s" % dictionary.GetClassName())
for m, s in enumerate(sizes):
    block = dictionary.GetBlock(m)
    T.check(block.IsA("vtkImageData") and block.GetDimensions() == (s, s, s),
            "block %d dims %s" % (m, block.GetDimensions()))
    T.check(dictionary.GetMetaData(m).Get(dictionary.NAME()) == "Level%d" % (m + 1), "block name")
    for k in range(atoms):
        a = vtk_to_numpy(block.GetPointData().GetArray("Atom_%d" % k)).astype(np.float64)
        T.check(abs(np.linalg.norm(a) - 1.0) < 1e-4, "atom %d of level %d has norm %g" % (k, m + 1, np.linalg.norm(a)))

# the learned dictionary fed back reproduces the features exactly
reuse = HierarchicalCSCFeatures(Input=scene, Dictionary=OutputPort(features, 1), Levels=levels, AtomsPerLevel=atoms,
                                FilterSizes=sizes, LearningIterations=10, CodingIterations=10, RandomSeed=3)
again = servermanager.Fetch(reuse)
for name in names:
    a = vtk_to_numpy(pd.GetArray(name))
    b = vtk_to_numpy(again.GetPointData().GetArray(name))
    T.check(np.array_equal(a, b), "%s differs with the dictionary fed back (max %g)" % (name, np.abs(a - b).max()))
T.check(list(T.field_array(again, "CSC_L1_Iterations"))[0] == 0, "no learning with a given dictionary")

# Hierarchical off: level 2 codes the volume, so its input statistics are level 1's
multi = HierarchicalCSCFeatures(Input=scene, Dictionary=OutputPort(features, 1), Levels=levels, AtomsPerLevel=atoms,
                                FilterSizes=sizes, CodingIterations=10, Hierarchical=0)
multi_data = servermanager.Fetch(multi)
s1, s2 = T.field_array(multi_data, "CSC_L1_InputScale"), T.field_array(multi_data, "CSC_L2_InputScale")
T.check(np.allclose(s1, s2), "Hierarchical off: level 2 should code the volume (input scale %s vs %s)" % (s2, s1))
T.check(not np.allclose(T.field_array(data, "CSC_L2_InputScale"), T.field_array(data, "CSC_L1_InputScale")),
        "Hierarchical on: level 2 should code level 1's approximation")
T.check(np.array_equal(vtk_to_numpy(multi_data.GetPointData().GetArray("CSC_L1_00")), vtk_to_numpy(pd.GetArray("CSC_L1_00"))),
        "Hierarchical off must not change level 1")

# Auto: the model chosen for the volume, its reasons in the field data, arrays to match
auto = HierarchicalCSCFeatures(Input=scene, Auto=1, LearningIterations=10, CodingIterations=10)
auto_data = servermanager.Fetch(auto)
reasons = auto_data.GetFieldData().GetAbstractArray("AutoModel")
T.check(reasons is not None and reasons.GetNumberOfValues() == 3, "Auto: no AutoModel reasons")
reasons = [reasons.GetValue(i) for i in range(reasons.GetNumberOfValues())]
chosen_sizes = [int(v) for v in reasons[0].split(":")[0].split()[1:]]
chosen_levels = int(reasons[1].split(":")[0].split()[1])
chosen_atoms = int(reasons[2].split(":")[0].split()[1])
T.check(len(chosen_sizes) == chosen_levels and 4 <= chosen_atoms <= 16, "Auto chose %s" % reasons)
auto_names = sorted(n for n in auto.PointData.keys() if n.startswith("CSC_"))
T.check(auto_names == sorted(n + p for n in ("CSC_L%d_%02d" % (m, k) for m in range(1, chosen_levels + 1)
                                              for k in range(chosen_atoms)) for p in ("", "_Pooled")),
        "Auto's feature arrays %s do not match its choice %s" % (auto_names, reasons))
auto_dictionary = servermanager.Fetch(auto, idx=1)
T.check([auto_dictionary.GetBlock(m).GetDimensions()[0] for m in range(chosen_levels)] == chosen_sizes,
        "Auto's atoms do not have the chosen sizes")
print("Auto: " + " | ".join(reasons))
with T.ErrorCatcher() as catcher:
    refused = HierarchicalCSCFeatures(Input=scene, Dictionary=OutputPort(features, 1), Auto=1)
    refused.UpdatePipeline()
T.check("Auto chooses" in catcher.text(), "Auto with a Dictionary input should be refused: " + catcher.text())

# one slice: 2D atoms
flat = SyntheticScene(Scene="Alphabet", Dimensions=[40, 36, 1])
thin = HierarchicalCSCFeatures(Input=flat, Levels=2, AtomsPerLevel=6, FilterSizes=[7, 15], LearningIterations=10,
                               CodingIterations=10, Boundary="Padded")
thin_data = servermanager.Fetch(thin)
for name in names:
    v = vtk_to_numpy(thin_data.GetPointData().GetArray(name))
    T.check(v.shape == (40 * 36,) and np.all(np.isfinite(v)), "one-slice %s" % name)
T.check(list(T.field_array(thin_data, "CSC_L2_CodingGrid"))[2] == 1, "no padding along the one-voxel axis")
thin_dictionary = servermanager.Fetch(thin, idx=1)
T.check(thin_dictionary.GetBlock(0).GetDimensions() == (7, 7, 1) and
        thin_dictionary.GetBlock(1).GetDimensions() == (15, 15, 1), "one-slice atoms are flat")
print("Hierarchical CSC Features: %d features, dictionary shapes, histories, reuse, Hierarchical off, Auto and one slice checked"
      % len(names + positions))

# Auto with seeds: CSC only where the input's own features leave room for it
def auto_with_seeds(scene_name, auto="Model size"):
    volume = SyntheticScene(Scene=scene_name, Dimensions=[32, 32, 32], NoiseLevel=0.25)
    bank = FilterBankFeatures(Input=volume, Scales=[0.7, 1.6, 3.5])
    chosen = HierarchicalCSCFeatures(Input=bank, Seeds=SeedsFromLabels(Input=volume), Auto=auto,
                                     LearningIterations=10, CodingIterations=10)
    out = servermanager.Fetch(chosen)
    arrays = [out.GetPointData().GetArrayName(i) for i in range(out.GetPointData().GetNumberOfArrays())]
    scores = list(T.field_array(out, "AutoFeatureScores"))
    kept = T.field_array(out, "AutoFeatures")
    reasons = T.field_array(out, "AutoModel")
    if auto == "Cheapest models":
        return arrays, scores, kept, reasons, out, servermanager.Fetch(chosen, idx=1)
    return arrays, scores, kept, reasons


arrays, scores, kept, reasons = auto_with_seeds("NoisySpiral")
print("Auto on NoisySpiral: %s | %s" % (scores, reasons[-1]))
# the bank alone labels every left-out stroke slice's seeds: no CSC is computed
T.check(len(scores) == 1 and scores[0] >= 0.99, "NoisySpiral scores %s" % scores)
T.check(kept == ["FB"] and not any(a.startswith("CSC_") for a in arrays), "NoisySpiral kept %s, arrays %s" % (kept, arrays))
T.check("within 0.010 of a perfect 1" in reasons[-1], reasons[-1])
T.check(any(a.startswith("FB_") for a in arrays), "the bank's arrays pass through")
arrays, scores, kept, reasons = auto_with_seeds("Alphabet")
print("Auto on Alphabet: %s | %s" % (scores, reasons[-1]))
# the letters need more context than the bank's largest scale: CSC is computed and kept
T.check(len(scores) == 1 and 0.0 <= scores[0] < 0.99, "Alphabet scores %s" % scores)
T.check(kept == ["FB", "CSC"] and any(a.endswith("_Pooled") for a in arrays), "Alphabet kept %s" % kept)
T.check(len(reasons) == 4 and reasons[-1].startswith("Features: the input's and CSC"), reasons)
T.check(("mean F1 %.3f" % scores[0]) in reasons[-1], reasons[-1])

# Auto Cheapest models: the same validation, then the level resolution from its score, coded with
# the properties' model (3 x 12 atoms of 7 15 31)
arrays, scores, kept, reasons, out, dictionary = auto_with_seeds("Alphabet", "Cheapest models")
resolution = T.field_array(out, "AutoLevelResolution")
print("Auto Cheapest models on Alphabet: %s | %s | %s" % (scores, resolution, reasons[-1]))
# the sentence names the score and the threshold (csc/FamilyChoice.h, fullBelow) it was held against
import re
held = re.search(r"score ([0-9.]+), (below|at least) ([0-9.]+)", reasons[-1])
T.check(held is not None and held.group(1) == "%.3f" % scores[0], reasons[-1])
expected = "Pyramid" if scores[0] >= float(held.group(3)) else "Full"
T.check(held.group(2) == ("at least" if expected == "Pyramid" else "below"), reasons[-1])
T.check(kept == ["FB", "CSC"] and resolution == [expected], "Alphabet kept %s at %s" % (kept, resolution))
T.check(len(reasons) == 2 and reasons[-1].startswith("LevelResolution " + expected), reasons)
T.check(len([a for a in arrays if a.startswith("CSC_L1_") and not a.endswith("_Pooled")]) == 12 and
        any(a.startswith("CSC_L3_") for a in arrays), "Cheapest models codes with the properties' model: %s" % arrays)
# Pyramid's atoms at level 3 are FilterSizes / 4 (31 -> 8), Full's 31
T.check(dictionary.GetBlock(2).GetDimensions()[0] == (8 if expected == "Pyramid" else 31),
        "level 3 atoms %s at %s" % (dictionary.GetBlock(2).GetDimensions(), expected))
arrays, scores, kept, reasons, out, _ = auto_with_seeds("NoisySpiral", "Cheapest models")
T.check(kept == ["FB"] and out.GetFieldData().GetAbstractArray("AutoLevelResolution") is None,
        "NoisySpiral: the bank alone, no resolution: %s %s" % (kept, reasons))
# the bank alone at a saturated score needs a confident validation too (csc/FamilyChoice.h,
# bankAloneConfidence): the reason names the mean probability of the seeds' own class, reported
confidence = list(T.field_array(out, "AutoFeatureConfidence"))
T.check(len(confidence) == 1 and 0.96 <= confidence[0] <= 1.0, "NoisySpiral confidence %s" % confidence)
T.check(("with a mean probability of their own class of %.3f (at least 0.960)" % confidence[0]) in reasons[-1], reasons[-1])
with T.ErrorCatcher() as catcher:
    unseeded = HierarchicalCSCFeatures(Input=FilterBankFeatures(Input=scene), Auto="Cheapest models")
    unseeded.UpdatePipeline()
T.check("there is no Seeds input: connect the seeds the Forest Classifier trains on, or set Auto to 1" in catcher.text(),
        "Cheapest models without seeds should be refused: " + catcher.text())
print("Auto Cheapest models: resolution from the validation score, the properties' model, refused without seeds")
