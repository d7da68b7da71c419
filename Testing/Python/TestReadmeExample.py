"""The README's pvpython example ("From strokes to a classified volume") runs as printed, with
the built plugin's path put in: the default pipeline (Filter Bank Features, then Hierarchical CSC
Features) feeds the forest every feature, the forest labels the scene, and the Auto variant of
its comment line runs too and records its choice."""

import os
import re

import sparsevr_testing
from paraview import servermanager

readme = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "README.md")
with open(readme) as f:
    text = f.read()
section = text[text.index("## From strokes to a classified volume (pvpython)"):]
code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
plugin = os.environ["SPARSEVR_PLUGIN"]
line = 'LoadPlugin("build/lib/paraview-5.11/plugins/SparseVR/SparseVR.so", remote=False, ns=globals())'
assert line in code, "the example no longer loads the plugin as the test expects:\n" + code
code = code.replace(line, "LoadPlugin(%r, remote=False, ns=globals())" % plugin)
namespace = {}
exec(compile(code, "README.md example", "exec"), namespace)

# the default pipeline: the bank's and CSC's features both reach the forest
forest_data = servermanager.Fetch(namespace["forest"])
names = forest_data.GetFieldData().GetAbstractArray("FeatureNames")
names = [names.GetValue(i) for i in range(names.GetNumberOfValues())]
bank_features = [n for n in names if n.startswith("FB_")]
csc_features = [n for n in names if n.startswith("CSC_")]
assert len(bank_features) == 50, bank_features
assert len(csc_features) == 72, csc_features
assert "FB_Gaussian_0.7" in names and "CSC_L3_11_Pooled" in names, names
table = servermanager.Fetch(namespace["accuracy"])
mean_dice = table.GetFieldData().GetArray("MeanDice").GetValue(0)
print("README example: %d features, mean Dice %.3f" % (len(names), mean_dice))
# balls and rods share an intensity: Tzeng11's features reach about 0.5 here
assert mean_dice > 0.7, mean_dice
namespace["view"].ViewSize = [200, 200]
namespace["view"].StillRender()

# the comment line's Auto variant
auto_line = [l for l in code.splitlines() if "features.Auto = 1" in l]
assert len(auto_line) == 1, code
exec(auto_line[0].lstrip("# "), namespace)
auto_data = servermanager.Fetch(namespace["forest"])
chosen = auto_data.GetFieldData().GetAbstractArray("AutoFeatures")
assert chosen is not None and chosen.GetNumberOfValues() >= 1, "Auto recorded no AutoFeatures"
chosen = [chosen.GetValue(i) for i in range(chosen.GetNumberOfValues())]
assert chosen[0] == "FB", chosen
auto_table = servermanager.Fetch(namespace["accuracy"])
auto_dice = auto_table.GetFieldData().GetArray("MeanDice").GetValue(0)
trees = auto_data.GetFieldData().GetArray("NumberOfTrees").GetValue(0)
print("README example, Auto: %s, %d trees, mean Dice %.3f" % (" + ".join(chosen), trees, auto_dice))
assert auto_dice > 0.6, auto_dice
