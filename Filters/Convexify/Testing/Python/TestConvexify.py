#!/usr/bin/env python3
"""gumConvexify from Python: numbers, not pictures (counts, volumes, convexity, messages)."""
import os
import sys
import time
import unittest

from vtkmodules.vtkCommonCore import vtkCommand, vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, VTK_TETRA, vtkUnstructuredGrid
from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter

import gum

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                                "..", "Testing", "Python"))
from gum_test_grids import generated  # noqa: E402


def volumes(grid):
    f = vtkCellSizeFilter()
    f.SetInputData(grid)
    f.ComputeVertexCountOff()
    f.ComputeLengthOff()
    f.ComputeAreaOff()
    f.Update()
    a = f.GetOutput().GetCellData().GetArray("Volume")
    return [a.GetValue(i) for i in range(a.GetNumberOfTuples())]


def field(ds, name):
    a = ds.GetFieldData().GetArray(name)
    assert a is not None, "field data %s missing" % name
    return a.GetValue(0)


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


def run_filter(cls, grid, **settings):
    f = cls()
    for name, value in settings.items():
        getattr(f, "Set" + name)(value)
    f.SetInputData(grid)
    errors, warnings = [], []

    def on_error(obj, event, data):
        errors.append(data)

    def on_warning(obj, event, data):
        warnings.append(data)
    # the executive reports a RequestData that returned 0 ("... returned failure for request")
    failures = []

    def on_failure(obj, event, data):
        failures.append(data)
    on_error.CallDataType = 'string0'
    on_warning.CallDataType = 'string0'
    on_failure.CallDataType = 'string0'
    f.AddObserver(vtkCommand.ErrorEvent, on_error)
    f.AddObserver(vtkCommand.WarningEvent, on_warning)
    f.GetExecutive().AddObserver(vtkCommand.ErrorEvent, on_failure)
    f.failed_requests = failures
    start = time.time()
    f.Update()
    return f, f.GetOutput(), errors, warnings, time.time() - start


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


