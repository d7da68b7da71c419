"""SparseVR's evaluation: speed against accuracy of the pipelines a user chooses between, the
paper's ablations, and stability.

Runs whole pipelines (features -> forest -> Classification Accuracy), with the same seeds and
forest: Tzeng11, FilterBank (Filter Bank Features), CSC alone (Hierarchical CSC Features'
defaults), Bank+CSC (the default pipeline: the bank, then CSC chained) and Auto (the same chain,
CSC Auto with the seeds on its Seeds port, forest NumberOfTrees 0), on every Synthetic Scene at
64^3 and noise 0.25 and 0.6 and on the team's labeled volumes with their own strokes; the
paper's ablations (single-scale, multi-scale, hierarchical CSC, with and without blackout; Kniss3)
on Alphabet and OverlappingAlphabet; the bank, the default pipeline and Auto at 96^3 and noise
0, 0.35 and 0.7 (group size96); the default pipeline with LevelResolution Full and Pyramid on
every case of those two (group resolution); the default pipeline, Auto Model size and Auto Cheapest
models on the same cases (groups automodels-before and automodels-cheap); CSC's RandomSeed alone
on OverlappingAlphabet; and sweeps of
noise, seeded slices, seeds per class and class imbalance with 5 random seeds per point. Each
main run has a pvbatch process of its own; the seed and stability runs share processes. Writes

    <output>/results.csv        one row per run
    <output>/pareto.png         time (log) against mean Dice, a panel per scene and noise, Pareto front dashed
    <output>/stability-*.png    Dice against noise, seeded slices, seeds per class, imbalance
    <output>/summary.md         the tables: pipelines per case, bank + CSC against the bank, Auto
                                against the best fixed pipeline, ablations, seeds, stability

Usage (Scripts/evaluate.sh wraps it):
    /usr/bin/python3 evaluate.py --plugin <SparseVR.so> --output <dir> [--quick] [--data-dir <dir>]

RunSpec (the JSON given to run_pipeline.py; a list of them runs in one process): scene (a
Synthetic Scene name, or "file:<name>.vti" in --data-dir), size, noise, scene_seed, method
(Tzeng11 | Kniss3 | FilterBank | CSC-single | CSC-multiscale | CSC-hierarchical | Bank+CSC |
Auto), csc {levels, atoms, filter_sizes, blackout, hierarchical, responses, learning_iterations,
coding_iterations, learning_voxels, tolerance, seed, level_resolution (0 Full, 1 Pyramid), auto (the
Auto mode of method Auto, AUTO_MODES; default 1); absent
keys keep the filter's defaults},
forest {trees, seed, extra_seeds (more forests on the same features: Dice is their mean), ...},
seeding {slices, max_per_class, erosion, seed, imbalance, given}, group (which experiment the
run belongs to), memberships (the sweeps and values a stability run counts in).
"""

import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))

# The paper's ablations (its Tables 1 and 2, alphabet data) for the summary.
PAPER_BLACKOUT = {"without": 0.876, "with": 0.880}
PAPER_HIERARCHY = {"single-scale": 0.900, "multi-scale": 0.945, "hierarchical": 0.997}


def csc_method(name, levels=None, atoms=None, sizes=None, blackout=None, hierarchical=True, **extra):
    """A CSC run; what is not given keeps Hierarchical CSC Features' defaults."""
    csc = {"hierarchical": hierarchical}
    for key, value in (("levels", levels), ("atoms", atoms), ("filter_sizes", sizes), ("blackout", blackout)):
        if value is not None:
            csc[key] = value
    csc.update(extra)
    return {"method": name, "csc": csc}


# The pipelines a user chooses between, all with the same seeds and forest: the paper's baseline,
# the filter bank, CSC alone (its defaults), the default pipeline (bank, then CSC) and Auto.
TZENG = {"method": "Tzeng11"}
BANK = {"method": "FilterBank"}
CSC_ALONE = csc_method("CSC-hierarchical")
DEFAULT = csc_method("Bank+CSC")
AUTO = csc_method("Auto")
# Hierarchical CSC Features' Auto values: 0 Off, 1 Model size, 2 Cheapest models
AUTO_MODES = ["Off", "Model size", "Cheapest models"]
AUTO_CHEAP = csc_method("Auto", auto=AUTO_MODES.index("Cheapest models"))
PIPELINES = ["Tzeng11", "FilterBank", "CSC-hierarchical", "Bank+CSC", "Auto"]
FIXED = ["Tzeng11", "FilterBank", "CSC-hierarchical", "Bank+CSC"]
SCENES = ["NoisySpiral", "Alphabet", "OverlappingAlphabet", "Tubes", "BallsAndRods", "Textures",
          "Shells", "Helix"]
ABLATION_SCENES = ["Alphabet", "OverlappingAlphabet"]
LARGE_NOISES = [0.0, 0.35, 0.7]
LARGE_SEED = 5
RESOLUTIONS = ["Full", "Pyramid"]
RESOLUTION_MEAN, RESOLUTION_CASE = 0.005, 0.02
# the groups whose runs train --forest-seeds forests on the same features
FOREST_SEEDED_GROUPS = ("main", "size96", "resolution", "automodels-before", "automodels-cheap", "oddsize",
                        "heldout-auto", "heldout-pyramid", "heldout2-auto", "heldout2-pyramid")
# lengths with a prime factor above 7 along every axis (67, 61, 71; about 64^3 voxels): the
# default pipeline there, to compare versions of CSC's Circular coding grid (csc/FriendlyGrid.h)
ODD_SIZE = [67, 61, 71]
# Cases that chose nothing: Auto Cheapest models' thresholds (csc/FamilyChoice.h) were set on the
# automodels-* cases, so it is checked on scenes drawn anew (seed 11, used nowhere
# else), at a size and noises the grid does not have (groups heldout-*); a second held-out set
# (groups heldout2-*), seed, size and noises again used nowhere else, was drawn after the rule for
# the bank's saturated score (csc/FamilyChoice.h, bankAloneConfidence) was set on the
# automodels-* cases. Per set: group prefix, size, noises, seed of scenes and strokes.
HELDOUT_SETS = [("heldout", 80, [0.15, 0.5], 11), ("heldout2", 72, [0.1, 0.4], 29)]


def ablations():
    """The paper's dictionary types, each with and without blackout (CSC defaults otherwise), and
    Kniss3; hierarchical with blackout is CSC_ALONE, run with the pipelines."""
    out = [{"method": "Kniss3"}]
    for blackout in (0.0, 0.125):
        out.append(csc_method("CSC-single", 1, None, [7], blackout))
        out.append(csc_method("CSC-multiscale", 3, None, [7, 15, 31], blackout, hierarchical=False))
    out.append(csc_method("CSC-hierarchical", blackout=0.0))
    return out


