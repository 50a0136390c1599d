#!/usr/bin/env python3
"""gumReferenceRenderer on vtkImageData (issue 18, the ground truth of the image-data mappers).

* a field linear in space: trilinear interpolation reproduces it, so the image path must give
  the tetrahedral path's image of the same points split into tetrahedra (both exact), in
  parallel and perspective; a non-linear volume shows the same bound rejecting the tets' field;
* a homogeneous box: alpha = 1 - (1 - o)^(L / u) (TRANSMITTANCE) or 1 - e^(-o L / u)
  (LINEAR_ATTENUATION), each bound rejecting the other convention;
* a synthetic volume (gumImageSource) and the committed real crop Data/frog_tissues_64.vti
  against a numpy brute force (post-classification at 1/200 of a voxel along the same rays);
  the same brute force at one sample per voxel (a GPU ray caster's step) is rejected;
* a rotated direction matrix, and bad input: cell scalars, a 2D image, NaN voxels, a shear.
"""
import math
import os
import sys
import unittest

import numpy as np

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction, vtkPolyData
from vtkmodules.vtkRenderingCore import vtkCamera, vtkColorTransferFunction, vtkVolumeProperty
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import gum

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.environ.get("GUM_SOURCE_DIR", os.path.join(HERE, "..", "..", "..", ".."))
sys.path.insert(0, os.path.join(SRC, "Testing", "Python"))
from gum_test_grids import observe  # noqa: E402

R = gum.gumReferenceRenderer


def volume(values, origin=(0.0, 0.0, 0.0), spacing=(1.0, 1.0, 1.0), name="s"):
    """vtkImageData of a (z, y, x) array of point scalars."""
    nz, ny, nx = values.shape
    im = vtkImageData()
    im.SetDimensions(nx, ny, nz)
    im.SetOrigin(origin)
    im.SetSpacing(spacing)
    a = numpy_to_vtk(np.ascontiguousarray(values).ravel(), deep=1)
    a.SetName(name)
    im.GetPointData().SetScalars(a)
    return im


def blobs(dims, scalar_type=None):
    """gumImageSource's noisy blobs of `dims` points (uint8 unless scalar_type), spacing 1."""
    src = gum.gumImageSource()
    src.SetDimensions(*dims)
    if scalar_type is not None:
        src.SetOutputScalarType(scalar_type)
    src.Update()
    return src.GetOutput()


def field_volume(f, dims, origin, spacing):
    nx, ny, nz = dims
    z, y, x = np.meshgrid(*[origin[a] + spacing[a] * np.arange(dims[a]) for a in (2, 1, 0)],
                          indexing="ij")
    return volume(f(x, y, z).astype(np.float64), origin, spacing)


def ramp_property(lo, hi, opacity, unit, tent=None):
    """Colour blue -> orange, opacity linear 0 -> `opacity` over [lo, hi]; `tent` (relative
    width): a narrow peak of opacity 0.9 at 60 % of the range on top of it."""
    ctf = vtkColorTransferFunction()
    ctf.AddRGBPoint(lo, 0.1, 0.3, 0.9)
    ctf.AddRGBPoint(hi, 0.9, 0.4, 0.1)
    otf = vtkPiecewiseFunction()
    otf.AddPoint(lo, 0.0)
    if tent:
        m, w = lo + 0.6 * (hi - lo), tent * (hi - lo)
        otf.AddPoint(m - w / 2, opacity * 0.6 - 1e-9 * (hi - lo))
        otf.AddPoint(m, 0.9)
        otf.AddPoint(m + w / 2, opacity * 0.6 + 1e-9 * (hi - lo))
    otf.AddPoint(hi, opacity)
    prop = vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(unit)
    return prop


def camera(position, focal, parallel, scale=1.0, angle=30.0, up=(0, 1, 0)):
    cam = vtkCamera()
    cam.SetPosition(position)
    cam.SetFocalPoint(focal)
    cam.SetViewUp(up)
    cam.SetParallelProjection(1 if parallel else 0)
    cam.SetParallelScale(scale)
    cam.SetViewAngle(angle)
    return cam


def render(data, prop, cam, size, mapping=R.LINEAR_ATTENUATION, observe_errors=False):
    r = R()
    r.SetInputData(data)
    r.SetVolumeProperty(prop)
    r.SetCamera(cam)
    r.SetSize(size[0], size[1])
    r.SetOpacityMapping(mapping)
    m = observe(r) if observe_errors else None
    if observe_errors:
        observe(r.GetExecutive())
    r.Update()
    out = r.GetOutput()
    w, h, _ = out.GetDimensions()
    img = vtk_to_numpy(out.GetPointData().GetArray("gumRGBA")).reshape(h, w, 4).astype(np.float64)
    return img, r, m


