"""Steps of the GUI test Testing/GUI/PredictionOverlay.xml (run in the ParaView GUI's Python
shell by the event playback): after Classify and strokes of two classes, the painted slice shows
the current classification (an Extract Subset of the forest, one voxel thick, on the slice shown,
coloured by the forest's Label through the classes' colours), equal to the whole volume's
prediction there; the panel's toggle hides and shows it, its opacity reaches it, and it follows
the slice when the slice moves. The background class's colour shows on a grey slice."""

import colorsys
import sys

from TestPaintingGUI import SLICE, VOLUME_SIZE, _report, open_volume  # noqa: F401 (the events call open_volume)


def _overlay():
    from paraview import simple
    import sparsevr_testing as T

    subset = simple.FindSource("Prediction on the slice")
    T.check(subset is not None, "Classify made no prediction overlay: sources %s" % list(simple.GetSources().keys()))
    paint = [v for v in simple.GetViews() if v.GetXMLName() == "RenderView" and
             any(r.Input.SMProxy == subset.SMProxy for r in v.Representations if hasattr(r, "Input"))]
    T.check(len(paint) == 1, "the overlay must be shown in one view (the painted slice's): %d" % len(paint))
    view = paint[0]
    display = simple.GetDisplayProperties(subset, view)
    return subset, view, display


@_report
def check(slice_index, visible, opacity):
    """The overlay on slice `slice_index` (normal z), shown or hidden, with this opacity; shown, it
    equals the forest's whole-volume prediction on that slice."""
    import numpy as np
    from paraview import simple
    import sparsevr_testing as T

    subset, view, display = _overlay()
    T.check(bool(display.Visibility) == visible, "overlay visibility %s, expected %s" % (display.Visibility, visible))
    T.check(abs(display.Opacity - opacity) < 1e-9, "overlay opacity %s, expected %s" % (display.Opacity, opacity))
    N = VOLUME_SIZE
    T.check(list(subset.VOI) == [0, N - 1, 0, N - 1, slice_index, slice_index],
            "the overlay must be the slice shown (z = %d): VOI %s" % (slice_index, list(subset.VOI)))
    if not visible:
        sys.__stdout__.write("overlay hidden on slice %d\n" % slice_index)
        sys.__stdout__.flush()
        return
    T.check(display.Representation == "Slice" and display.ColorArrayName[1] == "Label",
            "the overlay is a Slice coloured by Label: %s by %s" % (display.Representation, display.ColorArrayName))
    lut = display.LookupTable
    lut = getattr(lut, "SMProxy", lut)
    values = lambda name: [lut.GetProperty(name).GetElement(i) for i in range(lut.GetProperty(name).GetNumberOfElements())]
    editor = simple.FindSource("SeedEditor1")
    T.check(values("IndexedLookup") == [1] and values("IndexedColors") == list(editor.ClassColors),
            "the overlay's colours are the classes': %s against %s" % (values("IndexedColors"), list(editor.ClassColors)))
    shown = T.point_array(subset, "Label")
    forest = simple.FindSource("ForestClassifier1")
    whole = T.point_array(forest, "Label").reshape(N, N, N)
    T.check(shown.size == N * N and np.array_equal(shown, whole[slice_index].ravel()),
            "the overlay must equal the forest's prediction on slice %d" % slice_index)
    sys.__stdout__.write("overlay on slice %d: classes %s\n" % (slice_index, np.bincount(shown).tolist()))
    sys.__stdout__.flush()


@_report
def after_classify():
    """What Classify set: the background class's colour stands out on a grey slice (it was the
    grey of the Probabilistic Volume's transparent background); the forest's Feature Arrays list
    every feature array, as the forest uses them all (it was empty: every box unchecked)."""
    from paraview import simple
    import sparsevr_testing as T

    forest = simple.FindSource("ForestClassifier1")
    features = simple.FindSource("HierarchicalCSCFeatures1")
    chosen = list(forest.FeatureArrays)
    arrays = [features.PointData.GetArray(i).GetName() for i in range(len(features.PointData))]
    T.check(len(chosen) > 0 and set(chosen) <= set(arrays) and any(a.startswith("CSC_") for a in chosen),
            "the forest's Feature Arrays must list the features it uses: %s (arrays %s)" % (chosen, arrays))
    editor = simple.FindSource("SeedEditor1")
    rgb = list(editor.ClassColors)[0:3]
    _, saturation, _ = colorsys.rgb_to_hsv(*rgb)
    T.check(saturation > 0.5, "the background's colour %s is too grey (saturation %.2f) to show on a grey slice" % (rgb, saturation))


