#!/usr/bin/env python3
"""gumConvexify from Python: numbers, not pictures (counts, volumes, convexity, messages).
The edge collapse of its output: Filters/EdgeCollapse/Testing/Python/TestEdgeCollapse.py."""
import os
import sys
import time
import unittest

from vtkmodules.vtkCommonCore import vtkCommand, vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, VTK_TETRA, vtkUnstructuredGrid

import gum

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                                "..", "Testing", "Python"))
from gum_test_grids import field, generated, run_filter, volumes  # noqa: E402


def block(n=2, spacing=1.0):
    """(n x n x n) unit cubes as tetrahedra (gumTetrahedralize), with a point and a cell array."""
    ug = vtkUnstructuredGrid()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for k in range(n + 1):
        for j in range(n + 1):
            for i in range(n + 1):
                pts.InsertNextPoint(i * spacing, j * spacing, k * spacing)
    ug.SetPoints(pts)
    ids = lambda i, j, k: i + (n + 1) * (j + (n + 1) * k)
    for k in range(n):
        for j in range(n):
            for i in range(n):
                ug.InsertNextCell(VTK_HEXAHEDRON, 8, [
                    ids(i, j, k), ids(i + 1, j, k), ids(i + 1, j + 1, k), ids(i, j + 1, k),
                    ids(i, j, k + 1), ids(i + 1, j, k + 1), ids(i + 1, j + 1, k + 1),
                    ids(i, j + 1, k + 1)])
    s = vtkDoubleArray()
    s.SetName("s")
    for p in range(ug.GetNumberOfPoints()):
        x, y, z = ug.GetPoint(p)
        s.InsertNextValue(x + 2 * y + 3 * z)
    ug.GetPointData().SetScalars(s)
    c = vtkDoubleArray()
    c.SetName("cellValue")
    for t in range(ug.GetNumberOfCells()):
        c.InsertNextValue(t + 1.0)
    ug.GetCellData().AddArray(c)
    tet = gum.gumTetrahedralize()
    tet.SetInputData(ug)
    tet.Update()
    return tet.GetOutput()


def l_shape():
    """A 2x2x2 block of cubes minus one corner cube: non-convex (one reflex corner)."""
    g = block(2)
    keep = vtkUnstructuredGrid()
    keep.SetPoints(g.GetPoints())
    keep.GetPointData().ShallowCopy(g.GetPointData())
    cv = vtkDoubleArray()
    cv.SetName("cellValue")
    src = g.GetCellData().GetArray("cellValue")
    for t in range(g.GetNumberOfCells()):
        cell = g.GetCell(t)
        cx = sum(g.GetPoint(cell.GetPointId(k))[0] for k in range(4)) / 4
        cy = sum(g.GetPoint(cell.GetPointId(k))[1] for k in range(4)) / 4
        if cx > 1 and cy > 1:
            continue
        keep.InsertNextCell(VTK_TETRA, 4, [cell.GetPointId(k) for k in range(4)])
        cv.InsertNextValue(src.GetValue(t))
    keep.GetCellData().AddArray(cv)
    return keep


def run(grid, **settings):
    return run_filter(gum.gumConvexify, grid, **settings)


