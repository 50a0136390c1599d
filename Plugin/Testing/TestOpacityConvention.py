"""'gum Volume' against ParaView's own 'Volume' representation of an unstructured grid: the
opacity convention (gumOpacityMapping) and a render without warnings, in pvbatch:

    pvbatch TestOpacityConvention.py PLUGIN.so OUTDIR

Checks (each shown able to fail inside this test):
 1. ParaView's 'Volume' representation of an unstructured grid renders with "Projected tetra"
    (vtkProjectedTetrahedraMapper) unless the user picks another mapper;
 2. gumOpacityMapping defaults to "Linear attenuation" and reaches both gum mappers of the
    render server (read back there; a second value is read back after a change);
 3. on a smooth opacity ramp (RGB colour map, 8000-cell cube, 160^2, oblique parallel view) gum
    Volume with the default convention shows the volume of ParaView's Volume representation:
    RMS over covered pixels within BOUND of ParaView's screenshot for both gum mappers, while
    "Transmittance" misses the same bound; the table of every pair (ParaView's three
    unstructured mappers x gum's mappers and gum's exact reference renderer under both
    conventions) is printed: it is the measurement quoted in
    Documentation/algorithms/pre-integration.md;
 4. a ParaView-like render (default colour map "Cool to Warm", a diverging map; default
    opacity ramp; ResetCamera's axis-aligned view and two more axis-aligned ones; the cube,
    whose faces are then seen edge-on, and Williams' three-tetrahedron cycle) prints no warning
    through VTK's output window, with either gum mapper; the diverging map's added control
    points are counted in the mapper's statistics instead. Negative control: a request that
    cannot be met (smooth isosurfaces in the Thesis PT mode) is caught by the same capture.
"""
import os
import sys

import numpy as np

from pv_test_support import (call_on, capture_vtk_output, checker, new_view as bare_view,
                             reference_image, screenshot, view_camera, volume_property)

plugin, outdir = sys.argv[1], sys.argv[2]
os.makedirs(outdir, exist_ok=True)
check, failures = checker()

from paraview import servermanager as sm  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from paraview.modules.vtkRemotingCore import vtkPVSession  # noqa: E402

RS = vtkPVSession.RENDER_SERVER
LoadPlugin(plugin, remote=False, ns=globals())
SIZE = 160


def new_view():
    return bare_view(SIZE)


def gum_proxy(disp):
    """The gum representation's proxy (its properties' parent)."""
    return disp.SMProxy.GetProperty("gumOpacityMapping").GetParent()


# ---- 4. a ParaView-like render prints no warning (first: the colour maps are still default) ----
def quiet_render(mesh_type, mapper, cameras):
    """Output-window text of showing mesh `mesh_type` as gum Volume with ParaView's defaults."""
    window, restore = capture_vtk_output()
    try:
        src = gumMeshSource(MeshType=mesh_type, TargetNumberOfCells=3000)
        view = new_view()
        disp = Show(src, view)
        disp.SetRepresentationType("gum Volume")
        src.UpdatePipeline()
        ColorBy(disp, ("POINTS", src.PointData.keys()[0]))
        disp.gumMapper = mapper
        view.ResetCamera()
        Render(view)
        for position, up in cameras:
            view.CameraPosition = position
            view.CameraFocalPoint = [0.0, 0.0, 0.0]
            view.CameraViewUp = up
            view.ResetCamera()
            Render(view)
        added = call_on(gum_proxy(disp), RS, "GetGumLastNumberOfAddedControlPoints")
        Hide(src, view)  # (kept: deleting a view whose mapper lives on crashes at exit)
    finally:
        restore()
    return window.GetOutput(), added


AXES = [([0, 0, 5], [0, 1, 0]), ([5, 0, 0], [0, 1, 0]), ([0, 5, 0], [0, 0, 1])]
for mesh_type, name in ((0, "cube"), (3, "three-tet cycle")):
    for mapper in ("gum pre-integrated", "gum ray cast"):
        text, added = quiet_render(mesh_type, mapper, AXES)
        check(text.strip() == "", "%s, %s, default colour map, axis-aligned views: no output "
              "(got %r)" % (name, mapper, text[:500]))
        if mapper == "gum pre-integrated":
            check(added > 0, "%s: the diverging default map's added control points are counted "
                  "(%d)" % (name, added))


def provoked():
    window, restore = capture_vtk_output()
    try:
        src = gumMeshSource(MeshType=0, TargetNumberOfCells=3000)
        view = new_view()
        disp = Show(src, view)
        disp.SetRepresentationType("gum Volume")
        src.UpdatePipeline()
        lo, hi = src.PointData[src.PointData.keys()[0]].GetRange()
        disp.gumMode = "Thesis PT"
        disp.gumIsoValues = [0.5 * (lo + hi)]
        disp.gumIsoSurfaceShading = "Smooth"
        Render(view)
        Hide(src, view)
    finally:
        restore()
    return window.GetOutput()


check("smooth isosurface shading" in provoked(),
      "(negative control) a warning of the mapper is caught by the capture")

