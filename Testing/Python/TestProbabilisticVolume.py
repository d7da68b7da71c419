"""Probabilistic Volume: offered for image data next to Volume, documented, connects one
ParaView lookup table per class with the paper's defaults, and renders a synthetic scene's
class probabilities like its baseline image."""

from paraview.simple import *
from paraview import servermanager

import sparsevr_testing as T
import probabilistic_volume_testing as P

T.load_plugin(globals())
import sparsevr_volume

# every property of the representation is documented
proxy = servermanager.ProxyManager().NewProxy("representations", "ProbabilisticVolumeRepresentation")
T.check(proxy is not None, "no ProbabilisticVolumeRepresentation proxy")
T.check(len(proxy.GetDocumentation().GetDescription() or "") > 40, "representation lacks documentation")
own = ["ProbabilityArrays", "ClassLookupTables", "ClassLookupTableArrays", "ClassDefaults",
       "UncertaintyDisplay", "UncertaintyStrength", "UncertaintyArray", "OpacityWeightedColor",
       "Shading", "OpacityUnitDistance"]
for name in own:
    prop = proxy.GetProperty(name)
    T.check(prop is not None, "property %s missing" % name)
    doc = prop.GetDocumentation()
    T.check(doc is not None and len(doc.GetDescription().strip()) > 20, "property %s undocumented" % name)

scene = SyntheticScene(Scene="Alphabet", Dimensions=[40, 40, 40], NoiseLevel=0.1)
classified = P.blurred_probabilities(scene)
view = P.standard_view()
display = Show(classified, view)
available = display.GetProperty("Representation").Available
T.check("Probabilistic Volume" in available and "Volume" in available,
        "image representations offered: %s" % available)
display = sparsevr_volume.show(classified, view)
T.check(display.Representation == "Probabilistic Volume", "representation is %s" % display.Representation)

# one lookup table per class, in label order (LabelNames: background, a, c, g, h)
expected = ["Probability_" + n for n in ["background", "a", "c", "g", "h"]]
T.check(sparsevr_volume.class_arrays(display) == expected,
        "class arrays %s" % sparsevr_volume.class_arrays(display))
T.check(sorted(display.ClassLookupTableArrays) == sorted(expected),
        "connected lookup tables %s" % list(display.ClassLookupTableArrays))
T.check(sorted(display.ProbabilityArrays) == sorted(expected), "shown classes %s" % list(display.ProbabilityArrays))
for array, lut in zip(display.ClassLookupTableArrays, display.ClassLookupTables):
    T.check(lut.SMProxy is GetColorTransferFunction(array).SMProxy,
            "%s is not ParaView's lookup table of that array" % array)

# the paper's defaults: constant colour, linear ramp; background transparent; range [0, 1] kept
background = GetOpacityTransferFunction("Probability_background").Points
T.check(list(background) == [0.0, 0.0, 0.5, 0.0, 1.0, 0.0, 0.5, 0.0], "background opacity %s" % list(background))
colours = set()
for array in expected[1:]:
    rgb = list(GetColorTransferFunction(array).RGBPoints)
    T.check(len(rgb) == 8 and rgb[0] == 0.0 and rgb[4] == 1.0 and rgb[1:4] == rgb[5:8],
            "%s colour is not constant over [0, 1]: %s" % (array, rgb))
    colours.add(tuple(rgb[1:4]))
    T.check(list(GetOpacityTransferFunction(array).Points) == [0.0, 0.0, 0.5, 0.0, 1.0, 1.0, 0.5, 0.0],
            "%s opacity is not the linear ramp" % array)
    T.check(GetColorTransferFunction(array).AutomaticRescaleRangeMode == "Never", "%s rescales" % array)
T.check(len(colours) == 4, "class colours are not distinct: %s" % colours)
# the Color Map Editor opens on the first visible class
T.check(display.ColorArrayName[1] == "Probability_a", "coloured by %s" % list(display.ColorArrayName))

# the helper names classes by class name, array name or label, and says which classes exist
T.check(sparsevr_volume.class_array_name(display, "g") == "Probability_g", "class g")
T.check(sparsevr_volume.class_array_name(display, 4) == "Probability_g", "label 4")
T.check(sparsevr_volume.class_array_name(display, "Probability_g") == "Probability_g", "array name")
try:
    sparsevr_volume.set_class_transfer_function(display, "spiral", color=(1, 0, 0))
    T.check(False, "an unknown class was accepted")
except ValueError as e:
    T.check("no class 'spiral'" in str(e) and "background, a, c, g, h" in str(e), str(e))

P.look_at_scene(view, 40)
T.compare_view(view, "ProbabilisticVolume", threshold=0.05)
print("Probabilistic Volume: %d classes connected, rendering matches its baseline" % len(expected))