def trees_of(m, trees):
    return 0 if m["method"] == "Auto" else trees


def build_grid(quick, data_dir):
    size = 32 if quick else 64
    scenes = ["BallsAndRods", "Alphabet"] if quick else SCENES
    noises = [0.3] if quick else [0.25, 0.6]
    trees = 30 if quick else 100
    runs = []
    for scene in scenes:
        for noise in noises:
            entries = [TZENG, BANK, CSC_ALONE, DEFAULT, AUTO]
            if scene in ABLATION_SCENES:
                entries += ablations()
            for m in entries:
                spec = {"group": "main", "scene": scene, "size": size, "noise": noise}
                spec.update(json.loads(json.dumps(m)))
                spec["forest"] = {"trees": trees_of(m, trees)}
                runs.append(spec)
    if not quick:
        for name in ("em-membranes.vti", "flair-lesion.vti"):
            if os.path.exists(os.path.join(data_dir, name)):
                for m in [TZENG, BANK, CSC_ALONE, DEFAULT, AUTO]:
                    spec = {"group": "main", "scene": "file:" + name, "noise": None,
                            "seeding": {"given": True}, "forest": {"trees": trees_of(m, 100)}}
                    spec.update(json.loads(json.dumps(m)))
                    runs.append(spec)
            else:
                print("evaluate: %s not found in %s, skipped" % (name, data_dir))

    # The team's volumes are 96^3 and larger, with noise 0 to 0.7 of the contrast: the bank, the
    # default pipeline and Auto on every scene at 96^3, noise 0, 0.35 and 0.7, scenes and strokes
    # drawn with seed 5 (the main grid's are seed 0).
    if not quick:
        for scene in SCENES:
            for noise in LARGE_NOISES:
                for m in (BANK, DEFAULT, AUTO):
                    spec = {"group": "size96", "scene": scene, "size": 96, "noise": noise,
                            "scene_seed": LARGE_SEED, "seeding": {"seed": LARGE_SEED}}
                    spec.update(json.loads(json.dumps(m)))
                    spec["forest"] = {"trees": trees_of(m, 100)}
                    runs.append(spec)

    # LevelResolution A/B (group resolution): the default pipeline with Full and with Pyramid on
    # every case of the main grid and of size96, the two runs of a case one after the other so
    # that they share the machine's load; the default becomes Pyramid only if its mean Dice is
    # within RESOLUTION_MEAN of Full's and no case is worse by more than RESOLUTION_CASE.
    def case_spec(group, scene, case_size, noise, seed):
        spec = {"group": group, "scene": scene, "noise": noise}
        if scene.startswith("file:"):
            spec["seeding"] = {"given": True}
        else:
            spec.update({"size": case_size, "scene_seed": seed, "seeding": {"seed": seed}})
        return spec

    if not quick:
        cases = [(scene, size, noise, 0) for scene in SCENES for noise in noises]
        cases += [("file:" + name, None, None, 0) for name in ("em-membranes.vti", "flair-lesion.vti")
                  if os.path.exists(os.path.join(data_dir, name))]
        cases += [(scene, 96, noise, LARGE_SEED) for scene in SCENES for noise in LARGE_NOISES]
        for scene, case_size, noise, seed in cases:
            for resolution in RESOLUTIONS:
                spec = case_spec("resolution", scene, case_size, noise, seed)
                spec["resolution"] = resolution
                spec.update(json.loads(json.dumps(csc_method("Bank+CSC", level_resolution=RESOLUTIONS.index(resolution)))))
                spec["forest"] = {"trees": trees}
                runs.append(spec)

        # Auto with cheaper models (groups automodels-*), on the same cases: the default pipeline
        # (the best fixed pipeline on average) and Auto as it was (AUTO_MODES[1]) in one run,
        # Auto choosing among the cheaper models (AUTO_MODES[2]) in another, so that each can be
        # run again alone (--only automodels-cheap); the summary compares them from results.json.
        for scene, case_size, noise, seed in cases:
            for group, entries in (("automodels-before", (DEFAULT, AUTO)), ("automodels-cheap", (AUTO_CHEAP,))):
                for m in entries:
                    spec = case_spec(group, scene, case_size, noise, seed)
                    spec.update(json.loads(json.dumps(m)))
                    spec["forest"] = {"trees": trees_of(m, trees)}
                    runs.append(spec)

    # The default pipeline on volumes whose lengths are not FFT-friendly (group oddsize): every
    # scene at ODD_SIZE with the main grid's noises, and flair-lesion (124 = 4 x 31 voxels in x);
    # at the lower noise and on flair-lesion with CSC RandomSeed 0, 1 and 2 (sweep_value), since
    # a change of the coding grid draws other dictionaries
    if not quick:
        odd = [(scene, ODD_SIZE, noise, 0) for scene in SCENES for noise in noises]
        odd += [("file:flair-lesion.vti", None, None, 0)] if os.path.exists(os.path.join(data_dir, "flair-lesion.vti")) else []
        for scene, case_size, noise, seed in odd:
            for csc_seed in [0, 1, 2] if noise in (None, noises[0]) else [0]:
                spec = case_spec("oddsize", scene, case_size, noise, seed)
                spec.update(json.loads(json.dumps(DEFAULT)))
                spec["csc"]["seed"] = csc_seed
                spec["sweep_value"] = csc_seed
                spec["forest"] = {"trees": trees}
                runs.append(spec)

    # Auto Cheapest models out of sample (groups <prefix>-auto): the bank, the default pipeline and
    # Auto 2 on every scene drawn with the set's seed at its size and noises, the three
    # runs of a case one after the other so that they share the machine's load; the same on every
    # held-out set (HELDOUT_SETS)
    if not quick:
        for prefix, heldout_size, heldout_noises, heldout_seed in HELDOUT_SETS:
            for scene in SCENES:
                for noise in heldout_noises:
                    for m in (BANK, DEFAULT, AUTO_CHEAP):
                        spec = case_spec(prefix + "-auto", scene, heldout_size, noise, heldout_seed)
                        spec.update(json.loads(json.dumps(m)))
                        spec["forest"] = {"trees": trees_of(m, trees)}
                        runs.append(spec)
            # and the default pipeline at LevelResolution Pyramid on the same cases (group
            # <prefix>-pyramid): what Auto 2 would give if it chose Pyramid where it chose the bank
            for scene in SCENES:
                for noise in heldout_noises:
                    spec = case_spec(prefix + "-pyramid", scene, heldout_size, noise, heldout_seed)
                    spec.update(json.loads(json.dumps(csc_method("Bank+CSC", level_resolution=RESOLUTIONS.index("Pyramid")))))
                    spec["resolution"] = "Pyramid"
                    spec["forest"] = {"trees": trees}
                    runs.append(spec)

    # CSC's dependence on its RandomSeed alone: strokes, scene and forest fixed.
    for m in (DEFAULT, CSC_ALONE):
        for seed in ([0, 1] if quick else [0, 1, 2, 3, 4]):
            spec = {"group": "csc-seeds", "scene": "OverlappingAlphabet", "size": size,
                    "noise": 0.25, "sweep_value": seed}
            spec.update(json.loads(json.dumps(m)))
            spec["csc"]["seed"] = seed
            spec["forest"] = {"trees": trees}
            runs.append(spec)

    # Stability: sweeps with several random seeds (scene noise, strokes, CSC, forest) per point.
    # The point every sweep passes through (noise 0.3, 3 slices, 100 seeds per class and slice,
    # no imbalance) runs once and counts in each sweep (memberships).
    # 48^3 (not 64^3) keeps the 150 sweep runs within a quarter of the evaluation's time
    seeds = [0, 1] if quick else [0, 1, 2, 3, 4]
    sweep_size = 32 if quick else 48
    compared = [BANK, DEFAULT, AUTO]
    baseline = {"noise": 0.3, "slices": 3, "max_per_class": 100, "imbalance": 1.0}
    sweeps = {
        "noise": ("noise", [0.2, 0.8] if quick else [0.1, 0.3, 0.6, 1.2]),
        "slices": ("slices", [1, 3] if quick else [1, 3, 5]),
        "seeds_per_class": ("max_per_class", [20, 100] if quick else [10, 100, 300]),
        "imbalance": ("imbalance", [1.0, 8.0] if quick else [1.0, 4.0, 16.0]),
    }
    points = {}
    for sweep, (key, values) in sweeps.items():
        for value in values:
            point = dict(baseline, **{key: value})
            points.setdefault(tuple(sorted(point.items())), []).append(("stability-" + sweep, value))
    for point, memberships in points.items():
        point = dict(point)
        for m in compared:
            for seed in seeds:
                spec = {"group": memberships[0][0], "memberships": memberships, "scene": "BallsAndRods",
                        "size": sweep_size, "noise": point["noise"], "scene_seed": seed,
                        "sweep_value": memberships[0][1]}
                spec.update(json.loads(json.dumps(m)))
                spec["seeding"] = {"seed": seed, "slices": point["slices"],
                                   "max_per_class": point["max_per_class"]}
                if point["imbalance"] != 1.0:
                    spec["seeding"]["imbalance"] = point["imbalance"]
                spec["forest"] = {"trees": trees_of(m, 30 if quick else 50), "seed": seed}
                if "csc" in spec:
                    spec["csc"]["seed"] = seed
                runs.append(spec)
    return runs


