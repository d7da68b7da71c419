"""ProbabilityPrecision of the Forest Classifier and Apply Forest: Float and 8-bit classify a small
scene with the same Label, probabilities, Confidence and Uncertainty within 0.5/255 (8-bit holds
round(255 p) as unsigned char with VALUE_SCALE 1/255); Automatic keeps float where it fits and
takes 8 bits, saying so with the bytes of both, where only 8 bits fit (whole-volume path and
stream); the stream's plan counts the precision (8 bits buy thicker slabs); where neither fits the
refusal names what would; and the Probabilistic Volume renders the 8-bit output exactly as the
floats value/255 it stands for."""

import os
import re

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkInformationDoubleKey, vtkInformationIterator

from paraview.simple import *

import sparsevr_testing as T
import probabilistic_volume_testing as P

T.load_plugin(globals())
import sparsevr_volume

SUMMARIES = ("Confidence", "Uncertainty")


def output(proxy):
    return proxy.GetClientSideObject().GetOutputDataObject(0)


def classification(data):
    """{name: numpy array} of the classification arrays of `data`."""
    pd = data.GetPointData()
    names = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]
    return {n: vtk_to_numpy(pd.GetArray(n)) for n in names
            if n.startswith("Probability_") or n in SUMMARIES or n == "Label"}


def value_scale(array):
    """The array's VALUE_SCALE information key, None when it has none."""
    it = vtkInformationIterator()
    it.SetInformationWeak(array.GetInformation())
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        key = it.GetCurrentKey()
        if key.GetName() == "VALUE_SCALE" and key.GetLocation() == "vtkSparseVRKeys":
            return vtkInformationDoubleKey.SafeDownCast(key).Get(array.GetInformation())
        it.GoToNextItem()
    return None


def check_same_classification(in_float, in_bytes, what):
    """Label equal; every other array uint8 = round(255 p) of the float32 one, with VALUE_SCALE 1/255."""
    f, b = classification(in_float), classification(in_bytes)
    T.check(sorted(f) == sorted(b) and len(f) >= 6, "%s: the same arrays %s / %s" % (what, sorted(f), sorted(b)))
    T.check(f["Label"].dtype == np.int32 and np.array_equal(f["Label"], b["Label"]),
            "%s: the Label is the same (%d voxels differ)" % (what, int(np.sum(f["Label"] != b["Label"]))))
    for name in f:
        if name == "Label":
            continue
        T.check(f[name].dtype == np.float32 and b[name].dtype == np.uint8,
                "%s: %s is float32 / uint8, not %s / %s" % (what, name, f[name].dtype, b[name].dtype))
        error = np.abs(b[name] / 255.0 - f[name]).max()
        T.check(error <= 0.5 / 255 + 1e-6, "%s: %s within 0.5/255 of the floats (%g)" % (what, name, error))
        T.check(np.array_equal(b[name], np.rint(f[name] * np.float32(255)).astype(np.uint8)),
                "%s: %s is round(255 p)" % (what, name))
        scale = value_scale(in_bytes.GetPointData().GetArray(name))
        T.check(scale is not None and abs(scale * 255 - 1) < 1e-12, "%s: %s carries VALUE_SCALE 1/255 (%s)"
                % (what, name, scale))
        T.check(value_scale(in_float.GetPointData().GetArray(name)) is None, "%s: float %s has no scale" % (what, name))


def planes_of(notice):
    return int(notice.split("z-slabs of ")[1].split(" ")[0])


# 1. whole-volume path, no memory limit: Float and 8-bit; Automatic is Float, and says nothing
N = 48
scene = SyntheticScene(Scene="Alphabet", Dimensions=[N, N, N], NoiseLevel=0.2)
features = IntensityFeatures(Input=scene, Method="Tzeng11")
seeds = SeedsFromLabels(Input=scene)
model = os.path.join(T.temp_dir(), "probability-precision.svrf")
forests = {}
for precision in ("Float", "8-bit", "Automatic"):
    forests[precision] = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=10, RandomSeed=3,
                                          ProbabilityPrecision=precision,
                                          ModelFileName=model if precision == "Float" else "")
    with T.ErrorCatcher() as errors:
        forests[precision].UpdatePipeline()
        T.check(errors.text() == "", "%s: no message where everything fits: %r" % (precision, errors.text()))
check_same_classification(output(forests["Float"]), output(forests["8-bit"]), "whole volume")
T.check(output(forests["Automatic"]).GetPointData().GetArray("Probability_background").GetDataType() == 10,
        "Automatic keeps float where it fits")
T.check(forests["Float"].GetDataInformation().GetPointDataInformation().GetArrayInformation("Probability_a")
        .HasInformationKey("vtkSparseVRKeys", "VALUE_SCALE") is False, "no key on the float arrays")
T.check(forests["8-bit"].GetDataInformation().GetPointDataInformation().GetArrayInformation("Probability_a")
        .HasInformationKey("vtkSparseVRKeys", "VALUE_SCALE"), "the key reaches the client's data information")

