"""pvbatch: the gum plugin's "gum Visibility Sort" filter sorts on the server for a camera
given by properties; its arrays and field data reach the client.
usage: pvbatch TestSortingPlugin.py PLUGIN.so"""
import sys

from paraview import servermanager as sm
from paraview.simple import *  # noqa: F401,F403

LoadPlugin(sys.argv[1], remote=False, ns=globals())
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
print("OK")
