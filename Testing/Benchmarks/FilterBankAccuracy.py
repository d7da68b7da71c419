"""Filter bank + forest accuracy: SparseVR's forest against scikit-learn's on the same features.

    pvbatch FilterBankAccuracy.py --plugin build/lib/paraview-5.11/plugins/SparseVR/SparseVR.so \
        [--data-dir DIR] [--cases synthetic|real|all] [--forest-seeds 0,1] [--variants] [--csv FILE]
        [--scale-units "Smallest Spacing"] [--scenes A,B] [--noises 0,0.35] [--size 96]
        [--scene-seed 5] [--no-reference]

For every case (the five Synthetic Scenes at 64^3, noise 0.25 and 0.6, seeded by Seeds From Labels
with its defaults, as Scripts/evaluate.sh seeds them, or those of --scenes, --noises, --size and
--scene-seed; and the labeled volumes em-membranes.vti and flair-lesion.vti of DIR with their
own Seeds) it computes mean Dice (Classification Accuracy's: classes that are not background) of
  (a) Filter Bank Features (defaults: 50 features) + SparseVR's Forest Classifier, 100 trees;
  (b) the same feature arrays exported to numpy + scikit-learn's RandomForestClassifier(100,
      n_jobs=2), trained on the same seed voxels and predicting every voxel;
  (c) the reference pipeline's own scipy.ndimage features (the intensity standardised first, as
      the team's anchor script does) + the same scikit-learn forest;
and, with --variants, SparseVR's forest with other settings on the (a) features (MaxDepth 0 =
unlimited, as scikit-learn grows its trees) and scikit-learn's forest on the features quantised
to 8 bits as SparseVR's forest quantises them (b_q8: what the quantisation alone costs). Each
forest runs once per --forest-seeds entry and the Dice values are averaged over them.
scikit-learn's predictions go through the same Classification Accuracy filter as SparseVR's, so
all columns use one definition of Dice.
Prints one line per case and the means; --csv writes the rows.
"""

import argparse
import os
import sys
import time

import numpy as np
from sklearn.ensemble import RandomForestClassifier

from paraview import servermanager
from paraview.simple import LoadPlugin, TrivialProducer, XMLImageDataReader, Delete
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from FilterBankBenchmarkScipy import scipy_features  # noqa: E402  (the reference definitions)

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--data-dir", default="")
parser.add_argument("--cases", default="all", choices=["synthetic", "real", "all"])
parser.add_argument("--forest-seeds", default="0")
parser.add_argument("--variants", action="store_true")
parser.add_argument("--size", type=int, default=64)
parser.add_argument("--scenes", default="NoisySpiral,Alphabet,OverlappingAlphabet,Tubes,BallsAndRods",
                    help="Synthetic Scenes, comma-separated")
parser.add_argument("--noises", default="0.25,0.6", help="noise levels, comma-separated")
parser.add_argument("--scene-seed", type=int, default=0,
                    help="RandomSeed of the Synthetic Scene and of Seeds From Labels")
parser.add_argument("--no-reference", action="store_true",
                    help="skip (c), the scipy features (most of the run's time)")
parser.add_argument("--scale-units", default="Voxels", choices=["Voxels", "Smallest Spacing"],
                    help="Filter Bank Features' ScaleUnits for (a) and (b); (c) stays in voxels")
parser.add_argument("--csv", default="")
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())
forest_seeds = [int(s) for s in args.forest_seeds.split(",")]
VARIANTS = {"a": {}, "a_depth0": {"MaxDepth": 0}} if args.variants else {"a": {}}


def producer_of(image):
    source = TrivialProducer()
    source.GetClientSideObject().SetOutput(image)
    source.UpdatePipeline()
    return source


def mean_dice_of(labels, template):
    """Classification Accuracy's MeanDice of `labels` (numpy, per voxel) on the grid of
    `template` (which holds TrueLabel and LabelNames)."""
    image = vtkImageData()
    image.ShallowCopy(template)
    array = numpy_to_vtk(labels.astype(np.int32), deep=1)
    array.SetName("Label")
    image.GetPointData().RemoveArray("Label")
    image.GetPointData().AddArray(array)
    producer = producer_of(image)
    accuracy = ClassificationAccuracy(Input=producer)
    dice = servermanager.Fetch(accuracy).GetFieldData().GetArray("MeanDice").GetValue(0)
    Delete(accuracy)
    Delete(producer)
    return dice


def sklearn_dice(X, seeds, template, seed):
    mask = seeds > 0
    forest = RandomForestClassifier(100, n_jobs=2, random_state=seed)
    t0 = time.perf_counter()
    forest.fit(X[mask], seeds[mask])
    predicted = np.empty(len(seeds), np.int32)
    chunk = 1 << 18
    for start in range(0, len(seeds), chunk):
        predicted[start:start + chunk] = forest.predict(X[start:start + chunk])
    return mean_dice_of(predicted, template), time.perf_counter() - t0


def cases():
    if args.cases in ("synthetic", "all"):
        for noise in [float(n) for n in args.noises.split(",")]:
            for scene in args.scenes.split(","):
                yield "%s %.2f" % (scene, noise), ("scene", scene, noise)
    if args.cases in ("real", "all"):
        for name in ("em-membranes.vti", "flair-lesion.vti"):
            path = os.path.join(args.data_dir, name)
            if os.path.exists(path):
                yield name, ("file", path, None)
            else:
                print("SKIP: %s not found in --data-dir %r" % (name, args.data_dir))


