"""Scripts/demo.py runs end to end on a small scene, with and without --auto: it renders, draws
the atoms, and its metrics.json holds the default pipeline (Filter Bank Features, then CSC) and
the alternatives run with the same seeds and forest (bank only, CSC alone, Tzeng11)."""

import json
import math
import os
import subprocess
import sys

import sparsevr_testing

demo = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Scripts", "demo.py")
pvbatch = os.environ["SPARSEVR_PVBATCH"]
for auto in (False, True):
    output = os.path.join(sparsevr_testing.temp_dir(), "demo-auto" if auto else "demo")
    for name in ("metrics.json", "sparsevr-demo.png", "sparsevr-atoms.png"):
        if os.path.exists(os.path.join(output, name)):
            os.remove(os.path.join(output, name))
    command = [pvbatch, "--dr", demo, "--plugin", os.environ["SPARSEVR_PLUGIN"], "--output", output,
               "--size", "32", "--trees", "20"] + (["--auto"] if auto else [])
    done = subprocess.run(command, capture_output=True, text=True, timeout=600)
    if done.returncode != 0 or "Traceback" in done.stdout + done.stderr:
        sys.stdout.write(done.stdout[-3000:] + done.stderr[-3000:])
        raise AssertionError("demo.py failed (exit %d)" % done.returncode)
    with open(os.path.join(output, "metrics.json")) as f:
        metrics = json.load(f)
    for name in ("sparsevr-demo.png", "sparsevr-atoms.png"):
        assert os.path.getsize(os.path.join(output, name)) > 5000, name
    main = "Auto" if auto else "Bank+CSC"
    assert set(metrics["comparison"]) == {main, "FilterBank", "CSC", "Tzeng11"}, metrics["comparison"]
    for name, entry in metrics["comparison"].items():
        assert 0.0 < entry["mean_dice"] <= 1.0 and entry["features_s"] >= 0 and entry["forest_s"] > 0, (name, entry)
    assert metrics["comparison"][main]["mean_dice"] == metrics["mean_dice"]
    assert all(not math.isnan(d) for d in metrics["dice"].values()), metrics["dice"]
    # the forest trained on every feature of the chain: the bank's 50, CSC's unless Auto dropped it
    assert "FilterBankFeatures -> HierarchicalCSCFeatures" in metrics["pipeline"]
    if auto:
        assert metrics["csc"]["AutoFeatures"][0] == "FB", metrics["csc"]
        with_csc = "CSC" in metrics["csc"]["AutoFeatures"]
        assert metrics["features"] == 50 + (3 + 2 * metrics["csc"]["Levels"] * metrics["csc"]["AtomsPerLevel"]
                                            if with_csc else 0), metrics
    else:
        assert metrics["features"] == 50 + 72 + 3, metrics["features"]
        assert metrics["forest"]["trees"] == 20
    print("demo%s: mean Dice %s" % (" --auto" if auto else "",
                                    {k: v["mean_dice"] for k, v in metrics["comparison"].items()}))
