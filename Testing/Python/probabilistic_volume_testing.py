"""Shared pieces of the Probabilistic Volume tests: class probabilities with soft boundaries made
from a Synthetic Scene's TrueLabel (so the representation can be tested without a classifier),
the standard view, and image grabs as numpy arrays."""

import os

import numpy as np
from paraview import simple

# A Programmable Filter (it runs where the data is, so also on a pvserver): one-hot of each class,
# blurred by `passes` separable [1 2 1] / 4 passes (about a Gaussian of sigma sqrt(passes / 2)),
# normalised to sum to 1, written as float32 Probability_<name> arrays in label order, with the
# forest's Uncertainty = 1 - (p_first - p_second) and Label = argmax + 1.
_SCRIPT = r"""
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy, numpy_to_vtk
inp = self.GetInputDataObject(0, 0)
out = self.GetOutputDataObject(0)
out.ShallowCopy(inp)
nx, ny, nz = inp.GetDimensions()
truth = vtk_to_numpy(inp.GetPointData().GetArray("TrueLabel")).reshape(nz, ny, nx)
names_array = inp.GetFieldData().GetAbstractArray("LabelNames")
classes = int(truth.max())
names = ([names_array.GetValue(i) for i in range(names_array.GetNumberOfValues())]
         if names_array is not None else ["class %d" % (c + 1) for c in range(classes)])
def blur(v):
    for _ in range(PASSES):
        for axis in range(3):
            p = np.pad(v, [(1, 1) if a == axis else (0, 0) for a in range(3)], mode="edge")
            lo = [slice(None)] * 3; mid = [slice(None)] * 3; hi = [slice(None)] * 3
            lo[axis] = slice(0, -2); mid[axis] = slice(1, -1); hi[axis] = slice(2, None)
            v = 0.25 * p[tuple(lo)] + 0.5 * p[tuple(mid)] + 0.25 * p[tuple(hi)]
    return v
soft = np.stack([blur((truth == c + 1).astype(np.float64)) for c in range(classes)])
soft /= soft.sum(axis=0, keepdims=True)
soft = soft.astype(np.float32)
for c in range(classes):
    a = numpy_to_vtk(soft[c].ravel(), deep=1)
    a.SetName("Probability_" + names[c])
    out.GetPointData().AddArray(a)
top = np.sort(soft, axis=0)
u = numpy_to_vtk((1.0 - (top[-1] - top[-2])).astype(np.float32).ravel(), deep=1)
u.SetName("Uncertainty")
out.GetPointData().AddArray(u)
label = numpy_to_vtk((np.argmax(soft, axis=0) + 1).astype(np.int32).ravel(), deep=1)
label.SetName("Label")
out.GetPointData().AddArray(label)
"""


def blurred_probabilities(source, passes=1):
    """Probability_<class> arrays from `source`'s TrueLabel (see above)."""
    f = simple.ProgrammableFilter(Input=source)
    f.Script = _SCRIPT.replace("PASSES", str(int(passes)))
    f.CopyArrays = 0
    return f


def standard_view(size=(300, 300)):
    view = simple.CreateView("RenderView")
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.1, 0.1, 0.15]
    return view


def look_at_scene(view, n):
    """A fixed camera on an n^3 volume of unit spacing: from +z (the Synthetic Scene's letters
    read left to right), tilted towards -y so that their depth shows."""
    c = (n - 1) / 2.0
    view.CameraFocalPoint = [c, c, c]
    view.CameraPosition = [c + 0.5 * n, c - 1.2 * n, c + 2.2 * n]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30


def grab(view, path):
    """Renders `view`, writes it to `path` (PNG) and returns it as a float array (h, w, 3)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    simple.SaveScreenshot(path, view, ImageResolution=list(view.ViewSize))
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].astype(float)


def difference(a, b):
    """Mean absolute difference of two grabs, in 8-bit steps."""
    return float(np.abs(a - b).mean())


def temp_path(name):
    import sparsevr_testing as T

    return os.path.join(T.temp_dir(), name)
