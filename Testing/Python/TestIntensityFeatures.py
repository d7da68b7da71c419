"""Intensity Features in pvbatch: the documented arrays of both methods (names, float, marked as
features, Intensity and TrueLabel passed through unmarked), their values on a Synthetic Scene
(intensity copied, neighbours shifted and clamped, positions in [0, 1], a gradient magnitude
equal to numpy's central differences inside), a sub-extent request (Extract Subset) computed
with ghost layers equal to the same voxels of the whole volume, and bad input refused."""

from paraview.simple import *
from paraview import servermanager

import builtins
import os

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkDataObject

import sparsevr_testing as T

T.load_plugin(globals())

dims = [20, 16, 12]
spacing = [0.5, 1.0, 2.0]
scene = SyntheticScene(Scene="Tubes", Dimensions=dims, NoiseLevel=0.3, Spacing=spacing)
tzeng_names = ["Tzeng11_Intensity", "Tzeng11_GradientMagnitude", "Tzeng11_NeighborXMinus", "Tzeng11_NeighborXPlus",
               "Tzeng11_NeighborYMinus", "Tzeng11_NeighborYPlus", "Tzeng11_NeighborZMinus", "Tzeng11_NeighborZPlus",
               "Position_X", "Position_Y", "Position_Z"]
kniss_names = ["Kniss3_Intensity", "Kniss3_GradientMagnitude", "Kniss3_SecondDerivative"]

scene.UpdatePipeline()  # the array list picks its default from the input's arrays
tzeng = IntensityFeatures(Input=scene)
T.check(tzeng.Method == "Tzeng11" and tzeng.IntensityArray == "Intensity", "defaults")
kniss = IntensityFeatures(Input=scene, Method="Kniss3")
for proxy, names in [(tzeng, tzeng_names), (kniss, kniss_names)]:
    proxy.UpdatePipeline()
    info = proxy.GetDataInformation().DataInformation
    for name in names:
        ai = info.GetArrayInformation(name, vtkDataObject.POINT)
        T.check(ai is not None and ai.HasInformationKey("vtkSparseVRKeys", "FEATURE_ARRAY"),
                "%s missing or not marked as a feature" % name)
    for name in ["Intensity", "TrueLabel"]:
        ai = info.GetArrayInformation(name, vtkDataObject.POINT)
        T.check(ai is not None and not ai.HasInformationKey("vtkSparseVRKeys", "FEATURE_ARRAY"),
                "%s must pass through unmarked" % name)
    others = [n for n in proxy.PointData.keys() if n not in names + ["Intensity", "TrueLabel"]]
    T.check(others == [], "unexpected arrays %s" % others)


def volume(data, name):
    a = vtk_to_numpy(data.GetPointData().GetArray(name))
    T.check(a.dtype == np.float32, "%s is not float" % name)
    return a.reshape(dims[2], dims[1], dims[0])  # z, y, x


t = servermanager.Fetch(tzeng)
f = volume(t, "Intensity")
T.check(np.array_equal(volume(t, "Tzeng11_Intensity"), f), "intensity copied")
pad = np.pad(f, 1, mode="edge")  # clamped neighbours
expected = {"Tzeng11_NeighborXMinus": pad[1:-1, 1:-1, :-2], "Tzeng11_NeighborXPlus": pad[1:-1, 1:-1, 2:],
            "Tzeng11_NeighborYMinus": pad[1:-1, :-2, 1:-1], "Tzeng11_NeighborYPlus": pad[1:-1, 2:, 1:-1],
            "Tzeng11_NeighborZMinus": pad[:-2, 1:-1, 1:-1], "Tzeng11_NeighborZPlus": pad[2:, 1:-1, 1:-1]}
for name, values in expected.items():
    T.check(np.array_equal(volume(t, name), values), "%s is not the clamped neighbour" % name)
for axis, name in enumerate(["Position_X", "Position_Y", "Position_Z"]):
    p = volume(t, name)
    index = np.indices(f.shape)[2 - axis]
    T.check(np.abs(p - index / (dims[axis] - 1.0)).max() < 1e-6, "%s is not the normalised index" % name)
