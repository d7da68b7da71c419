"""Filter Bank Features in pvbatch: documented properties and defaults; the documented arrays
(names, float, marked as features, the input's arrays passed through unmarked, the input left
untouched); values equal to scipy.ndimage's with the reference pipeline's definitions; family
selection; a piece request (the filter reads only its ghost layers and computes only the
requested extent, equal to the same voxels of the whole); a working abort; bad input refused with
messages that name the value and what would work; and the Forest Classifier training on the
arrays by default."""

from paraview.simple import *
from paraview import servermanager

import builtins
import os

import numpy as np
from scipy import ndimage as ndi
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkDataObject

import sparsevr_testing as T

T.load_plugin(globals())

# documentation and defaults
proxy = servermanager.ProxyManager().NewProxy("filters", "FilterBankFeatures")
T.check(proxy is not None and len(proxy.GetDocumentation().GetDescription() or "") > 200, "undocumented proxy")
it = proxy.NewPropertyIterator()
it.Begin()
while not it.IsAtEnd():
    prop = it.GetProperty()
    if not prop.GetInformationOnly() and prop.GetPanelVisibility() != "never":
        doc = prop.GetDocumentation()
        T.check(doc is not None and len(doc.GetDescription().strip()) > 20, "property %s is undocumented" % it.GetKey())
    it.Next()

families = ["GaussianSmoothing", "LaplacianOfGaussian", "GradientMagnitude", "DifferenceOfGaussians",
            "StructureTensorEigenvalues", "HessianEigenvalues"]
array_family = {"GaussianSmoothing": "Gaussian", "LaplacianOfGaussian": "LaplacianOfGaussian",
                "GradientMagnitude": "GradientMagnitude", "DifferenceOfGaussians": "DifferenceOfGaussians",
                "StructureTensorEigenvalues": "StructureTensorEigenvalues", "HessianEigenvalues": "HessianEigenvalues"}


def scale_name(s):
    return ("%.3f" % s).rstrip("0").rstrip(".")


def expected_names(scales, on=families):
    names = []
    for s in scales:
        for f in families:
            if f not in on:
                continue
            base = "FB_%s_%s" % (array_family[f], scale_name(s))
            names += [base + "_%d" % k for k in range(3)] if f.endswith("Eigenvalues") else [base]
    return names


dims = [28, 24, 22]
scene = SyntheticScene(Scene="Tubes", Dimensions=dims, NoiseLevel=0.3, Spacing=[1.0, 1.0, 2.0])
bank = FilterBankFeatures(Input=scene, Scales=[0.7, 1.6, 3.5])
scene.UpdatePipeline()  # the array domain picks the default from the input's arrays
defaults = FilterBankFeatures(Input=scene)
T.check(defaults.Scalars == "Intensity", "default Scalars %r" % defaults.Scalars)
T.check(list(defaults.Scales) == [0.7, 1.0, 1.6, 3.5, 5.0], "default Scales %s" % list(defaults.Scales))
T.check(defaults.ScaleUnits == "Voxels", "default ScaleUnits %r" % defaults.ScaleUnits)
for f in families:
    T.check(defaults.GetPropertyValue(f) == 1, "%s must be on by default" % f)
Delete(defaults)

bank.UpdatePipeline()
names = expected_names([0.7, 1.6, 3.5])
T.check(len(names) == 30, "10 arrays per scale")
info = bank.GetDataInformation().DataInformation
for name in names:
    ai = info.GetArrayInformation(name, vtkDataObject.POINT)
    T.check(ai is not None and ai.HasInformationKey("vtkSparseVRKeys", "FEATURE_ARRAY"),
            "%s missing or not marked as a feature" % name)
for name in ["Intensity", "TrueLabel"]:
    ai = info.GetArrayInformation(name, vtkDataObject.POINT)
    T.check(ai is not None and not ai.HasInformationKey("vtkSparseVRKeys", "FEATURE_ARRAY"),
            "%s must pass through unmarked" % name)
others = sorted(set(bank.PointData.keys()) - set(names) - {"Intensity", "TrueLabel"})
T.check(others == [], "unexpected arrays %s" % others)

