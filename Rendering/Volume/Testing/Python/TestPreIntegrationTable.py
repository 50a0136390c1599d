#!/usr/bin/env python3
"""gumPreIntegrationTable from Python: table shape and memory, caching on the property's MTime,
local update == rebuild, VTK opacity -> extinction mapping (both conventions, o = 1 clamp),
isosurfaces, errors reported through observers, and agreement with VTK's
vtkUnstructuredGridPreIntegration (same transfer function, same resolution)."""
import math
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand, vtkDoubleArray, vtkFloatArray, vtkPoints
from vtkmodules.vtkCommonDataModel import (VTK_TETRA, vtkPiecewiseFunction,
                                           vtkUnstructuredGrid)
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolume, vtkVolumeProperty

import gum


def make_property(opacity_points, color_points, unit=1.0):
    opacity = vtkPiecewiseFunction()
    for s, o in opacity_points:
        opacity.AddPoint(s, o)
    color = vtkColorTransferFunction()
    for s, r, g, b in color_points:
        color.AddRGBPoint(s, r, g, b)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(color)
    prop.SetScalarOpacityUnitDistance(unit)
    return prop, opacity, color


def default_property():
    return make_property([(0.0, 0.0), (0.3, 0.8), (0.5, 0.1), (0.8, 0.6), (1.0, 0.2)],
                         [(0.0, 0.1, 0.2, 0.9), (0.5, 0.9, 0.9, 0.1), (1.0, 0.9, 0.1, 0.1)],
                         unit=0.5)


def table_array(table):
    return vtk_to_numpy(table.GetTable()).copy()


class ErrorCatcher:
    """Collects the messages of vtkErrorMacro (so they are not printed)."""

    def __init__(self, obj):
        self.messages = []

        def on_error(caller, event, data):
            self.messages.append(data)
        on_error.CallDataType = "string0"
        obj.AddObserver(vtkCommand.ErrorEvent, on_error)


