"""Scenes shared by the tests of gum's pre-integrated volume mapper (gumPreIntegratedVolumeMapper):
image volumes, narrow-tent and ramp transfer functions, rendering through the mapper (with the
float image it captured) and the exact references. Cameras, the render window and the error
metrics are pt_scenes'."""
import math

import numpy as np

from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty
from vtkmodules.util.numpy_support import numpy_to_vtk

import gum
from pt_scenes import OUT, Scene, camera, errors  # noqa: F401
from pt_scenes import reference as _reference

# the image-data mapper's default opacity convention (tau = -ln(1 - o)/u, what VTK's GPU ray
# caster shows), while gumReferenceRenderer's default is the tetrahedral mappers'
TRANSMITTANCE = gum.gumReferenceRenderer.TRANSMITTANCE


def reference(data, prop, cam, size=(160, 160), mapping=TRANSMITTANCE):
    """gum's exact reference image (float RGBA) under the image mapper's default convention."""
    return _reference(data, prop, cam, size, mapping)


def image(values, spacing=None, origin=None, name="s"):
    """A vtkImageData of a (nz, ny, nx) array, centred on the origin in [-0.5, 0.5]^3 unless
    spacing / origin are given."""
    nz, ny, nx = values.shape
    img = vtkImageData()
    img.SetDimensions(nx, ny, nz)
    if spacing is None:
        spacing = (1.0 / (nx - 1), 1.0 / (ny - 1), 1.0 / (nz - 1))
    if origin is None:
        origin = tuple(-0.5 * s * (n - 1) for s, n in zip(spacing, (nx, ny, nz)))
    img.SetSpacing(*spacing)
    img.SetOrigin(*origin)
    arr = numpy_to_vtk(np.ascontiguousarray(values).ravel(), deep=1)
    arr.SetName(name)
    img.GetPointData().SetScalars(arr)
    return img


def linear_ramp(n=32, direction=(1.0, 0.6, 0.3)):
    """s = a . x over the grid, scaled to [0, 1]: trilinear interpolation is exact for it, so the
    tetrahedralised grid's reference is its ground truth."""
    z, y, x = np.meshgrid(*(np.linspace(0.0, 1.0, n),) * 3, indexing="ij")
    s = direction[0] * x + direction[1] * y + direction[2] * z
    s = (s - s.min()) / (s.max() - s.min())
    return image(s.astype(np.float32))


def blobs(n=32, seed=7):
    """gumImageSource's noisy blobs (float, range 0 - 255): a non-linear trilinear field."""
    src = gum.gumImageSource()
    src.SetImageType(src.NOISY_BLOBS)
    src.SetDimensions(n, n, n)
    src.SetSeed(seed)
    src.SetOutputScalarType(src.FLOAT)
    src.Update()
    return src.GetOutput()


def frog():
    """The committed real crop Data/frog_tissues_64.vti (uint8 labels 0 - 29, spacing 1, 1, 1.5)."""
    import os
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
    from pt_scenes import SRC
    r = vtkXMLImageDataReader()
    r.SetFileName(os.path.join(SRC, "Data", "frog_tissues_64.vti"))
    r.Update()
    img = r.GetOutput()
    img.GetPointData().SetActiveScalars("tissue")
    return img


def view_of(img, parallel=True, azimuth=30.0, elevation=20.0, distance=2.2, scale=0.6):
    """A camera on the image's centre at `distance` times its largest extent (parallel scale
    `scale` times it), with a clipping range that holds the whole volume."""
    b = img.GetBounds()
    centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    size = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    cam = camera(parallel=parallel, azimuth=azimuth, elevation=elevation, distance=distance * size,
                 focal=centre, scale=scale * size)
    cam.SetClippingRange(0.01 * size, (distance + 2.0) * size)
    return cam


def tents(width, centres=(0.35, 0.62), peaks=(0.9, 0.7), unit=0.05, low=0.0, high=1.0):
    """Opacity zero except on tents of full width `width` (a fraction of [low, high]) at the
    given fractions; colour a three-point RGB ramp."""
    prop = vtkVolumeProperty()
    ctf = vtkColorTransferFunction()
    span = high - low
    ctf.AddRGBPoint(low, 1.0, 0.8, 0.2)
    ctf.AddRGBPoint(low + 0.5 * span, 0.9, 0.2, 0.3)
    ctf.AddRGBPoint(high, 0.2, 0.5, 1.0)
    otf = vtkPiecewiseFunction()
    otf.AddPoint(low, 0.0)
    for c, p in zip(centres, peaks):
        otf.AddPoint(low + (c - 0.5 * width) * span, 0.0)
        otf.AddPoint(low + c * span, p)
        otf.AddPoint(low + (c + 0.5 * width) * span, 0.0)
    otf.AddPoint(high, 0.0)
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetInterpolationTypeToLinear()
    return prop


def ramp(unit=0.5, low=0.0, high=1.0, peak=0.6):
    """A smooth opacity ramp from 0 at `low` to `peak` at `high`, colour from red to blue."""
    prop = vtkVolumeProperty()
    ctf = vtkColorTransferFunction()
    ctf.AddRGBPoint(low, 1.0, 0.3, 0.1)
    ctf.AddRGBPoint(high, 0.2, 0.4, 1.0)
    otf = vtkPiecewiseFunction()
    otf.AddPoint(low, 0.0)
    otf.AddPoint(high, peak)
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetInterpolationTypeToLinear()
    return prop


def mapper(mode=0, skipping=True):
    m = gum.gumPreIntegratedVolumeMapper()
    m.SetMode(mode)
    m.SetEmptySpaceSkipping(skipping)
    m.CaptureImageOn()
    return m


def render(img, prop, cam, size=(128, 128), mode=0, skipping=True, setup=None):
    """The mapper's float image (H x W x 4) and the scene."""
    m = mapper(mode, skipping)
    if setup:
        setup(m)
    scene = Scene(img, prop, cam, size=size, mode=mode, mapper=m)
    return scene.render(), scene


def tetrahedral_reference(img, prop, cam, size=(128, 128)):
    """The exact reference of the tetrahedralised grid (= the trilinear field's for fields linear
    in x, y, z)."""
    tets = gum.gumTetrahedralize()
    tets.SetInputData(img)
    tets.Update()
    return reference(tets.GetOutput(), prop, cam, size)


def covered_errors(a, b, threshold=1.0 / 255.0):
    """(max, RMS) in 1/255 over the pixels either image covers (alpha >= threshold)."""
    mask = (a[..., 3] >= threshold) | (b[..., 3] >= threshold)
    if not mask.any():
        return 0.0, 0.0
    d = 255.0 * (a[mask] - b[mask])
    return float(np.abs(d).max()), float(math.sqrt(np.mean(d * d)))