out = servermanager.Fetch(bank)
seconds = out.GetFieldData().GetArray("FilterBankSeconds")
T.check(seconds is not None and 0.0 < seconds.GetValue(0) < 60.0, "FilterBankSeconds")
source = servermanager.Fetch(scene)
T.check(source.GetPointData().GetNumberOfArrays() == 2 and source.GetFieldData().GetArray("FilterBankSeconds") is None,
        "the input must not be modified")


# (not "volume": a Programmable Filter script star-imports numpy_interface.algorithms into this namespace)
def as_volume(data, name):
    a = vtk_to_numpy(data.GetPointData().GetArray(name))
    T.check(a.dtype == np.float32, "%s is not float" % name)
    return a.reshape(tuple(reversed([e[1] - e[0] + 1 for e in zip(data.GetExtent()[::2], data.GetExtent()[1::2])])))


# values: scipy.ndimage with the reference pipeline's definitions (arrays are z, y, x)
v = as_volume(out, "Intensity")


def eigenvalues(m):
    return np.moveaxis(np.linalg.eigvalsh(np.moveaxis(m.astype(np.float64), (0, 1), (-2, -1))), -1, 0)


reference = {}
for s in [0.7, 1.6, 3.5]:
    n = scale_name(s)
    g = ndi.gaussian_filter(v, s)
    reference["FB_Gaussian_" + n] = g
    reference["FB_LaplacianOfGaussian_" + n] = ndi.gaussian_laplace(v, s)
    reference["FB_GradientMagnitude_" + n] = ndi.gaussian_gradient_magnitude(v, s)
    reference["FB_DifferenceOfGaussians_" + n] = g - ndi.gaussian_filter(v, 0.66 * s)
    grads = [ndi.gaussian_filter(v, s, order=o) for o in ((1, 0, 0), (0, 1, 0), (0, 0, 1))]
    st = np.empty((3, 3) + v.shape, np.float32)
    hs = np.empty((3, 3) + v.shape, np.float32)
    for i in range(3):
        for j in range(i, 3):
            st[i, j] = st[j, i] = ndi.gaussian_filter(grads[i] * grads[j], 2 * s)
            o = [0, 0, 0]
            o[i] += 1
            o[j] += 1
            hs[i, j] = hs[j, i] = ndi.gaussian_filter(v, s, order=o)
    for family, tensor in (("StructureTensorEigenvalues", st), ("HessianEigenvalues", hs)):
        for k, e in enumerate(eigenvalues(tensor)):
            reference["FB_%s_%s_%d" % (family, n, k)] = e
for name in names:
    r = reference[name].astype(np.float64)
    span = r.max() - r.min()
    d = np.abs(as_volume(out, name) - r).max() / span
    T.check(d < 1e-5, "%s differs from scipy.ndimage by %.2e of its range" % (name, d))

# family selection and scale formatting
only = FilterBankFeatures(Input=scene, Scales=[1.25, 2], GaussianSmoothing=0, LaplacianOfGaussian=0,
                          GradientMagnitude=0, DifferenceOfGaussians=0, StructureTensorEigenvalues=0)
only.UpdatePipeline()
got = sorted(n for n in only.PointData.keys() if n.startswith("FB_"))
T.check(got == sorted(expected_names([1.25, 2.0], ["HessianEigenvalues"])), "family selection gives %s" % got)

# scales in units of the smallest spacing: z (spacing 2) is smoothed over half as many voxels
aniso = FilterBankFeatures(Input=scene, Scales=[3.0], ScaleUnits="Smallest Spacing",
                           LaplacianOfGaussian=0, GradientMagnitude=0, DifferenceOfGaussians=0,
                           StructureTensorEigenvalues=0, HessianEigenvalues=0)
g = as_volume(servermanager.Fetch(aniso), "FB_Gaussian_3")
expected = ndi.gaussian_filter(v, [1.5, 3.0, 3.0])
T.check(np.abs(g - expected).max() < 1e-5 * (expected.max() - expected.min()), "Smallest Spacing scales")

def refused(proxy, *expected):
    with T.ErrorCatcher() as catcher:
        proxy.UpdatePipeline()
        text = catcher.text()
    for e in expected:
        T.check(e in text, "expected %r in the error, got %r" % (e, text))


