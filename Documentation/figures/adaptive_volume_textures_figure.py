#!/usr/bin/env python3
"""Documentation/images/adaptive-volume-textures.png: one slice through a synthetic volume
with half empty space (gumImageSource's noisy blobs, smoothed, its lower half of values set to
0) and through its adaptive volume texture at a 1 % L-infinity bound, block size 9
(gumAdaptiveVolumeTexture): the original, the level map (the level of each point's block;
-1 = the shared empty block), the reconstruction by the texture lookup, and the absolute
error in % of the range, with the memory of packed + index texture against the full texture."""
import os
import sys

import numpy as np
from figure_helpers import IMAGES, run, shrink_png
from vtkmodules.util.numpy_support import vtk_to_numpy

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402

import gum

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Benchmarks"))
from gumBenchAdaptiveTexture import synthetic  # noqa: E402

N = 96
BOUND = 0.01
BLOCK = 9
# levels -1 (empty) .. 3 (2^3 texels per block at b = 9)
LEVELS = ListedColormap(["#d9d9d9", "#b2182b", "#ef8a62", "#67a9cf", "#2166ac"])


def volume():
    """The benchmark's synthetic volume (Benchmarks/gumBenchAdaptiveTexture.py) at N^3."""
    img, _ = synthetic(N)
    return img, vtk_to_numpy(img.GetPointData().GetScalars())


def make():
    img, v = volume()
    f = gum.gumAdaptiveVolumeTexture()
    f.SetInputData(img)
    f.SetBlockSize(BLOCK)
    f.SetErrorBound(BOUND)
    f.SetUseEmptyRange(True)
    f.SetEmptyRange(0, 0)
    f.Update()
    out = f.GetOutput()
    rec = vtk_to_numpy(out.GetPointData().GetScalars()).reshape(N, N, N)
    lev = vtk_to_numpy(out.GetPointData().GetArray("AdaptiveLevel")).reshape(N, N, N)
    orig = v.reshape(N, N, N)
    rng = float(orig.max() - orig.min())
    z = N // 2
    fd = out.GetFieldData()
    ratio = fd.GetArray("gumMemoryRatio").GetValue(0)
    err = fd.GetArray("gumMaxError").GetValue(0)
    fig, axes = plt.subplots(1, 4, figsize=(13, 3.4))
    panels = [(orig[z], "original %d^3 (slice z = %d)" % (N, z), "viridis", None),
              (lev[z], "level map (-1 empty, 0 full resolution)", LEVELS, (-1.5, 3.5)),
              (rec[z], "reconstruction (lookup)", "viridis", None),
              (100 * np.abs(rec[z] - orig[z]) / rng, "|error| in % of range", "magma", (0, 100 * BOUND))]
    for ax, (data, title, cmap, lim) in zip(axes, panels):
        im = ax.imshow(data, origin="lower", cmap=cmap,
                       vmin=None if lim is None else lim[0], vmax=None if lim is None else lim[1],
                       interpolation="nearest")
        ax.set_title(title, fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
        bar = fig.colorbar(im, ax=ax, fraction=0.046, pad=0.03)
        if cmap is LEVELS:
            bar.set_ticks([-1, 0, 1, 2, 3])
    fig.suptitle("adaptive volume texture, block size %d, L-inf bound %g %%: memory %.1f %% of the "
                 "full texture, max error %.3f %% of range" % (BLOCK, 100 * BOUND, 100 * ratio,
                                                              100 * err / rng), fontsize=10)
    fig.tight_layout()
    path = os.path.join(IMAGES, "adaptive-volume-textures.png")
    fig.savefig(path, dpi=80)
    plt.close(fig)
    shrink_png(path)
    return path


if __name__ == "__main__":
    run(make)
