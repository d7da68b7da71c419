"""Forest Classifier's coarse preview (output port 1, PreviewVoxels): its arrays are the full
output's at the voxels of stride s on every axis, bit for bit, on a grid of the same origin and s
times the spacing, on the whole-volume path and on the streamed path from the kept codes; the
preview of another forest (more strokes) is that forest's; updating the preview alone leaves the
full output as it was and computes no features; a streamed volume whose codes are not complete
gets no preview (PreviewStride 0) rather than one of older codes; a volume within PreviewVoxels
needs none."""

from paraview.simple import *

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import sparsevr_testing as T

T.load_plugin(globals())

NX, NY, NZ = 28, 24, 30
PLANE = NX * NY
BUDGET = 1000  # stride 3: 10 x 8 x 10 = 800 voxels (stride 2 would give 14 x 12 x 15 = 2520)
STRIDE = 3
COARSE = [0, 9, 0, 7, 0, 9]
NAMES = ("Label", "Confidence", "Uncertainty")


def arrays_of(data):
    pd = data.GetPointData()
    names = sorted(pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())
                   if pd.GetArrayName(i).startswith("Probability_") or pd.GetArrayName(i) in NAMES)
    return {n: vtk_to_numpy(pd.GetArray(n)).copy() for n in names}


def field(data, name):
    a = data.GetFieldData().GetArray(name)
    return a.GetValue(0) if a else None


def strided(full):
    # x fastest in memory: the arrays as [z, y, x], every STRIDE-th voxel on each axis
    return {n: a.reshape(NZ, NY, NX)[::STRIDE, ::STRIDE, ::STRIDE].ravel() for n, a in full.items()}


def output(forest, port):
    return forest.GetClientSideObject().GetOutputDataObject(port)


def update_port(forest, port):
    forest.GetClientSideObject().Update(port)


def check_preview(forest, full, what):
    preview = output(forest, 1)
    T.check(list(preview.GetExtent()) == COARSE, "%s: preview extent %s, expected %s" % (what, list(preview.GetExtent()), COARSE))
    T.check(field(preview, "PreviewStride") == STRIDE, "%s: PreviewStride %s" % (what, field(preview, "PreviewStride")))
    spacing = output(forest, 0).GetSpacing() if output(forest, 0).GetNumberOfPoints() else (1.0, 1.0, 1.0)
    T.check(list(preview.GetOrigin()) == [0.0, 0.0, 0.0] and
            np.allclose(preview.GetSpacing(), [STRIDE * s for s in spacing]),
            "%s: preview origin %s and spacing %s, expected the volume's origin and %d times its spacing"
            % (what, list(preview.GetOrigin()), list(preview.GetSpacing()), STRIDE))
    got = arrays_of(preview)
    expected = strided(full)
    T.check(sorted(got) == sorted(expected), "%s: preview arrays %s, expected %s" % (what, sorted(got), sorted(expected)))
    for name in expected:
        T.check(got[name].dtype == expected[name].dtype and np.array_equal(got[name], expected[name]),
                "%s: the preview's %s differs from the full output's at %d strided voxels"
                % (what, name, int(np.sum(got[name] != expected[name]))))


scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[NX, NY, NZ], NoiseLevel=0.3)
seeds = SeedsFromLabels(Input=scene, NumberOfSlices=2)
features = FilterBankFeatures(Input=scene)

# the reference: a whole-volume classification of each seed set, made apart
def reference(slices):
    own_seeds = SeedsFromLabels(Input=scene, NumberOfSlices=slices)
    forest = ForestClassifier(Input=features, Seeds=own_seeds, NumberOfTrees=12, StreamVoxels=-1, PreviewVoxels=0)
    forest.UpdatePipeline()
    T.check(field(output(forest, 1), "PreviewStride") == 0 and output(forest, 1).GetNumberOfPoints() == 0,
            "PreviewVoxels 0: the preview port is empty")
    forest.UpdatePropertyInformation()
    T.check(forest.GetPropertyValue("PreviewStride") == 0, "PreviewVoxels 0: stride %s" % forest.GetPropertyValue("PreviewStride"))
    result = arrays_of(output(forest, 0))
    Delete(forest)
    Delete(own_seeds)
    return result

two = reference(2)
four = reference(4)
T.check(any(not np.array_equal(two[n], four[n]) for n in two), "more strokes should change the classification")
T.check(any(not np.array_equal(strided(two)[n], strided(four)[n]) for n in two),
        "more strokes should change the classification at the strided voxels too (else the test cannot tell)")

