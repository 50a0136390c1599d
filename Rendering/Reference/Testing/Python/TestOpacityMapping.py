#!/usr/bin/env python3
"""gumReferenceRenderer's opacity convention and transfer-function input (issue 13).

* OpacityMapping LINEAR_ATTENUATION (tau = o / u) shows the same volume as VTK's
  vtkProjectedTetrahedraMapper (ParaView's Volume representation of an unstructured grid) on a
  smooth opacity ramp; TRANSMITTANCE (tau = -ln(1 - o) / u) is rejected by
  the same bound;
* transfer functions a user may give: thousands of control points (converted in linear time),
  NaN control points, zero or negative unit distance, a scalar range of zero width, colour
  spaces other than RGB (converted once, the added points counted, no warning).
"""
import math
import os
import sys
import unittest

import numpy as np

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkRenderingCore import vtkCamera, vtkColorTransferFunction, vtkVolumeProperty
from vtkmodules.util.numpy_support import vtk_to_numpy

import gum

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.environ.get("GUM_SOURCE_DIR", os.path.join(HERE, "..", "..", "..", ".."))
sys.path.insert(0, os.path.join(SRC, "Testing", "Python"))
from gum_test_grids import generated, observe, reference_rgba, volume_property  # noqa: E402


def ramp_property(lo, hi, opacity, unit):
    """Colour blue -> orange and opacity 0 -> `opacity`, both linear over [lo, hi]."""
    return volume_property([(lo, 0.1, 0.3, 0.9), (hi, 0.9, 0.4, 0.1)], [(lo, 0.0), (hi, opacity)],
                           unit)


def rgba(renderer):
    out = renderer.GetOutput()
    w, h, _ = out.GetDimensions()
    return vtk_to_numpy(out.GetPointData().GetArray("gumRGBA")).reshape(h, w, 4).astype(np.float64)


def reference(grid, prop, cam, size, mapping=None):
    return reference_rgba(grid, prop, cam, (size, size), mapping)


def projected_tetrahedra(grid, prop, size):
    """VTK's vtkProjectedTetrahedraMapper image (8-bit RGB over black) and its camera."""
    from vtkmodules.vtkRenderingCore import (vtkRenderer, vtkRenderWindow, vtkVolume,
                                             vtkWindowToImageFilter)
    from vtkmodules.vtkRenderingVolume import vtkProjectedTetrahedraMapper
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
    mapper = vtkProjectedTetrahedraMapper()
    mapper.SetInputData(grid)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    ren = vtkRenderer()
    ren.AddVolume(volume)
    ren.SetBackground(0, 0, 0)
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(size, size)
    win.AddRenderer(ren)
    cam = ren.GetActiveCamera()
    cam.SetParallelProjection(1)
    ren.ResetCamera()
    cam.Azimuth(25)
    cam.Elevation(20)
    ren.ResetCamera()
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    out = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).reshape(size, size, 3)
    kept = vtkCamera()
    kept.DeepCopy(cam)
    return out.astype(np.float64), kept


def covered_rms(mine, shown):
    """RMS of gum (float, scaled to 1/255) - VTK (8 bit) over the pixels either covers."""
    covered = (mine[:, :, 3] > 0) | (shown.max(axis=2) > 0)
    d = mine[:, :, :3][covered] * 255.0 - shown[covered]
    return float(np.sqrt((d ** 2).mean()))


class TestOpacityMapping(unittest.TestCase):
    @unittest.skipUnless(os.environ.get("DISPLAY"), "no X display (run under scripts/with-xvfb.sh)")
    def test_linear_attenuation_matches_vtk_projected_tetrahedra(self):
        # convex mesh (cube of 8000 cells), ramp to opacity 0.9 per unit distance 2, 128^2,
        # parallel. Measured (VTK 9.2, llvmpipe): LINEAR_ATTENUATION 0.87/255 RMS over covered pixels,
        # TRANSMITTANCE 6.08/255; perspective 1.33 / 6.32 (a few silhouette pixels differ by
        # ~50/255 in both, VTK's clipping). The bound 1.5 keeps a margin and rejects the other
        # mapping by a factor 4.
        grid = generated(gum.gumMeshSource.SPHERE_DISTANCE, 8000)
        lo, hi = grid.GetPointData().GetScalars().GetRange()
        prop = ramp_property(lo, hi, 0.9, 2.0)
        size = 128
        shown, cam = projected_tetrahedra(grid, prop, size)
        R = gum.gumReferenceRenderer
        linear = covered_rms(reference(grid, prop, cam, size, R.LINEAR_ATTENUATION), shown)
        other = covered_rms(reference(grid, prop, cam, size, R.TRANSMITTANCE), shown)
        print("RMS against vtkProjectedTetrahedraMapper: LINEAR_ATTENUATION %.2f/255, "
              "TRANSMITTANCE %.2f/255" % (linear, other))
        self.assertLessEqual(linear, 1.5)
        self.assertGreater(other, 1.5)


class TestTransferFunctionInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.cube = generated(gum.gumMeshSource.SPHERE_DISTANCE, 3000)  # [-1, 1]^3
        cls.lo, cls.hi = cls.cube.GetPointData().GetScalars().GetRange()
        cam = vtkCamera()
        cam.SetPosition(0.0, 0.0, 5.0)
        cam.SetFocalPoint(0.0, 0.0, 0.0)
        cam.SetViewUp(0, 1, 0)
        cam.SetParallelProjection(1)
        cam.SetParallelScale(1.2)
        cls.camera = cam

    def render(self, prop, grid=None, size=16):
        r = gum.gumReferenceRenderer()
        r.SetOpacityMappingToLinearAttenuation()
        r.SetInputData(self.cube if grid is None else grid)
        r.SetVolumeProperty(prop)
        r.SetCamera(self.camera)
        r.SetSize(size, size)
        m = observe(r)
        observe(r.GetExecutive())  # its "returned failure" follows each expected error
        r.Update()
        return r, rgba(r), m

    def test_thousands_of_control_points(self):
        # 5000 colour and 5000 opacity nodes: the conversion is linear in the node count (it
        # was quadratic: 1000 nodes took 2.9 s, 2000 8.2 s of processor time, so this took about
        # a minute; now 8000 nodes take 0.05 s). Every node is kept, the image is finite and not
        # empty. (The render itself costs in proportion to the nodes each ray crosses.)
        n = 5000
        ctf = vtkColorTransferFunction()
        otf = vtkPiecewiseFunction()
        xs = np.linspace(self.lo, self.hi, n)
        # AddRGBPoints / AddPoint one by one re-sort in VTK (quadratic there): fill by arrays
        ctf.FillFromDataPointer(n, np.column_stack(
            [xs, (np.arange(n) % 3) / 2.0, (np.arange(n) % 5) / 4.0,
             (np.arange(n) % 7) / 6.0]).ravel().tolist())
        otf.FillFromDataPointer(n, np.column_stack([xs, (np.arange(n) % 11) / 10.0]).ravel().tolist())
        prop = vtkVolumeProperty()
        prop.SetColor(ctf)
        prop.SetScalarOpacity(otf)
        r, img, m = self.render(prop, size=6)
        self.assertEqual(m.errors, [])
        self.assertEqual(m.warnings, [])
        self.assertGreaterEqual(r.GetNumberOfControlPoints(), 2 * n)
        self.assertTrue(np.isfinite(img).all())
        self.assertGreater(img[:, :, 3].max(), 0.1)
        print("%d nodes: rendered in %.2f s" % (n, r.GetRenderTime()))

    def test_nan_control_point(self):
        prop = ramp_property(self.lo, self.hi, 0.5, 1.0)
        prop.GetScalarOpacity().AddPoint(0.5 * (self.lo + self.hi), float("nan"))
        _, img, m = self.render(prop)
        self.assertEqual(len(m.errors), 1, m)
        self.assertIn("NaN", m.errors[0])
        self.assertEqual(np.abs(img).max(), 0.0, "a defined (transparent) image")

    def test_zero_and_negative_unit_distance(self):
        for unit in (0.0, -1.0):
            prop = ramp_property(self.lo, self.hi, 0.5, 1.0)
            prop.SetScalarOpacityUnitDistance(unit)
            _, img, m = self.render(prop)
            self.assertEqual(len(m.errors), 1, (unit, m))
            self.assertIn("unit distance", m.errors[0])
            self.assertEqual(np.abs(img).max(), 0.0)

    def test_scalar_range_of_zero_width(self):
        # every point has the scalar 0.25: the volume is homogeneous, alpha = 1 - exp(-o / u L)
        # with the chord L = 2 of the cube through the image centre (parallel view along z)
        grid = generated(gum.gumMeshSource.SPHERE_DISTANCE, 3000)
        s = vtkDoubleArray()
        s.SetName("constant")
        s.SetNumberOfTuples(grid.GetNumberOfPoints())
        s.Fill(0.25)
        grid.GetPointData().SetScalars(s)
        prop = ramp_property(0.0, 1.0, 0.8, 2.0)
        _, img, m = self.render(prop, grid)
        self.assertEqual(m.errors, [])
        expected = -math.expm1(-(0.8 * 0.25) / 2.0 * 2.0)
        self.assertAlmostEqual(img[8, 8, 3], expected, 6)

    def test_colour_space_converted_once_and_counted(self):
        # HSV and Diverging colour maps become RGB control points within the conversion's
        # tolerance (1e-4); the added points are counted, nothing is printed. An RGB map with a
        # linear opacity (LINEAR_ATTENUATION keeps it linear) adds none.
        rgb = ramp_property(self.lo, self.hi, 0.5, 1.0)
        r, _, m = self.render(rgb)
        self.assertEqual(r.GetNumberOfAddedControlPoints(), 0)
        self.assertEqual(m.warnings, [])
        for space in ("HSV", "Diverging", "Lab"):
            prop = ramp_property(self.lo, self.hi, 0.5, 1.0)
            getattr(prop.GetRGBTransferFunction(), "SetColorSpaceTo" + space)()
            r, img, m = self.render(prop)
            self.assertEqual(m.warnings, [], space)
            self.assertGreater(r.GetNumberOfAddedControlPoints(), 4, space)
            self.assertTrue(np.isfinite(img).all())

    def test_colour_space_within_the_stated_tolerance(self):
        # the converted RGB control points follow VTK's HSV, Diverging (ParaView's default) and
        # Lab curves within the adapter's tolerance (1e-4, checked there at the quarter points of
        # each chord; here at 2001 scalars, between those checks too): the colour of a
        # point-like segment (s, s, l -> 0) is C / alpha = c(s). A straight RGB line between the
        # end colours (what ignoring the colour space gives) is off by far more, so the bound
        # can fail. The points added are counted (gumReferenceRenderer's statistics).
        for space in ("HSV", "Diverging", "Lab"):
            prop = ramp_property(0.0, 1.0, 0.5, 1.0)
            prop.GetScalarOpacity().RemoveAllPoints()
            prop.GetScalarOpacity().AddPoint(0.0, 0.5)
            ctf = prop.GetRGBTransferFunction()
            getattr(ctf, "SetColorSpaceTo" + space)()
            t = gum.gumPreIntegrationTable()
            t.SetVolumeProperty(prop)
            t.SetScalarRange(0.0, 1.0)
            t.SetScalarResolution(2)
            t.SetLengthResolution(2)
            t.SetOpacityMapping(gum.gumPreIntegrationTable.LINEAR_ATTENUATION)
            self.assertTrue(t.Update())
            rgba = [0.0] * 4
            worst = worst_straight = 0.0
            c0, c1 = np.array(ctf.GetColor(0.0)), np.array(ctf.GetColor(1.0))
            for s in np.linspace(0.0, 1.0, 2001):
                t.Integrate(s, s, 1e-6, rgba)
                mine = np.array(rgba[:3]) / rgba[3]
                vtk = np.array(ctf.GetColor(s))
                worst = max(worst, float(np.abs(mine - vtk).max()))
                worst_straight = max(worst_straight,
                                     float(np.abs((1 - s) * c0 + s * c1 - vtk).max()))
            r, _, m = self.render(prop)
            added = r.GetNumberOfAddedControlPoints()
            print("%s map: converted within %.2e of VTK's curve with %d added control points (a "
                  "straight RGB line: %.2f)" % (space, worst, added, worst_straight))
            self.assertLessEqual(worst, 1.1e-4, space)
            self.assertGreater(worst_straight, 1.1e-4, space)
            self.assertGreater(added, 0, space)
            self.assertEqual(m.warnings, [], space)

if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]] + sys.argv[1:], verbosity=2)
