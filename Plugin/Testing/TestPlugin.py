"""pvbatch / pvpython: load the gum plugin, list its proxies, run every filter and source, and
check their numbers on the server side (fetched to the client).
usage: pvbatch TestPlugin.py PLUGIN.so"""
import sys

from paraview import servermanager as sm
from paraview.simple import *  # noqa: F401,F403

from pv_test_support import field, require_proxies

plugin = sys.argv[1]
LoadPlugin(plugin, remote=False, ns=globals())

expected = ["gumMeshSource", "gumTetrahedralize", "gumCleanTetrahedra", "gumMeshProperties"]
pxm = sm.ProxyManager()
listed = [n for n in expected
          if pxm.GetPrototypeProxy("sources", n) or pxm.GetPrototypeProxy("filters", n)]
print("gum proxies:", ", ".join(listed))
require_proxies(expected, globals())


# a source, then tetrahedralize a structured Wavelet, clean and analyse it
src = gumMeshSource(MeshType=2, TargetNumberOfCells=4000)
src.UpdatePipeline()
n_src = src.GetDataInformation().GetNumberOfCells()
assert n_src > 2000, n_src

wav = Wavelet(WholeExtent=[0, 8, 0, 8, 0, 8])
tets = gumTetrahedralize(Input=wav, HexSplit=0)
tets.UpdatePipeline()
n = tets.GetDataInformation().GetNumberOfCells()
assert n == 5 * 8 ** 3, n

clean = gumCleanTetrahedra(Input=tets)
clean.UpdatePipeline()
assert clean.GetDataInformation().GetNumberOfCells() == n, "nothing to remove in a clean grid"
assert field(clean, "gumDegenerateCells") == 0

props = gumMeshProperties(Input=clean)
props.Scalars = ["POINTS", "RTData"]
props.UpdatePipeline()
assert field(props, "gumIsConvex") == 1, "a tetrahedralized box is convex"
assert field(props, "gumNumberOfBoundaryFaces") == 2 * 6 * 8 * 8, "no cracks"
assert props.PointData["gumGradient"] is not None

SetActiveSource(src)  # as in the GUI: defaults come from the selected source
heat = gumMeshProperties(Input=src)
heat.UpdatePipeline()
assert field(heat, "gumIsConvex") == 0, "the heat sink is not convex"
assert field(heat, "gumNumberOfBoundarySurfaces") == 2, "outer surface + cavity"
assert heat.Scalars[1] == "Temperature", "the default scalars are the source's active ones"
assert "gumGradient" in heat.PointData.keys()

# the data really reaches the client as a vtkUnstructuredGrid with the arrays
ug = sm.Fetch(props)
assert ug.GetNumberOfCells() == n
assert ug.GetPointData().GetArray("gumGradient").GetNumberOfComponents() == 3
info = props.GetDataInformation(1)
assert info.GetNumberOfCells() == 2 * 6 * 8 * 8, info.GetNumberOfCells()

# the mesh can be volume rendered in ParaView (VTK's projected tetrahedra for now)
view = CreateView("RenderView")
view.ViewSize = [200, 200]
disp = Show(clean, view)
disp.SetRepresentationType("Volume")
ColorBy(disp, ("POINTS", "RTData"))
Render(view)
print("OK")
