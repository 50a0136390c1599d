#!/usr/bin/env python3
"""Renders Documentation/images/projected-tetrahedra.png for the projected-tetrahedra page.

Top row, the sphere-distance cube (thesis Fig. 3.3, 24 k tets) with the two-ring transfer
function, perspective, 256 x 256: gum's pre-integrated projected tetrahedra (EXACT), VTK's
vtkProjectedTetrahedraMapper, gum's reference renderer (exact ray integration), and both
errors against the reference (x8). Bottom row: THESIS_PT and FAST_2D of the same view, three
flat-shaded isosurfaces with two-sided colours, isosurfaces mixed with the volume, and the
three-tetrahedron cycle (Eq. 4.1). Errors in the titles are measured here (max / RMS in 1/255
over the float RGBA images, composited over black).

    usage (from the repository root, with gum built in BUILD):
      PYTHONPATH=BUILD/lib/python3.11/site-packages:/usr/lib/python3/dist-packages \\
        scripts/with-xvfb.sh /usr/bin/python3 \\
        Documentation/figures/projected_tetrahedra_figure.py
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from vtkmodules.vtkRenderingVolume import vtkProjectedTetrahedraMapper  # noqa: E402
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: E402,F401

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
os.environ.setdefault("GUM_SOURCE_DIR", ROOT)
sys.path.insert(0, os.path.join(ROOT, "Rendering", "VolumeOpenGL2", "Testing", "Python"))
import gum  # noqa: E402
import pt_scenes as S  # noqa: E402

SIZE = (256, 256)
OUT = os.path.join(ROOT, "Documentation", "images", "projected-tetrahedra.png")


def rgb(img):
    """Premultiplied RGBA over black -> RGB in [0, 1], row 0 at the top."""
    return np.clip(img[::-1, :, :3], 0.0, 1.0)


def screenshot_rgb(sc):
    return sc.screenshot()[::-1] / 255.0


def main():
    grid = S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, 24000)
    cam = dict(parallel=False, distance=4.0, angle=40.0, focal=(0.2, 0.1, 0.0))
    rings = S.two_rings()
    gum_img = S.Scene(grid, rings, S.camera(**cam), SIZE).render()
    vtk_sc = S.Scene(grid, S.two_rings(), S.camera(**cam), SIZE,
                     mapper=vtkProjectedTetrahedraMapper())
    vtk_sc.render()
    vtk_rgb = screenshot_rgb(vtk_sc)
    ref = S.reference(grid, rings, S.camera(**cam), SIZE)
    e_gum = S.errors(gum_img, ref)
    e_vtk = (S.metrics.max_error(255 * vtk_rgb, 255 * rgb(ref)),
             S.metrics.rms_error(255 * vtk_rgb, 255 * rgb(ref)))
    thesis = S.Scene(grid, rings, S.camera(**cam), SIZE, mode=1).render()
    fast = S.Scene(grid, rings, S.camera(**cam), SIZE, mode=2).render()
    e_thesis, e_fast = S.errors(thesis, ref), S.errors(fast, ref)

    def iso_scene(values, only):
        sc = S.Scene(grid, S.two_rings(), S.camera(**cam), SIZE)
        m = sc.mapper
        m.SetNumberOfIsoValues(len(values))
        cols = [((1.0, 0.8, 0.2), (0.3, 0.3, 1.0)), ((0.2, 1.0, 0.4), (1.0, 0.2, 0.6)),
                ((0.9, 0.9, 0.9), (0.5, 0.5, 0.1))]
        for i, v in enumerate(values):
            m.SetIsoValue(i, v)
            m.SetIsoColor(i, *cols[i][0])
            m.SetIsoBackColor(i, *cols[i][1])
        m.SetIsoSurfacesOnly(only)
        return sc.render()
    iso = iso_scene((0.12, 0.3, 0.55), True)
    mixed = iso_scene((0.32,), False)

    cyc = S.mesh(gum.gumMeshSource.THREE_TET_CYCLE, 3)
    b = cyc.GetBounds()
    r = cyc.GetPointData().GetScalars().GetRange()
    cprop = S.two_rings(unit=0.3 * (b[1] - b[0]), rings=())
    cprop.GetScalarOpacity().RemoveAllPoints()
    cprop.GetScalarOpacity().AddPoint(r[0], 0.4)
    cprop.GetScalarOpacity().AddPoint(r[1], 0.9)
    focal = (0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]))
    ccam = S.camera(azimuth=0.0, elevation=0.0, focal=focal, distance=10.0 * (b[1] - b[0]),
                    scale=0.7 * max(b[1] - b[0], b[3] - b[2]))
    cycle = S.Scene(cyc, cprop, ccam, SIZE).render()

    fig, ax = plt.subplots(2, 5, figsize=(15, 6.6))
    panels = [
        (rgb(gum_img), "gum EXACT\nmax %.1f, RMS %.2f /255" % e_gum),
        (vtk_rgb, "VTK projected tetra\nmax %.0f, RMS %.1f /255" % e_vtk),
        (rgb(ref), "gum reference\n(exact ray integration)"),
        (np.clip(8 * np.abs(rgb(gum_img) - rgb(ref)), 0, 1), "|gum EXACT - reference| x 8"),
        (np.clip(8 * np.abs(vtk_rgb - rgb(ref)), 0, 1), "|VTK - reference| x 8"),
        (rgb(thesis), "gum THESIS_PT\nmax %.1f, RMS %.2f /255" % e_thesis),
        (rgb(fast), "gum FAST_2D\nmax %.1f, RMS %.2f /255" % e_fast),
        (rgb(iso), "3 isosurfaces,\ntwo-sided colours"),
        (rgb(mixed), "isosurface mixed\nwith the volume"),
        (rgb(cycle), "three-tet cycle\n(Eq. 4.1)"),
    ]
    for a, (im, title) in zip(ax.flat, panels):
        a.imshow(im, interpolation="nearest")
        a.set_title(title, fontsize=10)
        a.axis("off")
    fig.tight_layout()
    fig.savefig(OUT, dpi=80)
    print("wrote", OUT)
    print("EXACT", e_gum, "VTK", e_vtk, "THESIS_PT", e_thesis, "FAST_2D", e_fast)


if __name__ == "__main__":
    main()