# Smallest Spacing on a spacing that is not positive: refused naming the spacing,
# and the remedy it proposes (ScaleUnits Voxels) is accepted
for bad in ([1.0, 1.0, 0.0], [1.0, -1.0, 2.0]):
    unspaced = ProgrammableFilter(Input=scene)
    unspaced.RequestInformationScript = """
from vtkmodules.vtkCommonDataModel import vtkDataObject
self.GetOutputInformation(0).Set(vtkDataObject.SPACING(), %r, %r, %r)
""" % tuple(bad)
    unspaced.Script = """
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
out.SetSpacing(%r, %r, %r)
""" % tuple(bad)
    spaced = FilterBankFeatures(Input=unspaced, Scales=[1.0], ScaleUnits="Smallest Spacing")
    refused(spaced, "ScaleUnits Smallest Spacing needs a positive spacing on every axis, and this volume's spacing is "
            "%g %g %g" % tuple(bad), "or use ScaleUnits Voxels")
    spaced.ScaleUnits = "Voxels"
    with T.ErrorCatcher() as catcher:
        T.check(servermanager.Fetch(spaced).GetPointData().GetArray("FB_Gaussian_1") is not None and catcher.text() == "",
                "ScaleUnits Voxels, the remedy proposed, must be accepted on spacing %s: %r" % (bad, catcher.text()))

# a piece: a downstream filter asks for a sub-extent; the filter must read only the piece plus its
# ghost layers (recorded upstream) and return exactly the piece, equal to the whole's voxels
recorder = ProgrammableFilter(Input=scene)
recorder.Script = """
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
import vtk
e = vtk.vtkIntArray()
e.SetName("ComputedExtent")
for x in self.GetInput().GetExtent():
    e.InsertNextValue(x)
out.GetFieldData().AddArray(e)
# arrays of other types and component counts, valued by the global voxel index, to be passed through
import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk
x0, x1, y0, y1, z0, z1 = self.GetInput().GetExtent()
k, j, i = numpy.meshgrid(numpy.arange(z0, z1 + 1), numpy.arange(y0, y1 + 1), numpy.arange(x0, x1 + 1), indexing="ij")
position = numpy_to_vtk(numpy.stack([i.ravel(), j.ravel(), k.ravel()], axis=1).astype(numpy.float64), deep=1)
position.SetName("Position")
position.SetComponentName(2, "depth")
out.GetPointData().AddArray(position)
mask = numpy_to_vtk(((i + 2 * j + 3 * k) % 251).ravel().astype(numpy.uint8), deep=1)
mask.SetName("Mask")
out.GetPointData().AddArray(mask)
"""
piece_bank = FilterBankFeatures(Input=recorder, Scales=[0.7, 1.6])
voi = [3, 15, 4, 9, 10, 12]
requester = ProgrammableFilter(Input=piece_bank)
requester.RequestUpdateExtentScript = """
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
self.GetInputInformation(0, 0).Set(sddp.UPDATE_EXTENT(), %s, 6)
""" % (voi,)
requester.Script = """
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
"""
piece = servermanager.Fetch(requester)
T.check(list(piece.GetExtent()) == voi, "the piece's extent is %s, requested %s" % (piece.GetExtent(), voi))
computed = list(vtk_to_numpy(piece.GetFieldData().GetArray("ComputedExtent")))
# ghost layers of sigma 1.6: radius 6 + the tensor's outer radius 13 = 19, clipped to the volume
ghost = 19
expected_extent = []
for a in range(3):  # (a Programmable Filter script imports numpy_interface.algorithms, whose max and min shadow the builtins here)
    expected_extent += [builtins.max(0, voi[2 * a] - ghost), builtins.min(dims[a] - 1, voi[2 * a + 1] + ghost)]
T.check(computed == expected_extent, "upstream computed %s, expected the piece plus ghost layers %s"
        % (computed, expected_extent))
sl = (slice(voi[4], voi[5] + 1), slice(voi[2], voi[3] + 1), slice(voi[0], voi[1] + 1))
for name in expected_names([0.7, 1.6]):
    T.check(np.array_equal(as_volume(piece, name), as_volume(out, name)[sl]),
            "%s of the piece differs from the whole volume's" % name)
