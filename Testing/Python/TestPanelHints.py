"""What the Properties panel and Apply show of SparseVR's proxies, from their XML hints: Apply
shows Hierarchical CSC Features' features but not its Dictionary output; Filter Sizes sits in a
group that names it (the panel shows a repeatable list without its label); the Probabilistic
Volume offers the Edit Class picker; the Seed Editor's stroke and
colour lists are edited by the painting panel, not shown as number lists (a proxy hint hides
them, as panel_visibility="never" would keep them out of Python states and traces)."""

from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())

scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[16, 16, 16])
features = HierarchicalCSCFeatures(Input=scene, Levels=1, AtomsPerLevel=2, FilterSizes=[3],
                                   LearningIterations=1, CodingIterations=1)
view = CreateView("RenderView")
controller = servermanager.vtkSMParaViewPipelineControllerWithRendering()
T.check(controller.ShowInPreferredView(features.SMProxy, 0, view.SMProxy) is not None, "Apply shows the features")
T.check(controller.ShowInPreferredView(features.SMProxy, 1, view.SMProxy) is None,
        "Apply must not show the Dictionary output")
T.check(servermanager.GetRepresentation(features, view) is not None, "the features are shown")

groups = {}
for i in range(features.SMProxy.GetNumberOfPropertyGroups()):
    group = features.SMProxy.GetPropertyGroup(i)
    groups[group.GetXMLLabel()] = [group.GetProperty(j).GetXMLName() for j in range(group.GetNumberOfProperties())]
labelled = [label for label, names in groups.items() if "FilterSizes" in names]
T.check(labelled and labelled[0].startswith("Filter Sizes"), "Filter Sizes must sit in a group naming it: %s" % groups)

display = Show(scene, view)
editclass = display.SMProxy.GetProperty("EditClass")
T.check(editclass is not None and editclass.GetPanelWidget() == "sparsevr_class_picker",
        "the Probabilistic Volume offers Edit Class with its picker")
pv = display.SMProxy.GetProperty("ClassDefaults")
T.check(pv is not None, "the Probabilistic Volume's properties are on the display")

editor = SeedEditor(Input=scene)
hints = editor.SMProxy.GetHints()
hidden = [hints.GetNestedElement(i).GetAttribute("name") for i in range(hints.GetNumberOfNestedElements())
          if hints.GetNestedElement(i).GetName() == "Property" and hints.GetNestedElement(i).GetAttribute("show") == "0"]
for name in ("Strokes", "ClassColors"):
    T.check(name in hidden, "%s is edited by the painting panel, not shown as a list of numbers: %s" % (name, hidden))
    # not "never": ParaView's Python state and trace skip such properties
    T.check(editor.SMProxy.GetProperty(name).GetPanelVisibility() != "never",
            "%s must reach Python states and traces" % name)
print("panel hints OK: groups %s" % groups)