# ---- 1.-3. the opacity convention on a smooth ramp ------------------------------------------
src = gumMeshSource(MeshType=0, TargetNumberOfCells=8000)  # sphere distance, [-1, 1]^3
view = new_view()
disp = Show(src, view)
src.UpdatePipeline()
array = "SphereDistance"
lo, hi = src.PointData[array].GetRange()
disp.SetRepresentationType("Volume")
stock_mapper = disp.SMProxy.GetProperty("SelectMapper").GetElement(0)
check(stock_mapper == "Projected tetra",
      "ParaView's Volume representation of an unstructured grid uses %r" % stock_mapper)
ColorBy(disp, ("POINTS", array))
lut = GetColorTransferFunction(array)
lut.AutomaticRescaleRangeMode = "Never"
lut.ColorSpace = "RGB"
lut.RGBPoints = [lo, 0.1, 0.3, 0.9, hi, 0.9, 0.4, 0.1]
pwf = GetOpacityTransferFunction(array)
pwf.Points = [lo, 0.0, 0.5, 0.0, hi, 0.9, 0.5, 0.0]
UNIT = 2.0
disp.ScalarOpacityUnitDistance = UNIT
view.CameraParallelProjection = 1
view.CameraPosition = [4.0, 2.6, 3.1]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.ResetCamera()


def shot(name):
    return screenshot(view, os.path.join(outdir, "gumOpacity-%s.png" % name.replace(" ", "_")),
                      SIZE)


stock = {}
for m in ("Projected tetra", "Bunyk ray cast", "Z sweep"):
    disp.SelectMapper = m
    stock[m] = shot("ParaView " + m)
disp.SelectMapper = stock_mapper

disp.SetRepresentationType("gum Volume")
sub = gum_proxy(disp)
check(call_on(sub, RS, "GetOpacityMapping") == 1,
      "gumOpacityMapping defaults to Linear attenuation on the server's mapper")
MAPPINGS = (("Linear attenuation", 1), ("Transmittance", 0))
mine = {}
for mapper in ("gum pre-integrated", "gum ray cast"):
    disp.gumMapper = mapper
    for text, value in MAPPINGS:
        disp.gumOpacityMapping = text
        mine[(mapper, text)] = shot("%s %s" % (mapper, text))
        if mapper == "gum ray cast":
            rays = call_on(sub, RS, "GetGumRayCastLastRays")
            check(rays > 0, "the ray caster drew the image (%d rays)" % rays)
        got = [call_on(sub, RS, "GetGumMapperOpacityMapping"),
               call_on(sub, RS, "GetGumRayCastMapperOpacityMapping")]
        check(got == [value, value], "%s: %r reached both server mappers (%s)"
              % (mapper, text, got))
disp.gumOpacityMapping = "Linear attenuation"
disp.gumMapper = "gum pre-integrated"

# gum's exact reference renderer, both conventions, on the fetched mesh and the view's camera
mesh = sm.Fetch(src)
mesh.GetPointData().SetActiveScalars(array)
prop = volume_property([(lo, 0.1, 0.3, 0.9), (hi, 0.9, 0.4, 0.1)], [(lo, 0.0), (hi, 0.9)], UNIT)
cam = view_camera(view)  # parallel, as the view
for text, value in MAPPINGS:
    mine[("reference", text)] = reference_image(mesh, cam, prop, SIZE, opacity_mapping=value)


def covered_rms(a, b):
    """RMS of a - b (1/255) over the pixels either covers."""
    covered = (a.max(axis=2) > 0) | (b.max(axis=2) > 0)
    return float(np.sqrt(((a[covered] - b[covered]) ** 2).mean())) if covered.any() else 0.0


columns = list(mine.keys())
print("RMS over covered pixels (1/255), ParaView's mapper (rows) against gum (columns):")
print("| ParaView 'Volume' mapper | " + " | ".join("%s, %s" % c for c in columns) + " |")
print("|---" * (len(columns) + 1) + "|")
table = {}
for m, image in stock.items():
    row = [covered_rms(mine[c], image) for c in columns]
    table[m] = dict(zip(columns, row))
    print("| %s | " % m + " | ".join("%.2f" % v for v in row) + " |")
print("gum pre-integrated against the reference: LA %.2f, T %.2f" % (
    covered_rms(mine[("gum pre-integrated", "Linear attenuation")],
                mine[("reference", "Linear attenuation")]),
    covered_rms(mine[("gum pre-integrated", "Transmittance")],
                mine[("reference", "Transmittance")])), flush=True)

# Measured (ParaView 5.11, llvmpipe): the default mapper (Projected tetra) against gum's
# pre-integrated mapper 0.29 (LA) / 6.29 (T), ray caster 0.29 / 6.29, reference 0.31 / 6.28;
# Bunyk ray cast and Z sweep against gum LA 1.04 and 0.75. BOUND keeps a margin over every LA
# figure and rejects T by a factor above 3.
BOUND = 2.0
for mapper in ("gum pre-integrated", "gum ray cast"):
    la = table[stock_mapper][(mapper, "Linear attenuation")]
    tr = table[stock_mapper][(mapper, "Transmittance")]
    check(la <= BOUND, "%s, default convention: %.2f/255 RMS from ParaView's Volume (<= %.1f)"
          % (mapper, la, BOUND))
    check(tr > BOUND, "(negative control) %s, Transmittance: %.2f/255 misses the bound"
          % (mapper, tr))

if failures:
    print("FAILED: %d check(s)" % len(failures))
    sys.exit(1)
print("OK")
