#!/usr/bin/env python3
"""gumReferenceRenderer and gumImageMetrics from Python.

* metrics on images with known errors;
* the renderer against closed forms (constant extinction: alpha = 1 - exp(-tau L) per pixel,
  L the analytic chord of the cube), both opacity mappings, orthographic and perspective;
* the renderer against VTK's vtkUnstructuredGridVolumeRayCastMapper +
  vtkUnstructuredGridLinearRayIntegrator on a piecewise-linear transfer function: within
  1/255 on every pixel of a convex mesh, once VTK's known traps are accounted for (see
  Documentation/algorithms/reference-renderer.md), and with the trap not worked around the same
  comparison fails; on non-convex meshes the differences are counted and printed.
"""
import math
import os
import sys
import unittest

import numpy as np

from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkCamera, vtkColorTransferFunction, vtkVolumeProperty
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import gum

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.environ.get("GUM_SOURCE_DIR", os.path.join(HERE, "..", "..", "..", ".."))
sys.path.insert(0, os.path.join(SRC, "Testing", "Python"))
import gum_image_metrics  # noqa: E402
from gum_test_grids import generated as mesh  # noqa: E402  (kind, cells, jitter)


def image(a):
    """vtkImageData of an H x W x C array (its own dtype)."""
    a = np.ascontiguousarray(a)
    h, w, c = a.shape
    im = vtkImageData()
    im.SetDimensions(w, h, 1)
    im.GetPointData().SetScalars(numpy_to_vtk(a.reshape(h * w, c), deep=1))
    return im


def rgba(renderer):
    out = renderer.GetOutput()
    w, h, _ = out.GetDimensions()
    return vtk_to_numpy(out.GetPointData().GetArray("gumRGBA")).reshape(h, w, 4).astype(np.float64)


def box_chord(origin, direction, lo, hi):
    """Length of origin + t direction, t >= 0, inside the box [lo, hi]^3."""
    t0, t1 = 0.0, math.inf
    for k in range(3):
        if direction[k] == 0.0:
            if not lo <= origin[k] <= hi:
                return 0.0
            continue
        u = (lo - origin[k]) / direction[k]
        v = (hi - origin[k]) / direction[k]
        t0, t1 = max(t0, min(u, v)), min(t1, max(u, v))
    return max(0.0, t1 - t0)


def pixel_ray(cam, w, h, x, y):
    """The ray of gum::Camera through image point (x, y) (pixels from the lower-left corner)."""
    p = np.array(cam.GetPosition())
    d = np.array(cam.GetFocalPoint()) - p
    d /= np.linalg.norm(d)
    right = np.cross(d, np.array(cam.GetViewUp()))
    right /= np.linalg.norm(right)
    up = np.cross(right, d)
    u, v = 2.0 * x / w - 1.0, 2.0 * y / h - 1.0
    if cam.GetParallelProjection():
        s = cam.GetParallelScale()
        return p + u * (w / h) * s * right + v * s * up, d
    t = math.tan(math.radians(cam.GetViewAngle()) / 2)
    r = d + u * (w / h) * t * right + v * t * up
    return p, r / np.linalg.norm(r)


class TestImageMetrics(unittest.TestCase):
    def test_known_errors(self):
        a = np.zeros((12, 16, 3), np.uint8)
        a[:, :, 0] = np.arange(16)[None, :] * 10
        b = a.copy()
        b[3, 4, 1] = 40
        M = gum.gumImageMetrics
        self.assertEqual(M.MaxError(image(a), image(a)), 0.0)
        self.assertEqual(M.SSIM(image(a), image(a)), 1.0)
        self.assertEqual(M.MaxError(image(a), image(b)), 40.0)
        self.assertAlmostEqual(M.RMSError(image(a), image(b)), 40.0 / math.sqrt(12 * 16 * 3), 12)
        self.assertEqual(M.ChannelMaxError(image(a), image(b), 1, 1.0), 40.0)
        self.assertEqual(M.ChannelMaxError(image(a), image(b), 0, 1.0), 0.0)
        # float images in [0, 1] are scaled by 255 by default
        fa, fb = image(a.astype(np.float32) / 255), image(b.astype(np.float32) / 255)
        self.assertAlmostEqual(M.MaxError(fa, fb), 40.0, 4)
        self.assertAlmostEqual(M.PercentileError(image(a), image(b), 100.0), 40.0, 12)
        self.assertEqual(M.PercentileError(image(a), image(b), 50.0), 0.0)
        self.assertEqual(M.MaxError(image(a), image(a[:6])), -1.0, "different sizes")
        # the Python module returns the same numbers (it calls gumImageMetrics)
        self.assertEqual(gum_image_metrics.max_error(a, b), 40.0)
        self.assertAlmostEqual(gum_image_metrics.ssim(a, b), M.SSIM(image(a), image(b)), 12)


