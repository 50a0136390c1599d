"""'gum Volume' on several MPI ranks of pvbatch, against the serial image.

    pvbatch TestVolumeMPI.py PLUGIN.so OUTDIR --serial          writes gumVolumeMPI-serial.png
    mpirun -np 2 pvbatch --symmetric TestVolumeMPI.py PLUGIN.so OUTDIR
                                                                writes gumVolumeMPI-np2.png and
                                                                compares it with the serial image

run_mpi.sh runs both. The mesh comes from gumMeshSource (which produces the whole mesh as piece
0) and goes through ParaView's RedistributeDataSet filter, so every rank holds a part; each
rank's gum mapper renders its part and ParaView composites the images in visibility order
(the view's ordered compositing, which vtkUnstructuredGridVolumeRepresentation requests).

Checks on the parallel run (each shown able to fail inside this test):
 1. every rank holds a non-empty part of the mesh and its gum mapper drew cells, and the parts
    add up to the whole mesh;
 2. the composited image equals the serial one: RMS <= 0.5/255 over the pixels covered in either
    image (edge pixels counted) and max <= 4/255; the serial image shifted by one pixel and
    mirrored must fail the same criterion.

Options for the measurements in Documentation/algorithms/projected-tetrahedra.md ("Parallel
(MPI)"): --no-redistribute, --boundary MODE, --table N, --stock. Check 2 does not hold yet on
ParaView 5.11 (RMS 1.84/255, max 44), so the ctest running this is registered DISABLED.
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
ap.add_argument("--stock", action="store_true",
                help="ParaView's stock 'Volume' (VTK's projected tetra) instead, for comparison")
args = ap.parse_args()
os.makedirs(args.outdir, exist_ok=True)

import numpy as np  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from paraview.modules.vtkRemotingCore import vtkProcessModule  # noqa: E402

from vtkmodules.vtkParallelCore import vtkMultiProcessController  # noqa: E402
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray  # noqa: E402

pm = vtkProcessModule.GetProcessModule()
rank, nranks = pm.GetPartitionId(), pm.GetNumberOfLocalPartitions()
ctrl = vtkMultiProcessController.GetGlobalController()
failures = []


def check(cond, msg):
    print(("PASS: " if cond else "FAIL: ") + "[rank %d] " % rank + msg, flush=True)
    if not cond:
        failures.append(msg)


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
if ctrl is not None and nranks > 1:
    ctrl.Broadcast(info, 0)
lo, hi, total_cells = info.GetValue(0), info.GetValue(1), int(info.GetValue(2))
data = src
if nranks > 1 and not args.no_redistribute:
    data = RedistributeDataSet(Input=src)
    if args.boundary:
        data.BoundaryMode = args.boundary
    data.UpdatePipeline()

view = CreateView("RenderView")
view.ViewSize = [SIZE, SIZE]
view.OrientationAxesVisibility = 0
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.Background = [0.0, 0.0, 0.0]
disp = Show(data, view)
c, w = lo + 0.45 * (hi - lo), 0.02 * (hi - lo)
COLOURS = [(lo, 0.25, 0.45, 1.0), (c - w, 0.25, 0.45, 1.0), (c, 1.0, 0.9, 0.35),
           (c + w, 1.0, 0.35, 0.1), (hi, 1.0, 0.35, 0.1)]
OPACITY = [(lo, 0.0), (c - w, 0.03), (c, 0.95), (c + w, 0.03), (hi, 0.03)]
disp.SetRepresentationType("gum Volume")
ColorBy(disp, ("POINTS", array))
lut = GetColorTransferFunction(array)
lut.AutomaticRescaleRangeMode = "Never"
lut.ColorSpace = "RGB"
lut.Discretize = 0
lut.RGBPoints = [v for p in COLOURS for v in p]
pwf = GetOpacityTransferFunction(array)
pwf.Points = [v for x, o in OPACITY for v in (x, o, 0.5, 0.0)]
disp.ScalarOpacityUnitDistance = 0.08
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
name = ("stock-" if args.stock else "") + ("serial" if args.serial else "np%d" % nranks)
path = os.path.join(args.outdir, "gumVolumeMPI-%s.png" % name)
SaveScreenshot(path, view, ImageResolution=[SIZE, SIZE])  # collective; rank 0 writes

# --- what each rank holds and drew ------------------------------------------------------
from paraview.modules.vtkRemotingClientServerStream import vtkClientServerStream  # noqa: E402
from paraview.modules.vtkRemotingCore import vtkPVSession  # noqa: E402
gum_sub = disp.SMProxy.GetProperty("gumTableSize").GetParent()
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
parts = [(everyone.GetValue(2 * r), everyone.GetValue(2 * r + 1)) for r in range(max(nranks, 1))]
print("[rank %d] of %d: cells held / drawn per rank %s, whole mesh %d"
      % (rank, nranks, parts, total_cells), flush=True)

if not args.serial and rank == 0:
    check(all(held > 0 and (d > 0 or args.stock) for held, d in parts),
          "every rank holds a part of the mesh and its gum mapper drew cells")
    check(sum(held for held, _ in parts) >= total_cells,
          "the parts hold the whole mesh (%d >= %d)" % (sum(h for h, _ in parts), total_cells))
    sys.path.insert(0, os.path.join(os.environ.get("GUM_SOURCE_DIR", "."), "Testing", "Python"))
    import gum_image_metrics as M  # noqa: E402
    serial = M.read_png(os.path.join(args.outdir, "gumVolumeMPI-%sserial.png"
                                    % ("stock-" if args.stock else "")))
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

if failures:
    print("ERROR: %d check(s) failed: %s" % (len(failures), failures))
    sys.exit(1)
if rank == 0:
    print("OK")
