"""Steps of the GUI test Testing/GUI/VolumePreview.xml (run in the GUI's Python shell by the event
playback): with the Forest Classifier's PreviewVoxels forced down (a 32^3 volume previews at
stride 2), the 3D update after a pause in painting renders the coarse preview first, alone in the
classification view and before the full volume is predicted, then the full resolution in its
place; the preview is the same forest's, the full output's values at the strided voxels. The
harness records every render of the render views: which of the forest's two representations were
visible, and how many voxels each port held."""

import sys

from TestPaintingGUI import VOLUME_SIZE, _report, open_volume  # noqa: F401 (the events call open_volume)

PREVIEW_VOXELS = (VOLUME_SIZE // 2) ** 3  # stride 2: 16^3
# one entry per render of a view showing the forest:
# (preview visible, full visible, voxels of the preview port, voxels of the full port)
_RENDERS = []


def _forest():
    from paraview import simple
    return simple.FindSource("ForestClassifier1")


def _forest_representations(view, forest):
    """The view's representations of the forest's port 0 and port 1 (None when absent)."""
    found = {0: None, 1: None}
    for r in view.Representations:
        prop = r.SMProxy.GetProperty("Input")
        if prop is not None and prop.GetNumberOfProxies() > 0 and prop.GetProxy(0) == forest.SMProxy:
            found[prop.GetOutputPortForConnection(0)] = r
    return found


@_report
def watch():
    """After Classify: the preview forced, and every render of a render view recorded."""
    from paraview import simple
    import sparsevr_testing as T

    forest = _forest()
    T.check(forest is not None, "Classify made no Forest Classifier")
    forest.PreviewVoxels = PREVIEW_VOXELS
    algorithm = forest.GetClientSideObject()
    for view in simple.GetViews():
        if view.GetXMLName() != "RenderView":
            continue

        def rendered(caller, event, view=view):
            reprs = _forest_representations(view, forest)
            if reprs[0] is None and reprs[1] is None:
                return
            visible = [bool(reprs[p] is not None and reprs[p].Visibility) for p in (0, 1)]
            points = [algorithm.GetOutputDataObject(p).GetNumberOfPoints() for p in (0, 1)]
            _RENDERS.append((visible[1], visible[0], points[1], points[0]))

        view.GetRenderWindow().AddObserver("EndEvent", rendered)


@_report
def check_preview_then_full():
    """Once painting paused: a render with the preview alone (stride 2, the full volume not yet
    predicted), then one with the full resolution alone; the preview equals the full output at
    the strided voxels."""
    import numpy as np
    from paraview import simple
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import sparsevr_testing as T

    sys.__stdout__.write("renders (preview shown, full shown, preview voxels, full voxels): %s\n" % _RENDERS)
    sys.__stdout__.flush()
    full_voxels = VOLUME_SIZE ** 3
    previews = [i for i, (p, f, n1, n0) in enumerate(_RENDERS) if p and not f and n1 == PREVIEW_VOXELS]
    T.check(previews, "no render showed the preview alone: %s" % _RENDERS)
    first = previews[0]
    T.check(_RENDERS[first][3] != full_voxels,
            "the preview must come before the full volume's prediction, yet the full output held %d voxels"
            % _RENDERS[first][3])
    fulls = [i for i, (p, f, n1, n0) in enumerate(_RENDERS) if f and not p and n0 == full_voxels and i > first]
    T.check(fulls, "the full resolution never replaced the preview: %s" % _RENDERS)
    T.check(not any(p for p, f, n1, n0 in _RENDERS[fulls[0]:]), "the preview came back after the full resolution: %s"
            % _RENDERS)

    forest = _forest()
    algorithm = forest.GetClientSideObject()
    preview, full = algorithm.GetOutputDataObject(1), algorithm.GetOutputDataObject(0)
    stride = preview.GetFieldData().GetArray("PreviewStride").GetValue(0)
    T.check(stride == 2, "PreviewStride %s, expected 2" % stride)
    for name in ("Label", "Uncertainty"):
        whole = vtk_to_numpy(full.GetPointData().GetArray(name)).reshape([VOLUME_SIZE] * 3)
        coarse = vtk_to_numpy(preview.GetPointData().GetArray(name))
        T.check(np.array_equal(whole[::2, ::2, ::2].ravel(), coarse),
                "the preview's %s is not the full output's at the strided voxels (%d differ)"
                % (name, int(np.sum(whole[::2, ::2, ::2].ravel() != coarse))))
    sys.__stdout__.write("preview at 1/2 resolution shown at render %d, replaced by the full resolution at render %d\n"
                         % (first, fulls[0]))
    sys.__stdout__.flush()


@_report
def passed():
    sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()
