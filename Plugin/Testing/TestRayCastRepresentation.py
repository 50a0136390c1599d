"""'gum Volume' with the mapper "gum ray cast" (gumTetrahedralRayCastMapper, thesis §3.3) in
pvbatch:

    pvbatch TestRayCastRepresentation.py PLUGIN.so OUTDIR

Checks (each shown able to fail inside this test):
 1. "gum ray cast" is offered by the representation's mapper choice (gumMapper, the gum
    representation's SelectMapper), and selecting it makes the
    render server's representation render with the ray caster (rays counted there; with the
    default mapper the count stays 0);
 2. the table sizes set from paraview.simple reach the ray caster;
 3. on the heat sink (non-convex: rays leave and re-enter) the screenshot matches gum's exact
    reference renderer within RMS 2/255, and the same image mirrored fails that criterion.
"""
import os
import sys

import numpy as np

from pv_test_support import (call_on as call_on_proxy, checker, new_view,
                             reference_image, screenshot, set_transfer_function, view_camera,
                             volume_property)

plugin, outdir = sys.argv[1], sys.argv[2]
os.makedirs(outdir, exist_ok=True)
check, failures = checker()

from paraview import servermanager as sm  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from paraview.modules.vtkRemotingCore import vtkPVSession  # noqa: E402

LoadPlugin(plugin, remote=False, ns=globals())
SIZE = 160
src = gumMeshSource(MeshType=2, TargetNumberOfCells=5000)  # heat sink, [0,4]x[0,4]x[0,3]
view = new_view(SIZE)
disp = Show(src, view)
src.UpdatePipeline()
array = src.PointData.keys()[0]
lo, hi = src.PointData[array].GetRange()
COLOURS = [(lo, 0.2, 0.4, 1.0), (0.5 * (lo + hi), 1.0, 0.9, 0.3), (hi, 1.0, 0.3, 0.1)]
OPACITY = [(lo, 0.0), (0.5 * (lo + hi), 0.3), (hi, 0.6)]
UNIT = 2.0
disp.SetRepresentationType("gum Volume")
lut, pwf = set_transfer_function(disp, array, COLOURS, OPACITY, UNIT)
check("gum ray cast" in disp.GetProperty("gumMapper").Available,
      "'gum ray cast' is offered by the gum Volume mapper choice (%s)"
      % disp.GetProperty("gumMapper").Available)
view.CameraPosition = [9.0, 7.5, 11.0]
view.CameraFocalPoint = [2.0, 2.0, 1.5]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0
view.CameraParallelProjection = 0

sub = disp.SMProxy.GetProperty("gumTableSize").GetParent()


def call_on(method):
    return call_on_proxy(sub, vtkPVSession.RENDER_SERVER, method)


def shot(name):
    return screenshot(view, os.path.join(outdir, "gumRayCast-%s.png" % name), SIZE)


shot("default")
check(call_on("GetGumRayCastLastRays") == 0, "with the default mapper the ray caster is idle")
disp.gumMapper = "gum ray cast"
disp.gumTableSize = 128
disp.gumLengthTableSize = 64
image = shot("raycast")
rays = call_on("GetGumRayCastLastRays")
check(rays > 0.2 * SIZE * SIZE, "the server's ray caster cast the rays (%s)" % rays)

mesh = sm.Fetch(src)
mesh.GetPointData().SetActiveScalars(array)
truth = reference_image(mesh, view_camera(view), volume_property(COLOURS, OPACITY, UNIT), SIZE)


def rms(a):
    return float(np.sqrt(np.mean((a - truth) ** 2)))


print("RMS of the screenshot against the exact reference: %.3f/255" % rms(image), flush=True)
check(image.std() > 5.0, "the image is not blank")
check(rms(image) <= 2.0, "the ray-cast screenshot matches the reference (RMS %.3f)" % rms(image))
check(rms(image[:, ::-1].copy()) > 2.0, "(negative control) mirrored it does not (RMS %.3f)"
      % rms(image[:, ::-1].copy()))

# an isovalue (gumIsoValues) reaches the ray caster: a flat isosurface changes the screenshot
disp.gumIsoValues = [0.5 * (OPACITY[0][0] + OPACITY[-1][0])]
iso = shot("raycast-iso")
change = float(np.sqrt(np.mean((iso - image) ** 2)))
print("an isovalue in the ray caster changes the screenshot by RMS %.2f/255" % change, flush=True)
check(change > 2.0, "the isovalue reaches the ray caster (RMS change %.2f)" % change)
disp.gumIsoValues = []

# back to the default mapper before the teardown: gumOpenGLPreIntegratedProjectedTetrahedraMapper
# keeps a raw pointer to its window and crashes in its destructor when it is not the active
# mapper at the window's end (it then misses ReleaseGraphicsResources); the ray caster holds its
# window weakly and is left inactive here on purpose
disp.gumMapper = "gum pre-integrated"
Render(view)
check(call_on("GetGumLastDrawnCells") > 0, "the default mapper draws again")
del mesh, sub, lut, pwf
Delete(disp)
Delete(view)
Delete(src)
del disp, view, src
if failures:
    print("ERROR: %d check(s) failed: %s" % (len(failures), failures))
    sys.exit(1)
print("OK")
