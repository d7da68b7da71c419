"""Steps of the GUI test Testing/GUI/InterruptedVolumeUpdate.xml (run in the GUI's Python shell by
the event playback): a stroke begun while the live update's 3D update runs stops that update
instead of waiting for it, and the 3D update runs again once painting pauses, with every stroke.
The 3D update is made slow on purpose (a 64^3 volume, 1000 trees: about 1 s of whole-volume
prediction on the idle machine) and the stroke is a real X mouse drag (the test helper plugin
SparseVRTestAbortClicker has xdotool make it once the forest's progress shows), which reaches
the GUI while the forest runs; recorded events would wait for it. The harness records the Forest
Classifier's executions (TestDeferredVolumeUpdateGUI.watch: voxels returned, strokes, Label)."""

import os
import sys

from TestPaintingGUI import _report, open_volume
from TestDeferredVolumeUpdateGUI import _MARKS, _RUNS, _editor, mark, watch  # noqa: F401 (the events call them)

SIZE = 64
# the slow 3D update: the forest's largest NumberOfTrees (its XML domain)
TREES = 1000
# where the X stroke goes, in fractions of the painting view (a background row below the letters)
STROKE = "0.1758,0.7200,0.8244,0.7200"


def _kind(n):
    return "slice" if n == SIZE ** 2 else "volume" if n == SIZE ** 3 else "empty" if n == 0 else n


def _describe(runs):
    return [(_kind(n), strokes) for n, strokes, _ in runs]


def _forest():
    from paraview import simple
    return simple.FindSource("ForestClassifier1")


@_report
def setup():
    """The volume the user has opened, and the test helper that strokes through the X server."""
    from paraview import simple

    open_volume(SIZE)
    simple.LoadPlugin(os.environ["SPARSEVR_TEST_ABORT_CLICKER"], remote=False, ns=simple.__dict__)


@_report
def slow_forest():
    """More trees: the whole-volume prediction takes long enough for a stroke to begin during it."""
    _forest().NumberOfTrees = TREES


@_report
def arm(since):
    """After the stroke's overlay (the last run a slice prediction with that stroke): the next
    progress of the forest is the 3D update's, during which the test helper strokes."""
    import sparsevr_testing as T

    runs = _RUNS[_MARKS[since]:]
    T.check(runs and _kind(runs[-1][0]) == "slice" and runs[-1][1] == len(_editor().Strokes),
            "the stroke's overlay must come first: %s" % _describe(runs))
    os.environ["SPARSEVR_TEST_STROKE_ON_PROGRESS"] = "ForestClassifier:0:SeedEditor1:" + STROKE
    _MARKS["armed"] = len(_RUNS)
    _MARKS["armed strokes"] = len(_editor().Strokes)


@_report
def check_interrupted():
    """Since arm(): the 3D update began with the strokes of then and was stopped (an empty output,
    never a whole volume of those strokes); the X stroke was painted (one stroke more); then one
    whole-volume prediction with every stroke, equal to a fresh classification of all strokes;
    and rendering the views again runs the forest no more (the 3D view is current)."""
    import numpy as np
    from paraview import simple
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import sparsevr_testing as T

    runs = _RUNS[_MARKS["armed"]:]
    sys.__stdout__.write("forest runs since the stroke's overlay: %s\n" % _describe(runs))
    sys.__stdout__.flush()
    before = _MARKS["armed strokes"]
    final = len(_editor().Strokes)
    T.check(final > before, "the stroke begun during the 3D update must be painted: %d stroke values, %d before"
            % (final, before))
    T.check(runs and _kind(runs[0][0]) == "empty" and runs[0][1] == before,
            "the 3D update must stop for the stroke, its output empty: %s" % _describe(runs))
    volumes = [r for r in runs if _kind(r[0]) == "volume"]
    T.check(len(volumes) == 1 and volumes[0][1] == final and _kind(runs[-1][0]) == "volume",
            "after the stroke, one 3D update with every stroke, and no whole volume of the older strokes: %s"
            % _describe(runs))
    forest = _forest()
    fresh = simple.ForestClassifier(Input=forest.Input, Seeds=forest.Seeds)
    for name in ("FeatureArrays", "SeedArray", "NumberOfTrees", "MaxDepth", "MinSamplesLeaf", "FeaturesPerSplit",
                 "BalanceClasses", "RandomSeed", "StreamVoxels"):
        setattr(fresh, name, getattr(forest, name))
    fresh.UpdatePipeline()
    label = vtk_to_numpy(fresh.GetClientSideObject().GetOutputDataObject(0).GetPointData().GetArray("Label"))
    T.check(np.array_equal(volumes[0][2], label),
            "the 3D view's classification must equal a fresh one of all the strokes (%d voxels differ)"
            % int(np.count_nonzero(volumes[0][2] != label)))
    simple.Delete(fresh)
    count = len(_RUNS)
    for view in simple.GetViews():
        simple.Render(view)
    T.check(len(_RUNS) == count, "rendering the views again ran the forest: the 3D view was not current (%s)"
            % _describe(_RUNS[count:]))
    sys.__stdout__.write("the 3D update stopped for the stroke and ran again with every stroke\n"
                         "SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()
