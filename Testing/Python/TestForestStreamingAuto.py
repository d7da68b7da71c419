"""Forest Classifier with StreamVoxels 0 (the default) under a memory limit
(SPARSEVR_MEMORY_LIMIT, set by the test): the whole volume's bank features would not fit, so it
streams them in slabs on its own and says so; the result is the explicitly streamed one (which
TestForestStreaming.py proves equal to the whole-volume path). With enough memory it does not
stream; Hierarchical CSC Features (which codes the whole volume whatever it is asked) is never
streamed from."""

import os

from paraview.simple import *

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import sparsevr_testing as T

T.load_plugin(globals())

T.check(os.environ.get("SPARSEVR_MEMORY_LIMIT") == "40M", "the test runs under SPARSEVR_MEMORY_LIMIT=40M")
N = 64
scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[N, N, N], NoiseLevel=0.3)
seeds = SeedsFromLabels(Input=scene)
auto = ForestClassifier(Input=FilterBankFeatures(Input=scene), Seeds=seeds, NumberOfTrees=10)
with T.ErrorCatcher() as errors:
    auto.UpdatePipeline()
    text = errors.text()
T.check("streams them in z-slabs of" in text and "is available" in text, "the automatic choice says so: %r" % text)
out = auto.GetClientSideObject().GetOutputDataObject(0)
slabs = out.GetFieldData().GetArray("StreamedSlabs")
T.check(slabs is not None and out.GetNumberOfPoints() == N ** 3, "streamed on its own: %s slabs, %d points"
        % (slabs and slabs.GetValue(0), out.GetNumberOfPoints()))