@_report
def move_slice(index):
    """The user moves the painted slice (the Properties panel's Slice of the grey slice)."""
    from paraview import simple

    subset, view, _ = _overlay()
    scene = simple.FindSource("SyntheticScene1")
    simple.GetDisplayProperties(scene, view).Slice = index
    simple.Render(view)


@_report
def passed():
    sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()


@_report
def screenshot(name):
    """The painted slice's view as an image in the test's temporary folder (for review)."""
    import os
    from paraview import simple
    import sparsevr_testing as T

    _, view, _ = _overlay()
    path = os.path.join(T.temp_dir(), name)
    simple.SaveScreenshot(path, view, ImageResolution=[400, 400])
    sys.__stdout__.write("painted slice saved to %s\n" % path)
    sys.__stdout__.flush()


_SEEDS = {}


@_report
def remember_seeds(name):
    """Keeps the Seed Editor's strokes and seeds under `name` (to compare after undo and redo)."""
    from paraview import simple
    import sparsevr_testing as T

    editor = simple.FindSource("SeedEditor1")
    _SEEDS[name] = (list(editor.Strokes), T.point_array(editor, "Seeds").copy())


@_report
def same_seeds(name, same=True):
    """The strokes and seeds equal (bit for bit) those kept under `name`, or differ."""
    import numpy as np
    from paraview import simple
    import sparsevr_testing as T

    editor = simple.FindSource("SeedEditor1")
    strokes, seeds = _SEEDS[name]
    equal = list(editor.Strokes) == strokes and np.array_equal(T.point_array(editor, "Seeds"), seeds)
    T.check(equal == same, "the seeds must %s those kept as %s" % ("equal" if same else "differ from", name))


def _ortho():
    from paraview import simple

    views = [v for v in simple.GetViews() if v.GetXMLName() == "OrthographicSliceView"]
    return views[0] if views else None


@_report
def show_ortho():
    """The user opens an Orthographic Slice View (a layout of its own) and shows the volume in it."""
    from paraview import simple

    layout = simple.CreateLayout("Orthographic")
    ortho = simple.CreateView("OrthographicSliceView")
    simple.AssignViewToLayout(view=ortho, layout=layout, hint=0)
    ortho.ViewSize = [400, 400]
    simple.Show(simple.FindSource("SyntheticScene1"), ortho)
    ortho.ResetCamera()
    simple.Render(ortho)


def open_ortho_beside(volume):
    """An Orthographic Slice View opened in a frame split off the classification view's (the
    painted view keeps its place, size and activity), showing `volume` (a source's name):
    what a user does to see the panes while painting. Returns the view and its frame's number."""
    from paraview import simple

    paint = simple.GetActiveView()
    layout = simple.GetLayout(paint)
    classification = [v for v in simple.GetViews() if v is not paint and v.GetXMLName() == "RenderView"][0]
    cell = layout.GetViewLocation(classification)
    first = layout.SplitVertical(cell, 0.5)
    layout.AssignView(first, classification)
    ortho = simple.CreateView("OrthographicSliceView")
    layout.AssignView(first + 1, ortho)
    simple.Show(simple.FindSource(volume), ortho)
    ortho.ResetCamera()
    simple.Render(ortho)
    simple.SetActiveView(paint)
    return ortho, layout.GetViewLocation(ortho)


