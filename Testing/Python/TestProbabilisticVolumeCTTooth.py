"""Probabilistic Volume of the CT tooth (the paper's CT-Tooth; skipped when the team's data is
absent), classified as a user would: a few strokes per class drawn here (Scribble), a Forest
Classifier on Tzeng11 intensity features, rendered with shading like the baseline image. The
strokes carry no class names, so class 1 is taken as the background and starts transparent."""

from paraview.simple import *

import sparsevr_testing as T
import probabilistic_volume_testing as P

T.load_plugin(globals())
import sparsevr_volume

path = T.shared_data("ct-tooth.vti")
if path:
    tooth = XMLImageDataReader(FileName=[path])

    def stroke(a, b):
        return Line(Point1=a, Point2=b, Resolution=64)

    # 103 x 94 x 161 voxels, crown up (+z). Strokes on rows whose intensities were looked at:
    # air and the pulp canal (class 1), dentin in the root (2), enamel on the crown (3).
    seeds = tooth
    for label, strokes in [
            (1, [stroke([1, 10, 80], [1, 85, 80]), stroke([40, 52, 100], [60, 52, 100]),
                 stroke([90, 5, 140], [100, 90, 140]), stroke([5, 5, 10], [95, 90, 10])]),
            (2, [stroke([25, 55, 60], [80, 55, 60]), stroke([12, 52, 100], [32, 52, 100])]),
            (3, [stroke([22, 53, 140], [78, 53, 140]), stroke([12, 40, 130], [20, 40, 130])])]:
        seeds = Scribble(Input=seeds, Strokes=strokes, Label=label, BrushRadius=1.5)
    features = IntensityFeatures(Input=tooth, Method="Tzeng11")
    forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=20, RandomSeed=1)

    view = P.standard_view((300, 400))
    display = sparsevr_volume.show(forest, view, Shading=1)
    classes = sparsevr_volume.class_arrays(display)
    T.check(len(classes) == 3, "classes %s" % classes)
    T.check(list(GetOpacityTransferFunction(classes[0]).Points)[5] == 0.0,
            "unnamed class 1 is not transparent by default")
    sparsevr_volume.set_class_transfer_function(display, 2, opacity=0.3)
    view.CameraFocalPoint = [51.0, 46.5, 80.0]
    view.CameraPosition = [51.0 + 260.0, 46.5 - 330.0, 80.0 + 120.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30
    T.compare_view(view, "ProbabilisticVolumeCTTooth", threshold=0.05)
    print("CT tooth: strokes, forest and Probabilistic Volume match the baseline")
