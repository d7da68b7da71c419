"""What ParaView spends gathering a feature output's data information (every array's range: the
GUI's panels and the next filter's array lists ask for it), with the ranges the feature filters cache against VTK's
own computation (the cache removed from every array), side by side in one run. Prints figures;
not a test.

    Scripts/with-xvfb.sh pvbatch Testing/Benchmarks/DataInformationTime.py \\
        --plugin build/lib/paraview-5.11/plugins/SparseVR/SparseVR.so [--volume ../shared/data/em-membranes.vti]
"""

import argparse
import time

from paraview.simple import Delete, LoadPlugin, XMLImageDataReader
from vtkmodules.vtkCommonCore import vtkAbstractArray

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--plugin", required=True)
parser.add_argument("--volume", default="", help="a .vti file (default: a 128^3 Synthetic Scene)")
parser.add_argument("--repeats", type=int, default=2)
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())  # SyntheticScene, FilterBankFeatures, ...

if args.volume:
    volume = XMLImageDataReader(FileName=[args.volume])
else:
    volume = SyntheticScene(Scene="BallsAndRods", Dimensions=[128] * 3, NoiseLevel=0.3)
volume.UpdatePipeline()
for repeat in range(args.repeats):
    for cached in (True, False):
        bank = FilterBankFeatures(Input=volume)
        csc = HierarchicalCSCFeatures(Input=bank)
        start = time.perf_counter()
        csc.UpdatePipeline()
        features_s = time.perf_counter() - start
        point_data = csc.GetClientSideObject().GetOutputDataObject(0).GetPointData()
        if not cached:
            for i in range(point_data.GetNumberOfArrays()):
                info = point_data.GetArray(i).GetInformation()
                info.Remove(vtkAbstractArray.PER_COMPONENT())
                info.Remove(vtkAbstractArray.PER_FINITE_COMPONENT())
        start = time.perf_counter()
        csc.GetDataInformation().GetNumberOfPoints()  # what the GUI and the next filter's domains ask
        information_s = time.perf_counter() - start
        print("%-25s %d arrays of %d voxels: features %.2f s, data information %.2f s"
              % ("ranges cached:" if cached else "ranges computed by VTK:", point_data.GetNumberOfArrays(),
                 point_data.GetArray(0).GetNumberOfTuples(), features_s, information_s))
        Delete(csc)
        Delete(bank)