def run_batch(specs, plugin, data_dir, timeout):
    """Runs specs in one pvbatch process (one spec: its peak RSS is its own); a result per spec."""
    command = ["pvbatch", "--dr", os.path.join(HERE, "run_pipeline.py"), "--plugin", plugin,
               "--spec", json.dumps(specs[0] if len(specs) == 1 else specs), "--data-dir", data_dir]
    start = time.perf_counter()
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout * len(specs))
        output, code = done.stdout, done.returncode
        tail = (done.stdout + done.stderr).strip().splitlines()[-5:]
    except subprocess.TimeoutExpired as expired:
        output = expired.stdout.decode() if isinstance(expired.stdout, bytes) else (expired.stdout or "")
        code, tail = None, ["timeout after %d s" % (timeout * len(specs))]
    results = [json.loads(line[len("RESULT "):]) for line in output.splitlines() if line.startswith("RESULT ")]
    wall = round(time.perf_counter() - start, 2)
    for r in results:
        r["wall_s"] = wall if len(specs) == 1 else None
    for spec in specs[len(results):]:
        results.append(dict(spec, error="no result (exit %s): %s" % (code, " | ".join(tail))))
    return results


# Runs of these groups share pvbatch processes (batches of this many): they report Dice, and a
# process start (3.4 s) per run would cost a sixth of the evaluation.
BATCHED_GROUPS = ("stability-", "csc-seeds")
BATCH = 10


def batches(grid):
    single = [[s] for s in grid if not s["group"].startswith(BATCHED_GROUPS)]
    shared = [s for s in grid if s["group"].startswith(BATCHED_GROUPS)]
    return single + [shared[i:i + BATCH] for i in range(0, len(shared), BATCH)]


CSV_COLUMNS = ["group", "scene", "noise", "method", "atoms", "levels", "filter_sizes", "blackout",
               "hierarchical", "learning_iterations", "coding_iterations", "trees", "trees_used",
               "seed", "sweep_value", "seed_count", "feature_count", "bank_s", "feature_s", "train_s", "predict_s", "total_s",
               "peak_rss_mib", "mean_dice", "mean_dice_std", "forest_seeds", "per_class_dice", "predicted_classes", "finite",
               "oob_accuracy", "auto_features", "resolution", "error"]


def csv_row(r):
    csc = r.get("csc", {})
    dice = r.get("dice", {})
    return {
        "group": r.get("group"), "scene": r.get("scene"), "noise": r.get("noise"),
        "method": r.get("method"), "atoms": csc.get("atoms", ""), "levels": csc.get("levels", ""),
        "filter_sizes": " ".join(str(s) for s in csc.get("filter_sizes", [])),
        "blackout": csc.get("blackout", ""), "hierarchical": csc.get("hierarchical", ""),
        "learning_iterations": r.get("learning_iterations_used", csc.get("learning_iterations", "")),
        "coding_iterations": r.get("coding_iterations_used", csc.get("coding_iterations", "")),
        "trees": r.get("forest", {}).get("trees"), "trees_used": r.get("trees_used", ""),
        "seed": r.get("csc", {}).get("seed", 0) if r.get("group") == "csc-seeds" else r.get("seeding", {}).get("seed", 0), "sweep_value": r.get("sweep_value", ""),
        "seed_count": r.get("seed_count", ""), "feature_count": r.get("feature_count", ""),
        "bank_s": r.get("bank_s", ""), "feature_s": r.get("feature_s", ""),
        "train_s": r.get("train_s", ""), "predict_s": r.get("predict_s", ""),
        "total_s": r.get("total_s", ""), "peak_rss_mib": r.get("peak_rss_mib", ""),
        "mean_dice": r.get("mean_dice", ""),
        "mean_dice_std": r.get("mean_dice_std", ""), "forest_seeds": r.get("forest_seeds", 1),
        "per_class_dice": ";".join("%s=%.4f" % (k, v) for k, v in dice.items() if v is not None),
        "predicted_classes": r.get("predicted_classes", ""), "finite": r.get("finite", ""),
        "oob_accuracy": r.get("oob_accuracy", ""),
        "auto_features": " ".join(r.get("auto_features", [])), "resolution": r.get("resolution", ""),
        "error": r.get("error", ""),
    }


