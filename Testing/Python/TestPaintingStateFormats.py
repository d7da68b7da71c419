"""A painting session saved as a .pvsm state, as a Python state (smstate.get_state, File > Save
State as Python) and as a Python trace (smtrace, Tools > Start Trace, with each edit traced as
the painting panel traces it: PropertiesModified, as an Apply) replays in a fresh pvbatch to
identical seeds and labels. Before, the Python state kept ClassNames but not Strokes nor
ClassColors (panel_visibility="never", which smstate skips), so its replay said "The seed array
labels no voxel" and classified nothing."""

import os

import numpy as np
from paraview import servermanager, smstate, smtrace
from paraview.simple import *
from vtkmodules.util.numpy_support import vtk_to_numpy

import sparsevr_testing as T
import state_replay

plugin = T.load_plugin(globals())
temp = T.temp_dir()
names = ["background", "letter a", "letter c"]
colours = [0.1, 0.2, 0.3, 0.9, 0.5, 0.0, 0.2, 0.7, 1.0]
# kind, class, radius, axis, n, n x (x, y, z): one brush stroke per class on slice z = 12
strokes = [0, 1, 1.5, 2, 2, 1.0, 21.0, 12.0, 22.0, 21.0, 12.0,
           0, 2, 1.0, 2, 2, 7.0, 8.0, 12.0, 7.0, 14.0, 12.0,
           0, 3, 1.0, 2, 3, 15.0, 8.0, 12.0, 15.0, 11.0, 12.0, 16.0, 14.0, 12.0]


def traced_apply(proxy, **properties):
    """Sets properties as the Properties panel's Apply and the painting panel do: inside a
    PropertiesModified trace item (SM_SCOPED_TRACE(PropertiesModified) in C++)."""
    tracing = servermanager.vtkSMTrace.GetActiveTracer() is not None
    item = smtrace._create_trace_item_internal("PropertiesModified", [proxy]) if tracing else None
    for name, value in properties.items():
        setattr(proxy, name, value)
    if item:
        item.finalize()


def results(editor, forest):
    seeds = vtk_to_numpy(servermanager.Fetch(editor).GetPointData().GetArray("Seeds"))
    label = vtk_to_numpy(servermanager.Fetch(forest).GetPointData().GetArray("Label"))
    return seeds, label


smtrace.start_trace()
scene = SyntheticScene(registrationName="Volume")
traced_apply(scene, Scene="Alphabet", Dimensions=[24, 24, 24], NoiseLevel=0.2)
features = IntensityFeatures(registrationName="Features", Input=scene)
editor = SeedEditor(registrationName="Painted", Input=scene)
forest = ForestClassifier(registrationName="Classified", Input=features, Seeds=editor)
traced_apply(forest, NumberOfTrees=12)
traced_apply(editor, ClassNames=names, ClassColors=colours)
traced_apply(editor, Strokes=strokes[:11])
traced_apply(editor, Strokes=strokes)
trace = smtrace.stop_trace()
seeds, label = results(editor, forest)
T.check(np.all(np.bincount(seeds, minlength=4)[1:] > 0), "every class painted: %s" % np.bincount(seeds))
T.check(len(np.unique(label)) == 3, "three classes predicted: %s" % np.unique(label))

paths = {"trace": os.path.join(temp, "PaintingStateFormats-trace.py"),
         "python": os.path.join(temp, "PaintingStateFormats-state.py"),
         "pvsm": os.path.join(temp, "PaintingStateFormats.pvsm")}
open(paths["trace"], "w").write(trace)
state = smstate.get_state()
open(paths["python"], "w").write(state)
SaveState(paths["pvsm"])
for text, what in ((trace, "trace"), (state, "Python state")):
    for prop in ("Strokes", "ClassColors", "ClassNames", "NumberOfTrees"):
        T.check(prop + " = " in text, "the %s lacks %s" % (what, prop))

for kind, path in paths.items():
    replayed = state_replay.replay(plugin, kind, path, "Painted", "Classified", temp)
    state_replay.check_identical(kind, replayed, seeds, label, colours, 12)
print("the .pvsm, the Python state and the trace replay to identical seeds and labels (%d seeds)"
      % np.count_nonzero(seeds))
