"""Harness of the GUI test Testing/GUI/PaintObliqueVolume.xml: Classify on a volume with a direction
matrix (an oblique scan, 30 degrees about z) builds the pipeline, but the painting panel refuses to
paint it, by name (the status line, checked by the events), and a drag on its slice paints no stroke:
the panel picks strokes on world-axis planes, and ParaView's data information has no direction.
A Seed Editor added from the Filters menu has not run before Apply: the panel asks it on Apply."""

import math
import os
import sys
import tempfile

from TestPaintingGUI import _report

SIZE = [20, 16, 8]
ANGLE = math.radians(30.0)


@_report
def open_oblique_volume():
    """A rotated volume written to a .vti (inline binary: see the README on appended data) and
    opened as a user would, shown in the render view."""
    from paraview import simple
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkCommonCore import vtkFloatArray
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    import sparsevr_testing as T

    T.load_plugin(simple.__dict__)
    image = vtkImageData()
    image.SetDimensions(SIZE)
    image.SetSpacing(1.0, 1.0, 1.0)
    c, s = math.cos(ANGLE), math.sin(ANGLE)
    image.SetDirectionMatrix(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
    values = vtkFloatArray()
    values.SetName("Intensity")
    for k in range(SIZE[2]):
        for j in range(SIZE[1]):
            for i in range(SIZE[0]):
                values.InsertNextValue(1.0 if i < SIZE[0] // 2 else 0.0)
    image.GetPointData().SetScalars(values)
    path = os.path.join(tempfile.mkdtemp(prefix="sparsevr-oblique-"), "oblique.vti")
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetDataModeToBinary()
    writer.SetInputData(image)
    T.check(writer.Write() == 1, "could not write %s" % path)
    volume = simple.XMLImageDataReader(registrationName="oblique.vti", FileName=[path])
    simple.Show(volume)
    simple.Render()
    sys.__stdout__.write("oblique volume opened\n")
    sys.__stdout__.flush()


@_report
def select_volume():
    """The volume active, for a Seed Editor from the Filters menu."""
    from paraview import simple

    simple.SetActiveSource(simple.FindSource("oblique.vti"))


@_report
def check_nothing_painted(name, last=False):
    """The Seed Editor `name` (Classify's, or one applied from the menu) knows the direction; the
    drag added no stroke to it."""
    from paraview import simple
    import sparsevr_testing as T

    editor = simple.FindSource(name)
    T.check(editor is not None, "Classify must still build the pipeline: %s" % sorted(simple.GetSources().keys()))
    strokes = list(editor.Strokes)
    T.check(strokes == [], "a drag on an oblique volume must paint nothing, got strokes %s" % strokes)
    direction = list(editor.GetProperty("InputDirection"))
    c, s = math.cos(ANGLE), math.sin(ANGLE)
    expected = [c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0]
    T.check(all(abs(a - b) < 1e-9 for a, b in zip(direction, expected)) and len(direction) == 9,
            "InputDirection %s, expected %s" % (direction, expected))
    sys.__stdout__.write("%s: no stroke\n" % name)
    if last:
        sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()
