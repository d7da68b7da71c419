"""A Python state (smstate.get_state, File > Save State as .py) restores every class's colour and
opacity curves, as a .pvsm does: replayed in a fresh pvbatch it renders the same image. Before,
it kept only the coloured-by class's transfer functions (49,135 pixels differed)."""

import json
import os
import subprocess

import numpy as np
from paraview import smstate
from paraview.simple import *

import sparsevr_testing as T

plugin = T.load_plugin(globals())
import sparsevr_volume  # noqa: E402

temp = T.temp_dir()
scene = SyntheticScene(Scene="Alphabet", Dimensions=[24, 24, 24])
features = IntensityFeatures(Input=scene)
seeds = SeedsFromLabels(Input=scene, NumberOfSlices=3)
forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=10)
view = CreateView("RenderView")
view.ViewSize = [200, 200]
view.OrientationAxesVisibility = 0
display = sparsevr_volume.show(forest, view)
classes = sparsevr_volume.class_arrays(display)
T.check(len(classes) == 5, "classes %s" % classes)
colours = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)]
for cls, colour in zip(classes[1:], colours):  # every class but the background, edited
    sparsevr_volume.set_class_transfer_function(display, cls, color=colour, opacity=[(0, 0), (0.5, 0.3), (1, 1)])
ResetCamera(view)
view.StillRender()


def tables():
    out = {}
    for a in classes:
        out[a] = {"rgb": list(GetColorTransferFunction(a).RGBPoints), "opacity": list(GetOpacityTransferFunction(a).Points)}
    return out


before = tables()
camera = view.GetActiveCamera()
camera_state = [list(camera.GetPosition()), list(camera.GetFocalPoint()), list(camera.GetViewUp())]
SaveScreenshot(os.path.join(temp, "PythonStateClasses-saved.png"), view, ImageResolution=[200, 200])
state = smstate.get_state()
state_path = os.path.join(temp, "PythonStateClasses-state.py")
open(state_path, "w").write(state)
for a in classes:
    T.check("GetColorTransferFunction('%s')" % a in state, "the state lacks %s's colour map" % a)
    T.check("GetOpacityTransferFunction('%s')" % a in state, "the state lacks %s's opacity map" % a)

# replay in a fresh process, as File > Load State would
replay_path = os.path.join(temp, "PythonStateClasses-replay.py")
open(replay_path, "w").write("""
import json
from paraview.simple import *
LoadPlugin(%r, remote=False, ns=globals())
exec(open(%r).read())
view = GetActiveViewOrCreate("RenderView")
camera = view.GetActiveCamera()
position, focal, up = %r
camera.SetPosition(position); camera.SetFocalPoint(focal); camera.SetViewUp(up)
view.OrientationAxesVisibility = 0
SaveScreenshot(%r, view, ImageResolution=[200, 200])
out = {}
for a in %r:
    out[a] = {"rgb": list(GetColorTransferFunction(a).RGBPoints), "opacity": list(GetOpacityTransferFunction(a).Points)}
json.dump(out, open(%r, "w"))
""" % (plugin, state_path, camera_state, os.path.join(temp, "PythonStateClasses-replayed.png"), classes,
       os.path.join(temp, "PythonStateClasses-replayed.json")))
subprocess.run([os.environ["SPARSEVR_PVBATCH"], "--dr", replay_path], check=True, timeout=240,
               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
after = json.load(open(os.path.join(temp, "PythonStateClasses-replayed.json")))
for a in classes:
    T.check(np.allclose(before[a]["rgb"], after[a]["rgb"]), "%s colour %s -> %s" % (a, before[a]["rgb"], after[a]["rgb"]))
    T.check(np.allclose(before[a]["opacity"], after[a]["opacity"]),
            "%s opacity %s -> %s" % (a, before[a]["opacity"], after[a]["opacity"]))

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy


def pixels(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(np.int32)


saved = pixels(os.path.join(temp, "PythonStateClasses-saved.png"))
replayed = pixels(os.path.join(temp, "PythonStateClasses-replayed.png"))
differing = int(np.count_nonzero(np.abs(saved - replayed).max(axis=1) > 2))
T.check(saved.shape == replayed.shape and differing <= 20, "%d pixels differ after the replay" % differing)
T.check(np.count_nonzero(saved[:, :3].max(axis=1) > 30) > 500, "the saved image shows too little")
print("Python state restores every class: %d pixels differ" % differing)
