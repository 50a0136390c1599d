"""'gum Volume' on several MPI ranks of pvbatch, against the serial image.

    pvbatch TestVolumeMPI.py PLUGIN.so OUTDIR --serial          writes gumVolumeMPI-serial.png
    mpirun -np 2 pvbatch --symmetric TestVolumeMPI.py PLUGIN.so OUTDIR
                                                                writes gumVolumeMPI-np2.png and
                                                                compares it with the serial image

    pvpython TestVolumeMPI.py PLUGIN.so OUTDIR --pvserver PVSERVER --server-ranks 2 --port N
                                                                starts mpirun -np 2 pvserver,
                                                                connects to it as the client and
                                                                compares gumVolumeMPI-cs-np2.png

run_mpi.sh runs the serial one and then one of the others. The mesh comes from gumMeshSource (which produces the whole mesh as piece
0) and goes through ParaView's RedistributeDataSet filter, so every rank holds a part; each
rank's gum mapper renders its part and ParaView composites the images in visibility order
(the view's ordered compositing, which vtkUnstructuredGridVolumeRepresentation requests).

Checks on the parallel run (each shown able to fail inside this test; client/server: the server
runs on two ranks, its rank 0 drew a part of the mesh, the parts hold the whole mesh, check 2,
and mpirun pvserver ends cleanly once the client disconnects):
 1. every rank holds a non-empty part of the mesh and its gum mapper drew cells, and the parts
    add up to the whole mesh;
 2. the composited image equals the serial one: RMS <= 0.5/255 over the pixels covered in either
    image (edge pixels counted) and max <= 4/255; the serial image shifted by one pixel and
    mirrored must fail the same criterion.

Under pvbatch the filters run on the parts too: gumCleanTetrahedra and gumMeshProperties per
rank, gumConvexify and gumEdgeCollapse report that they need the whole mesh (and run on a mesh
that rank 0 holds alone).

Options for the measurements in Documentation/algorithms/projected-tetrahedra.md ("Parallel
(MPI)"): --no-redistribute, --boundary MODE, --table N, --stock, --fxaa. The view's FXAA is off:
ParaView applies it to composited images only (with it, RMS 2.09/255, max 50).

The script ends without sys.exit (a failure prints ERROR, ctest's failure rule): under pvbatch
sys.exit crashes at exit (a segmentation fault in MPI_Finalize under mpirun, a GLX error
serially), which was the exit crash of the earlier runs.
"""
import argparse
import os
import sys

ap = argparse.ArgumentParser()
ap.add_argument("plugin")
ap.add_argument("outdir")
ap.add_argument("--serial", action="store_true")
ap.add_argument("--no-redistribute", action="store_true",
                help="leave the mesh on rank 0 (the view's own redistribution only)")
ap.add_argument("--boundary", default=None, help="RedistributeDataSet's BoundaryMode")
ap.add_argument("--table", type=int, default=64, help="gumTableSize")
ap.add_argument("--fxaa", action="store_true",
                help="leave the view's FXAA on (ParaView's default), for the measurement")
ap.add_argument("--stock", action="store_true",
                help="ParaView's stock 'Volume' (VTK's projected tetra) instead, for comparison")
ap.add_argument("--pvserver", help="client/server: the pvserver to start under mpirun")
ap.add_argument("--server-ranks", type=int, default=2)
ap.add_argument("--port", type=int, default=11114)
args = ap.parse_args()
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # pv_test_support
from pv_test_support import checker, new_view, set_transfer_function  # noqa: E402
os.makedirs(args.outdir, exist_ok=True)

client = args.pvserver is not None
server = None
if client:
    import subprocess
    import time
    from pv_test_support import call_on, listening  # noqa: E402
    root = ["--allow-run-as-root"] if os.getuid() == 0 else []
    xvfb = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts",
                        "with-xvfb.sh")
    server_log = open(os.path.join(args.outdir, "gumVolumeMPI-pvserver.log"), "w")
    server = subprocess.Popen(["mpirun"] + root + ["--oversubscribe", "-np",
                              str(args.server_ranks), xvfb, args.pvserver,
                              "--server-port=%d" % args.port, "--force-offscreen-rendering"],
                              stdout=server_log, stderr=subprocess.STDOUT,
                              # pvpython is an MPI singleton itself: its Open MPI variables
                              # would make this mpirun exit at once
                              env={k: v for k, v in os.environ.items()
                                   if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))})
    for _ in range(1200):  # connect only once the server listens
        if listening(args.port) or server.poll() is not None:
            break
        time.sleep(0.1)