def pixel_ray(cam, size, i, j):
    """gum::PixelRay through the centre of pixel (i, j) (row 0 at the bottom)."""
    w, h = size
    pos, fp = np.array(cam.GetPosition()), np.array(cam.GetFocalPoint())
    d = (fp - pos) / np.linalg.norm(fp - pos)
    right = np.cross(d, cam.GetViewUp())
    right /= np.linalg.norm(right)
    up = np.cross(right, d)
    u, v = 2.0 * (i + 0.5) / w - 1.0, 2.0 * (j + 0.5) / h - 1.0
    if cam.GetParallelProjection():
        s = cam.GetParallelScale()
        return pos + u * (w / h) * s * right + v * s * up, d
    t = math.tan(math.radians(cam.GetViewAngle()) / 2)
    r = d + u * (w / h) * t * right + v * t * up
    return pos, r / np.linalg.norm(r)


def node(function, k, n):
    v = [0.0] * n
    function.GetNodeValue(k, v)
    return v


def brute_force(data, prop, cam, size, i, j, step, mapping=R.LINEAR_ATTENUATION):
    """The pixel by post-classification at `step` (world length) along its ray: trilinear
    samples, VTK's piecewise-linear RGB colour and opacity (np.interp), each step homogeneous."""
    nx, ny, nz = data.GetDimensions()
    values = vtk_to_numpy(data.GetPointData().GetScalars()).astype(np.float64).reshape(nz, ny, nx)
    lo, sp = np.array(data.GetOrigin()), np.array(data.GetSpacing())
    hi = lo + sp * (np.array([nx, ny, nz]) - 1)
    o, d = pixel_ray(cam, size, i, j)
    t0, t1 = 0.0, math.inf
    for a in range(3):
        if d[a] == 0.0:
            if not lo[a] <= o[a] <= hi[a]:
                return np.zeros(4)
            continue
        ta, tb = sorted(((lo[a] - o[a]) / d[a], (hi[a] - o[a]) / d[a]))
        t0, t1 = max(t0, ta), min(t1, tb)
    if not t1 > t0:
        return np.zeros(4)
    n = max(1, int(math.ceil((t1 - t0) / step)))
    h = (t1 - t0) / n
    t = t0 + (np.arange(n) + 0.5) * h
    q = (o[None, :] + t[:, None] * d[None, :] - lo) / sp
    dims = np.array([nx, ny, nz])
    q = np.clip(q, 0.0, dims - 1)
    i0 = np.minimum(np.floor(q).astype(int), dims - 2)
    f = q - i0
    s = np.zeros(n)
    for c in range(8):
        bx, by, bz = c & 1, (c >> 1) & 1, (c >> 2) & 1
        wgt = ((f[:, 0] if bx else 1 - f[:, 0]) * (f[:, 1] if by else 1 - f[:, 1]) *
               (f[:, 2] if bz else 1 - f[:, 2]))
        s += wgt * values[i0[:, 2] + bz, i0[:, 1] + by, i0[:, 0] + bx]
    otf, ctf = prop.GetScalarOpacity(), prop.GetRGBTransferFunction()
    on = np.array([node(otf, k, 4)[:2] for k in range(otf.GetSize())])
    cn = np.array([node(ctf, k, 6)[:4] for k in range(ctf.GetSize())])
    op = np.interp(s, on[:, 0], on[:, 1])
    rgb = np.stack([np.interp(s, cn[:, 0], cn[:, 1 + k]) for k in range(3)], axis=1)
    u = prop.GetScalarOpacityUnitDistance()
    tau = op / u if mapping == R.LINEAR_ATTENUATION else -np.log1p(-np.minimum(op, 1 - 1e-12)) / u
    depth = tau * h
    front = np.concatenate([[0.0], np.cumsum(depth)[:-1]])
    a = -np.expm1(-depth)
    color = (np.exp(-front)[:, None] * a[:, None] * rgb).sum(axis=0)
    return np.concatenate([color, [-math.expm1(-depth.sum())]])


