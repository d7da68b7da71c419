"""Forest Classifier asked for less than the volume (the painting panel's overlay asks for one
slice through Extract Subset): it trains on every seed but predicts only the voxels asked for,
and they equal the whole volume's prediction there; the whole volume asked for next is predicted
in full from the same forest (not re-trained)."""

from paraview.simple import *

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import sparsevr_testing as T

T.load_plugin(globals())

N = 40
scene = SyntheticScene(Scene="Alphabet", Dimensions=[N, N, N], NoiseLevel=0.25)
features = IntensityFeatures(Input=scene, Method="Tzeng11")
seeds = SeedsFromLabels(Input=scene)
forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=10)
algorithm = forest.GetClientSideObject()


def output_of(algorithm):
    data = algorithm.GetOutputDataObject(0)
    fd = data.GetFieldData()
    value = lambda name: fd.GetArray(name).GetValue(0)
    recomputed = [fd.GetArray("Recomputed").GetValue(i) for i in range(3)]
    return data, value, recomputed


view = CreateRenderView()
Show(forest, view).Representation = "Outline"

for axis, voi in ((2, [0, N - 1, 0, N - 1, 17, 17]), (0, [9, 9, 0, N - 1, 0, N - 1])):
    forest.RandomSeed = axis + 1  # a new forest each round: nothing predicted yet
    subset = ExtractSubset(Input=forest, VOI=voi)
    subset.UpdatePipeline()
    data, value, recomputed = output_of(algorithm)
    T.check(list(data.GetExtent()) == voi,
            "the forest asked for the slice %s must predict only it; its output's extent is %s" % (voi, list(data.GetExtent())))
    T.check(recomputed[1:] == [1, 1], "trained and predicted: Recomputed %s" % recomputed)
    pd = data.GetPointData()
    probability = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays()) if pd.GetArrayName(i).startswith("Probability_")][-1]
    part = vtk_to_numpy(pd.GetArray(probability)).copy()
    part_label = vtk_to_numpy(data.GetPointData().GetArray("Label")).copy()
    T.check(part.size == N * N, "one slice's probabilities: %d values" % part.size)

    # the whole volume, as a view's representation asks (the proxy's UpdatePipeline would repeat
    # the last request, Extract Subset's)
    Render(view)
    data, value, recomputed = output_of(algorithm)
    T.check(list(data.GetExtent()) == [0, N - 1] * 3, "the whole volume next: extent %s" % list(data.GetExtent()))
    T.check(recomputed == [0, 0, 1], "the same forest predicts the whole volume, not re-trained: %s" % recomputed)
    whole = vtk_to_numpy(data.GetPointData().GetArray(probability)).reshape(N, N, N)
    label = vtk_to_numpy(data.GetPointData().GetArray("Label")).reshape(N, N, N)
    sl = (slice(17, 18), slice(None), slice(None)) if axis == 2 else (slice(None), slice(None), slice(9, 10))
    T.check(np.array_equal(whole[sl].ravel(), part) and np.array_equal(label[sl].ravel(), part_label),
            "the slice's prediction must equal the whole volume's there (axis %d)" % axis)
    Delete(subset)

print("slice prediction checks passed")
