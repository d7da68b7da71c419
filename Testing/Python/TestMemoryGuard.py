"""Every filter that allocates per voxel refuses, before allocating, what does not fit, naming
the estimate and what is available: a 4000^3 or 2000^3 Synthetic Scene used to abort the process
("Unable to allocate 64000000000 elements", SIGABRT). SPARSEVR_MEMORY_LIMIT caps what a filter
may allocate, so the guards of the other filters are exercised on small volumes."""

import os

from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())
catcher = T.ErrorCatcher()


def refused(proxy, *fragments):
    catcher.clear()
    proxy.UpdatePipeline()
    text = catcher.text()
    for fragment in fragments:
        T.check(fragment in text, "expected %r in the error, got:\n%s" % (fragment, text))
    return text


# the machine's own memory: far too large scenes are refused (the process survives to say so)
text = refused(SyntheticScene(Dimensions=[4000, 4000, 4000]), "Synthetic Scene needs about 476.84 GiB",
               "4000x4000x4000 = 64000000000 voxels", "of memory is available", "Use smaller Dimensions: about")
refused(SyntheticScene(Dimensions=[2000, 2000, 2000]), "Synthetic Scene needs about 59.60 GiB")

# a small volume's results, before the budget applies
scene = SyntheticScene(Scene="BallsAndRods", Dimensions=[32, 32, 32])
scene.UpdatePipeline()
features = IntensityFeatures(Input=scene)
seeds = SeedsFromLabels(Input=scene, NumberOfSlices=2, MaxSeedsPerClassAndSlice=50)
forest = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=3,
                          ModelFileName=os.path.join(T.temp_dir(), "memory-guard.svrf"))
forest.UpdatePipeline()
view = CreateView("RenderView")
view.ViewSize = [64, 64]

# 32^3 = 32768 voxels; 64 KiB is less than any filter needs for them
os.environ["SPARSEVR_MEMORY_LIMIT"] = "64K"
refused(SyntheticScene(Dimensions=[32, 32, 32]), "Synthetic Scene needs about 256.00 KiB",
        "but only 64.00 KiB of memory is available")
refused(SeedsFromLabels(Input=scene), "Seeds From Labels needs about 256.00 KiB")
refused(Scribble(Input=scene, Strokes=[Line()]), "Scribble needs about 256.00 KiB")
refused(IntensityFeatures(Input=scene), "Intensity Features needs about 1.38 MiB")
refused(HierarchicalCSCFeatures(Input=scene, Levels=1, AtomsPerLevel=4, FilterSizes=[5]),
        "Hierarchical CSC Features needs about", "is available")
refused(ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=3), "The Forest Classifier needs at least",
        "for 2 classes, the fewest")
refused(ApplyForest(Input=features, ModelFileName=os.path.join(T.temp_dir(), "memory-guard.svrf")),
        "Apply Forest needs about")
refused(ClassificationAccuracy(Input=forest), "Classification Accuracy needs about 256.00 KiB")
display = Show(forest, view)
display.SetRepresentationType("Probabilistic Volume")
catcher.clear()
view.StillRender()
T.check("Probabilistic Volume needs about 128.00 KiB" in catcher.text(), catcher.text())

# the guard is about memory only: within the budget everything runs again
os.environ["SPARSEVR_MEMORY_LIMIT"] = "1G"
catcher.clear()
ok = SyntheticScene(Dimensions=[32, 32, 32])
ok.UpdatePipeline()
T.check(servermanager.Fetch(ok).GetNumberOfPoints() == 32 ** 3 and not catcher.text(), catcher.text())
del os.environ["SPARSEVR_MEMORY_LIMIT"]
catcher.restore()
print("memory guards refuse before allocating")
