"""Frame time of the Probabilistic Volume against ParaView's Volume representation of one scalar
array of the same size, in the same run, and the time from a transfer-function edit to the next
frame (recomposition + texture upload + frame).

    Scripts/with-xvfb.sh pvbatch ProbabilisticVolumeFrameTime.py --plugin <SparseVR.so> [--sizes 128,256]
        [--classes 6] [--frames 8] [--view 512]

The data: a 24-site Voronoi partition of the n^3 cube into the classes (a third of the sites are
the background), class probabilities falling off over about 2 voxels at the boundaries and
exactly 0 further away (float32, summing to 1), and a float32 scalar "Intensity" (the
probability-weighted class index, smooth) for the Volume representation. Both render in the
same view, size and camera orbit; the first frame after a switch (texture upload) is left out.
Timings are wall milliseconds (median) on whatever else runs on the machine: the load average
is printed.
"""

import argparse
import os
import time

import numpy as np
from paraview.simple import *

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", default=os.environ.get("SPARSEVR_PLUGIN"))
parser.add_argument("--sizes", default="128,256")
parser.add_argument("--classes", type=int, default=6)
parser.add_argument("--frames", type=int, default=8)
parser.add_argument("--view", type=int, default=512)
args, _ = parser.parse_known_args()
LoadPlugin(args.plugin, remote=False, ns=globals())
# (running a Programmable Source in this process copies numpy's names into this script's globals,
# e.g. "source" and "max": the script avoids them)
import sparsevr_volume

SOURCE = r"""
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
n, classes = SIZE, CLASSES
rng = np.random.default_rng(20241214)
sites = rng.uniform(0, n, size=(24, 3))
owner = np.array([0 if s < 8 else 1 + s % (classes - 1) for s in range(24)])
z, y, x = np.meshgrid(*(np.arange(n, dtype=np.float32),) * 3, indexing="ij")
d = np.full((classes,) + x.shape, np.inf, dtype=np.float32)
for s, c in zip(sites, owner):
    d[c] = np.minimum(d[c], np.sqrt((x - s[0]) ** 2 + (y - s[1]) ** 2 + (z - s[2]) ** 2))
excess = d - d.min(axis=0)
w = np.where(excess < 3.0, np.exp(-excess), 0.0).astype(np.float32)
w /= w.sum(axis=0)
out = self.GetOutput()
out.SetDimensions(n, n, n)
for c in range(classes):
    a = numpy_to_vtk(w[c].ravel(), deep=1)
    a.SetName("Probability_" + ("background" if c == 0 else "class%d" % (c + 1)))
    out.GetPointData().AddArray(a)
intensity = numpy_to_vtk((w * np.arange(classes, dtype=np.float32)[:, None, None, None]).sum(axis=0).ravel(), deep=1)
intensity.SetName("Intensity")
out.GetPointData().AddArray(intensity)
"""


def load_average():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def frames(view, count):
    times = []
    view.StillRender()  # texture upload, shader build
    for _ in range(count):
        GetActiveCamera().Azimuth(360.0 / count)
        t0 = time.perf_counter()
        view.StillRender()
        times.append(1000.0 * (time.perf_counter() - t0))
    return float(np.median(times))


print("Probabilistic Volume frame time, %d classes, %dx%d view; load average %s"
      % (args.classes, args.view, args.view, load_average()))
print("%6s %14s %14s %7s %22s" % ("size", "Volume ms", "Prob. Vol. ms", "ratio", "edit -> frame ms"))
for n in [int(s) for s in args.sizes.split(",")]:
    volume_source = ProgrammableSource(OutputDataSetType="vtkImageData")
    volume_source.Script = SOURCE.replace("SIZE", str(n)).replace("CLASSES", str(args.classes))
    volume_source.ScriptRequestInformation = (
        "from paraview import util\nutil.SetOutputWholeExtent(self, [0, %d, 0, %d, 0, %d])" % ((n - 1,) * 3))
    volume_source.UpdatePipeline()
    view = CreateView("RenderView")
    view.ViewSize = [args.view, args.view]
    view.OrientationAxesVisibility = 0
    SetActiveView(view)

    display = Show(volume_source, view)
    display.SetRepresentationType("Volume")
    ColorBy(display, ("POINTS", "Intensity"))
    # opacity 0 on the background up to 1 on the last class: as opaque as the Probabilistic
    # Volume's defaults (a ray through a class saturates as soon), so neither gains from early
    # ray termination
    GetOpacityTransferFunction("Intensity").Points = [0.0, 0.0, 0.5, 0.0, args.classes - 1.0, 1.0, 0.5, 0.0]
    view.ResetCamera()
    stock = frames(view, args.frames)

    display = sparsevr_volume.show(volume_source, view)
    view.ResetCamera()
    ours = frames(view, args.frames)

    # an edit of one class's opacity curve, then the next frame
    edits = []
    for k in range(args.frames):
        sparsevr_volume.set_class_transfer_function(
            display, 2, opacity=[(0.0, 0.0), (0.5, 0.1 + 0.05 * k), (1.0, 1.0)], render=False)
        t0 = time.perf_counter()
        view.StillRender()
        edits.append(1000.0 * (time.perf_counter() - t0))
    edit = float(np.median(edits))
    print("%5d^3 %14.1f %14.1f %7.2f %22.1f" % (n, stock, ours, ours / stock, edit))
    Delete(display)
    Delete(view)
    Delete(volume_source)
print("load average after: %s" % load_average())
