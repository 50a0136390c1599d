#!/usr/bin/env python3
"""Regression tests of issue 14's findings in gumPreIntegratedProjectedTetrahedraMapper (the
outside trial of malformed and extreme input): each reproduced its finding before the fix.
Messages are caught through the mapper's ErrorEvent / WarningEvent observers."""
import math
import unittest

import pt_scenes as S  # also puts Testing/Python on the path
from gum_test_grids import observe, with_vector_scalars


def sphere(cells=1500):
    return S.mesh(0, cells)


def scene(grid, size=(64, 64)):
    lo, hi = grid.GetPointData().GetScalars().GetRange(0)
    prop = S.two_rings(rings=((0.5, 0.1, 0.8),))
    prop.GetRGBTransferFunction().RemoveAllPoints()
    prop.GetRGBTransferFunction().AddRGBPoint(lo, 0.2, 0.4, 1.0)
    prop.GetRGBTransferFunction().AddRGBPoint(hi, 1.0, 0.5, 0.1)
    opacity = prop.GetScalarOpacity()
    opacity.RemoveAllPoints()
    opacity.AddPoint(lo, 0.05)
    opacity.AddPoint(0.5 * (lo + hi), 0.6)
    opacity.AddPoint(hi, 0.05)
    sc = S.Scene(grid, prop, S.camera(scale=1.2), size)
    msgs = observe(sc.mapper)
    return sc, msgs


class TestFindingsBadInput(unittest.TestCase):
    def test_vector_scalars_use_component_0(self):
        # the mapper rendered the magnitude of a 3-component array although its header said
        # component 0 (the reference renderer rejected it): both now use component 0
        grid = sphere()
        sc1, m1 = scene(grid)
        one = sc1.render()
        sc3, m3 = scene(with_vector_scalars(grid))
        three = sc3.render()
        self.assertEqual(m1.errors + m3.errors, [])
        self.assertIsNotNone(one)
        self.assertGreater(one[..., 3].max(), 0.1)
        worst, _ = S.errors(one, three)
        self.assertLess(worst, 0.5, "the vector array renders as its component 0")
        # the magnitude through the same transfer function looks different: the test can fail
        mag = grid.NewInstance()
        mag.DeepCopy(grid)
        s = mag.GetPointData().GetScalars()
        for i in range(s.GetNumberOfTuples()):
            x = s.GetValue(i)
            s.SetValue(i, math.sqrt(x * x + (5.0 - 3.0 * x) ** 2 + 1600.0 * x * x))
        s.Modified()
        scm, _ = scene(mag)
        scm.volume.SetProperty(sc1.volume.GetProperty())
        self.assertGreater(S.errors(one, scm.render())[0], 20.0)
        # and the reference renderer takes the vector array too (component 0)
        ref1 = S.reference(grid, sc1.volume.GetProperty(), sc1.renderer.GetActiveCamera(),
                           (64, 64))
        ref3 = S.reference(with_vector_scalars(grid), sc1.volume.GetProperty(),
                           sc1.renderer.GetActiveCamera(), (64, 64))
        self.assertLess(S.errors(ref1, ref3)[0], 1e-6)

    def test_non_finite_isovalues_are_named(self):
        # NaN and Inf isovalues were accepted without a message (and left out)
        sc, msgs = scene(sphere())
        lo, hi = sc.mapper.GetInput().GetPointData().GetScalars().GetRange()
        sc.mapper.SetNumberOfIsoValues(3)
        sc.mapper.SetIsoValue(0, 0.5 * (lo + hi))
        sc.mapper.SetIsoValue(1, math.nan)
        sc.mapper.SetIsoValue(2, math.inf)
        img = sc.render()
        self.assertEqual(msgs.errors, [])
        self.assertTrue(any("isovalue 1 (nan) is not finite and is ignored" in w
                            for w in msgs.warnings), msgs.warnings)
        self.assertTrue(any("isovalue 2 (inf) is not finite" in w for w in msgs.warnings))
        self.assertIsNotNone(img, "the finite isovalue and the volume are still drawn")
        self.assertGreater(img[..., 3].max(), 0.1)

    def test_volume_scaled_by_zero(self):
        # a volume scale of 0 was blamed on the camera ("position and focal point coincide")
        sc, msgs = scene(sphere())
        sc.volume.SetScale(0.0)
        sc.render()
        self.assertTrue(any("the volume's matrix is singular" in e for e in msgs.errors),
                        msgs.errors)
        self.assertFalse(any("camera" in e for e in msgs.errors), msgs.errors)
        self.assertEqual(sc.mapper.GetLastDrawnCells(), 0)

    def test_thesis_pt_table_of_many_points_is_refused(self):
        # an opacity function of n points took THESIS_PT's first frame about 2 ms per point
        # (100 k: minutes): each of the 128 x 128 x 64 table entries integrates across the
        # points it crosses. Beyond 4096 points at that size the table is not built: an error
        import numpy as np
        import gum
        sc, msgs = scene(sphere(300))
        lo, hi = sc.mapper.GetInput().GetPointData().GetScalars().GetRange()
        n = 5000
        nodes = np.empty(2 * n)
        nodes[0::2] = np.linspace(lo, hi, n)
        nodes[1::2] = np.where(np.arange(n) % 2 == 0, 0.05, 0.3)
        opacity = sc.volume.GetProperty().GetScalarOpacity()
        opacity.FillFromDataPointer(n, nodes)  # AddPoint one by one is quadratic in VTK 9.2
        sc.mapper.SetMode(gum.gumPreIntegratedProjectedTetrahedraMapper.THESIS_PT)
        sc.render()
        self.assertTrue(any("control points; a 3D table of 128 x 128 x 64 entries" in e and
                            "at most 4096" in e for e in msgs.errors), msgs.errors)
        self.assertEqual(sc.mapper.GetNumberOfTableBuilds(), 0, "nothing was built")
        # the bound scales with the table: the same function is drawn from a 32 x 32 x 8 table
        # (at most 524288 points there), so the error above is the bound's, not the function's
        del msgs.errors[:]
        sc.mapper.SetTableSize(32)
        sc.mapper.SetLengthTableSize(8)
        img = sc.render()
        self.assertEqual(msgs.errors, [])
        self.assertEqual(sc.mapper.GetNumberOfTableBuilds(), 1)
        self.assertIsNotNone(img)
        self.assertGreater(img[..., 3].max(), 0.05)

    def test_tiny_scene(self):
        # the scene scaled by 1e-30 rendered a wrong image with only an edge-on warning:
        # vtkCamera keeps its focal point at least 1e-20 from its position, so it is an error
        from vtkmodules.vtkCommonTransforms import vtkTransform
        from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
        t = vtkTransform()
        t.Scale(1e-30, 1e-30, 1e-30)
        f = vtkTransformFilter()
        f.SetTransform(t)
        f.SetOutputPointsPrecision(1)
        f.SetInputData(sphere())
        f.Update()
        sc, msgs = scene(f.GetOutput())
        cam = sc.renderer.GetActiveCamera()
        cam.SetFocalPoint(0.0, 0.0, 0.0)
        cam.SetPosition(0.0, 0.0, 5e-30)  # vtkCamera moves the focal point 1e-20 away
        # VTK's frustum culler then usually drops the volume before the mapper sees it; without
        # it (as in the trial) the mapper is asked to draw, and must say why it cannot
        sc.renderer.GetCullers().RemoveAllItems()
        sc.render()
        self.assertTrue(any("vtkCamera's smallest distance" in e for e in msgs.errors),
                        msgs.errors)
        self.assertEqual(sc.mapper.GetLastDrawnCells(), 0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
