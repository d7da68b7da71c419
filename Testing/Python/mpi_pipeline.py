"""The pipelines the MPI tests run on 1, 2 and 3 ranks (pvbatch, pvbatch --symmetric, a 2-rank
pvserver) and compare: README's pipeline at 32^3 with Tzeng11 features, filter-bank features and
small CSC features after the filter bank (the default chain), strokes drawn with Scribble and with the Seed Editor, a forest saved and applied with Apply Forest, and a volume
so thin that some ranks get an empty piece. results() gathers every rank's piece into whole
volumes (numpy arrays) plus the accuracy tables and forest summaries; compare() asserts what
must hold against one rank's results."""

import os

import numpy as np
from paraview import servermanager
from paraview.simple import PolyLineSource

import sparsevr_testing as T

N = 32
CSC = dict(Levels=2, AtomsPerLevel=8, FilterSizes=[5, 9], LearningIterations=10, CodingIterations=10)


def _table(proxy):
    """The accuracy table (rows on rank 0) as a dict of numpy columns, with MeanDice."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    table = servermanager.Fetch(proxy, 0)
    columns = {}
    if T.symmetric_rank() != 0:
        return columns  # (fetched data reaches rank 0 only)
    for c in range(table.GetNumberOfColumns()):
        column = table.GetColumn(c)
        if column.IsA("vtkDataArray"):
            columns[column.GetName()] = vtk_to_numpy(column).copy()
    columns["MeanDice"] = np.array([table.GetFieldData().GetArray("MeanDice").GetValue(0)])
    return columns


def results(ns, model_path):
    """Runs every pipeline (the plugin's proxies from `ns`, as LoadPlugin put them there) and
    returns {name: numpy array}."""
    SyntheticScene, SeedsFromLabels, IntensityFeatures = ns["SyntheticScene"], ns["SeedsFromLabels"], ns["IntensityFeatures"]
    ForestClassifier, ClassificationAccuracy, ApplyForest = ns["ForestClassifier"], ns["ClassificationAccuracy"], ns["ApplyForest"]
    HierarchicalCSCFeatures, Scribble = ns["HierarchicalCSCFeatures"], ns["Scribble"]
    FilterBankFeatures = ns["FilterBankFeatures"]
    out = {}
    scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[N, N, N], NoiseLevel=0.3)
    # erosion radius 1: fewer ghost levels than Intensity Features asks of the same scene, so the
    # scene delivers one request's ghosts and the other filter fills in from its neighbours
    seeds = SeedsFromLabels(Input=scene, NumberOfSlices=3, ErosionRadius=1, Fraction=0.5,
                            MaxSeedsPerClassAndSlice=60, RandomSeed=3)
    tzeng = IntensityFeatures(Input=scene, Method="Tzeng11")
    forest = ForestClassifier(Input=tzeng, Seeds=seeds, NumberOfTrees=20, ModelFileName=model_path)
    accuracy = ClassificationAccuracy(Input=forest)
    accuracy.UpdatePipeline()
    arrays, _ = T.gather_point_arrays(forest, ["Label", "Probability_rods", "Tzeng11_GradientMagnitude",
                                               "Tzeng11_NeighborZPlus"])
    out.update({"tzeng_" + k: v for k, v in arrays.items()})
    arrays, _ = T.gather_point_arrays(seeds, ["Seeds"])
    out["seeds"] = arrays.get("Seeds")
    out.update({"tzeng_table_" + k: v for k, v in _table(accuracy).items()})
    summary = servermanager.Fetch(forest, 0)
    if T.symmetric_rank() == 0:
        out["tzeng_oob"] = np.array([summary.GetFieldData().GetArray("OOBAccuracy").GetValue(0)])
        out["tzeng_importance"] = T.field_array(summary, "FeatureImportance").copy()

    applied = ApplyForest(Input=tzeng, ModelFileName=model_path)
    arrays, _ = T.gather_point_arrays(applied, ["Label"])
    out["applied_Label"] = arrays.get("Label")

    # the filter bank's kernels reach up to 3.5 sigma: more ghost layers than a thin piece has
    bank = FilterBankFeatures(Input=scene, Scales=[0.7, 1.6, 3.5])
    bank_forest = ForestClassifier(Input=bank, Seeds=seeds, NumberOfTrees=20)
    bank_accuracy = ClassificationAccuracy(Input=bank_forest)
    bank_accuracy.UpdatePipeline()
    arrays, _ = T.gather_point_arrays(bank_forest, ["Label", "FB_Gaussian_3.5", "FB_HessianEigenvalues_1.6_2"])
    out.update({"bank_" + k: v for k, v in arrays.items()})
    out.update({"bank_table_" + k: v for k, v in _table(bank_accuracy).items()})

    # the default pipeline: the filter bank's features, then CSC's (raw and pooled) passing them on
    csc = HierarchicalCSCFeatures(Input=bank, **CSC)
    csc_forest = ForestClassifier(Input=csc, Seeds=seeds, NumberOfTrees=20)
    csc_accuracy = ClassificationAccuracy(Input=csc_forest)
    csc_accuracy.UpdatePipeline()
    arrays, _ = T.gather_point_arrays(csc_forest, ["Label", "CSC_L1_00", "CSC_L2_05", "CSC_L2_05_Pooled", "FB_Gaussian_3.5"])
    out.update({"csc_" + k: v for k, v in arrays.items()})
    out.update({"csc_table_" + k: v for k, v in _table(csc_accuracy).items()})
    # the same coded in blocks with halos on N ranks (one rank codes the whole volume either way)
    blocks = HierarchicalCSCFeatures(Input=bank, DistributedCoding=1, **CSC)
    blocks_forest = ForestClassifier(Input=blocks, Seeds=seeds, NumberOfTrees=20)
    blocks_accuracy = ClassificationAccuracy(Input=blocks_forest)
    blocks_accuracy.UpdatePipeline()
    arrays, _ = T.gather_point_arrays(blocks_forest, ["Label", "CSC_L1_00", "CSC_L2_05", "CSC_L2_05_Pooled"])
    out.update({"csc_blocks_" + k: v for k, v in arrays.items()})
    out.update({"csc_blocks_table_" + k: v for k, v in _table(blocks_accuracy).items()})
    # LevelResolution Pyramid in slabs and in blocks (its coarse levels on their reduced grids)
    for prefix, coding in [("csc_pyramid_", 0), ("csc_pyramid_blocks_", 1)]:
        pyramid = HierarchicalCSCFeatures(Input=bank, LevelResolution="Pyramid", DistributedCoding=coding, **CSC)
        arrays, _ = T.gather_point_arrays(pyramid, ["CSC_L1_00", "CSC_L2_05", "CSC_L2_05_Pooled"])
        out.update({prefix + k: v for k, v in arrays.items()})

    # lengths that are not FFT-friendly (26 = 2 x 13, 19, 22 = 2 x 11): every rank codes the
    # volume extended to 28 x 20 x 24 as one rank does (csc/FriendlyGrid.h), in slabs and in blocks
    odd = SyntheticScene(Scene="BallsAndRods", Dimensions=[26, 19, 22], NoiseLevel=0.3)
    for prefix, coding in [("csc_odd_", 0), ("csc_odd_blocks_", 1)]:
        arrays, _ = T.gather_point_arrays(HierarchicalCSCFeatures(Input=odd, DistributedCoding=coding, **CSC),
                                          ["CSC_L1_00", "CSC_L2_05"])
        out.update({prefix + k: v for k, v in arrays.items()})

    strokes = [PolyLineSource(Points=[2.0, 5.0, 16.0, 29.0, 5.0, 16.0]),
               PolyLineSource(Points=[16.0, 2.0, 3.0, 16.0, 29.0, 28.0])]
    first = Scribble(Input=scene, Strokes=[strokes[0]], Label=1, BrushRadius=1.5)
    both = Scribble(Input=first, Strokes=[strokes[1]], Label=2, BrushRadius=1.0)
    arrays, _ = T.gather_point_arrays(both, ["Seeds"])
    out["scribble"] = arrays.get("Seeds")

    # the Seed Editor: a brush stroke across the pieces on a z slice, an erase, and a 3D region
    # grow (which reads the whole volume) from a voxel of one piece
    SeedEditor = ns["SeedEditor"]
    editor = SeedEditor(Input=scene, ClassNames=["background", "balls", "rods"])
    editor.Strokes = ([0, 1, 2.0, 2, 2, 3.0, 16.0, 15.0, 28.0, 16.0, 15.0] +
                      [1, 0, 1.5, 2, 1, 16.0, 16.0, 15.0] +
                      [2, 2, 0.0, -1, 1, 16.0, 16.0, 24.0, 1.0, 6.0])
    arrays, _ = T.gather_point_arrays(editor, ["Seeds"])
    out["editor"] = arrays.get("Seeds")

    thin = SyntheticScene(Scene="Alphabet", Dimensions=[2, 1, 1], NoiseLevel=0.1)
    arrays, extents = T.gather_point_arrays(IntensityFeatures(Input=thin), ["Tzeng11_GradientMagnitude"])
    out["thin_gradient"] = arrays.get("Tzeng11_GradientMagnitude")
    out["thin_empty_ranks"] = np.array([sum(1 for e in extents if e[1] < e[0] or e[3] < e[2] or e[5] < e[4])])
    return {k: v for k, v in out.items() if v is not None}


def compare(got, reference):
    """What N ranks must share with one rank: identical seeds, strokes, Tzeng11 and filter-bank
    features, labels, probabilities, accuracy tables and forest; CSC + forest close (below)."""
    exact = [k for k in reference if (not k.startswith("csc_") or k == "csc_FB_Gaussian_3.5") and k != "thin_empty_ranks"]
    for k in exact:
        T.check(k in got, "missing result %r" % k)
        T.check(got[k].shape == reference[k].shape and np.array_equal(got[k], reference[k]),
                "%s differs from one rank's (%d of %d values)" % (k, int(np.sum(got[k] != reference[k])), got[k].size))
    # CSC in slabs (the default) is whole-volume coding: the features differ from one rank's by
    # the transforms' float rounding only (measured: below 1e-4 of their spread), labels alike.
    # In blocks, pieces coded with halos differ from whole-volume coding near their faces; on a
    # 32^3 volume with 20 trees a few hundred voxels changing class move the Dice by up to ~0.01
    # (the 0.005 target is measured at 128^3, README); the features stay within 2% of their spread
    for prefix, dice_tolerance, feature_tolerance, label_agreement in [("csc_", 0.002, 1e-3, 0.998),
                                                                         ("csc_blocks_", 0.02, 0.02, 0.95)]:
        reference_prefix = "csc_"  # one rank codes the whole volume in both cases
        dice, one = got[prefix + "table_MeanDice"][0], reference[reference_prefix + "table_MeanDice"][0]
        agree = np.mean(got[prefix + "Label"] == reference[reference_prefix + "Label"])
        differences = {k: np.abs(got[prefix + k] - reference[reference_prefix + k]).mean() / reference[reference_prefix + k].std()
                       for k in ["CSC_L1_00", "CSC_L2_05", "CSC_L2_05_Pooled"]}
        print("CSC (%s) + forest: mean Dice %.4f (one rank %.4f), labels agree on %.4f of the voxels, feature differences %s"
              % ("blocks" if "blocks" in prefix else "slabs", dice, one, agree,
                 ", ".join("%s %.5f" % kv for kv in differences.items())))
        T.check(abs(dice - one) <= dice_tolerance, "%s + forest mean Dice %.4f against one rank's %.4f" % (prefix, dice, one))
        for k, difference in differences.items():
            T.check(difference < feature_tolerance, "%s%s: mean difference %.5f of its spread from one rank's" % (prefix, k, difference))
        T.check(agree > label_agreement, "%s labels agree with one rank's on %.4f of the voxels" % (prefix, agree))
    # Pyramid likewise, against one rank's whole-volume Pyramid coding
    for prefix, feature_tolerance in [("csc_pyramid_", 1e-3), ("csc_pyramid_blocks_", 0.02)]:
        for k in ["CSC_L1_00", "CSC_L2_05", "CSC_L2_05_Pooled"]:
            difference = np.abs(got[prefix + k] - reference["csc_pyramid_" + k]).mean() / reference["csc_pyramid_" + k].std()
            print("CSC Pyramid (%s) %s: mean difference %.5f of its spread from one rank's"
                  % ("blocks" if "blocks" in prefix else "slabs", k, difference))
            T.check(difference < feature_tolerance, "%s%s: mean difference %.5f of its spread from one rank's" % (prefix, k, difference))
    # lengths that are not FFT-friendly: N ranks code the same extended volume as one rank
    for prefix, feature_tolerance in [("csc_odd_", 1e-3), ("csc_odd_blocks_", 0.02)]:
        for k in ["CSC_L1_00", "CSC_L2_05"]:
            difference = np.abs(got[prefix + k] - reference["csc_odd_" + k]).mean() / reference["csc_odd_" + k].std()
            print("CSC on 26x19x22 (%s) %s: mean difference %.5f of its spread from one rank's"
                  % ("blocks" if "blocks" in prefix else "slabs", k, difference))
            T.check(difference < feature_tolerance, "%s%s: mean difference %.5f of its spread from one rank's" % (prefix, k, difference))


def reference_path():
    path = os.environ.get("SPARSEVR_MPI_REFERENCE")
    T.check(path, "SPARSEVR_MPI_REFERENCE must name the one-rank results")
    return path
