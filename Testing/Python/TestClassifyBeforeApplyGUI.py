"""Harness of the GUI test Testing/GUI/ClassifyBeforeApply.xml: Classify on a source not applied
yet builds nothing (the status line, checked by the events, says to press Apply first)."""

import sys

from TestPaintingGUI import _report


@_report
def setup():
    """The plugin loaded (its painting panel docks in the window)."""
    from paraview import simple
    import sparsevr_testing as T

    T.load_plugin(simple.__dict__)


@_report
def check_nothing_built():
    from paraview import simple
    import sparsevr_testing as T

    names = sorted(simple.GetSources().keys())
    T.check(all(n[0] == "Wavelet1" for n in names), "Classify must build nothing before Apply: %s" % names)
    sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()
