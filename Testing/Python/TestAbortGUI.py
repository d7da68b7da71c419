"""Steps of the GUI test Testing/GUI/AbortInGUI.xml (run in the GUI's Python shell by the event
playback): the progress bar's abort button, clicked through the X server at 33% of Hierarchical
CSC Features (the test helper plugin SparseVRTestAbortClicker does the click with xdotool),
stops the filter with an empty output and no error; Apply runs it again in full."""

import os
import sys

from TestPaintingGUI import _report

SIZE = 40


def _features():
    from paraview import simple
    return simple.FindSource("HierarchicalCSCFeatures1")


@_report
def setup():
    from paraview import simple
    import sparsevr_testing as T

    T.load_plugin(simple.__dict__)
    os.environ["SPARSEVR_TEST_CLICK_ABORT"] = "HierarchicalCSCFeatures:33"
    simple.LoadPlugin(os.environ["SPARSEVR_TEST_ABORT_CLICKER"], remote=False, ns=simple.__dict__)
    scene = simple.SyntheticScene(Scene="BallsAndRods", Dimensions=[SIZE] * 3, NoiseLevel=0.3)
    simple.Show(scene)
    simple.Render()
    sys.__stdout__.write("volume opened\n")
    sys.__stdout__.flush()


@_report
def check_aborted():
    import sparsevr_testing as T

    features = _features()
    T.check(features is not None, "Classify made no features")
    algorithm = features.GetClientSideObject()
    T.check(algorithm.GetAbortExecute() == 1, "the abort button did not abort the features")
    T.check(features.GetDataInformation().GetNumberOfPoints() == 0, "aborted features must be empty")
    sys.__stdout__.write("features aborted: empty output\n")
    sys.__stdout__.flush()


@_report
def check_rerun():
    import sparsevr_testing as T

    features = _features()
    algorithm = features.GetClientSideObject()
    T.check(algorithm.GetAbortExecute() == 0, "Apply must clear the abort")
    data = algorithm.GetOutputDataObject(0)
    T.check(data.GetNumberOfPoints() == SIZE ** 3 and data.GetPointData().GetArray("CSC_L1_00") is not None,
            "Apply must run the aborted features again in full")
    # Apply re-ran the features only: it showed the filter bank (left "not applied" by Classify)
    # as a new filter in place of its input, which hid the grey slice painted on
    from paraview import simple
    shown = lambda name: [r for v in simple.GetViews() for r in v.Representations
                          if hasattr(r, "Input") and r.Input.SMProxy == simple.FindSource(name).SMProxy and r.Visibility]
    T.check(not shown("FilterBankFeatures1"), "Apply must not show Filter Bank Features")
    T.check([r.Representation for r in shown("SyntheticScene1")] == ["Slice"], "the painted slice must stay shown")
    sys.__stdout__.write("features computed after Apply\nSPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()