# gradient magnitude inside: central differences in world units
gz, gy, gx = np.gradient(f.astype(np.float64), spacing[2], spacing[1], spacing[0])
magnitude = np.sqrt(gx ** 2 + gy ** 2 + gz ** 2)
inside = (slice(1, -1), slice(1, -1), slice(1, -1))
T.check(np.abs(volume(t, "Tzeng11_GradientMagnitude")[inside] - magnitude[inside]).max() < 1e-4,
        "gradient magnitude differs from central differences")

k = servermanager.Fetch(kniss)
T.check(np.array_equal(volume(k, "Kniss3_GradientMagnitude"), volume(t, "Tzeng11_GradientMagnitude")),
        "both methods compute the same gradient")
second = volume(k, "Kniss3_SecondDerivative")
T.check(np.all(np.isfinite(second)) and np.abs(second).max() > 0.1, "second derivative")

# a sub-extent request: the filter reads two ghost layers and returns exactly the requested voxels
voi = [3, 9, 2, 11, 4, 8]
subset = ExtractSubset(Input=IntensityFeatures(Input=scene, Method="Kniss3"), VOI=voi)
s = servermanager.Fetch(subset)
T.check(list(s.GetExtent()) == voi, "extent %s" % (s.GetExtent(),))
for name in kniss_names:
    whole = volume(k, name)[voi[4]:voi[5] + 1, voi[2]:voi[3] + 1, voi[0]:voi[1] + 1]
    piece = vtk_to_numpy(s.GetPointData().GetArray(name)).reshape(whole.shape)
    T.check(np.array_equal(piece, whole), "%s of the sub-extent differs from the whole volume's" % name)
# features on demand: the filter computed only the requested voxels, from them
# and two ghost layers (clipped to the volume), as its field data counts say
voi_voxels = (voi[1] - voi[0] + 1) * (voi[3] - voi[2] + 1) * (voi[5] - voi[4] + 1)
read = 1
for a in range(3):
    read *= builtins.min(dims[a] - 1, voi[2 * a + 1] + 2) - builtins.max(0, voi[2 * a] - 2) + 1
T.check(list(T.field_array(s, "IntensityFeaturesComputedVoxels")) == [voi_voxels]
        and list(T.field_array(s, "IntensityFeaturesReadVoxels")) == [read],
        "the sub-extent computed %s and read %s voxels, expected %d and %d"
        % (T.field_array(s, "IntensityFeaturesComputedVoxels"), T.field_array(s, "IntensityFeaturesReadVoxels"),
           voi_voxels, read))
T.check(list(T.field_array(k, "IntensityFeaturesComputedVoxels")) == [dims[0] * dims[1] * dims[2]], "whole volume count")
# one slice of a 512^3 volume under a memory budget the whole volume's 11 arrays (5.5 GiB) exceed
os.environ["SPARSEVR_MEMORY_LIMIT"] = "1500000000"
large = SyntheticScene(Scene="Tubes", Dimensions=[512, 512, 512], NoiseLevel=0.3)
catcher = T.ErrorCatcher()
large_slice = servermanager.Fetch(ExtractSubset(Input=IntensityFeatures(Input=large), VOI=[0, 511, 0, 511, 256, 256]))
text = catcher.text()
catcher.restore()
T.check(text == "" and list(T.field_array(large_slice, "IntensityFeaturesComputedVoxels")) == [512 * 512]
        and list(T.field_array(large_slice, "IntensityFeaturesReadVoxels")) == [512 * 512 * 5],
        "one slice of 512^3 under a 1.5 GB budget: %r" % text)
del os.environ["SPARSEVR_MEMORY_LIMIT"]
# a request outside the whole extent is refused, naming both extents (VTK's executive does it)
catcher = T.ErrorCatcher()
T.check(kniss.GetClientSideObject().UpdateExtent([0, 5, 0, 5, 8, 30]) == 0, "an outside request must fail")
text = catcher.text()
catcher.restore()
T.check("on algorithm vtkIntensityFeatures" in text and "is 0 5 0 5 8 30, which is outside the whole extent 0 19 0 15 0 11"
        in text, "outside request: %r" % text)


def refused(proxy, *expected):
    catcher = T.ErrorCatcher()
    proxy.UpdatePipeline()
    text = catcher.text()
    catcher.restore()
    for e in expected:
        T.check(e in text, "expected %r in the error, got %r" % (e, text))


