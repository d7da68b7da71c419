"""In pvbatch: strokes on an oblique volume (a direction matrix,
30 degrees about z) land on the voxels under them in the Seed Editor and Scribble; seeds on
another grid (origin 10 voxels off, or another direction) are refused by the Seed Editor, the
Forest Classifier and Hierarchical CSC Features' Auto with one message naming both grids; a Seeds
input holding -3 is refused; Classification Accuracy explains truth -1 and an all-0 truth; and
strokes far outside the volume (x = 3e9, ends at +-1e300) are refused or paint their part inside,
with their real coordinates in the messages. Before the fix the far strokes took 45 s to over
120 s each and painted nothing."""

import math

import numpy as np
from paraview import servermanager
from paraview.simple import *
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

import sparsevr_testing as T

T.load_plugin(globals())

DIMS = (20, 16, 8)
ORIGIN = (1.0, 2.0, 3.0)
SPACING = (1.0, 1.2, 1.5)
C, S = math.cos(math.radians(30)), math.sin(math.radians(30))
ROTATED = (C, -S, 0.0, S, C, 0.0, 0.0, 0.0, 1.0)


def image(dims=DIMS, origin=ORIGIN, spacing=SPACING, direction=ROTATED, arrays=None):
    """A TrivialProducer of an image with the given grid and point arrays (numpy, x fastest)."""
    data = vtkImageData()
    data.SetDimensions(*dims)
    data.SetOrigin(*origin)
    data.SetSpacing(*spacing)
    data.SetDirectionMatrix(*direction)
    n = dims[0] * dims[1] * dims[2]
    arrays = arrays or {"Intensity": np.linspace(0.0, 1.0, n, dtype=np.float32)}
    for name, values in arrays.items():
        a = numpy_to_vtk(np.ascontiguousarray(values), deep=1)
        a.SetName(name)
        data.GetPointData().AddArray(a)
    data.GetPointData().SetActiveScalars(list(arrays)[0])
    producer = TrivialProducer()
    producer.GetClientSideObject().SetOutput(data)
    producer.UpdatePipeline()
    return producer, data


def world_of(data, ijk):
    p = [0.0, 0.0, 0.0]
    data.TransformIndexToPhysicalPoint(ijk[0], ijk[1], ijk[2], p)
    return p


def labeled(proxy, array, label, dims):
    out = servermanager.Fetch(proxy)
    values = vtk_to_numpy(out.GetPointData().GetArray(array)).reshape(dims[::-1])
    return sorted(tuple(int(c) for c in v[::-1]) for v in np.argwhere(values == label)), out


def update(proxy):
    with T.ErrorCatcher() as errors:
        proxy.UpdatePipeline()
        return errors.text()


volume, data = image()
target = world_of(data, (10, 5, 4))

# --- item 1: the Seed Editor and Scribble on an oblique volume ---------------------------------
editor = SeedEditor(Input=volume)
for axis in (2, 0, -1):
    editor.Strokes = [0, 1, 0.0, axis, 1] + target
    voxels, out = labeled(editor, "Seeds", 1, DIMS)
    T.check(voxels == [(10, 5, 4)], "Seed Editor stroke on axis %d at voxel (10, 5, 4) painted %s" % (axis, voxels))
T.check(out.GetDirectionMatrix().GetElement(0, 1) == data.GetDirectionMatrix().GetElement(0, 1),
        "the seeds keep the volume's direction matrix")
# a slice stroke along the image's own x axis paints that row, on the image's slice
editor.Strokes = [0, 1, 0.0, 2, 2] + world_of(data, (3, 7, 2)) + world_of(data, (15, 7, 2))
voxels, _ = labeled(editor, "Seeds", 1, DIMS)
T.check(voxels == sorted((i, 7, 2) for i in range(3, 16)), "the row along the image's x axis: %s" % voxels)

dot = PolyLineSource(Points=target + target)
scribble = Scribble(Input=volume, Strokes=[dot], BrushRadius=0.0)
voxels, _ = labeled(scribble, "Seeds", 1, DIMS)
T.check(voxels == [(10, 5, 4)], "Scribble at voxel (10, 5, 4) painted %s" % voxels)
print("oblique volume: Seed Editor (axes 2, 0, -1, a row) and Scribble paint the voxel under the stroke")

# features filter in voxel space with the spacing along the image's axes: the same on a rotated
# volume as on the straight one (every feature is rotation invariant or along the image's axes);
# a direction matrix that scales an axis is refused by name
straight_volume, _ = image(direction=(1, 0, 0, 0, 1, 0, 0, 0, 1))
for make in (lambda v: FilterBankFeatures(Input=v, Scales=[1.0]), lambda v: IntensityFeatures(Input=v)):
    rotated, plain = servermanager.Fetch(make(volume)), servermanager.Fetch(make(straight_volume))
    names = [plain.GetPointData().GetArrayName(i) for i in range(plain.GetPointData().GetNumberOfArrays())]
    T.check(len(names) > 2 and all(np.array_equal(vtk_to_numpy(rotated.GetPointData().GetArray(a)),
                                                  vtk_to_numpy(plain.GetPointData().GetArray(a))) for a in names),
            "features on the rotated volume differ from the straight one's")
scaled, _ = image(direction=(2, 0, 0, 0, 1, 0, 0, 0, 1))
for proxy, name in ((FilterBankFeatures(Input=scaled, Scales=[1.0]), "Filter Bank Features"),
                    (IntensityFeatures(Input=scaled), "Intensity Features")):
    text = update(proxy)
    T.check(name + " filters along the image's axes with its spacing, but the volume's direction matrix" in text and
            "direction 2 0 0; 0 1 0; 0 0 1) is not a rotation" in text, text)