# Apply Forest writes the same arrays in the same precisions
applied = {p: ApplyForest(Input=features, ModelFileName=model, ProbabilityPrecision=p) for p in ("Float", "8-bit")}
for p in applied:
    applied[p].UpdatePipeline()
check_same_classification(output(applied["Float"]), output(applied["8-bit"]), "Apply Forest")
T.check(np.array_equal(classification(output(applied["8-bit"]))["Probability_a"],
                       classification(output(forests["8-bit"]))["Probability_a"]), "Apply Forest = Forest Classifier")

# Classification Accuracy reads the Label of an 8-bit output as of a float one, and refuses an
# 8-bit probability named as the predicted classes (its integers would pass as classes 0..255)
scores = {}
for p in ("Float", "8-bit"):
    accuracy = ClassificationAccuracy(Input=forests[p])
    accuracy.UpdatePipeline()
    scores[p] = output(accuracy).GetFieldData().GetArray("MeanDice").GetValue(0)
T.check(scores["Float"] == scores["8-bit"] and scores["Float"] > 0.5, "the same Dice: %s" % scores)
with T.ErrorCatcher() as errors:
    ClassificationAccuracy(Input=forests["8-bit"], PredictedArray="Probability_a").UpdatePipeline()
    T.check("The point array 'Probability_a' (PredictedArray) holds scaled values (VALUE_SCALE 0.00392157" in errors.text()
            and "not classes: choose an integer array of classes such as Label." in errors.text()
            and "Point arrays that would work: " in errors.text(), "an 8-bit probability is no label: %r" % errors.text())
    working = errors.text().split("Point arrays that would work: ")[1].split(". ")[0].split(", ")
    T.check("Label" in working and not any(n.startswith("Probability_") or n in SUMMARIES for n in working),
            "the 8-bit arrays are not offered as classes: %s" % working)

# a precision that is none of the three is refused, naming them
bad = ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=10)
bad.ProbabilityPrecision = 7
with T.ErrorCatcher() as errors:
    bad.UpdatePipeline()
    T.check("ProbabilityPrecision 7 is not valid: 0 (Float), 1 (8-bit) or 2 (Automatic" in errors.text(),
            "the bad precision is named: %r" % errors.text())
Delete(bad)

# 2. the whole-volume path under a memory limit (StreamVoxels -1: never streamed): the arrays of
# 48^3 with the seeds' 5 classes take 3.38 MiB in float, 1.16 MiB in 8 bits; in 3 MiB Automatic
# takes 8 bits and says so, Float is refused (its guard, for up to 8 classes beside the 11 features'
# codes, asks 5.80 MiB); both name the bytes
for p in (scene, features, seeds):
    p.UpdatePipeline()
whole = {p: ForestClassifier(Input=features, Seeds=seeds, NumberOfTrees=10, RandomSeed=3, StreamVoxels=-1,
                             ProbabilityPrecision=p) for p in ("Automatic", "Float")}
os.environ["SPARSEVR_MEMORY_LIMIT"] = "3M"
with T.ErrorCatcher() as errors:
    whole["Automatic"].UpdatePipeline()
    text = errors.text()
T.check("stores its classification arrays in 8 bits (ProbabilityPrecision Automatic): in float they would take "
        "3.38 MiB for 5 classes, in 8 bits they take 1.16 MiB" in text, "the whole path's notice: %r" % text)
check_same_classification(output(forests["Float"]), output(whole["Automatic"]), "whole volume, Automatic")
with T.ErrorCatcher() as errors:
    whole["Float"].UpdatePipeline()
    text = errors.text()
T.check("The Forest Classifier needs about 5.80 MiB (classifying 110592 voxels with 11 features" in text
        and "but only 3.00 MiB of memory is available" in text,
        "Float is refused: %r" % text)
del os.environ["SPARSEVR_MEMORY_LIMIT"]
for p in whole.values():
    Delete(p)

# 3. streamed (StreamVoxels 0): 100^3 of Tzeng11 features does not fit in 30 MiB whole; the plan
# counts the arrays in the precision chosen: 8 bits buy thicker slabs; Automatic is Float where the
# float arrays and one plane fit (and says what 8 bits would buy), 8-bit where only those fit
M = 100
big = SyntheticScene(Scene="BallsAndRods", Dimensions=[M, M, M], NoiseLevel=0.3)
big_seeds = SeedsFromLabels(Input=big)
big_seeds.UpdatePipeline()
streamed, notices = {}, {}


def stream(precision, limit):
    os.environ["SPARSEVR_MEMORY_LIMIT"] = limit
    proxy = ForestClassifier(Input=IntensityFeatures(Input=big, Method="Tzeng11"), Seeds=big_seeds, NumberOfTrees=10,
                             RandomSeed=3, ProbabilityPrecision=precision)
    with T.ErrorCatcher() as errors:
        proxy.UpdatePipeline()
        text = errors.text()
    del os.environ["SPARSEVR_MEMORY_LIMIT"]
    return proxy, text


