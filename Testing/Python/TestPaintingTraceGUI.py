"""Steps of the GUI test Testing/GUI/PaintAndSave.xml, run in the ParaView GUI's Python shell:
a volume opened from a file with a Python trace running (Tools > Start Trace), then Classify and
three strokes of three classes in the SparseVR Painting panel (the recorded events), then the
trace stopped and the session saved as a .pvsm and a Python state (File > Save State), and all
three replayed in a fresh pvbatch: each must give the GUI's seeds, labels, class colours and
forest size. Before, the trace had no strokes, no classes and no NumberOfTrees (the panel set
them without a trace item) and the Python state no strokes and no colours."""

import os
import sys

from TestPaintingGUI import VOLUME_SIZE, _report


@_report
def open_volume_traced():
    """A volume written to a file, the trace started, the file opened as a user opens it."""
    from paraview import simple, smtrace
    import sparsevr_testing as T

    T.load_plugin(simple.__dict__)
    path = os.path.join(T.temp_dir(), "PaintAndSave-volume.vti")
    scene = simple.SyntheticScene(Scene="Alphabet", Dimensions=[VOLUME_SIZE] * 3, NoiseLevel=0.2)
    simple.SaveData(path, proxy=scene)
    simple.Delete(scene)
    smtrace.start_trace()
    volume = simple.OpenDataFile(path)
    simple.Show(volume)
    simple.Render()
    sys.__stdout__.write("volume opened, trace started\n")
    sys.__stdout__.flush()


@_report
def save_and_replay():
    import numpy as np
    from paraview import servermanager, simple, smstate, smtrace
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import sparsevr_testing as T
    import state_replay

    temp = T.temp_dir()
    paths = {"trace": os.path.join(temp, "PaintAndSave-trace.py"),
             "python": os.path.join(temp, "PaintAndSave-state.py"),
             "pvsm": os.path.join(temp, "PaintAndSave.pvsm")}
    open(paths["trace"], "w").write(smtrace.stop_trace())
    open(paths["python"], "w").write(smstate.get_state())
    simple.SaveState(paths["pvsm"])

    editor = simple.FindSource("SeedEditor1")
    forest = simple.FindSource("ForestClassifier1")
    seeds = vtk_to_numpy(servermanager.Fetch(editor).GetPointData().GetArray("Seeds"))
    label = vtk_to_numpy(servermanager.Fetch(forest).GetPointData().GetArray("Label"))
    colours = list(editor.ClassColors)
    T.check(np.all(np.bincount(seeds, minlength=4)[1:] > 0) and len(colours) == 9,
            "three painted classes: seeds %s, colours %s" % (np.bincount(seeds), colours))
    plugin = os.environ["SPARSEVR_PLUGIN"]
    for kind, path in paths.items():
        replayed = state_replay.replay(plugin, kind, path, "SeedEditor1", "ForestClassifier1", temp)
        state_replay.check_identical(kind, replayed, seeds, label, colours, int(forest.NumberOfTrees))
        sys.__stdout__.write("%s replayed: identical seeds and labels\n" % kind)
        sys.__stdout__.flush()
    sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()
