"""Steps of the latency benchmark Testing/GUI/PaintingLatencyCTTooth.xml (the real GUI driven by
recorded events: Classify on ct-tooth, then strokes of three classes on the middle z slice). The
painting panel logs each live update's figures ("SparseVR live update: Overlay ... s after the
stroke ..., 3D view ... s after it"), measured by the panel from the stroke's end (the mouse
release) to the view's render returning; run_gui_test.py prints them. Run by hand:

    python3 Testing/Python/run_gui_test.py paraview Testing/GUI/PaintingLatencyCTTooth.xml --timeout 1500

(PaintingLatencyOrthoCTTooth.xml: the same session with an Orthographic Slice View open, whose
panes' time the log gives as "the Orthographic Slice View's panes ... s")

with SPARSEVR_SHARED_DATA naming the team's volumes and the plugin loaded (PYTHONPATH and
SPARSEVR_PLUGIN as for the GUI tests). Its output, piped into

    python3 Testing/Python/PaintingLatencyGUI.py

gives the burst's figures: each stroke's overlay, the time from the burst's first stroke end to its
last overlay and to the 3D view current, and how many 3D updates the burst made."""

import os
import sys

from TestPaintingGUI import _report, describe, where  # noqa: F401 (the events call them)
from TestPredictionOverlayGUI import open_ortho_beside, screenshot  # noqa: F401

# SPARSEVR_LATENCY_VOLUME names another .vti to time the same session on (e.g. a 256^3 scene
# written by Testing/Benchmarks/WriteSceneVolume.py); its strokes land where the events put them
LATENCY_VOLUME = os.environ.get("SPARSEVR_LATENCY_VOLUME", "")
VOLUME = os.path.basename(LATENCY_VOLUME) if LATENCY_VOLUME else "ct-tooth.vti"


@_report
def open_volume():
    """ct-tooth opened and applied, as a user starts."""
    from paraview import simple
    import sparsevr_testing as T

    T.load_plugin(simple.__dict__)
    path = LATENCY_VOLUME if LATENCY_VOLUME else T.shared_data(VOLUME)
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
    # the volume's grid (ct-tooth: 103 x 94 x 161), z slowest; Classify shows the middle z slice
    e = editor.GetDataInformation().GetExtent()
    shape = (e[5] - e[4] + 1, e[3] - e[2] + 1, e[1] - e[0] + 1)
    middle = (shape[0] - 1) // 2
    seeds = T.point_array(editor, "Seeds").reshape(shape)
    counts = [int((seeds == c).sum()) for c in (1, 2, 3)]
    sys.__stdout__.write("seeds per class: %s on slices %s\n" % (counts, sorted(set(np.nonzero(seeds)[0].tolist()))))
    T.check(min(counts) > 0, "a stroke of each class: %s" % counts)
    subset = simple.FindSource("Prediction on the slice")
    shown = T.point_array(subset, "Label")
    whole = T.point_array(simple.FindSource("ForestClassifier1"), "Label").reshape(shape)
    T.check(np.array_equal(shown, whole[middle].ravel()),
            "the overlay must equal the forest's prediction on slice %d" % middle)
    sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()


@_report
def show_ortho():
    """The user opens an Orthographic Slice View beside the classification view (the painted view
    keeps its place and size) and shows the volume in it."""
    ortho, _ = open_ortho_beside(VOLUME)
    sys.__stdout__.write("orthographic slice view opened: %s\n" % list(ortho.ViewSize))
    sys.__stdout__.flush()


def _log(text):
    # through the panel's log, so that its figures and these marks share one clock
    from vtkmodules.vtkCommonCore import vtkLogger

    vtkLogger.Log(vtkLogger.VERBOSITY_INFO, __file__, 0, "SparseVR latency benchmark: %s" % text)


@_report
def burst_begins():
    """Marks the log before the burst of quick strokes."""
    _log("burst begins")


@_report
def burst_ended():
    """Marks the log once the burst's events are played (the 3D view may still be pending)."""
    _log("burst played")


def _summarize(lines):
    """The burst's figures from the log lines (their uptime stamps share one clock)."""
    import re

    stamp = re.compile(r"\(\s*([0-9.]+)s\)")
    overlay = re.compile(r"Overlay(?: current,)? ([0-9.]+) s after the stroke")
    volume = re.compile(r"3D view ([0-9.]+) s after (?:it|the last stroke)")
    events, begun = [], False
    for line in lines:
        t = stamp.search(line)
        if not t:
            continue
        t = float(t.group(1))
        if "SparseVR latency benchmark: burst begins" in line:
            begun = True
            continue
        if not begun or "SparseVR live update:" not in line:
            continue
        v, o = volume.search(line), overlay.search(line)
        if v:
            events.append(("3D", t, float(v.group(1))))
        elif o:
            events.append(("overlay", t, float(o.group(1))))
    overlays = [e for e in events if e[0] == "overlay"]
    if not overlays:
        print("no burst in the log")
        return
    first_release = overlays[0][1] - overlays[0][2]
    last = overlays[-1][1]
    after = [e for e in events if e[0] == "3D" and e[1] >= last]
    print("overlays after each stroke: %s s" % ", ".join("%.2f" % e[2] for e in overlays))
    print("first stroke end -> last overlay: %.2f s" % (last - first_release))
    if after:
        print("first stroke end -> 3D view current: %.2f s (last stroke end -> 3D view: %.2f s)"
              % (after[0][1] - first_release, after[0][2]))
    print("3D updates during the burst: %d" % len([e for e in events if e[0] == "3D"]))


if __name__ == "__main__":
    _summarize(sys.stdin)
