"""Steps of the GUI test Testing/GUI/EditClass.xml: in the Probabilistic Volume's panel, Edit Class
lists the classes by name and a choice colours the display by that class's probability array,
whose lookup table the Color Map Editor then edits."""

import sys

from TestPaintingGUI import _report


@_report
def setup():
    from paraview import simple
    import probabilistic_volume_testing as P
    import sparsevr_testing as T

    T.load_plugin(simple.__dict__)
    scene = simple.SyntheticScene(Scene="Alphabet", Dimensions=[24, 24, 24], NoiseLevel=0.1)
    classified = P.blurred_probabilities(scene)
    display = simple.Show(classified)
    display.SetRepresentationType("Probabilistic Volume")
    simple.Render()
    simple.SetActiveSource(classified)
    T.check(display.ColorArrayName[1] == "Probability_a", "coloured by %s first" % list(display.ColorArrayName))
    sys.__stdout__.write("classified volume shown\n")
    sys.__stdout__.flush()


@_report
def check(array):
    from paraview import simple
    import sparsevr_testing as T

    display = simple.GetDisplayProperties(simple.FindSource("ProgrammableFilter1"))
    T.check(display.ColorArrayName[1] == array, "Edit Class must colour by %s: %s" % (array, list(display.ColorArrayName)))
    T.check(display.Representation == "Probabilistic Volume", "the representation stays")
    sys.__stdout__.write("Edit Class chose %s\nSPARSEVR-GUI-CHECKS-PASSED\n" % array)
    sys.__stdout__.flush()
