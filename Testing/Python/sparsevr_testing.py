"""Shared helpers of SparseVR's pvbatch tests.

Every test script runs as ``pvbatch --dr script.py -B <baseline dir> -T <temp dir>`` with the
environment variable SPARSEVR_PLUGIN naming the built plugin library and SPARSEVR_SHARED_DATA
the folder of the team's real volumes (see Testing/Python/CMakeLists.txt).
"""

import contextlib
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin


def _option(flag):
    args = sys.argv[1:]
    for i, a in enumerate(args):
        if a == flag and i + 1 < len(args):
            return args[i + 1]
    return None


def baseline_dir():
    return _option("-B") or os.path.join(os.path.dirname(__file__), "..", "Data", "Baseline")


def temp_dir():
    path = _option("-T") or os.environ.get("TMPDIR", "/tmp")
    os.makedirs(path, exist_ok=True)
    return path


def load_plugin(namespace):
    """Loads the SparseVR plugin and adds its proxies to `namespace` (pass globals())."""
    path = os.environ.get("SPARSEVR_PLUGIN")
    if not path or not os.path.exists(path):
        raise RuntimeError("SPARSEVR_PLUGIN must name the built SparseVR plugin library")
    LoadPlugin(path, remote=False, ns=namespace)
    return path


def shared_data(name):
    """Path of one of the team's real volumes, or None (the test then skips that part)."""
    folder = os.environ.get("SPARSEVR_SHARED_DATA", "")
    path = os.path.join(folder, name)
    if folder and os.path.exists(path):
        return path
    print("SKIP: %s not found in SPARSEVR_SHARED_DATA (%r)" % (name, folder))
    return None


def point_array(proxy, name):
    """The named point array of a proxy's output, fetched to the client as a numpy array."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    data = servermanager.Fetch(proxy)
    array = data.GetPointData().GetArray(name)
    if array is None:
        raise AssertionError("output has no point array %r" % name)
    return vtk_to_numpy(array)


def field_array(data_object, name):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    array = data_object.GetFieldData().GetAbstractArray(name)
    if array is None:
        raise AssertionError("output has no field array %r" % name)
    if array.IsA("vtkStringArray"):
        return [array.GetValue(i) for i in range(array.GetNumberOfValues())]
    return vtk_to_numpy(array)



def with_label_names(source, names):
    """A Programmable Filter passing `source` through with field data LabelNames = `names`."""
    from paraview.simple import ProgrammableFilter

    return ProgrammableFilter(Input=source, Script="""
from vtkmodules.vtkCommonCore import vtkStringArray
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
names = vtkStringArray()
names.SetName("LabelNames")
for n in %r:
    names.InsertNextValue(n)
