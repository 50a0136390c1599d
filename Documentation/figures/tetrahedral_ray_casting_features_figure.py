#!/usr/bin/env python3
"""Renders Documentation/images/tetrahedral-ray-casting-features.png for the tetrahedral
ray-casting page: the features of issue 17's items 1-3, 256 x 256, measured here.

1. The heat sink (20 k tets, perspective, re-entry) with two flat isosurfaces in the smooth
   volume (the first white running up the scalar, green running down, opacity 0.5; the second
   opaque) by the ray caster, and its difference (x 10000) from the projected-tetrahedra mapper's
   EXACT image with the same isovalues (the ground truth: the reference renderer draws
   isosurfaces for image data only); the isosurfaces alone (IsoSurfacesOnly).
2. An orthographic camera inside the sphere-distance cube: each ray starts in the cell its
   near-plane point lies in (the near plane's cut rasterised), with its error against the
   reference.
3. Progressive refinement: a moving frame of at most 8 cells per ray (the front of the volume)
   and the still frame that completes it.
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
import TestTetrahedralRayCast as T  # noqa: E402  (the tests' scenes)

SIZE = (256, 256)


def rgb(img):
    """Premultiplied RGBA over black -> RGB in [0, 1], row 0 at the top."""
    return np.clip(img[::-1, :, :3], 0.0, 1.0)


def render(grid, prop, cam, mapper):
    sc = S.Scene(grid, prop, cam, SIZE, mode=0, mapper=mapper)
    mapper.CaptureImageOn()
    return sc.render(), sc


def make():
    sink = S.mesh(gum.gumMeshSource.HEAT_SINK, 20000)
    lo, hi = sink.GetPointData().GetScalars().GetRange()
    values = (lo + 0.35 * (hi - lo), lo + 0.7 * (hi - lo))
    prop, cam = T.smooth(sink, 0.5), T.view(sink, False)
    iso, _ = render(sink, prop, cam, T.iso_mapper(values))
    pt, _ = render(sink, prop, cam, T.iso_mapper(values, pt=True))
    only, _ = render(sink, prop, cam, T.iso_mapper(values, only=True))
    e_iso = S.errors(iso, pt)
    cube = S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, 20000)
    cprop = T.smooth(cube, 2.5)
    inside, sc = render(cube, cprop, T.camera_inside(cube, True),
                        gum.gumTetrahedralRayCastMapper())
    cut = sc.mapper.GetLastNearPlaneCells()
    e_in = S.errors(inside, S.reference(cube, cprop, T.camera_inside(cube, True), SIZE))
    m = gum.gumTetrahedralRayCastMapper()
    m.SetInteractiveStepsPerRay(8)
    partial, sp = render(sink, T.smooth(sink, 2.5), cam, m)
    paused, rays = m.GetLastPausedRays(), m.GetLastRays()
    complete = sp.render()
    fig, axes = plt.subplots(1, 6, figsize=(18.5, 3.6))
    panels = [
        (rgb(iso), "ray cast, 2 isosurfaces in the volume\nmax %.2f / RMS %.3f vs PT EXACT"
         % e_iso),
        (np.clip(1e4 * np.abs(rgb(iso) - rgb(pt)), 0, 1), "|ray cast - PT EXACT| x 10000"),
        (rgb(only), "isosurfaces only"),
        (rgb(inside), "orthographic camera inside the cube\n%d cells cut, max %.2f / RMS %.3f"
         % (cut, *e_in)),
        (rgb(partial), "moving frame, 8 cells per ray\n%d of %d rays paused" % (paused, rays)),
        (rgb(complete), "the still frame completes it"),
    ]
    for ax, (img, title) in zip(axes, panels):
        ax.imshow(img, interpolation="nearest")
        ax.set_title(title, fontsize=10)
        ax.axis("off")
    fig.tight_layout()
    print("isovalues vs PT EXACT: max %.3f RMS %.4f; ortho inside: %d cells cut, max %.3f RMS "
          "%.4f; progressive: %d of %d rays paused" % (*e_iso, cut, *e_in, paused, rays))
    return H.save_figure(fig, "tetrahedral-ray-casting-features.png")


if __name__ == "__main__":
    sys.exit(H.run(make))
