"""Steps of the GUI test Testing/GUI/OrthoCloseUndo.xml (run in the GUI's Python shell by the
event playback): strokes of two classes, then an Orthographic Slice View opened beside the
views (its panes show the prediction, each from a subset of its own), a third stroke painted with
it open and its slice position moved; the view closed with its frame's close button; then the
panel's Undo and Ctrl+Z over the painted view undo the last two strokes, Ctrl+Shift+Z redoes
one, bit for bit each time, and painting goes on in the remaining view: the panes' subsets left
with the view and none comes back, the painted slice's overlay follows every edit. Any error
printed fails the test (its driver matches ERR| lines)."""

import sys

from TestPaintingGUI import SLICE, VOLUME_SIZE, _report, open_volume  # noqa: F401 (the events call open_volume)
from TestPredictionOverlayGUI import (  # noqa: F401 (the events call check_ortho and remember_seeds)
    _SEEDS, PANES, check, check_ortho, open_ortho_beside, remember_seeds, same_seeds)


def _ortho():
    from paraview import simple

    views = [v for v in simple.GetViews() if v.GetXMLName() == "OrthographicSliceView"]
    return views[0] if views else None


@_report
def show_ortho():
    """The user opens an Orthographic Slice View in a frame split off the classification view's,
    showing the volume. Prints the frame's number (the events press that frame's close button)."""
    _, frame = open_ortho_beside("SyntheticScene1")
    sys.__stdout__.write("orthographic slice view opened in frame %d\n" % frame)
    sys.__stdout__.flush()


@_report
def move_ortho(index):
    """The user moves the Orthographic Slice View's slice position to voxel (index, index, index)
    as one step of ParaView's undo stack (as a click in a pane would)."""
    from paraview import servermanager, simple

    builder = servermanager.vtkSMProxyManager.GetProxyManager().GetUndoStackBuilder()
    builder.Begin("Slice position")
    _ortho().SlicePosition = [float(index)] * 3  # the scene's voxels are 1 apart from the origin
    builder.End()
    builder.PushToStack()
    simple.Render(_ortho())


@_report
def check_closed():
    """The frame's close button closed the Orthographic Slice View: the view is gone, and so are
    its panes' subsets (the pipeline browser and the proxy manager); the painted slice's subset
    stays."""
    import sparsevr_testing as T

    T.check(_ortho() is None, "the frame's close button must close the Orthographic Slice View")
    _check_no_panes()
    sys.__stdout__.write("orthographic view closed by its frame's button: its panes' subsets deleted\n")
    sys.__stdout__.flush()


def _check_no_panes():
    from paraview import servermanager, simple
    import sparsevr_testing as T

    left = [name for name in PANES if simple.FindSource(name)]
    T.check(not left, "the closed view's panes' subsets must be gone: %s remain" % left)
    pxm = servermanager.ProxyManager()
    grids = sorted(name for name, proxy in pxm.GetProxiesInGroup("sources").items() if proxy.GetXMLName() == "ExtractGrid")
    T.check([name for name, _ in grids] == ["Prediction on the slice"],
            "only the painted slice's subset may stay in the proxy manager: %s" % grids)


@_report
def check_undone(name, classified):
    """The seeds are those kept as `name`, bit for bit; no pane subset came back; the painted
    slice's overlay shows the current classification (`classified`) or is hidden."""
    same_seeds(name)
    _check_no_panes()
    check(SLICE, classified, 0.4)
    sys.__stdout__.write("seeds as %s (bit for bit), no pane subset, overlay %s\n"
                         % (name, "current" if classified else "hidden"))
    sys.__stdout__.flush()


@_report
def check_painted_on(name):
    """A stroke in the remaining painted view after the undos: the seeds changed from those kept
    as `name` on the painted slice only, by the selected class; the overlay is current."""
    import numpy as np
    from paraview import simple
    import sparsevr_testing as T

    _, before = _SEEDS[name]
    editor = simple.FindSource("SeedEditor1")
    N = VOLUME_SIZE
    seeds = T.point_array(editor, "Seeds").reshape(N, N, N)
    changed = np.argwhere(seeds != before.reshape(N, N, N))
    T.check(len(changed) > 0, "the stroke after the undos must paint seeds")
    T.check(set(changed[:, 0].tolist()) == {SLICE}, "the stroke must paint the painted slice %d only: slices %s"
            % (SLICE, sorted(set(changed[:, 0].tolist()))))
    values = set(seeds[tuple(changed.T)].tolist())
    T.check(values == {1}, "the stroke must paint the selected class (background, seed value 1): %s" % values)
    _check_no_panes()
    check(SLICE, True, 0.4)
    sys.__stdout__.write("painted on after the undos: %d seeds of background on slice %d\n" % (len(changed), SLICE))
    sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()
