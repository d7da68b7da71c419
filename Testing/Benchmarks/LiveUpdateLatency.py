"""Stroke end -> updated rendering with live update on, and where the time goes: what the
painting panel does when a stroke ends (the Seed Editor gets one more stroke, the Forest
Classifier re-trains and predicts on its cached quantised features, the views render: the
painted slice with its seeds, and the Probabilistic Volume, which recomposes the classes).

    Scripts/with-xvfb.sh pvbatch LiveUpdateLatency.py --plugin <SparseVR.so> [--sizes 64,128]
        [--strokes 6] [--view 400]

Per size: BallsAndRods n^3 (noise 0.3), the default features (Hierarchical CSC Features,
computed once, not timed), a Seed Editor with three classes and one stroke each, the Forest
Classifier as Classify sets it up (30 trees; --trees), two render views of --view pixels (the slice with the seeds
overlay; the Probabilistic Volume). After a warm-up stroke (the forest quantises the features
once), each of --strokes new strokes (a dab on a random voxel of each class in turn, on the slice where all three classes show) is timed:
seeds (Seed Editor), train and predict (as the forest reports them), the rest of the forest's
update (copying the output, data information), recomposition and the frames. Recomposition is
the extra time of the classification view's first frame after the update over a frame with
nothing changed. Medians in seconds; the load average is printed (2 cores shared).
"""

import argparse
import os
import statistics
import time

from paraview import servermanager
from paraview.simple import *

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", default=os.environ.get("SPARSEVR_PLUGIN"))
parser.add_argument("--sizes", default="64,128")
parser.add_argument("--strokes", type=int, default=6)
parser.add_argument("--view", type=int, default=400)
parser.add_argument("--trees", type=int, default=30, help="forest size (Classify's: 30)")
args, _ = parser.parse_known_args()
LoadPlugin(args.plugin, remote=False, ns=globals())


def field(proxy, name):
    array = proxy.GetDataInformation().DataInformation.GetFieldDataInformation().GetArrayInformation(name)
    return array.GetComponentRange(0)[0] if array else float("nan")


def clock(fn):
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


for n in [int(s) for s in args.sizes.split(",")]:
    scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[n, n, n], NoiseLevel=0.3)
    features = HierarchicalCSCFeatures(Input=scene)
    feature_seconds = clock(features.UpdatePipeline)
    editor = SeedEditor(Input=scene)
    editor.ClassNames = ["background", "balls", "rods"]
    # one stroke per class, where the middle slice has each (found from the scene's labels)
    from vtkmodules.util.numpy_support import vtk_to_numpy
    labels = vtk_to_numpy(servermanager.Fetch(scene).GetPointData().GetArray("TrueLabel")).reshape(n, n, n)
    k = max(range(n), key=lambda k: min((labels[k] == c).sum() for c in (1, 2, 3)))
    z = float(k)
    truth = labels[k]
    strokes = []
    for label in (1, 2, 3):
        ys, xs = (truth == label).nonzero()
        if len(xs) == 0:
            ys, xs = (truth > 1).nonzero()
        i = len(xs) // 2
        strokes += [0, label, 1.5, 2, 1, float(xs[i]), float(ys[i]), z]
    editor.Strokes = strokes
    forest = ForestClassifier(Input=features, Seeds=editor, NumberOfTrees=args.trees)

    paint = CreateView("RenderView")
    paint.ViewSize = [args.view, args.view]
    paint.OrientationAxesVisibility = 0
    slice_display = Show(scene, paint)
    slice_display.SetRepresentationType("Slice")
    slice_display.Slice = k
    overlay = Show(editor, paint)
    overlay.SetRepresentationType("Slice")
    overlay.Slice = k
    ColorBy(overlay, ("POINTS", "Seeds"))
    classified = CreateView("RenderView")
    classified.ViewSize = [args.view, args.view]
    classified.OrientationAxesVisibility = 0
    import sparsevr_volume
    display = sparsevr_volume.show(forest, classified)
    ResetCamera(paint)
    ResetCamera(classified)
    Render(paint)
    Render(classified)

    rows = []
    import random
    rng = random.Random(7)
    for s in range(args.strokes + 1):
        label = 1 + s % 3
        ys, xs = (truth == label).nonzero()
        i = rng.randrange(len(xs))
        # a dab on a voxel of the class (what a user adds where the classification is wrong)
        editor.Strokes = list(editor.Strokes) + [0, label, 1.0, 2, 1, float(xs[i]), float(ys[i]), z]
        start = time.perf_counter()
        seeds = clock(editor.UpdatePipeline)
        forest_update = clock(forest.UpdatePipeline)
        paint_frame = clock(lambda: Render(paint))
        classified_frame = clock(lambda: Render(classified))
        total = time.perf_counter() - start
        # the same frame again, nothing changed: the frame alone
        camera = classified.GetActiveCamera()
        camera.Azimuth(0.01)
        plain_frame = clock(lambda: Render(classified))
        camera.Azimuth(-0.01)
        train, predict = field(forest, "TrainSeconds"), field(forest, "PredictSeconds")
        recomputed = forest.GetDataInformation().DataInformation.GetFieldDataInformation().GetArrayInformation("Recomputed")
        if s == 0:
            print("n=%d warm-up stroke (quantises the features once): %.3f s" % (n, total))
            continue
        rows.append(dict(total=total, seeds=seeds, train=train, predict=predict,
                         forest_rest=forest_update - train - predict,
                         recompose=max(0.0, classified_frame - plain_frame), frames=paint_frame + plain_frame))

    med = {k: statistics.median(r[k] for r in rows) for k in rows[0]}
    print("n=%d (%d^3 voxels, %d features computed in %.1f s, %d trees): stroke end -> both views rendered: "
          "%.3f s median over %d strokes" % (n, n, len(features.PointData) - 2, feature_seconds,
                                             field(forest, "NumberOfTrees"), med["total"], len(rows)))
    print("  seeds %.3f | train %.3f | predict %.3f | forest output and data information %.3f | "
          "recomposition %.3f | frames (slice view + volume view) %.3f"
          % (med["seeds"], med["train"], med["predict"], med["forest_rest"], med["recompose"], med["frames"]))
    print("  load average %s" % " ".join("%.2f" % l for l in os.getloadavg()))
