<?xml version="1.0" ?>
<!-- In the Probabilistic Volume group of the Properties panel, Edit Class picks a class by name
     and colours the display by its Probability_<class> array (the Color Map Editor then edits
     that class, with room for its curves). Python shell events are the harness (Testing/Python/TestEditClassGUI.py). -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="import TestEditClassGUI as E; E.setup()" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/EditClass/Classes" command="activated" arguments="c" />
  <!-- the Color Map Editor opens with room for its curves: 318 px high under this test's Xvfb
       (two thirds of the window asked for); it opened 160 px high, squeezed above the painting
       panel, before that panel scrolled -->
  <pqcheck object="pqClientMainWindow/colorMapEditorDock" property="height" arguments="318" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="E.check('Probability_c')" />
</pqevents>
