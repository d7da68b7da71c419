"""One stroke's overlay update, as the painting panel runs it, on a volume read from disk (e.g. the
256^3 scene of WriteSceneVolume.py): the Seed Editor gets one more stroke and updates, then the
painted slice's view renders its three displays (the grey slice, the seeds, and the prediction on
the slice through Extract Subset, for which the Forest Classifier trains and predicts that slice
only). Not the GUI's figure (the live update also runs ParaView's GUI bookkeeping): the inner loop
for finding where a stroke's time goes, e.g. under `perf record`.

    Scripts/with-xvfb.sh pvbatch Testing/Benchmarks/StrokeOverlayTime.py \\
        --plugin build/lib/paraview-5.11/plugins/SparseVR/SparseVR.so --volume scene-256.vti [--strokes 10]

The features are Intensity Features (cheap to compute; a stroke's cost does not depend on them
beyond the slice's codes), 30 trees as Classify sets up. Per stroke: the seeds' update and the
view's render (train, predict the slice, the representations), in seconds, and their medians;
--save writes the last seeds and the overlay's labels to an .npz (to compare two builds bit for
bit); the load average is printed (2 cores shared).
"""

import argparse
import os
import statistics
import sys
import time

from paraview import servermanager
from paraview.simple import *

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--plugin", default=os.environ.get("SPARSEVR_PLUGIN"))
parser.add_argument("--volume", required=True)
parser.add_argument("--strokes", type=int, default=10)
parser.add_argument("--save", default="")
args, _ = parser.parse_known_args()
LoadPlugin(args.plugin, remote=False, ns=globals())


def clock(fn):
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


reader = XMLImageDataReader(FileName=[args.volume])
reader.UpdatePipeline()
extent = reader.GetDataInformation().DataInformation.GetExtent()
nx, ny, k = extent[1] + 1, extent[3] + 1, (extent[4] + extent[5]) // 2
z = float(k)
editor = SeedEditor(Input=reader)
editor.ClassNames = ["background", "foreground", "third"]
editor.Strokes = [0, 1, 2.0, 2, 2, 0.04 * nx, 0.04 * ny, z, 0.8 * nx, 0.04 * ny, z,
                  0, 2, 2.0, 2, 2, 0.04 * nx, 0.4 * ny, z, 0.8 * nx, 0.4 * ny, z]
forest = ForestClassifier(Input=IntensityFeatures(Input=reader), Seeds=editor, NumberOfTrees=30)
subset = ExtractSubset(Input=forest, VOI=[0, nx - 1, 0, ny - 1, k, k])
view = CreateView("RenderView")
view.ViewSize = [600, 600]
# the grey slice, the seeds, the prediction (its Show is the forest's first run: it quantises)
for source, colour in ((reader, None), (editor, "Seeds"), (subset, "Label")):
    display = Show(source, view)
    display.SetRepresentationType("Slice")
    display.Slice = 0 if source is subset else k
    if colour:
        ColorBy(display, ("POINTS", colour))
ResetCamera(view)
Render(view)

rows = []
for s in range(args.strokes):
    y = (0.08 + 0.02 * s) * ny
    editor.Strokes = list(editor.Strokes) + [0, 1 + s % 3, 2.0, 2, 2, 0.12 * nx, y, z, 0.6 * nx, y, z]
    seconds = clock(editor.UpdatePipeline)
    render = clock(lambda: Render(view))
    rows.append((seconds, render))
    print("stroke %d: seeds %.3f s, render (train, predict the slice, representations) %.3f s, total %.3f s"
          % (s, seconds, render, seconds + render))
    sys.stdout.flush()
print("%s (%d x %d x %d): medians over %d strokes: seeds %.3f s, render %.3f s, total %.3f s; load average %s"
      % (os.path.basename(args.volume), nx, ny, extent[5] + 1, len(rows), statistics.median(r[0] for r in rows),
         statistics.median(r[1] for r in rows), statistics.median(r[0] + r[1] for r in rows),
         " ".join("%.2f" % l for l in os.getloadavg())))
if args.save:
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    np.savez(args.save, seeds=vtk_to_numpy(servermanager.Fetch(editor).GetPointData().GetArray("Seeds")),
             label=vtk_to_numpy(servermanager.Fetch(subset).GetPointData().GetArray("Label")))
