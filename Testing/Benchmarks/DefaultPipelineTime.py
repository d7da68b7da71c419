"""Time and peak memory of the default pipeline's features (Filter Bank Features, then
Hierarchical CSC Features with its defaults) on a Synthetic Scene, one pvbatch process per size
so that each peak RSS is its own. Prints figures; not a test.

    Scripts/with-xvfb.sh pvbatch Testing/Benchmarks/DefaultPipelineTime.py \
        --plugin build/lib/paraview-5.11/plugins/SparseVR/SparseVR.so --sizes 128,164
"""

import argparse
import json
import subprocess
import sys
import time

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--plugin", required=True)
parser.add_argument("--sizes", default="128,164",
                    help="comma-separated: n (an n^3 cube) or nx x ny x nz, e.g. 128,160x165x168")
parser.add_argument("--scene", default="BallsAndRods")
parser.add_argument("--noise", type=float, default=0.3)
parser.add_argument("--child", default="", help=argparse.SUPPRESS)
args = parser.parse_args()


def peak_rss_mib():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


if args.child:
    from paraview.simple import LoadPlugin
    LoadPlugin(args.plugin, remote=False, ns=globals())
    dims = [int(v) for v in args.child.split("x")]
    scene = SyntheticScene(Scene=args.scene, Dimensions=dims, NoiseLevel=args.noise)
    scene.UpdatePipeline()
    before = peak_rss_mib()
    cpu_start = time.process_time()
    start = time.perf_counter()
    bank = FilterBankFeatures(Input=scene)
    bank.UpdatePipeline()
    bank_s = time.perf_counter() - start
    csc = HierarchicalCSCFeatures(Input=bank)
    csc.UpdatePipeline()
    total_s = time.perf_counter() - start
    cpu_s = time.process_time() - cpu_start  # all threads: what an idle machine's cores must do
    arrays = csc.PointData.keys()
    print("RESULT " + json.dumps({
        "size": args.child, "voxels": dims[0] * dims[1] * dims[2], "bank_s": round(bank_s, 2), "csc_s": round(total_s - bank_s, 2),
        "features_s": round(total_s, 2), "cpu_s": round(cpu_s, 2), "peak_rss_mib": round(peak_rss_mib(), 1),
        "scene_rss_mib": round(before, 1), "arrays": len(arrays),
        "feature_arrays": len([a for a in arrays if a.startswith(("FB_", "CSC_", "Position_"))])}))
    sys.exit(0)

print("default pipeline features (Filter Bank Features -> Hierarchical CSC Features, defaults), %s, noise %s"
      % (args.scene, args.noise))
print("%12s %10s %8s %8s %10s %8s %10s %9s" % ("size", "voxels", "bank s", "CSC s", "features s", "CPU s",
                                               "peak RSS", "features"))
for size in args.sizes.split(","):
    size = size if "x" in size else "x".join([size] * 3)
    done = subprocess.run(["pvbatch", "--dr", sys.argv[0], "--plugin", args.plugin, "--scene", args.scene,
                           "--noise", str(args.noise), "--child", size], capture_output=True, text=True)
    results = [json.loads(line[7:]) for line in done.stdout.splitlines() if line.startswith("RESULT ")]
    if not results:
        print("%12s failed (exit %d): %s" % (size, done.returncode, (done.stdout + done.stderr)[-800:]))
        continue
    r = results[0]
    print("%12s %10d %8.2f %8.2f %10.2f %8.1f %6.2f GiB %9d" % (size, r["voxels"], r["bank_s"], r["csc_s"],
                                                        r["features_s"], r["cpu_s"], r["peak_rss_mib"] / 1024.0,
                                                        r["feature_arrays"]))
    sys.stdout.flush()
