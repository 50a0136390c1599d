#!/usr/bin/env python3
"""Which opacity convention makes VTK's own image-data volume mapper show the same volume as
gumReferenceRenderer (issue 18: the default of gum's image-data mapper follows it).

vtkOpenGLGPUVolumeRayCastMapper (what ParaView's vtkSmartVolumeMapper uses for image data on a
GPU) corrects the scalar opacity o for its sample distance d as 1 - (1 - o)^(d / u): that is
the TRANSMITTANCE convention, tau = -ln(1 - o) / u. On a smooth ramp at a small sample distance
its 8-bit image agrees with the TRANSMITTANCE reference to about the 8-bit rounding (0.29/255
RMS for uniform rounding), while LINEAR_ATTENUATION (tau = o / u, VTK's unstructured-grid
convention) is 2.5/255 away; the bound below lies between them.
"""
import os
import sys
import unittest

import numpy as np

from vtkmodules.vtkRenderingCore import vtkCamera


HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from TestImageReference import R, blobs, ramp_property, render  # noqa: E402
from TestOpacityMapping import covered_rms  # noqa: E402

# measured (VTK 9.2 of ParaView 5.11, Mesa llvmpipe, 32^3 noisy blobs, ramp to opacity 0.9 per
# unit distance 4, 128^2): sample distance 0.05, parallel: TRANSMITTANCE 0.31/255 RMS over the
# covered pixels, LINEAR_ATTENUATION 2.63/255; perspective 0.30 / 2.45; at sample distance 0.25
# 0.39 / 2.58, at 1.0 1.21 / 2.63. vtkSmartVolumeMapper at its own sample distance: 0.33 / 2.61.
BOUND = 0.8


def vtk_gpu(data, prop, cam, size, distance=None):
    """VTK's image of the volume, 8-bit RGB over black; distance None: vtkSmartVolumeMapper at its
    own sample distance (what ParaView shows), else vtkOpenGLGPUVolumeRayCastMapper at it."""
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    from vtkmodules.vtkRenderingCore import (vtkRenderer, vtkRenderWindow, vtkVolume,
                                             vtkWindowToImageFilter)
    from vtkmodules.vtkRenderingVolumeOpenGL2 import (vtkOpenGLGPUVolumeRayCastMapper,
                                                      vtkSmartVolumeMapper)
    from vtkmodules.util.numpy_support import vtk_to_numpy
    if distance is None:
        mapper = vtkSmartVolumeMapper()
        mapper.SetRequestedRenderModeToGPU()
    else:
        mapper = vtkOpenGLGPUVolumeRayCastMapper()
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(distance)
    mapper.SetInputData(data)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    ren = vtkRenderer()
    ren.AddVolume(volume)
    ren.SetBackground(0, 0, 0)
    ren.SetActiveCamera(cam)
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetMultiSamples(0)
    win.SetSize(size, size)
    win.AddRenderer(ren)
    ren.ResetCameraClippingRange()
    win.Render()
    if distance is None:
        assert mapper.GetLastUsedRenderMode() == mapper.GPURenderMode, "not the GPU mapper"
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    out = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())
    return out.reshape(size, size, 3).astype(np.float64)


def scene(parallel):
    data = blobs((32, 32, 32))
    lo, hi = data.GetPointData().GetScalars().GetRange()
    prop = ramp_property(lo, hi, 0.9, 4.0)
    prop.SetInterpolationTypeToLinear()
    c = 15.5
    cam = vtkCamera()
    cam.SetFocalPoint(c, c, c)
    cam.SetPosition(c + 70.4, c + 48.0, c + 96.0)
    cam.SetViewUp(0, 1, 0)
    cam.SetParallelProjection(1 if parallel else 0)
    cam.SetParallelScale(28.8)
    cam.SetViewAngle(30)
    return data, prop, cam


class TestImageOpacityMapping(unittest.TestCase):
    @unittest.skipUnless(os.environ.get("DISPLAY"), "no X display (run under scripts/with-xvfb.sh)")
    def test_transmittance_matches_vtk_gpu_ray_caster(self):
        size = 128
        for parallel, distance in ((True, 0.05), (False, 0.05), (True, None)):
            data, prop, cam = scene(parallel)
            shown = vtk_gpu(data, prop, cam, size, distance)
            rms = {}
            for mapping in (R.TRANSMITTANCE, R.LINEAR_ATTENUATION):
                img, _, _ = render(data, prop, cam, (size, size), mapping)
                rms[mapping] = covered_rms(img, shown)
            print("%s, sample distance %s: RMS against VTK's GPU ray caster TRANSMITTANCE "
                  "%.2f/255, LINEAR_ATTENUATION %.2f/255"
                  % ("parallel" if parallel else "perspective",
                     "(vtkSmartVolumeMapper's)" if distance is None else distance,
                     rms[R.TRANSMITTANCE], rms[R.LINEAR_ATTENUATION]))
            self.assertLessEqual(rms[R.TRANSMITTANCE], BOUND)
            self.assertGreater(rms[R.LINEAR_ATTENUATION], BOUND)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]] + sys.argv[1:], verbosity=2)
