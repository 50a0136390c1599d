"""pvbatch: the gum plugin's "gum Visibility Sort" filter sorts on the server for a camera
given by properties; its arrays and field data reach the client. The representation
"Volume (gum exact sort)" renders an unstructured grid with VTK's vtkProjectedTetrahedraMapper
driven by gumVisibilitySort: every cell reaches the mapper, the sort runs once per viewpoint (an
unchanged camera re-renders without sorting), a transparent scalar range skips cells.
usage: pvbatch TestSortingPlugin.py PLUGIN.so   (PYTHONPATH with the gum package)"""
import sys

from paraview import servermanager as sm
from paraview.simple import *  # noqa: F401,F403

LoadPlugin(sys.argv[1], remote=False, ns=globals())
import gum  # noqa: E402,F401  (Python classes for the objects read back below)
if "gumVisibilitySortFilter" not in globals():
    print("FAIL: gumVisibilitySortFilter is not available in paraview.simple")
    sys.exit(1)


def field(proxy, name):
    return proxy.GetDataInformation().DataInformation.GetFieldDataInformation() \
        .GetArrayInformation(name).GetComponentRange(0)[0]


cycle = gumMeshSource(MeshType=3)
sort = gumVisibilitySortFilter(Input=cycle, CameraPosition=[0, 0, 8],
                               CameraFocalPoint=[0, 0, 0.5], ParallelProjection=1)
sort.UpdatePipeline()
assert field(sort, "gumNumberOfCycles") == 1, field(sort, "gumNumberOfCycles")
assert field(sort, "gumLargestCycle") == 3

heat = gumMeshSource(MeshType=2, TargetNumberOfCells=4000)
heat.UpdatePipeline()
n = heat.GetDataInformation().GetNumberOfCells()
for method in range(6):
    s = gumVisibilitySortFilter(Input=heat, Method=method, CameraPosition=[9, -6, 7],
                                CameraFocalPoint=[2, 2, 1])
    s.UpdatePipeline()
    assert s.GetDataInformation().GetNumberOfCells() == n, method
    assert "gumSortRank" in s.CellData.keys()
    assert "gumClusterId" in s.CellData.keys()
ug = sm.Fetch(s)
ids = ug.GetCellData().GetArray("gumOriginalCellId")
assert sorted(ids.GetValue(i) for i in range(n)) == list(range(n))

# ---- the representation ----------------------------------------------------------------------
TYPE = "Volume (gum exact sort)"


def info(display, name):
    display.UpdatePropertyInformation()
    return display.GetProperty(name).GetData()


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def grab(view):
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    from vtkmodules.util.numpy_support import vtk_to_numpy
    view.StillRender()
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(view.GetRenderWindow())
    w2i.ReadFrontBufferOff()
    w2i.Update()
    return vtk_to_numpy(w2i.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)


sink = gumMeshSource(MeshType=2, TargetNumberOfCells=3000)  # heat sink: non-convex
sink.UpdatePipeline()
n = sink.GetDataInformation().GetNumberOfCells()
view = CreateView("RenderView")
view.ViewSize = [200, 200]
view.OrientationAxesVisibility = 0
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.Background = [1.0, 1.0, 1.0]
display = Show(sink, view)
available = display.GetProperty("Representation").Available
if TYPE not in available:
    fail("%r is not offered: %s" % (TYPE, available))
display.SetRepresentationType(TYPE)
ColorBy(display, ("POINTS", "Temperature"))
display.RescaleTransferFunctionToDataRange(True, False)
opacity = GetOpacityTransferFunction("Temperature")
low, high = sink.PointData["Temperature"].GetRange()
opacity.Points = [low, 0.3, 0.5, 0.0, high, 0.3, 0.5, 0.0]  # nowhere fully transparent
ResetCamera(view)
view.CameraPosition = [9.0, -6.0, 7.0]
Render(view)

# the active mapper is VTK's projected tetrahedra mapper with gum's sort
rep = display.GetClientSideObject().GetActiveRepresentation()
mapper = rep.GetActiveVolumeMapper()
if "ProjectedTetrahedraMapper" not in mapper.GetClassName():
    fail("active mapper is %s" % mapper.GetClassName())
if mapper.GetVisibilitySort().GetClassName() != "gumVisibilitySort":
    fail("the mapper sorts with %s" % mapper.GetVisibilitySort().GetClassName())

sorts = info(display, "GumNumberOfSorts")
traversals = info(display, "GumNumberOfTraversals")
returned = info(display, "GumNumberOfCellsReturned")
if sorts < 1 or traversals < 1:
    fail("no sort ran (sorts %s, traversals %s)" % (sorts, traversals))
if returned != n:
    fail("the mapper got %s of %s cells" % (returned, n))
gum_image = grab(view)
covered = int(((gum_image != 255).any(axis=1)).sum())
if covered < 2000:
    fail("only %d pixels drawn" % covered)

# re-rendering with the same camera sorts nothing; a new viewpoint sorts once more
before = info(display, "GumNumberOfSorts")
Render(view)
Render(view)
if info(display, "GumNumberOfSorts") != before:
    fail("an unchanged camera sorted again")
if info(display, "GumNumberOfTraversals") <= traversals:
    fail("the mapper did not traverse the order again")
view.CameraPosition = [8.0, -7.0, 7.5]
Render(view)
if info(display, "GumNumberOfSorts") != before + 1:
    fail("a new viewpoint did not sort once (%s)" % info(display, "GumNumberOfSorts"))

# a fully transparent scalar range skips cells (and the count says so)
opacity.Points = [low, 0.0, 0.5, 0.0, 0.5 * (low + high), 0.0, 0.5, 0.0, high, 0.4, 0.5, 0.0]
Render(view)
skipped = info(display, "GumNumberOfCellsReturned")
if not 0 < skipped < n:
    fail("transparent cells were not skipped (%s of %s returned)" % (skipped, n))
display.GumSkipTransparentCells = 0
Render(view)
if info(display, "GumNumberOfCellsReturned") != n:
    fail("SkipTransparentCells off still skipped cells")

# the method property reaches the sort
display.GumSortMethod = 5
Render(view)
# (read back from the mapper's gumVisibilitySort: gumSortedVolumeRepresentation is ParaView-only,
# Plugin/SortingPV, so Python sees `rep` as its base class)
if mapper.GetVisibilitySort().GetMethod() != 5:
    fail("GumSortMethod did not reach the sort")
print("OK")
