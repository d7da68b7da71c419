"""Probabilistic Volume of what the Forest Classifier produces: a synthetic scene classified from
simulated strokes on Tzeng11 intensity features (small: 48^3, 20 trees). The forest's
probabilities pass the representation's checks (no message), its classes appear in label order
with their names, the rendering matches its baseline, and the uncertainty display shows where the
forest hesitates."""

from paraview.simple import *
from paraview import servermanager

import sparsevr_testing as T
import probabilistic_volume_testing as P

T.load_plugin(globals())
import sparsevr_volume

N = 48
scene = SyntheticScene(Scene="Alphabet", Dimensions=[N, N, N], NoiseLevel=0.2)
features = IntensityFeatures(Input=scene, Method="Tzeng11")
seeds = SeedsFromLabels(Input=scene, NumberOfSlices=4, ErosionRadius=1)
forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=20, RandomSeed=1)
accuracy = ClassificationAccuracy(Input=forest)
accuracy.UpdatePipeline()
mean_dice = servermanager.Fetch(accuracy).GetFieldData().GetArray("MeanDice").GetValue(0)
print("forest mean Dice %.3f" % mean_dice)

view = P.standard_view()
with T.ErrorCatcher() as messages:
    display = sparsevr_volume.show(forest, view)
    P.look_at_scene(view, N)
    plain = P.grab(view, P.temp_path("TestProbabilisticVolumeForest-1.png"))
    T.check(messages.text() == "", "the forest's probabilities drew messages:\n%s" % messages.text())
T.check(sparsevr_volume.class_arrays(display) ==
        ["Probability_" + n for n in ["background", "a", "c", "g", "h"]],
        "classes %s" % sparsevr_volume.class_arrays(display))
T.check(list(GetOpacityTransferFunction("Probability_background").Points)[5] == 0.0,
        "the background is not transparent")
T.compare_view(view, "ProbabilisticVolumeForest", threshold=0.05)

# where the forest hesitates, Desaturate greys and Fade thins the classes out
for mode in ["Desaturate", "Fade"]:
    display.UncertaintyDisplay = mode
    changed = P.grab(view, P.temp_path("TestProbabilisticVolumeForest-%s.png" % mode))
    d = P.difference(plain, changed)
    print("%s: mean difference %.2f" % (mode, d))
    T.check(d > 0.5, "UncertaintyDisplay %s changed nothing on the forest's output (%.2f)" % (mode, d))
print("Probabilistic Volume renders the Forest Classifier's output")
