"""CSC features + Forest Classifier on every Synthetic Scene at moderate noise (0.25), with seeds
from Seeds From Labels (3 slices, its defaults): the mean Dice (Classification Accuracy, classes
2..L) reaches a floor per scene, measured and pinned with a margin; on BallsAndRods (balls and
rods of equal intensity: only shape tells them apart) CSC features beat the Tzeng11 intensity
features by a clear margin. Small volumes (48^3) and modest CSC settings (2 levels of 12 atoms
of 7 and 15 voxels, Lambda 0.1, 20 iterations; all set here, so the CSC filter's defaults may
change without moving these figures) keep the test short; the forest uses 30 trees and otherwise
its defaults."""

from paraview.simple import *
from paraview import servermanager

import sparsevr_testing as T

T.load_plugin(globals())

# measured with these settings (identical with 1 and 2 threads), floors 0.05 below; changes of the
# CSC solver moved these by up to 0.015 while this test was written, and the forest's thresholds
# at the midpoint of bin values (instead of the middle code) by up to 0.087 (Alphabet, upwards)
measured = {"NoisySpiral": 0.860, "Alphabet": 0.811, "OverlappingAlphabet": 0.586, "Tubes": 0.542,
            "BallsAndRods": 0.645}


def mean_dice(features, seeds):
    forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=30)
    table = servermanager.Fetch(ClassificationAccuracy(Input=forest))
    return table.GetFieldData().GetArray("MeanDice").GetValue(0)


results = {}
for name in ["NoisySpiral", "Alphabet", "OverlappingAlphabet", "Tubes", "BallsAndRods"]:
    scene = SyntheticScene(Scene=name, Dimensions=[48, 48, 48], NoiseLevel=0.25)
    seeds = SeedsFromLabels(Input=scene)
    csc = HierarchicalCSCFeatures(Input=scene, Levels=2, AtomsPerLevel=12, FilterSizes=[7, 15], Lambda=0.1,
                                  LearningIterations=20, CodingIterations=20, Tolerance=0.01, Normalize=1,
                                  Boundary="Circular", AppendPosition=1, RandomSeed=0, Responses="Raw",
                                  InitialAtoms="Random")
    results[name] = mean_dice(csc, seeds)
    tzeng = mean_dice(IntensityFeatures(Input=scene, Method="Tzeng11"), seeds)
    print("%-20s CSC + forest mean Dice %.3f (floor %.3f)   Tzeng11 + forest %.3f" %
          (name, results[name], measured[name] - 0.05, tzeng))
    T.check(results[name] > measured[name] - 0.05, "%s: mean Dice %.3f" % (name, results[name]))
    if name == "BallsAndRods":
        # measured: CSC 0.645, Tzeng11 0.487
        T.check(results[name] > tzeng + 0.1, "CSC %.3f does not beat Tzeng11 %.3f by 0.1" % (results[name], tzeng))
    Delete(csc)
print("mean Dice over the scenes: %.3f" % (sum(results.values()) / len(results)))