class TestImageReference(unittest.TestCase):
    def test_linear_field_equals_tetrahedral_reference(self):
        # 9 x 8 x 10 points, s = 2x - y + 3z: the tetrahedra of vtkDataSetTriangleFilter carry
        # the same linear field, so the tet path (exact) and the image path (trilinear, cut at
        # voxel faces and control points) must agree to float rounding (measured 1e-7). On the
        # blobs (trilinear is not piecewise linear) they differ by ~1e-1: the bound can fail.
        from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter

        def tets(data):
            t = vtkDataSetTriangleFilter()
            t.SetInputData(data)
            t.Update()
            return t.GetOutput()

        lin = field_volume(lambda x, y, z: 2 * x - y + 3 * z, (9, 8, 10), (-1.0, -0.5, -0.8),
                           (0.25, 0.2, 0.18))
        lo, hi = lin.GetPointData().GetScalars().GetRange()
        prop = ramp_property(lo, hi, 0.8, 0.5, tent=0.01)
        size = (40, 32)
        for parallel in (True, False):
            cam = camera((2.0, 1.5, 3.5), (0.0, 0.3, 0.0), parallel, scale=1.1, angle=35)
            img, r, _ = render(lin, prop, cam, size)
            ref, _, _ = render(tets(lin), prop, cam, size)
            diff = np.abs(img - ref).max()
            print("linear field, parallel %d: max |image - tets| %.2e, covered %d, residual %.1e"
                  % (parallel, diff, (ref[:, :, 3] > 0).sum(), r.GetMaxResidual()))
            self.assertGreater((ref[:, :, 3] > 0.05).sum(), 200)
            self.assertLess(diff, 2e-6)
            self.assertLess(r.GetMaxResidual(), 1e-9)
        other = blobs((9, 8, 10), gum.gumImageSource.FLOAT)
        other.SetOrigin(-1.0, -0.5, -0.8)
        other.SetSpacing(0.25, 0.2, 0.18)
        lo, hi = other.GetPointData().GetScalars().GetRange()
        prop = ramp_property(lo, hi, 0.8, 0.5, tent=0.01)
        img, _, _ = render(other, prop, cam, size)
        ref, _, _ = render(tets(other), prop, cam, size)
        print("noisy blobs: max |image - tets| %.2e" % np.abs(img - ref).max())
        self.assertGreater(np.abs(img - ref).max(), 2e-6)

    def test_homogeneous_box_both_mappings(self):
        # constant scalar, opacity o = 0.6 per unit distance u = 1.5, parallel view along z
        # through a box 2.7 deep: alpha = 1 - (1 - o)^(L/u) resp. 1 - exp(-o L / u)
        data = volume(np.full((10, 5, 6), 0.25), origin=(-0.5, -0.4, 0.0), spacing=(0.2, 0.2, 0.3))
        o, u, L = 0.6, 1.5, 2.7
        prop = ramp_property(0.0, 1.0, o, u)
        prop.GetScalarOpacity().RemoveAllPoints()
        prop.GetScalarOpacity().AddPoint(0.0, o)
        cam = camera((0.0, 0.0, 10.0), (0.0, 0.0, 0.0), True, scale=0.5)
        expected = {R.TRANSMITTANCE: 1 - (1 - o) ** (L / u),
                    R.LINEAR_ATTENUATION: -math.expm1(-o * L / u)}
        got = {}
        for mapping in expected:
            img, _, _ = render(data, prop, cam, (8, 8), mapping)
            got[mapping] = img[4, 4, 3]
            self.assertAlmostEqual(got[mapping], expected[mapping], 6)
        self.assertGreater(abs(got[R.TRANSMITTANCE] - expected[R.LINEAR_ATTENUATION]), 1e-6)
        self.assertGreater(abs(got[R.LINEAR_ATTENUATION] - expected[R.TRANSMITTANCE]), 1e-6)

    def check_against_brute_force(self, data, prop, cam, size, pixels):
        """Max differences of the reference from the brute force at 1/200 and at 1 voxel."""
        img, r, _ = render(data, prop, cam, size)
        worst = worst_coarse = 0.0
        sp = min(data.GetSpacing())
        for (i, j) in pixels:
            fine = brute_force(data, prop, cam, size, i, j, sp / 200)
            coarse = brute_force(data, prop, cam, size, i, j, sp)
            worst = max(worst, np.abs(img[j, i] - fine).max())
            worst_coarse = max(worst_coarse, np.abs(img[j, i] - coarse).max())
        return img, r, worst, worst_coarse

    def test_synthetic_volume_against_fine_sampling(self):
        data = blobs((20, 18, 16))
        lo, hi = data.GetPointData().GetScalars().GetRange()
        prop = ramp_property(lo, hi, 0.5, 4.0)
        cam = camera((30.0, 25.0, 40.0), (9.5, 8.5, 7.5), False, angle=30)
        size = (48, 40)
        pixels = [(24, 20), (20, 18), (30, 22), (16, 25), (27, 12), (33, 28)]
        img, r, worst, coarse = self.check_against_brute_force(data, prop, cam, size, pixels)
        print("blobs: max |reference - 1/200-voxel sampling| %.2e, one sample per voxel %.2e, "
              "max residual %.1e, %.2f s" % (worst, coarse, r.GetMaxResidual(), r.GetRenderTime()))
        self.assertGreater(img[20, 24, 3], 0.05)
        # measured 7e-8 (blobs) and 3e-8 (frog): the brute force's own error
        self.assertLess(worst, 1e-6)
        self.assertGreater(coarse, 1e-6)
        self.assertLess(r.GetMaxResidual(), 1e-9)

    def test_frog_crop_against_fine_sampling(self):
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader
        reader = vtkXMLImageDataReader()
        reader.SetFileName(os.path.join(SRC, "Data", "frog_tissues_64.vti"))
        reader.Update()
        data = reader.GetOutput()  # 64^3 uint8 labels 0-29, spacing 1 x 1 x 1.5
        prop = ramp_property(0.0, 29.0, 0.3, 8.0)
        cam = camera((140.0, 110.0, -60.0), (31.5, 31.5, 47.25), True, scale=55.0)
        size = (40, 40)
        pixels = [(20, 20), (12, 25), (28, 14), (22, 31), (8, 8), (33, 19)]
        img, r, worst, coarse = self.check_against_brute_force(data, prop, cam, size, pixels)
        print("frog crop: max |reference - 1/200-voxel sampling| %.2e, one sample per voxel "
              "%.2e, max residual %.1e, %d voxel-cell parts, %.2f s"
              % (worst, coarse, r.GetMaxResidual(), r.GetNumberOfSegments(), r.GetRenderTime()))
        self.assertGreater((img[:, :, 3] > 0.05).sum(), 400)
        # measured 7e-8 (blobs) and 3e-8 (frog): the brute force's own error
        self.assertLess(worst, 1e-6)
        self.assertGreater(coarse, 1e-6)
        self.assertLess(r.GetMaxResidual(), 1e-9)

    def test_rotated_direction_matrix(self):
        # the same volume rotated by 90 degrees about z (direction matrix) seen by the rotated
        # camera gives the same image; a shear is refused
        data = blobs((12, 10, 8))
        lo, hi = data.GetPointData().GetScalars().GetRange()
        prop = ramp_property(lo, hi, 0.6, 3.0)
        size = (24, 24)
        cam = camera((25.0, 15.0, 30.0), (5.5, 4.5, 3.5), False)
        plain, _, _ = render(data, prop, cam, size)
        rotated = vtkImageData()
        rotated.DeepCopy(data)
        rotated.SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1)  # x -> y, y -> -x
        rot = lambda p: (-p[1], p[0], p[2])  # noqa: E731
        cam2 = camera(rot(cam.GetPosition()), rot(cam.GetFocalPoint()), False,
                      up=rot(cam.GetViewUp()))
        turned, _, _ = render(rotated, prop, cam2, size)
        self.assertGreater(plain[:, :, 3].max(), 0.1)
        self.assertLess(np.abs(turned - plain).max(), 1e-5)
        shear = vtkImageData()
        shear.DeepCopy(data)
        shear.SetDirectionMatrix(1, 0.3, 0, 0, 1, 0, 0, 0, 1)
        img, _, m = render(shear, prop, cam, size, observe_errors=True)
        self.assertEqual(len(m.errors), 1, m)
        self.assertIn("not a rotation", m.errors[0])
        self.assertEqual(np.abs(img).max(), 0.0)


