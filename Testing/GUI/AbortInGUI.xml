<?xml version="1.0" ?>
<!-- The progress bar's abort button stops Hierarchical CSC Features: Classify starts the
     features, the test helper clicks the abort button at 33% through the X server, the features
     stop empty and without error, and the painting panel says so; Apply runs them again and leaves the
     painted slice shown. Python shell events are the harness
     (Testing/Python/TestAbortGUI.py). -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar/menuTools" command="activate" arguments="actionTesting_Window_Size" />
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="import TestAbortGUI as A; A.setup()" />
  <pqevent object="pqClientMainWindow/pqSparseVRPaintingPanel/Scroll/qt_scrollarea_viewport/Body/Classify" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="A.check_aborted()" />
  <pqcheck object="pqClientMainWindow/pqSparseVRPaintingPanel/Scroll/qt_scrollarea_viewport/Body/Status" property="text" arguments="HierarchicalCSCFeatures1 was aborted: press Apply to run it again." />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="A.check_rerun()" />
</pqevents>
