"""Random-forest quality of CSC features, the measure the CSC defaults were chosen by.

    CSCBenchmark features 64 scene=1 dump=features.bin [name=value ...]
    /usr/bin/python3 Testing/Benchmarks/CSCFeatureQuality.py features.bin

Trains scikit-learn's random forest (60 trees) on seeds like the paper's "voxel selection": up
to 300 voxels per class on each of 3 slices normal to z, then classifies every voxel with
(a) the intensity alone, (b) the CSC response maps, (c) the maps plus the normalised position,
and prints the accuracy and the mean Dice coefficient of the non-background classes. Prints
figures, asserts nothing.
"""

import os
import sys

import numpy as np
from sklearn.ensemble import RandomForestClassifier

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_volume import dice_per_class  # noqa: E402


def main(path):
    with open(path, "rb") as f:
        n, levels, atoms = np.frombuffer(f.read(12), dtype=np.int32)
        count = int(n) ** 3
        intensity = np.frombuffer(f.read(4 * count), dtype=np.float32)
        labels = np.frombuffer(f.read(4 * count), dtype=np.int32)
        features = np.frombuffer(f.read(), dtype=np.float32).reshape(int(levels) * int(atoms), count).T
    index = np.arange(count)
    z, y, x = index // (n * n), (index // n) % n, index % n
    position = np.stack([x, y, z], 1) / max(1, n - 1)
    rng = np.random.default_rng(0)
    seeds = np.zeros(count, bool)
    for s in (n // 4, n // 2, 3 * n // 4):
        on_slice = np.where(z == s)[0]
        for c in np.unique(labels):
            voxels = on_slice[labels[on_slice] == c]
            if len(voxels) > 300:
                voxels = rng.choice(voxels, 300, replace=False)
            seeds[voxels] = True

    def score(values, name):
        forest = RandomForestClassifier(n_estimators=60, n_jobs=2, random_state=0)
        forest.fit(values[seeds], labels[seeds])
        predicted = forest.predict(values)
        dice = dice_per_class(predicted, labels, background=1)
        print("%-16s accuracy %.4f  mean Dice (classes 2..L) %.4f" % (name, np.mean(predicted == labels), np.mean(dice)))

    print("%d^3, %d levels x %d atoms, %d seeds" % (n, levels, atoms, int(np.sum(seeds))))
    score(intensity[:, None], "intensity")
    score(features, "CSC")
    score(np.hstack([features, position]), "CSC + position")


if __name__ == "__main__":
    main(sys.argv[1])
