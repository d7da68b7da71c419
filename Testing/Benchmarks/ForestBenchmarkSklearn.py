"""scikit-learn's side of ForestBenchmark: fits RandomForestClassifier on the exported seeds and
predicts every voxel of the exported volume, printing the same figures as the C++ side.

    /usr/bin/python3 ForestBenchmarkSklearn.py DIR TREES

DIR holds what ForestBenchmark wrote: train_X.f32 (seeds x 75 float32), train_y.i32 (classes
1..6), volume_X.f32 (voxels x 75 float32, voxel-major), volume_y.u8 (true class - 1) and
seed_mask.u8. The volume is read and predicted in chunks so that the process never holds the
whole float volume (as the C++ side never does); predict_proba is called, as the filter writes
probabilities. n_jobs=2 (the machine has 2 cores), random_state=0, everything else default.
"""

import os
import resource
import sys
import time

import numpy as np
from sklearn.ensemble import RandomForestClassifier


def main():
    folder, trees = sys.argv[1], int(sys.argv[2])
    with open(os.path.join(folder, "meta.txt")) as f:
        voxels, features, seeds = (int(x) for x in f.read().split())
    X = np.fromfile(os.path.join(folder, "train_X.f32"), dtype=np.float32).reshape(seeds, features)
    y = np.fromfile(os.path.join(folder, "train_y.i32"), dtype=np.int32)
    truth = np.fromfile(os.path.join(folder, "volume_y.u8"), dtype=np.uint8).astype(np.int32) + 1
    mask = np.fromfile(os.path.join(folder, "seed_mask.u8"), dtype=np.uint8).astype(bool)

    forest = RandomForestClassifier(n_estimators=trees, n_jobs=2, random_state=0, oob_score=False)
    t0 = time.perf_counter()
    forest.fit(X, y)
    train = time.perf_counter() - t0

    depth = np.mean([e.get_depth() for e in forest.estimators_])
    leaves = np.mean([e.get_n_leaves() for e in forest.estimators_])
    chunk = 1 << 18
    predicted = np.empty(voxels, dtype=np.int32)
    t0 = time.perf_counter()
    with open(os.path.join(folder, "volume_X.f32"), "rb") as f:
        for start in range(0, voxels, chunk):
            count = min(chunk, voxels - start)
            rows = np.fromfile(f, dtype=np.float32, count=count * features).reshape(count, features)
            proba = forest.predict_proba(rows)
            predicted[start:start + count] = forest.classes_[np.argmax(proba, axis=1)]
    predict = time.perf_counter() - t0
    accuracy = float(np.mean(predicted[~mask] == truth[~mask]))
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024.0
    print("  %-34s trees %4d  mean depth %5.1f  leaves/tree %7d  train %7.2f s  predict %7.2f s  "
          "total %7.2f s  held-out acc %.4f" % ("scikit-learn %s, n_jobs=2" % __import__("sklearn").__version__,
                                              trees, depth, leaves, train, predict, train + predict, accuracy))
    print("scikit-learn peak RSS %.2f GiB (load average %s)" % (rss / 2**30, " ".join(open("/proc/loadavg").read().split()[:3])))


if __name__ == "__main__":
    main()