out.GetFieldData().RemoveArray("LabelNames")
out.GetFieldData().AddArray(names)
""" % (list(names),))

class ErrorCatcher:
    """Collects VTK error and warning messages instead of printing them, so that a test of bad
    input can assert the message (the test driver fails on any printed error line)."""

    def __init__(self):
        from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow, vtkStringOutputWindow

        self._previous = vtkOutputWindow.GetInstance()
        self._window = vtkStringOutputWindow()
        self._start = 0
        vtkOutputWindow.SetInstance(self._window)
        # ParaView also logs errors to stderr through vtkLogger; silence that while capturing
        self._verbosity = vtkLogger.GetCurrentVerbosityCutoff()
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)

    def text(self):
        return self._window.GetOutput()[self._start:]

    def clear(self):
        """Forgets what was captured so far (text() then returns only later messages)."""
        self._start = len(self._window.GetOutput())

    def restore(self):
        from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow

        vtkOutputWindow.SetInstance(self._previous)
        vtkLogger.SetStderrVerbosity(self._verbosity)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.restore()
        return False


def compare_view(view, name, threshold=0.05):
    """Compares the view's image with Testing/Data/Baseline/<name>.png (or <name>_N.png).
    When it differs or no baseline exists, the rendered image is written to the temp dir."""
    from vtkmodules.test import Testing

    Testing.VTK_BASELINE_ROOT = baseline_dir()
    Testing.VTK_TEMP_DIR = temp_dir()
    view.StillRender()
    Testing.compareImage(view.GetRenderWindow(), os.path.join(baseline_dir(), name + ".png"),
                         threshold=threshold)


def check(condition, message):
    if not condition:
        raise AssertionError(message)


class AbortAt:
    """Observes a filter's progress (`values`) and aborts it once: when its progress reaches
    `fraction` (None: never), or, given `when`, as soon as when(values) is true."""

    def __init__(self, proxy, fraction=None, when=None):
        self.algorithm = proxy.GetClientSideObject()
        self.fraction = fraction
        self.when = when
        self.values = []
        self.aborted_after = None
        self.tag = self.algorithm.AddObserver("ProgressEvent", self.on_progress)

    def on_progress(self, algorithm, event):
        self.values.append(algorithm.GetProgress())
        due = self.when(self.values) if self.when else self.fraction is not None and algorithm.GetProgress() >= self.fraction
        if self.aborted_after is None and due and not algorithm.GetAbortExecute():
            algorithm.SetAbortExecuteAndUpdateTime()
            self.aborted_after = len(self.values)

    def events_after_abort(self):
        """Progress reports between 0 and 1 after the abort (the executive's own 0 and 1 at the
        start and end of an execution do not count: the filter's other output port is updated in
        the same request and starts, then stops at once)."""
        return len([v for v in self.values[self.aborted_after:] if 0.0 < v < 1.0])

    def remove(self):
        self.algorithm.RemoveObserver(self.tag)


def clear_abort(proxy):
    """What the SparseVR GUI does once an aborted update has ended: clear the flag, and mark the
    proxy (and so its consumers) as needing an update, which the server manager would otherwise
    believe done."""
    proxy.GetClientSideObject().SetAbortExecute(0)
    proxy.SMProxy.MarkDirty(proxy.SMProxy)


@contextlib.contextmanager
def pvserver_session(name, namespace, ranks=1):
    """Starts a pvserver on a free port (on `ranks` MPI ranks through SPARSEVR_MPIEXEC when more
    than one), connects this pvpython client to it and loads the plugin on both sides (proxies
    into `namespace`); the server is killed on leaving. Its output goes to
    <temp dir>/<name>-pvserver.log (an unread pipe would fill up and block the server) and is
    printed when the test fails."""
    import socket
    import subprocess
    import time

    from paraview.simple import Connect

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    log_path = os.path.join(temp_dir(), name + "-pvserver.log")
    log = open(log_path, "w")
    command = [os.environ["SPARSEVR_PVSERVER"], "--server-port=%d" % port]
    environment = None
    if ranks > 1:
        command = mpiexec(ranks) + command
        # pvpython is an MPI singleton itself: mpiexec started with its MPI environment exits
        environment = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
    server = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=environment)
    try:
        deadline = time.time() + 60
        while "Accepting connection" not in open(log_path).read():
            check(server.poll() is None and time.time() < deadline, "pvserver did not start")
            time.sleep(0.2)
        Connect("localhost", port)
        check(servermanager.ActiveConnection.IsRemote(), "not connected to the pvserver")
        plugin = os.environ["SPARSEVR_PLUGIN"]
        LoadPlugin(plugin, remote=True, ns=namespace)
        LoadPlugin(plugin, remote=False, ns=namespace)
        yield port
    except Exception:
        log.flush()
        print("pvserver output:\n" + open(log_path).read())
        raise
    finally:
        if ranks > 1:
            server.terminate()  # mpiexec passes it on to its pvservers
            try:
                server.wait(timeout=30)
            except subprocess.TimeoutExpired:
                server.kill()
                server.wait(timeout=30)
        else:
            server.kill()
            server.wait(timeout=30)
        log.close()


def mpiexec(ranks):
    """The command prefix that starts `ranks` MPI processes on this machine (also as root, and
    more ranks than cores)."""
    return [os.environ.get("SPARSEVR_MPIEXEC", "mpiexec"), "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)]


def exit_without_cleanup():
    """Ends a client-server test that passed. pvpython 5.11 keeps its client session open after
    Disconnect() (the server never sees the client leave), and at exit would try to talk to the
    server the test killed, printing a socket error; so leave without that clean-up."""
    sys.stdout.flush()
    os._exit(0)


def number_of_ranks():
    """Ranks the pipeline runs on (1 unless pvbatch or pvserver runs under mpiexec)."""
    connection = servermanager.ActiveConnection
    return max(1, connection.GetNumberOfDataPartitions()) if connection else 1


def symmetric_rank():
    """This process's rank under pvbatch --symmetric (every rank runs the script), else 0."""
    from paraview.modules.vtkRemotingCore import vtkProcessModule
    pm = vtkProcessModule.GetProcessModule()
    return pm.GetPartitionId() if pm.GetSymmetricMPIMode() else 0


def gather_point_arrays(proxy, names, port=0):
    """The named point arrays of an image proxy's output over its whole extent, as numpy arrays
    (x fastest), assembled from every rank's piece; also the list of the ranks' extents.
    Where pieces overlap (shared layers, ghost layers) the lowest rank's values are kept."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    pieces = [servermanager.Fetch(proxy, rank, idx=port) for rank in range(number_of_ranks())]
    if symmetric_rank() != 0:
        return {}, []  # (the ranks' pieces reach rank 0 only)
    nonempty = [p.GetExtent() for p in pieces if p.GetNumberOfPoints() > 0]
    check(nonempty, "no rank holds a piece of the output")
    whole = [min(e[0] for e in nonempty), max(e[1] for e in nonempty), min(e[2] for e in nonempty),
             max(e[3] for e in nonempty), min(e[4] for e in nonempty), max(e[5] for e in nonempty)]
    dims = [whole[1] - whole[0] + 1, whole[3] - whole[2] + 1, whole[5] - whole[4] + 1]
    arrays = {}
    extents = []
    for data in reversed(pieces):
        e = data.GetExtent()
        extents.insert(0, e)
        if data.GetNumberOfPoints() == 0:
            continue
        for name in names:
            a = data.GetPointData().GetArray(name)
            check(a is not None, "a piece lacks the point array %r" % name)
            values = vtk_to_numpy(a).reshape(e[5] - e[4] + 1, e[3] - e[2] + 1, e[1] - e[0] + 1)
            if name not in arrays:
                arrays[name] = np.zeros((dims[2], dims[1], dims[0]), dtype=values.dtype)
            arrays[name][e[4] - whole[4]:e[5] - whole[4] + 1, e[2] - whole[2]:e[3] - whole[2] + 1,
                         e[0] - whole[0]:e[1] - whole[0] + 1] = values
    return {name: a.ravel() for name, a in arrays.items()}, extents
