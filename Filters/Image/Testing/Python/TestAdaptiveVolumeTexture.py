#!/usr/bin/env python3
"""gumAdaptiveVolumeTexture (thesis §5.3): the reconstruction within the error bound at every
point of a synthetic volume (gumImageSource) and of the committed frog crop, the memory and
error in field data, empty blocks from a range and from a transfer function, every level source
and norm, and bad input (empty, 1 voxel thick, NaN, cell scalars, block sizes, abort)."""
import os
import unittest

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkImagingGeneral import vtkImageGaussianSmooth
from vtkmodules.vtkIOXML import vtkXMLImageDataReader

import gum

SOURCE_DIR = os.environ.get("GUM_SOURCE_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", ".."))


def observe(obj):
    errors = []

    def on_error(caller, event, data):
        errors.append(data)
    on_error.CallDataType = 'string0'
    obj.AddObserver(vtkCommand.ErrorEvent, on_error)
    return errors


def image_from(array, name="s"):
    nz, ny, nx = array.shape
    img = vtkImageData()
    img.SetDimensions(nx, ny, nz)
    a = numpy_to_vtk(np.ascontiguousarray(array).ravel(), deep=1)
    a.SetName(name)
    img.GetPointData().SetScalars(a)
    return img


def blobs(dims=(48, 40, 36)):
    """gumImageSource's noisy blobs (float), Gaussian-smoothed: grain noise alone keeps every
    block at full resolution under an L-infinity bound of a few percent."""
    s = gum.gumImageSource()
    s.SetImageType(gum.gumImageSource.NOISY_BLOBS)
    s.SetOutputScalarType(gum.gumImageSource.FLOAT)
    s.SetDimensions(*dims)
    s.SetSeed(4)
    g = vtkImageGaussianSmooth()
    g.SetInputConnection(s.GetOutputPort())
    g.SetStandardDeviations(1.5, 1.5, 1.5)
    g.Update()
    return g.GetOutput()


def frog():
    r = vtkXMLImageDataReader()
    r.SetFileName(os.path.join(SOURCE_DIR, "Data", "frog_tissues_64.vti"))
    r.Update()
    return r.GetOutput()


def adaptive(img, **kw):
    f = gum.gumAdaptiveVolumeTexture()
    f.SetInputData(img)
    for k, v in kw.items():
        getattr(f, "Set" + k)(*(v if isinstance(v, tuple) else (v,)))
    errors = observe(f)
    f.Update()
    return f, errors


def field(img, name):
    return vtk_to_numpy(img.GetFieldData().GetArray(name))


def worst_error(img, out, empty=None):
    """Largest |reconstruction - input| over points whose reconstruction is not the empty value
    of an empty block's point (those are checked separately against the empty range)."""
    orig = vtk_to_numpy(img.GetPointData().GetScalars()).astype(np.float64)
    rec = vtk_to_numpy(out.GetPointData().GetScalars()).astype(np.float64)
    keep = np.ones(orig.shape, bool)
    if empty is not None:
        lo, hi, value = empty
        in_empty = (orig >= lo) & (orig <= hi) & (rec == value)
        keep &= ~in_empty
    return float(np.max(np.abs(rec - orig)[keep])) if keep.any() else 0.0