# the input's arrays are passed through cropped to the piece: values, types, components, their
# names and the active scalars as VTK's Crop leaves them (the filter crops them a row at a time)
recorded = servermanager.Fetch(recorder)
for name in ["Intensity", "TrueLabel", "Position", "Mask"]:
    mine, theirs = piece.GetPointData().GetArray(name), recorded.GetPointData().GetArray(name)
    T.check(mine is not None and mine.GetDataType() == theirs.GetDataType()
            and mine.GetNumberOfComponents() == theirs.GetNumberOfComponents(),
            "%s passed through as %s, its input is %s" % (name, mine and mine.GetDataTypeAsString(),
                                                          theirs.GetDataTypeAsString()))
    c = theirs.GetNumberOfComponents()
    whole_values = vtk_to_numpy(theirs).reshape(tuple(reversed(dims)) + ((c,) if c > 1 else ()))
    T.check(np.array_equal(vtk_to_numpy(mine), whole_values[sl].reshape(vtk_to_numpy(mine).shape)),
            "%s of the piece differs from its input's voxels" % name)
T.check(piece.GetPointData().GetArray("Position").GetComponentName(2) == "depth", "a component name was lost")
T.check(piece.GetPointData().GetScalars() is not None
        and piece.GetPointData().GetScalars().GetName() == recorded.GetPointData().GetScalars().GetName(),
        "the active scalars were not kept")
subset = servermanager.Fetch(ExtractSubset(Input=bank, VOI=[0, 5, 20, 23, 0, 21]))
T.check(np.array_equal(as_volume(subset, "FB_HessianEigenvalues_3.5_0"),
                       as_volume(out, "FB_HessianEigenvalues_3.5_0")[:, 20:24, 0:6]), "Extract Subset at a corner")

# features on demand: an Extract Subset of one z slice gets only that slice
# computed, from the slice plus its halo (ghost layers of 0.7 and 1.6: 19 voxels), as the field
# data counts say, and its features are the whole volume's at those voxels, bit for bit
tall_dims = [20, 16, 80]
tall = SyntheticScene(Scene="Tubes", Dimensions=tall_dims, NoiseLevel=0.3)
tall_bank = FilterBankFeatures(Input=tall, Scales=[0.7, 1.6])
one_slice = servermanager.Fetch(ExtractSubset(Input=tall_bank, VOI=[0, 19, 0, 15, 40, 40]))
plane_voxels = tall_dims[0] * tall_dims[1]
T.check(list(T.field_array(one_slice, "FilterBankComputedVoxels")) == [plane_voxels],
        "one slice computed %s voxels, expected %d" % (T.field_array(one_slice, "FilterBankComputedVoxels"), plane_voxels))
T.check(list(T.field_array(one_slice, "FilterBankReadVoxels")) == [plane_voxels * (2 * ghost + 1)],
        "one slice read %s voxels, expected the slice and %d slices either side: %d"
        % (T.field_array(one_slice, "FilterBankReadVoxels"), ghost, plane_voxels * (2 * ghost + 1)))
tall_whole = servermanager.Fetch(tall_bank)
T.check(list(T.field_array(tall_whole, "FilterBankComputedVoxels")) == [plane_voxels * tall_dims[2]],
        "the whole volume computed %s voxels" % T.field_array(tall_whole, "FilterBankComputedVoxels"))
for name in expected_names([0.7, 1.6]):
    T.check(np.array_equal(as_volume(one_slice, name), as_volume(tall_whole, name)[40:41]),
            "%s of slice 40 differs from the whole volume's" % name)
# a request outside the whole extent is refused, naming both extents (VTK's executive does it,
# before the filter runs)
with T.ErrorCatcher() as catcher:
    T.check(tall_bank.GetClientSideObject().UpdateExtent([0, 5, 0, 5, 70, 90]) == 0, "an outside request must fail")
    text = catcher.text()
T.check("on algorithm vtkFilterBankFeatures" in text and "is 0 5 0 5 70 90, which is outside the whole extent 0 19 0 15 0 79"
        in text, "outside request: %r" % text)
# the memory guard applies to the request: one slice of a 512^3 volume is computed under a budget
# that the whole volume's 10 arrays (5 GiB) exceed
os.environ["SPARSEVR_MEMORY_LIMIT"] = "1500000000"
large = SyntheticScene(Scene="Tubes", Dimensions=[512, 512, 512], NoiseLevel=0.3)
large_bank = FilterBankFeatures(Input=large, Scales=[0.7])
with T.ErrorCatcher() as catcher:
    large_slice = servermanager.Fetch(ExtractSubset(Input=large_bank, VOI=[0, 511, 0, 511, 256, 256]))
    text = catcher.text()
