"""Steps of the GUI test Testing/GUI/PaintOnSlices.xml (run in the GUI's Python shell by the event
playback): strokes painted with the mouse land on the slice shown, whatever the slice's position
and normal, on an anisotropic grid (spacing 1.62 x 1.48 x 2.54), in a render view's Slice
representation and in the 2D panes of the Orthographic Slice View. Each step sets the view up
(harness) before a recorded drag, then checks the seeds that drag added."""

import os
import sys

import numpy as np

from TestPaintingGUI import _report

SPACING = [1.62, 1.48, 2.54]
SIZE = [24, 26, 20]
_state = {"before": None}


def _simple():
    from paraview import simple
    return simple


def _seeds():
    """The seeds, read from the Seed Editor's VTK object (the session is built in): fetching
    them through proxies would make Python-shell undo steps, and the panel's Undo undoes only
    its own edits."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    editor = _simple().FindSource("SeedEditor1")
    editor.UpdatePipeline()
    data = editor.GetClientSideObject().GetOutputDataObject(0)
    return vtk_to_numpy(data.GetPointData().GetArray("Seeds")).reshape(SIZE[::-1]).copy()


def _remember():
    _state["before"] = _seeds().copy()


def _camera_along(view, axis):
    """A 2D camera looking at the volume down `axis` (from its positive side)."""
    simple = _simple()
    bounds = [0.0, (SIZE[0] - 1) * SPACING[0], 0.0, (SIZE[1] - 1) * SPACING[1], 0.0, (SIZE[2] - 1) * SPACING[2]]
    center = [0.5 * (bounds[2 * a] + bounds[2 * a + 1]) for a in range(3)]
    position = list(center)
    position[axis] += 200.0
    view.InteractionMode = "2D"
    view.CameraFocalPoint = center
    view.CameraPosition = position
    view.CameraViewUp = [0.0, 0.0, 1.0] if axis == 1 else [0.0, 1.0, 0.0]
    view.ResetCamera()
    simple.Render(view)


@_report
def setup():
    """An anisotropic volume shown as a Slice (normal z, slice 7) with a Seed Editor's seeds over
    it, the Seed Editor active (the painting panel edits it)."""
    simple = _simple()
    import sparsevr_testing as T

    T.load_plugin(simple.__dict__)
    volume = simple.SyntheticScene(Scene="BallsAndRods", Dimensions=SIZE, Spacing=SPACING, NoiseLevel=0.2)
    editor = simple.SeedEditor(Input=volume)
    editor.ClassNames = ["background", "balls", "rods"]
    view = simple.GetActiveViewOrCreate("RenderView")
    for source in (volume, editor):
        display = simple.Show(source, view)
        display.SetRepresentationType("Slice")
        display.SliceMode = "XY Plane"
        display.Slice = 7
    simple.ColorBy(simple.GetDisplayProperties(editor, view), ("POINTS", "Seeds"))
    _camera_along(view, 2)
    simple.SetActiveSource(editor)
    _remember()
    sys.__stdout__.write("slices set up\n")
    sys.__stdout__.flush()


@_report
def show_slice(mode, index):
    """Moves both Slice representations to slice `index` of SliceMode `mode` and looks along it."""
    simple = _simple()
    view = simple.GetActiveView()
    for name in ("SyntheticScene1", "SeedEditor1"):
        display = simple.GetDisplayProperties(simple.FindSource(name), view)
        display.SliceMode = mode
        display.Slice = index
    _camera_along(view, {"XY Plane": 2, "YZ Plane": 0, "XZ Plane": 1}[mode])
    _remember()


@_report
def show_ortho(position):
    """Replaces the render view by an Orthographic Slice View at `position` (world), showing the
    volume and the seeds."""
    simple = _simple()
    old = simple.GetActiveView()
    layout = simple.GetLayout(old)
    simple.Delete(old)
    ortho = simple.CreateView("OrthographicSliceView")
    simple.AssignViewToLayout(view=ortho, layout=layout, hint=0)
    for name in ("SyntheticScene1", "SeedEditor1"):
        simple.Show(simple.FindSource(name), ortho)
    simple.ColorBy(simple.GetDisplayProperties(simple.FindSource("SeedEditor1"), ortho), ("POINTS", "Seeds"))
    ortho.SlicePosition = list(position)
    ortho.ResetCamera()
    simple.SetActiveView(ortho)
    simple.SetActiveSource(simple.FindSource("SeedEditor1"))
    simple.Render(ortho)
    _remember()


@_report
def where(points, pane=None):
    """Prints the normalised widget coordinates of world points in the active view (or, for the
    Orthographic Slice View, in its pane 0 (x normal), 1 (y normal) or 2 (z normal))."""
    simple = _simple()
    view = simple.GetActiveView()
    w, h = view.ViewSize
    if pane is None:
        ren = view.GetRenderer()
    else:
        from paraview.modules.vtkRemotingViews import vtkPVOrthographicSliceView as O
        kinds = [O.SAGITTAL_VIEW_RENDERER, O.AXIAL_VIEW_RENDERER, O.CORONAL_VIEW_RENDERER]
        ren = view.GetClientSideObject().GetRenderer(kinds[pane])
    for p in points:
        ren.SetWorldPoint(p[0], p[1], p[2], 1.0)
        ren.WorldToDisplay()
        x, y, _ = ren.GetDisplayPoint()
        sys.__stdout__.write("%s -> (%.4f, %.4f)\n" % (list(p), x / w, 1.0 - y / h))
    sys.__stdout__.flush()


@_report
def check_stroke(axis, index, label):
    """The last drag added seeds of `label`, all on slice `index` normal to `axis`; the stroke
    recorded that axis; nothing else changed."""
    import sparsevr_testing as T

    seeds = _seeds()
    before = _state["before"]
    changed = np.argwhere(seeds != before)  # rows (z, y, x)
    T.check(len(changed) > 3, "the drag painted %d voxels" % len(changed))
    on = set(changed[:, 2 - axis].tolist())
    T.check(on == {index}, "the drag changed voxels on slices %s of axis %d, not only on slice %d"
            % (sorted(on), axis, index))
    T.check(np.all(seeds[seeds != before] == label), "the drag painted class %d only" % label)
    values = list(_simple().FindSource("SeedEditor1").Strokes)
    pos, last = 0, None
    while pos < len(values):
        n = int(values[pos + 4])
        last = values[pos:pos + 5 + 3 * n]
        pos += 5 + 3 * n + (2 if values[pos] == 2 else 0)
    T.check(int(last[3]) == axis, "the stroke's axis is %d, not %d" % (int(last[3]), axis))
    plane = index * SPACING[axis]
    coordinates = last[5 + axis::3]
    T.check(np.allclose(coordinates, plane, atol=0.45 * SPACING[axis]),
            "the stroke's points lie on the displayed slice (%g): %s" % (plane, coordinates))
    sys.__stdout__.write("stroke on axis %d slice %d: %d voxels of class %d\n" % (axis, index, len(changed), label))
    sys.__stdout__.flush()
    _remember()


def _last_stroke():
    values = list(_simple().FindSource("SeedEditor1").Strokes)
    pos, last, count = 0, None, 0
    while pos < len(values):
        n = int(values[pos + 4])
        length = 5 + 3 * n + (2 if values[pos] == 2 else 0)
        last = values[pos:pos + length]
        pos += length
        count += 1
    return last, count


@_report
def check_erase(axis, index):
    """The last drag (the eraser) cleared seeds, only on slice `index` normal to `axis`."""
    import sparsevr_testing as T

    seeds, before = _seeds(), _state["before"]
    changed = np.argwhere(seeds != before)
    T.check(len(changed) > 3, "the eraser cleared %d voxels" % len(changed))
    T.check(set(changed[:, 2 - axis].tolist()) == {index}, "the eraser changed other slices")
    T.check(np.all(seeds[seeds != before] == 0), "the eraser only clears")
    stroke, _ = _last_stroke()
    T.check(int(stroke[0]) == 1 and int(stroke[1]) == 0 and int(stroke[3]) == axis,
            "an erase stroke of any class on axis %d: %s" % (axis, stroke[:5]))
    sys.__stdout__.write("erased %d voxels on axis %d slice %d\n" % (len(changed), axis, index))
    sys.__stdout__.flush()
    _state["erased"] = seeds.copy()
    _remember()


@_report
def check_undone(strokes):
    """Undo removed the last stroke: `strokes` remain and the seeds are those before it."""
    import sparsevr_testing as T

    _, count = _last_stroke()
    T.check(count == strokes, "after Undo %d strokes remain, expected %d" % (count, strokes))
    T.check(np.array_equal(_seeds(), _state["before_erase"]), "Undo must restore the seeds before the stroke")
    sys.__stdout__.write("undo: %d strokes\n" % count)
    sys.__stdout__.flush()


@_report
def check_redone(strokes):
    """Undo then Redo of an erase stroke: the stroke is back, and so is its erasure."""
    import sparsevr_testing as T

    stroke, count = _last_stroke()
    T.check(count == strokes and int(stroke[0]) == 1, "after Redo %d strokes, the last an erase: %s"
            % (count, stroke[:5]))
    T.check(np.array_equal(_seeds(), _state["erased"]), "Redo must erase again")
    sys.__stdout__.write("redo: %d strokes\n" % count)
    sys.__stdout__.flush()
    _remember()


@_report
def remember_before_erase():
    _state["before_erase"] = _seeds().copy()


@_report
def check_grow(axis, index, label):
    """The last click (the magic wand) grew a region of `label`, only on slice `index`."""
    import sparsevr_testing as T

    seeds, before = _seeds(), _state["before"]
    changed = np.argwhere(seeds != before)
    T.check(len(changed) > 3, "the wand grew %d voxels" % len(changed))
    T.check(set(changed[:, 2 - axis].tolist()) == {index}, "the wand grew across slices")
    T.check(np.all(seeds[seeds != before] == label), "the wand painted class %d" % label)
    stroke, _ = _last_stroke()
    T.check(int(stroke[0]) == 2 and int(stroke[4]) == 1 and int(stroke[3]) == axis and stroke[-2] == 1.0,
            "a region grow with one point, the slice's axis and the panel's tolerance 1: %s" % stroke)
    sys.__stdout__.write("wand grew %d voxels on axis %d slice %d\n" % (len(changed), axis, index))
    sys.__stdout__.flush()
    _remember()


@_report
def done():
    sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()