def label_of(r):
    csc = r.get("csc")
    if not csc or "levels" not in csc or "atoms" not in csc:
        return r["method"]
    if r["method"] == "Auto" and csc["levels"] == 0:
        return "Auto (bank only)"
    name = "%s %dx%d" % (r["method"], csc["levels"], csc["atoms"])
    if csc.get("blackout", 0) > 0:
        name += " +blackout"
    return name


def case_name(scene, noise):
    scene = scene.replace("file:", "").replace(".vti", "")
    return scene if noise is None else "%s %s" % (scene, noise)


def pareto_front(points):
    """Indices of points not dominated (lower time and higher Dice) by another."""
    front = []
    for i, (t, d) in enumerate(points):
        if not any((t2 <= t and d2 >= d) and (t2 < t or d2 > d) for t2, d2 in points):
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


def main_cases(results):
    """(scene, noise) of the main grid: synthetic scenes in SCENES order, then the real volumes."""
    main = [r for r in results if r.get("group") == "main"]
    cases = sorted(set((r["scene"], r["noise"]) for r in main),
                   key=lambda c: (c[0].startswith("file:"),
                                  SCENES.index(c[0]) if c[0] in SCENES else 99, c[0], str(c[1])))
    return cases


MARKERS = {"Tzeng11": "s", "Kniss3": "D", "FilterBank": "P", "CSC-single": "v", "CSC-multiscale": "^",
           "CSC-hierarchical": "o", "Bank+CSC": "h", "Auto": "*"}
COLORS = {"Tzeng11": "tab:blue", "Kniss3": "tab:orange", "FilterBank": "tab:cyan", "CSC-single": "tab:purple",
          "CSC-multiscale": "tab:green", "CSC-hierarchical": "tab:red", "Bank+CSC": "black", "Auto": "gold"}


def chart_pareto(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    main = [r for r in results if r.get("group") == "main" and "error" not in r]
    cases = main_cases(main)
    if not cases:
        return
    cols = min(6, len(cases))
    rows = int(math.ceil(len(cases) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 3.2 * rows), squeeze=False)
    for ax, (scene, noise) in zip(axes.flat, cases):
        runs = [r for r in main if r["scene"] == scene and r["noise"] == noise]
        pts = [(r["total_s"], r["mean_dice"]) for r in runs]
        for r in runs:
            big = r["method"] in ("Auto", "Bank+CSC")
            ax.scatter(r["total_s"], r["mean_dice"], marker=MARKERS.get(r["method"], "o"),
                       color=COLORS.get(r["method"], "grey"), s=110 if big else 28,
                       alpha=0.85, label=r["method"], edgecolors="k", linewidths=0.4, zorder=3)
        front = pareto_front(pts)
        ax.plot([pts[i][0] for i in front], [pts[i][1] for i in front], "k--", lw=0.8, zorder=2)
        ax.set_xscale("log")
        ax.set_title(case_name(scene, noise if noise is None else "noise %s" % noise), fontsize=9)
        ax.tick_params(labelsize=7)
        ax.grid(True, which="both", alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("features + forest (s, log)", fontsize=8)
    for ax in axes[:, 0]:
        ax.set_ylabel("mean Dice", fontsize=8)
    for ax in list(axes.flat)[len(cases):]:
        ax.axis("off")
    handles, labels = [], []
    for ax in axes.flat:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in labels:
                handles.append(h)
                labels.append(l)
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 2 * cols), fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.1 if cols < 4 else 0.04, 1, 1))
    fig.savefig(path, dpi=100)
    plt.close(fig)


def stability_groups(results):
    groups = {}
    for r in results:
        if "error" in r:
            continue
        for group, value in r.get("memberships", []):
            groups.setdefault((group, r["method"], value), []).append(r["mean_dice"])
    return groups


def chart_stability(results, output):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    groups = stability_groups(results)
    size = next((r["size"] for r in results if r.get("memberships")), 0)
    titles = {"stability-noise": "noise level", "stability-slices": "seeded slices",
              "stability-seeds_per_class": "max seeds per class and slice",
              "stability-imbalance": "background : foreground seed ratio"}
    for group, xlabel in titles.items():
        keys = [k for k in groups if k[0] == group]
        if not keys:
            continue
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for i, method in enumerate(m for m in PIPELINES if m in set(k[1] for k in keys)):
            xs = sorted(k[2] for k in keys if k[1] == method)
            means = [statistics.mean(groups[(group, method, x)]) for x in xs]
            spread = [statistics.pstdev(groups[(group, method, x)]) for x in xs]
            # a small horizontal offset so that the error bars do not hide each other
            shift = [x * (1 + 0.015 * (i - 1)) if group != "stability-noise" else x + 0.01 * (i - 1) for x in xs]
            ax.errorbar(shift, means, yerr=spread, marker=MARKERS.get(method, "o"), capsize=3, label=method,
                        color=COLORS.get(method) if method != "Auto" else "goldenrod")
        if group in ("stability-seeds_per_class", "stability-imbalance"):
            ax.set_xscale("log")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("mean Dice (mean and std over seeds)")
        ax.set_title("BallsAndRods %d³: %s" % (size, xlabel))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(output, group + ".png"), dpi=110)
        plt.close(fig)


def size96_section(ok):
    """The 96^3 group: per scene and noise, the bank, the default pipeline and Auto."""
    runs = [r for r in ok if r.get("group") == "size96"]
    if not runs:
        return []
    methods = ["FilterBank", "Bank+CSC", "Auto"]
    table = {(r["scene"], r["noise"], r["method"]): r for r in runs}
    cases = [(s, n) for s in SCENES for n in LARGE_NOISES if all((s, n, m) in table for m in methods)]
    lines = ["", "## At 96³, noise 0, 0.35 and 0.7 (scenes and strokes of seed %d; mean Dice / seconds)" % LARGE_SEED, "",
             "| case | FilterBank | Bank+CSC | Auto | Bank+CSC − FilterBank | Auto − Bank+CSC | Auto chose |",
             "|---|---|---|---|---|---|---|"]
    for c in cases:
        b, d, a = (table[c + (m,)] for m in methods)
        chose = ("bank + CSC %dx%d" % (a["csc"]["levels"], a["csc"]["atoms"]) if a["csc"]["levels"]
                 else "bank only") + ", %d trees" % int(a.get("trees_used", 0))
        lines.append("| %s | %s | %+.3f | %+.3f | %s |" % (
            case_name(*c), " | ".join("%.3f / %.1f" % (r["mean_dice"], r["total_s"]) for r in (b, d, a)),
            d["mean_dice"] - b["mean_dice"], a["mean_dice"] - d["mean_dice"], chose))
    if not cases:
        return lines
    means = {m: statistics.mean(table[c + (m,)]["mean_dice"] for c in cases) for m in methods}
    times = {m: statistics.mean(table[c + (m,)]["total_s"] for c in cases) for m in methods}
    lines.append("| **mean, %d cases** | %s | %+.3f | %+.3f | |" % (
        len(cases), " | ".join("**%.3f** / %.1f" % (means[m], times[m]) for m in methods),
        means["Bank+CSC"] - means["FilterBank"], means["Auto"] - means["Bank+CSC"]))
    gains = [(c, table[c + ("Bank+CSC",)]["mean_dice"] - table[c + ("FilterBank",)]["mean_dice"]) for c in cases]
    below = [case_name(*c) + " (%+.3f)" % g for c, g in gains if g < -0.01]
    lines += ["", "Bank+CSC against FilterBank: mean %+.3f, %d cases below −0.01%s. Auto against Bank+CSC: %+.3f "
              "in %.2f of its time." % (
                  means["Bank+CSC"] - means["FilterBank"], len(below), (": " + ", ".join(below)) if below else "",
                  means["Auto"] - means["Bank+CSC"], times["Auto"] / times["Bank+CSC"])]
    return lines