rows = []
extra = [k for k in VARIANTS if k != "a"] + (["b_q8"] if args.variants else [])
for label, (kind, what, noise) in cases():
    if kind == "scene":
        volume = SyntheticScene(Scene=what, Dimensions=[args.size] * 3, NoiseLevel=noise, RandomSeed=args.scene_seed)
        seeds = SeedsFromLabels(Input=volume, RandomSeed=args.scene_seed)
    else:
        volume = XMLImageDataReader(FileName=[what])
        seeds = volume
    volume.UpdatePipeline()
    seed_values = vtk_to_numpy(servermanager.Fetch(seeds).GetPointData().GetArray("Seeds")).astype(np.int32)
    t0 = time.perf_counter()
    bank = FilterBankFeatures(Input=volume, ScaleUnits=args.scale_units)
    bank.UpdatePipeline()
    bank_seconds = time.perf_counter() - t0
    bank_data = servermanager.Fetch(bank)
    pd = bank_data.GetPointData()
    names = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays()) if pd.GetArrayName(i).startswith("FB_")]
    row = {"case": label, "seeds": int((seed_values > 0).sum()), "bank_s": bank_seconds}

    # (a) SparseVR's forest on the bank (and its variants)
    for variant, settings in VARIANTS.items():
        dices, seconds = [], 0.0
        for seed in forest_seeds:
            forest = ForestClassifier(Input=bank, Seeds=seeds, NumberOfTrees=100, RandomSeed=seed, **settings)
            accuracy = ClassificationAccuracy(Input=forest)
            t0 = time.perf_counter()
            dices.append(servermanager.Fetch(accuracy).GetFieldData().GetArray("MeanDice").GetValue(0))
            seconds += time.perf_counter() - t0
            Delete(accuracy)
            Delete(forest)
        row[variant] = float(np.mean(dices))
        row[variant + "_s"] = seconds / len(forest_seeds)

    # (b) the same arrays, scikit-learn's forest
    X = np.stack([vtk_to_numpy(pd.GetArray(n)) for n in names], axis=1)
    template = servermanager.Fetch(volume)
    results = [sklearn_dice(X, seed_values, template, seed) for seed in forest_seeds]
    row["b"] = float(np.mean([d for d, _ in results]))
    row["b_s"] = float(np.mean([s for _, s in results]))
    if args.variants:
        # scikit-learn on 8-bit codes like SparseVR's quantiser makes them (of a 65536-voxel
        # sample, edges at 127 quantiles and 127 evenly spaced between its extremes; the own bins
        # of heavy values are left out): separates what the 8 bits cost from what the forests
        # differ in
        codes = np.empty(X.shape, np.uint8)
        sample = np.random.default_rng(0).choice(X.shape[0], size=min(65536, X.shape[0]), replace=False)
        for f in range(X.shape[1]):
            values = X[sample, f]
            lo, hi = values.min(), values.max()
            edges = np.concatenate([np.quantile(values, np.arange(1, 128) / 128.0),
                                    lo + (hi - lo) * np.arange(1, 128) / 128.0])
            edges = np.unique(edges[edges > lo])
            codes[:, f] = np.searchsorted(edges, X[:, f], side="right")
        row["b_q8"] = float(np.mean([sklearn_dice(codes, seed_values, template, seed)[0] for seed in forest_seeds]))
        del codes
    del X

    # (c) the reference pipeline's scipy features, scikit-learn's forest
    if args.no_reference:
        row["c"], row["scipy_s"] = float("nan"), float("nan")
        rows.append(row)
        print("%-24s seeds %5d  (a) %.3f  (b) %.3f%s   bank %.2f s, forest %.1f s, sklearn %.1f s"
              % (label, row["seeds"], row["a"], row["b"], "".join("  %s %.3f" % (k, row[k]) for k in extra),
                 row["bank_s"], row["a_s"], row["b_s"]), flush=True)
        Delete(bank)
        if seeds is not volume:
            Delete(seeds)
        Delete(volume)
        continue
    dims = template.GetDimensions()
    v = vtk_to_numpy(template.GetPointData().GetArray("Intensity")).astype(np.float32).reshape(dims[2], dims[1], dims[0])
    v = (v - v.mean()) / (v.std() + 1e-6)
    t0 = time.perf_counter()
    reference = scipy_features(v)
    row["scipy_s"] = time.perf_counter() - t0
    X = np.stack([reference[n].ravel() for n in names], axis=1).astype(np.float32)
    del reference
    results = [sklearn_dice(X, seed_values, template, seed) for seed in forest_seeds]
    row["c"] = float(np.mean([d for d, _ in results]))
    del X
    rows.append(row)
    print("%-24s seeds %5d  (a) %.3f  (b) %.3f  (c) %.3f%s   bank %.2f s, scipy %.1f s, forest %.1f s, sklearn %.1f s"
          % (label, row["seeds"], row["a"], row["b"], row["c"],
             "".join("  %s %.3f" % (k, row[k]) for k in extra),
             row["bank_s"], row["scipy_s"], row["a_s"], row["b_s"]), flush=True)
    Delete(bank)
    if seeds is not volume:
        Delete(seeds)
    Delete(volume)

if rows:
    keys = ["a", "b", "c"] + extra
    synthetic = [r for r in rows if not r["case"].endswith(".vti")]
    for title, subset in (("synthetic mean", synthetic), ("overall mean", rows)):
        if subset:
            print("%-24s %s" % (title, "  ".join("(%s) %.3f" % (k, np.mean([r[k] for r in subset])) for k in keys)))
    print("(a) - (b): mean %+.3f, mean |(a) - (b)| %.3f, per case %s" % (np.mean([r["a"] - r["b"] for r in rows]),
                                                  np.mean([abs(r["a"] - r["b"]) for r in rows]),
                                                  " ".join("%+.3f" % (r["a"] - r["b"]) for r in rows)))
    if args.csv:
        import csv
        with open(args.csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            writer.writeheader()
            writer.writerows(rows)
