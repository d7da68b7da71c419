<?xml version="1.0" ?>
<!-- In the Probabilistic Volume group of the Properties panel, Edit Class picks a class by name
     and colours the display by its Probability_<class> array (the Color Map Editor then edits
     that class). Python shell events are the harness (Testing/Python/TestEditClassGUI.py). -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="import TestEditClassGUI as E; E.setup()" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/EditClass/Classes" command="activated" arguments="c" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="E.check('Probability_c')" />
</pqevents>