class TestEdgeCollapse(unittest.TestCase):
    def convexified(self, mesh_type=gum.gumMeshSource.HEAT_SINK, cells=3000):
        conv = gum.gumConvexify()
        conv.SetInputData(generated(mesh_type, cells))
        conv.Update()
        return conv.GetOutput()

    def test_halves_the_real_cells_and_stays_convex(self):
        grid = self.convexified()
        real_in = sum(1 for t in range(grid.GetNumberOfCells())
                      if not grid.GetCellData().GetArray("Imaginary").GetValue(t))
        f, out, errors, warnings, seconds = run_filter(gum.gumEdgeCollapse, grid)
        self.assertEqual(errors, [])
        self.assertGreater(f.GetNumberOfCollapses(), 100)
        self.assertLessEqual(f.GetNumberOfRealCells(), real_in // 2 + 1)
        flags = out.GetCellData().GetArray("Imaginary")
        self.assertEqual(sum(1 for t in range(out.GetNumberOfCells()) if not flags.GetValue(t)),
                         f.GetNumberOfRealCells())
        self.assertTrue(all(v > 0 for v in volumes(out)), "no inverted cell")
        self.assertAlmostEqual(sum(volumes(out)), sum(volumes(grid)), delta=1e-9 * sum(volumes(grid)))
        p = gum.gumMeshProperties()
        p.SetInputData(out)
        p.ComputeGradientsOff()
        p.Update()
        self.assertTrue(p.GetIsConvex(), "the hull is kept")
        self.assertEqual(field(p.GetOutput(), "gumNumberOfNonManifoldFaces"), 0)
        # point data: every array of the input, for every point, within the input's range
        t = grid.GetPointData().GetArray("Temperature")
        s = out.GetPointData().GetArray("Temperature")
        self.assertEqual(s.GetNumberOfTuples(), out.GetNumberOfPoints())
        self.assertGreaterEqual(s.GetRange()[0], t.GetRange()[0] - 1e-12)
        self.assertLessEqual(s.GetRange()[1], t.GetRange()[1] + 1e-12)
        steps = f.GetStepsOutput()
        self.assertEqual(steps.GetNumberOfRows(), f.GetNumberOfCollapses())
        self.assertEqual(steps.GetColumnByName("RealCells").GetValue(steps.GetNumberOfRows() - 1),
                         f.GetNumberOfRealCells())
        self.assertEqual(field(out, "gumNumberOfCollapses"), f.GetNumberOfCollapses())
        self.assertLess(seconds, 20)

    def test_scalar_error_bound_and_real_cells_only(self):
        grid = self.convexified(gum.gumMeshSource.TREFOIL_TUBE)
        f, out, errors, _, _ = run_filter(gum.gumEdgeCollapse, grid, TargetReduction=0.9,
                                          MaximumScalarError=0.05, KeepImaginaryCells=False,
                                          VertexPlacement=gum.gumEdgeCollapse.BEST)
        self.assertEqual(errors, [])
        self.assertGreater(f.GetNumberOfCollapses(), 50)
        self.assertGreaterEqual(f.GetMeasuredScalarError(), 0.0)
        self.assertLessEqual(f.GetMeasuredScalarError(), 0.05)
        flags = out.GetCellData().GetArray("Imaginary")
        self.assertEqual(flags.GetRange(), (0.0, 0.0), "real cells only")
        self.assertEqual(out.GetNumberOfCells(), f.GetNumberOfRealCells())

    def test_target_count_optimal_placement_features_and_steps(self):
        grid = self.convexified()
        f, out, errors, _, _ = run_filter(gum.gumEdgeCollapse, grid, TargetNumberOfCells=1000,
                                          VertexPlacement=gum.gumEdgeCollapse.OPTIMAL)
        self.assertEqual(errors, [])
        self.assertLessEqual(f.GetNumberOfRealCells(), 1000)
        # the heat sink's fins and base have sharp edges: the OpenMesh boundary finds them
        self.assertGreater(field(out, "gumNumberOfFeatureEdges"), 100)
        self.assertGreater(field(out, "gumRejectedFeature"), 0)
        steps = f.GetStepsOutput()
        boundary = steps.GetColumnByName("BoundaryError")
        self.assertIsNotNone(boundary)
        self.assertEqual(boundary.GetNumberOfTuples(), f.GetNumberOfCollapses())
        self.assertTrue(all(v > 0 for v in volumes(out)), "no inverted cell")
        # the feature test off: the fins may be cut down, more collapses pass at the same target
        g, _, errors, _, _ = run_filter(gum.gumEdgeCollapse, grid, TargetNumberOfCells=1000,
                                        VertexPlacement=gum.gumEdgeCollapse.OPTIMAL,
                                        FeatureAngle=180.0)
        self.assertEqual(errors, [])
        self.assertEqual(field(g.GetOutput(), "gumNumberOfFeatureEdges"), 0)
        self.assertEqual(field(g.GetOutput(), "gumRejectedFeature"), 0)

    def test_no_slivers(self):
        # the heat sink at 15 %, optimal placement: without the sliver test some imaginary cells
        # come out flat up to rounding; with the default bound none is flatter than 1e-6
        grid = self.convexified()

        def smallest_shape(out):
            pts = out.GetPoints()
            shapes = []
            for t, v in enumerate(volumes(out)):
                ids = out.GetCell(t).GetPointIds()
                p = [pts.GetPoint(ids.GetId(k)) for k in range(4)]
                longest = max(sum((p[i][c] - p[j][c]) ** 2 for c in range(3)) ** 0.5
                              for i in range(4) for j in range(i + 1, 4))
                shapes.append(v / longest ** 3)
            return min(shapes)

        results = {}
        for bound in (0.0, None):
            settings = dict(TargetReduction=0.85, VertexPlacement=gum.gumEdgeCollapse.OPTIMAL)
            if bound is not None:
                settings["MinimumRelativeVolume"] = bound
            f, out, errors, _, _ = run_filter(gum.gumEdgeCollapse, grid, **settings)
            self.assertEqual(errors, [])
            results[bound] = (smallest_shape(out), field(out, "gumRejectedSliver"))
            self.assertTrue(all(v > 0 for v in volumes(out)), "no inverted cell")
        self.assertEqual(gum.gumEdgeCollapse().GetMinimumRelativeVolume(), 1e-6)
        self.assertLess(results[0.0][0], 1e-12, "the run makes slivers without the test")
        self.assertEqual(results[0.0][1], 0)
        self.assertGreaterEqual(results[None][0], 1e-6)
        self.assertGreater(results[None][1], 0)

    def test_progress_and_abort(self):
        grid = self.convexified(gum.gumMeshSource.TREFOIL_TUBE, 20000)
        f = gum.gumEdgeCollapse()
        f.SetInputData(grid)
        f.SetTargetReduction(0.9)
        seen = []
        f.AddObserver(vtkCommand.ProgressEvent, lambda o, e: seen.append(o.GetProgress()))
        f.Update()
        self.assertGreater(len(seen), 3)
        self.assertEqual(seen[-1], 1.0)
        self.assertEqual(seen, sorted(seen))
        g = gum.gumEdgeCollapse()
        g.SetInputData(grid)
        g.SetTargetReduction(0.9)

        def stop(o, e):
            if o.GetProgress() > 0.2:
                o.SetAbortExecute(1)
        g.AddObserver(vtkCommand.ProgressEvent, stop)
        start = time.time()
        g.Update()
        self.assertLess(time.time() - start, 10)
        self.assertEqual(g.GetOutput().GetNumberOfCells(), 0)

    def test_multiple_choice_selection(self):
        # the fast mode: same validity (convex, no inverted cell, the hull's volume), the target
        # reached, reproducible with its seed, and a different mesh from the greedy order
        grid = self.convexified(gum.gumMeshSource.TREFOIL_TUBE)
        real_in = sum(1 for t in range(grid.GetNumberOfCells())
                      if not grid.GetCellData().GetArray("Imaginary").GetValue(t))
        self.assertEqual(gum.gumEdgeCollapse().GetEdgeSelection(), gum.gumEdgeCollapse.GREEDY)
        runs = []
        for seed in (1, 1, 2):
            f, out, errors, _, _ = run_filter(
                gum.gumEdgeCollapse, grid, EdgeSelection=gum.gumEdgeCollapse.MULTIPLE_CHOICE,
                RandomSeed=seed, CandidatesPerStep=8)
            self.assertEqual(errors, [])
            self.assertLessEqual(f.GetNumberOfRealCells(), (real_in + 1) // 2)
            self.assertEqual(field(out, "gumNumberOfMultipleChoiceCollapses"),
                             f.GetNumberOfCollapses(), "the random steps did all the work")
            self.assertTrue(all(v > 0 for v in volumes(out)), "no inverted cell")
            self.assertAlmostEqual(sum(volumes(out)), sum(volumes(grid)),
                                   delta=1e-9 * sum(volumes(grid)))
            pts = out.GetPoints()
            runs.append([pts.GetPoint(k) for k in range(pts.GetNumberOfPoints())])
        self.assertEqual(runs[0], runs[1], "the same seed gives the same mesh")
        self.assertNotEqual(runs[0], runs[2], "another seed another mesh")
        g, greedy, _, _, _ = run_filter(gum.gumEdgeCollapse, grid)
        self.assertEqual(field(greedy, "gumNumberOfMultipleChoiceCollapses"), 0)
        gp = greedy.GetPoints()
        self.assertNotEqual(runs[0], [gp.GetPoint(k) for k in range(gp.GetNumberOfPoints())])

    def test_non_convex_input_is_an_error(self):
        grid = generated(gum.gumMeshSource.TREFOIL_TUBE, 2000)
        f, out, errors, _, seconds = run_filter(gum.gumEdgeCollapse, grid)
        self.assertEqual(len(errors), 1, errors)
        self.assertIn("run gumConvexify first", errors[0])
        self.assertEqual(out.GetNumberOfCells(), 0)
        self.assertLess(seconds, 5)


if __name__ == "__main__":
    unittest.main()
