"""The plugin loads in pvbatch, offers its proxies under their documented pvpython names, and
documents every property it shows to users."""

from paraview.simple import *
from paraview import servermanager

import sparsevr_testing as T

T.load_plugin(globals())

expected = {
    "sources": ["SyntheticScene"],
    "filters": ["SeedsFromLabels", "ScribbleSeeds", "ClassificationAccuracy", "HierarchicalCSCFeatures",
                "IntensityFeatures", "FilterBankFeatures", "ForestClassifier", "ApplyForest"],
}
pxm = servermanager.ProxyManager()
checked = 0
for group, names in expected.items():
    for name in names:
        proxy = pxm.NewProxy(group, name)
        T.check(proxy is not None, "proxy %s/%s is not defined" % (group, name))
        T.check(proxy.GetDocumentation() is not None and
                len(proxy.GetDocumentation().GetDescription() or "") > 40,
                "proxy %s/%s lacks documentation" % (group, name))
        it = proxy.NewPropertyIterator()
        it.Begin()
        while not it.IsAtEnd():
            prop = it.GetProperty()
            if not prop.GetInformationOnly() and prop.GetPanelVisibility() != "never":
                doc = prop.GetDocumentation()
                T.check(doc is not None and len(doc.GetDescription().strip()) > 10,
                        "property %s of %s has no documentation" % (it.GetKey(), name))
                checked += 1
            it.Next()

T.check(checked >= 50, "only %d properties were checked" % checked)

# pvpython names are the XML labels without spaces
for constructor in ["SyntheticScene", "SeedsFromLabels", "Scribble", "ClassificationAccuracy",
                    "HierarchicalCSCFeatures", "IntensityFeatures", "FilterBankFeatures", "ForestClassifier",
                    "ApplyForest"]:
    T.check(constructor in globals(), "pvpython has no %s()" % constructor)
print("plugin loads; %d properties documented" % checked)