def resolution_section(ok):
    """The LevelResolution A/B: the default pipeline with Full and Pyramid per case, side by side."""
    runs = [r for r in ok if r.get("group") == "resolution"]
    table = {}
    for r in runs:
        table[((r["scene"], r.get("size"), r["noise"]), r["resolution"])] = r
    cases = sorted(set(c for c, _ in table if all((c, m) in table for m in RESOLUTIONS)),
                   key=lambda c: (c[1] or 64, c[0].startswith("file:"), SCENES.index(c[0]) if c[0] in SCENES else 99,
                                  str(c[2])))
    if not cases:
        return []
    seeds = max(r.get("forest_seeds", 1) for r in runs)
    lines = ["", "## LevelResolution Full against Pyramid (Bank+CSC; mean Dice over %d forest seeds / seconds, "
             "features + forest; a case's two runs one after the other)" % seeds, "",
             "| case | Full | Pyramid | Pyramid − Full (Dice) | Pyramid / Full (time) | Pyramid / Full (CSC CPU time) |",
             "|---|---|---|---|---|---|"]

    def csc_s(r):
        # the CSC stage's CPU seconds (all threads): the wall time follows the machine's load
        return r["feature_cpu_s"] - r["bank_cpu_s"]

    for c in cases:
        f, p = table[(c, "Full")], table[(c, "Pyramid")]
        name = case_name(c[0], c[2]) + ("" if c[1] in (None, 64) else " (%d³)" % c[1])
        lines.append("| %s | %.3f / %.1f | %.3f / %.1f | %+.3f | %.2f | %.2f |" % (
            name, f["mean_dice"], f["total_s"], p["mean_dice"], p["total_s"], p["mean_dice"] - f["mean_dice"],
            p["total_s"] / f["total_s"], csc_s(p) / csc_s(f)))
    verdicts = []
    for label, subset in (("64³ and real", [c for c in cases if c[1] != 96]), ("96³", [c for c in cases if c[1] == 96]),
                          ("all", cases)):
        if not subset:
            continue
        full = statistics.mean(table[(c, "Full")]["mean_dice"] for c in subset)
        pyramid = statistics.mean(table[(c, "Pyramid")]["mean_dice"] for c in subset)
        time_ratio = (sum(table[(c, "Pyramid")]["total_s"] for c in subset) /
                      sum(table[(c, "Full")]["total_s"] for c in subset))
        csc_ratio = sum(csc_s(table[(c, "Pyramid")]) for c in subset) / sum(csc_s(table[(c, "Full")]) for c in subset)
        lines.append("| **mean, %s (%d)** | **%.3f** | **%.3f** | %+.3f | %.2f | %.2f |" % (
            label, len(subset), full, pyramid, pyramid - full, time_ratio, csc_ratio))
        if label == "all":
            worst = min(subset, key=lambda c: table[(c, "Pyramid")]["mean_dice"] - table[(c, "Full")]["mean_dice"])
            drop = table[(worst, "Pyramid")]["mean_dice"] - table[(worst, "Full")]["mean_dice"]
            passes = pyramid - full >= -RESOLUTION_MEAN and drop >= -RESOLUTION_CASE
            verdicts.append("Rule (Pyramid becomes the default if its mean Dice is within %.3f of Full's and no case "
                            "is worse by more than %.2f): mean %+.4f, worst case %s %+.3f: %s." % (
                                RESOLUTION_MEAN, RESOLUTION_CASE, pyramid - full, case_name(worst[0], worst[2]), drop,
                                "passes" if passes else "fails"))
    return lines + [""] + verdicts


def auto_models_section(ok):
    """Auto with cheaper models (groups automodels-*): per case the default pipeline (Full), Auto
    Model size and Auto Cheapest models, and per group Auto against the default: mean Dice, the
    worst case, the time ratio (wall, and CPU seconds of all threads, which other jobs' load moves
    less). Target: within 0.01 mean Dice at no more than half the time."""
    runs = [r for r in ok if r.get("group", "").startswith("automodels")]
    columns = [("Bank+CSC", "Bank+CSC (Full)"), (AUTO_MODES[1], "Auto Model size"),
               (AUTO_MODES[2], "Auto Cheapest models")]

    def column_of(r):
        if r["method"] == "Bank+CSC":
            return "Bank+CSC"
        return AUTO_MODES[r.get("csc", {}).get("auto", 1)]

    table = {((r["scene"], r.get("size"), r["noise"]), column_of(r)): r for r in runs}
    cases = sorted(set(c for c, _ in table if all((c, k) in table for k, _ in columns)),
                   key=lambda c: (c[1] == 96, c[0].startswith("file:"), SCENES.index(c[0]) if c[0] in SCENES else 99,
                                  str(c[2])))
    if not cases:
        return []

    def chose(r):
        if r["csc"]["levels"] == 0:
            return "bank only"
        resolution = r.get("auto_level_resolution")
        return "%dx%d%s" % (r["csc"]["levels"], r["csc"]["atoms"], (" " + resolution[0]) if resolution else "")

    def score(r):
        values = r.get("auto_feature_scores") or [-1]
        return "%.3f" % values[0] if values[0] >= 0 else "–"

    lines = ["", "## Auto with cheaper models (mean Dice / seconds, features + forest; Auto's choice; the "
             "bank's slice-validation score)", "",
             "| case | %s | score | Model size chose | Cheapest chose | Cheapest − Full |" % " | ".join(l for _, l in columns),
             "|---|---|---|---|---|---|---|---|"]
    for c in cases:
        f, a, b = (table[(c, k)] for k, _ in columns)
        name = case_name(c[0], c[2]) + ("" if c[1] in (None, 64) else " (%d³)" % c[1])
        lines.append("| %s | %s | %s | %s | %s | %+.3f |" % (
            name, " | ".join("%.3f / %.1f" % (r["mean_dice"], r["total_s"]) for r in (f, a, b)), score(a),
            chose(a), chose(b), b["mean_dice"] - f["mean_dice"]))
    lines += ["", "| group | Full | Auto Model size | Auto Cheapest models | worst case, Cheapest − Full |",
              "|---|---|---|---|---|"]
    for label, subset in (("64³ and real", [c for c in cases if c[1] != 96]), ("96³", [c for c in cases if c[1] == 96]),
                          ("all", cases)):
        if not subset:
            continue
        full = [table[(c, "Bank+CSC")] for c in subset]
        cells = ["%.3f" % statistics.mean(r["mean_dice"] for r in full)]
        for key, _ in columns[1:]:
            rows = [table[(c, key)] for c in subset]
            wall = sum(r["total_s"] for r in rows) / sum(r["total_s"] for r in full)
            cpu = (sum(r["total_cpu_s"] for r in rows) / sum(r["total_cpu_s"] for r in full)
                   if all("total_cpu_s" in r for r in rows + full) else float("nan"))
            dice = statistics.mean(r["mean_dice"] for r in rows)
            cells.append("%.3f (%+.3f), time %.2f, CPU %.2f" % (
                dice, dice - statistics.mean(r["mean_dice"] for r in full), wall, cpu))
        worst = min(subset, key=lambda c: table[(c, AUTO_MODES[2])]["mean_dice"] - table[(c, "Bank+CSC")]["mean_dice"])
        lines.append("| %s (%d) | %s | %s %+.3f |" % (
            label, len(subset), " | ".join(cells), case_name(worst[0], worst[2]) + ("" if worst[1] != 96 else " (96³)"),
            table[(worst, AUTO_MODES[2])]["mean_dice"] - table[(worst, "Bank+CSC")]["mean_dice"]))
    return lines


