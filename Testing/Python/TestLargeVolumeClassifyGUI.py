"""Harness of the GUI tests Testing/GUI/LargeVolumeClassify.xml and CSCFirstClassify.xml.

LargeVolumeClassify: Classify on a volume whose default features do not fit in the memory
SPARSEVR_MEMORY_LIMIT leaves (a 32^3 volume under 4 MiB stands
for 512^3 under this machine's 24 GiB: Hierarchical CSC Features needs about 83 MiB to code it
whole, the bank's 50 arrays of the whole volume about 7 MiB). Classify must build the filter bank
alone, compute nothing whole, say why; the strokes are classified with the bank streamed in
z-slabs, with the labels and probabilities of the whole-volume path on the same seeds.

CSCFirstClassify: under 88 MiB CSC's whole-volume coding fits but not the bank's arrays beside
it: Classify puts CSC first, computes it alone, and the strokes' classification equals that of
the usual order (bank, then CSC) on the same seeds."""

import os
import sys

from TestPaintingGUI import VOLUME_SIZE, _report

LIMIT = "4M"


@_report
def open_volume(limit=LIMIT):
    import TestPaintingGUI

    TestPaintingGUI.open_volume()
    # read at every memory check (common/Memory.h), so it applies from Classify on
    os.environ["SPARSEVR_MEMORY_LIMIT"] = limit


@_report
def check_pipeline():
    """Classify built the bank alone (no CSC), the forest reading it, and computed nothing."""
    from paraview import simple
    import sparsevr_testing as T

    names = sorted(n for n, _ in simple.GetSources().keys())
    T.check(not any(n.startswith("HierarchicalCSCFeatures") for n in names),
            "under %s Classify must leave CSC out: %s" % (LIMIT, names))
    bank = simple.FindSource("FilterBankFeatures1")
    forest = simple.FindSource("ForestClassifier1")
    T.check(bank is not None and forest is not None, "Classify made the bank and the forest: %s" % names)
    T.check(forest.Input.SMProxy == bank.SMProxy, "the forest reads the bank")
    T.check(bank.GetDataInformation().GetNumberOfPoints() == 0,
            "the bank's whole volume must not be computed at Classify (it does not fit): %d points"
            % bank.GetDataInformation().GetNumberOfPoints())
    sys.__stdout__.write("pipeline: %s\n" % names)
    sys.__stdout__.flush()


@_report
def check_classification():
    """The live update classified the volume streamed; a whole-volume forest on the same seeds,
    without the limit, gives the same labels and probabilities bit for bit."""
    import numpy as np
    from paraview import servermanager, simple
    import sparsevr_testing as T

    forest = simple.FindSource("ForestClassifier1")
    editor = simple.FindSource("SeedEditor1")
    scene = simple.FindSource("SyntheticScene1")
    data = servermanager.Fetch(forest)
    streamed = T.field_array(data, "StreamedSlabs")
    T.check(streamed[0] > 1, "the forest must stream the bank under %s: StreamedSlabs %s" % (LIMIT, streamed))
    labels = T.point_array(forest, "Label")
    size = [VOLUME_SIZE] * 3
    seeds = T.point_array(editor, "Seeds")
    T.check(len(set(seeds.tolist()) - {0}) == 2, "strokes of two classes: %s" % sorted(set(seeds.tolist())))

    del os.environ["SPARSEVR_MEMORY_LIMIT"]
    bank = simple.FilterBankFeatures(Input=scene)
    whole = simple.ForestClassifier(Input=bank, Seeds=editor)
    whole.NumberOfTrees = forest.NumberOfTrees
    whole.StreamVoxels = -1
    reference = T.point_array(whole, "Label")
    T.check(np.array_equal(labels, reference),
            "streamed labels differ from the whole-volume path's at %d of %d voxels"
            % (int((labels != reference).sum()), labels.size))
    for name in ("Probability_background", "Probability_foreground"):
        a, b = T.point_array(forest, name), T.point_array(whole, name)
        T.check(np.array_equal(a, b), "%s differs from the whole-volume path's" % name)
    T.check(len(set(labels.tolist())) == 2, "two classes predicted: %s" % sorted(set(labels.tolist())))
    sys.__stdout__.write("streamed in %d slabs; labels as the whole-volume path's over %s voxels\n"
                         % (int(streamed[0]), "x".join(map(str, size))))
    sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()


@_report
def check_csc_first_pipeline():
    """Classify built volume -> CSC -> bank -> forest and computed CSC alone."""
    from paraview import simple
    import sparsevr_testing as T

    csc = simple.FindSource("HierarchicalCSCFeatures1")
    bank = simple.FindSource("FilterBankFeatures1")
    forest = simple.FindSource("ForestClassifier1")
    T.check(csc is not None and bank is not None and forest is not None, "Classify made CSC, the bank and the forest")
    T.check(bank.Input.SMProxy == csc.SMProxy and forest.Input.SMProxy == bank.SMProxy,
            "the order must be CSC, then the bank, then the forest")
    T.check(csc.GetDataInformation().GetNumberOfPoints() == VOLUME_SIZE ** 3, "Classify computed CSC")
    T.check(bank.GetDataInformation().GetNumberOfPoints() == 0, "and not the bank")
    sys.__stdout__.write("pipeline: CSC, then the bank\n")
    sys.__stdout__.flush()


@_report
def check_csc_first_classification():
    """The classification equals the usual order's (bank, then CSC) on the same seeds."""
    import numpy as np
    from paraview import simple
    import sparsevr_testing as T

    forest = simple.FindSource("ForestClassifier1")
    editor = simple.FindSource("SeedEditor1")
    scene = simple.FindSource("SyntheticScene1")
    labels = T.point_array(forest, "Label")
    del os.environ["SPARSEVR_MEMORY_LIMIT"]
    usual = simple.ForestClassifier(Input=simple.HierarchicalCSCFeatures(Input=simple.FilterBankFeatures(Input=scene)),
                                    Seeds=editor)
    usual.NumberOfTrees = forest.NumberOfTrees
    reference = T.point_array(usual, "Label")
    T.check(np.array_equal(labels, reference), "CSC first gives other labels than the bank first at %d of %d voxels"
            % (int((labels != reference).sum()), labels.size))
    T.check(len(set(labels.tolist())) == 2, "two classes predicted: %s" % sorted(set(labels.tolist())))
    sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()
