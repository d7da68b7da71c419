"""Probabilistic Volume in client-server mode: the data stays on a pvserver (started here on a free
port), the client creates one lookup table per class from what the server reports, the server
composes and renders, and the image equals the built-in session's baseline; editing a class on the
client recomposes on the server."""

import os
import socket
import subprocess
import sys
import time

from paraview import servermanager
from paraview.simple import *

import sparsevr_testing as T
import probabilistic_volume_testing as P

with socket.socket() as probe:
    probe.bind(("127.0.0.1", 0))
    port = probe.getsockname()[1]

log_path = os.path.join(T.temp_dir(), "TestProbabilisticVolumeClientServer-pvserver.log")
log = open(log_path, "w")
server = subprocess.Popen([os.environ["SPARSEVR_PVSERVER"], "--server-port=%d" % port],
                          stdout=log, stderr=subprocess.STDOUT)
try:
    deadline = time.time() + 60
    while "Accepting connection" not in open(log_path).read():
        T.check(server.poll() is None and time.time() < deadline, "pvserver did not start")
        time.sleep(0.2)
    Connect("localhost", port)
    T.check(servermanager.ActiveConnection.IsRemote(), "not connected to the pvserver")
    plugin = os.environ["SPARSEVR_PLUGIN"]
    LoadPlugin(plugin, remote=True, ns=globals())
    LoadPlugin(plugin, remote=False, ns=globals())
    import sparsevr_volume

    # the same scene, view and camera as TestProbabilisticVolume
    scene = SyntheticScene(Scene="Alphabet", Dimensions=[40, 40, 40], NoiseLevel=0.1)
    classified = P.blurred_probabilities(scene)
    view = P.standard_view()
    display = sparsevr_volume.show(classified, view)
    P.look_at_scene(view, 40)
    T.check(sparsevr_volume.class_arrays(display) ==
            ["Probability_" + n for n in ["background", "a", "c", "g", "h"]],
            "classes reported by the server: %s" % sparsevr_volume.class_arrays(display))
    T.check(list(GetOpacityTransferFunction("Probability_background").Points)[5] == 0.0,
            "the background is not transparent")
    T.compare_view(view, "ProbabilisticVolume", threshold=0.05)

    before = P.grab(view, P.temp_path("TestProbabilisticVolumeClientServer-1.png"))
    sparsevr_volume.set_class_transfer_function(display, "g", color=(1.0, 1.0, 1.0), opacity=0.3)
    after = P.grab(view, P.temp_path("TestProbabilisticVolumeClientServer-2.png"))
    d = P.difference(before, after)
    T.check(d > 0.5, "editing class g on the client did not change the server's image (%.3f)" % d)
    print("client-server: classes from the server, baseline matched, edit recomposed (%.2f)" % d)
except Exception:
    log.flush()
    print("pvserver output:\n" + open(log_path).read())
    raise
finally:
    server.kill()
    server.wait(timeout=30)
    log.close()
# as in TestClientServer: leave without pvpython's clean-up, which would talk to the dead server
sys.stdout.flush()
os._exit(0)
