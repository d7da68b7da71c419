"""Abort stops Hierarchical CSC Features and the Forest Classifier early, with empty outputs and no
error, both when the filter itself is aborted (what the progress bar's abort button does in the
GUI: vtkAlgorithm::SetAbortExecuteAndUpdateTime on the running filter) and when the filter
upstream of the forest was. The flag stays set for the rest of the aborted update (so the
filter's other output ports do not compute again); once cleared, as the GUI does when the
update has ended, the next update runs in full."""

from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())


def update_quietly(proxy, port=None):
    with T.ErrorCatcher() as errors:
        proxy.UpdatePipeline()
        return errors.text()


scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[32, 32, 32], NoiseLevel=0.3)
voxels = 32 ** 3


def make_features():
    return HierarchicalCSCFeatures(Input=scene, Levels=2, AtomsPerLevel=8, FilterSizes=[5, 9],
                                   LearningIterations=6, CodingIterations=6)


# --- a complete run, for comparison --------------------------------------------------------
reference = make_features()
complete = T.AbortAt(reference, None)
T.check(update_quietly(reference) == "", "the reference run must not fail")
complete.remove()
T.check(reference.GetDataInformation().GetNumberOfPoints() == voxels, "the reference run produced features")

# --- abort Hierarchical CSC Features at 33% ------------------------------------------------
features = make_features()
watch = T.AbortAt(features, 0.33)
text = update_quietly(features)
T.check(text == "", "an abort must not report an error:\n" + text)
T.check(watch.aborted_after is not None, "the abort was never requested (progress %s)" % watch.values[-5:])
T.check(features.GetDataInformation().GetNumberOfPoints() == 0, "an aborted CSC must leave an empty output")
T.check(features.GetDataInformation(1).GetNumberOfPoints() == 0, "and an empty dictionary")
# stopped at the next checkpoint: the kernel reports at most once more, then the executive's 1.0
T.check(watch.events_after_abort() <= 1,
        "CSC went on after the abort: %d progress events after it, %s"
        % (watch.events_after_abort(), watch.values[watch.aborted_after:][:10]))
T.check(len(watch.values) < 0.6 * len(complete.values),
        "stopped early: %d progress events against %d for a full run" % (len(watch.values), len(complete.values)))
csc_stopped_after = watch.aborted_after
watch.remove()
algorithm = features.GetClientSideObject()
T.check(algorithm.GetAbortExecute(), "the abort flag stays set until the caller clears it")
# while it is set, a new update stops at once
watch = T.AbortAt(features, None)
features.AtomsPerLevel = 9
T.check(update_quietly(features) == "", "an update with the abort flag set must stay quiet")
T.check(features.GetDataInformation().GetNumberOfPoints() == 0 and len(watch.values) <= 4,
        "an update with the abort flag set must stop at once: %s" % watch.values)
watch.remove()
T.clear_abort(features)

# --- the forest downstream of an aborted CSC: empty, no error; then everything runs -------
seeds = SeedsFromLabels(Input=scene, NumberOfSlices=2, MaxSeedsPerClassAndSlice=100)
forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=20)
features.AtomsPerLevel = 7  # re-run the features, aborting them again
watch = T.AbortAt(features, 0.33)
text = update_quietly(forest)
T.check(text == "", "a forest whose features were aborted must stay quiet:\n" + text)
T.check(watch.aborted_after is not None, "the features' abort was never requested")
T.check(forest.GetDataInformation().GetNumberOfPoints() == 0, "the forest must be empty after an aborted input")
watch.remove()
T.clear_abort(features)
T.check(update_quietly(forest) == "", "the run after an abort must not fail")
features.UpdatePipeline()  # refreshes the proxy's data information (no execution: it is up to date)
T.check(features.GetDataInformation().GetNumberOfPoints() == voxels, "features computed after the abort")
T.check(forest.GetDataInformation().GetNumberOfPoints() == voxels, "forest ran after the abort")

# --- abort the Forest Classifier itself (in training or prediction) ------------------------
forest.NumberOfTrees = 60  # new parameters: re-train
watch = T.AbortAt(forest, 0.3)
text = update_quietly(forest)
T.check(text == "", "an aborted forest must not report an error:\n" + text)
T.check(watch.aborted_after is not None, "the forest's abort was never requested")
T.check(forest.GetDataInformation().GetNumberOfPoints() == 0, "an aborted forest must leave an empty output")
T.check(watch.events_after_abort() <= 1, "the forest went on after the abort: %s" % watch.values[watch.aborted_after:])
# (the aborted execution's progress, up to the executive's 1.0 at its end: the preview port is
# updated in the same request and starts, then stops at once)
aborted_run = watch.values[:watch.values.index(1.0, watch.aborted_after - 1)]
T.check(max(aborted_run) < 0.5, "the forest stopped early (progress reached %.2f)" % max(aborted_run))
watch.remove()
T.clear_abort(forest)
T.check(update_quietly(forest) == "", "the forest's run after an abort must not fail")
T.check(forest.GetDataInformation().GetNumberOfPoints() == voxels, "the forest ran in full after its abort")
print("abort OK: CSC stopped after %d of %d progress events" % (csc_stopped_after, len(complete.values)))