planes = int(text.split("z-slabs of ")[1].split(" ")[0])
# sized for the seeds' 3 classes once they are read (the request was planned for up to 8): the
# slabs the notice names are the slabs streamed
T.check("chosen by StreamVoxels 0 for 3 classes" in text, "the plan names the seeds' classes: %r" % text)
T.check(slabs.GetValue(0) == 2 * -(-N // planes), "%s slabs streamed for slabs of %d planes" % (slabs.GetValue(0), planes))
explicit = ForestClassifier(Input=FilterBankFeatures(Input=scene), Seeds=seeds, NumberOfTrees=10, StreamVoxels=planes * N * N)
with T.ErrorCatcher():
    explicit.UpdatePipeline()
ref = explicit.GetClientSideObject().GetOutputDataObject(0)
for name in ("Label", "Uncertainty"):
    T.check(np.array_equal(vtk_to_numpy(out.GetPointData().GetArray(name)), vtk_to_numpy(ref.GetPointData().GetArray(name))),
            "automatic and explicit streaming agree on %s" % name)

# Hierarchical CSC Features before the bank: the bank streams from CSC's whole-volume output and
# passes its arrays on cropped to each slab; the plan counts the bytes per voxel the slabs carry
# (measured on the first slab: no information key counts CSC's arrays), so a CSC array adds its
# float and its code byte
def bytes_per_voxel(notice):
    return float(notice.split(" bytes per voxel of arrays and codes")[0].split(" ")[-1])


bank_only = bytes_per_voxel(text)
csc_first = HierarchicalCSCFeatures(Input=scene, Levels=1, AtomsPerLevel=4, FilterSizes=[5], LearningIterations=3,
                                    CodingIterations=3)
# (CSC's own coding needs more than 40 MiB at 64^3: it runs once under a larger limit, then is not
# asked again)
os.environ["SPARSEVR_MEMORY_LIMIT"] = "400M"
csc_first.UpdatePipeline()
os.environ["SPARSEVR_MEMORY_LIMIT"] = "40M"
through_bank = ForestClassifier(Input=FilterBankFeatures(Input=csc_first), Seeds=seeds, NumberOfTrees=10)
with T.ErrorCatcher() as errors:
    through_bank.UpdatePipeline()
    notice = errors.text()
csc_data = csc_first.GetClientSideObject().GetOutputDataObject(0)
scene_data = scene.GetClientSideObject().GetOutputDataObject(0)
added = [csc_data.GetPointData().GetArrayName(i) for i in range(csc_data.GetPointData().GetNumberOfArrays())
         if not scene_data.GetPointData().HasArray(csc_data.GetPointData().GetArrayName(i))]
T.check(len(added) > 0 and "streams them in z-slabs of" in notice, "CSC adds %s; %r" % (added, notice))
T.check(bytes_per_voxel(notice) == bank_only + 5 * len(added),
        "the plan counts CSC's %d arrays: %s bytes per voxel, the bank alone %s" % (len(added), bytes_per_voxel(notice), bank_only))
T.check(through_bank.GetClientSideObject().GetOutputDataObject(0).GetNumberOfPoints() == N ** 3, "classified")
Delete(through_bank)

# a small volume fits: the whole-volume path, no notice
small = SyntheticScene(Scene="BallsAndRods", Dimensions=[24, 24, 24], NoiseLevel=0.3)
fits = ForestClassifier(Input=FilterBankFeatures(Input=small), Seeds=SeedsFromLabels(Input=small), NumberOfTrees=10)
with T.ErrorCatcher() as errors:
    fits.UpdatePipeline()
    T.check(errors.text() == "", "nothing to say when it fits: %r" % errors.text())
T.check(fits.GetClientSideObject().GetOutputDataObject(0).GetFieldData().GetArray("StreamedSlabs") is None, "not streamed")

# CSC codes the whole volume whatever it is asked: no streaming from it (its own memory guard speaks)
csc = HierarchicalCSCFeatures(Input=small, Levels=1, AtomsPerLevel=4, FilterSizes=[5])
through = ForestClassifier(Input=csc, Seeds=SeedsFromLabels(Input=small), NumberOfTrees=10)
with T.ErrorCatcher() as errors:
    through.UpdatePipeline()
T.check(through.GetClientSideObject().GetOutputDataObject(0).GetFieldData().GetArray("StreamedSlabs") is None,
        "never streamed from CSC")
# the float classification arrays of 130^3 (44 MB for 2 classes, the fewest) leave no plane of
# features in 40 MiB: with ProbabilityPrecision Float the forest refuses before the seeds are
# read, naming what would fit (for up to 8 classes), without asking the bank for the whole volume
# (whose refusal would only name the features); the remedy it names, an Extract Subset of that
# many z planes, is then classified. (Automatic takes 8 bits there: TestProbabilityPrecision.py)
M = 130
big = SyntheticScene(Scene="BallsAndRods", Dimensions=[M, M, M], NoiseLevel=0.3)
big_bank = FilterBankFeatures(Input=big)
crowded = ForestClassifier(Input=big_bank, Seeds=SeedsFromLabels(Input=big), NumberOfTrees=10,
                           ProbabilityPrecision="Float")
with T.ErrorCatcher() as errors:
    crowded.UpdatePipeline()
    text = errors.text()
T.check("The Forest Classifier needs at least" in text and "for this 130x130x130 extent" in text
        and "for 2 classes, the fewest" in text and "fit for up to 8 classes." in text
        and "classify a part with Extract Subset: at most " in text and "Filter Bank Features needs" not in text,
        "the refusal names what would fit, and the bank was not asked for the whole volume: %r" % text)
T.check(big_bank.GetClientSideObject().GetOutputDataObject(0).GetNumberOfPoints() == 0, "no features computed")
T.check(crowded.GetClientSideObject().GetOutputDataObject(0).GetNumberOfPoints() == 0, "nothing classified")
fit = int(text.split("at most ")[1].split(" ")[0])
T.check(1 <= fit < M, "a number of planes that fits: %d" % fit)
part = ExtractSubset(Input=crowded, VOI=[0, M - 1, 0, M - 1, 0, fit - 1])
with T.ErrorCatcher() as errors:
    part.UpdatePipeline()
    text = errors.text()
T.check("The Forest Classifier needs" not in text and "streams them in z-slabs of" in text,
        "the remedy is accepted: %r" % text)
got = part.GetClientSideObject().GetOutputDataObject(0)
T.check(list(got.GetExtent()) == [0, M - 1, 0, M - 1, 0, fit - 1] and got.GetPointData().GetArray("Label") is not None,
        "the part is classified: extent %s" % list(got.GetExtent()))
Delete(part)

# 122^3 fits the arrays of 2 classes and one plane (40.0 MB), not those of the seeds' 3 (43.6 MB):
# the plan step refuses once the seeds are read, before any classification array is allocated,
# naming the seeds' classes and the planes that fit for them; that remedy is accepted too
M = 122
big.Dimensions = [M, M, M]
with T.ErrorCatcher() as errors:
    crowded.UpdatePipeline()
    text = errors.text()
T.check("The Forest Classifier needs about" in text and "for this 122x122x122 extent" in text
        and "for 3 classes, and" in text and "at most " in text and "for up to" not in text,
        "the refusal for the seeds' classes: %r" % text)
T.check(crowded.GetClientSideObject().GetOutputDataObject(0).GetNumberOfPoints() == 0, "nothing classified")
fit = int(text.split("at most ")[1].split(" ")[0])
part = ExtractSubset(Input=crowded, VOI=[0, M - 1, 0, M - 1, 0, fit - 1])
with T.ErrorCatcher() as errors:
    part.UpdatePipeline()
    text = errors.text()
T.check("The Forest Classifier needs" not in text, "that remedy is accepted: %r" % text)
got = part.GetClientSideObject().GetOutputDataObject(0)
T.check(list(got.GetExtent()) == [0, M - 1, 0, M - 1, 0, fit - 1] and got.GetPointData().GetArray("Label") is not None,
        "that part is classified: extent %s" % list(got.GetExtent()))
print("automatic streaming checks passed")
