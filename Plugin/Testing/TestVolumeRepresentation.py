"""'gum Volume': gum's pre-integrated projected tetrahedra mapper as a representation of
unstructured grids in ParaView, in pvbatch (builtin session) or in pvpython connected to a
pvserver (client/server; run in a private network namespace, see run_netns.sh).

    pvbatch  TestVolumeRepresentation.py PLUGIN.so OUTDIR
    pvpython TestVolumeRepresentation.py PLUGIN.so OUTDIR --pvserver PVSERVER --port N
    paraview --script=RunInParaViewGUI.py  (inside the GUI, with --gui; see that file)

Checks (each shown able to fail, on a wrong input, inside this test):
 1. "gum Volume" is offered for an unstructured grid, and the server's object of that
    representation is gumUnstructuredGridVolumeRepresentation whose active mapper is gum's;
 2. the options set from paraview.simple (mode, table sizes, isovalues, LOD budget) reach the
    mapper that renders (read back from the render server's C++ object), and that mapper drew
    the cells; in client/server mode the client's copy drew nothing (the image is the server's);
 3. the image is not empty (lit pixels; a black image fails);
 4. on a transfer function with a narrow opacity peak it matches gum's exact reference renderer
    (ray walking on the client, from the fetched mesh and the view's camera) within RMS 5/255,
    while ParaView's stock "Volume" (VTK's projected tetra) misses by at least 5 times as much
    (the same criterion applied to the stock image, and to the gum image mirrored, must fail).
"""
import argparse
import os
import subprocess
import sys
import time

from pv_test_support import (call_on as call_on_proxy, checker, listening, new_view,
                             reference_image, screenshot, set_transfer_function, view_camera,
                             volume_property)

ap = argparse.ArgumentParser()
ap.add_argument("plugin")
ap.add_argument("outdir")
ap.add_argument("--pvserver")
ap.add_argument("--port", type=int, default=11112)
ap.add_argument("--gui", action="store_true",
                help="run inside the ParaView GUI (builtin session; see RunInParaViewGUI.py)")
args = ap.parse_args()
os.makedirs(args.outdir, exist_ok=True)
remote = args.pvserver is not None
tag = "cs" if remote else ("gui" if args.gui else "builtin")

check, failures = checker()

server = None
if remote:
    server_log = open(os.path.join(args.outdir, "gumVolume-pvserver.log"), "w")
    server = subprocess.Popen([args.pvserver, "--server-port=%d" % args.port,
                               "--force-offscreen-rendering"],
                              stdout=server_log, stderr=subprocess.STDOUT)

