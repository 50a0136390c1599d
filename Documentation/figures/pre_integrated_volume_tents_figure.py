#!/usr/bin/env python3
"""Renders Documentation/images/pre-integrated-volume-tents.png for the pre-integrated volume
page: a thesis Fig. 5.16-style side-by-side comparison on our data with the narrow-tent
transfer function of the image-mapper benchmark (Benchmarks/gumBenchImageMapper.py, `tent200`:
a faint ramp plus one tent of 1/200 of the scalar range at 60 % of it, peak opacity 0.9 per
0.05 voxels; the same volumes, camera and opacity convention, TRANSMITTANCE, for all three).

Rows: gumImageSource's noisy blobs (64^3 uint8) and the committed frog crop
(Data/frog_tissues_64.vti, 64^3 uint8 labels, spacing 1 x 1 x 1.5), parallel projection,
256 x 256. Columns: VTK's vtkOpenGLGPUVolumeRayCastMapper at its default sample distance (one
voxel of the finest axis), gum's gumPreIntegratedVolumeMapper (EXACT) at the same distance, the
exact reference (gumReferenceRenderer's image-data path: the trilinear field integrated to
convergence), and both errors x 4. RMS / max over the covered pixels of the 8-bit images in
1/255 against the reference, measured by this script.

    usage: pre_integrated_volume_tents_figure.py [--tf tent200|tent1000] [--size N]
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "Benchmarks"))
import figure_helpers as H  # noqa: E402
import gumBenchImageMapper as bench  # noqa: E402


def volumes():
    """(title, vtkImageData) of the two volumes."""
    return [("noisy blobs 64³", bench.blobs(64)),
            ("frog crop 64³", bench.frog(os.path.join(bench.ROOT, "Data",
                                                       "frog_tissues_64.vti")))]


def draw(mapper, data, prop, cam, size):
    w = bench.Window(mapper, data, prop, cam, size)
    w.frame()
    img = w.image()
    w.release()
    return img / 255.0  # row 0 at the bottom, over black


def make(tf="tent200", size=256):
    vols = volumes()
    fig, axes = plt.subplots(len(vols), 5, figsize=(15.0, 3.75 * len(vols)), squeeze=False)
    vtk_factory = bench.vtk_renderers([1.0])[0][5]
    gum_factory = next(r for r in bench.gum_renderers([1.0]) if r[0] == "gum-exact")[5]
    for i, (title, data) in enumerate(vols):
        lo, hi = data.GetPointData().GetScalars().GetRange()
        prop = bench.transfer_function(tf, lo, hi)
        cam = bench.camera(data, "ortho")
        ref, seconds, residual = bench.reference(data, prop, cam, size)
        vtk_img = draw(vtk_factory(data), data, prop, cam, size)
        gum_img = draw(gum_factory(data), data, prop, cam, size)
        e_vtk = bench.errors(ref, 255.0 * vtk_img)
        e_gum = bench.errors(ref, 255.0 * gum_img)
        shown_ref = np.clip(ref[:, :, :3], 0.0, 1.0)
        panels = [
            (vtk_img, "VTK GPU ray caster, 1 voxel (default)\nRMS %.2f, max %.0f /255"
             % e_vtk[:2]),
            (gum_img, "gum pre-integrated (EXACT), 1 voxel\nRMS %.2f, max %.0f /255" % e_gum[:2]),
            (shown_ref, "reference (trilinear, converged;\nresidual %.0e)" % residual),
            (np.clip(4.0 * np.abs(vtk_img - shown_ref), 0, 1), "|VTK - reference| x 4"),
            (np.clip(4.0 * np.abs(gum_img - shown_ref), 0, 1), "|gum - reference| x 4"),
        ]
        for j, (im, label) in enumerate(panels):
            ax = axes[i][j]
            ax.imshow(im[::-1], interpolation="nearest")
            ax.set_title(label, fontsize=9)
            ax.set_xticks([])
            ax.set_yticks([])
            if j == 0:
                ax.set_ylabel(title, fontsize=10)
        print("%s, %s, %d²: VTK RMS %.3f max %.1f; gum RMS %.3f max %.1f (1/255, %d covered "
              "pixels); reference %.1f s, residual %.1e" % (
                  title, tf, size, e_vtk[0], e_vtk[1], e_gum[0], e_gum[1], e_gum[2], seconds,
                  residual))
    fig.suptitle("narrow tent (%s of the range), same transfer function and camera, "
                 "TRANSMITTANCE opacity" % ("1/200" if tf == "tent200" else "1/1000"),
                 fontsize=10)
    fig.tight_layout(h_pad=1.5)
    return H.save_figure(fig, "pre-integrated-volume-tents.png")


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tf", default="tent200", choices=["tent200", "tent1000"])
    p.add_argument("--size", type=int, default=256)
    a = p.parse_args()
    sys.exit(H.run(lambda: make(a.tf, a.size)))
