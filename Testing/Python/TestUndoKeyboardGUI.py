"""Steps of the GUI test Testing/GUI/UndoKeyboard.xml (run in the GUI's Python shell by the event
playback): Ctrl+Z typed on the keyboard, through the X server (xdotool), while the brush is
active and the painted view has the keyboard focus, undoes the last stroke and not the view
property changed after it, although that change is on top of ParaView's undo stack, whose Edit >
Undo has the same shortcut. The key takes Qt's whole path: the shortcut map first (a
ShortcutOverride event), then the key press; a key event sent straight to the view widget, as
PredictionOverlay.xml's, skips the shortcut map."""

import os
import sys

from TestPaintingGUI import _report, open_volume  # noqa: F401 (the events call open_volume)

OPACITY = 0.6


def _slice_display():
    from paraview import simple

    scene = simple.FindSource("SyntheticScene1")
    views = [v for v in simple.GetViews() if v.GetXMLName() == "RenderView"]
    return [simple.GetDisplayProperties(scene, v) for v in views
            if simple.GetDisplayProperties(scene, v).Representation == "Slice"][0]


@_report
def change_view_property():
    """A view property changed as one step of ParaView's undo stack (as the Properties panel's
    Opacity would): the painted slice's opacity. Edit > Undo would now undo this, not the stroke."""
    from paraview import servermanager, simple

    builder = servermanager.vtkSMProxyManager.GetProxyManager().GetUndoStackBuilder()
    builder.Begin("Slice opacity")
    _slice_display().Opacity = OPACITY
    builder.End()
    builder.PushToStack()
    simple.Render()
    stack = builder.GetUndoStack()
    import sparsevr_testing as T
    T.check(stack is not None and stack.CanUndo() and stack.GetUndoSetLabel(0) == "Slice opacity",
            "the opacity change must be on top of ParaView's undo stack: %s"
            % (stack.GetUndoSetLabel(0) if stack is not None and stack.CanUndo() else "nothing to undo"))
    strokes = len(simple.FindSource("SeedEditor1").Strokes)
    _STATE["strokes"] = strokes
    sys.__stdout__.write("slice opacity %s on ParaView's undo stack; %d stroke values\n" % (OPACITY, strokes))
    sys.__stdout__.flush()


_STATE = {}


@_report
def type_ctrl_z():
    """The test helper plugin middle-clicks the painted view and types Ctrl+Z, through the X
    server (xdotool), once control is back in the event loop."""
    from paraview import simple

    simple.LoadPlugin(os.environ["SPARSEVR_TEST_ABORT_CLICKER"], remote=False, ns=simple.__dict__)
    paint = [v for v in simple.GetViews() if v.GetXMLName() == "RenderView" and _slice_display() in v.Representations]
    simple.SetActiveView(paint[0])
    os.environ["SPARSEVR_TEST_KEYS_IN_VIEW"] = "ctrl+z"


@_report
def check_stroke_undone():
    """The last stroke is undone (the Seed Editor has the strokes before it); the view property
    is not (the painted slice keeps its opacity)."""
    from paraview import simple
    import sparsevr_testing as T

    editor = simple.FindSource("SeedEditor1")
    strokes = len(editor.Strokes)
    opacity = _slice_display().Opacity
    sys.__stdout__.write("after Ctrl+Z: %d stroke values (%d before), slice opacity %s\n"
                         % (strokes, _STATE["strokes"], opacity))
    sys.__stdout__.flush()
    T.check(abs(opacity - OPACITY) < 1e-9,
            "Ctrl+Z in the painted view undid the view property (opacity %s, set to %s): Edit > Undo took the key"
            % (opacity, OPACITY))
    T.check(0 < strokes < _STATE["strokes"], "Ctrl+Z must undo the last stroke: %d stroke values, %d before"
            % (strokes, _STATE["strokes"]))
    sys.__stdout__.write("SPARSEVR-GUI-CHECKS-PASSED\n")
    sys.__stdout__.flush()
