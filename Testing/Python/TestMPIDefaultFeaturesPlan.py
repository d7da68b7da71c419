"""The DefaultFeaturesPlan proxy on 2 ranks (pvbatch --symmetric: every rank runs this script, so
each can be given its own memory limit): every rank plans its own piece, as its filters compute
it (Hierarchical CSC Features' default slab coding of its share, the bank's arrays of its piece),
and all ranks agree on the choice the tightest one allows. A volume whose one-process coding does
not fit is planned bank then CSC when each rank's share fits, and that pipeline runs under the
same limit; a rank with less memory than the others makes every rank choose what fits on it."""

import os

from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())
T.check(T.number_of_ranks() > 1, "run under mpiexec with --symmetric")
rank = T.symmetric_rank()
N = 32
plan = servermanager.misc.DefaultFeaturesPlan()


def ask(limit):
    os.environ["SPARSEVR_MEMORY_LIMIT"] = limit
    plan.WholeExtent = [0, N - 1, 0, N - 1, 0, N - 1]
    plan.ScalarType = 10
    plan.SMProxy.InvokeCommand("Plan")
    plan.UpdatePropertyInformation()
    return plan.GetPropertyValue("Order"), plan.GetPropertyValue("ComputeAtClassify"), plan.GetPropertyValue("Notice")


# 32^3: one process would need about 84 MiB to code it whole (pvbatch.DefaultFeaturesPlan); on 2
# ranks rank 0 learns each level's dictionary on the whole volume besides coding its share, with
# its halo of BlockHalo atoms (108 MiB)
order, compute, notice = ask("120M")
T.check((order, compute, notice) == (0, 1, ""),
        "rank %d: 120 MiB a rank holds each rank's share of both: %r" % (rank, (order, compute, notice)))
scene = SyntheticScene(Scene="OverlappingAlphabet", Dimensions=[N] * 3, NoiseLevel=0.3)
csc = HierarchicalCSCFeatures(Input=FilterBankFeatures(Input=scene))
forest = ForestClassifier(Input=csc, Seeds=SeedsFromLabels(Input=scene), NumberOfTrees=10)
with T.ErrorCatcher() as errors:
    forest.UpdatePipeline()
    text = errors.text()
T.check(text == "", "rank %d: the planned pipeline runs under the limit it was planned for: %r" % (rank, text))
coded = csc.GetClientSideObject().GetOutputDataObject(0).GetPointData()
T.check(any(coded.GetArrayName(i).startswith("CSC") for i in range(coded.GetNumberOfArrays())),
        "rank %d: CSC coded its piece" % rank)
order, compute, notice = ask("100M")
T.check((order, compute) == (2, 1) and "107.94 MiB on a rank to code its share in slabs" in notice,
        "rank %d: 100 MiB holds one process's whole coding, not rank 0's share and learning: %r"
        % (rank, (order, compute, notice)))
alone = HierarchicalCSCFeatures(Input=scene)
with T.ErrorCatcher() as errors:
    alone.UpdatePipeline()
    text = errors.text()
if rank == 0:
    T.check("needs about 107.94 MiB on rank 0 to code its share of this 32x32x32 volume in slabs over 2 ranks" in text,
            "CSC itself refuses what the plan refused: %r" % text)
# 96^3 under 450 MiB: one process takes the bank alone (CSC whole: 452 MiB); 2 ranks code CSC in
# slabs (371 MiB a rank) and stream the bank after it
N = 96
order, compute, notice = ask("450M")
T.check((order, compute) == (1, 0) and "on 2 ranks: CSC codes it in slabs (about 370.89 MiB on a rank)" in notice,
        "rank %d: each rank's share of CSC fits: %r" % (rank, (order, compute, notice)))
N = 32

# rank 1 has far less memory than rank 0: both choose what fits on rank 1
order, compute, notice = ask("4M" if rank == 1 else "1G")
T.check((order, compute) == (2, 0), "rank %d: the tightest rank's choice on every rank: %r" % (rank, (order, compute, notice)))
T.check("on 2 ranks" in notice and "on the tightest rank" in notice and "4.00 MiB is available" in notice
        and "do not fit either" in notice, "rank %d: the notice names the ranks and the tightest rank's memory: %r"
        % (rank, notice))
order, compute, notice = ask("1G")
T.check((order, compute, notice) == (0, 1, ""), "rank %d: 1 GiB on both: %r" % (rank, (order, compute, notice)))
if rank == 0:
    print("DefaultFeaturesPlan on 2 ranks: each rank's share, the tightest rank's choice")
