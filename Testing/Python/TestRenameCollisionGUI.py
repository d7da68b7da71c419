"""Steps of the GUI test Testing/GUI/RenameCollision.xml (run in the GUI's Python shell by the
event playback): after Classify and strokes of three classes, class 3 is renamed "a-b", then
class 2 "a b". Both names give the array name "a_b" (sparsevr::classArrayNames keeps letters,
digits and _), so the second rename moves class 3's array: class 2 (the lower class) takes
Probability_a_b, class 3 becomes Probability_a_b_3. Every Probabilistic Volume array, its
pairing of arrays, names and colours, its per-class lookup tables, and the prediction overlay's
colouring must follow each class, not its old array name."""

import sys

from TestPaintingGUI import VOLUME_SIZE, _report, open_volume  # noqa: F401 (the events call open_volume)

_BEFORE = {}


def _forest():
    from paraview import simple
    return simple.FindSource("ForestClassifier1")


def _volume_display():
    from paraview import simple

    forest = _forest()
    for view in simple.GetViews():
        for r in view.Representations:
            if hasattr(r, "Input") and r.Input.SMProxy == forest.SMProxy and r.Representation == "Probabilistic Volume":
                return view, r
    raise AssertionError("no view shows the Probabilistic Volume")


def _class_defaults(display):
    values = list(display.GetProperty("ClassDefaults"))
    return [(values[i], values[i + 1], [round(float(v), 4) for v in values[i + 2:i + 5]])
            for i in range(0, len(values) - 5, 6)]


@_report
def remember():
    """The forest's probabilities per class (by label) before the renames."""
    from paraview import simple
    import sparsevr_testing as T

    names = list(simple.FindSource("SeedEditor1").ClassNames)
    T.check(names == ["background", "foreground", "class 3"], "classes %s" % names)
    for label, name in enumerate(names, 1):
        _BEFORE[label] = T.point_array(_forest(), "Probability_" + name.replace(" ", "_")).copy()
    _BEFORE["Label"] = T.point_array(_forest(), "Label").copy()
    _, display = _volume_display()
    _BEFORE["shown"] = list(display.ProbabilityArrays)
    _BEFORE["arrays"] = ["Probability_" + name.replace(" ", "_") for name in names]
    sys.__stdout__.write("before the renames: arrays shown %s\n" % _BEFORE["shown"])
    sys.__stdout__.flush()


@_report
def check(names, arrays):
    """The classes are `names`, their probability arrays `arrays` (label order); each array holds
    its class's probabilities of before the renames; the Probabilistic Volume shows every class by
    its array, pairs each array with its class's name and colour, colours each array's lookup
    table in its class's colour; the overlay's Label lookup table names and colours each label's
    class."""
    import numpy as np
    from paraview import simple
    import sparsevr_testing as T

    editor = simple.FindSource("SeedEditor1")
    T.check(list(editor.ClassNames) == names, "classes %s, expected %s" % (list(editor.ClassNames), names))
    colors = [[round(v, 4) for v in list(editor.ClassColors)[3 * c:3 * c + 3]] for c in range(len(names))]
    forest = _forest()
    forest.UpdatePipeline()
    present = [forest.PointData.GetArray(i).GetName() for i in range(len(forest.PointData))]
    T.check(all(a in present for a in arrays), "the forest's arrays %s, expected %s among them"
            % ([a for a in present if a.startswith("Probability_")], arrays))
    for label, array in enumerate(arrays, 1):
        T.check(np.array_equal(T.point_array(forest, array), _BEFORE[label]),
                "%s must hold class %d's (%s) probabilities" % (array, label, names[label - 1]))
    T.check(np.array_equal(T.point_array(forest, "Label"), _BEFORE["Label"]), "the renames changed the labels")

    view, display = _volume_display()
    simple.Render(view)
    shown = list(display.ProbabilityArrays)
    # the classes shown before, each now by its new array
    expected = [arrays[_BEFORE["arrays"].index(a)] for a in _BEFORE["shown"]]
    T.check(shown == expected, "the Probabilistic Volume's Probability Arrays %s, expected %s (the classes of %s)"
            % (shown, expected, _BEFORE["shown"]))
    T.check(display.ColorArrayName[1] in arrays, "the display colours by %s, not one of %s" % (display.ColorArrayName[1], arrays))
    pairing = _class_defaults(display)
    expected = [(a, n, c) for a, n, c in zip(arrays, names, colors)]
    T.check(pairing == expected, "the Probabilistic Volume's classes %s, expected %s" % (pairing, expected))
    for array, color in zip(arrays, colors):
        points = list(simple.GetColorTransferFunction(array).RGBPoints)
        T.check(np.allclose(points[1:4], color, atol=1e-3), "%s's colour %s, its class's %s" % (array, points[1:4], color))

    lut = simple.GetColorTransferFunction("Label")
    annotations = list(lut.Annotations)
    T.check(annotations == [v for c, n in enumerate(names, 1) for v in (str(c), n)],
            "the overlay's Label legend %s, expected the classes %s" % (annotations, names))
    T.check(np.allclose(np.array(lut.IndexedColors).reshape(-1, 3), colors, atol=1e-3),
            "the overlay's colours %s, the classes' %s" % (list(lut.IndexedColors), colors))
    sys.__stdout__.write("classes %s: arrays %s follow them\n" % (names, arrays))
    sys.__stdout__.flush()


@_report
def passed():
    sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()
