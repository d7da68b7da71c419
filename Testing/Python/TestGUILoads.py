"""Run by the ParaView GUI (paraview --script=... --exit): the plugin loads into the GUI's
session and its source shows in a render view. Any failure exits the GUI with status 1, since
the GUI itself would only display the traceback."""

import os
import sys
import traceback

try:
    from paraview.simple import *

    import sparsevr_testing as T

    T.load_plugin(globals())
    scene = SyntheticScene(Scene="Tubes", Dimensions=[16, 16, 16])
    display = Show(scene)
    Render()
    available = display.GetProperty("Representation").Available
    T.check("Volume" in available, "image representations offered: %s" % available)
    expected = os.environ.get("SPARSEVR_EXPECT_REPRESENTATIONS", "")
    for name in filter(None, expected.split(";")):
        T.check(name in available, "representation %r missing from %s" % (name, available))
    T.check(scene.GetDataInformation().GetNumberOfPoints() == 16 ** 3, "scene did not run in the GUI")
    print("GUI loads the plugin; representations: %s" % ", ".join(available))
    sys.stdout.flush()
except Exception:
    traceback.print_exc()
    sys.stderr.flush()
    os._exit(1)
