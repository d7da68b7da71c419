"""Seed Editor: brush, erase and region grow strokes land where they are painted (only on the
slice they were painted on, at several slice positions and on an anisotropic grid), classes get
their names and colours, removing the last stroke undoes it, bad strokes are reported by index
while the valid ones apply, pieces are painted on their own, and the inputs are never modified."""

import math

import numpy as np
from paraview import servermanager
from paraview.simple import *
from vtkmodules.util.numpy_support import vtk_to_numpy

import sparsevr_testing as T

T.load_plugin(globals())

BRUSH, ERASE, GROW = 0, 1, 2


def stroke(kind, label, radius, axis, *points):
    values = [kind, label, radius, axis, len(points)]
    for p in points:
        values.extend(p)
    return values


def grow(label, axis, point, tolerance, max_radius=0.0):
    return stroke(GROW, label, 0.0, axis, point) + [tolerance, max_radius]


def seeds_of(editor, dims):
    """The seed array in numpy order (z, y, x)."""
    return T.point_array(editor, "Seeds").reshape(dims[::-1])


def run_quietly(editor):
    """Updates, returning the captured error text (the test fails on printed errors)."""
    with T.ErrorCatcher() as errors:
        editor.UpdatePipeline()
        return errors.text()


dims = [40, 36, 30]
scene = SyntheticScene(Scene="Alphabet", Dimensions=dims, NoiseLevel=0.2)
editor = SeedEditor(Input=scene)
T.check(list(editor.ClassNames) == ["background", "foreground"], "default classes: %s" % list(editor.ClassNames))
editor.ClassNames = ["background", "a", "c"]
before_input = T.point_array(scene, "Intensity").copy()

# --- brush: only on the slice nearest to the points, at several positions, on every axis -----
for axis in (0, 1, 2):
    for position in (0.0, 3.4, 11.51, 17.0, dims[axis] - 1.2):
        a, b = [4.0, 5.0, 6.0], [30.0, 28.0, 25.0]
        a[axis] = b[axis] = position
        editor.Strokes = stroke(BRUSH, 2, 1.5, axis, a, b)
        s = seeds_of(editor, dims)
        painted = np.argwhere(s == 2)  # rows (z, y, x)
        T.check(len(painted) > 20, "axis %d at %g painted %d voxels" % (axis, position, len(painted)))
        slices = set(painted[:, 2 - axis].tolist())
        T.check(slices == {int(math.floor(position + 0.5))},
                "axis %d at %g: painted slices %s" % (axis, position, sorted(slices)))
        T.check(set(np.unique(s).tolist()) == {0, 2}, "a brush writes only its class")

# --- classes, colours, several strokes, later strokes win ----------------------------------
editor.ClassColors = [0.5, 0.5, 0.5, 1.0, 0.0, 0.0]  # class 3 has no colour: the default one
horizontal = stroke(BRUSH, 2, 2.0, 2, [3, 18, 15], [36, 18, 15])
vertical = stroke(BRUSH, 3, 2.0, 2, [20, 3, 15], [20, 32, 15])
editor.Strokes = horizontal + vertical
out = servermanager.Fetch(editor)
s = seeds_of(editor, dims)
T.check(s[15, 18, 20] == 3 and s[15, 18, 5] == 2 and s[15, 5, 20] == 3, "later strokes must win")
T.check(T.field_array(out, "LabelNames") == ["background", "a", "c"], "LabelNames from ClassNames")
colors = T.field_array(out, "ClassColors").reshape(-1, 3)
T.check(np.allclose(colors[0], [0.5, 0.5, 0.5]) and np.allclose(colors[1], [1, 0, 0]), "given colours: %s" % colors)
T.check(colors.shape == (3, 3) and np.all((colors[2] >= 0) & (colors[2] <= 1)) and not np.allclose(colors[2], colors[1]),
        "class 3 gets a default colour of its own: %s" % colors)
per_class = T.field_array(out, "SeedsPerClass")
T.check(list(per_class) == [0, int((s == 2).sum()), int((s == 3).sum())], "SeedsPerClass %s" % per_class)
T.check(int(T.field_array(out, "SeededClasses")[0]) == 2, "two classes have seeds")
T.check(out.GetPointData().GetNumberOfArrays() == 1, "the output is the seed volume alone")
T.check(out.GetPointData().GetArray("Seeds").GetDataTypeAsString() == "int", "Seeds must be int")

# --- undo = remove the last stroke ---------------------------------------------------------
only_first = s.copy()
editor.Strokes = horizontal
first = seeds_of(editor, dims)
editor.Strokes = horizontal + vertical + stroke(BRUSH, 2, 3.0, 2, [10, 10, 15])
editor.Strokes = horizontal + vertical
T.check(np.array_equal(seeds_of(editor, dims), only_first), "removing the last stroke must undo it")
T.check(not np.array_equal(first, only_first), "the strokes differ")

