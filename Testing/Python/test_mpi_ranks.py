"""pvpython client + `mpiexec -np 2 pvserver` on 127.0.0.1 (issue 8, item 12): with several MPI
ranks the representation does not count (each rank would ray cast only its piece), and the
"Visibility Histograms" source must say so, naming the MPI ranks, not "nothing rendered yet".
It must not hang either: the source's ranks used to decide differently whether to execute
(rank 1, which never recorded what it had consumed, always looked modified), so a fetch ran
vtkReductionFilter's gather on rank 1 alone and both ranks waited forever.

This process starts the server and runs the client in a child pvpython with a time limit
(a hung ParaView call holds Python's lock, so no watchdog thread could run inside the
client); the server is always killed. Exit code 125 (skipped) only where mpiexec cannot
start two processes here at all; the reason is printed."""
import os
import shutil
import socket
import subprocess
import sys
import threading
import time

CLIENT_LIMIT_S = 120


def client(port):
    from paraview import simple

    from dualvisibility import pv
    import dualvis_pvtest as t

    def stage(what):
        print("CLIENT " + what, flush=True)

    stage("connecting")
    simple.Connect("127.0.0.1", port)
    ranks = simple.servermanager.ActiveConnection.GetNumberOfDataPartitions()
    stage("connected: %d ranks" % ranks)
    t.check(ranks == 2, "the server has %d ranks, not 2" % ranks)
    stage("showing the pair")
    phantom, view, display = t.phantom_scene()
    for attempt in range(3):  # a render, then a fetch; the first fetch used to hang already
        stage("rendering and fetching the histogram table (%d)" % attempt)
        table = pv.histogram_table(display, view)
        t.check_invalid(table, "several MPI ranks (2)", "two MPI ranks, fetch %d" % attempt)
        t.check("nothing rendered" not in t.reason_of(table), "the source says nothing rendered")
        view.CameraPosition = [0, -1500 + 100 * attempt, 458]
    stage("fetching without a render")
    t.check_invalid(pv.fetch_table(pv.histogram_source(display, view)), "MPI ranks",
                    "two MPI ranks, fetch without a render")
    stage("disconnecting")
    simple.Disconnect()
    t.finish("test_mpi_ranks client")


if "--client" in sys.argv:
    client(int(sys.argv[sys.argv.index("--client") + 1]))
    sys.exit(0)

mpiexec = shutil.which("mpiexec")
pvserver = shutil.which("pvserver")
if not mpiexec or not pvserver:
    print("SKIPPED: %s not found" % ("mpiexec (libopenmpi-dev)" if not mpiexec else "pvserver"))
    sys.exit(125)

# pvpython initialises MPI as a singleton, which leaves OMPI_* and PMIX_* variables in its
# environment; an mpiexec started with them believes it runs inside that job and fails.
env = {k: v for k, v in os.environ.items()
       if not k.startswith(("OMPI_", "PMIX_", "ORTE_", "OPAL_", "PRTE_"))}
# Loopback only, more ranks than cores allowed, also as root (containers).
env.update({"OMPI_MCA_btl": "self,vader,tcp", "OMPI_MCA_btl_tcp_if_include": "lo",
            "OMPI_MCA_oob_tcp_if_include": "lo", "OMPI_MCA_rmaps_base_oversubscribe": "1",
            "OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"})
try:
    probe = subprocess.run([mpiexec, "-np", "2", "true"], env=env, capture_output=True,
                           text=True, timeout=60)
    probe_ok, probe_said = probe.returncode == 0, probe.stdout + probe.stderr
except (OSError, subprocess.TimeoutExpired) as error:
    probe_ok, probe_said = False, str(error)
if not probe_ok:
    print("SKIPPED: `mpiexec -np 2 true` fails here, so no MPI pvserver can run:\n" + probe_said)
    sys.exit(125)

# Hold a connection to the X server, so that it does not reset under pvserver when the client
# leaves (as in test_client_server).
import vtkmodules.vtkRenderingOpenGL2  # noqa: E402,F401
from vtkmodules.vtkRenderingCore import vtkRenderWindow  # noqa: E402
x_connection = vtkRenderWindow()
x_connection.SetSize(1, 1)
x_connection.SetOffScreenRendering(True)
x_connection.Render()

with socket.socket() as s:
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
server = subprocess.Popen([mpiexec, "-np", "2", pvserver, "--force-offscreen-rendering",
                           "--server-port=%d" % port], env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, start_new_session=True)
said = []
started = threading.Event()


def read_server():  # keep reading, or a full pipe would stop the ranks
    for line in server.stdout:
        said.append(line)
        if "Accepting connection" in line:
            started.set()


threading.Thread(target=read_server, daemon=True).start()
failed = None
try:
    if not started.wait(90):
        failed = "mpiexec -np 2 pvserver did not start on port %d" % port
    else:
        try:
            run = subprocess.run([shutil.which("pvpython") or "pvpython",
                                  "--force-offscreen-rendering", os.path.abspath(__file__),
                                  "--client", str(port)],
                                 capture_output=True, text=True, timeout=CLIENT_LIMIT_S)
            out = run.stdout + run.stderr
            if run.returncode != 0:
                failed = "the client failed (exit code %d)" % run.returncode
        except subprocess.TimeoutExpired as timeout:
            out = "".join(part.decode() if isinstance(part, bytes) else part
                          for part in (timeout.stdout or "", timeout.stderr or ""))
            stages = [l for l in out.splitlines() if l.startswith("CLIENT ")]
            failed = "the client hung for %d s, at: %s" % (CLIENT_LIMIT_S,
                                                          stages[-1] if stages else "its start")
        print(out[-6000:])
finally:
    for signal in (15, 9):
        try:
            os.killpg(server.pid, signal)
        except ProcessLookupError:
            break
        try:
            server.wait(timeout=10)
            break
        except subprocess.TimeoutExpired:
            pass
    time.sleep(0.5)
    print("pvserver said (exit code %s):\n%s" % (server.returncode, "".join(said)[-3000:]))
if failed:
    print("FAILED: " + failed)
    sys.exit(1)
print("test_mpi_ranks: ok")