refused(IntensityFeatures(Input=scene, IntensityArray="Nope"), "has no array 'Nope' (IntensityArray)",
        "Intensity, TrueLabel")
broken = ProgrammableFilter(Input=scene)
broken.Script = """
import builtins

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
values = np.zeros(out.GetNumberOfPoints(), dtype=np.float64)
values[77] = np.inf
a = numpy_to_vtk(values, deep=1)
a.SetName("Infinite")
out.GetPointData().AddArray(a)
v = numpy_to_vtk(np.zeros((out.GetNumberOfPoints(), 2)), deep=1)
v.SetName("TwoComponents")
out.GetPointData().AddArray(v)
"""
refused(IntensityFeatures(Input=broken, IntensityArray="Infinite"), "is not finite at voxel 77")
refused(IntensityFeatures(Input=broken, IntensityArray="TwoComponents"), "has 2 components")
# range: values near 1e30 give finite features; a double array beyond float's
# range is refused before it would become infinite in the float copy; derivatives beyond float's
# range (a spacing of 1e-10) are refused naming the feature and a factor that is accepted
ranged = ProgrammableFilter(Input=scene)
ranged.Script = """
import builtins

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
v = vtk_to_numpy(self.GetInput().GetPointData().GetArray("Intensity")).astype(np.float64)
for name, values in (("Huge", (v * 1.9e30).astype(np.float32)), ("Beyond", v * 1e300)):
    a = numpy_to_vtk(values, deep=1)
    a.SetName(name)
    out.GetPointData().AddArray(a)
"""
for method, names in [("Tzeng11", tzeng_names), ("Kniss3", kniss_names)]:
    h = servermanager.Fetch(IntensityFeatures(Input=ranged, IntensityArray="Huge", Method=method))
    T.check(builtins.all(np.isfinite(vtk_to_numpy(h.GetPointData().GetArray(n))).all() for n in names), "%s features of values near 1e30" % method)
refused(IntensityFeatures(Input=ranged, IntensityArray="Beyond"), "The IntensityArray array 'Beyond' reaches",
        "beyond the largest float (3.4e+38) Intensity Features computes in: multiply it by 1e-")
fine = SyntheticScene(Scene="Tubes", Dimensions=dims, NoiseLevel=0.3, Spacing=[1e-10, 1e-10, 1e-10])
scaled = Calculator(Input=fine, ResultArrayName="Scaled", ResultArrayType="Float", Function="Intensity*1.9e30")
catcher = T.ErrorCatcher()
IntensityFeatures(Input=scaled, IntensityArray="Scaled").UpdatePipeline()
text = catcher.text()
catcher.restore()
T.check("Tzeng11_GradientMagnitude reaches" in text and "Multiply the intensities (IntensityArray) by " in text,
        "expected the gradient's range in the error, got %r" % text)
factor = text.split("Multiply the intensities (IntensityArray) by ")[1].split()[0]
scaled.Function = "Intensity*1.9e30*%s" % factor
h = servermanager.Fetch(IntensityFeatures(Input=scaled, IntensityArray="Scaled"))
T.check(np.isfinite(vtk_to_numpy(h.GetPointData().GetArray("Tzeng11_GradientMagnitude"))).all(),
        "the proposed factor %s must give finite features" % factor)

# a refused filter upstream of a Probabilistic Volume being shown: forgetting the refused
# request's extent walked every consumer downstream, and ParaView leaves a replaced
# representation's executive in that list (a crash in the view's render, the fuzz harness's
# render kind, seed 11); only the direct consumers (the post filter) are visited now
import sparsevr_volume
refused_features = IntensityFeatures(Input=scene, IntensityArray="Nope")
classified = ForestClassifier(Input=refused_features, Seeds=SeedsFromLabels(Input=scene), NumberOfTrees=2)
catcher = T.ErrorCatcher()
view = CreateView("RenderView")
view.ViewSize = [64, 64]
sparsevr_volume.show(classified, view)
view.StillRender()
Delete(view)
del view
refused_features.Method = "Kniss3"
classified.UpdatePipeline()
text = catcher.text()
catcher.restore()
T.check("'Nope'" in text, "expected a refusal naming the missing array 'Nope', got %r" % text)

print("Intensity Features: arrays, values, sub-extents and bad input checked")