print("features: the same on the rotated volume, a scaling direction matrix refused")

# --- item 4: one same-grid check, naming both grids --------------------------------------------
n = DIMS[0] * DIMS[1] * DIMS[2]
two_classes = np.where(np.arange(n) % DIMS[0] < 10, 1, 2).astype(np.int32)
shifted_origin = (ORIGIN[0] + 10 * SPACING[0], ORIGIN[1], ORIGIN[2])
shifted, _ = image(origin=shifted_origin, arrays={"Seeds": two_classes})
straight, _ = image(direction=(1, 0, 0, 0, 1, 0, 0, 0, 1), arrays={"Seeds": two_classes})
features = IntensityFeatures(Input=volume, Method="Kniss3")
for seeds, differs in ((shifted, "origin 11 2 3"), (straight, "direction identity")):
    grids = ("dims 20 x 16 x 8 (extent 0..19 0..15 0..7), origin 1 2 3, spacing 1 1.2 1.5, direction 0.866025 -0.5 0;",
             differs)
    cases = ((SeedEditor(Input=volume, Seeds=seeds), "The Seeds input is not on the Input volume's grid (Input volume: "),
             (ForestClassifier(Input=features, Seeds=seeds), "The Seeds dataset is not on the Input's grid (Input: "),
             (HierarchicalCSCFeatures(Input=features, Seeds=seeds, Auto=1),
              "The Seeds input is not on the Input's grid (Input: "))
    for proxy, start in cases:
        text = update(proxy)
        for expected in (start,) + grids:
            T.check(expected in text, "%s: expected %r in %r" % (proxy.GetXMLName(), expected, text))
print("seeds 10 voxels off and seeds without the direction: refused by the Seed Editor, the Forest and Auto")

# --- item 6: seed values -------------------------------------------------------------------
minus_three, _ = image(arrays={"Seeds": np.where(np.arange(n) == 37, -3, 0).astype(np.int32)})
text = update(SeedEditor(Input=volume, Seeds=minus_three))
T.check("The Seeds input's seed array 'Seeds' holds the label -3 at point 37" in text and
        "seed labels are 0 (not labeled) or classes 1, 2, ..." in text, text)

scene = SyntheticScene(Scene="Alphabet", Dimensions=[16, 16, 16], NoiseLevel=0.2)
negative = Calculator(Input=scene, Function="TrueLabel - 2*(coordsZ < 2)*TrueLabel - (coordsZ < 2)",
                      ResultArrayName="Truth", ResultArrayType="Int")
accuracy = ClassificationAccuracy(Input=negative, PredictedArray="TrueLabel", TrueArray="Truth")
text = update(accuracy)
notes = T.field_array(servermanager.Fetch(accuracy), "AccuracyNotes")
T.check("voxel(s) have a negative true label" in text and any("negative true label" in s for s in notes),
        "truth -1: warned %r, notes %r" % (text, notes))
zero = Calculator(Input=scene, Function="0", ResultArrayName="Truth", ResultArrayType="Int")
accuracy = ClassificationAccuracy(Input=zero, PredictedArray="TrueLabel", TrueArray="Truth")
text = update(accuracy)
table = servermanager.Fetch(accuracy)
T.check(math.isnan(table.GetFieldData().GetArray("MeanDice").GetValue(0)), "an all-0 truth scores nothing")
T.check("The true label array labels no voxel (all 4096 voxels have truth 0 or less)" in text and
        "MeanDice are NaN" in T.field_array(table, "AccuracyNotes")[0], text)
print("Seeds -3 refused; truth -1 and an all-0 truth explained")

# --- items 6 and 7: far and huge strokes -------------------------------------------------------------
cube = SyntheticScene(Scene="Alphabet", Dimensions=[16, 16, 16], NoiseLevel=0.2)
far = SeedEditor(Input=cube)
for axis in (2, -1):
    far.Strokes = [0, 1, 2.0, axis, 1, 3e9, 5, 5]
    text = update(far)
    T.check("lies outside the volume" in text and "3e+09" in text and "-1294967296" not in text and
            "2e+09" not in text, "a dab at x = 3e9 on axis %d: %r" % (axis, text))
far.Strokes = [0, 1, 3.0, -1, 2, -1e300, 8, 8, 1e300, 8, 8]
huge, _ = labeled(far, "Seeds", 1, (16, 16, 16))
far.Strokes = [0, 1, 3.0, -1, 2, -40, 8, 8, 40, 8, 8]
tube, _ = labeled(far, "Seeds", 1, (16, 16, 16))
T.check(len(tube) == 16 * 29 and huge == tube, "ends at +-1e300: %d voxels, the tube %d" % (len(huge), len(tube)))
# Scribble: a segment from inside the volume to x = 3e9 paints its part inside
outwards = Scribble(Input=cube, Strokes=[PolyLineSource(Points=[8, 8, 8, 3e9, 8, 8])], BrushRadius=1.0)
inside = Scribble(Input=cube, Strokes=[PolyLineSource(Points=[8, 8, 8, 40, 8, 8])], BrushRadius=1.0)
a, _ = labeled(outwards, "Seeds", 1, (16, 16, 16))
b, _ = labeled(inside, "Seeds", 1, (16, 16, 16))
T.check(len(a) == 8 * 5 + 1 and a == b, "Scribble to x = 3e9 painted %d voxels, to x = 40 %d" % (len(a), len(b)))
print("far strokes refused with their real coordinates; +-1e300 and 3e9 segments paint their part inside")
