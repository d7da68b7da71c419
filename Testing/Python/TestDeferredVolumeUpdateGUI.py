"""Steps of the GUI test Testing/GUI/DeferredVolumeUpdate.xml (run in the GUI's Python shell by
the event playback): after each stroke the painted slice's overlay is classified at once, and the
3D view's whole-volume prediction waits until painting pauses. A burst of strokes gives one 3D
update, a stroke whose button is held postpones it, and the 3D update classifies with the final
strokes: the 3D view shows the forest the last overlay came from. The harness watches the Forest
Classifier's executions (its EndEvent: how many voxels it returned, with which strokes) and asks
no prediction itself until the end."""

import sys

from TestPaintingGUI import SLICE, VOLUME_SIZE, _report, open_volume  # noqa: F401 (the events call open_volume)

# one entry per execution of the forest: (voxels returned, number of Strokes values, Label or None)
_RUNS = []
_MARKS = {}


def _editor():
    from paraview import simple
    return simple.FindSource("SeedEditor1")


@_report
def watch():
    """From now on, records every execution of the Forest Classifier."""
    from paraview import simple
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import sparsevr_testing as T

    forest = simple.FindSource("ForestClassifier1")
    T.check(forest is not None, "Classify made no Forest Classifier")
    algorithm = forest.GetClientSideObject()
    editor = _editor()

    def ended(caller, event):
        data = caller.GetOutputDataObject(0)
        label = data.GetPointData().GetArray("Label") if data is not None else None
        _RUNS.append((data.GetNumberOfPoints() if data is not None else 0, len(editor.Strokes),
                      vtk_to_numpy(label).copy() if label is not None else None))

    algorithm.AddObserver("EndEvent", ended)


def _runs_since(mark):
    return _RUNS[_MARKS[mark]:]


def _describe(runs):
    return [("slice" if n == VOLUME_SIZE ** 2 else "volume" if n == VOLUME_SIZE ** 3 else n, strokes)
            for n, strokes, _ in runs]


@_report
def mark(name):
    """Remembers where the record stands and how many strokes the Seed Editor holds."""
    _MARKS[name] = len(_RUNS)
    _MARKS[name + " strokes"] = len(_editor().Strokes)


@_report
def check_overlays_only(since, strokes):
    """Since the mark: one slice prediction per stroke (`strokes` of them, each with one more
    stroke than the last), and no whole-volume prediction yet."""
    import sparsevr_testing as T

    runs = _runs_since(since)
    sys.__stdout__.write("forest runs since %s: %s\n" % (since, _describe(runs)))
    sys.__stdout__.flush()
    volumes = [r for r in runs if r[0] == VOLUME_SIZE ** 3]
    T.check(not volumes, "the 3D view must wait for a pause in painting: %d whole-volume predictions during "
            "the strokes (%s)" % (len(volumes), _describe(runs)))
    slices = [r for r in runs if r[0] == VOLUME_SIZE ** 2]
    counts = [r[1] for r in slices]
    T.check(len(slices) == strokes and len(set(counts)) == strokes and counts == sorted(counts)
            and counts[0] > _MARKS[since + " strokes"],
            "each of the %d strokes must update the overlay (one slice prediction each, with its stroke): %s"
            % (strokes, _describe(runs)))


@_report
def check_volume_once(since):
    """Since the mark: exactly one whole-volume prediction, after the last slice prediction and
    with the final strokes; it agrees with the last overlay on the painted slice; and rendering
    the 3D view now runs the forest no more (the 3D view is current)."""
    import numpy as np
    from paraview import simple
    import sparsevr_testing as T

    runs = _runs_since(since)
    sys.__stdout__.write("forest runs since %s: %s\n" % (since, _describe(runs)))
    sys.__stdout__.flush()
    volumes = [i for i, r in enumerate(runs) if r[0] == VOLUME_SIZE ** 3]
    T.check(len(volumes) == 1, "the strokes must give one 3D update: %d whole-volume predictions (%s)"
            % (len(volumes), _describe(runs)))
    volume = runs[volumes[0]]
    slices = [r for r in runs if r[0] == VOLUME_SIZE ** 2]
    T.check(slices and volumes[0] > max(i for i, r in enumerate(runs) if r[0] == VOLUME_SIZE ** 2),
            "the 3D update must follow the last overlay: %s" % _describe(runs))
    final = len(_editor().Strokes)
    T.check(volume[1] == final, "the 3D view must show the final strokes' forest: %d stroke values, now %d"
            % (volume[1], final))
    whole = volume[2].reshape(VOLUME_SIZE, VOLUME_SIZE, VOLUME_SIZE)
    T.check(np.array_equal(whole[SLICE].ravel(), slices[-1][2]),
            "the 3D view's prediction on the painted slice must equal the last overlay's")
    before = len(_RUNS)
    for view in simple.GetViews():
        simple.Render(view)
    T.check(len(_RUNS) == before, "rendering the views again ran the forest: the 3D view was not current (%s)"
            % _describe(_RUNS[before:]))
    sys.__stdout__.write("one 3D update for %d strokes, with the final strokes\n" % len(slices))
    sys.__stdout__.flush()


@_report
def passed():
    sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()