T.check(text == "" and list(T.field_array(large_slice, "FilterBankComputedVoxels")) == [512 * 512],
        "one slice of 512^3 under a 1.5 GB budget: %r, computed %s" % (text, T.field_array(large_slice, "FilterBankComputedVoxels")))
# the whole of a volume that does not fit is refused with the remedies that work, one z slice
# through Extract Subset among them (512 x 512 x 64 under a 300 MB budget: 670 MB of arrays)
os.environ["SPARSEVR_MEMORY_LIMIT"] = "300000000"
slab = SyntheticScene(Scene="Tubes", Dimensions=[512, 512, 64], NoiseLevel=0.3)
slab_bank = FilterBankFeatures(Input=slab, Scales=[0.7])
refused(slab_bank, "Filter Bank Features needs about ", "for this 512x512x64 extent", "Use fewer Scales or feature families",
        "or ask for less of it: an Extract Subset after this filter computes only the extent it asks for (one z slice, "
        "512x512x1, needs about ",
        "To classify all of it, let a Forest Classifier ask for it: directly after this filter it asks for z-slabs that "
        "fit (StreamVoxels 0); Hierarchical CSC Features asks for the whole extent, so put it before this filter (volume, "
        "Hierarchical CSC Features, Filter Bank Features, Forest Classifier).")
with T.ErrorCatcher() as catcher:
    slab_slice = servermanager.Fetch(ExtractSubset(Input=slab_bank, VOI=[0, 511, 0, 511, 32, 32]))
    text = catcher.text()
T.check(text == "" and list(T.field_array(slab_slice, "FilterBankComputedVoxels")) == [512 * 512],
        "the remedy proposed, one slice through Extract Subset, must be accepted: %r" % text)
del os.environ["SPARSEVR_MEMORY_LIMIT"]
for proxy in (slab_bank, slab, large_bank, large):
    Delete(proxy)

# abort: an empty output and no error; the next update computes again
aborting = FilterBankFeatures(Input=scene, Scales=[0.7, 1.6, 3.5])
algorithm = aborting.GetClientSideObject()
observer = algorithm.AddObserver("ProgressEvent",
                                 lambda o, e: o.SetAbortExecute(1) if o.GetProgress() > 0.3 else None)
with T.ErrorCatcher() as catcher:
    aborting.UpdatePipeline()
    T.check(catcher.text() == "", "abort printed %r" % catcher.text())
T.check(servermanager.Fetch(aborting).GetNumberOfPoints() == 0, "an aborted run must leave an empty output")
algorithm.RemoveObserver(observer)
aborting.Scales = [0.7, 1.6, 3.6]
aborting.UpdatePipeline()
T.check(servermanager.Fetch(aborting).GetPointData().GetArray("FB_Gaussian_3.6") is not None, "run after an abort")


# the named array is missing: an error naming the arrays present, never another array (TrueLabel
# is there, but holds labels: it is never offered in its place)
no_intensity = PassArrays(Input=scene, PointDataArrays=["TrueLabel"])
missing = FilterBankFeatures(Input=no_intensity, Scalars="Intensity")
T.check(missing.Scalars == "Intensity", "Scalars must stay Intensity, got %r" % missing.Scalars)
refused(missing, "The input has no array 'Intensity' (Scalars). Its point arrays: TrueLabel",
        "TrueLabel holds labels, seeds or classifier results, never used as data unless Scalars names them")
broken = ProgrammableFilter(Input=scene)
broken.Script = """
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
values = np.zeros(out.GetNumberOfPoints(), dtype=np.float64)
values[77] = np.nan
a = numpy_to_vtk(values, deep=1)
a.SetName("WithNaN")
out.GetPointData().AddArray(a)
v = numpy_to_vtk(np.zeros((out.GetNumberOfPoints(), 2)), deep=1)
v.SetName("TwoComponents")
out.GetPointData().AddArray(v)
c = numpy_to_vtk(np.zeros(out.GetNumberOfCells()), deep=1)
c.SetName("CellOnly")
out.GetCellData().AddArray(c)
"""
refused(FilterBankFeatures(Input=broken, Scalars="WithNaN"), "is nan at voxel 77 (i, j, k = 21, 2, 0)")
refused(FilterBankFeatures(Input=broken, Scalars="TwoComponents"), "'TwoComponents' (Scalars) has 2 components",
        "Point arrays that would work: Intensity, WithNaN")
