"""Run by the ParaView GUI (paraview --script=... --exit): in the GUI's session Probabilistic Volume
is offered, picking it connects one lookup table per class (no GUI component needed: the
server-manager proxy does it), colours by a class so the Color Map Editor shows a class's
transfer function, the Python helper imports in the GUI's Python, and an edit recomposes. Any
failure exits the GUI with status 1."""

import os
import sys
import traceback

try:
    from paraview.simple import *

    import sparsevr_testing as T
    import probabilistic_volume_testing as P

    T.load_plugin(globals())
    import sparsevr_volume

    scene = SyntheticScene(Scene="Alphabet", Dimensions=[32, 32, 32], NoiseLevel=0.1)
    classified = P.blurred_probabilities(scene)
    display = Show(classified)
    view = GetActiveView()
    T.check("Probabilistic Volume" in display.GetProperty("Representation").Available,
            "the GUI does not offer Probabilistic Volume")
    # what the representation menu does
    display.SetRepresentationType("Probabilistic Volume")
    Render()
    T.check(len(display.ClassLookupTableArrays) == 5, "classes connected in the GUI: %s"
            % list(display.ClassLookupTableArrays))
    T.check(display.ColorArrayName[1] == "Probability_a",
            "the Color Map Editor would show %s" % list(display.ColorArrayName))
    view.ViewSize = [200, 200]
    P.look_at_scene(view, 32)
    before = P.grab(view, P.temp_path("TestProbabilisticVolumeGUI-1.png"))
    sparsevr_volume.set_class_transfer_function(display, "a", color=(1.0, 1.0, 1.0))
    after = P.grab(view, P.temp_path("TestProbabilisticVolumeGUI-2.png"))
    T.check(P.difference(before, after) > 0.5, "editing class a in the GUI changed nothing")
    print("GUI: Probabilistic Volume connects %d classes and recomposes on edits"
          % len(display.ClassLookupTableArrays))
    sys.stdout.flush()
except Exception:
    traceback.print_exc()
    sys.stderr.flush()
    os._exit(1)
