#!/usr/bin/env python3
"""gumEdgeCollapse from Python, on gumConvexify's output: numbers, not pictures (counts, volumes,
convexity kept, point data, error bounds, messages)."""
import os
import sys
import time
import unittest

from vtkmodules.vtkCommonCore import vtkCommand

import gum

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                                "..", "Testing", "Python"))
from gum_test_grids import field, generated, run_filter, volumes  # noqa: E402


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