for precision in ("Float", "8-bit", "Automatic"):
    streamed[precision], notices[precision] = stream(precision, "30M")
    T.check("streams them in z-slabs of" in notices[precision], "%s streams: %r" % (precision, notices[precision]))
T.check("with 22.89 MiB of classification arrays in float" in notices["Float"], notices["Float"])
T.check("with 8.58 MiB of classification arrays in 8 bits" in notices["8-bit"], notices["8-bit"])
float_planes, byte_planes = planes_of(notices["Float"]), planes_of(notices["8-bit"])
print("30 MiB, 100^3: slabs of %d planes in float, %d in 8 bits" % (float_planes, byte_planes))
T.check(byte_planes > 2 * float_planes, "8 bits buy thicker slabs: %d against %d planes" % (byte_planes, float_planes))
T.check("in 8 bits (ProbabilityPrecision 8-bit) the slabs would be %d planes" % byte_planes in notices["Float"],
        "the float plan says what 8 bits would buy: %r" % notices["Float"])
T.check(re.sub("0x[0-9a-f]+", "", notices["Automatic"]) == re.sub("0x[0-9a-f]+", "", notices["Float"]),
        "Automatic is Float where the float arrays fit: %r" % notices["Automatic"])
check_same_classification(output(streamed["Float"]), output(streamed["8-bit"]), "streamed")

# in 20 MiB the float arrays (22.89 MiB) do not fit: Float is refused, naming the planes that fit;
# Automatic takes 8 bits (the same labels as the float stream) and says so with both sizes
auto8, text = stream("Automatic", "20M")
T.check("The Forest Classifier stores its classification arrays in 8 bits (ProbabilityPrecision Automatic): in float "
        "they would take 22.89 MiB for 3 classes, in 8 bits they take 8.58 MiB, and the float ones and one z plane of "
        "features would need 23.49 MiB but 20.00 MiB is available" in text and "streams them in z-slabs of" in text,
        "Automatic's notice in 20 MiB: %r" % text)
check_same_classification(output(streamed["Float"]), output(auto8), "streamed, Automatic in 20 MiB")
refused, text = stream("Float", "20M")
T.check("The Forest Classifier needs about 23.49 MiB for this 100x100x100 extent (22.89 MiB for its classification "
        "arrays, for 3 classes" in text and output(refused).GetNumberOfPoints() == 0, "Float refused in 20 MiB: %r" % text)
# where not even the 8-bit arrays fit, the refusal names them (8 bits), and the planes that fit
nothing, text = stream("Automatic", "8M")
T.check("The Forest Classifier needs at least" in text and "for its classification arrays in 8 bits, for 2 classes, "
        "the fewest" in text and "at most " in text and output(nothing).GetNumberOfPoints() == 0,
        "Automatic refused in 8 MiB: %r" % text)

# 4. the Probabilistic Volume composes the 8-bit output in place: the same image as the floats
# value/255 it stands for (a Programmable Filter writes them), no message; the float output is close
TO_FLOATS = r"""
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy, numpy_to_vtk
inp = self.GetInputDataObject(0, 0)
out = self.GetOutputDataObject(0)
out.ShallowCopy(inp)
pd = inp.GetPointData()
for i in range(pd.GetNumberOfArrays()):
    a = pd.GetArray(i)
    if a.GetDataType() == 3:  # unsigned char: value / 255, as the compositor reads it
        f = numpy_to_vtk(vtk_to_numpy(a).astype(np.float32) / np.float32(255), deep=1)
        f.SetName(a.GetName())
        out.GetPointData().RemoveArray(a.GetName())
        out.GetPointData().AddArray(f)
"""
as_floats = ProgrammableFilter(Input=forests["8-bit"], Script=TO_FLOATS, CopyArrays=0)
view = P.standard_view()
images = {}
for name, shown in (("8-bit", forests["8-bit"]), ("floats", as_floats), ("float", forests["Float"])):
    with T.ErrorCatcher() as messages:
        display = sparsevr_volume.show(shown, view)
        display.UncertaintyDisplay = "Fade"
        P.look_at_scene(view, N)
        images[name] = P.grab(view, P.temp_path("TestProbabilityPrecision-%s.png" % name))
        T.check(messages.text() == "", "%s drew messages:\n%s" % (name, messages.text()))
    Hide(shown, view)
T.check(P.difference(images["8-bit"], images["floats"]) == 0.0,
        "8-bit renders as its floats value/255: %.4f" % P.difference(images["8-bit"], images["floats"]))
close = P.difference(images["8-bit"], images["float"])
print("8-bit against float rendering: mean difference %.4f steps" % close)
T.check(close < 0.5, "8-bit renders close to float: %.4f" % close)
print("probability precision checks passed")
