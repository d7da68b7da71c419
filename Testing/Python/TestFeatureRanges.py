"""Every array a SparseVR filter adds carries its range and finite range in VTK's range cache,
equal to the array's true minimum and maximum: ParaView gathers the range of every array of a
filter's output before the next filter can be added (its array lists), and VTK 9.2's own pass
is serial (5.7 s for the 80 arrays of a 2-million-voxel volume on this project's machine,
against 0.01 s with the cache). Filter Bank Features, Hierarchical CSC Features (with Position
arrays), both Intensity Features methods and the Forest Classifier's outputs; the arrays passed
through keep theirs."""

from paraview.simple import *

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkAbstractArray, vtkDataArray

import sparsevr_testing as T

T.load_plugin(globals())

# Each filter is made only once the one before it has been checked: a proxy added downstream
# makes ParaView gather its input's data information, which computes (and caches) the ranges
# itself, and the test would then not see whether the filter did.
scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[20, 18, 16], NoiseLevel=0.3)
seeds = SeedsFromLabels(Input=scene, NumberOfSlices=3)
seeds.UpdatePipeline()


def cached(array, key):
    components = array.GetInformation().Get(key)
    if components is None or components.GetNumberOfInformationObjects() != 1:
        return None
    return components.GetInformationObject(0).Get(vtkDataArray.COMPONENT_RANGE())


def check_added(proxy, upstream, prefixes):
    proxy.UpdatePipeline()
    data = proxy.GetClientSideObject().GetOutputDataObject(0)
    before = set()
    if upstream is not None:
        up = upstream.GetClientSideObject().GetOutputDataObject(0).GetPointData()
        before = {up.GetArrayName(i) for i in range(up.GetNumberOfArrays())}
    pd = data.GetPointData()
    added = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays()) if pd.GetArrayName(i) not in before]
    T.check(added and all(name.startswith(prefixes) for name in added), "%s added %s" % (proxy.GetXMLName(), added))
    for name in added:
        array = pd.GetArray(name)
        values = vtk_to_numpy(array).astype(np.float64)
        truth = (values.min(), values.max())
        for key in (vtkAbstractArray.PER_COMPONENT(), vtkAbstractArray.PER_FINITE_COMPONENT()):
            r = cached(array, key)
            T.check(r is not None, "%s: %s has no cached %s" % (proxy.GetXMLName(), name, key.GetName()))
            T.check(tuple(r) == truth, "%s: %s cached %s %s, true range %s" % (proxy.GetXMLName(), name, key.GetName(), r, truth))
        # the cache is what VTK answers with (it is newer than the array)
        T.check(tuple(array.GetRange(0)) == truth, "%s: %s GetRange %s, true %s" % (proxy.GetXMLName(), name, array.GetRange(0), truth))
    return added


bank = FilterBankFeatures(Input=scene, Scales=[0.7, 1.6])
check_added(bank, scene, ("FB_",))
csc = HierarchicalCSCFeatures(Input=bank, Levels=2, AtomsPerLevel=4, FilterSizes=[5, 7], LearningIterations=2,
                              CodingIterations=2)
added = check_added(csc, bank, ("CSC_", "Position_"))
T.check(any(n.startswith("Position_") for n in added), "CSC appends the Position arrays by default: %s" % added)
forest = ForestClassifier(Input=csc, Seeds=seeds, NumberOfTrees=5)
check_added(forest, csc, ("Probability_", "Label", "Confidence", "Uncertainty"))
tzeng = IntensityFeatures(Input=scene)
check_added(tzeng, scene, ("Tzeng11_", "Position_"))
kniss = IntensityFeatures(Input=scene, Method="Kniss3")
check_added(kniss, scene, ("Kniss3_",))
# a passed-through array keeps its own cache: the bank's arrays in the CSC output are the same objects
bank_array = bank.GetClientSideObject().GetOutputDataObject(0).GetPointData().GetArray("FB_Gaussian_0.7")
csc_array = csc.GetClientSideObject().GetOutputDataObject(0).GetPointData().GetArray("FB_Gaussian_0.7")
T.check(bank_array is not None and csc_array is not None and cached(csc_array, vtkAbstractArray.PER_COMPONENT()) is not None,
        "FB_Gaussian_0.7 passed through with its range")
print("Feature ranges: every added array carries its true range in VTK's cache")
