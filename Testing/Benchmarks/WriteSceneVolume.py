"""Writes a Synthetic Scene as a .vti (inline binary data, which Debian 12's ParaView reads), for
the GUI latency sessions on volumes other than ct-tooth (PaintingLatencyGUI.py,
SPARSEVR_LATENCY_VOLUME). Not a test.

    Scripts/with-xvfb.sh pvbatch Testing/Benchmarks/WriteSceneVolume.py \\
        --plugin build/lib/paraview-5.11/plugins/SparseVR/SparseVR.so --size 256 --output scene-256.vti
"""

import os
import sys

from paraview.simple import *

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_volume import dimensions, volume_arguments  # noqa: E402

parser = volume_arguments(__doc__)
parser.add_argument("--output", required=True)
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())
scene = SyntheticScene(Scene=args.scene, Dimensions=dimensions(args.size), NoiseLevel=args.noise)
writer = XMLImageDataWriter(Input=scene, FileName=args.output, DataMode="Binary", CompressorType="None")
writer.UpdatePipeline()
print("wrote %s (%s %s, noise %s)" % (args.output, args.scene, "x".join(map(str, dimensions(args.size))), args.noise))
