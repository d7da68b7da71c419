<?xml version="1.0" ?>
<!-- The painting panel renames a class (double-click, type) and recolours it (Colour..., the colour
     dialog): the Seed Editor's ClassNames and ClassColors, the seeds overlay and the Probabilistic
     Volume follow. Python shell events are the harness (Testing/Python/TestClassesGUI.py). -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="import TestClassesGUI as C; C.setup()" />
  <pqevent object="pqClientMainWindow/pqSparseVRPaintingPanel/Scroll/qt_scrollarea_viewport/Body/ClassBox/Classes" command="edit" arguments="1.0" />
  <pqevent object="pqClientMainWindow/pqSparseVRPaintingPanel/Scroll/qt_scrollarea_viewport/Body/ClassBox/Classes" command="editAccepted" arguments="1.0,letter a" />
  <pqevent object="pqClientMainWindow/pqSparseVRPaintingPanel/Scroll/qt_scrollarea_viewport/Body/ClassBox/Classes" command="setCurrent" arguments="1.0" />
  <pqevent object="pqClientMainWindow/pqSparseVRPaintingPanel/Scroll/qt_scrollarea_viewport/Body/ClassBox/RecolorClass" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSparseVRPaintingPanel/ClassColorDialog" command="setChosenColor" arguments="0,204,51" />
  <pqevent object="pqClientMainWindow/pqSparseVRPaintingPanel/ClassColorDialog" command="done" arguments="1" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="C.check('letter a', (0.0, 0.8, 0.2))" />
</pqevents>