class TestReferenceRenderer(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.cube = mesh(gum.gumMeshSource.SPHERE_DISTANCE, 3000)  # [-1, 1]^3

    def constant_property(self, opacity, unit):
        ctf = vtkColorTransferFunction()
        ctf.AddRGBPoint(0.0, 0.2, 0.6, 1.0)
        otf = vtkPiecewiseFunction()
        otf.AddPoint(0.0, opacity)
        prop = vtkVolumeProperty()
        prop.SetColor(ctf)
        prop.SetScalarOpacity(otf)
        prop.SetScalarOpacityUnitDistance(unit)
        return prop

    def test_constant_extinction_closed_form(self):
        w, h = 24, 20
        for parallel in (True, False):
            for mapping in ("linear", "transmittance"):
                cam = vtkCamera()
                cam.SetPosition(3.0, -4.0, 2.5)
                cam.SetFocalPoint(0.1, 0.05, -0.1)
                cam.SetViewUp(0, 0, 1)
                cam.SetParallelProjection(parallel)
                cam.SetParallelScale(1.6)
                cam.SetViewAngle(35)
                r = gum.gumReferenceRenderer()
                r.SetInputData(self.cube)
                r.SetVolumeProperty(self.constant_property(0.3, 0.5))
                r.SetCamera(cam)
                r.SetSize(w, h)
                if mapping == "linear":
                    r.SetOpacityMappingToLinearAttenuation()
                    tau = 0.3 / 0.5
                else:
                    r.SetOpacityMappingToTransmittance()
                    tau = -math.log(1 - 0.3) / 0.5
                r.Update()
                img = rgba(r)
                self.assertEqual(img.shape, (h, w, 4))
                hit = 0
                for j in range(h):
                    for i in range(w):
                        o, d = pixel_ray(cam, w, h, i + 0.5, j + 0.5)
                        alpha = -math.expm1(-tau * box_chord(o, d, -1.0, 1.0))
                        self.assertAlmostEqual(img[j, i, 3], alpha, 6, (parallel, mapping, i, j))
                        self.assertAlmostEqual(img[j, i, 2], alpha, 6)  # blue 1.0
                        self.assertAlmostEqual(img[j, i, 0], 0.2 * alpha, 6)
                        hit += alpha > 0
                self.assertGreater(hit, 150)
                self.assertEqual(r.GetNumberOfHitRays(), hit)
                self.assertEqual(r.GetNumberOfStuckWalks(), 0)

    def test_pixel_cells(self):
        r = gum.gumReferenceRenderer()
        ids = vtkIdList()
        self.assertEqual(r.GetPixelCells(0, 0, ids), -1, "before an update")
        r.SetInputData(self.cube)
        r.SetVolumeProperty(self.constant_property(0.3, 1.0))
        cam = vtkCamera()
        cam.SetPosition(0.2, 0.1, 5.0)
        r.SetCamera(cam)
        r.SetSize(8, 8)
        r.Update()
        fd = r.GetOutput().GetFieldData()
        total = 0
        for j in range(8):
            for i in range(8):
                n = r.GetPixelCells(i, j, ids)
                self.assertEqual(n, ids.GetNumberOfIds())
                total += n
        self.assertEqual(total, fd.GetArray("gumNumberOfSegments").GetValue(0))
        self.assertEqual(r.GetNumberOfSegments(), total)
        self.assertEqual(r.GetPixelCells(8, 0, ids), -1, "outside the image")


# ---- VTK's unstructured-grid ray caster -------------------------------------------------------

def vtk_render(grid, prop, parallel, size, focal_shift):
    """VTK's image of the grid (8-bit RGB read back) and the camera it used."""
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    from vtkmodules.vtkRenderingVolume import (vtkUnstructuredGridLinearRayIntegrator,
                                               vtkUnstructuredGridVolumeRayCastMapper)
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
    mapper = vtkUnstructuredGridVolumeRayCastMapper()
    mapper.SetInputData(grid)
    mapper.SetRayIntegrator(vtkUnstructuredGridLinearRayIntegrator())
    mapper.AutoAdjustSampleDistancesOff()
    mapper.SetImageSampleDistance(1.0)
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
    cam.SetParallelProjection(parallel)
    ren.ResetCamera()
    cam.Azimuth(25)
    cam.Elevation(20)
    ren.ResetCamera()
    # move the view off the mesh's centre, which the symmetric generated meshes have on grid
    # lines: VTK fails on rays exactly through vertices and edges (see the documentation)
    f, p = cam.GetFocalPoint(), cam.GetPosition()
    s = (focal_shift, -0.7 * focal_shift, 0.3 * focal_shift)
    cam.SetFocalPoint(*(f[k] + s[k] for k in range(3)))
    cam.SetPosition(*(p[k] + s[k] for k in range(3)))
    ren.ResetCameraClippingRange()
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


def vtk_display(rays):
    """What VTK shows of a ray image: its rays are cast through pixel corners (texel k at
    normalised position 2k / N - 1), truncated to 8 bits, and drawn as a texture with linear
    filtering stretched over the viewport, so screen pixel X samples texel (X + 0.5)(N - 1) / N."""
    q = np.clip(np.floor(rays * 255.0), 0, 255)
    n = q.shape[0]
    t = (np.arange(n) + 0.5) * (n - 1) / n
    k = np.minimum(np.floor(t).astype(int), n - 2)
    f = t - k
    r = (1 - f)[None, :, None] * q[:, k] + f[None, :, None] * q[:, k + 1]
    r = (1 - f)[:, None, None] * r[k] + f[:, None, None] * r[k + 1]
    return np.floor(r + 0.5)


def piecewise_property(lo, hi, fix_vtk_trap):
    ctf = vtkColorTransferFunction()
    ctf.AddRGBPoint(lo, 0.1, 0.2, 0.9)
    ctf.AddRGBPoint(lo + 0.5 * (hi - lo), 0.9, 0.9, 0.2)
    ctf.AddRGBPoint(hi, 0.9, 0.1, 0.1)
    otf = vtkPiecewiseFunction()
    points = [(0.0, 0.0), (0.3, 0.9), (0.45, 0.1), (0.7, 0.6), (1.0, 0.2)]
    for x, o in points:
        otf.AddPoint(lo + x * (hi - lo), o)
    if fix_vtk_trap:
        # VTK 9.2's linear integrator splits segments only at colour nodes (its collection of
        # opacity nodes stops after the first): give the colour function a node, at its own
        # colour, at every opacity node; the colour function itself is unchanged
        for x, _ in points:
            s = lo + x * (hi - lo)
            ctf.AddRGBPoint(s, *ctf.GetColor(s))
    prop = vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(2.0)
    return prop


def gum_display(grid, prop, cam, size, offset=(0.0, 0.0), attenuation=True):
    """gum's image as VTK would display it, and its largest alpha."""
    r = gum.gumReferenceRenderer()
    r.SetInputData(grid)
    r.SetVolumeProperty(prop)
    r.SetCamera(cam)
    r.SetSize(size, size)
    if attenuation:
        r.SetOpacityMappingToLinearAttenuation()  # VTK's integrators read opacity so
    else:
        r.SetOpacityMappingToTransmittance()
    r.SetPixelOffset(*offset)                     # VTK casts through pixel corners: (0, 0)
    r.Update()
    return vtk_display(rgba(r)[:, :, :3]), float(rgba(r)[:, :, 3].max())


def compare_with_vtk(kind, parallel, fix_vtk_trap=True, size=96, cells=8000, shift=0.0123457,
                     variants=()):
    """Per-pixel max |gum - VTK| over RGB in 1/255 (displayed images), gum's largest alpha, and
    the same difference for each wrong gum rendering in `variants` (keyword dicts of
    gum_display, plus 'unit_distance' to render gum with another opacity unit distance)."""
    grid = mesh(kind, cells)
    lo, hi = grid.GetPointData().GetScalars().GetRange()
    prop = piecewise_property(lo, hi, fix_vtk_trap)
    shown, cam = vtk_render(grid, prop, parallel, size, shift)
    mine, alpha = gum_display(grid, prop, cam, size)
    wrong = []
    for v in variants:
        v = dict(v)
        unit = v.pop("unit_distance", None)
        p = prop
        if unit is not None:
            p = vtkVolumeProperty()
            p.DeepCopy(prop)
            p.SetScalarOpacityUnitDistance(unit)
        w, _ = gum_display(grid, p, cam, size, **v)
        wrong.append(np.abs(w - shown).max(axis=2))
    diff = np.abs(mine - shown).max(axis=2)
    return (diff, alpha, wrong) if variants else (diff, alpha)


def can_render():
    return bool(os.environ.get("DISPLAY"))


@unittest.skipUnless(can_render(), "no X display (run under scripts/with-xvfb.sh)")
class TestAgainstVTKRayCaster(unittest.TestCase):
    def report(self, name, diff):
        print("%s: max %d/255, pixels > 1/255: %d of %d, differing: %d"
              % (name, diff.max(), (diff > 1).sum(), diff.size, (diff > 0).sum()))

    def assert_close(self, name, diff, parallel):
        if parallel:
            self.assertLessEqual(diff.max(), 1.0, name)
        else:
            # VTK interpolates the scalar at a face crossing with barycentric weights taken in
            # normalised device coordinates, which perspective does not preserve: a few pixels
            # where the transfer function is steep differ by 2/255 (fewer on finer meshes)
            self.assertLessEqual(diff.max(), 2.0, name)
            self.assertLessEqual((diff > 1).sum(), diff.size // 1000, name)

    # gum renderings that are wrong by a little, each of which the thresholds must reject:
    # rays through pixel centres instead of corners (half a pixel off), opacity as
    # transmittance instead of attenuation (tau = -ln(1 - o) / u: up to 2.4x at o = 0.9), and
    # 5 % less extinction (unit distance 2.1 instead of 2)
    WRONG = ({"offset": (0.5, 0.5)}, {"attenuation": False}, {"unit_distance": 2.1})

    def test_convex_mesh_within_one_255th(self):
        for parallel in (True, False):
            diff, alpha, wrong = compare_with_vtk(gum.gumMeshSource.SPHERE_DISTANCE, parallel,
                                                  variants=self.WRONG)
            name = "SphereDistance (convex) %s" % ("ortho" if parallel else "perspective")
            self.report(name, diff)
            self.assertLess(alpha, 0.99, "VTK stops compositing at alpha 0.99: stay below it")
            self.assertGreater(alpha, 0.3, "the image is not nearly empty")
            self.assert_close(name, diff, parallel)
            for variant, d in zip(self.WRONG, wrong):
                self.report("%s, wrong gum image %s" % (name, variant), d)
                with self.assertRaises(AssertionError, msg="%s %s" % (name, variant)):
                    self.assert_close(name, d, parallel)

    def test_convex_perspective_fine_mesh_within_one_255th(self):
        """In perspective VTK's scalar interpolation at face crossings (in normalised device
        coordinates) errs by up to 2/255 on the 8 k-tet mesh; on 30 k tets (smaller cells) the
        two agree within 1/255 there too (measured: max 1/255 at 30 k and 100 k tets)."""
        diff, alpha, wrong = compare_with_vtk(gum.gumMeshSource.SPHERE_DISTANCE, False,
                                              cells=30000, variants=({"unit_distance": 2.1},))
        name = "SphereDistance (convex, 30 k tets) perspective"
        self.report(name, diff)
        self.assertLess(alpha, 0.99)
        self.assertLessEqual(diff.max(), 1.0, name)
        self.report(name + ", wrong gum image (5 % less extinction)", wrong[0])
        self.assertGreater(wrong[0].max(), 1.0, "the 1/255 criterion rejects a wrong image")

    def test_vtk_opacity_trap_is_visible(self):
        diff, _ = compare_with_vtk(gum.gumMeshSource.SPHERE_DISTANCE, True, fix_vtk_trap=False)
        self.report("SphereDistance, opacity nodes not in the colour function", diff)
        self.assertGreater(diff.max(), 10.0, "without the workaround VTK is far off")

    def test_non_convex_meshes(self):
        for kind, name in ((gum.gumMeshSource.HEAT_SINK, "HeatSink"),
                           (gum.gumMeshSource.TREFOIL_TUBE, "TrefoilTube")):
            for parallel in (True, False):
                diff, _ = compare_with_vtk(kind, parallel)
                label = "%s (non-convex) %s" % (name, "ortho" if parallel else "perspective")
                self.report(label, diff)
                self.assert_close(label, diff, parallel)

    def test_rays_through_vertices(self):
        """Not shifted off the centre, the pixel-corner rays of the middle column pass exactly
        through vertices and edges of these symmetric meshes: VTK loses or doubles material
        there (reported, not asserted: gum's walker is exact there, see TestRayWalker)."""
        for kind, name in ((gum.gumMeshSource.SPHERE_DISTANCE, "SphereDistance"),
                           (gum.gumMeshSource.HEAT_SINK, "HeatSink")):
            diff, _ = compare_with_vtk(kind, False, shift=0.0)
            columns = sorted(set(np.nonzero(diff > 2)[1].tolist()))
            self.report("%s perspective, centred view (columns > 2/255: %s)" % (name, columns),
                        diff)


if __name__ == "__main__":
    unittest.main(verbosity=2)
