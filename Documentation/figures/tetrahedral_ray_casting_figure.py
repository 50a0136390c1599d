#!/usr/bin/env python3
"""Renders Documentation/images/tetrahedral-ray-casting.png for the tetrahedral ray-casting page.

The heat sink (non-convex: fins and a cavity, 20 k tets), perspective, 256 x 256, seen from
above the fins, a smooth ramp transfer function: gum's tetrahedral ray caster by re-entry (depth
peeling of the boundary), the same on the convexified mesh (imaginary cells walked, not
integrated), gum's reference renderer, and the ray caster's error against it (x 5000), with the
peels and the errors (max / RMS in 1/255 over the float RGBA images) measured here; and the
three-tetrahedron cycle (no sort, so the cycle needs nothing).
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
os.environ.setdefault("GUM_SOURCE_DIR", ROOT)
sys.path.insert(0, os.path.join(ROOT, "Rendering", "VolumeOpenGL2", "Testing", "Python"))
import gum  # noqa: E402
import figure_helpers as H  # noqa: E402
import pt_scenes as S  # noqa: E402
from TestTetrahedralRayCast import smooth, view  # noqa: E402  (the tests' scenes)

SIZE = (256, 256)


def rgb(img):
    """Premultiplied RGBA over black -> RGB in [0, 1], row 0 at the top."""
    return np.clip(img[::-1, :, :3], 0.0, 1.0)


def camera(grid):
    """An oblique view from above the fins (z up)."""
    from vtkmodules.vtkRenderingCore import vtkCamera
    b = grid.GetBounds()
    c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    r = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    d = np.array([0.55, -0.7, 0.6])
    d /= np.linalg.norm(d)
    cam = vtkCamera()
    cam.SetFocalPoint(*c)
    cam.SetPosition(*(np.array(c) + 3.0 * r * d))
    cam.SetViewUp(0.0, 0.0, 1.0)
    cam.SetViewAngle(30.0)
    cam.SetClippingRange(0.1, 100.0)
    return cam


def ray_cast(grid, prop, cam):
    m = gum.gumTetrahedralRayCastMapper()
    sc = S.Scene(grid, prop, cam, SIZE, mapper=m)
    m.CaptureImageOn()
    return sc.render(), m.GetLastPeels()


def make():
    grid = S.mesh(gum.gumMeshSource.HEAT_SINK, 20000)
    conv = gum.gumConvexify()
    conv.SetInputData(grid)
    conv.Update()
    prop = smooth(grid, 2.5)
    direct, peels = ray_cast(grid, prop, camera(grid))
    convex, peels_c = ray_cast(conv.GetOutput(), prop, camera(grid))
    ref = S.reference(grid, prop, camera(grid), SIZE)
    cycle = S.mesh(gum.gumMeshSource.THREE_TET_CYCLE, 3)
    cprop = smooth(cycle, 2.5)
    cyc, _ = ray_cast(cycle, cprop, view(cycle, False))
    cyc_ref = S.reference(cycle, cprop, view(cycle, False), SIZE)
    e_d, e_c, e_y = S.errors(direct, ref), S.errors(convex, ref), S.errors(cyc, cyc_ref)
    fig, axes = plt.subplots(1, 5, figsize=(15.5, 3.6))
    panels = [
        (rgb(direct), "ray cast, re-entry (%d peels)\nmax %.2f / RMS %.3f" % (peels, *e_d)),
        (rgb(convex), "ray cast, convexified (%d peel)\nmax %.2f / RMS %.3f" % (peels_c, *e_c)),
        (rgb(ref), "reference renderer\n(exact CPU ray walking)"),
        (np.clip(5000.0 * np.abs(rgb(direct) - rgb(ref)), 0, 1), "|re-entry - reference| x 5000"),
        (rgb(cyc), "three-tet cycle, no sort\nmax %.2f / RMS %.3f" % e_y),
    ]
    for ax, (img, title) in zip(axes, panels):
        ax.imshow(img, interpolation="nearest")
        ax.set_title(title, fontsize=10)
        ax.axis("off")
    fig.tight_layout()
    print("re-entry: %d peels, max %.3f RMS %.4f; convexified: %d peels, max %.3f RMS %.4f; "
          "cycle: max %.3f RMS %.4f" % (peels, *e_d, peels_c, *e_c, *e_y))
    return H.save_figure(fig, "tetrahedral-ray-casting.png")


if __name__ == "__main__":
    sys.exit(H.run(make))