import numpy as np  # noqa: E402
from paraview import servermanager as sm  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from paraview.modules.vtkRemotingCore import vtkProcessModule, vtkPVSession  # noqa: E402

from vtkmodules.vtkParallelCore import vtkMultiProcessController  # noqa: E402
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray  # noqa: E402

pm = vtkProcessModule.GetProcessModule()
rank, nranks = pm.GetPartitionId(), pm.GetNumberOfLocalPartitions()
ctrl = vtkMultiProcessController.GetGlobalController()
check, failures = checker(prefix="[rank %d] " % rank, timed=False)


if client:
    if not listening(args.port):
        print("ERROR: pvserver does not listen on port %d" % args.port, flush=True)
        server.kill()
        sys.exit(1)
    Connect("localhost", args.port)
    LoadPlugin(args.plugin, remote=True, ns=globals())
    # images from the server without lossy compression (ParaView's default reduces colours)
    GetSettingsProxy("RenderViewSettings").CompressorConfig = "vtkLZ4Compressor 0 0"
    nranks = sm.ActiveConnection.GetNumberOfDataPartitions()  # the server's ranks
    check(nranks == args.server_ranks, "the server runs on %d ranks (%d)"
          % (args.server_ranks, nranks))
LoadPlugin(args.plugin, remote=False, ns=globals())
SIZE = 200
src = gumMeshSource(MeshType=0, TargetNumberOfCells=6000)  # sphere distance, [-1, 1]^3
src.UpdatePipeline()
array = "SphereDistance"
# the range and size of the whole mesh, from rank 0 (which holds it: the source makes piece 0)
info = vtkDoubleArray()
info.SetNumberOfValues(3)
if rank == 0:
    lo, hi = src.PointData[array].GetRange()
    for i, v in enumerate((lo, hi, src.GetDataInformation().GetNumberOfCells())):
        info.SetValue(i, v)
if ctrl is not None and nranks > 1 and not client:
    ctrl.Broadcast(info, 0)
lo, hi, total_cells = info.GetValue(0), info.GetValue(1), int(info.GetValue(2))
data = src
if nranks > 1 and not args.no_redistribute:
    data = RedistributeDataSet(Input=src)
    if args.boundary:
        data.BoundaryMode = args.boundary
    data.UpdatePipeline()

view = new_view(SIZE)
# ParaView 5.11 applies FXAA (the view's UseFXAA, on by default) to the composited image of a
# parallel or client/server render but not to a builtin one: it smears the shell's silhouettes
# by up to 50/255 (measured below with --fxaa). Off, the images agree.
view.UseFXAA = 1 if args.fxaa else 0
disp = Show(data, view)
c, w = lo + 0.45 * (hi - lo), 0.02 * (hi - lo)
COLOURS = [(lo, 0.25, 0.45, 1.0), (c - w, 0.25, 0.45, 1.0), (c, 1.0, 0.9, 0.35),
           (c + w, 1.0, 0.35, 0.1), (hi, 1.0, 0.35, 0.1)]
OPACITY = [(lo, 0.0), (c - w, 0.03), (c, 0.95), (c + w, 0.03), (hi, 0.03)]
disp.SetRepresentationType("gum Volume")
lut, pwf = set_transfer_function(disp, array, COLOURS, OPACITY, 0.08)
disp.gumMode = "Exact per-fragment"
disp.gumTableSize = args.table
disp.gumLengthTableSize = 16
disp.gumLODBudget = 0.0
view.CameraPosition = [3.1, 2.3, 4.2]
view.CameraFocalPoint = [0.0123, 0.0086, 0.0037]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0
view.CameraParallelProjection = 0

if args.stock:
    disp.SetRepresentationType("Volume")
Render(view)
name = (("stock-" if args.stock else "") + ("fxaa-" if args.fxaa else "")
        + ("cs-" if client else "") + ("serial" if args.serial else "np%d" % nranks))
path = os.path.join(args.outdir, "gumVolumeMPI-%s.png" % name)
SaveScreenshot(path, view, ImageResolution=[SIZE, SIZE])  # collective; rank 0 writes

