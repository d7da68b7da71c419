"""Steps of the GUI test Testing/GUI/EditClasses.xml: the painting panel renames a class and
recolours another (its colour dialog), and both reach the seeds overlay's lookup table and the
Probabilistic Volume's class (its lookup table and name) through the Seed Editor's properties."""

import sys

import numpy as np

from TestPaintingGUI import _report

N = 24


@_report
def setup():
    """A Seed Editor with two painted classes, a forest on intensity features, shown as
    Probabilistic Volume; the Seed Editor active (the painting panel edits it)."""
    from paraview import simple
    import sparsevr_testing as T

    T.load_plugin(simple.__dict__)
    import sparsevr_volume  # ships in the plugin
    scene = simple.SyntheticScene(Scene="Alphabet", Dimensions=[N] * 3, NoiseLevel=0.1)
    editor = simple.SeedEditor(Input=scene)
    z = N // 2
    editor.Strokes = [0, 1, 1.0, 2, 2, 1, 1, z, N - 2, 1, z,   0, 2, 1.0, 2, 2, 8, 12, z, 8, 18, z]
    forest = simple.ForestClassifier(Input=simple.IntensityFeatures(Input=scene), Seeds=editor, NumberOfTrees=10)
    view = simple.GetActiveViewOrCreate("RenderView")
    sparsevr_volume.show(forest, view)
    overlay = simple.Show(editor, view)
    overlay.SetRepresentationType("Slice")
    simple.ColorBy(overlay, ("POINTS", "Seeds"))
    simple.SetActiveSource(editor)
    simple.Render(view)
    sys.__stdout__.write("classes set up\n")
    sys.__stdout__.flush()


@_report
def check(name, rgb):
    from paraview import simple
    import sparsevr_testing as T

    editor = simple.FindSource("SeedEditor1")
    T.check(list(editor.ClassNames) == ["background", name], "renamed: %s" % list(editor.ClassNames))
    colors = np.array(editor.ClassColors).reshape(-1, 3)
    T.check(np.allclose(colors[1], rgb, atol=1e-3), "class 2's colour %s, chosen %s" % (colors[1], rgb))
    lut = simple.GetColorTransferFunction("Seeds")
    T.check(lut.InterpretValuesAsCategories == 1 and list(lut.Annotations)[2:4] == ["2", name],
            "the seeds overlay names the class: %s" % list(lut.Annotations))
    T.check(np.allclose(np.array(lut.IndexedColors).reshape(-1, 3)[1], rgb, atol=1e-3), "the overlay's colour")
    forest = simple.FindSource("ForestClassifier1")
    forest.UpdatePipeline()
    array = "Probability_" + name.replace(" ", "_")  # the forest keeps [A-Za-z0-9_]
    T.check(forest.PointData.GetArray(array) is not None, "the forest's class is renamed: %s" % array)
    display = simple.GetDisplayProperties(forest)
    T.check(array in list(display.ClassLookupTableArrays), "the Probabilistic Volume shows %s" % array)
    # the display's own choices follow the rename (they named Probability_foreground, which the
    # forest no longer makes: "... is not in the input; it is left out", a picker showing "(?)")
    T.check(array in list(display.ProbabilityArrays) and "Probability_foreground" not in list(display.ProbabilityArrays),
            "the Probabilistic Volume's Probability Arrays follow the rename: %s" % list(display.ProbabilityArrays))
    T.check(display.ColorArrayName[1] != "Probability_foreground",
            "the display no longer colours by the old name: %s" % display.ColorArrayName[1])
    points = list(simple.GetColorTransferFunction(array).RGBPoints)
    T.check(np.allclose(points[1:4], rgb, atol=1e-3), "%s's colour in the Probabilistic Volume: %s" % (name, points[1:4]))
    sys.__stdout__.write("class renamed to %s and recoloured\nSPARSEVR-GUI-CHECKS-PASSED\n" % name)
    sys.__stdout__.flush()
