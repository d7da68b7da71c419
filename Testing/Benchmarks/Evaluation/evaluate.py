"""SparseVR's evaluation: speed against accuracy, stability where methods fail, and model size.

Runs whole pipelines (features -> forest -> Classification Accuracy) over a grid of methods and
model sizes, on the synthetic scenes at several noise levels and on the team's labeled volumes,
each run in its own pvbatch process. Writes

    <output>/results.csv        one row per run
    <output>/pareto.png         time (log) against mean Dice, a panel per scene, Pareto front marked
    <output>/stability-*.png    Dice against noise, seeded slices, seeds per class, imbalance
    <output>/summary.md         the ablations next to the paper's numbers, and the spread of Dice

Usage (Scripts/evaluate.sh wraps it):
    /usr/bin/python3 evaluate.py --plugin <SparseVR.so> --output <dir> [--quick] [--data-dir <dir>]

RunSpec (the JSON given to run_pipeline.py): scene (a Synthetic Scene name, or "file:<name>.vti"
in --data-dir), size, noise, scene_seed, method (Tzeng11 | Kniss3 | CSC-single | CSC-multiscale
| CSC-hierarchical | Auto), csc {levels, atoms, filter_sizes, blackout, hierarchical,
learning_iterations, coding_iterations, seed}, forest {trees, seed, ...}, seeding {slices,
max_per_class, erosion, seed, imbalance, given}, group (which experiment the run belongs to).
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


def csc_method(name, levels, atoms, sizes, blackout, hierarchical=True, **extra):
    csc = {"levels": levels, "atoms": atoms, "filter_sizes": sizes, "blackout": blackout,
           "hierarchical": hierarchical}
    csc.update(extra)
    return {"method": name, "csc": csc}


def methods(quick):
    """The feature methods compared, each with and without blackout where it applies."""
    atoms = 8 if quick else 24
    out = [{"method": "Tzeng11"}, {"method": "Kniss3"}]
    for blackout in (0.0, 0.125):
        out.append(csc_method("CSC-single", 1, atoms, [7], blackout))
        out.append(csc_method("CSC-multiscale", 3, atoms, [7, 15, 31], blackout, hierarchical=False))
        out.append(csc_method("CSC-hierarchical", 3, atoms, [7, 15, 31], blackout))
    return out


def model_sizes(quick):
    """Smaller and larger CSC models and forests, for the speed-accuracy chart."""
    if quick:
        return [csc_method("CSC-hierarchical", 2, 4, [5, 9], 0.125)]
    return [csc_method("CSC-hierarchical", 2, 8, [7, 15], 0.125),
            csc_method("CSC-hierarchical", 3, 12, [7, 15, 31], 0.125),
            csc_method("CSC-hierarchical", 3, 32, [7, 15, 31], 0.125)]


def build_grid(quick, data_dir):
    size = 32 if quick else 64
    scenes = ["BallsAndRods", "Alphabet"] if quick else \
        ["NoisySpiral", "Alphabet", "OverlappingAlphabet", "Tubes", "BallsAndRods"]
    noises = [0.3] if quick else [0.25, 0.6]
    runs = []
    auto = {"method": "Auto", "csc": {"blackout": 0.125}}
    for scene in scenes:
        for noise in noises:
            # the methods with a 100-tree forest; the model sizes also with 25 trees; Auto picks
            # its own model and forest size (NumberOfTrees 0)
            entries = [(m, 30 if quick else 100) for m in methods(quick)]
            entries += [(m, t) for m in model_sizes(quick) for t in ([30] if quick else [25, 100])]
            entries.append((auto, 0))
            for m, trees in entries:
                spec = {"group": "main", "scene": scene, "size": size, "noise": noise}
                spec.update(json.loads(json.dumps(m)))
                spec["forest"] = {"trees": trees}
                runs.append(spec)
    if not quick:
        for name in ("em-membranes.vti", "flair-lesion.vti"):
            if os.path.exists(os.path.join(data_dir, name)):
                for m in [{"method": "Tzeng11"}, {"method": "Kniss3"},
                          csc_method("CSC-hierarchical", 3, 24, [7, 15, 31], 0.125), auto]:
                    spec = {"group": "main", "scene": "file:" + name, "noise": None,
                            "seeding": {"given": True}, "forest": {"trees": 0 if m is auto else 100}}
                    spec.update(json.loads(json.dumps(m)))
                    runs.append(spec)
            else:
                print("evaluate: %s not found in %s, skipped" % (name, data_dir))

    # Stability: sweeps with several random seeds per point.
    seeds = [0, 1] if quick else [0, 1, 2, 3, 4]
    compared = [{"method": "Tzeng11"},
                csc_method("CSC-hierarchical", 2 if quick else 3, 4 if quick else 16,
                           [5, 9] if quick else [7, 15, 31], 0.125)]
    sweeps = {
        "noise": [("noise", v) for v in ([0.2, 0.8] if quick else [0.1, 0.3, 0.6, 0.9, 1.2])],
        "slices": [("slices", v) for v in ([1, 3] if quick else [1, 2, 3, 5])],
        "seeds_per_class": [("max_per_class", v) for v in ([20, 200] if quick else [10, 30, 100, 300])],
        "imbalance": [("imbalance", v) for v in ([1.0, 8.0] if quick else [1.0, 4.0, 16.0])],
    }
    sweep_scene = "BallsAndRods"
    for sweep, points in sweeps.items():
        for key, value in points:
            for m in compared:
                for seed in seeds:
                    spec = {"group": "stability-" + sweep, "scene": sweep_scene, "size": size,
                            "noise": 0.3, "scene_seed": seed, "sweep_value": value}
                    spec.update(json.loads(json.dumps(m)))
                    spec["seeding"] = {"seed": seed, "slices": 3, "max_per_class": 100}
                    spec["forest"] = {"trees": 30 if quick else 50, "seed": seed}
                    if "csc" in spec:
                        spec["csc"]["seed"] = seed
                    if key == "noise":
                        spec["noise"] = value
                    else:
                        spec["seeding"][key] = value
                    runs.append(spec)
    return runs


def run_one(spec, plugin, data_dir, timeout):
    command = ["pvbatch", "--dr", os.path.join(HERE, "run_pipeline.py"), "--plugin", plugin,
               "--spec", json.dumps(spec), "--data-dir", data_dir]
    start = time.perf_counter()
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return dict(spec, error="timeout after %d s" % timeout)
    for line in done.stdout.splitlines():
        if line.startswith("RESULT "):
            result = json.loads(line[len("RESULT "):])
            result["wall_s"] = round(time.perf_counter() - start, 2)
            return result
    tail = (done.stdout + done.stderr).strip().splitlines()[-5:]
    return dict(spec, error="no result (exit %d): %s" % (done.returncode, " | ".join(tail)))


CSV_COLUMNS = ["group", "scene", "noise", "method", "atoms", "levels", "filter_sizes", "blackout",
               "hierarchical", "learning_iterations", "coding_iterations", "trees", "trees_used",
               "seed", "sweep_value", "seed_count", "feature_s", "train_s", "predict_s", "total_s",
               "peak_rss_mib", "mean_dice", "per_class_dice", "predicted_classes", "finite",
               "oob_accuracy", "error"]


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
        "seed": r.get("seeding", {}).get("seed", 0), "sweep_value": r.get("sweep_value", ""),
        "seed_count": r.get("seed_count", ""), "feature_s": r.get("feature_s", ""),
        "train_s": r.get("train_s", ""), "predict_s": r.get("predict_s", ""),
        "total_s": r.get("total_s", ""), "peak_rss_mib": r.get("peak_rss_mib", ""),
        "mean_dice": r.get("mean_dice", ""),
        "per_class_dice": ";".join("%s=%.4f" % (k, v) for k, v in dice.items() if v is not None),
        "predicted_classes": r.get("predicted_classes", ""), "finite": r.get("finite", ""),
        "oob_accuracy": r.get("oob_accuracy", ""), "error": r.get("error", ""),
    }


def label_of(r):
    csc = r.get("csc")
    if not csc:
        return r["method"]
    name = "%s %dx%d" % (r["method"], csc["levels"], csc["atoms"])
    if csc.get("blackout", 0) > 0:
        name += " +blackout"
    return name


def pareto_front(points):
    """Indices of points not dominated (lower time and higher Dice) by another."""
    front = []
    for i, (t, d) in enumerate(points):
        if not any((t2 <= t and d2 >= d) and (t2 < t or d2 > d) for t2, d2 in points):
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


def chart_pareto(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    main = [r for r in results if r.get("group") == "main" and "error" not in r]
    scenes = sorted(set(r["scene"] for r in main))
    if not scenes:
        return
    cols = min(3, len(scenes))
    rows = int(math.ceil(len(scenes) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 4.2 * rows), squeeze=False)
    markers = {"Tzeng11": "s", "Kniss3": "D", "CSC-single": "v", "CSC-multiscale": "^",
               "CSC-hierarchical": "o", "Auto": "*"}
    colors = {"Tzeng11": "tab:blue", "Kniss3": "tab:orange", "CSC-single": "tab:purple",
              "CSC-multiscale": "tab:green", "CSC-hierarchical": "tab:red", "Auto": "gold"}
    for ax, scene in zip(axes.flat, scenes):
        runs = [r for r in main if r["scene"] == scene]
        pts = [(r["total_s"], r["mean_dice"]) for r in runs]
        for r in runs:
            ax.scatter(r["total_s"], r["mean_dice"], marker=markers.get(r["method"], "o"),
                       color=colors.get(r["method"], "grey"), s=140 if r["method"] == "Auto" else 30,
                       alpha=0.8, label=r["method"], edgecolors="k", linewidths=0.4, zorder=3)
        front = pareto_front(pts)
        ax.plot([pts[i][0] for i in front], [pts[i][1] for i in front], "k--", lw=1, label="Pareto front")
        ax.set_xscale("log")
        ax.set_title(scene.replace("file:", ""))
        ax.set_xlabel("features + forest time (s, log)")
        ax.set_ylabel("mean Dice")
        ax.grid(True, which="both", alpha=0.3)
        handles, labels = ax.get_legend_handles_labels()
        unique = dict(zip(labels, handles))
        ax.legend(unique.values(), unique.keys(), fontsize=7, loc="lower right")
    for ax in list(axes.flat)[len(scenes):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def stability_groups(results):
    groups = {}
    for r in results:
        if r.get("group", "").startswith("stability-") and "error" not in r:
            key = (r["group"], r["method"], r["sweep_value"])
            groups.setdefault(key, []).append(r["mean_dice"])
    return groups


def chart_stability(results, output):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    groups = stability_groups(results)
    titles = {"stability-noise": "noise level", "stability-slices": "seeded slices",
              "stability-seeds_per_class": "max seeds per class and slice",
              "stability-imbalance": "background : foreground seed ratio"}
    for group, xlabel in titles.items():
        keys = [k for k in groups if k[0] == group]
        if not keys:
            continue
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for method in sorted(set(k[1] for k in keys)):
            xs = sorted(k[2] for k in keys if k[1] == method)
            means = [statistics.mean(groups[(group, method, x)]) for x in xs]
            spread = [statistics.pstdev(groups[(group, method, x)]) for x in xs]
            ax.errorbar(xs, means, yerr=spread, marker="o", capsize=3, label=method)
        ax.set_xlabel(xlabel)
        ax.set_ylabel("mean Dice (mean and std over seeds)")
        ax.set_title("BallsAndRods: " + xlabel)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(output, group + ".png"), dpi=110)
        plt.close(fig)


def summary(results, output, quick):
    ok = [r for r in results if "error" not in r]
    lines = ["# SparseVR evaluation%s" % (" (quick mode)" if quick else ""), ""]
    failed = [r for r in results if "error" in r]
    lines.append("%d runs, %d failed." % (len(results), len(failed)))
    for r in failed:
        lines.append("- failed: %s %s: %s" % (r.get("scene"), label_of(r), r["error"]))
    lines.append("")

    def mean_of(rows):
        return statistics.mean(r["mean_dice"] for r in rows) if rows else float("nan")

    alphabet = [r for r in ok if r.get("group") == "main" and r["scene"] == "Alphabet"]
    # the ablations compare the methods at their common atom count (methods()), not model sizes
    method_atoms = methods(quick)[2]["csc"]["atoms"]
    ablation = [r for r in alphabet if "csc" not in r or
                (r["method"] != "Auto" and r["csc"]["atoms"] == method_atoms and r["forest"]["trees"] > 0 and
                 r["csc"]["levels"] == (1 if r["method"] == "CSC-single" else 3))]
    lines += ["## Blackout (paper Table 1: Dice %.3f without, %.3f with)" %
              (PAPER_BLACKOUT["without"], PAPER_BLACKOUT["with"]), "",
              "| method | noise | without blackout | with blackout |", "|---|---|---|---|"]
    for method in ("CSC-single", "CSC-multiscale", "CSC-hierarchical"):
        for noise in sorted(set(r["noise"] for r in alphabet)):
            rows = [r for r in ablation if r["method"] == method and r["noise"] == noise]
            off = [r for r in rows if r["csc"]["blackout"] == 0]
            on = [r for r in rows if r["csc"]["blackout"] > 0]
            if off and on:
                lines.append("| %s | %s | %.3f | %.3f |" % (method, noise, mean_of(off), mean_of(on)))
    lines += ["", "## Dictionary types (paper Table 2: single %.3f, multi-scale %.3f, hierarchical %.3f)" %
              (PAPER_HIERARCHY["single-scale"], PAPER_HIERARCHY["multi-scale"],
               PAPER_HIERARCHY["hierarchical"]), "",
              "| noise | single-scale | multi-scale | hierarchical | Tzeng11 | Kniss3 |",
              "|---|---|---|---|---|---|"]
    for noise in sorted(set(r["noise"] for r in alphabet)):
        cells = []
        for method in ("CSC-single", "CSC-multiscale", "CSC-hierarchical", "Tzeng11", "Kniss3"):
            rows = [r for r in ablation if r["method"] == method and r["noise"] == noise and
                    r.get("csc", {}).get("blackout", 0.125) > 0]
            cells.append("%.3f" % mean_of(rows))
        lines.append("| %s | %s |" % (noise, " | ".join(cells)))

    synthetic = [r for r in ok if r.get("group") == "main" and not r["scene"].startswith("file:") and
                 ("csc" not in r or (r["method"] != "Auto" and r["csc"]["atoms"] == method_atoms and
                                     r["csc"]["levels"] == (1 if r["method"] == "CSC-single" else 3) and
                                     r["csc"].get("blackout", 0) > 0))]
    lines += ["", "Mean over every synthetic scene (%s):" % ", ".join(sorted(set(r["scene"] for r in synthetic))), "",
              "| noise | single-scale | multi-scale | hierarchical | Tzeng11 | Kniss3 |", "|---|---|---|---|---|---|"]
    for noise in sorted(set(r["noise"] for r in synthetic)):
        cells = ["%.3f" % mean_of([r for r in synthetic if r["method"] == method and r["noise"] == noise])
                 for method in ("CSC-single", "CSC-multiscale", "CSC-hierarchical", "Tzeng11", "Kniss3")]
        lines.append("| %s | %s |" % (noise, " | ".join(cells)))

    lines += ["", "## Stability (BallsAndRods, mean and std of mean Dice over seeds)", "",
              "| sweep | value | method | mean | std | runs |", "|---|---|---|---|---|---|"]
    for (group, method, value), dices in sorted(stability_groups(results).items(), key=str):
        lines.append("| %s | %s | %s | %.3f | %.3f | %d |" % (group.replace("stability-", ""), value, method,
                                                            statistics.mean(dices), statistics.pstdev(dices), len(dices)))
    lines += ["", "## Fastest run within 0.01 Dice of the best, per scene", "",
              "| scene | best Dice | fastest near-best | its Dice | its time (s) |", "|---|---|---|---|---|"]
    for scene in sorted(set(r["scene"] for r in ok if r.get("group") == "main")):
        rows = [r for r in ok if r.get("group") == "main" and r["scene"] == scene]
        best = max(r["mean_dice"] for r in rows)
        near = min((r for r in rows if r["mean_dice"] >= best - 0.01), key=lambda r: r["total_s"])
        lines.append("| %s | %.3f | %s (%s trees) | %.3f | %.1f |" % (scene, best, label_of(near),
                                                                    near["forest"]["trees"], near["mean_dice"], near["total_s"]))
    lines += ["", "## Auto against the default model and the knee of the front", "",
              "The knee: the fastest run within 0.02 Dice of the scene's best.", "",
              "| scene | noise | Auto's model | Auto Dice | Auto time (s) | default 3x24 Dice | default time (s) "
              "| knee | knee Dice | knee time (s) |", "|---|---|---|---|---|---|---|---|---|---|"]
    main_ok = [r for r in ok if r.get("group") == "main"]
    for scene in sorted(set(r["scene"] for r in main_ok)):
        for noise in sorted(set(r["noise"] for r in main_ok if r["scene"] == scene), key=str):
            rows = [r for r in main_ok if r["scene"] == scene and r["noise"] == noise]
            autos = [r for r in rows if r["method"] == "Auto"]
            defaults = [r for r in rows if r["method"] == "CSC-hierarchical" and r["csc"]["levels"] == 3 and
                        r["csc"]["atoms"] == 24 and r["csc"].get("blackout", 0) > 0 and r["forest"]["trees"] == 100]
            if not autos:
                continue
            a = autos[0]
            best = max(r["mean_dice"] for r in rows)
            knee = min((r for r in rows if r["mean_dice"] >= best - 0.02), key=lambda r: r["total_s"])
            d = defaults[0] if defaults else None
            lines.append("| %s | %s | %dx%d, sizes %s, %s trees | %.3f | %.1f | %s | %s | %s | %.3f | %.1f |" % (
                scene.replace("file:", ""), noise, a["csc"]["levels"], a["csc"]["atoms"],
                " ".join(str(x) for x in a["csc"]["filter_sizes"]), int(a.get("trees_used", 0)), a["mean_dice"],
                a["total_s"], "%.3f" % d["mean_dice"] if d else "-", "%.1f" % d["total_s"] if d else "-",
                label_of(knee) + " (%d trees)" % int(knee.get("trees_used", knee["forest"]["trees"])),
                knee["mean_dice"], knee["total_s"]))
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
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)
    data_dir = os.path.abspath(args.data_dir)
    grid = [s for s in build_grid(args.quick, data_dir) if s["group"].startswith(args.only)]
    print("evaluate: %d runs" % len(grid))
    results = []
    with open(os.path.join(args.output, "results.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=CSV_COLUMNS)
        writer.writeheader()
        for i, spec in enumerate(grid):
            r = run_one(spec, args.plugin, data_dir, args.timeout)
            results.append(r)
            writer.writerow(csv_row(r))
            f.flush()
            print("[%d/%d] %-16s %-26s noise %-5s trees %-4s -> %s" % (
                i + 1, len(grid), r.get("scene"), label_of(r), r.get("noise"), r.get("forest", {}).get("trees"),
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
