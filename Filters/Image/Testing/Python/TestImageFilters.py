#!/usr/bin/env python3
"""Uniform-grid filters (thesis §5.2): gumImageSource, gumCriticalPoints and
gumTopologyGuidedDownsampling compared by numbers — counts, exact extrema, geometry, agreement
with vtkImageShrink3D's averaging, component counts measured with VTK's own connectivity
filter (independent of gum's classification) — and bad input (empty, 1x1x1, 2D, NaN, huge
dimensions, cell data, abort)."""
import math
import os
import unittest

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand, vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkImagingCore import vtkImageShrink3D
from vtkmodules.vtkFiltersCore import vtkContourFilter, vtkPolyDataConnectivityFilter

import gum

SOURCE_DIR = os.environ.get("GUM_SOURCE_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", ".."))


class Messages:
    def __init__(self):
        self.errors, self.warnings = [], []


def observe(obj):
    m = Messages()

    def on_error(caller, event, data):
        m.errors.append(data)

    def on_warning(caller, event, data):
        m.warnings.append(data)
    on_error.CallDataType = 'string0'
    on_warning.CallDataType = 'string0'
    obj.AddObserver(vtkCommand.ErrorEvent, on_error)
    obj.AddObserver(vtkCommand.WarningEvent, on_warning)
    return m


def source(kind, dims, scalar=0, seed=1):
    s = gum.gumImageSource()
    s.SetImageType(kind)
    s.SetDimensions(*dims)
    s.SetOutputScalarType(scalar)
    s.SetSeed(seed)
    s.Update()
    return s.GetOutput()


def values(img):
    return vtk_to_numpy(img.GetPointData().GetScalars())


def image_from(array, name="s", spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0)):
    """A vtkImageData from a numpy array indexed [z, y, x]."""
    nz, ny, nx = array.shape
    img = vtkImageData()
    img.SetDimensions(nx, ny, nz)
    img.SetSpacing(*spacing)
    img.SetOrigin(*origin)
    a = numpy_to_vtk(np.ascontiguousarray(array).ravel(), deep=1)
    a.SetName(name)
    img.GetPointData().SetScalars(a)
    return img


def downsample(img, method=0, levels=1, **kw):
    d = gum.gumTopologyGuidedDownsampling()
    d.SetInputData(img)
    d.SetMethod(method)
    d.SetNumberOfLevels(levels)
    for k, v in kw.items():
        getattr(d, "Set" + k)(v)
    msgs = observe(d)
    d.Update()
    return d, msgs


def components(img, iso):
    """Number of connected components of the isosurface at iso: VTK's contouring (marching
    cubes) and vtkPolyDataConnectivityFilter, independent of gum's classification."""
    c = vtkContourFilter()
    c.SetInputData(img)
    c.SetValue(0, iso)
    conn = vtkPolyDataConnectivityFilter()
    conn.SetInputConnection(c.GetOutputPort())
    conn.SetExtractionModeToAllRegions()
    conn.Update()
    return conn.GetNumberOfExtractedRegions()


class TestImageSource(unittest.TestCase):
    def test_types_sizes_and_reproducibility(self):
        for kind in (0, 1, 2):
            for scalar, dtype in ((0, np.uint8), (1, np.uint16), (2, np.float32)):
                img = source(kind, (20, 17, 9), scalar)
                self.assertEqual(img.GetDimensions(), (20, 17, 9))
                v = values(img)
                self.assertEqual(v.dtype, dtype)
                self.assertGreater(v.max(), v.min(), "not constant")
            a = values(source(kind, (16, 16, 16), 2, seed=3))
            b = values(source(kind, (16, 16, 16), 2, seed=3))
            c = values(source(kind, (16, 16, 16), 2, seed=4))
            self.assertTrue(np.array_equal(a, b), "same seed, same volume")
            self.assertFalse(np.array_equal(a, c), "another seed, another volume")

    def test_too_large_is_an_error(self):
        s = gum.gumImageSource()
        s.SetDimensions(2000, 4, 4)
        msgs = observe(s)
        s.Update()
        self.assertTrue(any("1024" in e for e in msgs.errors), msgs.errors)
        self.assertEqual(s.GetOutput().GetNumberOfPoints(), 0)


