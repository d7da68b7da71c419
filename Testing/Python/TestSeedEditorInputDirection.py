"""The Seed Editor's InputDirection information property in a client-server session (a pvserver
started here): ParaView 5.11's data information has no direction matrix, so the GUI's painting
panel reads the Input's direction from this property to refuse painting an oblique volume. It must
reach the client: the identity for a straight volume, the rotation for an oblique one (30 degrees
about z, made on the server by a Programmable Source)."""

import math

from paraview.simple import *

import sparsevr_testing as T

c, s = math.cos(math.radians(30.0)), math.sin(math.radians(30.0))
ROTATION = [c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0]
IDENTITY = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]

SCRIPT = """
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
output = self.GetOutput()
output.SetExtent(0, 19, 0, 15, 0, 7)
output.SetDirectionMatrix(%s)
values = numpy_to_vtk(np.linspace(0.0, 1.0, 20 * 16 * 8).astype(np.float32), deep=1)
values.SetName("Intensity")
output.GetPointData().SetScalars(values)
""" % ", ".join(repr(v) for v in ROTATION)
INFORMATION = """
from paraview import util
util.SetOutputWholeExtent(self, [0, 19, 0, 15, 0, 7])
"""


def input_direction(editor):
    editor.UpdatePipeline()
    editor.SMProxy.UpdatePropertyInformation(editor.SMProxy.GetProperty("InputDirection"))
    return list(editor.GetProperty("InputDirection"))


def check_direction(editor, expected, what):
    direction = input_direction(editor)
    T.check(len(direction) == 9 and all(abs(a - b) < 1e-9 for a, b in zip(direction, expected)),
            "%s: InputDirection %s, expected %s" % (what, direction, expected))


with T.pvserver_session("TestSeedEditorInputDirection", globals()) as port:
    straight = SyntheticScene(Scene="Alphabet", Dimensions=[20, 16, 8])
    check_direction(SeedEditor(Input=straight), IDENTITY, "a straight volume")
    oblique = ProgrammableSource(OutputDataSetType="vtkImageData", Script=SCRIPT,
                                 ScriptRequestInformation=INFORMATION)
    editor = SeedEditor(Input=oblique)
    check_direction(editor, ROTATION, "an oblique volume")
    T.check(list(editor.Strokes) == [], "the information property must not touch Strokes")
    print("InputDirection reaches the client on port %d" % port)
T.exit_without_cleanup()
