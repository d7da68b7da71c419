"""Forest Classifier streamed in z-slabs (StreamVoxels): the features above it (Filter Bank
Features, Intensity Features) compute one slab at a time, and the labels and probabilities are
the whole-volume path's bit for bit, for the whole volume and for a slice asked through Extract
Subset; another stroke trains from the slab that holds it only; an automatic forest size
(probes) streams too."""

from paraview.simple import *

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import sparsevr_testing as T

T.load_plugin(globals())

NX, NY, NZ = 28, 24, 30
PLANE = NX * NY


def arrays_of(data):
    pd = data.GetPointData()
    names = sorted(pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())
                   if pd.GetArrayName(i).startswith("Probability_") or pd.GetArrayName(i) in ("Label", "Uncertainty", "Confidence"))
    return {n: vtk_to_numpy(pd.GetArray(n)).copy() for n in names}


def field(data, name):
    a = data.GetFieldData().GetArray(name)
    return a.GetValue(0) if a else None


def recomputed(data):
    return [data.GetFieldData().GetArray("Recomputed").GetValue(i) for i in range(3)]


def same(got, reference, what):
    T.check(sorted(got) == sorted(reference), "%s: arrays %s, expected %s" % (what, sorted(got), sorted(reference)))
    for name in reference:
        T.check(np.array_equal(got[name], reference[name]),
                "%s: %s differs from the whole-volume path at %d voxels" % (what, name, int(np.sum(got[name] != reference[name]))))


scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[NX, NY, NZ], NoiseLevel=0.3)
seeds = SeedsFromLabels(Input=scene)
for family, make in (("bank", lambda: FilterBankFeatures(Input=scene)),
                     ("Tzeng11", lambda: IntensityFeatures(Input=scene, Method="Tzeng11"))):
    features = make()
    whole = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=12, StreamVoxels=-1)
    whole.UpdatePipeline()
    reference = arrays_of(whole.GetClientSideObject().GetOutputDataObject(0))
    T.check(len(reference) >= 5, "%s: the whole-volume path gives %s" % (family, sorted(reference)))

    for planes in (1, 4, 7):
        features_s = make()
        streamed = ForestClassifier(Input=features_s, Seeds=seeds, NumberOfTrees=12, StreamVoxels=planes * PLANE + 5)
        streamed.UpdatePipeline()
        out = streamed.GetClientSideObject().GetOutputDataObject(0)
        T.check(list(out.GetExtent()) == [0, NX - 1, 0, NY - 1, 0, NZ - 1], "%s: streamed extent %s" % (family, list(out.GetExtent())))
        same(arrays_of(out), reference, "%s, slabs of %d planes" % (family, planes))
        slabs = -(-NZ // planes)
        # the plan step computes one voxel (no sample yet: training reads every slab), and the
        # last slab read for training is predicted first, not computed again
        T.check(field(out, "ComputedSlabs") == 1 + 2 * slabs - 1 and field(out, "TrainedSlabs") == slabs,
                "%s: %d slabs to train and %d to predict; ComputedSlabs %s, TrainedSlabs %s"
                % (family, slabs, slabs, field(out, "ComputedSlabs"), field(out, "TrainedSlabs")))
        T.check(field(out, "KeptCodePlanes") == NZ, "%s: every plane's codes kept: %s" % (family, field(out, "KeptCodePlanes")))
        # the features were computed one slab at a time: their last output is one slab
        ext = list(features_s.GetClientSideObject().GetOutputDataObject(0).GetExtent())
        T.check(ext[5] - ext[4] + 1 <= planes and ext[0:4] == [0, NX - 1, 0, NY - 1],
                "%s: the features' last extent %s is not one slab of %d planes" % (family, ext, planes))

        if planes == 4:
            # a fresh pipeline asked for one slice through Extract Subset: the plan step computes
            # one voxel, training reads every slab (the quantiser's sample), the slice's slab
            # last, so that the slice is predicted from the features the input holds (the plan
            # step used to compute the slice, and the prediction the slice's slab again)
            fresh = ForestClassifier(Input=make(), Seeds=seeds, NumberOfTrees=12, StreamVoxels=planes * PLANE + 5)
            fresh_features = fresh.Input
            executed = []
            fresh_features.GetClientSideObject().AddObserver(
                "EndEvent", lambda o, e: executed.append(list(o.GetOutputDataObject(0).GetExtent())))
            ExtractSubset(Input=fresh, VOI=[0, NX - 1, 0, NY - 1, 13, 13]).UpdatePipeline()
            part = fresh.GetClientSideObject().GetOutputDataObject(0)
            T.check(len(executed) == slabs + 1 and executed[0][0::2] == executed[0][1::2]
                    and all(e[5] - e[4] + 1 <= planes for e in executed[1:]) and executed[-1][4] <= 13 <= executed[-1][5],
                    "%s, a fresh slice: the features computed one voxel, then slabs, the slice's last: %s" % (family, executed))
            T.check(field(part, "TrainedSlabs") == slabs and field(part, "ComputedSlabs") == slabs + 1,
                    "%s, a fresh slice: TrainedSlabs %s, ComputedSlabs %s (expected %d and %d)"
                    % (family, field(part, "TrainedSlabs"), field(part, "ComputedSlabs"), slabs, slabs + 1))
            same(arrays_of(part), {n: v.reshape(NZ, NY, NX)[13].ravel() for n, v in reference.items()},
                 "%s, a fresh slice z = 13" % family)
            Delete(fresh)
            # another forest (RandomSeed) asked for one slice through Extract Subset: the training
            # sample is kept (no slab read for it), the slice's slab alone is computed and predicted
            whole.RandomSeed = streamed.RandomSeed = 3
            whole.UpdatePipeline()
            reseeded = arrays_of(whole.GetClientSideObject().GetOutputDataObject(0))
            subset = ExtractSubset(Input=streamed, VOI=[0, NX - 1, 0, NY - 1, 13, 13])
            sliced = {n: v.reshape(NZ, NY, NX)[13].ravel() for n, v in reseeded.items()}

            def check_slice(computed, what):
                # the slice z = 13: its extent, the slabs trained (none) and computed, its arrays
                subset.UpdatePipeline()
                part = streamed.GetClientSideObject().GetOutputDataObject(0)
                T.check(list(part.GetExtent()) == [0, NX - 1, 0, NY - 1, 13, 13], "slice extent %s" % list(part.GetExtent()))
                T.check(field(part, "TrainedSlabs") == 0 and field(part, "ComputedSlabs") == computed,
                        "%s, %s: TrainedSlabs %s, ComputedSlabs %s (expected 0 and %d)"
                        % (family, what, field(part, "TrainedSlabs"), field(part, "ComputedSlabs"), computed))
                same(arrays_of(part), sliced, "%s, the slice z = 13 %s" % (family, what))

            check_slice(0, "from the kept codes")
            # without kept codes: the training sample is kept (no slab read for it), the slice's
            # slab alone is computed and predicted
            streamed.KeepStreamedCodes = 0
            streamed.RandomSeed = 0
            streamed.UpdatePipeline()
            T.check(field(streamed.GetClientSideObject().GetOutputDataObject(0), "KeptCodePlanes") == 0, "codes not kept")
            whole.RandomSeed = streamed.RandomSeed = 3
            check_slice(1, "without kept codes (one slab computed to predict it)")
            ext = list(features_s.GetClientSideObject().GetOutputDataObject(0).GetExtent())
            T.check(ext == [0, NX - 1, 0, NY - 1, 13, 13], "%s: the features computed for the slice: %s" % (family, ext))
            Delete(subset)
            whole.RandomSeed = 0
            whole.UpdatePipeline()
        Delete(streamed)
        Delete(features_s)
    Delete(whole)
    Delete(features)

# Hierarchical CSC Features before the bank (for volumes whose features do not fit: CSC codes the
# whole volume once, the bank streams from it): the streamed classification is the default order's
# (bank, then CSC) whole-volume one bit for bit, since each passes its input's arrays on and the
# forest orders its features by name
csc_settings = dict(Levels=1, AtomsPerLevel=4, FilterSizes=[5], LearningIterations=3, CodingIterations=3)
default_order = ForestClassifier(Input=HierarchicalCSCFeatures(Input=FilterBankFeatures(Input=scene), **csc_settings),
                                 Seeds=seeds, NumberOfTrees=12, StreamVoxels=-1)
default_order.UpdatePipeline()
csc_first = ForestClassifier(Input=FilterBankFeatures(Input=HierarchicalCSCFeatures(Input=scene, **csc_settings)),
                             Seeds=seeds, NumberOfTrees=12, StreamVoxels=5 * PLANE)
csc_first.UpdatePipeline()
out = csc_first.GetClientSideObject().GetOutputDataObject(0)
T.check(field(out, "StreamedSlabs") == 2 * -(-NZ // 5), "CSC, then the bank: streamed (%s slabs)" % field(out, "StreamedSlabs"))
same(arrays_of(out), arrays_of(default_order.GetClientSideObject().GetOutputDataObject(0)), "CSC before the bank, streamed")
Delete(csc_first)
Delete(default_order)

# another stroke: training reads the slab of its voxels only, and the forest equals the whole path's
# (a volume of more voxels than the quantiser samples, 65536, so that not every voxel is held)
NX, NY, NZ = 64, 64, 40
PLANE = NX * NY
scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[NX, NY, NZ], NoiseLevel=0.3)
strokes = [0, 1, 1.5, 2, 2, 3, 3, 5, 50, 3, 5,
           0, 2, 1.5, 2, 2, 4, 40, 12, 52, 48, 12]
more = strokes + [0, 3, 1.5, 2, 2, 6, 6, 22, 50, 6, 22]
painted = SeedEditor(Input=scene, ClassNames=["background", "balls", "rods"], Strokes=strokes)
features = FilterBankFeatures(Input=scene)
streamed = ForestClassifier(Input=features, Seeds=painted, NumberOfTrees=12, StreamVoxels=4 * PLANE)
whole = ForestClassifier(Input=FilterBankFeatures(Input=scene), Seeds=painted, NumberOfTrees=12, StreamVoxels=-1)
streamed.UpdatePipeline()
first = streamed.GetClientSideObject().GetOutputDataObject(0)
T.check(field(first, "TrainedSlabs") == 10, "the first training reads all 10 slabs (the quantiser's sample): %s" % field(first, "TrainedSlabs"))
painted.Strokes = more
whole.UpdatePipeline()
reference = arrays_of(whole.GetClientSideObject().GetOutputDataObject(0))
streamed.UpdatePipeline()
second = streamed.GetClientSideObject().GetOutputDataObject(0)
T.check(field(second, "ComputedSlabs") == 0 and recomputed(second) == [0, 1, 1],
        "after the stroke the kept codes train and predict: ComputedSlabs %s, Recomputed %s"
        % (field(second, "ComputedSlabs"), recomputed(second)))
same(arrays_of(second), reference, "after another stroke, from the kept codes")
# without kept codes: the training sample's slab of the new stroke only, then every slab predicted
streamed.KeepStreamedCodes = 0
painted.Strokes = strokes
streamed.UpdatePipeline()
painted.Strokes = more
streamed.UpdatePipeline()
second = streamed.GetClientSideObject().GetOutputDataObject(0)
T.check(field(second, "TrainedSlabs") == 1, "the stroke on z = 22 needs its slab only: TrainedSlabs %s" % field(second, "TrainedSlabs"))
T.check(recomputed(second)[1] == 1, "re-trained after the stroke: Recomputed %s" % recomputed(second))
same(arrays_of(second), reference, "after another stroke")
streamed.KeepStreamedCodes = 1

# an automatic forest size watches probes spread over the volume: streamed too, the same forest
streamed.NumberOfTrees = 0
whole.NumberOfTrees = 0
streamed.UpdatePipeline()
whole.UpdatePipeline()
auto_s = streamed.GetClientSideObject().GetOutputDataObject(0)
auto_w = whole.GetClientSideObject().GetOutputDataObject(0)
T.check(field(auto_s, "NumberOfTrees") == field(auto_w, "NumberOfTrees"),
        "automatic size: %s trees streamed, %s whole" % (field(auto_s, "NumberOfTrees"), field(auto_w, "NumberOfTrees")))
same(arrays_of(auto_s), arrays_of(auto_w), "automatic forest size")

# an abort mid-stream: an empty output, no error; once the flag is cleared the next update completes
streamed.NumberOfTrees = 12
streamed.KeepStreamedCodes = 0
streamed.RandomSeed = 7
whole.NumberOfTrees = 12
whole.RandomSeed = 7
whole.UpdatePipeline()
reference = arrays_of(whole.GetClientSideObject().GetOutputDataObject(0))
algorithm = streamed.GetClientSideObject()
watch = T.AbortAt(streamed, when=lambda values: 0.3 <= values[-1] < 1.0)
with T.ErrorCatcher() as errors:
    streamed.UpdatePipeline()
    T.check(errors.text() == "", "an abort is not an error: %s" % errors.text())
watch.remove()
T.check(algorithm.GetOutputDataObject(0).GetNumberOfPoints() == 0,
        "aborted mid-stream: an empty output, not %d points" % algorithm.GetOutputDataObject(0).GetNumberOfPoints())
T.check(watch.aborted_after is not None, "progress was reported mid-stream: %s" % watch.values[:20])
T.clear_abort(streamed)
streamed.UpdatePipeline()
same(arrays_of(algorithm.GetOutputDataObject(0)), reference, "the update after an abort")

# the bank above aborted mid-stream: the stream stops with an empty output (no endless requests);
# the next update completes
streamed.RandomSeed = 8
whole.RandomSeed = 8
whole.UpdatePipeline()
reference = arrays_of(whole.GetClientSideObject().GetOutputDataObject(0))
# aborted at its 40th progress report, within the stream
watch = T.AbortAt(features, when=lambda values: len(values) == 40)
with T.ErrorCatcher() as errors:
    streamed.UpdatePipeline()
    text = errors.text()
watch.remove()
T.check(watch.aborted_after == 40, "the bank reported progress %d times" % len(watch.values))
T.check("asked for" not in text, "an abort above is not an error of the stream: %r" % text)
T.check(algorithm.GetOutputDataObject(0).GetNumberOfPoints() == 0,
        "the bank aborted mid-stream: an empty output, not %d points (%r)" % (algorithm.GetOutputDataObject(0).GetNumberOfPoints(), text))
T.clear_abort(features)
with T.ErrorCatcher() as errors:
    streamed.UpdatePipeline()
T.check(errors.text() == "", "the update after the bank's abort: %r" % errors.text())
same(arrays_of(algorithm.GetOutputDataObject(0)), reference, "the update after the bank's abort")

# a classification replaces the previous one's arrays: once the stream has planned, neither this
# output nor ParaView's post filter after it holds the old arrays (only this script's reference),
# so that a large volume is not held twice
old_label = algorithm.GetOutputDataObject(0).GetPointData().GetArray("Label")
counts = []
tag = algorithm.AddObserver("ProgressEvent", lambda o, e: counts.append(old_label.GetReferenceCount()))
streamed.RandomSeed = 9
streamed.UpdatePipeline()
algorithm.RemoveObserver(tag)
T.check(len(counts) > 0 and min(counts) == 1,
        "the previous Label array is held by %s others while the next classification runs" % sorted(set(c - 1 for c in counts)))
del old_label

# a StreamVoxels outside its domain is refused, naming the values that work
bad = ForestClassifier(Input=features, Seeds=painted, NumberOfTrees=3, StreamVoxels=-2)
with T.ErrorCatcher() as errors:
    bad.UpdatePipeline()
    T.check("StreamVoxels -2 is not valid" in errors.text() and "-1 (never stream)" in errors.text(),
            "the refusal of StreamVoxels -2: %r" % errors.text())

# an extent outside the whole extent is refused by the executive, naming both
with T.ErrorCatcher() as errors:
    streamed.GetClientSideObject().UpdateExtent([0, NX - 1, 0, NY - 1, NZ + 2, NZ + 5])
    T.check("is outside the whole extent" in errors.text() and "%d %d" % (NZ + 2, NZ + 5) in errors.text(),
            "a request outside the volume: %r" % errors.text())

# the features' producer fails mid-stream, so the stream is left unfinished; the seeds change
# (a stroke) before the next update: the stream starts again with the new seeds, never finishing
# the old forest's output (which would ignore the stroke, or mix two forests in one output)
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP


class FailingPassThrough(VTKPythonAlgorithmBase):
    """The features, passed on extent by extent; request number fail_at (from 1) fails."""

    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=1, inputType="vtkImageData", nOutputPorts=1,
                                        outputType="vtkImageData")
        self.fail_at = 0
        self.requests = 0

    def RequestUpdateExtent(self, request, inInfo, outInfo):
        inInfo[0].GetInformationObject(0).Set(SDDP.UPDATE_EXTENT(), outInfo.GetInformationObject(0).Get(SDDP.UPDATE_EXTENT()), 6)
        return 1

    def RequestData(self, request, inInfo, outInfo):
        self.requests += 1
        if self.requests == self.fail_at:
            return 0
        from vtkmodules.vtkCommonDataModel import vtkImageData
        vtkImageData.GetData(outInfo.GetInformationObject(0)).ShallowCopy(vtkImageData.GetData(inInfo[0].GetInformationObject(0)))
        return 1


painted.Strokes = strokes
whole.RandomSeed = 0
whole.UpdatePipeline()
old_seeds = arrays_of(whole.GetClientSideObject().GetOutputDataObject(0))
painted.Strokes = more
whole.UpdatePipeline()
reference = arrays_of(whole.GetClientSideObject().GetOutputDataObject(0))
T.check(any(not np.array_equal(reference[n], old_seeds[n]) for n in reference), "the stroke changes the classification")
painted.Strokes = strokes
failing = FailingPassThrough()
failing.SetInputConnection(features.GetClientSideObject().GetOutputPort())
restarted = ForestClassifier(Input=features, Seeds=painted, NumberOfTrees=12, StreamVoxels=4 * PLANE, KeepStreamedCodes=0)
vtk_forest = restarted.GetClientSideObject()
vtk_forest.SetInputConnection(0, failing.GetOutputPort())
failing.fail_at = 3  # a training slab
with T.ErrorCatcher() as errors:
    vtk_forest.Update()
T.check(errors.text() != "", "the failing producer reports its failure")
painted.Strokes = more
painted.UpdatePipeline()
failing.fail_at = 0
with T.ErrorCatcher() as errors:
    vtk_forest.Update()
T.check(errors.text() == "", "the update after the failure: %r" % errors.text())
same(arrays_of(vtk_forest.GetOutputDataObject(0)), reference, "a stroke after a stream left unfinished")
print("streaming checks passed")
