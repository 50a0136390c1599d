#!/usr/bin/env python3
"""gum's visibility sort from Python: the filter's order and arrays on meshes whose order is
known, the three-tetrahedron cycle as one cluster, and VTK's own vtkProjectedTetrahedraMapper
rendering with gumVisibilitySort - using gum's order, and sorting only when the viewpoint
changes. Rendering needs a display (ctest has one; by hand: scripts/with-xvfb.sh)."""
import os
import sys
import unittest

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, VTK_TETRA, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkCellCenterDepthSort,
                                         vtkColorTransferFunction, vtkVolumeProperty,
                                         vtkWindowToImageFilter)

import gum
from sorting_scenes import sorted_pt_window  # also loads VTK's OpenGL factories

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                                "..", "Testing", "Python"))
from gum_test_grids import tets  # noqa: E402


def grid(points, cells, cell_type=VTK_TETRA):
    return tets(points, cells, kind=cell_type)


def two_tets():
    """Cell 0 has its apex at the origin, cell 1 at (1, 1, 1); they share face (1, 2, 3)."""
    return grid([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)],
                [(0, 1, 2, 3), (4, 1, 3, 2)])


def source(mesh_type, cells=3000):
    src = gum.gumMeshSource()
    src.SetMeshType(mesh_type)
    src.SetTargetNumberOfCells(cells)
    src.Update()
    return src.GetOutput()


def values(array):
    return [array.GetValue(i) for i in range(array.GetNumberOfTuples())]


def field(ds, name):
    a = ds.GetFieldData().GetAbstractArray(name)
    assert a is not None, "field data %s missing" % name
    return a.GetValue(0)


def sort_filter(data, position, focal, parallel=False, method=None):
    f = gum.gumVisibilitySortFilter()
    f.SetInputData(data)
    f.SetCameraPosition(position)
    f.SetCameraFocalPoint(focal)
    f.SetParallelProjection(parallel)
    if method is not None:
        f.SetMethod(method)
    f.Update()
    return f