# --- what each rank holds and drew ------------------------------------------------------
gum_sub = disp.SMProxy.GetProperty("gumTableSize").GetParent()
if client:
    # the client sees the server's root rank only: it drew a part, not the whole mesh
    drawn = int(call_on(gum_sub, vtkPVSession.RENDER_SERVER, "GetGumLastDrawnCells")) \
        if not args.stock else 0
    held = data.GetDataInformation().GetNumberOfCells()
    print("client: the server's rank 0 drew %d cells; the ranks hold %d cells in all, the "
          "whole mesh %d" % (drawn, held, total_cells), flush=True)
    if not args.stock:
        check(0 < drawn < total_cells, "the server's rank 0 drew a part of the mesh (%d of %d)"
              % (drawn, total_cells))
    check(held >= total_cells, "the parts hold the whole mesh (%d >= %d)" % (held, total_cells))
else:
    from paraview.modules.vtkRemotingClientServerStream import vtkClientServerStream
    stream = vtkClientServerStream()
    assert stream.StreamFromString("Invoke stream(\nInvoke stream(\nInvoke id(1) GetSIObject "
                                   "uint32(%d)\n) GetVTKObject\n) GetGumLastDrawnCells\n"
                                   % gum_sub.GetGlobalID())
    session = gum_sub.GetSession()
    session.ExecuteStream(vtkPVSession.CLIENT, stream, False)
    reply = session.GetLastResult(vtkPVSession.CLIENT).StreamToString().split()
    drawn = int(reply[1][len("int32("):-1]) if reply[1].startswith("int32(") else -1
    local_cells = data.GetClientSideObject().GetOutputDataObject(0).GetNumberOfCells()
    mine, everyone = vtkIntArray(), vtkIntArray()
    mine.SetNumberOfValues(2)
    mine.SetValue(0, local_cells)
    mine.SetValue(1, drawn)
    everyone.SetNumberOfValues(2 * max(nranks, 1))
    if ctrl is not None and nranks > 1:
        ctrl.AllGather(mine, everyone)
    else:
        everyone.DeepCopy(mine)
    parts = [(everyone.GetValue(2 * r), everyone.GetValue(2 * r + 1))
             for r in range(max(nranks, 1))]
    print("[rank %d] of %d: cells held / drawn per rank %s, whole mesh %d"
          % (rank, nranks, parts, total_cells), flush=True)

if not args.serial and rank == 0:
    if not client:
        check(all(held > 0 and (d > 0 or args.stock) for held, d in parts),
              "every rank holds a part of the mesh and its gum mapper drew cells")
        check(sum(held for held, _ in parts) >= total_cells, "the parts hold the whole mesh "
              "(%d >= %d)" % (sum(h for h, _ in parts), total_cells))
    sys.path.insert(0, os.path.join(os.environ.get("GUM_SOURCE_DIR", "."), "Testing", "Python"))
    import gum_image_metrics as M  # noqa: E402
    serial_path = os.path.join(args.outdir, "gumVolumeMPI-%s%sserial.png"
                               % ("stock-" if args.stock else "", "fxaa-" if args.fxaa else ""))
    if not os.path.exists(serial_path):
        print("FAIL: no serial image %s (run_mpi.sh without --client-server makes it)"
              % serial_path, flush=True)
    serial = M.read_png(serial_path)
    par = M.read_png(path)

    def measure(a, b):
        covered = (a.max(axis=2) > 0) | (b.max(axis=2) > 0)
        d = (a - b)[covered]
        return float(np.sqrt(np.mean(d ** 2))), float(np.abs(a - b).max()), int(covered.sum())

    def equal(a, b):
        r, m, _ = measure(a, b)
        return r <= 0.5 and m <= 4.0

    r, m, n = measure(par, serial)
    print("parallel vs serial: RMS %.3f/255 over %d covered pixels, max %.0f/255; "
          "gum_image_metrics over all pixels: RMS %.3f, max %.0f"
          % (r, n, m, M.rms_error(par, serial), M.max_error(par, serial)), flush=True)
    check(equal(par, serial), "the %d-rank image equals the serial one (RMS %.3f <= 0.5, "
          "max %.0f <= 4)" % (nranks, r, m))
    shifted = np.roll(serial, 1, axis=1)
    check(not equal(shifted, serial), "(negative control) the serial image shifted by one pixel "
          "fails (RMS %.2f, max %.0f)" % measure(shifted, serial)[:2])
    check(not equal(serial[:, ::-1].copy(), serial), "(negative control) mirrored fails")

