"""Hierarchical CSC Features coded in blocks on one process (BlockVoxels): the features stay close
to whole-volume coding (with LevelResolution Full and Pyramid) and the forest's classification
follows; with FeatureFolder the same
blockwise features are kept in files (deleted with the arrays), and a folder that cannot hold
them is refused with a message naming it."""

import os

import numpy as np
from paraview import servermanager
from paraview.simple import Delete, OutputPort
from vtkmodules.util.numpy_support import vtk_to_numpy

import sparsevr_testing as T

T.load_plugin(globals())
N = 50
scene = SyntheticScene(Scene="Tubes", Dimensions=[N, N, N], NoiseLevel=0.25)
model = dict(Levels=2, AtomsPerLevel=8, FilterSizes=[5, 7], LearningIterations=8, CodingIterations=10)
whole = HierarchicalCSCFeatures(Input=scene, **model)
# blocks of 50 x 25 x 25 with halos of 8 and 11 voxels: each block's grid is smaller than the
# volume (at 40^3 level 2's would span it, and then every level codes the volume as one block,
# no larger than one of level 2's)
blocks = HierarchicalCSCFeatures(Input=scene, BlockVoxels=N * N * N // 4, BlockHalo=1.5, **model)
# the same blocks coded with the whole run's dictionary: the coding's difference alone (a level
# learned from blockwise reconstructions starts from other patches, so its atom k is another
# feature: measured 0.06-0.09 of the spread at level 2 with learned dictionaries, 0.02 from random
# atoms; the forest's Dice below is what has to follow)
same = HierarchicalCSCFeatures(Input=scene, BlockVoxels=N * N * N // 4, BlockHalo=1.5, **model)
same.Dictionary = OutputPort(whole, 1)


def arrays(proxy, names):
    data = servermanager.Fetch(proxy)
    return {n: vtk_to_numpy(data.GetPointData().GetArray(n)).copy() for n in names}, data


def check_close(reference, got, data, what, blockwise):
    """Four blocks, every array within 5% of the reference's spread, and those of the levels coded
    in blocks (`blockwise`, a name prefix) not equal to it."""
    T.check(list(T.field_array(data, "CSC_Blocks")) == [4, 1], "%s: blocks %s" % (what, list(T.field_array(data, "CSC_Blocks"))))
    for n in names:
        d = np.abs(reference[n] - got[n]).mean() / reference[n].std()
        print("%s: %s mean difference %.4f of the spread" % (n, what, d))
        T.check(d < 0.05 and (d > 0 or not n.startswith(blockwise)), "%s: %s features differ by %.4f of their spread" % (n, what, d))


names = ["CSC_L1_00", "CSC_L1_05", "CSC_L2_02", "CSC_L2_07", "CSC_L2_02_Pooled"]
w, _ = arrays(whole, names)
b, data = arrays(blocks, names)
s, _ = arrays(same, names)
check_close(w, s, data, "blockwise", "CSC_L")

seeds = SeedsFromLabels(Input=scene, NumberOfSlices=3)
dice = []
for features in (whole, blocks):
    accuracy = ClassificationAccuracy(Input=ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=30))
    accuracy.UpdatePipeline()
    dice.append(servermanager.Fetch(accuracy).GetFieldData().GetArray("MeanDice").GetValue(0))
print("mean Dice whole %.4f, blockwise %.4f" % tuple(dice))
T.check(abs(dice[0] - dice[1]) < 0.05, "blockwise Dice %.4f against whole %.4f" % (dice[1], dice[0]))

# LevelResolution Pyramid in the same blocks, with the whole Pyramid run's dictionary: as close to
# whole-volume Pyramid coding as Full's blocks are to Full's (level 2, on the grid reduced once,
# 25^3, is coded as one block: its halos of 1.5 coarse atoms span that grid)
pyramid_whole = HierarchicalCSCFeatures(Input=scene, LevelResolution="Pyramid", **model)
pyramid_blocks = HierarchicalCSCFeatures(Input=scene, LevelResolution="Pyramid", BlockVoxels=N * N * N // 4,
                                         BlockHalo=1.5, **model)
pyramid_blocks.Dictionary = OutputPort(pyramid_whole, 1)
pw, _ = arrays(pyramid_whole, names)
pb, data = arrays(pyramid_blocks, names)
check_close(pw, pb, data, "Pyramid blockwise", "CSC_L1")

folder = os.path.join(T.temp_dir(), "TestBlockwiseCSC-features")
os.makedirs(folder, exist_ok=True)
on_disk = HierarchicalCSCFeatures(Input=scene, BlockVoxels=N * N * N // 4, BlockHalo=1.5, FeatureFolder=folder, **model)
d, _ = arrays(on_disk, names + ["Position_Y"])
for n in names:
    T.check(np.array_equal(d[n], b[n]), "%s: features kept on disk differ from those in memory" % n)
T.check(abs(d["Position_Y"].max() - 1.0) < 1e-6, "positions on disk")
T.check(os.listdir(folder) == [], "the feature files must not outlive their arrays: %s" % os.listdir(folder))
Delete(on_disk)

with T.ErrorCatcher() as catcher:
    missing = HierarchicalCSCFeatures(Input=scene, FeatureFolder=os.path.join(folder, "no", "such"), **model)
    missing.UpdatePipeline()
    text = catcher.text()
T.check("Cannot create a feature file in the folder" in text and "no/such" in text, "missing folder: %r" % text)
print("blockwise CSC and features on disk OK")