# --- erase: class 0 clears any class, class c only class c ---------------------------------
editor.Strokes = horizontal + vertical + stroke(ERASE, 0, 3.0, 2, [20, 18, 15])
s = seeds_of(editor, dims)
T.check(s[15, 18, 20] == 0 and s[15, 18, 17] == 0 and s[15, 18, 5] == 2, "erase class 0 clears around the point")
editor.Strokes = horizontal + vertical + stroke(ERASE, 3, 50.0, 2, [20, 18, 15])
s = seeds_of(editor, dims)
T.check(not np.any(s == 3) and np.array_equal(s == 2, only_first == 2), "erase class 3 clears class 3 only")
editor.Strokes = horizontal + vertical + stroke(ERASE, 0, 50.0, 2, [20, 18, 16])
T.check(np.array_equal(seeds_of(editor, dims), only_first), "erasing on another slice changes nothing")

# --- region grow: the letter under the point, on its slice or in 3D ------------------------
truth = T.point_array(scene, "TrueLabel").reshape(dims[::-1])
letters = np.argwhere(truth[15] > 1)
y, x = (int(v) for v in letters[len(letters) // 2])
letter = truth[15, y, x]
editor.Strokes = grow(2, 2, [float(x), float(y), 15.0], 1.0)
s = seeds_of(editor, dims)
grown = s == 2
T.check(set(np.argwhere(grown)[:, 0].tolist()) == {15}, "a slice region grow stays on its slice")
inside = (truth[15] == letter)[grown[15]].mean()
T.check(grown[15].sum() >= 20 and inside > 0.9,
        "slice grow: %d voxels, %.2f of them in letter %d" % (grown[15].sum(), inside, letter))
editor.Strokes = grow(2, -1, [float(x), float(y), 15.0], 1.0, 6.0)
s = seeds_of(editor, dims)
zz, yy, xx = np.nonzero(s == 2)
T.check(len(set(zz.tolist())) > 3, "a 3D region grow spans slices")
T.check(np.all((xx - x) ** 2 + (yy - y) ** 2 + (zz - 15) ** 2 <= 36 + 1e-6), "maxRadius bounds a 3D grow")

# --- the Seeds input: start from existing seeds on the same grid ---------------------------
simulated = SeedsFromLabels(Input=scene, NumberOfSlices=2, MaxSeedsPerClassAndSlice=20)
start = seeds_of(simulated, dims)
on_top = SeedEditor(Input=scene, Seeds=simulated)
on_top.ClassNames = ["background", "a", "c", "g", "h"]
on_top.Strokes = horizontal
s = seeds_of(on_top, dims)
T.check(np.all(s[first == 2] == 2) and np.array_equal(s[first != 2], start[first != 2]),
        "strokes are painted on top of the Seeds input")
other = SyntheticScene(Scene="Alphabet", Dimensions=[40, 36, 31])
wrong = SeedEditor(Input=scene, Seeds=SeedsFromLabels(Input=other))
text = run_quietly(wrong)
T.check("The Seeds input is not on the Input volume's grid" in text and "extent 0..39 0..35 0..30" in text, text)

# --- anisotropic spacing: strokes land on the nearest slice, the forest accepts the grid ---
spacing = [1.62, 1.48, 2.54]
adims = [24, 26, 20]
aniso = SyntheticScene(Scene="BallsAndRods", Dimensions=adims, Spacing=spacing, NoiseLevel=0.2)
aeditor = SeedEditor(Input=aniso)
aeditor.ClassNames = ["background", "balls", "rods"]
for axis in (0, 1, 2):
    for fraction in (0.0, 0.3, 0.7):
        plane = (9 + fraction) * spacing[axis]
        a, b = [2.0, 3.0, 4.0], [30.0, 33.0, 40.0]
        a[axis] = b[axis] = plane
        for radius in (0.0, 0.5):
            aeditor.Strokes = stroke(BRUSH, 2, radius, axis, a, b)
            s = seeds_of(aeditor, adims)
            painted = np.argwhere(s == 2)
            T.check(len(painted) > 10, "anisotropic axis %d: %d voxels" % (axis, len(painted)))
            slices = set(painted[:, 2 - axis].tolist())
            T.check(slices == {9 if fraction < 0.5 else 10},
                    "anisotropic axis %d at %.1f spacing past slice 9 (radius %g): slices %s"
                    % (axis, fraction, radius, sorted(slices)))
aeditor.Strokes = (stroke(BRUSH, 1, 1.0, 2, [2, 3, 20.5], [35, 3, 20.5]) +
                   stroke(BRUSH, 2, 1.0, 2, [5, 20, 20.5], [30, 20, 20.5]) +
                   stroke(BRUSH, 3, 1.0, 2, [5, 30, 20.5], [30, 30, 20.5]))
forest = ForestClassifier(Input=IntensityFeatures(Input=aniso), Seeds=aeditor, NumberOfTrees=5)
with T.ErrorCatcher() as errors:
    forest.UpdatePipeline()
    T.check(errors.text() == "", "the forest must accept the Seed Editor's grid:\n" + errors.text())
T.check(forest.GetDataInformation().GetNumberOfPoints() == adims[0] * adims[1] * adims[2], "forest ran")

# --- bad strokes: a message naming each, the valid strokes still apply ---------------------
nan = float("nan")
good = stroke(BRUSH, 2, 1.5, 2, [5, 5, 10], [15, 5, 10])
cases = [
    (good + stroke(BRUSH, 9, 1.0, 2, [5, 20, 10]) + stroke(BRUSH, 3, 1.0, 2, [5, 25, 10]),
     ["stroke 1 (brush) has class 9, but ClassNames names 3 classes"], 2),
    (good + stroke(BRUSH, 2, 1.0, 2, [nan, 20, 10]) + stroke(BRUSH, 3, 1.0, 2, [5, 25, 10]),
     ["stroke 1 (brush) holds nan"], 2),
    (good + stroke(5, 2, 1.0, 2, [5, 20, 10]) + stroke(BRUSH, 3, 1.0, 2, [5, 25, 10]),
     ["stroke 1 has kind 5", "Strokes from 1 on are ignored"], 1),
    (good + [0, 2, 1.0, 2, 4, 1, 2, 3], ["stroke 1 (brush, 4 points) needs 17 values but the list has only 8 left"], 1),
    (good + stroke(BRUSH, 2, 1.0, 2, [5, 20, 90]) + stroke(BRUSH, 3, 1.0, -1, [500, 20, 10]) +
     stroke(BRUSH, 3, 1.0, 2, [5, 25, 10]),
     ["stroke 1 (brush) lies outside the volume: it is on slice 90 along z", "stroke 2 (brush) lies outside the volume"],
     2),
    (good + grow(3, 2, [5, 25, 10], nan), ["stroke 1 (region grow) holds nan"], 1),
]
for values, fragments, applied in cases:
    editor.Strokes = values
    text = run_quietly(editor)
    for fragment in fragments:
        T.check(fragment in text, "expected %r in:\n%s" % (fragment, text))
    T.check("applied %d stroke(s)" % applied in text, "expected %d strokes applied:\n%s" % (applied, text))
    s = seeds_of(editor, dims)
    T.check(s[10, 5, 10] == 2, "the valid first stroke must still apply (%s)" % fragments[0])
    T.check(not np.any(s[10, 20, :] != 0), "the bad stroke must change nothing (%s)" % fragments[0])
# a class without a name: its strokes are refused by index, the others apply
editor.ClassNames = ["background", "", "c"]
editor.Strokes = good + stroke(BRUSH, 3, 1.0, 2, [5, 25, 10])
text = run_quietly(editor)
T.check("class 2 has no name in ClassNames" in text and "stroke 0 (brush) has class 2, which has no name" in text, text)
s = seeds_of(editor, dims)
T.check(not np.any(s == 2) and s[10, 25, 5] == 3, "strokes of an unnamed class are not applied, the others are")
# a bad colour is reported, not silently replaced
editor.ClassNames = ["background", "a", "c"]
editor.ClassColors = [0.5, 0.5, 0.5, 2.0, 0.0, 0.0]
text = run_quietly(editor)
T.check("ClassColors gives class 2 the colour 2 0 0" in text, text)
editor.ClassColors = []

# --- region grow needs its array: named when missing, the other strokes apply --------------
editor.Scalars = "NoSuchArray"
editor.Strokes = good + grow(3, 2, [20, 18, 15], 1.0)
text = run_quietly(editor)
T.check("Region grows compare the Scalars array: The input has no array 'NoSuchArray' (Scalars)" in text and "Point arrays that would work: Intensity" in text, text)
T.check(seeds_of(editor, dims)[10, 5, 10] == 2, "the brush stroke applies without the region grow's array")
editor.Scalars = "Intensity"

# --- pieces: any requested extent is painted on its own; region grows take the whole -------
editor.Strokes = horizontal + vertical + stroke(BRUSH, 2, 2.5, -1, [10, 10, 10])
whole = seeds_of(editor, dims)
algorithm = editor.GetClientSideObject()
for extent in ([0, 19, 0, 35, 0, 29], [20, 39, 10, 25, 14, 16], [5, 30, 0, 35, 15, 15]):
    algorithm.Modified()  # else a whole output already there satisfies the request
    algorithm.UpdateExtent(extent)
    piece = algorithm.GetOutputDataObject(0)
    T.check(list(piece.GetExtent()) == extent, "piece extent %s for %s" % (list(piece.GetExtent()), extent))
    values = vtk_to_numpy(piece.GetPointData().GetArray("Seeds")).reshape(
        extent[5] - extent[4] + 1, extent[3] - extent[2] + 1, extent[1] - extent[0] + 1)
    T.check(np.array_equal(values, whole[extent[4]:extent[5] + 1, extent[2]:extent[3] + 1, extent[0]:extent[1] + 1]),
            "piece %s differs from the whole" % extent)
editor.Strokes = horizontal + grow(3, 2, [float(x), float(y), 15.0], 1.0)
whole = seeds_of(editor, dims)
algorithm.Modified()
algorithm.UpdateExtent([0, 39, 0, 35, 14, 16])
piece = algorithm.GetOutputDataObject(0)
values = vtk_to_numpy(piece.GetPointData().GetArray("Seeds")).reshape(3, 36, 40)
T.check(list(piece.GetExtent()) == [0, 39, 0, 35, 14, 16] and np.array_equal(values, whole[14:17]),
        "a piece with a region grow is cut from the whole")

# --- SeedsPerClass, SeededClasses and the cached range of Seeds are those of the output's ---
# values, whatever the path: strokes on zeros (counted in the box they changed), erases, region
# grows, a Seeds input to start from, pieces, every voxel labeled (the range then starts above 0)


def check_counts(data, where):
    values = vtk_to_numpy(data.GetPointData().GetArray("Seeds"))
    per_class = [int(n) for n in T.field_array(data, "SeedsPerClass")]
    counts = np.bincount(values, minlength=len(per_class) + 1)[1:]
    T.check(per_class == counts.tolist(), "%s: SeedsPerClass %s, the output holds %s" % (where, per_class, counts.tolist()))
    T.check(int(T.field_array(data, "SeededClasses")[0]) == int((counts > 0).sum()), "%s: SeededClasses" % where)
    cached = data.GetPointData().GetArray("Seeds").GetRange(0)
    T.check(cached == (float(values.min()), float(values.max())),
            "%s: the Seeds range %s, its values %s..%s" % (where, cached, values.min(), values.max()))


everywhere = stroke(BRUSH, 2, 100.0, -1, [20, 18, 15])
for name, strokes in [("no stroke", []), ("two strokes", horizontal + vertical),
                      ("strokes and erases", horizontal + vertical + stroke(ERASE, 0, 3.0, 2, [20, 18, 15])
                       + stroke(ERASE, 3, 50.0, 2, [20, 18, 15])),
                      ("an erase alone", stroke(ERASE, 0, 3.0, 2, [20, 18, 15])),
                      ("a slice grow", horizontal + grow(3, 2, [float(x), float(y), 15.0], 1.0)),
                      ("a 3D grow", grow(2, -1, [float(x), float(y), 15.0], 1.0, 6.0) + vertical),
                      ("every voxel", everywhere), ("every voxel, then a stroke", everywhere + vertical)]:
    editor.Strokes = strokes
    check_counts(servermanager.Fetch(editor), name)
    on_top.Strokes = strokes
    check_counts(servermanager.Fetch(on_top), name + " on a Seeds input")
    algorithm.Modified()
    algorithm.UpdateExtent([5, 30, 0, 35, 14, 16])
    check_counts(algorithm.GetOutputDataObject(0), name + " in a piece")

# --- the input is never modified -----------------------------------------------------------
data = servermanager.Fetch(scene)
T.check(data.GetPointData().GetArray("Seeds") is None, "the Seed Editor added an array to its input")
T.check(np.array_equal(T.point_array(scene, "Intensity"), before_input), "the input's intensity changed")
print("Seed Editor OK")

# --- a state file keeps the classes and strokes: loading it paints the same seeds ----------
import os
editor.ClassNames = ["background", "a", "c"]
editor.ClassColors = [0.5, 0.5, 0.5, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
editor.Strokes = horizontal + vertical + stroke(ERASE, 3, 2.0, 2, [20, 10, 15])
painted = seeds_of(editor, dims)
state = os.path.join(T.temp_dir(), "TestSeedEditor.pvsm")
SaveState(state)
ResetSession()  # the plugin stays loaded
LoadState(state)
restored = FindSource("SeedEditor1")
T.check(list(restored.ClassNames) == ["background", "a", "c"], "the state keeps the classes: %s" % list(restored.ClassNames))
T.check(len(restored.Strokes) == len(horizontal + vertical) + 8, "the state keeps the strokes")
T.check(np.array_equal(seeds_of(restored, dims), painted), "the state file must reproduce the painted seeds")
print("Seed Editor state round trip OK")