class TestCriticalPoints(unittest.TestCase):
    def test_hand_made_saddle_and_counts(self):
        y, x = np.mgrid[-3:4, -3:4].astype(np.float64)
        img = image_from((x * x - y * y)[None, :, :])
        c = gum.gumCriticalPoints()
        c.SetInputData(img)
        c.Update()
        out = c.GetOutput()
        t = vtk_to_numpy(out.GetPointData().GetArray("CriticalType"))
        self.assertEqual(t[3 + 7 * 3], 3, "the centre of x^2 - y^2 is a saddle")
        fd = out.GetFieldData()
        total = sum(fd.GetArray(n).GetValue(0) for n in ("gumNumberOfRegularPoints", "gumNumberOfMinima",
                                                         "gumNumberOfMaxima", "gumNumberOfSaddles"))
        self.assertEqual(total, 49)
        self.assertEqual(c.GetNumberOfSaddles(), fd.GetArray("gumNumberOfSaddles").GetValue(0))
        self.assertIsNotNone(out.GetPointData().GetArray("s"), "the input arrays are kept")

    def test_every_scalar_type(self):
        z, y, x = np.mgrid[0:6, 0:6, 0:6]
        f = -((x - 2) ** 2 + (y - 3) ** 2 + (z - 2) ** 2)
        for dtype in (np.int8, np.uint8, np.int16, np.uint16, np.int32, np.uint32, np.int64,
                      np.uint64, np.float32, np.float64):
            g = (f - f.min()).astype(dtype)
            c = gum.gumCriticalPoints()
            c.SetInputData(image_from(g))
            c.Update()
            t = vtk_to_numpy(c.GetOutput().GetPointData().GetArray("CriticalType"))
            self.assertEqual(t[2 + 6 * (3 + 6 * 2)], 2, dtype)
            self.assertEqual(c.GetNumberOfMaxima(), 1, dtype)

    def test_selected_array_and_component(self):
        img = source(1, (12, 12, 12), 2)
        v = values(img).astype(np.float64)
        two = np.stack([np.zeros_like(v), -v], axis=1)
        arr = numpy_to_vtk(two, deep=1)
        arr.SetName("pair")
        img.GetPointData().AddArray(arr)
        c = gum.gumCriticalPoints()
        c.SetInputData(img)
        c.SetInputArrayToProcess(0, 0, 0, 0, "pair")
        c.SetComponent(1)
        c.Update()
        neg = (c.GetNumberOfMinima(), c.GetNumberOfMaxima())
        c2 = gum.gumCriticalPoints()
        c2.SetInputData(img)
        c2.Update()
        self.assertEqual(neg, (c2.GetNumberOfMaxima(), c2.GetNumberOfMinima()),
                         "negating swaps maxima and minima (ties aside: float data without ties)")


