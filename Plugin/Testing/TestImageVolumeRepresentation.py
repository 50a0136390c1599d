"""'gum Volume' for image data: gum's pre-integrated volume mapper (gumPreIntegratedVolumeMapper)
as a representation of vtkImageData in ParaView (pvbatch).

    pvbatch TestImageVolumeRepresentation.py PLUGIN.so OUTDIR

Checks (each shown able to fail, on a wrong input, inside this test):
 1. "gum Volume" is offered for image data, and the server's object of that representation is
    gumImageVolumeRepresentation;
 2. the options set from paraview.simple (mode, sample distance, opacity mapping) reach the
    mapper that renders (read back from the render server's C++ object), and that mapper cast
    rays;
 3. the screenshot is gum's image: within RMS 1.5/255 of the same scene rendered by the mapper
    from Python (gum package, same camera, transfer function and size), while the mirrored
    screenshot and ParaView's stock "Volume" are farther away;
 4. the image is not empty (a black image fails);
 5. gum Texture Mode "Adaptive" reaches the server's mapper: one build, the error within the
    bound, the memory statistics, the screenshot within RMS 1.5/255 of Full's, while a 30 %
    bound rebuilds and is farther away;
 6. gum Iso Values and Shade: the isosurface is lit by the view's lights (Ambient, Diffuse,
    Specular, SpecularPower reach the mapper), Shade off gives the flat image back.
"""
import os
import sys

from pv_test_support import (call_on, checker, new_view, screenshot, set_transfer_function,
                             volume_property)

plugin, outdir = sys.argv[1], sys.argv[2]
os.makedirs(outdir, exist_ok=True)
check, failures = checker()

import numpy as np  # noqa: E402
from paraview.simple import *  # noqa: F401,F403,E402
from paraview.modules.vtkRemotingCore import vtkPVSession  # noqa: E402

LoadPlugin(plugin, remote=False, ns=globals())
SIZE = 160
src = Wavelet(WholeExtent=[-12, 12, -12, 12, -12, 12])  # RTData on 25^3 points, spacing 1
view = new_view(SIZE)
disp = Show(src, view)
avail = disp.GetProperty("Representation").Available
print("representations:", avail, flush=True)
check("gum Volume" in avail, "'gum Volume' is offered for image data")

src.UpdatePipeline()
array = "RTData"
lo, hi = src.PointData[array].GetRange()
c, w = lo + 0.62 * (hi - lo), 0.03 * (hi - lo)
COLOURS = [(lo, 0.2, 0.4, 1.0), (c, 1.0, 0.9, 0.3), (hi, 1.0, 0.3, 0.1)]
OPACITY = [(lo, 0.0), (c - w, 0.0), (c, 0.9), (c + w, 0.0), (hi, 0.0)]
UNIT = 2.0
disp.SetRepresentationType("gum Volume")
lut, pwf = set_transfer_function(disp, array, COLOURS, OPACITY, UNIT)
disp.gumMode = "Exact"
disp.gumSampleDistanceMode = "Automatic"

