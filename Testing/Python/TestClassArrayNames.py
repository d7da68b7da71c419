# -*- coding: utf-8 -*-
"""Class names that map alike to array names ("a_b_3", "a b", "a-b"; "a b", "a_b") and non-ASCII
names ("骨", "肉"; "Zähne", "Zöhne") keep one Probability_ array per class, written by the Forest
Classifier and Apply Forest and found by the Probabilistic Volume and sparsevr_volume by the one
rule of common/ClassNames.h (classArrayNames): each class keeps its label, name and ClassColors.
Before, class 3's array replaced class 1's, the Probabilistic Volume renamed classes "____3",
dropped their colours and moved them to the end, and class_array_name('肉') raised. A blank
name ("  ") is unnamed, not a repeat: no "same name" warning."""

import os

import numpy as np
from paraview import servermanager
from paraview.simple import *
from vtkmodules.util.numpy_support import vtk_to_numpy

import sparsevr_testing as T

T.load_plugin(globals())
import sparsevr_volume  # noqa: E402

scene = SyntheticScene(Scene="Tubes", Dimensions=[24, 24, 24])
start = SeedsFromLabels(Input=scene, NumberOfSlices=3, MaxSeedsPerClassAndSlice=100)
features = IntensityFeatures(Input=scene)
view = CreateView("RenderView")
view.ViewSize = [120, 120]
colours = [0.1, 0.2, 0.3, 0.9, 0.5, 0.0, 0.2, 0.7, 1.0]
model_path = os.path.join(T.temp_dir(), "ClassArrayNames.svrf")


def arrays_of(data):
    pd = data.GetPointData()
    return [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays()) if pd.GetArrayName(i).startswith("Probability_")]


def classify(names):
    editor = SeedEditor(Input=scene, Seeds=start, ClassNames=names)
    editor.ClassColors = colours
    forest = ForestClassifier(Input=features, Seeds=editor, NumberOfTrees=10, ModelFileName=model_path)
    forest.UpdatePipeline()
    return editor, forest


# the reference: plain names, whose arrays are the names themselves
_, reference_forest = classify(["p", "q", "r"])
reference = servermanager.Fetch(reference_forest)
reference_p = [vtk_to_numpy(reference.GetPointData().GetArray("Probability_" + n)) for n in "pqr"]

def main(catcher):
    cases = [
        (["a_b_3", "a b", "a-b"], ["a_b_3", "a_b", "a_b_3_1"]),
        (["a b", "a_b", "bg"], ["a_b", "a_b_2", "bg"]),
        (["bg", "骨", "肉"], ["bg", "U9AA8", "U8089"]),
        (["Zähne", "Zöhne", "bg"], ["ZU00E4hne", "ZU00F6hne", "bg"]),
    ]
    for names, suffixes in cases:
        catcher.clear()
        editor, forest = classify(names)
        expected = ["Probability_" + s for s in suffixes]
        out = servermanager.Fetch(forest)
        T.check(arrays_of(out) == expected, "%s: arrays %s, expected %s" % (names, arrays_of(out), expected))
        T.check(T.field_array(out, "LabelNames") == names, "%s: LabelNames %s" % (names, T.field_array(out, "LabelNames")))
        for c in range(3):
            p = vtk_to_numpy(out.GetPointData().GetArray(expected[c]))
            T.check(np.array_equal(p, reference_p[c]), "%s: class %d's probabilities are another class's" % (names, c + 1))
        T.check("same name" not in catcher.text(), catcher.text())

        # Apply Forest: the model's arrays, named alike
        applied = servermanager.Fetch(ApplyForest(Input=features, ModelFileName=model_path))
        T.check(arrays_of(applied) == expected, "%s: Apply Forest's arrays %s" % (names, arrays_of(applied)))

        # the Probabilistic Volume and the Python helper: every class in label order, with its colour
        display = sparsevr_volume.show(forest, view)
        classes = sparsevr_volume._classes(display)
        T.check([c[0] for c in classes] == expected, "%s: the display's classes %s" % (names, classes))
        T.check([c[1] for c in classes] == names, "%s: the display's class names %s" % (names, classes))
        for c in range(3):
            T.check(np.allclose(classes[c][2], colours[3 * c:3 * c + 3], atol=1e-6),
                    "%s: class %d's colour %s is not its ClassColors" % (names, c + 1, classes[c][2]))
            T.check(sparsevr_volume.class_array_name(display, names[c]) == expected[c],
                    "%s: class_array_name(%r) = %s" % (names, names[c], sparsevr_volume.class_array_name(display, names[c])))
            T.check(sparsevr_volume.class_array_name(display, c + 1) == expected[c], "%s: label %d" % (names, c + 1))
            rgb = list(GetColorTransferFunction(expected[c]).RGBPoints)[1:4]
            T.check(np.allclose(rgb, colours[3 * c:3 * c + 3], atol=1e-6),
                    "%s: %s's lookup table has colour %s" % (names, expected[c], rgb))

        # Classification Accuracy: one column per class, under the class's own name
        table = servermanager.Fetch(ClassificationAccuracy(Input=forest))
        columns = [table.GetColumnName(i) for i in range(table.GetNumberOfColumns())]
        for n in names:
            T.check("Predicted " + n in columns, "%s: no column 'Predicted %s' in %s" % (names, n, columns))
        Hide(forest, view)

    # a blank name is no name: class 2 is class2, and nothing says two classes share a name
    blank = T.with_label_names(start, ("bg", "  ", "c"))
    catcher.clear()
    blank_forest = ForestClassifier(Input=features, Seeds=blank, NumberOfTrees=10)
    blank_forest.UpdatePipeline()
    out = servermanager.Fetch(blank_forest)
    T.check(arrays_of(out) == ["Probability_bg", "Probability_class2", "Probability_c"], arrays_of(out))
    T.check("same name" not in catcher.text(), "a blank name warned: %s" % catcher.text())
    accuracy = ClassificationAccuracy(Input=T.with_label_names(blank_forest, ("bg", "  ", "c")))
    catcher.clear()
    accuracy.UpdatePipeline()
    T.check("same name" not in catcher.text(), "Classification Accuracy warned on a blank name: %s" % catcher.text())


# the catcher is restored before an assertion's traceback prints (pvbatch prints it through VTK)
with T.ErrorCatcher() as catcher:
    main(catcher)
print("class names that map alike keep one array, name and colour each")