@_report
def close_ortho():
    """The user closes the Orthographic Slice View: its panes' subsets leave the pipeline with it
    (they stayed, fed by the forest, in the pipeline browser and the proxy manager); the painted
    slice's overlay stays."""
    from paraview import servermanager, simple
    import sparsevr_testing as T

    ortho = _ortho()
    T.check(ortho is not None and all(simple.FindSource(name) for name in PANES),
            "the Orthographic Slice View and its panes' subsets must be there before it closes")
    simple.Delete(ortho)
    left = [name for name in PANES if simple.FindSource(name)]
    T.check(not left, "closing the Orthographic Slice View must delete its panes' subsets: %s remain" % left)
    pxm = servermanager.ProxyManager()
    grids = [name for name, proxy in pxm.GetProxiesInGroup("sources").items() if proxy.GetXMLName() == "ExtractGrid"]
    T.check([name for name, _ in grids] == ["Prediction on the slice"],
            "only the painted slice's subset must stay in the proxy manager: %s" % grids)
    sys.__stdout__.write("orthographic view closed: its panes' subsets deleted\n")
    sys.__stdout__.flush()


def _pane_cuts(ortho):
    """What each 2D pane of the Orthographic Slice View draws, from the client's representations
    (built-in session): per pane normal (0 x, 1 y, 2 z), the points and point arrays (name ->
    values) of each visible display's cut there."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet

    view = ortho.GetClientSideObject()
    cuts = {0: [], 1: [], 2: []}
    for i in range(view.GetNumberOfRepresentations()):
        rep = view.GetRepresentation(i)
        # the three 2D panes' representations (modes 0-2; 3, all slices, is the 3D pane's)
        if not rep.IsA("vtkGeometrySliceRepresentation") or not rep.GetVisibility() or rep.GetMode() > 2:
            continue
        data = rep.GetRenderedDataObject(0)
        blocks = []
        if data is not None and data.IsA("vtkCompositeDataSet"):
            it = data.NewIterator()
            it.InitTraversal()
            while not it.IsDoneWithTraversal():
                blocks.append(it.GetCurrentDataObject())
                it.GoToNextItem()
        elif data is not None:
            blocks.append(data)
        for block in blocks:
            if block is None or block.GetNumberOfPoints() == 0:
                continue
            pd = block.GetPointData()
            arrays = {pd.GetArrayName(a): vtk_to_numpy(pd.GetArray(a)) for a in range(pd.GetNumberOfArrays())
                      if pd.GetArray(a) is not None}
            cuts[rep.GetMode()].append((vtk_to_numpy(block.GetPoints().GetData()), arrays))
    return cuts


def _check_pane_cuts(ortho, whole):
    """Each 2D pane draws the grey volume and the prediction on the plane of the view's slice
    position (none of them left at an earlier position: the Orthographic Slice View re-slices
    only the displays that changed, pqSparseVRUnchangedSlicesBehavior), the prediction's labels
    those of the forest's whole output there (`whole`, [z, y, x]) where the position is on a
    voxel plane (between planes the cut interpolates)."""
    import numpy as np
    import sparsevr_testing as T

    position = list(ortho.SlicePosition)
    cuts = _pane_cuts(ortho)
    compared = 0
    for axis in range(3):
        labelled = [c for c in cuts[axis] if "Label" in c[1]]
        grey = [c for c in cuts[axis] if "Label" not in c[1]]
        T.check(labelled and grey, "pane %d must draw the grey volume and the prediction: %d and %d cuts"
                % (axis, len(grey), len(labelled)))
        for points, arrays in labelled + grey:
            off = float(np.abs(points[:, axis] - position[axis]).max())
            T.check(off < 1e-4, "pane %d draws a cut %.3g off the slice position %s (a display left unsliced)"
                    % (axis, off, position))
        if abs(position[axis] - round(position[axis])) > 1e-6:
            continue
        for points, arrays in labelled:
            ijk = np.rint(points).astype(int)  # the scene's voxels are 1 apart from the origin
            expected = whole[ijk[:, 2], ijk[:, 1], ijk[:, 0]]
            T.check(np.array_equal(arrays["Label"].astype(int), expected),
                    "pane %d's prediction must be the forest's labels at %s: %d of %d points differ"
                    % (axis, position, int((arrays["Label"].astype(int) != expected).sum()), len(expected)))
            compared += len(expected)
    sys.__stdout__.write("panes' cuts on the slice position %s; %d predicted points equal the forest's labels\n"
                         % (position, compared))
    sys.__stdout__.flush()


def _quadrant_differences(view, displays):
    """The mean absolute difference (0-255) between the view's image with `displays` shown and
    hidden, in each quarter of the view (the Orthographic Slice View's four panes)."""
    import os
    import numpy as np
    import probabilistic_volume_testing as P
    import sparsevr_testing as T

    images = []
    for visibility in (1, 0):
        for display in displays:
            display.Visibility = visibility
        images.append(P.grab(view, os.path.join(T.temp_dir(), "OrthoOverlay%d.png" % visibility)))
    for display in displays:
        display.Visibility = 1
    shown, hidden = images
    h, w = shown.shape[0] // 2, shown.shape[1] // 2
    return [float(np.abs(shown[r:r + h, c:c + w] - hidden[r:r + h, c:c + w]).mean()) for r in (0, h) for c in (0, w)]


PANES = ("Prediction on the YZ pane", "Prediction on the XZ pane", "Prediction on the XY pane")


@_report
def move_ortho(index):
    """The user moves the Orthographic Slice View's slice position to voxel (index, index, index)."""
    from paraview import simple

    ortho = _ortho()
    ortho.SlicePosition = [float(index)] * 3  # the scene's voxels are 1 apart from the origin
    simple.Render(ortho)


@_report
def check_ortho(visible, opacity):
    """Each 2D pane of the Orthographic Slice View shows the prediction on its own slice: an
    Extract Subset of the forest, the voxel planes around the view's slice position along the
    pane's normal (three when it is on a plane; the forest predicts only those voxels), coloured by Label through the classes'
    colours at the overlay's opacity, equal to the whole volume's prediction there; or nothing
    when hidden. The view shows no whole-volume output of the forest."""
    import numpy as np
    from paraview import simple
    import sparsevr_testing as T

    ortho = _ortho()
    T.check(ortho is not None, "no Orthographic Slice View")
    forest = simple.FindSource("ForestClassifier1")
    inputs = lambda r: r.Input.SMProxy if hasattr(r, "Input") else None
    T.check(not [r for r in ortho.Representations if inputs(r) == forest.SMProxy and r.Visibility],
            "the Orthographic Slice View must show the panes' subsets, not the forest's whole output")
    subsets = [simple.FindSource(name) for name in PANES]
    if not visible:
        # made once shown; hidden, none of them is visible
        displays = [r for r in ortho.Representations if inputs(r) in [s.SMProxy for s in subsets if s]]
        T.check(all(not d.Visibility for d in displays), "the Orthographic Slice View's overlay must be hidden")
        sys.__stdout__.write("orthographic overlay hidden\n")
        sys.__stdout__.flush()
        return
    T.check(all(subsets), "no subset per pane: sources %s" % list(simple.GetSources().keys()))
    displays = [r for r in ortho.Representations if inputs(r) in [s.SMProxy for s in subsets]]
    T.check(len(displays) == 3 and all(d.Visibility for d in displays),
            "the Orthographic Slice View must show the three panes' subsets: %d displays" % len(displays))
    for display in displays:
        T.check(display.ColorArrayName[1] == "Label", "a pane's overlay is coloured by %s, not Label" % (display.ColorArrayName,))
        T.check(abs(display.Opacity - opacity) < 1e-9, "a pane's overlay opacity %s, expected %s" % (display.Opacity, opacity))
        lut = display.LookupTable
        lut = getattr(lut, "SMProxy", lut)
        colors = [lut.GetProperty("IndexedColors").GetElement(i) for i in range(lut.GetProperty("IndexedColors").GetNumberOfElements())]
        T.check(colors == list(simple.FindSource("SeedEditor1").ClassColors), "the panes' colours %s are not the classes'" % colors)
    N = VOLUME_SIZE
    whole = T.point_array(forest, "Label").reshape(N, N, N)  # [z, y, x]
    position = [int(p // 1) for p in ortho.SlicePosition]  # the scene's voxels are 1 apart from 0
    for axis, subset in enumerate(subsets):
        # the voxel planes around the position, which the view's cut interpolates; on a plane,
        # that plane and its neighbours (the position never on the subset's face)
        voi = [0, N - 1] * 3
        p = ortho.SlicePosition[axis]
        first, last = (round(p) - 1, round(p) + 1) if abs(p - round(p)) < 1e-6 else (position[axis], position[axis] + 1)
        voi[2 * axis], voi[2 * axis + 1] = max(0, first), min(N - 1, last)
        T.check(list(subset.VOI) == voi, "pane %s must be the slices at the view's position %s: VOI %s"
                % (PANES[axis], position, list(subset.VOI)))
        expected = np.take(whole, range(voi[2 * axis], voi[2 * axis + 1] + 1), axis=2 - axis).ravel()
        T.check(np.array_equal(T.point_array(subset, "Label"), expected),
                "%s must equal the forest's prediction on that slice" % PANES[axis])
    _check_pane_cuts(ortho, whole)
    differences = _quadrant_differences(ortho, displays)
    sys.__stdout__.write("orthographic overlay at opacity %s, position %s: mean difference per pane %s\n"
                         % (opacity, position, ["%.1f" % d for d in differences]))
    sys.__stdout__.flush()
    T.check(min(differences) > 1.0, "every pane must show the prediction: image differences %s" % differences)


def _grab(view, name):
    import os
    import probabilistic_volume_testing as P
    import sparsevr_testing as T

    return P.grab(view, os.path.join(T.temp_dir(), name))


def _volume_display():
    from paraview import simple

    forest = simple.FindSource("ForestClassifier1")
    for view in simple.GetViews():
        for r in view.Representations:
            if hasattr(r, "Input") and r.Input.SMProxy == forest.SMProxy and hasattr(r, "ProbabilityArrays") \
                    and r.Representation == "Probabilistic Volume" and r.Visibility:
                return view, r
    return None, None


_IMAGES = {}


@_report
def remember_images(name):
    """Keeps the painted slice's view and the 3D view (Probabilistic Volume) as images."""
    import sparsevr_testing as T

    _, paint, _ = _overlay()
    volume_view, _ = _volume_display()
    T.check(volume_view is not None, "no view shows the Probabilistic Volume")
    _IMAGES[name] = (_grab(paint, "Classes-%s-slice.png" % name), _grab(volume_view, "Classes-%s-volume.png" % name))


@_report
def check_classes(opacities, than, changed):
    """The classes' opacities (0: hidden) reach the overlay's Label lookup table, the
    Probabilistic Volume's Probability Arrays (hidden classes left out) and its opacity curves;
    the painted slice and the 3D view differ from the images kept as `than` (or equal them)."""
    import numpy as np
    from paraview import simple
    import sparsevr_testing as T

    editor = simple.FindSource("SeedEditor1")
    names = list(editor.ClassNames)
    lut = simple.GetColorTransferFunction("Label")
    T.check([round(a, 6) for a in lut.IndexedOpacities] == [round(a, 6) for a in opacities],
            "the overlay's class opacities %s, expected %s" % (list(lut.IndexedOpacities), opacities))
    volume_view, display = _volume_display()
    shown = ["Probability_%s" % n for n, a in zip(names, opacities) if a > 0]
    T.check(list(display.ProbabilityArrays) == shown,
            "the Probabilistic Volume's Probability Arrays %s, expected %s" % (list(display.ProbabilityArrays), shown))
    for n, a in zip(names, opacities):
        if a > 0 and n != "background":
            points = list(simple.GetOpacityTransferFunction("Probability_%s" % n).Points)
            T.check(abs(points[-3] - a) < 1e-9, "class %s's opacity curve ends at %s, expected %s" % (n, points[-3], a))
    _, paint, _ = _overlay()
    slice_before, volume_before = _IMAGES[than]
    slice_now, volume_now = _grab(paint, "Classes-now-slice.png"), _grab(volume_view, "Classes-now-volume.png")
    d_slice = float(np.abs(slice_now - slice_before).mean())
    d_volume = float(np.abs(volume_now - volume_before).mean())
    sys.__stdout__.write("classes %s: mean difference from %s: painted slice %.2f, 3D view %.2f\n"
                         % (opacities, than, d_slice, d_volume))
    sys.__stdout__.flush()
    if changed:
        T.check(d_slice > 0.5 and d_volume > 0.5, "the class edit must change both views: %.2f, %.2f" % (d_slice, d_volume))
    else:
        T.check(d_slice < 0.05 and d_volume < 0.05, "the views must be as before: %.2f, %.2f" % (d_slice, d_volume))
