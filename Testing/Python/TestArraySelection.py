"""Array properties never pick a label, seed, truth or classifier array by default, keep an array
named by the user, and refuse a named array that does not fit with the arrays that would work.
Before, a 3-component or cell-data Intensity next to TrueLabel made CSC and Intensity Features
code TrueLabel silently (even with Scalars="Intensity" given), and f.Scalars read 'TrueLabel'."""

import numpy as np
from paraview import servermanager
from paraview.simple import *
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

import sparsevr_testing as T

T.load_plugin(globals())
catcher = T.ErrorCatcher()
rng = np.random.default_rng(3)
n = 12


def volume(point=None, cell=None, active=None):
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    for name, values in (point or {}).items():
        a = numpy_to_vtk(values, deep=1)
        a.SetName(name)
        image.GetPointData().AddArray(a)
    for name, values in (cell or {}).items():
        a = numpy_to_vtk(values, deep=1)
        a.SetName(name)
        image.GetCellData().AddArray(a)
    if active:
        image.GetPointData().SetActiveScalars(active)
    source = PVTrivialProducer()
    source.GetClientSideObject().SetOutput(image)
    source.UpdatePipeline()  # as in the GUI, where the input has run before a filter is added
    return source


truth = (rng.integers(1, 4, n ** 3) * 100).astype(np.int32)  # distinctive values
intensity = rng.normal(size=n ** 3)
small = dict(Levels=1, AtomsPerLevel=2, FilterSizes=[3], LearningIterations=1, CodingIterations=1)


def refused(make, *fragments):
    catcher.clear()
    proxy = make()
    proxy.UpdatePipeline()
    text = catcher.text()
    for f in fragments:
        T.check(f in text, "expected %r in the error, got:\n%s" % (f, text))
    out = servermanager.Fetch(proxy)
    pd = out.GetPointData() if out.IsA("vtkDataSet") else None
    names = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())] if pd else []
    T.check(not [a for a in names if a.startswith(("CSC_", "Tzeng11_", "Kniss3_"))], "features output: %s" % names)
    return proxy


# 1. a 3-component Intensity beside TrueLabel: named or not, nothing codes TrueLabel
vector = volume({"Intensity": np.stack([intensity] * 3, axis=1), "TrueLabel": truth}, active="Intensity")
for given in ({"Scalars": "Intensity"}, {}):
    csc = refused(lambda: HierarchicalCSCFeatures(Input=vector, **dict(small, **given)),
                  "'Intensity' (Scalars) has 3 components", "mag(Intensity)",
                  "TrueLabel holds labels, seeds or classifier results, never used as data unless Scalars names them")
    T.check(csc.Scalars != "TrueLabel", "Scalars reads back %r" % csc.Scalars)
for given in ({"IntensityArray": "Intensity"}, {}):
    feats = refused(lambda: IntensityFeatures(Input=vector, **given), "'Intensity' (IntensityArray) has 3 components")
    T.check(feats.IntensityArray != "TrueLabel", "IntensityArray reads back %r" % feats.IntensityArray)

# 2. Intensity only as cell data: said so, with the filter that converts it
cells = volume({"TrueLabel": truth}, cell={"Intensity": rng.normal(size=(n - 1) ** 3)})
refused(lambda: HierarchicalCSCFeatures(Input=cells, Scalars="Intensity", **small),
        "'Intensity' (Scalars) is cell data", "Cell Data to Point Data")
refused(lambda: IntensityFeatures(Input=cells, IntensityArray="Intensity"), "is cell data", "Cell Data to Point Data")

# 3. only labels, and they are the active scalars: refused, not coded
labels_only = volume({"TrueLabel": truth}, active="TrueLabel")
csc = refused(lambda: HierarchicalCSCFeatures(Input=labels_only, **small),
              "the input's active point scalars, but those are 'TrueLabel'", "name it in Scalars to use it anyway")
T.check(csc.Scalars == "", "Scalars picked %r" % csc.Scalars)

# 4. the default is a data array even when a label array comes first and is active
other = volume({"TrueLabel": truth, "Density": intensity}, active="TrueLabel")
f = IntensityFeatures(Input=other)
T.check(f.IntensityArray == "Density", "default IntensityArray %r" % f.IntensityArray)
catcher.clear()
f.UpdatePipeline()
computed = T.point_array(f, "Tzeng11_Intensity")
T.check(np.allclose(computed, intensity.astype(np.float32)), "features not computed from Density")
T.check(not catcher.text(), catcher.text())
c = HierarchicalCSCFeatures(Input=other, **small)
T.check(c.Scalars == "Density", "default Scalars %r" % c.Scalars)

# 5. naming a label array explicitly is the user's choice, and is honoured
named = IntensityFeatures(Input=other, IntensityArray="TrueLabel")
named.UpdatePipeline()
T.check(np.array_equal(T.point_array(named, "Tzeng11_Intensity"), truth.astype(np.float32)), "named TrueLabel")

# 6. label properties keep their name: missing arrays are reported, never replaced
acc = refused(lambda: ClassificationAccuracy(Input=vector), "has no array 'Label' (PredictedArray)",
              "Its point arrays: Intensity (3 components), TrueLabel")
T.check(acc.PredictedArray == "Label" and acc.TrueArray == "TrueLabel", "accuracy arrays %s %s" %
        (acc.PredictedArray, acc.TrueArray))
painted = volume({"Intensity": intensity, "Segmentation": truth // 100})
sfl = refused(lambda: SeedsFromLabels(Input=painted), "has no array 'TrueLabel' (LabelArray)",
              "Point arrays that would work: Intensity, Segmentation")
T.check(sfl.LabelArray == "TrueLabel", "LabelArray %r" % sfl.LabelArray)
features = IntensityFeatures(Input=painted)
forest = refused(lambda: ForestClassifier(Input=features, Seeds=painted, NumberOfTrees=2),
                 "The Seeds input: The input has no array 'Seeds' (SeedArray)")
T.check(forest.SeedArray == "Seeds", "SeedArray %r" % forest.SeedArray)
catcher.restore()
print("array properties never default to labels and never fall back")
