"""pvbatch: the gum plugin's "gum Convexify" and "gum Edge Collapse" proxies run on the server
and give convex meshes.
usage: pvbatch TestConvexifyPlugin.py PLUGIN.so"""
import sys

from paraview import servermanager as sm
from paraview.simple import *  # noqa: F401,F403

LoadPlugin(sys.argv[1], remote=False, ns=globals())
for name in ("gumConvexify", "gumEdgeCollapse"):
    if name not in globals():
        print("FAIL: %s is not available in paraview.simple" % name)
        sys.exit(1)


def field(proxy, name):
    info = proxy.GetDataInformation().DataInformation.GetFieldDataInformation()
    return info.GetArrayInformation(name).GetComponentRange(0)[0]


src = gumMeshSource(MeshType=2, TargetNumberOfCells=3000)
conv = gumConvexify(Input=src, TimeLimit=60, MemoryLimit=2048)
conv.UpdatePipeline()
n = src.GetDataInformation().GetNumberOfCells()
ni = field(conv, "gumNumberOfImaginaryCells")
assert ni > 0, "the heat sink has gaps"
assert conv.GetDataInformation().GetNumberOfCells() == n + ni
cells = conv.GetDataInformation().DataInformation.GetCellDataInformation()
assert cells.GetArrayInformation("Imaginary").GetComponentRange(0) == (0.0, 1.0)
props = gumMeshProperties(Input=conv)
props.UpdatePipeline()
assert field(props, "gumIsConvex") == 1, "the convexified heat sink is convex"
# documented defaults of the proxy
assert conv.Validate == 1 and conv.RunInChildProcess == 1
assert conv.MaximumNumberOfSteinerPoints == -1
print("convexified: %d real + %d imaginary cells" % (n, ni))

collapse = gumEdgeCollapse(Input=conv, TargetReduction=0.5)
collapse.UpdatePipeline()
collapses = field(collapse, "gumNumberOfCollapses")
real = field(collapse, "gumNumberOfRealCells")
assert collapses > 100 and real <= n // 2 + 1, (collapses, real)
assert collapse.InsertHullCells == 1 and collapse.LoopGuard == 1 and collapse.VertexPlacement == "Midpoint"
props2 = gumMeshProperties(Input=collapse)
props2.UpdatePipeline()
assert field(props2, "gumIsConvex") == 1, "the simplified mesh keeps the hull"
print("simplified: %d collapses, %d real cells left" % (collapses, real))
# the documented defaults and the new properties reach the server
assert collapse.FeatureAngle == 60.0 and collapse.FoldOverAngle == 90.0
assert collapse.MinimumRelativeVolume == 1e-6
assert collapse.TargetNumberOfCells == -1
optimal = gumEdgeCollapse(Input=conv, TargetNumberOfCells=800, VertexPlacement="Optimal (quadric)")
optimal.UpdatePipeline()
assert field(optimal, "gumNumberOfRealCells") <= 800, field(optimal, "gumNumberOfRealCells")
assert field(optimal, "gumNumberOfFeatureEdges") > 100
print("optimal placement: %d real cells" % field(optimal, "gumNumberOfRealCells"))
assert collapse.EdgeSelection == "Greedy (exact order)"
assert collapse.CandidatesPerStep == 8 and collapse.RandomSeed == 1
fast = gumEdgeCollapse(Input=conv, TargetReduction=0.5, EdgeSelection="Multiple choice (fast)",
                       RandomSeed=3)
fast.UpdatePipeline()
assert field(fast, "gumNumberOfRealCells") <= n // 2 + 1, field(fast, "gumNumberOfRealCells")
assert field(fast, "gumNumberOfMultipleChoiceCollapses") > 0
props3 = gumMeshProperties(Input=fast)
props3.UpdatePipeline()
assert field(props3, "gumIsConvex") == 1, "the fast mode keeps the hull too"
print("multiple choice: %d real cells" % field(fast, "gumNumberOfRealCells"))
print("OK")
