"""Client-server: a pvserver (started here on a free port) and this pvpython client both load
the plugin; the pipeline runs on the server and its results reach the client (the filter bank's
client-side array domain included)."""

from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T

with T.pvserver_session("TestClientServer", globals()) as port:
    scene = SyntheticScene(Scene="Alphabet", Dimensions=[32, 32, 32])
    seeds = SeedsFromLabels(Input=scene, NumberOfSlices=2, MaxSeedsPerClassAndSlice=20)
    accuracy = ClassificationAccuracy(Input=seeds, PredictedArray="TrueLabel")
    seeds.UpdatePipeline()
    info = seeds.GetDataInformation()
    T.check(info.GetNumberOfPoints() == 32 ** 3, "server output has %d points" % info.GetNumberOfPoints())
    names = [seeds.PointData[i].Name for i in range(len(seeds.PointData))]
    T.check("Seeds" in names and "TrueLabel" in names, "server arrays: %s" % names)
    seed_range = seeds.PointData["Seeds"].GetRange()
    T.check(seed_range == (0.0, 5.0), "seed range on the server %s" % (seed_range,))
    table = servermanager.Fetch(accuracy)
    T.check(table.GetNumberOfRows() == 5, "accuracy table fetched from the server has %d rows" % table.GetNumberOfRows())
    T.check(table.GetFieldData().GetArray("MeanDice").GetValue(0) == 1.0, "MeanDice must be 1")
    # the filter bank on the server; its strict Scalars domain lives on the client
    bank = FilterBankFeatures(Input=scene, Scales=[1.0], StructureTensorEigenvalues=0)
    T.check(bank.Scalars == "Intensity", "Scalars %r" % bank.Scalars)
    bank.UpdatePipeline()
    names = [bank.PointData[i].Name for i in range(len(bank.PointData))]
    T.check("FB_HessianEigenvalues_1_2" in names and len([n for n in names if n.startswith("FB_")]) == 7,
            "filter bank arrays on the server: %s" % names)
    print("client-server OK on port %d" % port)
T.exit_without_cleanup()
