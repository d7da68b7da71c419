"""Probabilistic Volume of the CT tooth (the paper's CT-Tooth; skipped when the team's data is
absent): three classes from intensity ranges (background, dentin, enamel) rendered like the
baseline image, the background transparent by default."""

from paraview.simple import *

import sparsevr_testing as T
import probabilistic_volume_testing as P

T.load_plugin(globals())
import sparsevr_volume

path = T.shared_data("ct-tooth.vti")
if path:
    tooth = XMLImageDataReader(FileName=[path])
    # the histogram has its modes near 80 (air and soft tissue), 160 (dentin) and 232 (enamel)
    classes = P.intensity_classes(tooth, [120, 200], ["background", "dentin", "enamel"])
    view = P.standard_view((300, 400))
    display = sparsevr_volume.show(classes, view)
    T.check(sparsevr_volume.class_arrays(display) ==
            ["Probability_background", "Probability_dentin", "Probability_enamel"],
            "classes %s" % sparsevr_volume.class_arrays(display))
    sparsevr_volume.set_class_transfer_function(display, "dentin", opacity=0.3)
    display.Shade = 1
    view.CameraFocalPoint = [51.0, 46.5, 80.0]
    view.CameraPosition = [51.0 + 260.0, 46.5 - 330.0, 80.0 + 120.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30
    T.compare_view(view, "ProbabilisticVolumeCTTooth", threshold=0.05)
    print("CT tooth: Probabilistic Volume matches its baseline")
