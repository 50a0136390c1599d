#!/usr/bin/env python3
"""Renders Documentation/images/visibility-sorting.png for the visibility-sorting page.

Top row: the sort oracle's verdict for one perspective view of the trefoil-knot tube (20 k
tets, 256 x 256 rays): pixels whose cells a sort composites in a wrong relative order (red),
in a right order (grey), empty (white), for vtkCellCenterDepthSort, MPVOC without occlusion
constraints, MPVONC and MPVOC (computed by `gumBenchVisibilitySort 1 0 0 256 maps.ppm`).
Bottom row: the same mesh drawn by VTK's own vtkProjectedTetrahedraMapper with
vtkCellCenterDepthSort and with gumVisibilitySort (MPVOC), and their difference (x4, dark =
different). The numbers in the titles are measured here.

    usage (from the repository root, with gum built in BUILD):
      PYTHONPATH=BUILD/lib/python3.11/site-packages:/usr/lib/python3/dist-packages \\
        scripts/with-xvfb.sh /usr/bin/python3 \\
        Documentation/figures/visibility_sorting_figure.py BUILD
"""
import os
import subprocess
import sys
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction  # noqa: E402
from vtkmodules.vtkRenderingCore import (vtkCellCenterDepthSort,  # noqa: E402
                                         vtkColorTransferFunction, vtkVolumeProperty)
import vtkmodules.vtkRenderingOpenGL2  # noqa: E402,F401
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: E402,F401

import gum  # noqa: E402

from figure_helpers import window_to_array  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
# the sorting test's window: VTK's projected tetrahedra mapper in the order of a given sort
sys.path.insert(0, os.path.join(HERE, "..", "..", "Rendering", "Sorting", "Testing", "Python"))
from sorting_scenes import sorted_pt_window  # noqa: E402
OUT = os.path.join(HERE, "..", "images", "visibility-sorting.png")
SIZE = 320


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    parts = data.split(maxsplit=4)
    width, height = int(parts[1]), int(parts[2])
    return np.frombuffer(parts[4][: width * height * 3], dtype=np.uint8).reshape(height, width, 3)


def violation_maps(build):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "maps.ppm")
        out = subprocess.run([os.path.join(build, "bin", "gumBenchVisibilitySort"), "1", "0",
                              "0", "256", path], check=True, capture_output=True, text=True)
        rates = [line.split(",") for line in out.stdout.split("\n") if "," in line]
        image = read_ppm(path)
    width = (image.shape[1] - 8 * (len(rates) - 1)) // len(rates)
    panels = [image[:, k * (width + 8):k * (width + 8) + width] for k in range(len(rates))]
    return [(name, float(rate), panel) for (name, rate), panel in zip(rates, panels)]


def render(data, sort):
    # bands of high and low opacity with alternating colours: two cells composited in the
    # wrong order show wherever their colours differ
    opacity = vtkPiecewiseFunction()
    colors = vtkColorTransferFunction()
    palette = [(0.9, 0.1, 0.1), (1.0, 0.8, 0.1), (0.1, 0.5, 1.0), (0.1, 0.8, 0.3)]
    for k in range(21):
        opacity.AddPoint(0.1 * k, 0.8 if k % 2 == 0 else 0.1)
        colors.AddRGBPoint(0.1 * k, *palette[k % 4])
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(colors)
    prop.SetScalarOpacityUnitDistance(0.1)
    win, ren, _ = sorted_pt_window(data, sort, prop, SIZE)
    cam = ren.GetActiveCamera()
    cam.Elevation(35)
    cam.Azimuth(20)
    cam.Zoom(1.3)
    ren.ResetCameraClippingRange()
    return window_to_array(win).astype(np.float64)


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "build")
    maps = violation_maps(build)
    src = gum.gumMeshSource()
    src.SetMeshType(gum.gumMeshSource.TREFOIL_TUBE)
    src.SetTargetNumberOfCells(20000)
    src.Update()
    data = src.GetOutput()
    vtk_image = render(data, vtkCellCenterDepthSort())
    sort = gum.gumVisibilitySort()
    gum_image = render(data, sort)
    difference = np.abs(vtk_image - gum_image).max(axis=2)
    changed = int((difference > 8).sum())

    fig, axes = plt.subplots(2, 4, figsize=(12, 6.4))
    for ax, (name, rate, panel) in zip(axes[0], maps):
        ax.imshow(panel, interpolation="nearest")
        ax.set_title("%s\n%.1f %% of covered pixels wrong" % (name, 100.0 * rate), fontsize=9)
    axes[1][0].imshow(vtk_image.astype(np.uint8))
    axes[1][0].set_title("vtkProjectedTetrahedraMapper\n+ vtkCellCenterDepthSort", fontsize=9)
    axes[1][1].imshow(gum_image.astype(np.uint8))
    axes[1][1].set_title("vtkProjectedTetrahedraMapper\n+ gumVisibilitySort (MPVOC)", fontsize=9)
    axes[1][2].imshow(np.clip(255.0 - 4.0 * difference, 0, 255).astype(np.uint8), cmap="gray",
                      vmin=0, vmax=255)
    axes[1][2].set_title("difference x4\n%d of %d pixels differ by > 8/255"
                         % (changed, SIZE * SIZE), fontsize=9)
    axes[1][3].axis("off")
    axes[1][3].text(0.0, 0.5, "oracle maps (top): red = wrong order,\ngrey = right order, "
                    "white = empty;\none perspective view, 256 x 256 rays,\n%d tets, "
                    "cyclic clusters exempt" % data.GetNumberOfCells(), fontsize=9,
                    va="center")
    for ax in axes.flat:
        ax.set_xticks([])
        ax.set_yticks([])
    fig.tight_layout()
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    fig.savefig(OUT, dpi=100)
    print("%s: %d tets; %s; %d pixels of the renders differ" % (
        OUT, data.GetNumberOfCells(),
        ", ".join("%s %.4f" % (name, rate) for name, rate, _ in maps), changed))


if __name__ == "__main__":
    main()