try:
    import numpy as np
    from paraview import servermanager as sm
    from paraview.simple import *  # noqa: F401,F403
    from paraview.modules.vtkRemotingCore import vtkPVSession

    if remote:
        # connect only once the server listens: a refused first try logs errors
        for _ in range(600):
            if listening(args.port) or server.poll() is not None:
                break
            time.sleep(0.1)
        if not listening(args.port):
            print("FAIL: pvserver does not listen on port %d" % args.port)
            sys.exit(1)
        Connect("localhost", args.port)
        check(sm.ActiveConnection.IsRemote(), "the client is connected to a remote server")
        LoadPlugin(args.plugin, remote=True, ns=globals())
        # images from the server without lossy compression (ParaView's default reduces colours)
        GetSettingsProxy("RenderViewSettings").CompressorConfig = "vtkLZ4Compressor 0 0"
    LoadPlugin(args.plugin, remote=False, ns=globals())

    SIZE = 200
    src = gumMeshSource(MeshType=0, TargetNumberOfCells=6000)  # sphere distance, [-1, 1]^3
    view = new_view(SIZE, gui=args.gui)
    try:
        view.EnableRenderOnInteraction = 0
    except AttributeError:
        pass
    disp = Show(src, view)
    avail = disp.GetProperty("Representation").Available
    print("representations:", avail, flush=True)
    check("gum Volume" in avail, "'gum Volume' is offered for an unstructured grid")

    # the transfer function: a faint haze and a narrow, nearly opaque shell at 45 % of the range
    src.UpdatePipeline()
    array = "SphereDistance"
    lo, hi = src.PointData[array].GetRange()
    c, w = lo + 0.45 * (hi - lo), 0.02 * (hi - lo)
    COLOURS = [(lo, 0.25, 0.45, 1.0), (c - w, 0.25, 0.45, 1.0), (c, 1.0, 0.9, 0.35),
               (c + w, 1.0, 0.35, 0.1), (hi, 1.0, 0.35, 0.1)]
    OPACITY = [(lo, 0.0), (c - w, 0.03), (c, 0.95), (c + w, 0.03), (hi, 0.03)]
    UNIT = 0.08
    disp.SetRepresentationType("gum Volume")
    lut, pwf = set_transfer_function(disp, array, COLOURS, OPACITY, UNIT)
    disp.gumMode = "Exact per-fragment"
    disp.gumTableSize = 64
    disp.gumLengthTableSize = 16
    disp.gumIsoValues = []
    disp.gumLODBudget = 0.0

    view.CameraPosition = [3.1, 2.3, 4.2]
    view.CameraFocalPoint = [0.0123, 0.0086, 0.0037]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30.0
    view.CameraParallelProjection = 0

    def shot(name):
        path = os.path.join(args.outdir, "gumVolume-%s-%s.png" % (tag, name))
        a = screenshot(view, path, SIZE)
        print("screenshot", path, flush=True)
        return a

    gum_image = shot("gum")

    # --- the C++ objects that rendered ------------------------------------------------
    gum_sub = disp.SMProxy.GetProperty("gumTableSize").GetParent()

    def call_on(location, method):
        return call_on_proxy(gum_sub, location, method)

    RS = vtkPVSession.RENDER_SERVER
    cls = call_on(RS, "GetClassName")
    check(cls == "gumUnstructuredGridVolumeRepresentation",
          "render server object is gumUnstructuredGridVolumeRepresentation (%s)" % cls)
    for getter, want in (("GetMode", 0), ("GetTableSize", 64), ("GetLengthTableSize", 16),
                         ("GetNumberOfIsoValues", 0)):
        got = call_on(RS, getter)
        check(got == want, "server mapper %s() == %s (got %s)" % (getter, want, got))
    drawn = call_on(RS, "GetGumLastDrawnCells")
    check(drawn > 0, "the server's gum mapper drew cells (%s)" % drawn)
    if remote:
        client_drawn = call_on(vtkPVSession.CLIENT, "GetGumLastDrawnCells")
        check(client_drawn == 0, "the client's copy drew nothing: the image is the server's (%s)"
              % client_drawn)
    # an option change from paraview.simple reaches the rendering mapper
    check(call_on(RS, "GetIsoSurfaceShading") == 0, "isosurface shading is flat by default")
    disp.gumMode = "Fast 2D"
    disp.gumIsoValues = [lo + 0.7 * (hi - lo)]
    disp.gumIsoSurfaceShading = "Smooth"
    Render(view)
    check(call_on(RS, "GetMode") == 2, "gumMode = 'Fast 2D' reached the server mapper")
    check(call_on(RS, "GetNumberOfIsoValues") == 1, "one isovalue reached the server mapper")
    check(call_on(RS, "GetIsoSurfaceShading") == 1,
          "gumIsoSurfaceShading = 'Smooth' reached the server mapper")
    disp.gumMode = "Exact per-fragment"
    disp.gumIsoValues = []
    disp.gumIsoSurfaceShading = "Flat"
    # a wrong expectation must fail: the server mapper's table size is not 65
    check(call_on(RS, "GetTableSize") != 65, "(negative control) table size is not 65")

    # --- the image: not empty, and closer to the exact reference than VTK's PT ---------
    def lit(a):
        return int(np.count_nonzero(a.max(axis=2) > 8))

    n_lit = lit(gum_image)
    check(n_lit > 0.15 * SIZE * SIZE, "the gum image is not empty (%d lit pixels)" % n_lit)
    check(not lit(np.zeros_like(gum_image)) > 0.15 * SIZE * SIZE,
          "(negative control) a black image counts as empty")

    disp.SetRepresentationType("Volume")  # ParaView's stock: VTK's projected tetrahedra
    stock_image = shot("stock")
    disp.SetRepresentationType("gum Volume")

    mesh = sm.Fetch(src)
    mesh.GetPointData().SetActiveScalars(array)
    truth = reference_image(mesh, view_camera(view), volume_property(COLOURS, OPACITY, UNIT),
                            SIZE)

    def rms(a):
        return float(np.sqrt(np.mean((a - truth) ** 2)))

    def accurate(a, other):
        """The criterion: within RMS 5/255 of the reference (small tables keep the test fast;
        gum's own accuracy tests use full-size ones), and at least 5x closer to it than
        `other`."""
        return rms(a) <= 5.0 and 5.0 * rms(a) <= rms(other)

    print("RMS against the exact reference: gum %.2f/255, VTK projected tetra %.2f/255"
          % (rms(gum_image), rms(stock_image)), flush=True)
    check(accurate(gum_image, stock_image),
          "gum's image matches the exact reference (RMS %.2f) at least 5x better than VTK's "
          "projected tetra (RMS %.2f)" % (rms(gum_image), rms(stock_image)))
    check(not accurate(stock_image, gum_image),
          "(negative control) VTK's projected tetra image fails the same criterion")
    check(not accurate(gum_image[:, ::-1].copy(), stock_image),
          "(negative control) the gum image mirrored fails the criterion")

    # tear down: drop every proxy and VTK reference, then close the connection
    del mesh, gum_sub, lut, pwf
    Delete(disp)
    Delete(view)
    Delete(src)
    del disp, view, src
    if remote:
        session = sm.ActiveConnection.Session
        Disconnect()
        session.CloseSession()
        del session
        import gc
        gc.collect()
        server.wait(timeout=30)
finally:
    if server is not None and server.poll() is None:
        server.terminate()
        try:
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()

if failures:
    print("ERROR: %d check(s) failed: %s" % (len(failures), failures))
    sys.exit(1)
print("OK")
