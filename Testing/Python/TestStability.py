"""Stability where methods fail (issue: speed, accuracy, stability): the properties that must
always hold, whatever the scene, noise, seeds or solver settings.

- solver: huge dynamic range (with and without Normalize), extreme Lambda and fixed Rho give
  finite features or a clear message, never NaN and never a hang (CTest's timeout);
- classification: with seeds for every class the forest never collapses to one class, even at
  noise twice the contrast; Dice varies little across random seeds (bound measured, then set
  with a margin: see the figures printed by this test)."""

import math
import statistics

import numpy as np
from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())

small = dict(Levels=2, AtomsPerLevel=6, FilterSizes=[5, 9], LearningIterations=8, CodingIterations=8)


def features_of(proxy):
    data = servermanager.Fetch(proxy)
    pd = data.GetPointData()
    return {pd.GetArrayName(i): T.point_array(proxy, pd.GetArrayName(i))
            for i in range(pd.GetNumberOfArrays()) if pd.GetArrayName(i).startswith("CSC_")}


def all_finite(arrays):
    return all(np.isfinite(a).all() for a in arrays.values())


scene = SyntheticScene(Scene="Tubes", Dimensions=[24, 24, 24], NoiseLevel=0.3)

# --- solver stability ----------------------------------------------------------------------------
# a huge dynamic range: intensities around 1e9 varying by 1e6
huge = Calculator(Input=scene, ResultArrayName="Huge", Function="1e9 + 1e6*Intensity", ResultArrayType="Double")
normalised = features_of(HierarchicalCSCFeatures(Input=huge, Scalars="Huge", **small))
T.check(len(normalised) == 24 and all_finite(normalised), "huge range with Normalize: non-finite features")
reference = features_of(HierarchicalCSCFeatures(Input=scene, **small))
# Normalize makes the features independent of an affine change of the intensities
worst = max(float(np.abs(normalised[k] - reference[k]).max() / (np.abs(reference[k]).max() + 1e-12))
            for k in reference)
print("huge range, normalised: largest relative difference to the plain volume %.2e" % worst)
T.check(worst < 1e-2, "Normalize should make the features invariant to scale and offset (%.2e)" % worst)

with T.ErrorCatcher() as errors:
    raw = HierarchicalCSCFeatures(Input=huge, Scalars="Huge", Normalize=0, **small)
    raw.UpdatePipeline()
    raw_features = features_of(raw)
    message = errors.text()
T.check((raw_features and all_finite(raw_features)) or "lambda" in message.lower(),
        "huge range without Normalize: neither finite features nor a message:\n" + message)
print("huge range without Normalize: %s" % ("finite features" if raw_features else "refused: " + message.strip()[:160]))

for settings in (dict(Lambda=1e-4), dict(Lambda=1e-4, Rho=1e-4), dict(Rho=1e4), dict(Rho=1e-4), dict(Relaxation=1.0, Rho=1e3)):
    with T.ErrorCatcher() as errors:
        proxy = HierarchicalCSCFeatures(Input=scene, **dict(small, **settings))
        proxy.UpdatePipeline()
        values = features_of(proxy)
        message = errors.text()
    T.check((values and all_finite(values)) or message, "%s: no features and no message" % settings)
    T.check(not values or all_finite(values), "%s: non-finite features" % settings)
    print("%-40s %s" % (settings, "finite" if values else "refused: " + message.strip()[:120]))
    Delete(proxy)

# --- classification stability --------------------------------------------------------------------
def mean_dice(volume, features, seeds, trees=30, seed=0):
    forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=trees, RandomSeed=seed)
    table = servermanager.Fetch(ClassificationAccuracy(Input=forest))
    labels = T.point_array(forest, "Label")
    return table.GetFieldData().GetArray("MeanDice").GetValue(0), len(set(labels.tolist()))


# no collapse to one class, even where intensity tells little (noise 2x the contrast)
for noise in (1.0, 2.0):
    noisy = SyntheticScene(Scene="BallsAndRods", Dimensions=[32, 32, 32], NoiseLevel=noise)
    seeds = SeedsFromLabels(Input=noisy, ErosionRadius=1, MaxSeedsPerClassAndSlice=0)
    for name, features in (("Tzeng11", IntensityFeatures(Input=noisy)),
                           ("CSC", HierarchicalCSCFeatures(Input=noisy, **small))):
        dice, classes = mean_dice(noisy, features, seeds)
        print("noise %.1f %-8s mean Dice %.3f, %d classes predicted" % (noise, name, dice, classes))
        T.check(classes == 3, "noise %.1f, %s: only %d of 3 classes predicted" % (noise, name, classes))
        T.check(math.isfinite(dice) and dice > 0.05, "noise %.1f, %s: mean Dice %.3f" % (noise, name, dice))

# Dice across random seeds (scene noise, stroke sampling, forest): the spread stays small
runs = []
for seed in range(5):
    volume = SyntheticScene(Scene="BallsAndRods", Dimensions=[32, 32, 32], NoiseLevel=0.3, RandomSeed=seed)
    seeds = SeedsFromLabels(Input=volume, ErosionRadius=1, MaxSeedsPerClassAndSlice=0, RandomSeed=seed)
    features = HierarchicalCSCFeatures(Input=volume, RandomSeed=seed, **small)
    runs.append(mean_dice(volume, features, seeds, seed=seed)[0])
spread = statistics.pstdev(runs)
print("BallsAndRods 32^3 over 5 seeds: mean Dice %.3f, std %.3f, range %.3f-%.3f"
      % (statistics.mean(runs), spread, min(runs), max(runs)))
T.check(spread < 0.08, "Dice spread across seeds %.3f is larger than the bound 0.08" % spread)
print("stability OK")
