"""SparseVR's end-to-end demo, run by Scripts/demo.sh under pvbatch.

scene -> seeds (simulated strokes) -> rendering, writing <output>/sparsevr-demo.png and
<output>/metrics.json (timings and what each stage produced). Every stage is the plugin's own
filter, driven exactly as a user's pvpython script would drive it.
"""

import argparse
import json
import os
import time

from paraview import servermanager
from paraview.simple import (
    ColorBy,
    CreateView,
    GetColorTransferFunction,
    GetOpacityTransferFunction,
    LoadPlugin,
    SaveScreenshot,
    Show,
)

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("--plugin", required=True, help="path of the built SparseVR plugin library")
parser.add_argument("--output", required=True, help="folder for the PNG and the metrics file")
parser.add_argument("--scene", default="Alphabet", help="Synthetic Scene to classify")
parser.add_argument("--size", type=int, default=64, help="voxels per axis")
parser.add_argument("--noise", type=float, default=0.3, help="noise level relative to contrast")
args = parser.parse_args()

LoadPlugin(args.plugin, remote=False, ns=globals())
os.makedirs(args.output, exist_ok=True)
metrics = {"scene": args.scene, "dimensions": [args.size] * 3, "noise": args.noise, "seconds": {}}


def timed(stage, proxy):
    start = time.perf_counter()
    proxy.UpdatePipeline()
    metrics["seconds"][stage] = round(time.perf_counter() - start, 3)
    return proxy


scene = timed("scene", SyntheticScene(Scene=args.scene, Dimensions=[args.size] * 3,
                                      NoiseLevel=args.noise))
seeds = timed("seeds", SeedsFromLabels(Input=scene, NumberOfSlices=3, MaxSeedsPerClassAndSlice=300))

data = servermanager.Fetch(seeds)
names = [data.GetFieldData().GetAbstractArray("LabelNames").GetValue(i)
         for i in range(data.GetFieldData().GetAbstractArray("LabelNames").GetNumberOfValues())]
per_class = data.GetFieldData().GetArray("SeedsPerClass")
metrics["classes"] = names
metrics["seeds_per_class"] = {names[c]: int(per_class.GetValue(c)) for c in range(len(names))}

view = CreateView("RenderView")
view.ViewSize = [800, 800]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
display = Show(scene, view)
display.SetRepresentationType("Volume")
ColorBy(display, ("POINTS", "Intensity"))
lut = GetColorTransferFunction("Intensity")
lut.ApplyPreset("Grayscale", True)
opacity = GetOpacityTransferFunction("Intensity")
opacity.Points = [0.3, 0.0, 0.5, 0.0, 1.2, 0.6, 0.5, 0.0]
view.ResetCamera()
view.CameraPosition = [args.size * 2.2, -args.size * 1.6, args.size * 1.9]
view.CameraFocalPoint = [args.size / 2.0] * 3
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
start = time.perf_counter()
png = os.path.join(args.output, "sparsevr-demo.png")
SaveScreenshot(png, view, ImageResolution=[800, 800])
metrics["seconds"]["render"] = round(time.perf_counter() - start, 3)

with open(os.path.join(args.output, "metrics.json"), "w") as f:
    json.dump(metrics, f, indent=2)
print(json.dumps(metrics, indent=2))
