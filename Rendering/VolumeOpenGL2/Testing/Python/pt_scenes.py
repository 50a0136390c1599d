"""Scenes shared by the pre-integrated projected tetrahedra tests: meshes, the two-ring transfer
function of thesis Fig. 3.3, cameras, rendering through gum's mapper (with the float image it
captured) and through gum's reference renderer."""
import math
import os
import sys

import numpy as np

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (OpenGL render window)
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkRenderer, vtkRenderWindow, vtkVolume,
                                         vtkWindowToImageFilter)
from vtkmodules.util.numpy_support import vtk_to_numpy

import gum

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.environ.get("GUM_SOURCE_DIR", os.path.join(HERE, "..", "..", "..", ".."))
sys.path.insert(0, os.path.join(SRC, "Testing", "Python"))
import gum_image_metrics as metrics  # noqa: E402,F401
from gum_test_grids import generated as mesh  # noqa: E402,F401  (kind, cells, jitter)
from gum_test_grids import reference_rgba, volume_property  # noqa: E402

OUT = os.environ.get("GUM_TEST_OUTPUT", "/tmp")


def two_rings(unit=0.25, scale=1.0, rings=((0.2, 0.035, 0.8), (0.45, 0.035, 0.6))):
    """Thesis Fig. 3.3: opacity zero except on two small intervals of the distance to the
    sphere; each ring a tent (centre, half width, peak opacity)."""
    colours = [(0.0, 1.0, 0.9, 0.3), (0.3, 1.0, 0.3, 0.1), (0.6, 0.2, 0.4, 1.0),
               (1.2, 0.2, 0.8, 1.0)]
    opacities = [(-1.0, 0.0)]
    for c, hw, peak in rings:
        opacities += [(c - hw, 0.0), (c, min(peak * scale, 1.0)), (c + hw, 0.0)]
    opacities.append((2.0, 0.0))
    return volume_property(colours, opacities, unit, linear=True)


def camera(parallel=True, azimuth=30.0, elevation=20.0, distance=5.0, angle=30.0,
           focal=(0.0, 0.0, 0.0), scale=1.25):
    cam = vtkCamera()
    a, e = math.radians(azimuth), math.radians(elevation)
    d = (math.cos(e) * math.sin(a), math.sin(e), math.cos(e) * math.cos(a))
    cam.SetFocalPoint(*focal)
    cam.SetPosition(*(f + distance * x for f, x in zip(focal, d)))
    cam.SetViewUp(0.0, 1.0, 0.0)
    cam.SetParallelProjection(1 if parallel else 0)
    cam.SetParallelScale(scale)
    cam.SetViewAngle(angle)
    cam.SetClippingRange(0.1, 100.0)
    return cam


class Scene:
    """A render window with one volume drawn by gum's mapper (kept alive for re-renders)."""

    def __init__(self, grid, prop, cam, size=(160, 160), mode=0, mapper=None, props=()):
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(*size)
        self.window.SetMultiSamples(0)
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(0.0, 0.0, 0.0)
        self.window.AddRenderer(self.renderer)
        self.mapper = mapper or gum.gumPreIntegratedProjectedTetrahedraMapper()
        self.mapper.SetInputData(grid)
        if hasattr(self.mapper, "SetMode"):  # gum's mapper (VTK's for comparisons otherwise)
            self.mapper.SetMode(mode)
            self.mapper.CaptureImageOn()
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(prop)
        self.renderer.AddVolume(self.volume)
        for p in props:
            self.renderer.AddActor(p)
        self.renderer.SetActiveCamera(cam)
        self.size = size

    def render(self):
        self.window.Render()
        return self.captured()

    def captured(self):
        if not hasattr(self.mapper, "GetCapturedImage"):
            return None
        a = self.mapper.GetCapturedImage()
        w, h = self.mapper.GetCapturedImageSize()
        if a is None or w == 0:
            return None
        return vtk_to_numpy(a).reshape(h, w, 4).astype(np.float64)

    def screenshot(self):
        w2i = vtkWindowToImageFilter()
        w2i.SetInput(self.window)
        w2i.SetInputBufferTypeToRGB()
        w2i.ReadFrontBufferOff()
        w2i.Update()
        img = w2i.GetOutput()
        w, h, _ = img.GetDimensions()
        return vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, 3).astype(np.float64)


def reference(grid, prop, cam, size=(160, 160), mapping=None):
    """gum's exact reference image (float RGBA); `mapping`: an OpacityMapping, default the
    renderer's (LINEAR_ATTENUATION)."""
    return reference_rgba(grid, prop, cam, size, mapping)


def constant_scalars(grid, value=0.5):
    """A copy of grid whose point scalars are all `value` (a scalar range of zero width)."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    out = grid.NewInstance()
    out.DeepCopy(grid)
    a = vtkDoubleArray()
    a.SetName("constant")
    a.SetNumberOfTuples(out.GetNumberOfPoints())
    a.Fill(value)
    out.GetPointData().SetScalars(a)
    return out


def alternating_colour_nodes(prop, lo, hi, count):
    """Replaces prop's colour function by `count` RGB nodes evenly over [lo, hi], alternating red
    and blue (each node a control point), in one call: as many AddRGBPoint calls re-sort the
    nodes each time (36 s of processor time for 21855 nodes)."""
    table = []
    for k in range(count):
        table += [k % 2, 0.5, 1 - k % 2]
    prop.GetRGBTransferFunction().BuildFunctionFromTable(lo, hi, count, table)
    return prop


def errors(a, b):
    """(max, RMS) of two float RGBA images in [0, 1], in 1/255."""
    return metrics.max_error(255.0 * a, 255.0 * b), metrics.rms_error(255.0 * a, 255.0 * b)
