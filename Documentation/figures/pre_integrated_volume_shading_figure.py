#!/usr/bin/env python3
"""Renders Documentation/images/pre-integrated-volume-shading.png for the pre-integrated volume
page: gumPreIntegratedVolumeMapper's shaded isosurfaces (thesis §5.1; the volume property's
Shade, Ambient 0.2, Diffuse 0.7, Specular 0.4, SpecularPower 20, the renderer's headlight).

Rows: gumImageSource's noisy blobs (48^3 float) in parallel projection and the committed frog
crop (Data/frog_tissues_64.vti, 64^3 uint8 labels) in perspective, two isosurfaces only (a
semi-transparent two-coloured one at 45 % of the range and an opaque one at 70 %), one voxel.
Columns: the mapper with Shade off (flat), with Shade on, the reference (gumReferenceRenderer's
image-data path: exact crossings, the exact gradient of the trilinear field there, the same
lighting in double) and the error x 10. RMS / max over the covered pixels of the float images in
1/255, measured by this script.

    usage: pre_integrated_volume_shading_figure.py [--size N]
"""
import argparse
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLImageDataReader  # noqa: E402
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkColorTransferFunction,  # noqa: E402
                                         vtkRenderer, vtkRenderWindow, vtkVolume,
                                         vtkVolumeProperty)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401,E402

import gum  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, HERE)
import figure_helpers as H  # noqa: E402


def blobs(n):
    src = gum.gumImageSource()
    src.SetImageType(src.NOISY_BLOBS)
    src.SetDimensions(n, n, n)
    src.SetSeed(7)
    src.SetOutputScalarType(src.FLOAT)
    src.Update()
    return src.GetOutput()


def frog():
    r = vtkXMLImageDataReader()
    r.SetFileName(os.path.join(ROOT, "Data", "frog_tissues_64.vti"))
    r.Update()
    img = r.GetOutput()
    img.GetPointData().SetActiveScalars("tissue")
    return img


def prop_for(lo, hi, unit):
    p = vtkVolumeProperty()
    ctf = vtkColorTransferFunction()
    ctf.AddRGBPoint(lo, 1.0, 0.3, 0.1)
    ctf.AddRGBPoint(hi, 0.2, 0.4, 1.0)
    otf = vtkPiecewiseFunction()
    otf.AddPoint(lo, 0.0)
    otf.AddPoint(hi, 0.3)
    p.SetColor(ctf)
    p.SetScalarOpacity(otf)
    p.SetScalarOpacityUnitDistance(unit)
    p.SetInterpolationTypeToLinear()
    p.SetAmbient(0.2)
    p.SetDiffuse(0.7)
    p.SetSpecular(0.4)
    p.SetSpecularPower(20.0)
    return p


def camera_for(img, parallel):
    b = img.GetBounds()
    c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    s = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    a, e = math.radians(30.0), math.radians(20.0)
    d = (math.cos(e) * math.sin(a), math.sin(e), math.cos(e) * math.cos(a))
    cam = vtkCamera()
    cam.SetFocalPoint(*c)
    cam.SetPosition(*(f + 2.2 * s * x for f, x in zip(c, d)))
    cam.SetViewUp(0.0, 1.0, 0.0)
    cam.SetParallelProjection(1 if parallel else 0)
    cam.SetParallelScale(0.6 * s)
    cam.SetViewAngle(30.0)
    cam.SetClippingRange(0.01 * s, 4.2 * s)
    return cam


def isos(r, lo, hi):
    r.SetNumberOfIsoValues(2)
    r.SetIsoValue(0, lo + 0.45 * (hi - lo) + 0.0137)
    r.SetIsoValue(1, lo + 0.7 * (hi - lo) + 0.0137)
    r.SetIsoColor(0, 1.0, 0.6, 0.2)
    r.SetIsoBackColor(0, 0.2, 0.5, 1.0)
    r.SetIsoOpacity(0, 0.5)
    r.SetIsoSurfacesOnly(True)


