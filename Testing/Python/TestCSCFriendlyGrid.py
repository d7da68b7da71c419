"""Hierarchical CSC Features with Boundary Circular on lengths that are not FFT-friendly (a prime
factor above 7): the volume is coded continued past its high faces by its mirror image to the
next 7-smooth lengths (even along x), and the features are cropped back (csc/FriendlyGrid.h). Checked: the
features equal those of the volume padded so by hand (numpy's 'reflect') and cropped, bit for bit;
the coding grid reported is the friendly one; a friendly volume is coded on its own lengths;
blockwise coding of the same volume codes the same extended grid (its features follow the whole
volume's within the blockwise tolerance); Padded is unchanged; nothing of the input is modified."""

from paraview.simple import *
from paraview import servermanager

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

import sparsevr_testing as T

T.load_plugin(globals())

SETTINGS = dict(Levels=2, AtomsPerLevel=4, FilterSizes=[5, 7], LearningIterations=5, CodingIterations=5,
                AppendPosition=0, RandomSeed=2)


def producer_of(values):
    """A TrivialProducer of an image holding `values` (z, y, x) as Intensity."""
    data = vtkImageData()
    nz, ny, nx = values.shape
    data.SetDimensions(nx, ny, nz)
    a = numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float32).ravel(), deep=1)
    a.SetName("Intensity")
    data.GetPointData().SetScalars(a)
    producer = TrivialProducer()
    producer.GetClientSideObject().SetOutput(data)
    producer.UpdatePipeline()
    return producer


def features_of(proxy):
    data = servermanager.Fetch(proxy)
    pd = data.GetPointData()
    names = sorted(pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays()) if pd.GetArrayName(i).startswith("CSC_"))
    dims = data.GetDimensions()
    return data, {n: vtk_to_numpy(pd.GetArray(n)).reshape(dims[2], dims[1], dims[0]).copy() for n in names}


def coding_grid(data, level=1):
    a = data.GetFieldData().GetArray("CSC_L%d_CodingGrid" % level)
    return [a.GetValue(i) for i in range(3)]


# 22 x 19 x 13: 2*11, 19 and 13 are not 7-smooth; the next 7-smooth lengths are 24, 20 and 14
scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[22, 19, 13], NoiseLevel=0.3)
scene_data = servermanager.Fetch(scene)
intensity = vtk_to_numpy(scene_data.GetPointData().GetArray("Intensity")).reshape(13, 19, 22).astype(np.float32)
before = intensity.copy()

direct = HierarchicalCSCFeatures(Input=scene, **SETTINGS)
direct_data, direct_features = features_of(direct)
T.check(direct_data.GetDimensions() == (22, 19, 13), "the output keeps the input's grid: %s" % (direct_data.GetDimensions(),))
T.check(coding_grid(direct_data) == [24, 20, 14], "coded on the friendly grid: %s" % coding_grid(direct_data))
T.check(np.array_equal(vtk_to_numpy(servermanager.Fetch(scene).GetPointData().GetArray("Intensity")).reshape(13, 19, 22), before),
        "the input is not modified")

# the same volume padded by hand, coded on its own (friendly) lengths, cropped
padded = np.pad(intensity, ((0, 1), (0, 1), (0, 2)), mode="reflect")
by_hand = HierarchicalCSCFeatures(Input=producer_of(padded), **SETTINGS)
by_hand_data, by_hand_features = features_of(by_hand)
T.check(coding_grid(by_hand_data) == [24, 20, 14], "a friendly volume is coded on its own lengths: %s" % coding_grid(by_hand_data))
T.check(sorted(by_hand_features) == sorted(direct_features) and len(direct_features) == 16,
        "the same arrays: %s" % sorted(direct_features))
for name, values in direct_features.items():
    T.check(np.array_equal(values, by_hand_features[name][:13, :19, :22]),
            "%s equals the hand-padded volume's features cropped (largest difference %g)"
            % (name, float(np.abs(values - by_hand_features[name][:13, :19, :22]).max())))

# blockwise coding of the unfriendly volume codes the extended volume too: its features follow
# the whole volume's as blockwise coding does (largest difference well below the features' scale)
blocks = HierarchicalCSCFeatures(Input=scene, BlockVoxels=4096, BlockHalo=2.0, **SETTINGS)
blocks_data, blocks_features = features_of(blocks)
T.check(blocks_data.GetFieldData().GetArray("CSC_Blocks").GetValue(0) > 1, "coded in blocks")
T.check(blocks_data.GetDimensions() == (22, 19, 13), "the blocks' output keeps the input's grid")
for name, values in direct_features.items():
    scale = float(np.abs(values).max()) or 1.0
    worst = float(np.abs(blocks_features[name] - values).max())
    T.check(worst <= 0.05 * scale, "%s in blocks follows the whole volume's: largest difference %g of %g" % (name, worst, scale))

# Padded pads by its own rule (the atoms' support), unchanged
padded_boundary = HierarchicalCSCFeatures(Input=scene, Boundary="Padded", **SETTINGS)
padded_data, _ = features_of(padded_boundary)
T.check(coding_grid(padded_data) == [27, 24, 18], "Padded's grid is the volume plus the atoms' support, "
        "rounded up to 7-smooth lengths: %s" % coding_grid(padded_data))

print("CSC on FFT-friendly lengths: the hand-padded features, the grids, blocks and Padded")