class TestPreIntegrationTable(unittest.TestCase):
    def build(self, prop, **settings):
        t = gum.gumPreIntegrationTable()
        t.SetVolumeProperty(prop)
        t.SetScalarRange(0.0, 1.0)
        t.SetScalarResolution(settings.get("n", 32))
        t.SetLengthResolution(settings.get("nl", 16))
        t.SetLength(settings.get("length", 2.0))
        t.SetMethod(settings.get("method", gum.gumPreIntegrationTable.EXACT_3D))
        if "mapping" in settings:
            t.SetOpacityMapping(settings["mapping"])
        self.assertTrue(t.Update())
        return t

    def test_shape_memory_image(self):
        prop, _, _ = default_property()
        t = self.build(prop)
        a = t.GetTable()
        self.assertEqual(a.GetNumberOfComponents(), 4)
        self.assertEqual(a.GetNumberOfTuples(), 32 * 32 * 16)
        self.assertEqual(t.GetMemorySize(), 32 * 32 * 16 * 16)
        self.assertGreater(t.GetBuildTime(), 0.0)
        image = t.GetTableImage()
        self.assertEqual(image.GetDimensions(), (32, 32, 16))
        self.assertAlmostEqual(image.GetSpacing()[2], 2.0 / 15)
        self.assertAlmostEqual(image.GetSpacing()[0], 1.0 / 31)
        values = table_array(t)
        self.assertTrue(np.all(np.isfinite(values)))
        self.assertTrue(np.all(values >= 0.0))
        self.assertTrue(np.all(values[:, 3] <= 1.0))
        # slice 0 is l = 0: nothing
        self.assertEqual(np.abs(values[:32 * 32]).max(), 0.0)
        # 2D methods have one slice
        t2 = self.build(prop, method=gum.gumPreIntegrationTable.INTEGRAL_FUNCTIONS, n=256)
        self.assertEqual(t2.GetTable().GetNumberOfTuples(), 256 * 256)

    def test_cached_and_locally_updated(self):
        prop, opacity, _ = default_property()
        t = self.build(prop)
        first = table_array(t)
        self.assertEqual(t.GetNumberOfBuilds(), 1)
        # nothing changed: no work
        self.assertTrue(t.Update())
        self.assertEqual(t.GetNumberOfBuilds(), 1)
        self.assertEqual(t.GetNumberOfLocalUpdates(), 0)
        # unrelated property change (shading) without a transfer-function change: no entry
        prop.ShadeOn()
        self.assertTrue(t.Update())
        self.assertEqual(t.GetNumberOfBuilds(), 1)
        self.assertEqual(t.GetLastUpdatedFraction(), 0.0)
        # edit the opacity at 0.8: only entries whose [s_f, s_b] meets [0.5, 1] change
        opacity.AddPoint(0.8, 0.95)
        self.assertTrue(t.Update())
        self.assertEqual(t.GetNumberOfBuilds(), 1)
        self.assertEqual(t.GetNumberOfLocalUpdates(), 1)
        self.assertTrue(t.GetLastUpdateWasLocal())
        self.assertGreater(t.GetLastUpdatedFraction(), 0.0)
        self.assertLess(t.GetLastUpdatedFraction(), 0.8)
        updated = table_array(t)
        self.assertFalse(np.array_equal(first, updated))
        # a fresh table from the edited property is bit-for-bit the same
        fresh = self.build(prop)
        self.assertTrue(np.array_equal(updated, table_array(fresh)))
        # with local updates off, the same edit rebuilds
        t.LocalUpdatesOff()
        opacity.AddPoint(0.8, 0.5)
        self.assertTrue(t.Update())
        self.assertEqual(t.GetNumberOfBuilds(), 2)
        # a parameter change rebuilds
        t.SetScalarResolution(16)
        self.assertTrue(t.Update())
        self.assertEqual(t.GetNumberOfBuilds(), 3)
        self.assertEqual(t.GetTable().GetNumberOfTuples(), 16 * 16 * 16)

    def test_opacity_mapping(self):
        # TRANSMITTANCE, constant opacity o per unit distance u: the transmittance over l is
        # (1 - o)^(l / u)
        o, u = 0.3, 0.5
        prop, _, _ = make_property([(0.0, o), (1.0, o)], [(0.0, 0.2, 0.4, 0.6)], unit=u)
        T = gum.gumPreIntegrationTable.TRANSMITTANCE
        t = self.build(prop, nl=5, length=2.0, mapping=T)
        rgba = [0.0] * 4
        for k, l in enumerate([0.5, 1.0, 1.5, 2.0]):
            expected = 1.0 - (1.0 - o) ** (l / u)
            t.Integrate(0.1, 0.9, l, rgba)
            self.assertAlmostEqual(rgba[3], expected, places=12)
            self.assertAlmostEqual(rgba[2], 0.6 * expected, places=12)
            t.Lookup(0.1, 0.9, l, rgba)  # l is a table slice: exact to float precision
            self.assertAlmostEqual(rgba[3], expected, places=6)
        # VTK's unstructured-grid integrators: tau = o / u (the default)
        t = self.build(prop, nl=5, length=2.0)
        self.assertEqual(t.GetOpacityMapping(), gum.gumPreIntegrationTable.LINEAR_ATTENUATION)
        t.Integrate(0.1, 0.9, 1.0, rgba)
        self.assertAlmostEqual(rgba[3], 1.0 - math.exp(-o / u), places=12)
        # TRANSMITTANCE: o = 1 is clamped to 1 - 1e-6: tau = 13.8155 / u, no Inf or NaN in the table
        prop, _, _ = make_property([(0.0, 1.0), (1.0, 1.0)], [(0.0, 1, 1, 1)], unit=u)
        t = self.build(prop, nl=5, length=2.0, mapping=T)
        t.Integrate(0.5, 0.5, u, rgba)
        self.assertAlmostEqual(rgba[3], 1.0 - 1e-6, places=12)
        t.Integrate(0.5, 0.5, 0.1 * u, rgba)
        self.assertAlmostEqual(rgba[3], 1.0 - 1e-6 ** 0.1, places=10)
        self.assertTrue(np.all(np.isfinite(table_array(t))))

    def test_isosurfaces(self):
        prop, _, _ = default_property()
        t = gum.gumPreIntegrationTable()
        t.SetVolumeProperty(prop)
        t.SetMethod(gum.gumPreIntegrationTable.ISOSURFACES)
        t.SetScalarResolution(65)
        t.AddTwoSidedIsosurface(0.5, 1, 0, 0, 0, 0, 1, 1.0)
        t.AddIsosurface(0.25, 0, 1, 0, 0.5)
        self.assertEqual(t.GetNumberOfIsosurfaces(), 2)
        t.SetInterpolation(gum.gumPreIntegrationTable.NEAREST)
        self.assertTrue(t.Update())
        rgba = [0.0] * 4
        t.Lookup(0.4, 0.6, 1.0, rgba)   # only 0.5, upwards: red
        self.assertEqual(rgba, [1.0, 0.0, 0.0, 1.0])
        t.Lookup(0.6, 0.4, 1.0, rgba)   # downwards: blue
        self.assertEqual(rgba, [0.0, 0.0, 1.0, 1.0])
        t.Lookup(0.1, 0.6, 1.0, rgba)   # 0.25 (half green) in front of 0.5 (red)
        self.assertEqual(rgba, [0.5, 0.5, 0.0, 1.0])
        t.Lookup(0.3, 0.4, 1.0, rgba)
        self.assertEqual(rgba[3], 0.0)

    def test_errors(self):
        t = gum.gumPreIntegrationTable()
        errors = ErrorCatcher(t)
        self.assertFalse(t.Update())
        self.assertIn("No volume property", errors.messages[-1])
        self.assertIsNone(t.GetTable())
        prop, _, _ = default_property()
        t.SetVolumeProperty(prop)
        t.SetScalarRange(1.0, 1.0)
        self.assertFalse(t.Update())
        self.assertIn("scalar range", errors.messages[-1])
        t.SetScalarRange(0.0, float("nan"))
        self.assertFalse(t.Update())
        t.SetScalarRange(0.0, 1.0)
        t.SetLength(0.0)
        self.assertFalse(t.Update())
        self.assertIn("length", errors.messages[-1])
        t.SetLength(1.0)
        self.assertTrue(t.Update())
        # NaN in the opacity function
        bad, _, _ = make_property([(0.0, 0.5), (1.0, float("nan"))], [(0.0, 1, 1, 1)])
        t.SetVolumeProperty(bad)
        self.assertFalse(t.Update())
        self.assertIn("NaN", errors.messages[-1])
        self.assertEqual(t.GetMemorySize(), 0)
        rgba = [1.0] * 4
        t.Lookup(0.2, 0.4, 1.0, rgba)
        self.assertEqual(rgba, [0.0] * 4)

    def test_cell_lengths(self):
        grid = one_tet_grid(1.0)
        self.assertAlmostEqual(gum.gumPreIntegrationTable.ComputeMaximumCellLength(grid),
                               math.sqrt(3.0))
        self.assertAlmostEqual(gum.gumPreIntegrationTable.ComputeAverageCellThickness(grid),
                               (4.0 / 6.0) / (1.5 + math.sqrt(3.0) / 2.0))

    def test_against_vtk_pre_integration(self):
        # VTK builds its table inside Initialize(volume, scalars), lengths 0 .. the largest cell
        # bounding-box diagonal, tau = o / u, nearest lookup; compare entry by entry
        import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401 (the mapper needs its helper)
        from vtkmodules.vtkRenderingVolume import (vtkUnstructuredGridPreIntegration,
                                                   vtkUnstructuredGridVolumeRayCastMapper)
        prop, opacity, color = default_property()
        # VTK 9.2's integrator splits segments only at colour nodes: give it every opacity node
        for i in range(opacity.GetSize()):
            node = [0.0] * 4
            opacity.GetNodeValue(i, node)
            c = color.GetColor(node[0])
            color.AddRGBPoint(node[0], *c)
        grid = one_tet_grid(1.0)
        n, nl = 32, 16
        length = gum.gumPreIntegrationTable.ComputeMaximumCellLength(grid)
        mapper = vtkUnstructuredGridVolumeRayCastMapper()
        mapper.SetInputData(grid)
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        scalars = grid.GetPointData().GetScalars()
        ours = self.build(prop, n=n, nl=nl, length=length,
                          mapping=gum.gumPreIntegrationTable.LINEAR_ATTENUATION)
        ref = table_array(ours)

        def vtk_difference(incremental):
            vtk_table = vtkUnstructuredGridPreIntegration()
            vtk_table.SetIntegrationTableScalarResolution(n)
            vtk_table.SetIntegrationTableLengthResolution(nl)
            vtk_table.SetIncrementalPreIntegration(incremental)
            vtk_table.Initialize(volume, scalars)
            # VTK's entries through its own Integrate (nearest lookup; exact at the nodes)
            lengths, near, far = vtkDoubleArray(), vtkFloatArray(), vtkFloatArray()
            for a in (lengths, near, far):
                a.SetNumberOfTuples(1)
            worst = 0.0
            for k in range(1, nl):
                for j in range(0, n, 3):
                    for i in range(0, n, 3):
                        lengths.SetValue(0, k * length / (nl - 1))
                        near.SetValue(0, i / (n - 1))
                        far.SetValue(0, j / (n - 1))
                        v = [0.0] * 4
                        vtk_table.Integrate(lengths, near, far, v)
                        worst = max(worst, max(abs(v[c] - ref[i + n * (j + n * k), c])
                                               for c in range(4)))
            return worst
        # VTK integrating every entry (partial pre-integration with its 512^2 psi table):
        # the same numbers to 0.0014 (measured) -- conventions (tau = o / u, premultiplied
        # colour, node-centred sampling, index order) agree
        self.assertLess(vtk_difference(False), 0.003)
        # VTK's default incremental build composes entries of rounded intermediate scalars:
        # measured 0.17 off the exact values on this 32 x 32 x 16 table
        self.assertGreater(vtk_difference(True), 0.05)


def one_tet_grid(edge):
    points = vtkPoints()
    for p in [(0, 0, 0), (edge, 0, 0), (0, edge, 0), (0, 0, edge)]:
        points.InsertNextPoint(*p)
    grid = vtkUnstructuredGrid()
    grid.SetPoints(points)
    grid.InsertNextCell(VTK_TETRA, 4, [0, 1, 2, 3])
    s = vtkFloatArray()
    s.SetName("s")
    for v in (0.0, 1.0, 0.5, 0.25):
        s.InsertNextValue(v)
    grid.GetPointData().SetScalars(s)
    return grid


if __name__ == "__main__":
    unittest.main(verbosity=2)