def heldout_auto_section(ok, prefix, size, noises, seed):
    """Auto Cheapest models on cases its thresholds were not set on (groups <prefix>-*, one of
    HELDOUT_SETS): per case the bank, the default pipeline (Full), the default pipeline at
    Pyramid, Auto 2 with its choice and the bank's validation (score, mean probability of the
    seeds' own class), and Auto 2 of an earlier rule where results of it were merged (runs tagged
    auto_rule, --merge); over all cases each against the default pipeline (the best fixed
    pipeline of the grid): mean Dice, worst case, wall and CPU time ratios. Target (issue: CSC at
    a fraction of its cost): within 0.01 mean Dice in at most half the time."""
    runs = [r for r in ok if r.get("group", "").startswith(prefix + "-")]

    def column_of(r):
        if r.get("group") == prefix + "-pyramid":
            return "Pyramid"
        return r["method"] + ((" (" + r["auto_rule"] + ")") if r["method"] == "Auto" and r.get("auto_rule") else "")

    table = {((r["scene"], r["noise"]), column_of(r)): r for r in runs}
    columns = ["FilterBank", "Bank+CSC", "Pyramid", "Auto"]
    cases = sorted(set(c for c, _ in table if all((c, k) in table for k in columns)),
                   key=lambda c: (SCENES.index(c[0]) if c[0] in SCENES else 99, c[1]))
    if not cases:
        return []
    earlier = sorted(set(k for _, k in table if k.startswith("Auto (")))
    earlier = [k for k in earlier if all((c, k) in table for c in cases)]

    def bank_only(r):
        return r["csc"]["levels"] == 0

    def chose(r):
        if bank_only(r):
            return "bank only"
        resolution = r.get("auto_level_resolution")
        return "CSC" + ((" " + resolution[0]) if resolution else "")

    def validation(r):
        score = r.get("auto_feature_scores", [float("nan")])[0]
        confidence = r.get("auto_feature_confidence", [float("nan")])[0]
        return "%.3f / %.3f" % (score, confidence)

    lines = ["", "## Auto Cheapest models on held-out scenes (%d³, noise %s, scenes and strokes drawn with seed %d; "
             "mean Dice / seconds)" % (size, " and ".join(str(n) for n in noises), seed), "",
             "| case | bank | Bank+CSC (Full) | Bank+CSC (Pyramid) | Auto Cheapest models | chose | bank's score / confidence | "
             "Auto − Full |" + "".join(" %s | chose |" % k for k in earlier),
             "|---|---|---|---|---|---|---|---|" + "---|---|" * len(earlier)]
    for c in cases:
        rows = [table[(c, k)] for k in columns]
        lines.append("| %s | %s | %s | %s | %+.3f |%s" % (
            case_name(c[0], c[1]), " | ".join("%.3f / %.1f" % (r["mean_dice"], r["total_s"]) for r in rows),
            chose(rows[3]), validation(rows[3]), rows[3]["mean_dice"] - rows[1]["mean_dice"],
            "".join(" %.3f / %.1f | %s |" % (table[(c, k)]["mean_dice"], table[(c, k)]["total_s"], chose(table[(c, k)]))
                    for k in earlier)))

    lines += ["", "| against Bank+CSC (Full), %d cases | mean Dice | worst case | wall time | CPU time |" % len(cases),
              "|---|---|---|---|---|"]
    full = [table[(c, "Bank+CSC")] for c in cases]
    for key in ["FilterBank", "Pyramid"] + earlier + ["Auto"]:
        rows = [table[(c, key)] for c in cases]
        gains = [r["mean_dice"] - f["mean_dice"] for r, f in zip(rows, full)]
        worst = min(range(len(cases)), key=lambda i: gains[i])
        cpu = (sum(r["total_cpu_s"] for r in rows) / sum(f["total_cpu_s"] for f in full)
               if all("total_cpu_s" in r for r in rows + full) else float("nan"))
        lines.append("| %s | %+.4f | %s %+.3f | %.2f | %.2f |" % (
            key, statistics.mean(gains), case_name(*cases[worst]), gains[worst],
            sum(r["total_s"] for r in rows) / sum(f["total_s"] for f in full), cpu))
    return lines