class TestFilter(unittest.TestCase):
    def test_two_tets_known_order(self):
        data = two_tets()
        for parallel in (0, 1):
            for method in range(6):
                f = sort_filter(data, (4, 4, 4.5), (0.5, 0.5, 0.5), parallel, method)
                out = f.GetOutput()
                self.assertEqual(values(out.GetCellData().GetArray("gumOriginalCellId")), [0, 1])
                self.assertEqual(values(out.GetCellData().GetArray("gumSortRank")), [0, 1])
                self.assertEqual(values(out.GetCellData().GetArray("gumClusterId")), [-1, -1])
                f = sort_filter(data, (-3, -3.5, -3), (0.5, 0.5, 0.5), parallel, method)
                out = f.GetOutput()
                self.assertEqual(values(out.GetCellData().GetArray("gumOriginalCellId")), [1, 0])
                # the reordered cells are the input's cells
                self.assertEqual([out.GetCell(0).GetPointId(k) for k in range(4)], [4, 1, 3, 2])

    def test_three_tet_cycle_is_one_cluster(self):
        data = source(gum.gumMeshSource.THREE_TET_CYCLE)
        f = sort_filter(data, (0, 0, 8), (0, 0, 0.5), 1)
        out = f.GetOutput()
        self.assertEqual(f.GetNumberOfCycles(), 1)
        self.assertEqual(f.GetLargestCycle(), 3)
        self.assertEqual(field(out, "gumNumberOfCycles"), 1)
        self.assertEqual(field(out, "gumSortMethod"), "MPVOC")
        self.assertEqual(values(out.GetCellData().GetArray("gumClusterId")), [0, 0, 0])

    def test_statistics_and_reuse(self):
        data = source(gum.gumMeshSource.SPHERE_DISTANCE, 5000)
        f = sort_filter(data, (3, 2, 1), (0, 0, 0))
        n = data.GetNumberOfCells()
        self.assertEqual(f.GetNumberOfEmittedCells(), n)
        self.assertEqual(f.GetOutput().GetNumberOfCells(), n)
        self.assertFalse(f.GetLastSortReused())
        self.assertGreater(f.GetSortTime(), 0.0)
        self.assertEqual(f.GetNumberOfCycles(), 0)
        for name in ("gumPhase2Seconds", "gumPhase3Seconds", "gumSortSeconds",
                     "gumNumberOfEdgeOnFaces", "gumNumberOfOcclusionEdges"):
            field(f.GetOutput(), name)
        # the view-up does not change the order: the filter re-executes, the sorter reuses it
        f.SetCameraViewUp(1, 0, 0)
        f.Update()
        self.assertTrue(f.GetLastSortReused())
        f.SetCameraPosition(3, 2, 2)
        f.Update()
        self.assertFalse(f.GetLastSortReused())

    def test_imaginary_cells_are_dropped(self):
        data = source(gum.gumMeshSource.SPHERE_DISTANCE, 2000)
        n = data.GetNumberOfCells()
        flags = vtkUnsignedCharArray()
        flags.SetName("Imaginary")
        flags.SetNumberOfTuples(n)
        for c in range(n):
            flags.SetValue(c, 1 if c % 3 == 0 else 0)
        data.GetCellData().AddArray(flags)
        f = sort_filter(data, (3, 2, 1), (0, 0, 0))
        out = f.GetOutput()
        self.assertEqual(out.GetNumberOfCells(), n - (n + 2) // 3)
        self.assertTrue(all(v % 3 != 0 for v in
                            values(out.GetCellData().GetArray("gumOriginalCellId"))))

    def test_opacity_drops_transparent_cells(self):
        data = source(gum.gumMeshSource.SPHERE_DISTANCE, 3000)
        opacity = vtkPiecewiseFunction()
        opacity.AddPoint(0.0, 0.0)
        opacity.AddPoint(0.3, 0.0)
        opacity.AddPoint(0.35, 1.0)
        f = gum.gumVisibilitySortFilter()
        f.SetInputData(data)
        f.SetScalarOpacity(opacity)
        f.Update()
        self.assertLess(f.GetNumberOfEmittedCells(), data.GetNumberOfCells())
        self.assertGreater(f.GetNumberOfEmittedCells(), 0)

    def test_non_tetrahedral_input_is_an_error(self):
        hexa = grid([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1),
                     (0, 1, 1)], [tuple(range(8))], VTK_HEXAHEDRON)
        f = gum.gumVisibilitySortFilter()
        f.SetInputData(hexa)
        f.GlobalWarningDisplayOff()  # the error is expected; global flag, restored below
        try:
            f.Update()
        finally:
            f.GlobalWarningDisplayOn()
        self.assertEqual(f.GetOutput().GetNumberOfCells(), 0)


def render_window(data, sort, size=160):
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(0.0, 0.6)
    opacity.AddPoint(1.0, 0.1)
    colors = vtkColorTransferFunction()
    colors.AddRGBPoint(0.0, 1.0, 0.3, 0.1)
    colors.AddRGBPoint(1.0, 0.1, 0.3, 1.0)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(colors)
    win, ren, volume = sorted_pt_window(data, sort, prop, size)
    ren.GetActiveCamera().Azimuth(30)
    ren.GetActiveCamera().Elevation(20)
    ren.ResetCameraClippingRange()
    return win, ren, volume


def non_background_pixels(win):
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    grab.Update()
    scalars = grab.GetOutput().GetPointData().GetScalars()
    count = 0
    for i in range(scalars.GetNumberOfTuples()):
        r, g, b = scalars.GetTuple3(i)[:3]
        count += (r, g, b) != (255, 255, 255)
    return count


