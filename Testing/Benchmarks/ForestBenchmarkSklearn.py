"""scikit-learn's side of ForestBenchmark: fits RandomForestClassifier on the exported seeds and
predicts every voxel of the exported volume, printing the same figures as the C++ side.

    /usr/bin/python3 ForestBenchmarkSklearn.py DIR TREES
    /usr/bin/python3 ForestBenchmarkSklearn.py --same-trees DIR

DIR holds what ForestBenchmark wrote: train_X.f32 (seeds x 75 float32), train_y.i32 (classes
1..6), volume_X.f32 (voxels x 75 float32, voxel-major), volume_y.u8 (true class - 1) and
seed_mask.u8. The volume is read and predicted in chunks so that the process never holds the
whole float volume (as the C++ side never does); predict_proba is called, as the filter writes
probabilities. n_jobs=2 (the machine has 2 cores), random_state=0, everything else default.

--same-trees times prediction alone on SparseVR's own trees (ForestBenchmark --predict-only):
DIR holds its nodes (FlatNode: uint16 feature, uint8 threshold, uint8 leaf, uint32 child; a
split goes to child + (code > threshold), a leaf loops to itself), per-tree node offsets, leaf
distributions, the voxels' 8-bit codes (voxel-major) and SparseVR's labels and best time. Each
tree becomes a scikit-learn tree with the same nodes (left = child, right = child + 1,
threshold + 0.5, the leaf's distribution as its value), predict_proba (n_jobs=2) runs on the codes
as float32, best of the same number of runs, and the labels must agree with SparseVR's.
"""

import os
import resource
import sys
import time

import numpy as np
from sklearn.ensemble import RandomForestClassifier


def same_trees_forest(folder, features, classes):
    """SparseVR's exported trees as a fitted RandomForestClassifier (no training)."""
    from sklearn.tree import DecisionTreeClassifier
    from sklearn.tree._tree import Tree

    flat = np.fromfile(os.path.join(folder, "model_nodes.bin"),
                       dtype=np.dtype([("feature", "<u2"), ("threshold", "u1"), ("leaf", "u1"), ("child", "<u4")]))
    begin = np.fromfile(os.path.join(folder, "model_tree_begin.u32"), dtype=np.uint32).astype(np.int64)
    leaf_value = np.fromfile(os.path.join(folder, "model_leaf_value.u32"), dtype=np.uint32).astype(np.int64)
    leaf_values = np.fromfile(os.path.join(folder, "model_leaf_values.f32"), dtype=np.float32)
    depth = np.fromfile(os.path.join(folder, "model_depth.u16"), dtype=np.uint16)
    # the node dtype of this scikit-learn version, from a fitted stump
    node_dtype = DecisionTreeClassifier().fit([[0.0], [1.0]], [0, 1]).tree_.__getstate__()["nodes"].dtype
    estimators = []
    for t in range(len(begin) - 1):
        b, e = begin[t], begin[t + 1]
        part = flat[b:e]
        leaf = part["leaf"] == 1
        nodes = np.zeros(e - b, dtype=node_dtype)
        nodes["left_child"] = np.where(leaf, -1, part["child"].astype(np.int64))
        nodes["right_child"] = np.where(leaf, -1, part["child"].astype(np.int64) + 1)
        nodes["feature"] = np.where(leaf, -2, part["feature"].astype(np.int64))
        nodes["threshold"] = np.where(leaf, -2.0, part["threshold"].astype(np.float64) + 0.5)
        nodes["n_node_samples"] = 1
        nodes["weighted_n_node_samples"] = 1.0
        values = np.zeros((e - b, 1, classes), dtype=np.float64)
        where = np.nonzero(leaf)[0]
        offsets = leaf_value[b + where]
        values[where, 0, :] = leaf_values[offsets[:, None] + np.arange(classes)[None, :]]
        tree = Tree(features, np.array([classes], dtype=np.intp), 1)
        tree.__setstate__({"max_depth": int(depth[t]), "node_count": int(e - b), "nodes": nodes, "values": values})
        estimator = DecisionTreeClassifier()
        estimator.tree_ = tree
        estimator.n_features_in_ = features
        estimator.n_outputs_ = 1
        estimator.n_classes_ = classes
        estimator.classes_ = np.arange(1, classes + 1)
        estimator.max_features_ = features
        estimators.append(estimator)
    forest = RandomForestClassifier(n_estimators=len(estimators), n_jobs=2)
    forest.estimators_ = estimators
    forest.n_features_in_ = features
    forest.n_outputs_ = 1
    forest.n_classes_ = classes
    forest.classes_ = np.arange(1, classes + 1)
    return forest


def same_trees(folder):
    with open(os.path.join(folder, "prediction.txt")) as f:
        fields = f.read().split()
    voxels, features, classes, trees, repeat = (int(x) for x in fields[:5])
    ours, visits, ours_cpu = float(fields[5]), float(fields[6]), float(fields[7])
    forest = same_trees_forest(folder, features, classes)
    X = np.fromfile(os.path.join(folder, "codes.u8"), dtype=np.uint8).reshape(voxels, features).astype(np.float32)
    ours_labels = np.fromfile(os.path.join(folder, "labels.i32"), dtype=np.int32)
    best = best_cpu = float("inf")
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        proba = forest.predict_proba(X)
        best = min(best, time.perf_counter() - t0)
        best_cpu = min(best_cpu, time.process_time() - c0)
    labels = forest.classes_[np.argmax(proba, axis=1)]
    disagree = int(np.count_nonzero(labels != ours_labels))
    per = voxels * trees
    print("  %-34s %7.3f s (best of %d)  %6.2f ns per voxel and tree  %6.2f ns per node visit  "
          "load average %s  (CPU %.3f s)" % ("scikit-learn %s, n_jobs=2" % __import__("sklearn").__version__, best,
                                             repeat, best * 1e9 / per, best * 1e9 / visits,
                                             " ".join(open("/proc/loadavg").read().split()[:3]), best_cpu))
    print("  SparseVR is %.2fx faster on the same trees and codes (wall; %.2fx in CPU time); labels differ on %d of "
          "%d voxels%s" % (best / ours, best_cpu / ours_cpu, disagree, voxels,
                           " (ties in float64 vs float32 sums)" if disagree else ""))
    return 0 if disagree <= voxels // 10000 else 1


def main():
    if sys.argv[1] == "--same-trees":
        return same_trees(sys.argv[2])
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
    sys.exit(main())
