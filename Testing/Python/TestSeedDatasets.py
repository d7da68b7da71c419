"""Seeds From Labels and Scribble produce seed datasets with seeds where they belong."""

import numpy as np
from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())

dims = [48, 48, 40]
scene = SyntheticScene(Scene="Alphabet", Dimensions=dims, NoiseLevel=0.3)
truth = T.point_array(scene, "TrueLabel").reshape(dims[::-1])  # numpy order z, y, x

# --- Seeds From Labels -------------------------------------------------------------------
seeds = SeedsFromLabels(Input=scene, NumberOfSlices=3, ErosionRadius=1, MaxSeedsPerClassAndSlice=50,
                        RandomSeed=7)
out = servermanager.Fetch(seeds)
s = T.point_array(seeds, "Seeds").reshape(dims[::-1])
T.check(out.GetPointData().GetArray("Seeds").GetDataTypeAsString() == "int", "Seeds must be int")
slices = sorted(T.field_array(out, "SeedSlices").tolist())
T.check(len(slices) == 3, "three slices expected, got %s" % slices)
seeded_z = sorted(set(np.nonzero(s)[0].tolist()))
T.check(seeded_z == slices, "seeds on slices %s, reported %s" % (seeded_z, slices))
T.check(np.all(s[s > 0] == truth[s > 0]), "every seed must carry its voxel's true class")
for c in range(1, 6):
    count = int((s == c).sum())
    T.check(0 < count <= 3 * 50, "class %d has %d seeds, expected 1..150" % (c, count))
    T.check(count == int(T.field_array(out, "SeedsPerClass")[c - 1]), "SeedsPerClass disagrees")
# eroded by one voxel: every seed's 3x3x3 neighbourhood is its own class
z, y, x = np.nonzero(s)
for k, j, i in zip(z, y, x):
    block = truth[max(k - 1, 0):k + 2, max(j - 1, 0):j + 2, max(i - 1, 0):i + 2]
    T.check(np.all(block == truth[k, j, i]), "seed at %d %d %d is on a boundary" % (i, j, k))
T.check(T.field_array(out, "LabelNames") == ["background", "a", "c", "g", "h"],
        "LabelNames must travel with the seeds")
T.check("Intensity" in [out.GetPointData().GetArrayName(a) for a in range(out.GetPointData().GetNumberOfArrays())],
        "the input's arrays pass through")
# the input is not modified
T.check(servermanager.Fetch(scene).GetPointData().GetArray("Seeds") is None,
        "Seeds From Labels modified its input")

# --- Scribble ------------------------------------------------------------------------------
# a horizontal stroke across the letters' plane, then an overlapping vertical one that wins
line1 = PolyLineSource(Points=[2.0, 10.0, 20.0, 45.0, 10.0, 20.0])
line2 = PolyLineSource(Points=[20.0, 2.0, 20.0, 20.0, 45.0, 20.0])
first = Scribble(Input=scene, Strokes=[line1], Label=2, BrushRadius=1.5)
both = Scribble(Input=first, Strokes=[line2], Label=3, BrushRadius=1.5)
a = T.point_array(first, "Seeds").reshape(dims[::-1])
b = T.point_array(both, "Seeds").reshape(dims[::-1])
zz, yy, xx = np.meshgrid(np.arange(dims[2]), np.arange(dims[1]), np.arange(dims[0]), indexing="ij")
# distance of each voxel centre to the first segment (from x=2 to x=45 at y=10, z=20)
tx = np.clip(xx, 2.0, 45.0)
d1 = np.sqrt((xx - tx) ** 2 + (yy - 10.0) ** 2 + (zz - 20.0) ** 2)
T.check(np.array_equal(a == 2, d1 <= 1.5 + 1e-9), "first stroke: seeds must be the voxels within the brush")
T.check(set(np.unique(a).tolist()) == {0, 2}, "first stroke writes only its label")
ty = np.clip(yy, 2.0, 45.0)
d2 = np.sqrt((xx - 20.0) ** 2 + (yy - ty) ** 2 + (zz - 20.0) ** 2)
T.check(np.array_equal(b == 3, d2 <= 1.5 + 1e-9), "second stroke: its voxels have its label")
T.check(np.array_equal(b == 2, (d1 <= 1.5 + 1e-9) & ~(d2 <= 1.5 + 1e-9)),
        "the later stroke wins where strokes overlap; elsewhere the first stroke's seeds stay")
T.check(servermanager.Fetch(first).GetPointData().GetArray("Seeds").GetRange() == (0.0, 2.0),
        "chaining must not modify the upstream Scribble's output")

# Scribble on top of simulated seeds keeps them, and label 0 erases
erase = Scribble(Input=seeds, Strokes=[PolyLineSource(Points=[0.0, 0.0, float(slices[0]),
                                                                47.0, 47.0, float(slices[0])])],
                 Label=0, BrushRadius=3.0)
e = T.point_array(erase, "Seeds").reshape(dims[::-1])
T.check(e.sum() < s.sum() and np.all((e == s) | (e == 0)), "label 0 must erase seeds and nothing else")
print("seed datasets OK")
