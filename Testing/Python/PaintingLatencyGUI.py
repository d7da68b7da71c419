"""Steps of the latency benchmark Testing/GUI/PaintingLatencyCTTooth.xml (the real GUI driven by
recorded events: Classify on ct-tooth, then strokes of three classes on the middle z slice). The
painting panel logs each live update's figures ("SparseVR live update: Overlay ... s after the
stroke ..., 3D view ... s after it"), measured by the panel from the stroke's end (the mouse
release) to the view's render returning; run_gui_test.py prints them. Run by hand:

    python3 Testing/Python/run_gui_test.py paraview Testing/GUI/PaintingLatencyCTTooth.xml --timeout 1500

with SPARSEVR_SHARED_DATA naming the team's volumes and the plugin loaded (PYTHONPATH and
SPARSEVR_PLUGIN as for the GUI tests)."""

import os
import sys

from TestPaintingGUI import _report, describe, where  # noqa: F401 (the events call them)
from TestPredictionOverlayGUI import screenshot  # noqa: F401

VOLUME = "ct-tooth.vti"


@_report
def open_volume():
    """ct-tooth opened and applied, as a user starts."""
    from paraview import simple
    import sparsevr_testing as T

    T.load_plugin(simple.__dict__)
    path = T.shared_data(VOLUME)
    if path is None:
        sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED (skipped: no %s)\n" % VOLUME)
        sys.__stdout__.flush()
        os._exit(0)
    reader = simple.XMLImageDataReader(registrationName=VOLUME, FileName=[path])
    simple.Show(reader)
    simple.Render()
    sys.__stdout__.write("volume opened\n")
    sys.__stdout__.flush()


@_report
def check():
    """Seeds of three classes on the middle slice; the overlay equals the forest's prediction there."""
    import numpy as np
    from paraview import simple
    import sparsevr_testing as T

    editor = simple.FindSource("SeedEditor1")
    seeds = T.point_array(editor, "Seeds").reshape(161, 94, 103)
    counts = [int((seeds == c).sum()) for c in (1, 2, 3)]
    sys.__stdout__.write("seeds per class: %s on slices %s\n" % (counts, sorted(set(np.nonzero(seeds)[0].tolist()))))
    T.check(min(counts) > 0, "a stroke of each class: %s" % counts)
    subset = simple.FindSource("Prediction on the slice")
    shown = T.point_array(subset, "Label")
    whole = T.point_array(simple.FindSource("ForestClassifier1"), "Label").reshape(161, 94, 103)
    T.check(np.array_equal(shown, whole[80].ravel()), "the overlay must equal the forest's prediction on slice 80")
    sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()
