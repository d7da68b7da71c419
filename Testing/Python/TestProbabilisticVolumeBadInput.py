"""Probabilistic Volume on data it cannot render faithfully says what is wrong and what to do:
no probability arrays, values outside [0, 1], probabilities that do not sum to 1, a
multi-component 'probability', no class chosen. Data it cannot render at all draws nothing."""

import numpy as np

from paraview.simple import *

import sparsevr_testing as T
import probabilistic_volume_testing as P

T.load_plugin(globals())

N = 24
scene = SyntheticScene(Scene="Alphabet", Dimensions=[N, N, N], NoiseLevel=0.1)
classified = P.blurred_probabilities(scene)
view = P.standard_view((120, 120))
P.look_at_scene(view, N)
blank_image = P.grab(view, P.temp_path("TestProbabilisticVolumeBadInput-blank_image.png"))


def show_and_render(source, *fragments, **properties):
    """Shows `source` alone as Probabilistic Volume and renders; the messages must contain every
    fragment. Returns the image."""
    for s in GetSources().values():
        Hide(s, view)
    display = Show(source, view)
    display.SetRepresentationType("Probabilistic Volume")
    with T.ErrorCatcher() as errors:
        for name, value in properties.items():
            setattr(display, name, value)
        image = P.grab(view, P.temp_path("TestProbabilisticVolumeBadInput.png"))
        text = errors.text()
    for fragment in fragments:
        T.check(fragment in text, "expected %r in the messages, got:\n%s" % (fragment, text))
    return image


# no probability arrays at all: an error naming what is there, and nothing drawn
image = show_and_render(scene, "no class probabilities", "Probability_<class>",
                        "it has: Intensity, TrueLabel", "Forest Classifier", "Volume representation")
T.check(P.difference(image, blank_image) == 0.0, "a volume without probabilities drew something")

# values outside [0, 1]: an error naming an offending value and voxel, nothing drawn
tripled = Calculator(Input=classified, ResultArrayName="Probability_a", Function="Probability_a*3")
image = show_and_render(tripled, "must lie in [0, 1]", "Probability_a = ", "at voxel (")
T.check(P.difference(image, blank_image) == 0.0, "out-of-range probabilities drew something")

# probabilities that do not sum to 1: a warning with how many voxels and the worst one; rendered
halved = Calculator(Input=classified, ResultArrayName="Probability_a", Function="Probability_a*0.5")
image = show_and_render(halved, "do not sum to 1 in ", " voxels (e.g. ", "not those of Eq. 8-9",
                        "one Probability_<class> array for every class")
T.check(P.difference(image, blank_image) > 0.2, "probabilities that do not sum to 1 were not rendered")

# a 'probability' with three components
vector = Calculator(Input=classified, ResultArrayName="Probability_vector",
                    Function="Probability_a*iHat")
show_and_render(vector, "Probability_vector must be a numeric point array with one component")

# no class chosen (after the first render, which adds every class): a warning, nothing drawn
image = show_and_render(classified)
T.check(P.difference(image, blank_image) > 0.2, "the classes were not drawn")
with T.ErrorCatcher() as errors:
    GetDisplayProperties(classified, view).ProbabilityArrays = []
    image = P.grab(view, P.temp_path("TestProbabilisticVolumeBadInput.png"))
    T.check("No class is chosen" in errors.text(), "no warning without classes: %s" % errors.text())
T.check(P.difference(image, blank_image) == 0.0, "with no class chosen something was drawn")
print("bad input to Probabilistic Volume is reported")
