#!/usr/bin/env python3
"""Renders Documentation/images/pre-integrated-volume.png for the pre-integrated volume page,
from the current code, in two rows.

Top (a thesis Fig. 5.16-style comparison on our data): the committed frog crop
(Data/frog_tissues_64.vti, 64^3 uint8 tissue labels in R8 texels, spacing 1 x 1 x 1.5),
perspective, 160 x 160, three narrow tents (1/100 of the label range each) at label values
between tissues: gum's pre-integrated volume mapper (EXACT with exact voxel cells, the default,
at the sample distance VTK would use, one voxel), VTK's vtkOpenGLGPUVolumeRayCastMapper at the
same distance and at a quarter of it (its 8-bit image), gum's reference renderer (the trilinear
field integrated to convergence) and gum's error against it (x 10); RMS over covered pixels in
1/255, measured here.

Bottom (TextureMode ADAPTIVE, thesis §5.3): the half-empty synthetic volume of
Benchmarks/gumBenchAdaptiveTexture.py (96^3 float), a smooth ramp, parallel: FULL, ADAPTIVE at
1 % L-infinity (block size 9, empty range [0, 0]), their difference (x 20) and the adaptive
texture's block-level map (slice z = N / 2 of gumAdaptiveVolumeTexture's AdaptiveLevel with the
same builder settings: -1 the shared empty block, 0 full resolution), with the memory of both.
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
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
import gum  # noqa: E402

sys.path.insert(0, os.path.join(ROOT, "Benchmarks"))
from gumBenchAdaptiveTexture import synthetic  # noqa: E402

N = 96
# levels -1 (empty) .. 3 (2^3 texels per block edge at b = 9), as adaptive_volume_textures_figure
LEVELS = ListedColormap(["#d9d9d9", "#b2182b", "#ef8a62", "#67a9cf", "#2166ac"])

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
    fig, axes = plt.subplots(2, 5, figsize=(15.5, 7.4))
    panels = [
        (rgb(gum_img), "gum pre-integrated, step %.2g (1 voxel)\nRMS %.2f/255" % (delta, e_gum)),
        (rgb(vtk1), "VTK GPU ray caster, step %.2g\nRMS %.2f/255" % (delta, e_vtk1)),
        (rgb(vtk4), "VTK GPU ray caster, step %.2g\nRMS %.2f/255" % (delta / 4.0, e_vtk4)),
        (rgb(ref), "reference renderer\n(trilinear field, converged)"),
        (np.clip(10.0 * np.abs(rgb(gum_img) - rgb(ref)), 0, 1), "|gum - reference| x 10"),
    ]
    for ax, (im, title) in zip(axes[0], panels):
        ax.imshow(im, interpolation="nearest")
        ax.set_title(title, fontsize=10)
        ax.axis("off")
    print("frog, step %.4g: gum RMS %.3f, VTK %.3f, VTK at 1/4 step %.3f (over %d covered "
          "pixels); gum samples %d, block skips %d, %d of %d blocks transparent, %d bytes per "
          "voxel" % (delta, e_gum, e_vtk1, e_vtk4, int(mask.sum()), scene.mapper.GetLastSamples(),
                     scene.mapper.GetLastBlockSkips(), scene.mapper.GetLastTransparentBlocks(),
                     scene.mapper.GetNumberOfBlocks(), scene.mapper.GetTextureBytesPerVoxel()))
    adaptive_row(axes[1], fig)
    fig.tight_layout()
    return H.save_figure(fig, "pre-integrated-volume.png")


def adaptive_row(axes, fig):
    img, _ = synthetic(N)
    hi = img.GetPointData().GetScalars().GetRange()[1]
    extent = max(img.GetBounds()[1::2])
    prop = V.ramp(unit=extent / 4.0, low=0.0, high=hi, peak=0.5)
    cam = V.view_of(img, parallel=True, azimuth=35.0, elevation=25.0)

    def setup(adaptive):
        def s(m):
            m.SetEarlyTerminationOpacity(1.0)
            m.SetSampleDistanceToOneVoxel()
            if adaptive:
                m.SetTextureModeToAdaptive()
                m.SetAdaptiveErrorBound(0.01)
                m.SetAdaptiveBlockSize(9)
                m.UseAdaptiveEmptyRangeOn()
                m.SetAdaptiveEmptyRange(0.0, 0.0)
        return s

    full, sf = V.render(img, prop, cam, size=SIZE, setup=setup(False))
    ada, sa = V.render(img, prop, cam, size=SIZE, setup=setup(True))
    f, a = sf.mapper, sa.mapper
    diff = 255.0 * float(np.abs(ada - full).max())
    ratio = a.GetTextureMemoryBytes() / f.GetTextureMemoryBytes()
    t = gum.gumAdaptiveVolumeTexture()
    t.SetInputData(img)
    t.SetBlockSize(9)
    t.SetErrorBound(0.01)
    t.SetUseEmptyRange(True)
    t.SetEmptyRange(0, 0)
    t.Update()
    lev = vtk_to_numpy(t.GetOutput().GetPointData().GetArray("AdaptiveLevel")).reshape(N, N, N)
    panels = [
        (rgb(full), "FULL, %d^3 float (R32F)\n%.2f MiB" % (N, f.GetTextureMemoryBytes() / 2 ** 20)),
        (rgb(ada), "ADAPTIVE, 1 %% L-inf, block 9\n%.2f MiB (%.1f %% of FULL), packed %s" % (
            a.GetTextureMemoryBytes() / 2 ** 20, 100 * ratio,
            "x".join(str(d) for d in a.GetAdaptivePackedDimensions()))),
        (np.clip(20.0 * np.abs(rgb(ada) - rgb(full)), 0, 1),
         "|ADAPTIVE - FULL| x 20\nmax %.2f/255" % diff),
    ]
    for ax, (im, title) in zip(axes, panels):
        ax.imshow(im, interpolation="nearest")
        ax.set_title(title, fontsize=10)
        ax.axis("off")
    im = axes[3].imshow(lev[N // 2], origin="lower", cmap=LEVELS, vmin=-1.5, vmax=3.5,
                        interpolation="nearest")
    axes[3].set_title("block-level map, slice z = %d\n(-1 empty, 0 full resolution)" % (N // 2),
                      fontsize=10)
    axes[3].set_xticks([])
    axes[3].set_yticks([])
    fig.colorbar(im, ax=axes[3], fraction=0.046, pad=0.03).set_ticks([-1, 0, 1, 2, 3])
    counts = np.bincount((lev + 1).ravel(), minlength=5)
    axes[4].bar(range(-1, len(counts) - 1), 100.0 * counts / counts.sum(),
                color=[LEVELS(k) for k in range(len(counts))])
    axes[4].set_title("points per block level (%)", fontsize=10)
    axes[4].set_xlabel("level (-1 empty)")
    print("synthetic %d^3: FULL %d bytes, ADAPTIVE %d bytes (%.1f %%), packed %s, max diff "
          "%.3f/255, data error %.4g of %.4g; points per level %s" % (
              N, f.GetTextureMemoryBytes(), a.GetTextureMemoryBytes(), 100 * ratio,
              a.GetAdaptivePackedDimensions(), diff, a.GetAdaptiveMaxError(),
              a.GetAdaptiveAbsoluteBound(), counts.tolist()))


if __name__ == "__main__":
    sys.exit(H.run(make))
