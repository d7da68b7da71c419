"""The DefaultFeaturesPlan proxy (vtkDefaultFeaturesPlan), which the painting panel's Classify asks
which default features a volume can have on the server: the bank then CSC when both fit whole,
CSC then the bank when only CSC's whole-volume coding fits beside nothing else, the bank alone
when CSC cannot code the volume whole in memory; each choice but the first says why with the
sizes. The memory is set with SPARSEVR_MEMORY_LIMIT, which every check reads anew. And the
order CSC then bank, with the forest streaming the bank, classifies as the bank then CSC does."""

import os

from paraview import servermanager
from paraview.simple import *

import numpy as np

import sparsevr_testing as T

T.load_plugin(globals())

N = 32
plan = servermanager.misc.DefaultFeaturesPlan()


def ask(limit, n=N, scalar_type=10):
    if limit:
        os.environ["SPARSEVR_MEMORY_LIMIT"] = limit
    else:
        os.environ.pop("SPARSEVR_MEMORY_LIMIT", None)
    plan.WholeExtent = [0, n - 1, 0, n - 1, 0, n - 1]
    plan.ScalarType = scalar_type
    plan.SMProxy.InvokeCommand("Plan")
    plan.UpdatePropertyInformation()
    return plan.GetPropertyValue("Order"), plan.GetPropertyValue("ComputeAtClassify"), plan.GetPropertyValue("Notice")


# a 32^3 float volume: CSC's whole-volume coding about 83 MiB, the bank's arrays about 7 MiB
order, compute, notice = ask("1G")
T.check((order, compute, notice) == (0, 1, ""), "1 GiB holds both whole: %r" % ((order, compute, notice),))
order, compute, notice = ask("88M")
T.check((order, compute) == (1, 0), "88 MiB holds CSC's coding, not the bank beside it: %r" % ((order, compute, notice),))
T.check("before Filter Bank Features on this 32x32x32 volume" in notice and "88.00 MiB" in notice
        and "z-slabs" in notice, "the notice says what and why: %r" % notice)
order, compute, notice = ask("8M")
T.check((order, compute) == (2, 1), "8 MiB: the bank alone, computed whole: %r" % ((order, compute, notice),))
T.check("Filter Bank Features alone on this 32x32x32 volume" in notice and "8.00 MiB is available" in notice
        and "do not fit either" not in notice, "the notice names the sizes: %r" % notice)
order, compute, notice = ask("4M")
T.check((order, compute) == (2, 0), "4 MiB: the bank alone, streamed: %r" % ((order, compute, notice),))
T.check("do not fit either" in notice and "streams them in z-slabs" in notice, "and says the bank streams: %r" % notice)
# unsigned char scalars: CSC and the bank hold a float copy of them (a float volume they read
# as it is), and the estimates count it: 32^3 floats are 0.125 MiB
import re


def csc_mib(notice):
    return float(re.search(r"would need about ([0-9.]+) MiB to code it whole", notice).group(1))


float_notice, byte_notice = ask("4M")[2], ask("4M", scalar_type=3)[2]
T.check(abs(csc_mib(byte_notice) - csc_mib(float_notice) - 0.125) < 0.011,
        "CSC's estimate counts the float copy: %r against %r" % (byte_notice, float_notice))
T.check(ask("1G", n=0)[0] == 0, "an empty extent plans nothing")

# the order CSC then bank, the forest streaming the bank, gives the classification of the bank
# then CSC, computed whole without a limit (the forest's plan is made under 4 MiB: under
# SPARSEVR_MEMORY_LIMIT the memory CSC's features already hold is not subtracted, as it is from
# the memory a process really has)
os.environ.pop("SPARSEVR_MEMORY_LIMIT", None)
scene = SyntheticScene(Scene="OverlappingAlphabet", Dimensions=[N] * 3, NoiseLevel=0.3)
seeds = SeedsFromLabels(Input=scene)
default = ForestClassifier(Input=HierarchicalCSCFeatures(Input=FilterBankFeatures(Input=scene)), Seeds=seeds,
                           NumberOfTrees=20)
expected = T.point_array(default, "Label")
csc = HierarchicalCSCFeatures(Input=scene)
csc.UpdatePipeline()
os.environ["SPARSEVR_MEMORY_LIMIT"] = "4M"
streamed = ForestClassifier(Input=FilterBankFeatures(Input=csc), Seeds=seeds, NumberOfTrees=20)
with T.ErrorCatcher() as errors:
    streamed.UpdatePipeline()
    text = errors.text()
out = streamed.GetClientSideObject().GetOutputDataObject(0)
slabs = out.GetFieldData().GetArray("StreamedSlabs")
T.check(slabs is not None and slabs.GetValue(0) > 1, "the forest streams the bank under 4 MiB: %r" % text)
labels = T.point_array(streamed, "Label")
T.check(np.array_equal(labels, expected), "CSC then bank, streamed: %d of %d labels differ from bank then CSC"
        % (int((labels != expected).sum()), labels.size))
os.environ.pop("SPARSEVR_MEMORY_LIMIT", None)
print("DefaultFeaturesPlan: orders and notices as planned; CSC then bank streamed in %d slabs, labels equal"
      % slabs.GetValue(0))