class TestImageReferenceIsosurfaces(unittest.TestCase):
    def test_flat_two_sided_isosurface(self):
        # s = x on 6 x 4 x 4 points, isovalue 2.5: seen from +x the scalar runs down the rays
        # (IsoBackColor), from -x up (IsoColor); only the isosurface: alpha 1 and exactly its
        # colour on every covered pixel; the colour defaults to the colour transfer function's;
        # opacity 0.5 halves it
        data = field_volume(lambda x, y, z: x, (6, 4, 4), (0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
        prop = ramp_property(0.0, 5.0, 0.5, 1.0)
        for side, colour in ((1, (0.0, 0.0, 1.0)), (-1, (1.0, 0.0, 0.0))):
            r = R()
            r.SetInputData(data)
            r.SetVolumeProperty(prop)
            r.SetCamera(camera((2.5 + 10 * side, 1.5, 1.5), (2.5, 1.5, 1.5), True, scale=1.0))
            r.SetSize(8, 8)
            r.SetNumberOfIsoValues(1)
            r.SetIsoValue(0, 2.5)
            r.SetIsoColor(0, 1.0, 0.0, 0.0)
            r.SetIsoBackColor(0, 0.0, 0.0, 1.0)
            r.IsoSurfacesOnlyOn()
            r.Update()
            img = vtk_to_numpy(r.GetOutput().GetPointData().GetArray("gumRGBA")).reshape(8, 8, 4)
            self.assertTrue((img[:, :, 3] == 1.0).all())
            self.assertTrue((img[:, :, :3] == np.array(colour, dtype=np.float32)).all(), side)
            crossings = r.GetOutput().GetFieldData().GetArray("gumNumberOfIsoCrossings")
            self.assertEqual(crossings.GetValue(0), 64)
        r2 = R()
        r2.SetInputData(data)
        r2.SetVolumeProperty(prop)
        r2.SetCamera(camera((12.5, 1.5, 1.5), (2.5, 1.5, 1.5), True, scale=1.0))
        r2.SetSize(4, 4)
        r2.SetIsoValue(0, 2.5)
        r2.SetIsoOpacity(0, 0.5)
        r2.IsoSurfacesOnlyOn()
        r2.Update()
        img = vtk_to_numpy(r2.GetOutput().GetPointData().GetArray("gumRGBA")).reshape(4, 4, 4)
        expected = 0.5 * np.array(prop.GetRGBTransferFunction().GetColor(2.5))
        self.assertLess(np.abs(img[:, :, :3] - expected).max(), 1e-7)
        self.assertLess(np.abs(img[:, :, 3] - 0.5).max(), 1e-7)

    def test_ignored_for_tetrahedra(self):
        from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
        t = vtkDataSetTriangleFilter()
        t.SetInputData(field_volume(lambda x, y, z: x, (3, 3, 3), (0.0, 0.0, 0.0),
                                    (1.0, 1.0, 1.0)))
        t.Update()
        r = R()
        r.SetInputData(t.GetOutput())
        r.SetVolumeProperty(ramp_property(0.0, 2.0, 0.5, 1.0))
        r.SetCamera(camera((1.0, 1.0, 9.0), (1.0, 1.0, 1.0), True))
        r.SetSize(4, 4)
        r.SetIsoValue(0, 1.0)
        m = observe(r)
        r.Update()
        self.assertEqual(len(m.warnings), 1, m)
        self.assertIn("image data only", m.warnings[0])


class TestImageReferenceBadInput(unittest.TestCase):
    def setUp(self):
        self.prop = ramp_property(0.0, 1.0, 0.5, 1.0)
        self.cam = camera((1.5, 1.5, 10.0), (1.5, 1.5, 1.5), True, scale=2.0)

    def test_cell_scalars(self):
        data = vtkImageData()
        data.SetDimensions(4, 4, 4)
        c = vtkDoubleArray()
        c.SetName("c")
        c.SetNumberOfTuples(27)
        c.Fill(0.5)
        data.GetCellData().SetScalars(c)
        img, _, m = render(data, self.prop, self.cam, (8, 8), observe_errors=True)
        self.assertEqual(len(m.errors), 1, m)
        self.assertIn("cell data", m.errors[0])
        self.assertEqual(np.abs(img).max(), 0.0)

    def test_two_dimensional_image(self):
        data = volume(np.random.default_rng(1).random((1, 5, 6)))
        img, _, m = render(data, self.prop, self.cam, (8, 8), observe_errors=True)
        self.assertEqual(m.errors, [])
        self.assertEqual(len(m.warnings), 1, m)
        self.assertIn("not a volume", m.warnings[0])
        self.assertEqual(np.abs(img).max(), 0.0)

    def test_nan_voxels(self):
        values = np.random.default_rng(2).random((4, 4, 4))
        values[0, 0, 0] = math.nan
        img, r, m = render(volume(values), self.prop, self.cam, (8, 8), observe_errors=True)
        self.assertEqual(m.errors, [])
        self.assertEqual(len(m.warnings), 1, m)
        self.assertIn("NaN", m.warnings[0])
        self.assertTrue(np.isfinite(img).all())
        self.assertGreater(img[:, :, 3].max(), 0.1)
        nan = r.GetOutput().GetFieldData().GetArray("gumNumberOfNaNSegments").GetValue(0)
        self.assertGreater(nan, 0)

    def test_other_data_set(self):
        pd = vtkPolyData()
        pts = vtkPoints()
        pts.InsertNextPoint(0, 0, 0)
        pd.SetPoints(pts)
        img, _, m = render(pd, self.prop, self.cam, (8, 8), observe_errors=True)
        self.assertEqual(len(m.errors), 1, m)
        self.assertIn("vtkPolyData", m.errors[0])
        self.assertEqual(np.abs(img).max(), 0.0)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]] + sys.argv[1:], verbosity=2)
