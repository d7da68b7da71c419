"""An Orthographic Slice View showing a volume and three pane-sized subsets of it (as the
painting panel's panes are): the time of a render after the subsets change, with ParaView's own
behaviour (every display of the view re-sliced, the unchanged volume too) and with the view's
slice representations marked current before the render, as the GUI's
pqSparseVRUnchangedSlicesBehavior does (only the changed subsets re-sliced). Not a test.

    Scripts/with-xvfb.sh pvbatch Testing/Benchmarks/OrthographicSliceReslicing.py --volume ct-tooth.vti
"""

import argparse
import time

from paraview.simple import *

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--volume", required=True, help="a .vti")
parser.add_argument("--planes", type=int, default=3, help="the subsets' thickness in voxel planes")
parser.add_argument("--renders", type=int, default=4)
args = parser.parse_args()

volume = XMLImageDataReader(FileName=[args.volume])
volume.UpdatePipeline()
extent = volume.GetDataInformation().GetExtent()
ortho = CreateView("OrthographicSliceView")
ortho.ViewSize = [800, 600]
Show(volume, ortho)
subsets = []
for axis in range(3):
    voi = list(extent)
    voi[2 * axis] = (extent[2 * axis] + extent[2 * axis + 1]) // 2 - args.planes // 2
    voi[2 * axis + 1] = voi[2 * axis] + args.planes - 1
    # a Calculator on the subset stands for the forest's prediction there: changed by its Function
    label = Calculator(Input=ExtractSubset(Input=volume, VOI=voi), ResultArrayName="Label", Function="0")
    ColorBy(Show(label, ortho), ("POINTS", "Label"))
    subsets.append(label)
Render(ortho)


def mark_slices_current():
    view = ortho.GetClientSideObject()
    for i in range(view.GetNumberOfRepresentations()):
        representation = view.GetRepresentation(i)
        if representation.IsA("vtkGeometrySliceRepresentation"):
            representation.Modified()


change = 0
for marked in (False, True):
    seconds = []
    for _ in range(args.renders):
        change += 1
        for label in subsets:
            label.Function = "%d" % change
            label.UpdatePipeline()
        start = time.time()
        if marked:
            mark_slices_current()
        Render(ortho)
        seconds.append(time.time() - start)
    print("%s: render after the subsets change %s s" % (
        "slice representations marked current" if marked else "ParaView's behaviour (all re-sliced)",
        ", ".join("%.3f" % s for s in seconds)))
