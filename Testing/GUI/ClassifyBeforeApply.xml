<?xml version="1.0" ?>
<!-- Classify pressed on a source not applied yet (a new Wavelet from the Sources menu): the
     painting panel says to press Apply first (it said the source "is vtkImageData"), and builds
     nothing. The pqcheck compares the status line's text; the Python shell event is the harness
     (Testing/Python/TestClassifyBeforeApplyGUI.py). -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="import TestClassifyBeforeApplyGUI as G; G.setup()" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/pqSparseVRPaintingPanel/Scroll/qt_scrollarea_viewport/Body/Classify" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSparseVRPaintingPanel/Scroll/qt_scrollarea_viewport/Body/Status" property="text" arguments="Press Apply first: Wavelet1 has no data until it is applied. Then press Classify." />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="G.check_nothing_built()" />
</pqevents>