for precision in ("Float", "8-bit"):
    # 1. the whole-volume path
    seeds.NumberOfSlices = 2
    whole = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=12, StreamVoxels=-1,
                             PreviewVoxels=BUDGET, ProbabilityPrecision=precision)
    whole.UpdatePipeline()
    whole.UpdatePropertyInformation()
    T.check(whole.GetPropertyValue("PreviewStride") == STRIDE, "PreviewStride information %s" % whole.GetPropertyValue("PreviewStride"))
    full = arrays_of(output(whole, 0))
    if precision == "Float":
        for name in two:
            T.check(np.array_equal(full[name], two[name]), "whole path: %s is not the reference's" % name)
    check_preview(whole, full, "whole-volume path, %s" % precision)
    # (made after the full output, from its arrays: nothing predicted again)
    again = [output(whole, 1).GetFieldData().GetArray("Recomputed").GetValue(i) for i in range(3)]
    T.check(again == [0, 0, 0], "whole path: the preview after the full output predicted again (Recomputed %s)" % again)

    # another stroke: the preview alone is updated first, and is the new forest's; the full
    # output is left as it was until it is asked for
    seeds.NumberOfSlices = 4
    update_port(whole, 1)
    T.check(all(np.array_equal(arrays_of(output(whole, 0))[n], full[n]) for n in full),
            "whole path: updating the preview changed the full output")
    update_port(whole, 0)
    new_full = arrays_of(output(whole, 0))
    T.check(field(output(whole, 0), "Recomputed") is not None, "whole path: the full output has its field data")
    recomputed = [output(whole, 0).GetFieldData().GetArray("Recomputed").GetValue(i) for i in range(3)]
    T.check(recomputed == [0, 0, 1], "whole path: after the preview trained the new forest, the full output predicts "
            "only (Recomputed %s, expected [0, 0, 1])" % recomputed)
    if precision == "Float":
        for name in four:
            T.check(np.array_equal(new_full[name], four[name]), "whole path, more strokes: %s is not the reference's" % name)
    check_preview(whole, new_full, "whole-volume path, more strokes, %s" % precision)
    Delete(whole)

    # 2. the streamed path, slabs of 4 planes, the codes kept
    seeds.NumberOfSlices = 2
    streamed_features = FilterBankFeatures(Input=scene)
    streamed = ForestClassifier(Input=streamed_features, Seeds=seeds, NumberOfTrees=12, StreamVoxels=4 * PLANE + 5,
                                PreviewVoxels=BUDGET, ProbabilityPrecision=precision)
    # before the first full classification the codes are not complete: no preview, and nothing
    # computed for it
    update_port(streamed, 1)
    T.check(field(output(streamed, 1), "PreviewStride") == 0 and output(streamed, 1).GetNumberOfPoints() == 0,
            "streamed, codes not complete: PreviewStride %s, %d points (expected an empty preview)"
            % (field(output(streamed, 1), "PreviewStride"), output(streamed, 1).GetNumberOfPoints()))
    update_port(streamed, 0)
    full = arrays_of(output(streamed, 0))
    T.check(field(output(streamed, 0), "KeptCodePlanes") == NZ, "streamed: every plane's codes kept")
    if precision == "Float":
        for name in two:
            T.check(np.array_equal(full[name], two[name]), "streamed: %s is not the whole-volume path's" % name)
    slab = list(output(streamed_features, 0).GetExtent())
    bank_time = output(streamed_features, 0).GetMTime()
    update_port(streamed, 1)
    check_preview(streamed, full, "streamed path from the kept codes, %s" % precision)
    T.check(list(output(streamed_features, 0).GetExtent()) == slab and output(streamed_features, 0).GetMTime() == bank_time,
            "streamed: the preview computed features (the bank's output %s, was %s)"
            % (list(output(streamed_features, 0).GetExtent()), slab))

    # another stroke: the preview is the new forest's, from the kept codes, with no features computed
    seeds.NumberOfSlices = 4
    update_port(streamed, 1)
    T.check(output(streamed_features, 0).GetMTime() == bank_time, "streamed, more strokes: the preview computed features")
    T.check(all(np.array_equal(arrays_of(output(streamed, 0))[n], full[n]) for n in full),
            "streamed: updating the preview changed the full output")
    preview_first = arrays_of(output(streamed, 1))
    update_port(streamed, 0)
    new_full = arrays_of(output(streamed, 0))
    T.check(field(output(streamed, 0), "ComputedSlabs") == 0, "streamed, more strokes: ComputedSlabs %s, expected 0 (kept codes)"
            % field(output(streamed, 0), "ComputedSlabs"))
    if precision == "Float":
        for name in four:
            T.check(np.array_equal(new_full[name], four[name]), "streamed, more strokes: %s is not the whole-volume path's" % name)
    expected = strided(new_full)
    for name in expected:
        T.check(np.array_equal(preview_first[name], expected[name]),
                "streamed, more strokes: the preview made before the full output is not the new forest's (%s)" % name)
    check_preview(streamed, new_full, "streamed path, more strokes, %s" % precision)
    Delete(streamed)
    Delete(streamed_features)

# 3. a volume within PreviewVoxels needs no preview: the port's whole extent is empty
small = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=12, StreamVoxels=-1)
small.UpdatePipeline()
small.UpdatePropertyInformation()
T.check(small.GetPropertyValue("PreviewStride") == 1, "default PreviewVoxels on %dx%dx%d: stride %s, expected 1"
        % (NX, NY, NZ, small.GetPropertyValue("PreviewStride")))
T.check(output(small, 1).GetNumberOfPoints() == 0 and field(output(small, 1), "PreviewStride") == 0,
        "a volume within PreviewVoxels: the preview port should be empty")
print("ForestPreview: OK")
