"""Probabilistic Volume recomposes on every edit: one class's colour or opacity changes the image
where that class is (and only there), uncertainty display and opacity-weighted colour change it,
switching them off restores it exactly, a lookup table that existed before is paired with its own
class, and a state file saved and loaded again renders the same image."""

import numpy as np

from paraview.simple import *

import sparsevr_testing as T
import probabilistic_volume_testing as P

T.load_plugin(globals())
import sparsevr_volume

N = 40
scene = SyntheticScene(Scene="Alphabet", Dimensions=[N, N, N], NoiseLevel=0.1)
classified = P.blurred_probabilities(scene)

# A lookup table for class c that exists before the representation does (as after colouring a
# slice by Probability_c): it must be kept and paired with class c, not with another class.
lut_c = GetColorTransferFunction("Probability_c")
lut_c.RGBPoints = [0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
lut_c.AutomaticRescaleRangeMode = "Never"

view = P.standard_view()
display = sparsevr_volume.show(classified, view, reset=False)
P.look_at_scene(view, N)
grab_count = [0]


def grab():
    grab_count[0] += 1
    return P.grab(view, P.temp_path("TestProbabilisticVolumeEditing-%d.png" % grab_count[0]))


def changed_centre(a, b):
    """Centre (x, y from the bottom-left, in [0, 1]) and count of the pixels that changed."""
    mask = np.abs(a - b).sum(axis=2) > 30
    ys, xs = np.nonzero(mask)
    if len(xs) == 0:
        return (None, None, 0)
    h, w = mask.shape
    return (xs.mean() / w, ys.mean() / h, len(xs))


T.check(list(lut_c.RGBPoints) == [0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0],
        "show(reset=False) changed an existing lookup table: %s" % list(lut_c.RGBPoints))
base = grab()

# The letters of the Alphabet scene, seen from +z: a top left, c top right, g bottom left, h
# bottom right (x, y measured from the bottom-left corner of the image).
quadrant = {"a": (0, 1), "c": (1, 1), "g": (0, 0), "h": (1, 0)}


def check_edit_lands_on(name, before, after):
    x, y, count = changed_centre(before, after)
    T.check(count > 500, "editing class %s changed only %d pixels" % (name, count))
    qx, qy = quadrant[name]
    T.check((x > 0.5) == bool(qx) and (y > 0.5) == bool(qy),
            "editing class %s changed pixels centred at (%.2f, %.2f), not on %s" % (name, x, y, name))
    print("editing %s: %d pixels changed around (%.2f, %.2f)" % (name, count, x, y))


# class c was white: make it the default blue again; the change must be where c is
sparsevr_volume.reset_class_transfer_functions(display, ["c"])
after_c = grab()
check_edit_lands_on("c", base, after_c)

# one class's colour
sparsevr_volume.set_class_transfer_function(display, "a", color=(1.0, 1.0, 0.0))
after_a = grab()
check_edit_lands_on("a", after_c, after_a)

# one class's opacity curve (by label: h is class 5)
sparsevr_volume.set_class_transfer_function(display, 5, opacity=[(0.0, 0.0), (1.0, 0.0)])
after_h = grab()
check_edit_lands_on("h", after_a, after_h)
edited = after_h

# options recompose; off again restores the same bytes
for name, value, original in [("UncertaintyDisplay", "Fade", "Off"),
                              ("UncertaintyDisplay", "Desaturate", "Off"),
                              ("OpacityWeightedColor", 1, 0)]:
    setattr(display, name, value)
    changed = grab()
    d = P.difference(edited, changed)
    print("%s = %s: mean difference %.3f" % (name, value, d))
    T.check(d > 0.2, "%s = %s did not change the image (%.3f)" % (name, value, d))
    setattr(display, name, original)
    T.check(P.difference(edited, grab()) == 0.0, "%s back to %s is not the same image" % (name, original))

# shading and the opacity unit distance: the panel's Shading / Opacity Unit Distance are the
# Volume representation's Shade / ScalarOpacityUnitDistance, both ways, and both take effect
display.Shading = 1
T.check(display.Shade == 1, "Shading did not set Shade")
shaded = grab()
T.check(P.difference(edited, shaded) > 0.5, "shading changed nothing")
display.Shade = 0
T.check(display.Shading == 0, "Shade did not set Shading")
unit = display.ScalarOpacityUnitDistance
display.OpacityUnitDistance = 4.0 * unit
T.check(abs(display.ScalarOpacityUnitDistance - 4.0 * unit) < 1e-12, "OpacityUnitDistance is not ScalarOpacityUnitDistance")
thinner = grab()
T.check(P.difference(edited, thinner) > 0.5, "a 4x opacity unit distance changed nothing")
display.ScalarOpacityUnitDistance = unit
T.check(P.difference(edited, grab()) == 0.0, "shading off and the unit distance back is not the same image")

# leaving class g out of the composition removes it
display.ProbabilityArrays = [a for a in display.ProbabilityArrays if a != "Probability_g"]
without_g = grab()
check_edit_lands_on("g", edited, without_g)
display.ProbabilityArrays = sparsevr_volume.class_arrays(display)
T.check(P.difference(edited, grab()) == 0.0, "showing g again is not the same image")

# a state file saved and loaded again renders the same image
state = P.temp_path("TestProbabilisticVolumeEditing.pvsm")
SaveState(state)
for v in list(GetViews()):
    Delete(v)
for s in list(GetSources().values()):
    Delete(s)
LoadState(state)
view = GetActiveViewOrCreate("RenderView")
reloaded = grab()
d = P.difference(edited, reloaded)
print("state file reloaded: mean difference %.3f" % d)
T.check(d < 0.05, "the reloaded state renders differently (mean difference %.3f)" % d)
print("edits, options and state reload behave")