def mapper_image(img, prop, cam, size, lo, hi):
    m = gum.gumPreIntegratedVolumeMapper()
    m.SetInputData(img)
    m.CaptureImageOn()
    m.SetEarlyTerminationOpacity(1.0)
    m.SetSampleDistanceToOneVoxel()
    isos(m, lo, hi)
    vol = vtkVolume()
    vol.SetMapper(m)
    vol.SetProperty(prop)
    ren = vtkRenderer()
    ren.AddVolume(vol)
    ren.SetActiveCamera(cam)
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(size, size)
    win.AddRenderer(ren)
    win.Render()
    w, h = m.GetCapturedImageSize()
    a = vtk_to_numpy(m.GetCapturedImage()).reshape(h, w, 4).astype(np.float64)
    win.Finalize()
    return a


def reference(img, prop, cam, size, lo, hi):
    r = gum.gumReferenceRenderer()
    r.SetOpacityMapping(r.TRANSMITTANCE)
    r.SetInputData(img)
    r.SetVolumeProperty(prop)
    r.SetCamera(cam)
    r.SetSize(size, size)
    isos(r, lo, hi)
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetArray("gumRGBA")).reshape(
        size, size, 4).astype(np.float64)


def errors(a, b):
    mask = (a[..., 3] >= 1.0 / 255.0) | (b[..., 3] >= 1.0 / 255.0)
    d = 255.0 * (a[mask] - b[mask])
    return float(math.sqrt(np.mean(d * d))), float(np.abs(d).max())


def make(size=192):
    rows = [("noisy blobs 48³, parallel", blobs(48), True),
            ("frog crop 64³, perspective", frog(), False)]
    fig, axes = plt.subplots(len(rows), 4, figsize=(12.0, 3.3 * len(rows)), squeeze=False)
    for i, (title, img, parallel) in enumerate(rows):
        lo, hi = img.GetPointData().GetScalars().GetRange()
        prop = prop_for(lo, hi, max(img.GetBounds()[1::2]) / 4.0)
        cam = camera_for(img, parallel)
        prop.SetShade(0)
        flat = mapper_image(img, prop, cam, size, lo, hi)
        prop.SetShade(1)
        shaded = mapper_image(img, prop, cam, size, lo, hi)
        ref = reference(img, prop, cam, size, lo, hi)
        rms, mx = errors(shaded, ref)
        rms_flat = errors(flat, ref)[0]
        show = [np.clip(x[:, :, :3], 0.0, 1.0) for x in (flat, shaded, ref)]
        panels = [(show[0], "Shade off (flat)\nRMS %.1f /255 from the shaded reference" % rms_flat),
                  (show[1], "Shade on, gum (EXACT, 1 voxel)\nRMS %.3f, max %.2f /255" % (rms, mx)),
                  (show[2], "reference (exact crossings and\ngradients, double)"),
                  (np.clip(10.0 * np.abs(show[1] - show[2]), 0.0, 1.0), "|gum - reference| x 10")]
        for j, (im, label) in enumerate(panels):
            ax = axes[i][j]
            ax.imshow(im[::-1], interpolation="nearest")
            ax.set_title(label, fontsize=9)
            ax.set_xticks([])
            ax.set_yticks([])
            if j == 0:
                ax.set_ylabel(title, fontsize=10)
        print("%s, %d²: shaded RMS %.3f max %.2f /255, flat %.2f" % (title, size, rms, mx,
                                                                    rms_flat))
    fig.suptitle("shaded isosurfaces (thesis §5.1): headlight, ambient 0.2, diffuse 0.7, "
                 "specular 0.4, power 20", fontsize=10)
    fig.tight_layout(h_pad=1.5)
    return H.save_figure(fig, "pre-integrated-volume-shading.png")


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--size", type=int, default=192)
    a = p.parse_args()
    sys.exit(H.run(lambda: make(a.size)))