refused(FilterBankFeatures(Input=broken, Scalars="CellOnly"), "'CellOnly' (Scalars) is cell data",
        "Cell Data to Point Data")
refused(FilterBankFeatures(Input=scene, Scales=[1, 0]), "Scale 0 (entry 2 of Scales) is not a positive number")
refused(FilterBankFeatures(Input=scene, Scales=[0.5]), "Scale 0.5 is below 0.7")
# thin volumes: a scale whose Gaussian is longer than an axis is computed per
# slice across it, with a warning; the features are scipy's of each slice alone (2D)
with T.ErrorCatcher() as catcher:
    per_slice = servermanager.Fetch(FilterBankFeatures(Input=scene, Scales=[6]))
    warning = catcher.text()
T.check("At scale 6 the Gaussian (4 sigma) reaches further than Z has voxels (22): across Z that scale's features "
        "are computed per slice (2D)" in warning and "ERR" not in warning, "thin-axis warning: %r" % warning)
for name, f in (("FB_Gaussian_6", lambda p: ndi.gaussian_filter(p, 6)),
                ("FB_LaplacianOfGaussian_6", lambda p: ndi.gaussian_laplace(p, 6)),
                ("FB_GradientMagnitude_6", lambda p: ndi.gaussian_gradient_magnitude(p, 6)),
                ("FB_DifferenceOfGaussians_6", lambda p: ndi.gaussian_filter(p, 6) - ndi.gaussian_filter(p, 0.66 * 6))):
    r = np.stack([f(p.astype(np.float64)) for p in v])
    d = np.abs(as_volume(per_slice, name) - r).max() / (r.max() - r.min())
    T.check(d < 1e-5, "%s differs from scipy's per-slice 2D features by %.2e of its range" % (name, d))
# 512 x 512 x 2 with the defaults is accepted (every scale per slice); every
# remedy a refusal proposes is accepted
two = SyntheticScene(Scene="Tubes", Dimensions=[512, 512, 2], NoiseLevel=0.3)
with T.ErrorCatcher() as catcher:
    thin = servermanager.Fetch(FilterBankFeatures(Input=two))
    warning = catcher.text()
T.check(thin.GetPointData().GetArray("FB_HessianEigenvalues_5_2") is not None and "ERR" not in warning
        and "At scales 0.7, 1, 1.6, 3.5 and 5" in warning, "512x512x2 with the defaults: %r" % warning)
tiny = SyntheticScene(Scene="Tubes", Dimensions=[3, 3, 2])
with T.ErrorCatcher() as catcher:
    FilterBankFeatures(Input=tiny).UpdatePipeline()
    text = catcher.text()
T.check("Scale 0.7 is too large for this volume" not in text and "Scale 1 is too large for this volume: its Gaussian "
        "reaches 4 voxels (4 sigma) along X, which has only 3, and further along the other axes, so it would filter "
        "none. Scales below 0.875 fit X." in text, "3x3x2 with the defaults: %r" % text)
with T.ErrorCatcher() as catcher:
    remedied = servermanager.Fetch(FilterBankFeatures(Input=tiny, Scales=[0.7, 0.874]))
    text = catcher.text()
T.check(remedied.GetPointData().GetArray("FB_Gaussian_0.874") is not None and "ERR" not in text,
        "the remedy (scales below 0.875) must be accepted: %r" % text)
refused(FilterBankFeatures(Input=scene, Scales=[1, 1.0001]), "are the same scale (1)")
refused(FilterBankFeatures(Input=scene, GaussianSmoothing=0, LaplacianOfGaussian=0, GradientMagnitude=0,
                           DifferenceOfGaussians=0, StructureTensorEigenvalues=0, HessianEigenvalues=0),
        "every feature family turned off")
