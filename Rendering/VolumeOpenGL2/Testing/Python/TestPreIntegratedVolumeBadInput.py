#!/usr/bin/env python3
"""Bad input to gumPreIntegratedVolumeMapper: each case renders without a crash, draws a defined
image (or nothing) and gives a clear error or warning, caught through the mapper's ErrorEvent /
WarningEvent observers and checked by its text."""
import math
import unittest

import numpy as np

from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.util.numpy_support import numpy_to_vtk

import volume_scenes as V  # also puts Testing/Python on the path
from gum_test_grids import observe


def ramp_values(shape=(12, 12, 12)):
    z, y, x = np.meshgrid(*(np.linspace(0.0, 1.0, n) for n in shape), indexing="ij")
    return (0.5 * x + 0.3 * y + 0.2 * z).astype(np.float32)


def render(img, size=(48, 48), setup=None):
    """Renders img with a plain ramp; returns (messages, scene)."""
    m = V.mapper()
    if setup:
        setup(m)
    msgs = observe(m)
    sc = V.Scene(img, V.ramp(unit=0.3), V.camera(distance=3.0), size=size, mapper=m)
    sc.render()
    return msgs, sc


class TestPreIntegratedVolumeBadInput(unittest.TestCase):
    def assertMessage(self, messages, text):
        self.assertTrue(any(text in m for m in messages), "%r not in %r" % (text, messages))

    def test_good_input_is_silent(self):
        msgs, sc = render(V.image(ramp_values()))
        self.assertEqual((msgs.errors, msgs.warnings), ([], []))
        self.assertGreater(sc.captured()[..., 3].max(), 0.1)

    def test_no_scalars(self):
        img = vtkImageData()
        img.SetDimensions(4, 4, 4)
        msgs, sc = render(img)
        self.assertMessage(msgs.errors, "no point scalars")
        self.assertIsNone(sc.captured())

    def test_cell_scalars(self):
        img = vtkImageData()
        img.SetDimensions(5, 5, 5)
        arr = numpy_to_vtk(np.linspace(0.0, 1.0, 64).astype(np.float32), deep=1)
        arr.SetName("c")
        img.GetCellData().SetScalars(arr)
        msgs, sc = render(img)
        self.assertMessage(msgs.errors, "cell scalars are not supported")
        self.assertMessage(msgs.errors, "vtkCellDataToPointData")
        self.assertIsNone(sc.captured())

    def test_nan_voxels(self):
        v = ramp_values()
        v[6, 6, 6] = math.nan
        v[2, 3, 4] = math.inf
        msgs, sc = render(V.image(v))
        self.assertMessage(msgs.warnings, "2 voxels are NaN or Inf")
        self.assertEqual(sc.mapper.GetNumberOfNonFiniteVoxels(), 2)
        img = sc.captured()
        self.assertIsNotNone(img)
        self.assertTrue(np.isfinite(img).all(), "no NaN reaches the image")
        self.assertGreater(img[..., 3].max(), 0.1)
        # all NaN: a defined, empty image
        msgs, sc = render(V.image(np.full((4, 4, 4), math.nan, np.float32)))
        img = sc.captured()
        self.assertTrue(img is None or (np.isfinite(img).all() and img.max() == 0.0))

    def test_empty_image(self):
        msgs, sc = render(vtkImageData())
        self.assertMessage(msgs.warnings, "empty")
        self.assertIsNone(sc.captured())

    def test_one_voxel_thick(self):
        msgs, sc = render(V.image(ramp_values((1, 12, 12)), spacing=(0.1, 0.1, 0.1)))
        self.assertMessage(msgs.warnings, "fewer than two along an axis")
        self.assertEqual(msgs.errors, [])
        self.assertIsNone(sc.captured())

    def test_texture_larger_than_the_gpu_allows(self):
        msgs, sc = render(V.image(ramp_values()), setup=lambda m: m.SetMaximumTextureSize(8))
        self.assertMessage(msgs.errors, "too large for one 3D texture")
        self.assertMessage(msgs.errors, "the limit is 8")
        self.assertIsNone(sc.captured())
        # the same volume within the limit draws
        sc.mapper.SetMaximumTextureSize(0)
        sc.render()
        self.assertGreater(sc.captured()[..., 3].max(), 0.1)

    def test_bad_isovalues(self):
        # a NaN isovalue is left out with a warning, the finite one still draws; a colour for
        # an isovalue that does not exist is an error and changes nothing
        def setup(m):
            m.SetIsoValue(0, 0.5)
            m.SetIsoValue(1, math.nan)
            m.IsoSurfacesOnlyOn()
        msgs, sc = render(V.image(ramp_values()), setup=setup)
        self.assertEqual(msgs.errors, [])
        sc.mapper.SetIsoColor(5, 1.0, 0.0, 0.0)
        self.assertMessage(msgs.errors, "SetIsoColor: no isovalue 5")
        self.assertMessage(msgs.warnings, "isovalue 1 (nan) is not finite and is ignored")
        img = sc.captured()
        self.assertTrue(np.isfinite(img).all())
        self.assertGreater(img[..., 3].max(), 0.99, "the finite, opaque isosurface is drawn")
        # only NaN isovalues: nothing to draw, no error
        sc.mapper.SetIsoValue(0, math.nan)
        sc.render()
        img = sc.captured()
        self.assertTrue(img is None or img.max() == 0.0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
