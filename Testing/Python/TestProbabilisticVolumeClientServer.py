"""Probabilistic Volume in client-server mode: the data stays on a pvserver (started here on a free
port), the client creates one lookup table per class from what the server reports, the server
composes and renders, and the image equals the built-in session's baseline; editing a class on the
client recomposes on the server."""

from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T
import probabilistic_volume_testing as P

with T.pvserver_session("TestProbabilisticVolumeClientServer", globals()):
    import sparsevr_volume

    # the same scene, view and camera as TestProbabilisticVolume
    scene = SyntheticScene(Scene="Alphabet", Dimensions=[40, 40, 40], NoiseLevel=0.1)
    classified = P.blurred_probabilities(scene)
    view = P.standard_view()
    display = sparsevr_volume.show(classified, view)
    P.look_at_scene(view, 40)
    T.check(sparsevr_volume.class_arrays(display) ==
            ["Probability_" + n for n in ["background", "a", "c", "g", "h"]],
            "classes reported by the server: %s" % sparsevr_volume.class_arrays(display))
    T.check(list(GetOpacityTransferFunction("Probability_background").Points)[5] == 0.0,
            "the background is not transparent")
    T.compare_view(view, "ProbabilisticVolume", threshold=0.05)

    before = P.grab(view, P.temp_path("TestProbabilisticVolumeClientServer-1.png"))
    sparsevr_volume.set_class_transfer_function(display, "g", color=(1.0, 1.0, 1.0), opacity=0.3)
    after = P.grab(view, P.temp_path("TestProbabilisticVolumeClientServer-2.png"))
    d = P.difference(before, after)
    T.check(d > 0.5, "editing class g on the client did not change the server's image (%.3f)" % d)
    print("client-server: classes from the server, baseline matched, edit recomposed (%.2f)" % d)
T.exit_without_cleanup()
