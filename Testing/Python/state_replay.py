"""Replays a saved painting session in a fresh pvbatch and returns what it computed: the Seed
Editor's Seeds and ClassColors and the Forest Classifier's Label and NumberOfTrees. Shared by
the pvbatch and GUI tests of saving a session as a .pvsm, a Python state and a Python trace."""

import os
import subprocess

import numpy as np

REPLAY = """
import numpy as np
from paraview import servermanager
from paraview.simple import *
from vtkmodules.util.numpy_support import vtk_to_numpy
LoadPlugin(%(plugin)r, remote=False, ns=globals())
if %(kind)r == "pvsm":
    LoadState(%(path)r)
else:
    exec(open(%(path)r).read())
editor = FindSource(%(editor)r)
forest = FindSource(%(forest)r)
np.savez(%(out)r, seeds=vtk_to_numpy(servermanager.Fetch(editor).GetPointData().GetArray("Seeds")),
         label=vtk_to_numpy(servermanager.Fetch(forest).GetPointData().GetArray("Label")),
         colours=np.array(editor.ClassColors), trees=forest.NumberOfTrees)
"""


def replay(plugin, kind, path, editor, forest, temp):
    """kind: "pvsm" (LoadState), or "python" / "trace" (the script run as File > Load State
    and Tools > Python Script run it). editor, forest: their registration names."""
    stem = os.path.join(temp, os.path.splitext(os.path.basename(path))[0] + "-replay")
    out = stem + ".npz"
    if os.path.exists(out):
        os.remove(out)
    open(stem + ".py", "w").write(REPLAY % dict(plugin=plugin, kind=kind, path=path, editor=editor,
                                                forest=forest, out=out))
    run = subprocess.run([os.environ["SPARSEVR_PVBATCH"], "--dr", stem + ".py"], timeout=300,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    if run.returncode != 0 or not os.path.exists(out):
        raise AssertionError("the %s replay of %s failed:\n%s" % (kind, path, run.stdout[-3000:]))
    with np.load(out) as data:
        return {k: data[k] for k in data.files}


def check_identical(kind, replayed, seeds, label, colours, trees):
    """Raises AssertionError naming what the replay of `kind` changed."""
    problems = []
    if not np.array_equal(replayed["seeds"], seeds):
        problems.append("%d seeds differ" % int(np.count_nonzero(replayed["seeds"] != seeds)))
    if not np.array_equal(replayed["label"], label):
        problems.append("%d labels differ" % int(np.count_nonzero(replayed["label"] != label)))
    if not np.allclose(replayed["colours"], colours):
        problems.append("ClassColors %s, not %s" % (list(replayed["colours"]), list(colours)))
    if int(replayed["trees"]) != trees:
        problems.append("NumberOfTrees %d, not %d" % (int(replayed["trees"]), trees))
    if problems:
        raise AssertionError("the %s replay: %s" % (kind, "; ".join(problems)))