class TestConvexify(unittest.TestCase):
    def check_convexified(self, grid, f, out):
        n, ni = grid.GetNumberOfCells(), f.GetNumberOfImaginaryCells()
        self.assertTrue(f.GetConvexified())
        self.assertEqual(out.GetNumberOfCells(), n + ni)
        self.assertEqual(out.GetNumberOfPoints(),
                         grid.GetNumberOfPoints() + f.GetNumberOfNewPoints())
        imaginary = out.GetCellData().GetArray("Imaginary")
        self.assertIsNotNone(imaginary)
        wrong = [t for t in range(out.GetNumberOfCells()) if imaginary.GetValue(t) != (t >= n)]
        self.assertEqual(wrong[:5], [], "Imaginary is 0 on the input cells, 1 on the added ones")
        # the real cells are the input's, unchanged, and keep their volume
        for t in range(0, n, max(1, n // 97)):
            self.assertEqual([out.GetCell(t).GetPointId(k) for k in range(4)],
                             [grid.GetCell(t).GetPointId(k) for k in range(4)])
        vin, vout = volumes(grid), volumes(out)
        self.assertAlmostEqual(sum(vout[:n]), sum(vin), delta=1e-12 * sum(vin))
        self.assertTrue(all(v > 0 for v in vout[n:]), "imaginary cells positively oriented")
        self.assertAlmostEqual(sum(vout[n:]), f.GetImaginaryVolume(), delta=1e-9 * sum(vout))
        # convex and conforming (gumMeshProperties: closed, locally convex, one component)
        p = gum.gumMeshProperties()
        p.SetInputData(out)
        p.ComputeGradientsOff()
        p.Update()
        self.assertTrue(p.GetIsConvex())
        self.assertEqual(p.GetNumberOfComponents(), 1)
        self.assertEqual(field(p.GetOutput(), "gumNumberOfNonManifoldFaces"), 0)
        self.assertEqual(field(p.GetOutput(), "gumNumberOfFoldedFaces"), 0)
        self.assertEqual(field(out, "gumNumberOfImaginaryCells"), ni)
        # point data for every point
        for k in range(grid.GetPointData().GetNumberOfArrays()):
            name = grid.GetPointData().GetArrayName(k)
            self.assertEqual(out.GetPointData().GetArray(name).GetNumberOfTuples(),
                             out.GetNumberOfPoints(), name)

    def test_heat_sink(self):
        grid = generated(gum.gumMeshSource.HEAT_SINK, 3000)
        f, out, errors, warnings, seconds = run(grid)
        self.assertEqual(errors, [])
        self.assertGreater(f.GetNumberOfImaginaryCells(), 0)
        self.assertGreaterEqual(f.GetNumberOfGapRegions(), 5, "the cavity and the fin slots")
        self.assertFalse(f.GetAlreadyConvex())
        self.check_convexified(grid, f, out)
        self.assertLess(seconds, 20)

    def test_trefoil(self):
        grid = generated(gum.gumMeshSource.TREFOIL_TUBE, 3000)
        f, out, errors, warnings, _ = run(grid)
        self.assertEqual(errors, [])
        self.check_convexified(grid, f, out)

    def test_already_convex(self):
        grid = generated(gum.gumMeshSource.SPHERE_DISTANCE, 2000)
        f, out, errors, warnings, _ = run(grid)
        self.assertEqual(errors + warnings, [])
        self.assertTrue(f.GetAlreadyConvex())
        self.assertEqual(f.GetNumberOfImaginaryCells(), 0)
        self.assertEqual(out.GetNumberOfCells(), grid.GetNumberOfCells())
        self.assertEqual(field(out, "gumAlreadyConvex"), 1)
        self.check_convexified(grid, f, out)

    def test_cell_data_and_point_data(self):
        grid = l_shape()
        f, out, errors, warnings, _ = run(grid)
        self.assertEqual(errors, [])
        self.check_convexified(grid, f, out)
        n = grid.GetNumberOfCells()
        values = out.GetCellData().GetArray("cellValue")
        self.assertEqual([values.GetValue(t) for t in range(n)],
                         [grid.GetCellData().GetArray("cellValue").GetValue(t) for t in range(n)])
        self.assertEqual(set(values.GetValue(t) for t in range(n, out.GetNumberOfCells())), {0.0})
        s = out.GetPointData().GetArray("s")
        for p in range(grid.GetNumberOfPoints()):
            self.assertEqual(s.GetValue(p), grid.GetPointData().GetArray("s").GetValue(p))
        # the missing corner cube is filled: imaginary volume 1, total 8
        self.assertAlmostEqual(f.GetImaginaryVolume(), 1.0, places=12)

    def test_progress_and_abort(self):
        grid = generated(gum.gumMeshSource.TREFOIL_TUBE, 3000)
        f = gum.gumConvexify()
        f.SetInputData(grid)
        seen = []
        f.AddObserver(vtkCommand.ProgressEvent, lambda o, e: seen.append(o.GetProgress()))
        f.Update()
        self.assertGreater(len(seen), 3)
        self.assertEqual(seen[-1], 1.0)
        self.assertEqual(seen, sorted(seen))

        g = gum.gumConvexify()
        g.SetInputData(grid)

        def stop(o, e):
            if o.GetProgress() > 0.25:
                o.SetAbortExecute(1)
        g.AddObserver(vtkCommand.ProgressEvent, stop)
        start = time.time()
        g.Update()
        self.assertLess(time.time() - start, 10)
        self.assertEqual(g.GetOutput().GetNumberOfCells(), 0)
        self.assertFalse(g.GetConvexified())


class TestConvexifyBadInput(unittest.TestCase):
    def check_failed(self, f, out):
        """The error policy of every gum filter: an empty output and RequestData returns 0."""
        self.assertFalse(f.GetConvexified())
        self.assertEqual(out.GetNumberOfCells(), 0, "the output of a failed run is empty")
        self.assertEqual(out.GetNumberOfPoints(), 0, "the output of a failed run is empty")
        self.assertEqual(len(f.failed_requests), 1, "RequestData must return 0 on an error")
        self.assertIn("returned failure for request", f.failed_requests[0])

    def test_inverted_cells_fail(self):
        grid = block(2)
        ids = [grid.GetCell(3).GetPointId(k) for k in range(4)]
        ids[1], ids[2] = ids[2], ids[1]
        grid.ReplaceCell(3, 4, ids)
        f, out, errors, warnings, seconds = run(grid)
        self.assertEqual(len(errors), 1, errors)
        self.assertIn("inverted (negative volume; first: cell 3)", errors[0])
        self.assertIn("gumCleanTetrahedra", errors[0])
        self.check_failed(f, out)
        self.assertIsNone(out.GetCellData().GetArray("Imaginary"))
        self.assertLess(seconds, 5)

    def test_duplicate_points(self):
        a = block(1)
        b = block(1)
        pts = b.GetPoints()
        for p in range(pts.GetNumberOfPoints()):
            x, y, z = pts.GetPoint(p)
            pts.SetPoint(p, x + 1, y, z)
        from vtkmodules.vtkFiltersCore import vtkAppendFilter
        app = vtkAppendFilter()
        app.AddInputData(a)
        app.AddInputData(b)
        app.Update()
        f, out, errors, warnings, _ = run(app.GetOutput())
        self.assertEqual(len(errors), 1, errors)
        self.assertIn("same position", errors[0])
        self.check_failed(f, out)

    def test_not_tetrahedra(self):
        ug = vtkUnstructuredGrid()
        pts = vtkPoints()
        for p in [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1),
                  (0, 1, 1)]:
            pts.InsertNextPoint(p)
        ug.SetPoints(pts)
        ug.InsertNextCell(VTK_HEXAHEDRON, 8, list(range(8)))
        f, out, errors, warnings, _ = run(ug)
        self.assertEqual(len(errors), 1, errors)
        self.assertIn("not tetrahedra", errors[0])
        self.check_failed(f, out)

    def test_empty(self):
        f, out, errors, warnings, _ = run(vtkUnstructuredGrid())
        self.assertEqual(errors, [])
        self.assertTrue(any("no cells" in w for w in warnings), warnings)
        self.assertEqual(out.GetNumberOfCells(), 0)

    def test_time_limit(self):
        grid = generated(gum.gumMeshSource.TREFOIL_TUBE, 20000)
        f, out, errors, warnings, seconds = run(grid, TimeLimit=0.01)
        self.assertEqual(len(errors), 1, errors)
        self.assertIn("time limit of 0.01 s", errors[0])
        self.assertIn("boundary surface 1 of 1", errors[0])
        self.check_failed(f, out)
        self.assertLess(seconds, 5)

    def test_touching_parts_warn(self):
        a = block(1)
        b = block(1)
        pts = b.GetPoints()
        for p in range(pts.GetNumberOfPoints()):
            x, y, z = pts.GetPoint(p)
            pts.SetPoint(p, x + 1, y + 1, z)
        from vtkmodules.vtkFiltersCore import vtkAppendFilter
        app = vtkAppendFilter()
        app.AddInputData(a)
        app.AddInputData(b)
        app.MergePointsOn()
        app.Update()
        grid = app.GetOutput()
        f, out, errors, warnings, _ = run(grid)
        self.assertEqual(errors, [])
        self.assertEqual(len(warnings), 1, warnings)
        self.assertIn("not a 2-manifold", warnings[0])
        self.assertTrue(f.GetConvexified())


if __name__ == "__main__":
    unittest.main()