# range: the scene times 2^100 (up to about 1e30; exact in float) gives the
# features times 2^100 bit for bit, where they were infinite before; the structure tensor (about
# 1e60) does not fit a float and is refused by name, with remedies that are accepted; a double
# array beyond float's range is refused before it would become infinite in the float copy
ranged = ProgrammableFilter(Input=scene)
ranged.Script = """
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
v = vtk_to_numpy(self.GetInput().GetPointData().GetArray("Intensity"))
for name, values in (("Huge", np.ldexp(v, 100).astype(np.float32)), ("Remedied", (np.ldexp(v, 100) * FACTOR).astype(np.float32)),
                     ("Beyond", v.astype(np.float64) * 1e300)):
    a = numpy_to_vtk(values, deep=1)
    a.SetName(name)
    out.GetPointData().AddArray(a)
"""
ranged.Script = ranged.Script.replace("FACTOR", "1.0")
no_tensor = dict(Scales=[0.7, 1.6, 3.5], StructureTensorEigenvalues=0)
huge = servermanager.Fetch(FilterBankFeatures(Input=ranged, Scalars="Huge", **no_tensor))
for name in expected_names([0.7, 1.6, 3.5], [f for f in families if f != "StructureTensorEigenvalues"]):
    T.check(np.array_equal(as_volume(huge, name), np.ldexp(as_volume(out, name), 100)),
            "%s of the input times 2^100 is not the features times 2^100" % name)
with T.ErrorCatcher() as catcher:
    FilterBankFeatures(Input=ranged, Scalars="Huge", Scales=[0.7, 1.6, 3.5]).UpdatePipeline()
    range_error = catcher.text()
for e in ["FB_StructureTensorEigenvalues_", "reaches", "beyond the largest float (3.4e+38) a feature array holds",
          "Turn off StructureTensorEigenvalues, or multiply the Scalars by "]:
    T.check(e in range_error, "expected %r in the error, got %r" % (e, range_error))
factor = float(range_error.split("multiply the Scalars by ")[1].split()[0])
ranged.Script = ranged.Script.replace("* 1.0)", "* %r)" % factor)
remedied = servermanager.Fetch(FilterBankFeatures(Input=ranged, Scalars="Remedied", Scales=[0.7, 1.6, 3.5]))
T.check(builtins.all(np.isfinite(as_volume(remedied, n)).all() for n in expected_names([0.7, 1.6, 3.5])),
        "the proposed factor %g must give finite features" % factor)
refused(FilterBankFeatures(Input=ranged, Scalars="Beyond", **no_tensor), "The Scalars array 'Beyond' reaches",
        "beyond the largest float (3.4e+38) the filter bank computes in: multiply it by 1e-")

# memory guard: 5000 scales x 10 arrays of this volume would need tens of GiB; refused before
# allocating, naming the estimate
many = [round(0.7 + 0.001 * i, 3) for i in range(5000)]
big = SyntheticScene(Scene="Tubes", Dimensions=[64, 64, 64])
refused(FilterBankFeatures(Input=big, Scales=many), "Filter Bank Features needs about 4", "GiB for this 64x64x64 extent",
        "for the 50000 feature arrays", "Use fewer Scales or feature families")

# the Forest Classifier trains on the bank by default (the noisy spiral: smoothing is what
# separates it; Tzeng11's features give 0.03 on this volume)
spiral = SyntheticScene(Scene="NoisySpiral", Dimensions=[40, 40, 40], NoiseLevel=0.6)
features = FilterBankFeatures(Input=spiral, Scales=[0.7, 1.6, 3.5])
seeds = SeedsFromLabels(Input=spiral)
forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=30)
accuracy = ClassificationAccuracy(Input=forest)
forest.UpdatePipeline()
trained = servermanager.Fetch(forest)
T.check(T.field_array(trained, "FeatureNames") == sorted(expected_names([0.7, 1.6, 3.5])),
        "the forest's features are %s" % T.field_array(trained, "FeatureNames")[:5])
dice = servermanager.Fetch(accuracy).GetFieldData().GetArray("MeanDice").GetValue(0)
# measured with forest RandomSeed 0..7 (30 trees): 0.640, 0.701, 0.761, 0.756, 0.720, 0.694, 0.706, 0.690
T.check(dice > 0.6, "mean Dice %.3f with the filter bank on the noisy spiral (measured 0.640 with RandomSeed 0, "
        "0.64-0.76 with seeds 0-7)" % dice)
print("Filter Bank Features: arrays, values, pieces, abort, bad input and the forest checked (spiral Dice %.3f)" % dice)
