"""pvbatch: the uniform-grid proxies of the gum plugin (gum Image Source, gum Critical Points,
gum Topology-Guided Downsampling, gum Adaptive Volume Texture) run on the server and their numbers check out.
usage: pvbatch TestImagePlugin.py PLUGIN.so"""
import sys

from paraview import servermanager as sm
from paraview.simple import *  # noqa: F401,F403

from pv_test_support import field, require_proxies

LoadPlugin(sys.argv[1], remote=False, ns=globals())
require_proxies(("gumImageSource", "gumCriticalPoints", "gumTopologyGuidedDownsampling",
                 "gumAdaptiveVolumeTexture"), globals())

src = gumImageSource(ImageType=1, Dimensions=[48, 40, 30], Seed=2)
src.UpdatePipeline()
lo, hi = src.PointData["Intensity"].GetRange(0)
assert hi > lo, (lo, hi)

crit = gumCriticalPoints(Input=src)
crit.UpdatePipeline()
n = sum(field(crit, k) for k in ("gumNumberOfRegularPoints", "gumNumberOfMinima",
                                 "gumNumberOfMaxima", "gumNumberOfSaddles"))
assert n == 48 * 40 * 30, n
assert field(crit, "gumNumberOfMaxima") > 0
assert crit.PointData["CriticalType"].GetRange(0) == (0.0, 3.0)

down = gumTopologyGuidedDownsampling(Input=src, NumberOfLevels=2, GeneratePyramid=1)
down.Scalars = ["POINTS", "Intensity"]
down.UpdatePipeline()
info = down.GetDataInformation(0)
ext = info.GetExtent()
assert (ext[1] + 1, ext[3] + 1, ext[5] + 1) == (12, 10, 8), ext
assert down.PointData["Intensity"].GetRange(0) == (lo, hi), "topology-guided keeps the range"
assert down.GetDataInformation(1).GetNumberOfDataSets() == 3, "pyramid: levels 0, 1, 2"

avg = gumTopologyGuidedDownsampling(Input=src, NumberOfLevels=2, Method=1)
avg.UpdatePipeline()
assert avg.PointData["Intensity"].GetRange(0)[1] < hi, "averaging lowers the maximum"

target = gumTopologyGuidedDownsampling(Input=src, TargetSize=10)
target.UpdatePipeline()
ext = target.GetDataInformation().GetExtent()
assert max(ext[1], ext[3], ext[5]) + 1 <= 10, ext

# the vessel tree's grain noise keeps every block at full resolution under an L-inf bound of a
# few percent; the L2 norm (RMS per block) lets blocks coarsen
ada = gumAdaptiveVolumeTexture(Input=src, BlockSize=9, ErrorBound=0.05, Norm=1)
ada.UpdatePipeline()
assert ada.GetDataInformation().GetNumberOfPoints() == 48 * 40 * 30
assert 0 < field(ada, "gumErrorReached") <= 0.05 * (hi - lo) + 1e-9, field(ada, "gumErrorReached")
ratio = field(ada, "gumAdaptiveMemoryBytes") / field(ada, "gumFullMemoryBytes")
assert 0 < ratio and abs(field(ada, "gumMemoryRatio") - ratio) < 1e-9 * ratio, ratio
assert ada.PointData["AdaptiveLevel"].GetRange(0)[1] >= 1, "coarse blocks used"

# the data reaches the client as vtkImageData
img = sm.Fetch(down)
assert img.IsA("vtkImageData") and img.GetNumberOfPoints() == 12 * 10 * 8
print("OK")