class TestDownsampling(unittest.TestCase):
    def test_geometry_and_average_matches_vtk_shrink(self):
        img = source(0, (16, 12, 10), 2)
        img.SetSpacing(0.5, 1.0, 2.0)
        img.SetOrigin(1.0, 2.0, 3.0)
        d, _ = downsample(img, method=1)
        out = d.GetOutput()
        self.assertEqual(out.GetDimensions(), (8, 6, 5))
        self.assertEqual(out.GetSpacing(), (1.0, 2.0, 4.0))
        self.assertEqual(out.GetOrigin(), (1.25, 2.5, 4.0), "the groups' centres")
        sh = vtkImageShrink3D()
        sh.SetInputData(img)
        sh.SetShrinkFactors(2, 2, 2)
        sh.AveragingOn()
        sh.Update()
        a, b = values(out), values(sh.GetOutput())
        self.assertEqual(a.shape, b.shape)
        self.assertLess(np.abs(a - b).max(), 1e-4, "AVERAGE is 2x2x2 averaging")
        # odd dimensions: smaller boundary groups (thesis: 128x128x60 -> 32x32x15; 110 -> 55 -> 28)
        d, _ = downsample(source(0, (9, 7, 110), 0), levels=2)
        self.assertEqual(d.GetOutput().GetDimensions(), (3, 2, 28))

    def test_direction_matrix_and_extent_offset(self):
        # a rotated image (90 degrees about z) whose extent starts at (2, 3, 4): the coarse
        # origin is the first full group's centre in physical space, the direction is copied
        img = source(0, (10, 8, 6), 2)
        img.SetExtent(2, 11, 3, 10, 4, 9)
        img.SetOrigin(1.0, 2.0, 3.0)
        img.SetSpacing(0.5, 1.0, 2.0)
        img.SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1)
        d, msgs = downsample(img)
        self.assertEqual(msgs.errors, [])
        out = d.GetOutput()
        self.assertEqual(out.GetDimensions(), (5, 4, 3))
        self.assertEqual(out.GetSpacing(), (1.0, 2.0, 4.0))
        m = out.GetDirectionMatrix()
        self.assertEqual([m.GetElement(r, c) for r in range(3) for c in range(3)],
                         [0, -1, 0, 1, 0, 0, 0, 0, 1])
        def physical(image, i, j, k):
            xyz = [0.0, 0.0, 0.0]
            image.TransformIndexToPhysicalPoint(i, j, k, xyz)
            return np.array(xyz)
        # coarse point (1, 1, 1) against the mean position of its group's fine points, extent
        # indices (4, 5) x (5, 6) x (6, 7)
        fine = np.mean([physical(img, i, j, k) for i in (4, 5) for j in (5, 6) for k in (6, 7)],
                       axis=0)
        e = out.GetExtent()
        coarse = physical(out, e[0] + 1, e[2] + 1, e[4] + 1)
        self.assertLess(np.abs(coarse - fine).max(), 1e-12, (coarse, fine))
        # the check can fail: without the direction the point is elsewhere
        flat = vtkImageData()
        flat.DeepCopy(out)
        flat.SetDirectionMatrix(1, 0, 0, 0, 1, 0, 0, 0, 1)
        self.assertGreater(np.abs(physical(flat, e[0] + 1, e[2] + 1, e[4] + 1) - fine).max(), 1.0)

    def test_extrema_kept_on_every_level(self):
        for kind in (0, 1, 2):
            for scalar in (0, 1, 2):
                img = source(kind, (40, 34, 30), scalar)
                v = values(img)
                d, _ = downsample(img, levels=4, GeneratePyramid=True)
                pyr = d.GetPyramidOutput()
                self.assertEqual(pyr.GetNumberOfBlocks(), 5)
                for l in range(1, 5):
                    w = values(pyr.GetBlock(l))
                    self.assertEqual(w.max(), v.max(), (kind, scalar, l))
                    self.assertEqual(w.min(), v.min(), (kind, scalar, l))
                self.assertEqual(values(d.GetOutput()).size, values(pyr.GetBlock(4)).size)
                # the check can fail: averaging lowers the maximum
                a, _ = downsample(img, method=1, levels=4)
                self.assertLess(values(a.GetOutput()).max(), v.max())

    def test_other_point_arrays_are_carried(self):
        # odd dimensions, float scalars plus a negated copy (float64) and the point ids (int64,
        # three components: id, id + 1, id + 2) as further arrays, and a string array (not
        # carried)
        from vtkmodules.vtkCommonCore import vtkStringArray
        img = source(0, (13, 10, 9), 2)
        v = values(img).astype(np.float64)
        neg = numpy_to_vtk(-v, deep=1)
        neg.SetName("negated")
        img.GetPointData().AddArray(neg)
        ids = np.arange(v.size, dtype=np.int64)
        idarr = numpy_to_vtk(np.stack([ids, ids + 1, ids + 2], axis=1), deep=1)
        idarr.SetName("ids")
        img.GetPointData().AddArray(idarr)
        img.GetPointData().SetActiveVectors("ids")
        names = vtkStringArray()
        names.SetName("names")
        names.SetNumberOfValues(v.size)
        img.GetPointData().AddArray(names)
        for method in (0, 1, 2):
            d, msgs = downsample(img, method=method, levels=2, GeneratePyramid=True)
            self.assertEqual(msgs.errors, [])
            self.assertTrue(any("names" in w for w in msgs.warnings), msgs.warnings)
            pyr = d.GetPyramidOutput()
            for l in (1, 2):
                pd = pyr.GetBlock(l).GetPointData()
                s = vtk_to_numpy(pd.GetScalars())
                self.assertIsNone(pd.GetAbstractArray("names"))
                n = vtk_to_numpy(pd.GetArray("negated"))
                # the negated copy follows the scalars: selected values exactly, averages as
                # averages (float32 scalars against float64 averages)
                self.assertLess(np.abs(n + s).max(), 1e-6 * np.abs(v).max(), (method, l))
                self.assertEqual(pd.GetArray("ids").GetNumberOfComponents(), 3)
                self.assertEqual(pd.GetVectors().GetName(), "ids", "the active vectors stay active")
            pd = d.GetOutput().GetPointData()
            self.assertIsNotNone(pd.GetArray("negated"), "the coarsest level carries them too")
            got = vtk_to_numpy(pyr.GetBlock(1).GetPointData().GetArray("ids"))
            self.assertTrue((got[:, 1] == got[:, 0] + 1).all(), "components stay together")
            if method == 2:
                # subsampling: the first point of each group
                dims = img.GetDimensions()
                i, j, k = np.meshgrid(np.arange(0, dims[0], 2), np.arange(0, dims[1], 2),
                                      np.arange(0, dims[2], 2), indexing="ij")
                first_ids = (i + dims[0] * (j + dims[1] * k)).transpose(2, 1, 0).ravel()
                self.assertTrue(np.array_equal(got[:, 0], first_ids))
        # the check can fail: the negated array of the averaged level does not match the
        # topology-guided level's scalars
        topo = values(downsample(img, method=0)[0].GetOutput())
        avg = vtk_to_numpy(downsample(img, method=1)[0].GetOutput().GetPointData().GetArray("negated"))
        self.assertGreater(np.abs(avg + topo).max(), 1e-2)

    def test_target_size(self):
        d, _ = downsample(source(1, (64, 40, 20), 0), TargetSize=10)
        self.assertEqual(d.GetOutput().GetDimensions(), (8, 5, 3))
        self.assertEqual(d.GetNumberOfLevelsComputed(), 3)

    def test_vessel_tree_components_closer_than_averaging(self):
        # independent measure: isosurface components by VTK's contouring + connectivity
        img = source(1, (64, 64, 64), 0)
        topo, _ = downsample(img, levels=2)
        avg, _ = downsample(img, method=1, levels=2)
        closer, rows = 0, []
        for s in range(16):
            iso = 40 + 12 * s
            o = components(img, iso)
            t = components(topo.GetOutput(), iso)
            a = components(avg.GetOutput(), iso)
            closer += abs(t - o) < abs(a - o)
            rows.append((iso, o, t, a))
        print("iso, original, topology, average:", rows)
        self.assertGreaterEqual(closer, 14, "closer at %d of 16 isovalues" % closer)

    def test_real_volume_components_closer_than_averaging(self):
        # Data/frog_tissues_64.vti: a 64^3 crop of PyVista's frog tissue labels (uint8, 0-29)
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader
        r = vtkXMLImageDataReader()
        r.SetFileName(os.path.join(SOURCE_DIR, "Data", "frog_tissues_64.vti"))
        r.Update()
        img = r.GetOutput()
        self.assertEqual(img.GetDimensions(), (64, 64, 64))
        topo, _ = downsample(img, levels=2)
        avg, _ = downsample(img, method=1, levels=2)
        closer = 0
        for k in range(16):
            iso = 0.5 + k * 28.0 / 15
            o = components(img, iso)
            closer += abs(components(topo.GetOutput(), iso) - o) < abs(components(avg.GetOutput(), iso) - o)
        # measured 15 of 16 (AVERAGE in place of TOPOLOGY: 0)
        self.assertGreaterEqual(closer, 12, "closer at %d of 16 isovalues" % closer)
        self.assertEqual(values(topo.GetOutput()).max(), 29)

    def test_every_scalar_type_and_2d_planes(self):
        for dtype in (np.int8, np.uint8, np.int16, np.uint16, np.int32, np.uint32, np.int64,
                      np.uint64, np.float32, np.float64):
            f = (np.arange(4 * 6 * 8).reshape(4, 6, 8) % 11).astype(dtype)
            d, msgs = downsample(image_from(f))
            self.assertEqual(msgs.errors, [])
            out = values(d.GetOutput())
            self.assertEqual(out.dtype, f.dtype)
            self.assertEqual(out.max(), f.max())
        for shape in ((1, 9, 8), (9, 1, 8), (9, 8, 1)):
            f = np.random.default_rng(1).random(shape)
            d, msgs = downsample(image_from(f), levels=2)
            self.assertEqual(msgs.errors, [])
            dims = d.GetOutput().GetDimensions()
            self.assertEqual(dims, tuple(1 if n == 1 else math.ceil(math.ceil(n / 2) / 2) for n in shape[::-1]))


