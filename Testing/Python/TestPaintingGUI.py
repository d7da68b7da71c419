"""Steps of the painting GUI test (Testing/GUI/PaintThreeClasses.xml), run in the ParaView GUI's
Python shell by the event playback: set up (not user actions), then check what the recorded
mouse strokes produced. A failed check ends the GUI with status 1 and prints why on stdout, where
the test driver reads it (the shell itself would only show it in its window)."""

import os
import sys
import traceback

VOLUME_SIZE = 32


def _report(fn):
    def wrapped(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except Exception:
            sys.__stdout__.write("SPARSEVR-GUI-CHECK-FAILED in %s\n" % fn.__name__)
            traceback.print_exc(file=sys.__stdout__)
            sys.__stdout__.flush()
            os._exit(1)
    return wrapped


@_report
def open_volume(size=VOLUME_SIZE):
    """What a user starts from: a volume opened in the GUI."""
    from paraview import simple
    import sparsevr_testing as T

    T.load_plugin(simple.__dict__)
    scene = simple.SyntheticScene(Scene="Alphabet", Dimensions=[size] * 3, NoiseLevel=0.2)
    simple.Show(scene)
    simple.Render()
    sys.__stdout__.write("volume opened\n")
    sys.__stdout__.flush()


@_report
def describe():
    """Prints the views and their sizes (for writing the events)."""
    from paraview import simple
    for view in simple.GetViews():
        sys.__stdout__.write("%s %s %s\n" % (view.GetXMLName(), list(view.ViewSize), [r.GetXMLName() for r in view.Representations]))
    sys.__stdout__.flush()


@_report
def where(points):
    """Prints the normalised widget coordinates of world points in the active (paint) view."""
    from paraview import simple
    view = simple.GetActiveView()
    ren = view.GetRenderer()
    w, h = view.ViewSize
    for p in points:
        ren.SetWorldPoint(p[0], p[1], p[2], 1.0)
        ren.WorldToDisplay()
        x, y, _ = ren.GetDisplayPoint()
        sys.__stdout__.write("%s -> (%.4f, %.4f)\n" % (p, x / w, 1.0 - y / h))
    sys.__stdout__.flush()


SLICE = (VOLUME_SIZE - 1) // 2  # Classify shows the middle slice


@_report
def check():
    """After the three strokes: seeds of three classes, only on the painted slice, on what was
    painted; the forest classified the volume, shown as Probabilistic Volume beside the slice;
    the live-updated view matches its baseline."""
    import numpy as np
    from paraview import servermanager, simple
    import sparsevr_testing as T

    editor = simple.FindSource("SeedEditor1")
    T.check(editor is not None, "Classify made no Seed Editor")
    T.check(list(editor.ClassNames) == ["background", "foreground", "class 3"], "classes %s" % list(editor.ClassNames))
    values = list(editor.Strokes)
    strokes, pos = [], 0
    while pos < len(values):
        kind, label, radius, axis, n = values[pos:pos + 5]
        strokes.append((int(kind), int(label), int(axis), int(n)))
        pos += 5 + 3 * int(n) + (2 if kind == 2 else 0)
    T.check([(k, c, a) for k, c, a, _ in strokes] == [(0, 2, 2), (0, 1, 2), (0, 3, 2)],
            "three brush strokes on z slices, classes foreground, background, class 3: %s" % strokes)
    size = [VOLUME_SIZE] * 3
    seeds = T.point_array(editor, "Seeds").reshape(size[::-1])
    truth = T.point_array(simple.FindSource("SyntheticScene1"), "TrueLabel").reshape(size[::-1])
    z = np.nonzero(seeds)[0]
    T.check(set(z.tolist()) == {SLICE}, "seeds must lie on the painted slice %d only: %s" % (SLICE, sorted(set(z.tolist()))))
    counts = [int((seeds == c).sum()) for c in (1, 2, 3)]
    sys.__stdout__.write("seeds per class (background, foreground, class 3): %s\n" % counts)
    T.check(counts[0] > 50 and counts[1] > 15 and counts[2] > 10, "seeds per class %s" % counts)
    on = lambda c, t: float((truth[seeds == c] == t).mean())
    T.check(on(1, 1) > 0.95, "background strokes on the background: %.2f" % on(1, 1))
    # a brush 5 voxels wide along a 2-voxel bar: about 40% of its seeds on the letter, and no other
    for c, letter, name in ((2, 2, "a"), (3, 3, "c")):
        hit = set(truth[seeds == c].tolist()) - {1}
        T.check(on(c, letter) > 0.3 and hit == {letter},
                "class %d's stroke must lie on the letter %s: %.2f of its seeds on it, letters touched %s"
                % (c, name, on(c, letter), sorted(hit)))

    forest = simple.FindSource("ForestClassifier1")
    arrays = [forest.PointData.GetArray(i).GetName() for i in range(len(forest.PointData))]
    for name in ("Probability_background", "Probability_foreground", "Probability_class_3"):
        T.check(name in arrays, "the forest's output lacks %s: %s" % (name, arrays))
    views = [v for v in simple.GetViews() if v.GetXMLName() == "RenderView"]
    shown = [(v, r) for v in views for r in v.Representations
             if r.GetXMLName() == "UniformGridRepresentation" and r.Input.SMProxy == forest.SMProxy and r.Visibility]
    T.check(len(shown) == 1 and shown[0][1].Representation == "Probabilistic Volume",
            "the classification must be shown once, as Probabilistic Volume: %s" % [r.Representation for _, r in shown])
    view = shown[0][0]
    T.check(len(shown[0][1].ClassLookupTableArrays) == 3, "three classes composed")

    from vtkmodules.test import Testing
    Testing.VTK_TEMP_DIR = T.temp_dir()
    image = os.path.join(T.temp_dir(), "TestPaintingGUI.png")
    simple.SaveScreenshot(image, view, ImageResolution=[300, 300])
    from vtkmodules.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    reader.SetFileName(image)
    reader.Update()
    Testing.compareImageWithSavedImage(reader, os.path.join(T.baseline_dir(), "TestPaintingGUI.png"), threshold=0.05)
    sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()
