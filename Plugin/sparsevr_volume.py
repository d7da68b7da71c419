"""Probabilistic Volume helpers of the SparseVR plugin.

The module ships inside the plugin: after ``LoadPlugin(<path to SparseVR.so>, ns=globals())`` it
can be imported in pvpython, pvbatch and the ParaView GUI's Python shell::

    import sparsevr_volume

    # show a classified volume (the Forest Classifier's output) with the paper's defaults:
    # a constant distinct colour per class, a linear opacity ramp, the background transparent
    display = sparsevr_volume.show(classified, view)

    # one class's colour and opacity curve over its probability p in [0, 1], in one call
    sparsevr_volume.set_class_transfer_function(
        display, "lesion", color=(1.0, 0.3, 0.1), opacity=[(0.0, 0.0), (0.5, 0.05), (1.0, 0.9)])

A class is named by its class name ("lesion"), its probability array ("Probability_lesion") or
its label (an int, 1..L in label order). The pairing of names, labels and arrays is the one the
representation reports (its ClassDefaults), made on the data server by the rule the Forest
Classifier names its arrays by (sparsevr::classArrayNames in common/ClassNames.h): this module
has no rule of its own, so any name works ("肉" is "Probability_U8089"). Its transfer function
is ParaView's lookup table and opacity function of its probability array, the same objects the
Color Map Editor edits and state files save, so ``GetColorTransferFunction("Probability_lesion")``
works as well.
"""

from paraview import simple

PREFIX = "Probability_"
REPRESENTATION = "Probabilistic Volume"

__all__ = [
    "show",
    "set_class_transfer_function",
    "reset_class_transfer_functions",
    "class_arrays",
    "class_array_name",
]


def _classes(display):
    """[(array name, class name, (r, g, b), max opacity)] in label order, as the data server
    reported them (filled when the view first renders the representation)."""
    values = list(display.GetProperty("ClassDefaults"))
    if not values:
        # the representation learns its classes from the data server when its view renders
        for view in simple.GetViews():
            if display in view.Representations:
                simple.Render(view)
        values = list(display.GetProperty("ClassDefaults"))
    classes = []
    for i in range(0, len(values) - 5, 6):
        rgb = tuple(float(v) for v in values[i + 2:i + 5])
        classes.append((values[i], values[i + 1], rgb, float(values[i + 5])))
    return classes


def class_arrays(display):
    """The probability arrays of the displayed data, in label order."""
    return [c[0] for c in _classes(display)]


def class_array_name(display, cls):
    """The probability array of class `cls`: a class name, an array name or a label 1..L."""
    classes = _classes(display)
    if isinstance(cls, int):
        if not 1 <= cls <= len(classes):
            raise ValueError("label %d is not one of the %d classes (1..%d)"
                             % (cls, len(classes), len(classes)))
        return classes[cls - 1][0]
    for array, name, _, _ in classes:
        if cls in (array, name):
            return array
    raise ValueError("no class %r; the classes are: %s"
                     % (cls, ", ".join(name for _, name, _, _ in classes) or "none"))


def _points(value, width, what):
    """Flattens [(p, v...), ...] or a flat list into ParaView's control-point list."""
    flat = []
    for item in value:
        if isinstance(item, (tuple, list)):
            flat.extend(float(x) for x in item)
        else:
            flat.append(float(item))
    if not flat or len(flat) % width:
        raise ValueError("%s needs control points of %d numbers (p, ...), got %r" % (what, width, value))
    return flat


def set_class_transfer_function(display, cls, color=None, opacity=None, render=True):
    """Sets class `cls`'s colour and/or opacity curve over its probability p in [0, 1].

    color: an (r, g, b) triple (constant colour), or control points [(p, r, g, b), ...].
    opacity: a number a (the linear ramp a * p, the paper's default shape), or control points
        [(p, alpha), ...].
    Returns the class's (lookup table, opacity function) proxies.
    """
    array = class_array_name(display, cls)
    lut = simple.GetColorTransferFunction(array)
    pwf = simple.GetOpacityTransferFunction(array)
    # TableColor(n, p) is read at the probability itself, so the curves stay on [0, 1]
    lut.AutomaticRescaleRangeMode = "Never"
    if color is not None:
        if len(color) == 3 and not isinstance(color[0], (tuple, list)):
            r, g, b = (float(c) for c in color)
            lut.RGBPoints = [0.0, r, g, b, 1.0, r, g, b]
        else:
            lut.RGBPoints = _points(color, 4, "color")
    if opacity is not None:
        if isinstance(opacity, (int, float)):
            pwf.Points = [0.0, 0.0, 0.5, 0.0, 1.0, float(opacity), 0.5, 0.0]
        else:
            pairs = _points(opacity, 2, "opacity")
            points = []
            for i in range(0, len(pairs), 2):
                points.extend([pairs[i], pairs[i + 1], 0.5, 0.0])
            pwf.Points = points
    if render:
        simple.Render()
    return lut, pwf


def reset_class_transfer_functions(display, classes=None, render=True):
    """Puts the paper's defaults back on the given classes (default: all)."""
    chosen = None if classes is None else set(class_array_name(display, c) for c in classes)
    for array, _, rgb, max_opacity in _classes(display):
        if chosen is None or array in chosen:
            set_class_transfer_function(display, array, color=rgb, opacity=max_opacity, render=False)
    if render:
        simple.Render()


def show(source, view=None, reset=True, **properties):
    """Shows `source` (image data with Probability_<class> arrays) as Probabilistic Volume in
    `view` (default: the active view) and returns the display.

    reset: put the paper's defaults on every class's lookup table, even on tables that existed
        before (e.g. from colouring by a probability array); with False such tables are kept.
    properties: other display properties to set, e.g. UncertaintyDisplay="Fade".
    """
    view = view or simple.GetActiveViewOrCreate("RenderView")
    display = simple.Show(source, view)
    if REPRESENTATION not in display.GetProperty("Representation").Available:
        raise RuntimeError("%s is not offered for this data; it needs image data (and the SparseVR "
                           "plugin loaded on the client and the server)" % REPRESENTATION)
    display.SetRepresentationType(REPRESENTATION)
    for name, value in properties.items():
        setattr(display, name, value)
    simple.Render(view)
    if reset:
        reset_class_transfer_functions(display, render=False)
        simple.Render(view)
    return display
