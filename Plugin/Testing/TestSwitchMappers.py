"""'gum Volume' in pvbatch with its mapper switched back and forth (issue 14: the pre-integrated
mapper kept a raw pointer to the render window it last drew in, and pvbatch crashed after the
mapper had been switched away from it: the window was destroyed first, the mapper then made that
window's context current to release its resources).

    pvbatch TestSwitchMappers.py PLUGIN.so

Each switch renders a frame (each must light pixels: a black frame fails), then the view and
its window are deleted while the representation, and so both gum mappers, live on; deleting the
representation afterwards must not touch the dead window. Prints OK at the end."""
import sys

from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

from pv_test_support import checker, new_view

LoadPlugin(sys.argv[1], remote=False, ns=globals())
check, failures = checker(timed=False)

src = gumMeshSource(MeshType=0, TargetNumberOfCells=1500)
for round_ in range(2):
    view = new_view(96)
    disp = Show(src, view)
    disp.SetRepresentationType("gum Volume")
    ColorBy(disp, ("POINTS", "SphereDistance"))
    view.CameraPosition = [3.1, 2.3, 4.2]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    for mapper in ("gum pre-integrated", "Projected tetra", "gum pre-integrated", "gum ray cast",
                   "gum pre-integrated", "Projected tetra"):
        disp.SelectMapper = mapper
        Render(view)
        grab = vtkWindowToImageFilter()
        grab.SetInput(view.GetRenderWindow())
        grab.ReadFrontBufferOff()
        grab.Update()
        lit = max(grab.GetOutput().GetPointData().GetScalars().GetRange(k)[1] for k in range(3))
        check(lit > 0, "round %d, %s: the frame has lit pixels" % (round_, mapper))
    # the window goes first, the representation (and its gum mappers) after it
    Delete(view)
    del view
    Delete(disp)
    del disp

check(True, "no crash after the windows were deleted")
print("OK" if not failures else "FAILED: %d checks" % len(failures), flush=True)
sys.exit(1 if failures else 0)