def summary(results, output, quick):
    ok = [r for r in results if "error" not in r]
    lines = ["# SparseVR evaluation%s" % (" (quick mode)" if quick else ""), ""]
    failed = [r for r in results if "error" in r]
    lines.append("%d runs, %d failed." % (len(results), len(failed)))
    for r in failed:
        lines.append("- failed: %s %s: %s" % (r.get("scene"), label_of(r), r["error"]))
    lines.append("")
    forest_seeds = max([r.get("forest_seeds", 1) for r in ok if r.get("group") in FOREST_SEEDED_GROUPS] or [1])
    lines.append("Time: features + forest (train and predict) in seconds, one pvbatch process per run; "
                 "Dice: mean over the classes (Classification Accuracy)" +
                 (", averaged over %d forest seeds per run of the main grid, size96, resolution and automodels (time: the first forest's)."
                  % forest_seeds
                  if forest_seeds > 1 else ", one forest per run."))
    lines.append("")

    def mean(values):
        values = list(values)
        return statistics.mean(values) if values else float("nan")

    main = [r for r in ok if r.get("group") == "main"]
    cases = main_cases(main)

    def run_of(scene, noise, method, pred=None):
        rows = [r for r in main if r["scene"] == scene and r["noise"] == noise and r["method"] == method and
                (pred is None or pred(r))]
        return rows[0] if rows else None

    def default_csc(r):
        return r["csc"].get("blackout", 0) > 0 and r["csc"].get("hierarchical", True) and r["csc"]["levels"] == 3

    def pipeline_run(scene, noise, method):
        return run_of(scene, noise, method, default_csc if method == "CSC-hierarchical" else None)

    table = {(c, m): pipeline_run(c[0], c[1], m) for c in cases for m in PIPELINES}
    if cases:  # (a run of other groups only, e.g. --only size96, has none)
        lines += ["## The pipelines, per scene and noise (mean Dice / seconds)", "",
                  "| case | " + " | ".join(PIPELINES) + " | Bank+CSC − FilterBank | Auto chose |",
                  "|---|" + "---|" * (len(PIPELINES) + 2)]
    for c in cases:
        cells = []
        for m in PIPELINES:
            r = table[(c, m)]
            cells.append("%.3f / %.1f" % (r["mean_dice"], r["total_s"]) if r else "–")
        b, d, a = table[(c, "FilterBank")], table[(c, "Bank+CSC")], table[(c, "Auto")]
        gain = "%+.3f" % (d["mean_dice"] - b["mean_dice"]) if b and d else "–"
        chose = ("bank + CSC %dx%d" % (a["csc"]["levels"], a["csc"]["atoms"]) if a["csc"]["levels"]
                 else "bank only") + ", %d trees" % int(a.get("trees_used", 0)) if a else "–"
        lines.append("| %s | %s | %s | %s |" % (case_name(*c), " | ".join(cells), gain, chose))

    def group_mean(subset, label):
        if not subset:
            return
        cells = []
        for m in PIPELINES:
            rows = [table[(c, m)] for c in subset]
            if all(rows):
                cells.append("**%.3f** / %.1f" % (mean(r["mean_dice"] for r in rows), mean(r["total_s"] for r in rows)))
            else:
                cells.append("–")
        gains = [table[(c, "Bank+CSC")]["mean_dice"] - table[(c, "FilterBank")]["mean_dice"] for c in subset
                 if table[(c, "Bank+CSC")] and table[(c, "FilterBank")]]
        lines.append("| %s | %s | %s | |" % (label, " | ".join(cells), "%+.3f" % mean(gains) if gains else "–"))

    synthetic = [c for c in cases if not c[0].startswith("file:")]
    real = [c for c in cases if c[0].startswith("file:")]
    group_mean(synthetic, "**mean, %d synthetic**" % len(synthetic))
    group_mean(real, "**mean, %d real**" % len(real))
    group_mean(cases, "**mean, all %d**" % len(cases))

    gains = [(c, table[(c, "Bank+CSC")]["mean_dice"] - table[(c, "FilterBank")]["mean_dice"]) for c in cases
             if table[(c, "Bank+CSC")] and table[(c, "FilterBank")]]
    if gains:
        worst = min(gains, key=lambda g: g[1])
        lines += ["", "**Bank+CSC against FilterBank** (target: mean ≥ +0.02, no case below −0.01): mean %+.3f "
                  "over %d cases, %d cases below −0.01, worst %s (%+.3f), best %s (%+.3f)." % (
                      mean(g for _, g in gains), len(gains), sum(1 for _, g in gains if g < -0.01),
                      case_name(*worst[0]), worst[1], case_name(*max(gains, key=lambda g: g[1])[0]),
                      max(g for _, g in gains))]

    # Auto against the best fixed pipeline: the one of highest mean Dice over all cases (what a user
    # would fix without Auto), and per case the best fixed pipeline of that case (with hindsight).
    complete = [c for c in cases if all(table[(c, m)] for m in PIPELINES)]
    if complete:
        by_mean = {m: mean(table[(c, m)]["mean_dice"] for c in complete) for m in FIXED}
        best = max(by_mean, key=by_mean.get)
        auto_dice = mean(table[(c, "Auto")]["mean_dice"] for c in complete)
        auto_time = mean(table[(c, "Auto")]["total_s"] for c in complete)
        best_time = mean(table[(c, best)]["total_s"] for c in complete)
        hindsight = [max((table[(c, m)] for m in FIXED), key=lambda r: r["mean_dice"]) for c in complete]
        lines += ["", "**Auto against the best fixed pipeline** (target: within 0.01 mean Dice at ≤ half its time), "
                  "over %d cases: the best fixed pipeline on average is %s, %.3f in %.1f s on average; Auto %.3f "
                  "(%+.3f) in %.1f s (%.2f of its time). The best fixed pipeline of each case, chosen with "
                  "hindsight: %.3f in %.1f s on average (Auto %+.3f)." % (
                      len(complete), best, by_mean[best], best_time, auto_dice, auto_dice - by_mean[best],
                      auto_time, auto_time / best_time, mean(r["mean_dice"] for r in hindsight),
                      mean(r["total_s"] for r in hindsight), auto_dice - mean(r["mean_dice"] for r in hindsight)),
                  "", "Against the default pipeline (Bank+CSC), whose choice Auto automates: Bank+CSC %.3f in %.1f s; "
                  "Auto %+.3f in %.2f of its time." % (
                      mean(table[(c, "Bank+CSC")]["mean_dice"] for c in complete),
                      mean(table[(c, "Bank+CSC")]["total_s"] for c in complete),
                      auto_dice - mean(table[(c, "Bank+CSC")]["mean_dice"] for c in complete),
                      auto_time / mean(table[(c, "Bank+CSC")]["total_s"] for c in complete)),
                  "", "| case | Auto Dice / s | best fixed of the case | its Dice / s | Auto − it | Auto time / %s time |" % best,
                  "|---|---|---|---|---|---|"]
        for c, h in zip(complete, hindsight):
            a = table[(c, "Auto")]
            lines.append("| %s | %.3f / %.1f | %s | %.3f / %.1f | %+.3f | %.2f |" % (
                case_name(*c), a["mean_dice"], a["total_s"], h["method"], h["mean_dice"], h["total_s"],
                a["mean_dice"] - h["mean_dice"], a["total_s"] / table[(c, best)]["total_s"]))

    lines += size96_section(ok)
    lines += resolution_section(ok)
    lines += auto_models_section(ok)
    for heldout in HELDOUT_SETS:
        lines += heldout_auto_section(ok, *heldout)

    # The paper's ablations (CSC alone, the CSC defaults but for what is ablated).
    ablation_cases = [c for c in cases if c[0] in ABLATION_SCENES]
    kinds = [("single-scale", "CSC-single"), ("multi-scale", "CSC-multiscale"), ("hierarchical", "CSC-hierarchical")]
    if ablation_cases:
        lines += ["", "## The paper's ablations (paper, Alphabet: single-scale %.3f, multi-scale %.3f, hierarchical "
                  "%.3f; without / with blackout %.3f / %.3f)" % (
                      PAPER_HIERARCHY["single-scale"], PAPER_HIERARCHY["multi-scale"], PAPER_HIERARCHY["hierarchical"],
                      PAPER_BLACKOUT["without"], PAPER_BLACKOUT["with"]), "",
                  "CSC alone (no filter bank), defaults but for the dictionary type; Dice without / with blackout.", "",
                  "| case | single-scale | multi-scale | hierarchical | Tzeng11 | Kniss3 | FilterBank | Bank+CSC |",
                  "|---|---|---|---|---|---|---|---|"]
    for c in ablation_cases:
        cells = []
        for _, method in kinds:
            pair = []
            for on in (False, True):
                r = run_of(c[0], c[1], method, lambda r, on=on: (r["csc"].get("blackout", 0) > 0) == on)
                pair.append("%.3f" % r["mean_dice"] if r else "–")
            cells.append(" / ".join(pair))
        for method in ("Tzeng11", "Kniss3", "FilterBank", "Bank+CSC"):
            r = run_of(c[0], c[1], method)
            cells.append("%.3f" % r["mean_dice"] if r else "–")
        lines.append("| %s | %s |" % (case_name(*c), " | ".join(cells)))

    seeds_rows = [r for r in ok if r.get("group") == "csc-seeds"]
    if seeds_rows:
        lines += ["", "## CSC RandomSeed (OverlappingAlphabet, noise 0.25; strokes and forest fixed; target std ≤ 0.02)",
                  "", "| pipeline | Dice per CSC seed | mean | std |", "|---|---|---|---|"]
        for method in ("Bank+CSC", "CSC-hierarchical"):
            rows = sorted((r for r in seeds_rows if r["method"] == method), key=lambda r: r["sweep_value"])
            if rows:
                dices = [r["mean_dice"] for r in rows]
                lines.append("| %s | %s | %.3f | %.3f |" % (method, " ".join("%.3f" % d for d in dices),
                                                           mean(dices), statistics.pstdev(dices)))

    size = next((r["size"] for r in results if r.get("memberships")), 0)
    count = max([len(d) for d in stability_groups(results).values()] or [0])
    if count:
        lines += ["", "## Stability (BallsAndRods %d³, mean and std of mean Dice over %d seeds of scene noise, strokes, "
                  "CSC and forest)" % (size, count), "", "| sweep | value | method | mean | std | runs |",
                  "|---|---|---|---|---|---|"]
    order = {m: i for i, m in enumerate(PIPELINES)}
    for (group, method, value), dices in sorted(stability_groups(results).items(),
                                                key=lambda kv: (kv[0][0], kv[0][2], order.get(kv[0][1], 9))):
        lines.append("| %s | %s | %s | %.3f | %.3f | %d |" % (group.replace("stability-", ""), value, method,
                                                            statistics.mean(dices), statistics.pstdev(dices), len(dices)))
    with open(os.path.join(output, "summary.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--output", required=True)
    parser.add_argument("--data-dir", default=os.path.join(HERE, "..", "..", "..", "..", "shared", "data"))
    parser.add_argument("--quick", action="store_true", help="a small grid that fits in a few minutes")
    parser.add_argument("--timeout", type=int, default=1800, help="seconds allowed per run")
    parser.add_argument("--only", default="", help="run only groups starting with this prefix")
    parser.add_argument("--method", default="", help="run only the runs of this method (e.g. Auto) in those groups")
    parser.add_argument("--forest-seeds", type=int, default=1,
                        help="forests per run of the main grid and of size96 (RandomSeed 0..N-1 on the same features and "
                             "seeds); its Dice is their mean, the CSV also gives their spread")
    parser.add_argument("--report", action="store_true",
                        help="no runs: redraw the charts and summary from <output>/results.json")
    parser.add_argument("--merge", action="append", default=[], metavar="DIR[=RULE]",
                        help="with --report, also the runs of DIR/results.json; =RULE tags its Auto runs as made "
                             "by an earlier Auto rule (auto_rule RULE), listed beside this revision's (repeatable)")
    args = parser.parse_args()
    if args.report:
        with open(os.path.join(args.output, "results.json")) as f:
            results = json.load(f)
        for merged in args.merge:
            directory, _, rule = merged.partition("=")
            with open(os.path.join(directory, "results.json")) as f:
                for r in json.load(f):
                    if rule and r.get("method") == "Auto":
                        r["auto_rule"] = rule
                    results.append(r)
        chart_pareto(results, os.path.join(args.output, "pareto.png"))
        chart_stability(results, args.output)
        print(summary(results, args.output, args.quick))
        return 0
    os.makedirs(args.output, exist_ok=True)
    data_dir = os.path.abspath(args.data_dir)
    grid = [s for s in build_grid(args.quick, data_dir)
            if s["group"].startswith(args.only) and (not args.method or s["method"] == args.method)]
    if args.forest_seeds > 1:
        for spec in grid:
            if spec["group"] in FOREST_SEEDED_GROUPS:
                spec["forest"]["extra_seeds"] = list(range(1, args.forest_seeds))
    print("evaluate: %d runs" % len(grid))
    results = []
    with open(os.path.join(args.output, "results.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=CSV_COLUMNS)
        writer.writeheader()
        for batch in batches(grid):
            for r in run_batch(batch, args.plugin, data_dir, args.timeout):
                results.append(r)
                writer.writerow(csv_row(r))
                f.flush()
                print("[%d/%d] %-16s %-26s noise %-5s trees %-4s -> %s" % (
                    len(results), len(grid), r.get("scene"), label_of(r), r.get("noise"),
                    r.get("forest", {}).get("trees"),
                    r.get("error") or "Dice %.3f in %.1f s" % (r["mean_dice"], r["total_s"])))
                sys.stdout.flush()
    with open(os.path.join(args.output, "results.json"), "w") as f:
        json.dump(results, f, indent=1)
    chart_pareto(results, os.path.join(args.output, "pareto.png"))
    chart_stability(results, args.output)
    print(summary(results, args.output, args.quick))
    return 1 if any("error" in r for r in results) else 0


if __name__ == "__main__":
    sys.exit(main())
