"""Client-server: a pvserver (started here on a free port) and this pvpython client both load
the plugin; the pipeline runs on the server and its results reach the client."""

import os
import socket
import subprocess
import sys
import time

from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T

with socket.socket() as probe:
    probe.bind(("127.0.0.1", 0))
    port = probe.getsockname()[1]

# the server's output goes to a file: an unread pipe would fill up and block the server
log_path = os.path.join(T.temp_dir(), "TestClientServer-pvserver.log")
log = open(log_path, "w")
server = subprocess.Popen([os.environ["SPARSEVR_PVSERVER"], "--server-port=%d" % port],
                          stdout=log, stderr=subprocess.STDOUT)
try:
    deadline = time.time() + 60
    while "Accepting connection" not in open(log_path).read():
        T.check(server.poll() is None and time.time() < deadline, "pvserver did not start")
        time.sleep(0.2)
    connection = Connect("localhost", port)
    T.check(connection is not None and servermanager.ActiveConnection.IsRemote(), "not connected")
    plugin = os.environ["SPARSEVR_PLUGIN"]
    LoadPlugin(plugin, remote=True, ns=globals())
    LoadPlugin(plugin, remote=False, ns=globals())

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
    print("client-server OK on port %d" % port)
finally:
    server.kill()
    server.wait(timeout=30)
    log.close()
# pvpython 5.11 keeps its client session open after Disconnect() (the server never sees the
# client leave), and at exit would try to talk to the server it started, printing a socket
# error; the test has passed by now, so leave without that clean-up.
sys.stdout.flush()
os._exit(0)
