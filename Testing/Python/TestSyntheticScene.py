"""Synthetic Scene: every scene has its documented arrays, classes and names; the output is
deterministic; Dimensions, NoiseLevel and RandomSeed do what they say."""

import numpy as np
from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())

expected_classes = {
    "NoisySpiral": ["background", "spiral"],
    "Alphabet": ["background", "a", "c", "g", "h"],
    "OverlappingAlphabet": ["background", "a", "g"],
    "Tubes": ["background", "trunk", "branches"],
    "BallsAndRods": ["background", "balls", "rods"],
}

for scene_name, names in expected_classes.items():
    scene = SyntheticScene(Scene=scene_name, Dimensions=[40, 36, 32], NoiseLevel=0.0)
    data = servermanager.Fetch(scene)
    T.check(data.GetDimensions() == (40, 36, 32), "%s: dimensions %s" % (scene_name, data.GetDimensions()))
    scalars = data.GetPointData().GetScalars()
    T.check(scalars is not None and scalars.GetName() == "Intensity",
            "%s: Intensity must be the active scalars" % scene_name)
    intensity = T.point_array(scene, "Intensity")
    labels = T.point_array(scene, "TrueLabel")
    T.check(data.GetPointData().GetArray("TrueLabel").GetDataTypeAsString() == "int",
            "%s: TrueLabel must be an int array" % scene_name)
    T.check(T.field_array(data, "LabelNames") == names, "%s: LabelNames %s" %
            (scene_name, T.field_array(data, "LabelNames")))
    present = sorted(set(labels.tolist()))
    T.check(present == list(range(1, len(names) + 1)),
            "%s: classes present %s, expected 1..%d" % (scene_name, present, len(names)))
    T.check(intensity.min() >= 0.0 and intensity.max() <= 1.0,
            "%s: noiseless intensity outside [0, 1]" % scene_name)
    # structures are bright, background dark, and boundary voxels partial
    T.check(intensity[labels == 1].mean() < 0.05, "%s: background too bright" % scene_name)
    T.check(intensity[labels > 1].mean() > 0.8, "%s: structures too dark" % scene_name)
    T.check(((intensity > 0) & (intensity < 1)).sum() > 0, "%s: no partial-volume voxels" % scene_name)
    Delete(scene)

# Noise: the requested standard deviation, and deterministic for a seed.
clean = SyntheticScene(Scene="Tubes", NoiseLevel=0.0, Dimensions=[32, 32, 32])
noisy = SyntheticScene(Scene="Tubes", NoiseLevel=0.5, Dimensions=[32, 32, 32], RandomSeed=4)
again = SyntheticScene(Scene="Tubes", NoiseLevel=0.5, Dimensions=[32, 32, 32], RandomSeed=4)
other = SyntheticScene(Scene="Tubes", NoiseLevel=0.5, Dimensions=[32, 32, 32], RandomSeed=5)
difference = T.point_array(noisy, "Intensity") - T.point_array(clean, "Intensity")
T.check(abs(difference.std() - 0.5) < 0.01, "noise std %.4f, expected 0.5" % difference.std())
T.check(np.array_equal(T.point_array(noisy, "Intensity"), T.point_array(again, "Intensity")),
        "the same seed must give the same volume")
T.check(not np.array_equal(T.point_array(noisy, "Intensity"), T.point_array(other, "Intensity")),
        "another seed must give other noise")
T.check(np.array_equal(T.point_array(noisy, "TrueLabel"), T.point_array(clean, "TrueLabel")),
        "noise must not change the ground truth")

# A one-slice grid is a 2D scene with every class.
flat = SyntheticScene(Scene="Alphabet", Dimensions=[64, 64, 1])
T.check(sorted(set(T.point_array(flat, "TrueLabel").tolist())) == [1, 2, 3, 4, 5],
        "the middle slice of Alphabet must cross all four letters")

# Spacing is applied to the output geometry.
spaced = SyntheticScene(Scene="NoisySpiral", Dimensions=[16, 16, 8], Spacing=[0.5, 0.5, 2.0])
T.check(servermanager.Fetch(spaced).GetSpacing() == (0.5, 0.5, 2.0), "spacing not applied")
print("synthetic scenes OK")