class TestBadInput(unittest.TestCase):
    def filters(self):
        return (gum.gumTopologyGuidedDownsampling(), gum.gumCriticalPoints())

    def test_empty_image(self):
        for f in self.filters():
            f.SetInputData(vtkImageData())
            msgs = observe(f)
            f.Update()
            self.assertEqual(msgs.errors, [], f.GetClassName())
            self.assertTrue(any("empty" in w for w in msgs.warnings), (f.GetClassName(), msgs.warnings))
            self.assertEqual(f.GetOutput().GetNumberOfPoints(), 0)

    def test_single_point(self):
        img = image_from(np.array([[[5.0]]]))
        d, msgs = downsample(img)
        self.assertEqual(msgs.errors, [])
        self.assertTrue(any("nothing to downsample" in w for w in msgs.warnings), msgs.warnings)
        self.assertEqual(d.GetOutput().GetNumberOfPoints(), 1)
        self.assertEqual(values(d.GetOutput())[0], 5.0)

    def test_nan_voxels(self):
        f = np.random.default_rng(2).random((8, 8, 8)).astype(np.float32)
        f[::2, ::3, 1::2] = np.nan
        d, msgs = downsample(image_from(f), levels=2)
        self.assertEqual(msgs.errors, [])
        out = values(d.GetOutput())
        self.assertEqual(out.size, 8)
        self.assertFalse(np.isnan(out).any(), "NaNs are skipped: every group has finite values")
        self.assertEqual(np.nanmax(out), np.nanmax(f))
        c = gum.gumCriticalPoints()
        c.SetInputData(image_from(f))
        c.Update()
        t = vtk_to_numpy(c.GetOutput().GetPointData().GetArray("CriticalType"))
        self.assertTrue((t[np.isnan(f).ravel()] == 0).all(), "NaN points are regular")

    def test_huge_dimensions(self):
        img = vtkImageData()
        img.SetDimensions(100000, 100000, 100000)
        a = vtkFloatArray()
        a.SetName("s")
        a.SetNumberOfTuples(10)
        img.GetPointData().SetScalars(a)
        for f in self.filters():
            f.SetInputData(img)
            msgs = observe(f)
            f.Update()
            self.assertEqual(len(msgs.errors), 1, f.GetClassName())
            self.assertIn("do not match", msgs.errors[0])
            self.assertEqual(f.GetOutput().GetNumberOfPoints(), 0)

    def test_image_adapter_validation(self):
        # issue 14 item 2, the image-data adapter (gumImageDataAdapter, every image filter's
        # entry): dimensions against the array's length, spacing, origin, inverted extents (the
        # last three were not checked: inf spacing, NaN origin and an extent of 8 x -8 x -8
        # matching a 512-tuple array were accepted); each bad
        # case one clear error and an empty output, never a read past the array
        def image(n=512, extent=(0, 7, 0, 7, 0, 7), spacing=(1.0, 1.0, 1.0),
                  origin=(0.0, 0.0, 0.0)):
            img = vtkImageData()
            img.SetExtent(*extent)
            img.SetSpacing(*spacing)
            img.SetOrigin(*origin)
            a = numpy_to_vtk(np.random.default_rng(3).random(n).astype(np.float32), deep=1)
            a.SetName("s")
            img.GetPointData().SetScalars(a)
            return img

        inf, nan = float("inf"), float("nan")
        cases = [
            (image(n=500), "do not match the array 's' of 500 tuples"),
            (image(n=600), "do not match the array 's' of 600 tuples"),
            (image(spacing=(1.0, 0.0, 1.0)), "spacing must be positive and finite"),
            (image(spacing=(1.0, 1.0, -2.0)), "spacing must be positive and finite"),
            (image(spacing=(inf, 1.0, 1.0)), "spacing must be positive and finite"),
            (image(spacing=(1.0, nan, 1.0)), "spacing must be positive and finite"),
            (image(origin=(nan, 0.0, 0.0)), "origin must be finite"),
            (image(origin=(0.0, 0.0, -inf)), "origin must be finite"),
        ]
        texture = gum.gumAdaptiveVolumeTexture()
        texture.SetBlockSize(5)  # the default 17 is larger than an 8^3 image needs
        filters = self.filters() + (texture,)
        for img, message in cases:
            for f in filters:
                f.SetInputData(img)
                msgs = observe(f)
                f.Update()
                name = f.GetClassName()
                self.assertEqual(len(msgs.errors), 1, (name, message, msgs.errors))
                self.assertIn(message, msgs.errors[0], name)
                self.assertEqual(f.GetOutput().GetNumberOfPoints(), 0, (name, message))
        # an inverted extent: VTK counts its points as a negative product (8 x 8 x -6), or with
        # two axes inverted as a positive one that may even match the array (8 x -8 x -8 = 512)
        for extent in ((0, 7, 0, 7, 7, 0), (0, 7, 7, 0, 7, 0)):
            for f in filters:
                f.SetInputData(image(extent=extent))
                msgs = observe(f)
                f.Update()
                self.assertEqual(len(msgs.errors), 1, (f.GetClassName(), extent, msgs.errors))
                self.assertIn("is inverted", msgs.errors[0])
                self.assertEqual(f.GetOutput().GetNumberOfPoints(), 0)
        # and the checks can pass: an extent that does not start at 0, any positive spacing and
        # finite origin are accepted (the output lies where the input does)
        good = image(extent=(2, 9, -3, 4, 0, 7), spacing=(0.5, 1.0, 2.0), origin=(1.0, 2.0, 3.0))
        for f in filters:
            f.SetInputData(good)
            msgs = observe(f)
            f.Update()
            self.assertEqual(msgs.errors, [], f.GetClassName())
            self.assertGreater(f.GetOutput().GetNumberOfPoints(), 0, f.GetClassName())
            if not f.IsA("gumTopologyGuidedDownsampling"):  # (its points are group centres)
                b = f.GetOutput().GetBounds()
                self.assertAlmostEqual(b[0], 2.0, msg=f.GetClassName())  # 1 + 2 * 0.5
                self.assertAlmostEqual(b[2], -1.0, msg=f.GetClassName())  # 2 - 3 * 1

    def test_cell_data_is_rejected(self):
        img = vtkImageData()
        img.SetDimensions(4, 4, 4)
        a = vtkFloatArray()
        a.SetName("c")
        a.SetNumberOfTuples(27)
        img.GetCellData().SetScalars(a)
        for f in self.filters():
            f.SetInputData(img)
            msgs = observe(f)
            f.Update()
            self.assertEqual(len(msgs.errors), 1, f.GetClassName())
            self.assertIn("cell data", msgs.errors[0])
            self.assertIn("CellDataToPointData", msgs.errors[0], "the message says what to do")
        f = gum.gumTopologyGuidedDownsampling()
        f.SetInputData(img)
        f.SetInputArrayToProcess(0, 0, 0, 1, "c")
        msgs = observe(f)
        f.Update()
        self.assertEqual(len(msgs.errors), 1)
        self.assertIn("cell data", msgs.errors[0])

    def test_abort(self):
        img = source(0, (96, 96, 96), 0)
        d = gum.gumTopologyGuidedDownsampling()
        d.SetInputData(img)
        d.SetNumberOfLevels(2)
        d.SetNumberOfThreads(1)
        seen = []

        def on_progress(caller, event):
            seen.append(caller.GetProgress())
            if len(seen) == 2:
                caller.SetAbortExecute(1)
        d.AddObserver(vtkCommand.ProgressEvent, on_progress)
        d.Update()
        self.assertGreaterEqual(len(seen), 2)
        self.assertEqual(d.GetOutput().GetNumberOfPoints(), 0, "aborted: empty output")


if __name__ == "__main__":
    unittest.main()