# --- FXAA on in a distributed render: gum Volume warns once (pvbatch only) ------------------
# the warning is due where the picture is off the serial one: the FXAA render of the ranks is
# compared with the serial image (which FXAA does not change) by the same criterion
if not client and not args.stock and not args.fxaa:
    from pv_test_support import capture_vtk_output  # noqa: E402
    from vtkmodules.vtkCommonCore import vtkLogger  # noqa: E402

    window, restore = capture_vtk_output()
    cutoff = vtkLogger.GetCurrentVerbosityCutoff()
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    view.UseFXAA = 1
    Render(view)
    fxaa_path = os.path.join(args.outdir, "gumVolumeMPI-fxaa-warning-%s.png" % name)
    SaveScreenshot(fxaa_path, view, ImageResolution=[SIZE, SIZE])
    view.CameraPosition = [3.0, 2.4, 4.3]
    Render(view)  # a second frame: no second warning
    view.CameraPosition = [3.1, 2.3, 4.2]
    view.UseFXAA = 0
    vtkLogger.SetStderrVerbosity(cutoff)
    restore()
    warned = window.GetOutput().count("distributed render with the view's FXAA on")
    if args.serial:
        check(warned == 0, "a serial render with FXAA on gives no FXAA warning (%d)" % warned)
    elif rank == 0 and nranks > 1:
        check(warned == 1, "FXAA on in the %d-rank render: gum Volume warned once (%d)"
              % (nranks, warned))
        fx = M.read_png(fxaa_path)
        check(not equal(fx, serial), "the warning is due: with FXAA on the %d-rank image is "
              "off the serial one (RMS %.2f, max %.0f)" % ((nranks,) + measure(fx, serial)[:2]))
    elif rank > 0 and warned:
        check(False, "rank %d warned too (%d): only rank 0 should" % (rank, warned))

# --- the filters on the ranks' parts (pvbatch only) ---------------------------------------
# clean and properties run per rank on their part; convexification and edge collapse need the
# whole mesh: on the distributed parts every rank reports an error and an empty output, on the
# mesh held by rank 0 alone they run (so the error is not raised merely under MPI)
if not args.serial and not client and nranks > 1 and not args.stock:
    from pv_test_support import capture_vtk_output  # noqa: E402

    from vtkmodules.vtkCommonCore import vtkLogger  # noqa: E402

    def run_filter(name, inp):
        # the expected errors go to the captured text only: ParaView's logger would print them
        # to stderr as well, where they read as a test failure
        window, restore = capture_vtk_output()
        cutoff = vtkLogger.GetCurrentVerbosityCutoff()
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
        f = globals()[name](Input=inp)
        f.UpdatePipeline()
        out = f.GetClientSideObject().GetOutputDataObject(0).GetNumberOfCells()
        vtkLogger.SetStderrVerbosity(cutoff)
        restore()
        Delete(f)
        return out, window.GetOutput()

    for name in ("gumCleanTetrahedra", "gumMeshProperties"):
        out, text = run_filter(name, data)
        check(out == local_cells and "ERR" not in text, "%s runs on this rank's part (%d cells "
              "in, %d out)" % (name, local_cells, out))
    for name in ("gumConvexify", "gumEdgeCollapse"):
        out, text = run_filter(name, data)
        check(out == 0 and "needs the whole mesh on one process" in text,
              "%s on the distributed parts: an error naming the cause and an empty output "
              "(%d cells)" % (name, out))
    out, text = run_filter("gumConvexify", src)
    whole = src.GetClientSideObject().GetOutputDataObject(0).GetNumberOfCells()
    check((out > 0) == (whole > 0) and "needs the whole mesh" not in text,
          "gumConvexify on the mesh held by rank 0 alone runs (%d cells in, %d out)"
          % (whole, out))

if client:  # tear down: drop every proxy, close the session, and the server's ranks end
    import gc
    Delete(disp)
    Delete(view)
    if data is not src:
        Delete(data)
    Delete(src)
    del gum_sub, lut, pwf, disp, view, data, src
    session = sm.ActiveConnection.Session
    Disconnect()
    session.CloseSession()
    del session
    gc.collect()
    try:
        server.wait(timeout=60)
    except subprocess.TimeoutExpired:
        server.kill()
        server.wait()
    check(server.returncode == 0, "mpirun pvserver ended cleanly after the client disconnected "
          "(exit code %s)" % server.returncode)
if failures:
    print("ERROR: %d check(s) failed: %s" % (len(failures), failures), flush=True)
elif rank == 0:
    print("OK", flush=True)
# no sys.exit: pvbatch turns SystemExit into an exit without its finalization, which crashes
# (a GLX error serially, a segmentation fault in MPI_Finalize under mpirun)
print("[rank %d] finished" % rank, flush=True)