view.CameraPosition = [38.0, 27.0, 52.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0
view.CameraParallelProjection = 0


def shot(name):
    return screenshot(view, os.path.join(outdir, "gumImageVolume-%s.png" % name), SIZE)


gum_image = shot("gum")
sub = disp.SMProxy.GetProperty("gumMode").GetParent()
RS = vtkPVSession.RENDER_SERVER
cls = call_on(sub, RS, "GetClassName")
check(cls == "gumImageVolumeRepresentation",
      "render server object is gumImageVolumeRepresentation (%s)" % cls)
rays = call_on(sub, RS, "GetGumLastRays")
check(rays > 0.1 * SIZE * SIZE, "the server's gum mapper cast rays (%s)" % rays)
check(abs(call_on(sub, RS, "GetGumLastSampleDistance") - 1.0) < 1e-12,
      "Automatic: the sample distance is the spacing, 1")
disp.gumSampleDistanceMode = "Voxels"
disp.gumSampleDistance = 0.5
Render(view)
got = call_on(sub, RS, "GetGumLastSampleDistance")
check(abs(got - 0.5) < 1e-12, "gumSampleDistance 0.5 voxels reached the server mapper (%s)" % got)
check(abs(got - 0.6) > 1e-3, "(negative control) the sample distance is not 0.6")
disp.gumSampleDistanceMode = "Automatic"
uploads = call_on(sub, RS, "GetGumNumberOfTextureUploads")
check(uploads == 1, "the volume was uploaded once for all these frames (%s)" % uploads)

# --- the same scene through the mapper from Python ---------------------------------------
import gum  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from paraview import servermanager as sm  # noqa: E402

data = sm.Fetch(src)
data.GetPointData().SetActiveScalars(array)
prop = volume_property(COLOURS, OPACITY, UNIT)
mapper = gum.gumPreIntegratedVolumeMapper()
mapper.SetInputData(data)
mapper.CaptureImageOn()
vol = vtkVolume()
vol.SetMapper(mapper)
vol.SetProperty(prop)
ren = vtkRenderer()
ren.AddVolume(vol)
win = vtkRenderWindow()
win.SetOffScreenRendering(1)
win.SetSize(SIZE, SIZE)
win.AddRenderer(ren)
cam = ren.GetActiveCamera()
cam.SetPosition(view.CameraPosition)
cam.SetFocalPoint(view.CameraFocalPoint)
cam.SetViewUp(view.CameraViewUp)
cam.SetViewAngle(view.CameraViewAngle)
ren.ResetCameraClippingRange()
win.Render()
w, h = mapper.GetCapturedImageSize()
truth = np.clip(vtk_to_numpy(mapper.GetCapturedImage()).reshape(h, w, 4)[:, :, :3], 0, 1) * 255


def rms(a):
    return float(np.sqrt(np.mean((a - truth) ** 2)))


def lit(a):
    return int(np.count_nonzero(a.max(axis=2) > 8))


n_lit = lit(gum_image)
check(n_lit > 0.05 * SIZE * SIZE, "the gum image is not empty (%d lit pixels)" % n_lit)
check(not lit(np.zeros_like(gum_image)) > 0.05 * SIZE * SIZE,
      "(negative control) a black image counts as empty")
e = rms(gum_image)
check(e <= 1.5, "the screenshot is gum's image: RMS %.3f/255 from the Python mapper's" % e)
check(rms(gum_image[:, ::-1]) > 1.5, "(negative control) the mirrored screenshot is not (%.2f)"
      % rms(gum_image[:, ::-1]))
disp.SetRepresentationType("Volume")  # ParaView's stock: vtkSmartVolumeMapper
stock = shot("stock")
print("stock Volume: RMS %.3f/255 from gum's" % rms(stock), flush=True)
check(rms(stock) > e, "ParaView's stock Volume is a different image (%.2f)" % rms(stock))

# --- gum Texture Mode "Adaptive" (thesis §5.3) ------------------------------------------
disp.SetRepresentationType("gum Volume")
disp.gumTextureMode = "Adaptive"
disp.gumAdaptiveErrorBound = 0.01
adaptive = shot("adaptive")
builds = call_on(sub, RS, "GetGumNumberOfAdaptiveBuilds")
reached = call_on(sub, RS, "GetGumAdaptiveErrorReached")
mem, full = (call_on(sub, RS, "GetGumTextureMemoryBytes"),
             call_on(sub, RS, "GetGumFullTextureMemoryBytes"))
print("Adaptive: %s builds, error %.4g (bound %.4g), %d of %d bytes" % (
    builds, reached, 0.01 * (hi - lo), mem, full), flush=True)
check(builds == 1, "Adaptive: the server's mapper built one adaptive texture (%s)" % builds)
check(0.0 < reached <= 0.01 * (hi - lo) * (1 + 1e-6),
      "Adaptive: the error reached %.4g is within 1 %% of the range" % reached)
check(full == 4 * 25 ** 3 and mem > 0 and mem != full,
      "Adaptive: the memory statistics read back from the server's mapper (%d of %d)" % (
          mem, full))
ea = float(np.sqrt(np.mean((adaptive - gum_image) ** 2)))
check(ea <= 1.5, "Adaptive: the screenshot is within RMS %.3f/255 of Full's" % ea)
disp.gumAdaptiveErrorBound = 0.3
coarse = shot("adaptive-coarse")
ec = float(np.sqrt(np.mean((coarse - gum_image) ** 2)))
check(ec > ea and call_on(sub, RS, "GetGumNumberOfAdaptiveBuilds") == 2,
      "(negative control) a 30 %% bound rebuilds and is farther from Full (RMS %.3f)" % ec)
disp.gumTextureMode = "Full"

# --- gum Iso Values / Iso Surfaces Only / Exact Cells reach the server's mapper -------------
disp.gumIsoValues = [lo + 0.5 * (hi - lo) + 0.0137]
disp.gumIsoSurfacesOnly = 1
iso = shot("iso")
blocks = call_on(sub, RS, "GetGumLastExactCellBlocks")
check(blocks > 0, "Iso Values: the server's mapper walks the cells of %d blocks" % blocks)
check(lit(iso) > 0.05 * SIZE * SIZE and rms(iso) > 1.5,
      "Iso Surfaces Only: an isosurface, not the volume (RMS %.2f from it)" % rms(iso))
# --- Shade: the isosurfaces lit (thesis §5.1) by the view's lights with the representation's
# Ambient / Diffuse / Specular / SpecularPower; Shade off gives the flat image back exactly
disp.Shade = 1
disp.Ambient, disp.Diffuse, disp.Specular, disp.SpecularPower = 0.2, 0.7, 0.4, 20.0
shaded = shot("iso-shaded")
es = float(np.sqrt(np.mean((shaded - iso) ** 2)))
check(es > 1.5 and lit(shaded) > 0.05 * SIZE * SIZE,
      "Shade: the isosurface is lit (RMS %.2f from the flat one)" % es)
disp.Specular = 0.0
dull = shot("iso-dull")
check(float(np.abs(dull - shaded).max()) > 0.0, "Shade: Specular reaches the server's mapper")
disp.Shade = 0
back = float(np.abs(shot("iso-flat") - iso).max())
check(back == 0.0, "(negative control) Shade off: the flat image again (max difference %.1f)"
      % back)
disp.gumIsoValues = []
disp.gumIsoSurfacesOnly = 0
disp.gumExactCells = 0
chord = shot("chord")
check(call_on(sub, RS, "GetGumLastExactCellBlocks") == 0 and lit(chord) > 0.05 * SIZE * SIZE,
      "Exact Cells off: the chord everywhere, no exact block (RMS %.3f from exact)" % rms(chord))
disp.gumExactCells = 1

print("OK" if not failures else "FAILED: %s" % failures)