class AdaptiveVolumeTextureTest(unittest.TestCase):
    def test_bound_on_synthetic_volume(self):
        img = blobs()
        lo, hi = img.GetPointData().GetScalars().GetRange()
        for source in (gum.gumAdaptiveVolumeTexture.AVERAGE, gum.gumAdaptiveVolumeTexture.SUBSAMPLE,
                       gum.gumAdaptiveVolumeTexture.TOPOLOGY_GUIDED):
            f, errors = adaptive(img, BlockSize=9, ErrorBound=0.02, LevelSource=source)
            self.assertEqual(errors, [])
            out = f.GetOutput()
            bound = 0.02 * (hi - lo)
            self.assertAlmostEqual(float(field(out, "gumErrorBound")[0]), bound, places=6)
            e = worst_error(img, out)
            self.assertLessEqual(e, bound, source)
            self.assertAlmostEqual(float(field(out, "gumErrorReached")[0]), e, places=5)
            levels = vtk_to_numpy(out.GetPointData().GetArray("AdaptiveLevel"))
            self.assertGreater(int(levels.max()), 0, "coarse levels used")
            # the same check rejects a reconstruction made for a looser bound
            g, _ = adaptive(img, BlockSize=9, ErrorBound=0.1, LevelSource=source)
            self.assertGreater(worst_error(img, g.GetOutput()), bound)

    def test_frog_crop_memory_and_bound(self):
        img = frog()
        f, errors = adaptive(img, BlockSize=9, ErrorBound=0.01, UseEmptyRange=True, EmptyRange=(0, 0))
        self.assertEqual(errors, [])
        out = f.GetOutput()
        self.assertEqual(out.GetDimensions(), img.GetDimensions())
        self.assertEqual(out.GetSpacing(), img.GetSpacing())
        bound = 0.01 * 29
        self.assertLessEqual(worst_error(img, out, (0, 0, 0.0)), bound)
        mem = float(field(out, "gumAdaptiveMemoryBytes")[0])
        full = float(field(out, "gumFullMemoryBytes")[0])
        self.assertEqual(full, 64 ** 3)  # uint8
        self.assertAlmostEqual(float(field(out, "gumMemoryRatio")[0]), mem / full)
        self.assertEqual(f.GetMemoryBytes(), mem)
        self.assertGreater(int(field(out, "gumNumberOfEmptyBlocks")[0]), 0)
        self.assertEqual(int(field(out, "gumNumberOfBlocks")[0]), 8 ** 3)
        per_level = field(out, "gumBlocksPerLevel")
        self.assertEqual(int(per_level.sum() + field(out, "gumNumberOfEmptyBlocks")[0]), 8 ** 3)
        # without the empty range no block is empty (the strict memory saving of the shared
        # block is measured in the core test, MemoryAndSharedEmptyBlock)
        g, _ = adaptive(img, BlockSize=9, ErrorBound=0.01)
        self.assertEqual(int(field(g.GetOutput(), "gumNumberOfEmptyBlocks")[0]), 0)
        self.assertGreaterEqual(float(field(g.GetOutput(), "gumAdaptiveMemoryBytes")[0]), mem)
        self.assertLessEqual(worst_error(img, g.GetOutput()), bound)

    def test_transparency_function_and_l2(self):
        img = blobs()
        lo, hi = img.GetPointData().GetScalars().GetRange()
        tf = vtkPiecewiseFunction()
        tf.AddPoint(lo, 0.0)
        tf.AddPoint(lo + 0.3 * (hi - lo), 0.0)
        tf.AddPoint(hi, 1.0)
        f, errors = adaptive(img, BlockSize=9, ErrorBound=0.01, TransparencyFunction=tf)
        self.assertEqual(errors, [])
        out = f.GetOutput()
        self.assertGreater(int(field(out, "gumNumberOfEmptyBlocks")[0]), 0)
        self.assertLess(float(field(out, "gumEmptyError")[0]), 0.3 * (hi - lo) + 1e-6)
        levels = vtk_to_numpy(out.GetPointData().GetArray("AdaptiveLevel"))
        self.assertTrue((levels == -1).any())
        # a modified transfer function re-executes the filter
        mtime = out.GetMTime()
        tf.AddPoint(lo + 0.1 * (hi - lo), 0.5)
        f.Update()
        self.assertGreater(f.GetOutput().GetMTime(), mtime)
        # L2: per-block RMS within the bound, cheaper than L∞
        l2, errors = adaptive(img, BlockSize=9, ErrorBound=0.01, Norm=gum.gumAdaptiveVolumeTexture.L2)
        linf, _ = adaptive(img, BlockSize=9, ErrorBound=0.01)
        self.assertEqual(errors, [])
        self.assertLessEqual(float(field(l2.GetOutput(), "gumErrorReached")[0]), 0.01 * (hi - lo))
        self.assertLessEqual(l2.GetMemoryBytes(), linf.GetMemoryBytes())

    def bad(self, img, message, **kw):
        f, errors = adaptive(img, **kw)
        self.assertTrue(any(message in e for e in errors), (message, errors))
        self.assertEqual(f.GetOutput().GetNumberOfPoints(), 0)
        self.assertEqual(f.GetMemoryBytes(), 0.0)

    def test_bad_input(self):
        self.bad(vtkImageData(), "empty")
        self.bad(image_from(np.ones((1, 20, 20), np.float32)), "at least 2 points")
        a = np.ones((20, 20, 20), np.float32)
        a[3, 4, 5] = np.nan
        self.bad(image_from(a), "NaN")
        cells = vtkImageData()
        cells.SetDimensions(10, 10, 10)
        c = numpy_to_vtk(np.ones(9 ** 3, np.float32), deep=1)
        c.SetName("c")
        cells.GetCellData().SetScalars(c)
        self.bad(cells, "cell data")
        ok = image_from(np.ones((20, 20, 20), np.float32))
        for b in (2, 16, 257):
            self.bad(ok, "2^k + 1", BlockSize=b)
        self.bad(ok, "larger than the volume", BlockSize=65)
        # and the same image with a good block size works
        f, errors = adaptive(ok, BlockSize=9)
        self.assertEqual(errors, [])
        self.assertEqual(f.GetOutput().GetNumberOfPoints(), 20 ** 3)

    def test_abort(self):
        img = blobs((64, 64, 64))
        f = gum.gumAdaptiveVolumeTexture()
        f.SetInputData(img)
        f.SetNumberOfThreads(1)
        f.SetBlockSize(5)
        seen = []

        def on_progress(caller, event):
            seen.append(caller.GetProgress())
            if len(seen) == 3:
                caller.SetAbortExecute(1)
        f.AddObserver(vtkCommand.ProgressEvent, on_progress)
        f.Update()
        self.assertGreaterEqual(len(seen), 3)
        self.assertEqual(f.GetOutput().GetNumberOfPoints(), 0, "aborted: empty output")


if __name__ == "__main__":
    unittest.main()
