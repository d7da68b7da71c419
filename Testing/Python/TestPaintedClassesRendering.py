"""Painted classes reach the Probabilistic Volume: the Seed Editor's class names (spaces
included) and colours become the classes and default colours of the forest's Probabilistic
Volume, and the display's Styling > Opacity scales the composed opacity."""

import numpy as np
from paraview import servermanager
from paraview.simple import *

import probabilistic_volume_testing as P
import sparsevr_testing as T

T.load_plugin(globals())
import sparsevr_volume

n = 32
scene = SyntheticScene(Scene="Alphabet", Dimensions=[n, n, n], NoiseLevel=0.1)
features = IntensityFeatures(Input=scene)
editor = SeedEditor(Input=scene)
editor.ClassNames = ["background", "letter a", "letter c"]
colors = [[0.5, 0.5, 0.5], [0.1, 0.8, 0.2], [0.9, 0.6, 0.0]]
editor.ClassColors = sum(colors, [])
z = n // 2
editor.Strokes = ([0, 1, 1.0, 2, 2, 1, 1, z, 30, 1, z] +        # background along the bottom row
                  [0, 2, 0.5, 2, 2, 11.5, 16, z, 11.5, 25, z] +   # the a's bar
                  [0, 3, 0.5, 2, 2, 19.5, 18, z, 19.5, 23, z])    # the c's bar
forest = ForestClassifier(Input=features, Seeds=editor, NumberOfTrees=20)
out = servermanager.Fetch(forest)
T.check(np.allclose(T.field_array(out, "ClassColors").reshape(-1, 3), colors),
        "the forest passes the painted colours on: %s" % T.field_array(out, "ClassColors"))

view = P.standard_view()
display = sparsevr_volume.show(forest, view)
P.look_at_scene(view, n)
values = list(display.GetProperty("ClassDefaults"))
classes = [(values[i], values[i + 1], [float(v) for v in values[i + 2:i + 5]]) for i in range(0, len(values), 6)]
T.check([c[:2] for c in classes] == [("Probability_background", "background"), ("Probability_letter_a", "letter a"),
                                     ("Probability_letter_c", "letter c")],
        "classes in label order with their painted names: %s" % [c[:2] for c in classes])
for (array, name, rgb), expected in zip(classes, colors):
    T.check(np.allclose(rgb, expected, atol=1e-3), "class %s defaults to its painted colour %s, not %s" % (name, expected, rgb))
    points = list(GetColorTransferFunction(array).RGBPoints)
    T.check(np.allclose(points[1:4], expected, atol=1e-3), "%s's lookup table colour %s" % (name, points[1:4]))
T.check(sparsevr_volume.class_array_name(display, "letter c") == "Probability_letter_c", "classes found by their names")

# Styling > Opacity (the display's Opacity) scales the composed opacity
opaque = P.grab(view, P.temp_path("TestPaintedClassesRendering-opaque.png"))
display.Opacity = 0.25
faint = P.grab(view, P.temp_path("TestPaintedClassesRendering-faint.png"))
display.Opacity = 1.0
again = P.grab(view, P.temp_path("TestPaintedClassesRendering-again.png"))
background = np.array(view.Background) * 255.0
def coverage(image):
    """How far the image is from the bare background, summed over pixels."""
    return float(np.abs(image[..., :3].astype(float) - background).sum())
T.check(coverage(faint) < 0.8 * coverage(opaque),
        "Opacity 0.25 must make the volume fainter: %.0f against %.0f" % (coverage(faint), coverage(opaque)))
T.check(P.difference(opaque, again) < 0.5, "Opacity back to 1 restores the image")
print("painted classes rendering OK: coverage %.0f at opacity 1, %.0f at 0.25" % (coverage(opaque), coverage(faint)))