class TestMapper(unittest.TestCase):
    def test_projected_tetrahedra_mapper_uses_gum_order(self):
        data = source(gum.gumMeshSource.TREFOIL_TUBE, 4000)
        sort = gum.gumVisibilitySort()
        win, ren, volume = render_window(data, sort)
        mapper = volume.GetMapper()
        if not mapper.IsSupported(win):
            self.skipTest("vtkProjectedTetrahedraMapper is not supported by this OpenGL")
        win.Render()
        n = data.GetNumberOfCells()
        self.assertGreaterEqual(sort.GetNumberOfTraversals(), 1)
        self.assertEqual(sort.GetNumberOfCellsReturned(), n, "every cell came from gum")
        self.assertEqual(sort.GetNumberOfSorts(), 1)
        self.assertGreater(non_background_pixels(win), 500, "something was drawn")
        # the order the mapper got is gum's order for the renderer's camera
        used = vtkIdTypeArray()
        sort.GetSortedCells(used)
        f = gum.gumVisibilitySortFilter()
        f.SetInputData(data)
        f.SetCamera(ren.GetActiveCamera())
        f.Update()
        self.assertEqual(values(used),
                         values(f.GetOutput().GetCellData().GetArray("gumOriginalCellId")))
        # a re-render with an unchanged camera costs no sort; a new viewpoint does
        win.Render()
        self.assertEqual(sort.GetNumberOfSorts(), 1)
        self.assertTrue(sort.GetLastSortReused())
        self.assertEqual(sort.GetNumberOfCellsReturned(), n)
        ren.GetActiveCamera().Azimuth(40)
        ren.ResetCameraClippingRange()
        win.Render()
        self.assertEqual(sort.GetNumberOfSorts(), 2)
        self.assertFalse(sort.GetLastSortReused())
        # the volume's model transform is applied: moving the volume changes the viewpoint
        volume.SetPosition(0.5, 0, 0)
        win.Render()
        self.assertEqual(sort.GetNumberOfSorts(), 3)

    def test_opacity_skips_transparent_cells_in_the_mapper(self):
        data = source(gum.gumMeshSource.SPHERE_DISTANCE, 3000)
        sort = gum.gumVisibilitySort()
        opacity = vtkPiecewiseFunction()
        opacity.AddPoint(0.0, 0.0)
        opacity.AddPoint(0.3, 0.0)
        opacity.AddPoint(0.35, 0.5)
        sort.SetScalarOpacity(opacity)
        win, ren, volume = render_window(data, sort)
        if not volume.GetMapper().IsSupported(win):
            self.skipTest("vtkProjectedTetrahedraMapper is not supported by this OpenGL")
        win.Render()
        self.assertLess(sort.GetNumberOfCellsReturned(), data.GetNumberOfCells())
        self.assertEqual(sort.GetNumberOfCellsReturned(), sort.GetNumberOfEmittedCells())

    def test_centroid_method_matches_vtk_cell_center_depth_sort(self):
        data = source(gum.gumMeshSource.HEAT_SINK, 3000)
        camera = vtkCamera()
        camera.SetPosition(9, -6, 7)
        camera.SetFocalPoint(2, 2, 1)
        orders = []
        for s in (gum.gumVisibilitySort(), vtkCellCenterDepthSort()):
            if isinstance(s, gum.gumVisibilitySort):
                s.SetMethod(gum.gumVisibilitySort.CENTROID)
            s.SetInput(data)
            s.SetCamera(camera)
            s.SetMaxCellsReturned(500)
            s.InitTraversal()
            order = []
            batch = s.GetNextCells()
            while batch is not None:
                order += values(batch)
                batch = s.GetNextCells()
            orders.append(order)
        self.assertEqual(sorted(orders[0]), list(range(data.GetNumberOfCells())))
        self.assertEqual(sorted(orders[1]), list(range(data.GetNumberOfCells())))
        # both are sorted by the centroid's depth along the view direction (VTK in float)
        d = [9 - 2, -6 - 2, 7 - 1]

        def depth(c):
            cell = data.GetCell(c)
            pts = [data.GetPoint(cell.GetPointId(k)) for k in range(4)]
            return sum(d[i] * sum(p[i] for p in pts) / 4.0 for i in range(3))
        for order in orders:
            depths = [depth(c) for c in order]
            self.assertTrue(all(b >= a - 1e-4 for a, b in zip(depths, depths[1:])))

    def test_non_tetrahedral_input_falls_back(self):
        hexa = grid([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1),
                     (0, 1, 1)], [tuple(range(8))], VTK_HEXAHEDRON)
        sort = gum.gumVisibilitySort()
        camera = vtkCamera()
        sort.SetInput(hexa)
        sort.SetCamera(camera)
        sort.GlobalWarningDisplayOff()  # the fallback warning is expected
        try:
            sort.InitTraversal()
        finally:
            sort.GlobalWarningDisplayOn()
        self.assertEqual(values(sort.GetNextCells()), [0])
        self.assertIsNone(sort.GetNextCells())


if __name__ == "__main__":
    unittest.main(verbosity=2)
