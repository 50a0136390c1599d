#!/usr/bin/env python3
"""Renders Documentation/images/pre-integrated-volume.png for the pre-integrated volume page.

The committed frog crop (Data/frog_tissues_64.vti, 64^3 uint8 tissue labels, spacing 1 x 1 x
1.5), perspective, 160 x 160, a transfer function of three narrow tents (1/100 of the label
range each) at label values between tissues: gum's pre-integrated volume mapper (EXACT, at the
sample distance VTK would use, one voxel), VTK's vtkOpenGLGPUVolumeRayCastMapper at the same
distance and at a quarter of it (its 8-bit image), gum's reference renderer (the trilinear field
integrated to convergence) and gum's error against it (x 10), with the RMS over covered pixels
in 1/255 measured here (a thesis Fig. 5.16-style comparison on our data).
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
import figure_helpers as H  # noqa: E402
import volume_scenes as V  # noqa: E402
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper  # noqa: E402

SIZE = (160, 160)


def rgb(img):
    """Premultiplied RGBA over black (row 0 at the bottom) -> RGB in [0, 1], row 0 at the top."""
    return np.clip(img[::-1, :, :3], 0.0, 1.0)


def vtk_image(img, prop, cam, distance):
    m = vtkOpenGLGPUVolumeRayCastMapper()
    m.SetAutoAdjustSampleDistances(0)
    m.SetSampleDistance(distance)
    scene = V.Scene(img, prop, cam, size=SIZE, mapper=m)
    scene.window.Render()
    return scene.screenshot() / 255.0  # row 0 at the bottom, over black


def make():
    img = V.frog()
    prop = V.tents(0.01, centres=(0.22, 0.45, 0.7), peaks=(0.8, 0.6, 0.9), unit=3.0, low=0.0,
                   high=29.0)
    cam = V.view_of(img, parallel=False, azimuth=35.0, elevation=25.0)
    gum_img, scene = V.render(img, prop, cam, size=SIZE)
    delta = scene.mapper.GetLastSampleDistance()
    ref = V.reference(img, prop, cam, SIZE)
    vtk1 = vtk_image(img, prop, cam, delta)
    vtk4 = vtk_image(img, prop, cam, delta / 4.0)
    mask = ref[..., 3] >= 1.0 / 255.0

    def rms(a):
        d = 255.0 * (a[..., :3][mask] - np.clip(ref[..., :3][mask], 0, 1))
        return float(np.sqrt(np.mean(d * d)))

    e_gum, e_vtk1, e_vtk4 = rms(gum_img), rms(vtk1), rms(vtk4)
    fig, axes = plt.subplots(1, 5, figsize=(15.5, 3.6))
    panels = [
        (rgb(gum_img), "gum pre-integrated, step %.2g (1 voxel)\nRMS %.2f/255" % (delta, e_gum)),
        (rgb(vtk1), "VTK GPU ray caster, step %.2g\nRMS %.2f/255" % (delta, e_vtk1)),
        (rgb(vtk4), "VTK GPU ray caster, step %.2g\nRMS %.2f/255" % (delta / 4.0, e_vtk4)),
        (rgb(ref), "reference renderer\n(trilinear field, converged)"),
        (np.clip(10.0 * np.abs(rgb(gum_img) - rgb(ref)), 0, 1), "|gum - reference| x 10"),
    ]
    for ax, (im, title) in zip(axes, panels):
        ax.imshow(im, interpolation="nearest")
        ax.set_title(title, fontsize=10)
        ax.axis("off")
    fig.tight_layout()
    print("step %.4g: gum RMS %.3f, VTK %.3f, VTK at 1/4 step %.3f (over %d covered pixels); gum "
          "samples %d, block skips %d, %d of %d blocks transparent" % (
              delta, e_gum, e_vtk1, e_vtk4, int(mask.sum()), scene.mapper.GetLastSamples(),
              scene.mapper.GetLastBlockSkips(), scene.mapper.GetLastTransparentBlocks(),
              scene.mapper.GetNumberOfBlocks()))
    return H.save_figure(fig, "pre-integrated-volume.png")


if __name__ == "__main__":
    sys.exit(H.run(make))
