#!/usr/bin/env python3
"""Renders the figure of Documentation/algorithms/reference-renderer.md with gum's reference
renderer: the trefoil-knot tube and the heat sink (both non-convex) with a piecewise-linear
transfer function, and where VTK's unstructured-grid ray caster departs from it on rays that
pass exactly through vertices.

    usage (from the repository root, with gum built in BUILD):
      PYTHONPATH=BUILD/lib/python3.11/site-packages:/usr/lib/python3/dist-packages \\
        scripts/with-xvfb.sh /usr/bin/python3 Documentation/figures/reference_renderer_figure.py
"""
import os
import sys

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction  # noqa: E402
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkColorTransferFunction,  # noqa: E402
                                         vtkVolumeProperty)
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

import gum  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "Rendering", "Reference", "Testing",
                                "Python"))
import TestReferenceRenderer as helpers  # noqa: E402

SIZE = 360


def transfer_function(lo, hi, opacities):
    """Cool-warm colours; opacity nodes (fraction of the range, opacity)."""
    ctf = vtkColorTransferFunction()
    ctf.AddRGBPoint(lo, 0.23, 0.30, 0.75)
    ctf.AddRGBPoint(lo + 0.5 * (hi - lo), 0.87, 0.87, 0.87)
    ctf.AddRGBPoint(hi, 0.71, 0.02, 0.15)
    otf = vtkPiecewiseFunction()
    for x, o in opacities:
        otf.AddPoint(lo + x * (hi - lo), o)
    prop = vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    return prop


def render(kind, cells, position, focal, up, unit, opacities):
    grid = helpers.mesh(kind, cells)
    lo, hi = grid.GetPointData().GetScalars().GetRange()
    prop = transfer_function(lo, hi, opacities)
    prop.SetScalarOpacityUnitDistance(unit)
    cam = vtkCamera()
    cam.SetPosition(*position)
    cam.SetFocalPoint(*focal)
    cam.SetViewUp(*up)
    cam.SetViewAngle(30)
    r = gum.gumReferenceRenderer()
    r.SetInputData(grid)
    r.SetVolumeProperty(prop)
    r.SetCamera(cam)
    r.SetSize(SIZE, SIZE)
    r.Update()
    out = vtk_to_numpy(r.GetOutput().GetPointData().GetArray("gumRGBA")).reshape(SIZE, SIZE, 4)
    print("%s: %d tets, %d segments, %.2f s" % (grid.GetClassName(), grid.GetNumberOfCells(),
                                                 r.GetNumberOfSegments(), r.GetRenderTime()))
    return np.clip(out[:, :, :3], 0, 1), grid.GetNumberOfCells()


def main():
    # a thin opaque shell at 62 % of the range (a near-isosurface) in a faint cloud
    trefoil, nt = render(gum.gumMeshSource.TREFOIL_TUBE, 200000, (1.5, -12.0, 6.5), (0, 0, 0),
                         (0, 0, 1), 0.3, [(0.0, 0.0), (0.25, 0.05), (0.55, 0.15), (0.62, 0.9),
                                          (0.69, 0.15), (1.0, 0.6)])
    # the cool fins and the warm plate with its cavity
    heat, nh = render(gum.gumMeshSource.HEAT_SINK, 200000, (9.0, -7.5, 5.5), (2.0, 2.0, 1.3),
                      (0, 0, 1), 0.5, [(0.0, 0.5), (0.2, 0.25), (0.5, 0.05), (1.0, 0.5)])
    diff, _ = helpers.compare_with_vtk(gum.gumMeshSource.SPHERE_DISTANCE, False, size=160,
                                       cells=8000, shift=0.0)
    fig, ax = plt.subplots(1, 3, figsize=(12.6, 4.5))
    ax[0].imshow(trefoil, origin="lower")
    ax[0].set_title("TrefoilTube, %d k tets" % (nt // 1000), fontsize=10)
    ax[1].imshow(heat, origin="lower")
    ax[1].set_title("HeatSink (fins, cavity), %d k tets" % (nh // 1000), fontsize=10)
    im = ax[2].imshow(diff, origin="lower", cmap="magma", vmin=0, vmax=10)
    ax[2].set_title("SphereDistance, centred: |VTK ray caster - gum|", fontsize=10)
    fig.colorbar(im, ax=ax[2], fraction=0.046, label="1/255")
    for a in ax:
        a.set_xticks([])
        a.set_yticks([])
    fig.tight_layout()
    out = os.path.join(HERE, "..", "images", "reference-renderer.png")
    fig.savefig(out, dpi=100)
    print("wrote", out)


if __name__ == "__main__":
    main()
