#!/usr/bin/env python3
"""Filter tests: numbers, not pictures (counts, volumes, adjacency invariants, no cracks)."""
import math
import os
import random
import sys
import unittest

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_PYRAMID, VTK_TETRA, VTK_WEDGE,
                                           vtkImageData, vtkStructuredGrid, vtkUnstructuredGrid)
from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter

import gum

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                                "..", "Testing", "Python"))
from gum_test_grids import generated  # noqa: E402


def total_volume(grid):
    f = vtkCellSizeFilter()
    f.SetInputData(grid)
    f.ComputeVertexCountOff()
    f.ComputeLengthOff()
    f.ComputeAreaOff()
    f.ComputeSumOn()
    f.Update()
    a = f.GetOutput().GetCellData().GetArray("Volume")
    return sum(a.GetValue(i) for i in range(a.GetNumberOfTuples()))


def field(ds, name):
    a = ds.GetFieldData().GetArray(name)
    assert a is not None, "field data %s missing" % name
    return a.GetValue(0)


def properties(grid):
    p = gum.gumMeshProperties()
    p.SetInputData(grid)
    p.Update()
    return p


def image(nx, ny, nz, scalar=None):
    img = vtkImageData()
    img.SetDimensions(nx, ny, nz)
    img.SetSpacing(0.5, 1.0, 2.0)
    s = vtkDoubleArray()
    s.SetName("s")
    s.SetNumberOfTuples(nx * ny * nz)
    for i in range(nx * ny * nz):
        x, y, z = img.GetPoint(i)
        s.SetValue(i, scalar(x, y, z) if scalar else x + 2 * y + 3 * z)
    img.GetPointData().SetScalars(s)
    return img


def curvilinear(nr=4, nt=9, nz=3):
    """A quarter-annulus shell: curvilinear, right-handed in (r, theta, z)."""
    sg = vtkStructuredGrid()
    sg.SetDimensions(nr, nt, nz)
    pts = vtkPoints()
    for k in range(nz):
        for j in range(nt):
            for i in range(nr):
                r = 1.0 + i / (nr - 1)
                t = 0.5 * math.pi * j / (nt - 1)
                pts.InsertNextPoint(r * math.cos(t), r * math.sin(t), 0.5 * k)
    sg.SetPoints(pts)
    return sg


class TestTetrahedralize(unittest.TestCase):
    def run_filter(self, data, split=None):
        f = gum.gumTetrahedralize()
        f.SetInputData(data)
        if split is not None:
            f.SetHexSplit(split)
        f.Update()
        return f, f.GetOutput()

    def test_image_five_and_six(self):
        img = image(5, 4, 3)
        cells = 4 * 3 * 2
        for split, per in ((gum.gumTetrahedralize.FIVE_TETS, 5), (gum.gumTetrahedralize.SIX_TETS, 6)):
            f, out = self.run_filter(img, split)
            self.assertEqual(out.GetNumberOfCells(), per * cells)
            self.assertTrue(all(out.GetCellType(c) == VTK_TETRA for c in range(out.GetNumberOfCells())))
            self.assertAlmostEqual(total_volume(out), 2.0 * 3.0 * 4.0, places=9)
            p = properties(out)
            # no cracks: the boundary is exactly 2 triangles per boundary quad
            self.assertEqual(p.GetNumberOfBoundaryFaces(), 2 * 2 * (4 * 3 + 4 * 2 + 3 * 2))
            self.assertTrue(p.GetIsConvex())
            self.assertEqual(out.GetPointData().GetArray("s").GetNumberOfTuples(), 60,
                             "point data kept")
            ids = out.GetCellData().GetArray("gumOriginalCellId")
            self.assertEqual(ids.GetRange(), (0.0, cells - 1.0))

    def test_curvilinear_no_cracks(self):
        sg = curvilinear()
        f, out = self.run_filter(sg)
        self.assertEqual(out.GetNumberOfCells(), 5 * 3 * 8 * 2)
        self.assertEqual(f.GetNumberOfReorientedCells(), 0)
        p = properties(out)
        self.assertEqual(p.GetNumberOfBoundaryFaces(), 2 * 2 * (3 * 8 + 3 * 2 + 8 * 2))
        self.assertEqual(field(p.GetOutput(), "gumNumberOfInvertedCells"), 0)
        self.assertFalse(p.GetIsConvex(), "an annulus sector is not convex")
        # the same volume as VTK's own tetrahedralization of the same grid
        ref = vtkDataSetTriangleFilter()
        ref.SetInputData(sg)
        ref.Update()
        self.assertAlmostEqual(total_volume(out), total_volume(ref.GetOutput()), delta=0.05)

    def test_blanked_cells_are_skipped(self):
        sg = curvilinear()
        sg.BlankCell(0)
        sg.BlankCell(5)
        f, out = self.run_filter(sg)
        self.assertEqual(out.GetNumberOfCells(), 5 * (3 * 8 * 2 - 2))
        self.assertEqual(f.GetNumberOfDroppedCells(), 2)
        ids = out.GetCellData().GetArray("gumOriginalCellId")
        kept = {int(ids.GetValue(i)) for i in range(ids.GetNumberOfTuples())}
        self.assertNotIn(0, kept)
        self.assertNotIn(5, kept)

    def test_32bit_cell_storage(self):
        # a grid whose vtkCellArray stores 32-bit ids goes through the adapter's copy path
        from vtkmodules.vtkCommonDataModel import vtkCellArray
        mesh = generated(gum.gumMeshSource.TREFOIL_TUBE, 3000)
        cells32 = vtkCellArray()
        cells32.Use32BitStorage()
        for c in range(mesh.GetNumberOfCells()):
            cells32.InsertNextCell(4, [mesh.GetCell(c).GetPointId(k) for k in range(4)])
        self.assertFalse(cells32.IsStorage64Bit())
        ug = vtkUnstructuredGrid()
        ug.SetPoints(mesh.GetPoints())
        ug.SetCells(VTK_TETRA, cells32)
        ug.GetPointData().SetScalars(mesh.GetPointData().GetScalars())
        a, b = properties(mesh), properties(ug)
        self.assertEqual(a.GetNumberOfBoundaryFaces(), b.GetNumberOfBoundaryFaces())
        self.assertEqual(a.GetNumberOfNonConvexEdges(), b.GetNumberOfNonConvexEdges())
        self.assertFalse(b.GetIsConvex())

    def test_unstructured_shuffled_hexahedra(self):
        # hexahedra with randomly relabelled points: diagonals must still agree
        nx, ny, nz = 5, 4, 4
        perm = list(range(nx * ny * nz))
        random.Random(5).shuffle(perm)
        pts = vtkPoints()
        pts.SetNumberOfPoints(len(perm))
        pid = lambda i, j, k: perm[i + nx * (j + ny * k)]  # noqa: E731
        for k in range(nz):
            for j in range(ny):
                for i in range(nx):
                    pts.SetPoint(pid(i, j, k), i, j, k)
        ug = vtkUnstructuredGrid()
        ug.SetPoints(pts)
        for k in range(nz - 1):
            for j in range(ny - 1):
                for i in range(nx - 1):
                    ug.InsertNextCell(VTK_HEXAHEDRON, 8, [
                        pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k), pid(i, j + 1, k),
                        pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j + 1, k + 1),
                        pid(i, j + 1, k + 1)])
        f, out = self.run_filter(ug)
        self.assertEqual(out.GetNumberOfCells(), 6 * 4 * 3 * 3)
        self.assertAlmostEqual(total_volume(out), 36.0, places=9)
        p = properties(out)
        self.assertEqual(p.GetNumberOfBoundaryFaces(), 2 * 2 * (4 * 3 + 4 * 3 + 3 * 3))
        self.assertTrue(p.GetIsConvex())

    def test_real_hexahedral_mesh(self):
        # Data/hexbeam.vtk (from PyVista's examples): 2 x 2 x 10 hexahedra, a 1 x 1 x 5 beam
        import os
        from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
        here = os.path.dirname(os.path.abspath(__file__))
        r = vtkUnstructuredGridReader()
        r.SetFileName(os.path.join(here, "..", "..", "..", "..", "Data", "hexbeam.vtk"))
        r.Update()
        beam = r.GetOutput()
        self.assertEqual(beam.GetNumberOfCells(), 40)
        f, out = self.run_filter(beam)
        self.assertEqual(out.GetNumberOfCells(), 6 * 40)
        self.assertAlmostEqual(total_volume(out), total_volume(beam), places=9)
        self.assertAlmostEqual(total_volume(out), 5.0, places=9)
        p = properties(out)
        self.assertEqual(p.GetNumberOfBoundaryFaces(), 2 * (2 * 4 + 4 * 20), "no cracks")
        self.assertTrue(p.GetIsConvex())
        self.assertEqual(out.GetCellData().GetNumberOfArrays(), beam.GetCellData().GetNumberOfArrays() + 1,
                         "cell data copied, plus gumOriginalCellId")

    def test_mixed_zoo(self):
        # a hexahedron with a pyramid on top and a wedge on its +x side
        coords = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1),
                  (0, 1, 1), (0.5, 0.5, 1.8), (2, 0, 0.5), (2, 1, 0.5)]
        pts = vtkPoints()
        for c in coords:
            pts.InsertNextPoint(c)
        ug = vtkUnstructuredGrid()
        ug.SetPoints(pts)
        ug.InsertNextCell(VTK_HEXAHEDRON, 8, list(range(8)))
        ug.InsertNextCell(VTK_PYRAMID, 5, [4, 5, 6, 7, 8])
        ug.InsertNextCell(VTK_WEDGE, 6, [1, 9, 5, 2, 10, 6])
        f, out = self.run_filter(ug)
        self.assertEqual(out.GetNumberOfCells(), 6 + 2 + 3)
        self.assertAlmostEqual(total_volume(out), 1.0 + 0.8 / 3.0 + 0.5, places=6)  # float points
        self.assertEqual(properties(out).GetNumberOfBoundaryFaces(), 8 + 4 + 6)


class TestClean(unittest.TestCase):
    def test_counts_in_field_data(self):
        mesh = generated(gum.gumMeshSource.SPHERE_DISTANCE, 1000)
        n = mesh.GetNumberOfCells()
        # duplicate every point (unmerged copy of the mesh appended) and one cell twice
        app = vtkAppendFilter()
        app.AddInputData(mesh)
        app.AddInputData(mesh)
        app.MergePointsOff()
        app.Update()
        doubled = app.GetOutput()
        self.assertEqual(doubled.GetNumberOfPoints(), 2 * mesh.GetNumberOfPoints())
        clean = gum.gumCleanTetrahedra()
        clean.SetInputData(doubled)
        clean.Update()
        out = clean.GetOutput()
        self.assertEqual(field(out, "gumMergedPoints"), mesh.GetNumberOfPoints())
        self.assertEqual(field(out, "gumDuplicateCells"), n)
        self.assertEqual(out.GetNumberOfCells(), n)
        self.assertEqual(out.GetNumberOfPoints(), mesh.GetNumberOfPoints())
        self.assertEqual(field(out, "gumDegenerateCells"), 0)
        self.assertAlmostEqual(total_volume(out), 8.0, places=9)
        self.assertEqual(out.GetPointData().GetScalars().GetNumberOfTuples(), out.GetNumberOfPoints())

    def test_inverted_policy(self):
        pts = vtkPoints()
        for c in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)]:
            pts.InsertNextPoint(c)
        ug = vtkUnstructuredGrid()
        ug.SetPoints(pts)
        ug.InsertNextCell(VTK_TETRA, 4, [0, 1, 2, 3])
        ug.InsertNextCell(VTK_TETRA, 4, [4, 1, 2, 3])  # inverted
        clean = gum.gumCleanTetrahedra()
        clean.SetInputData(ug)
        clean.Update()
        self.assertEqual(clean.GetOutput().GetNumberOfCells(), 1)
        self.assertEqual(field(clean.GetOutput(), "gumInvertedCells"), 1)
        clean.SetInvertedCells(gum.gumCleanTetrahedra.FLIP_INVERTED)
        clean.Update()
        self.assertEqual(clean.GetOutput().GetNumberOfCells(), 2)
        self.assertAlmostEqual(total_volume(clean.GetOutput()), 1.0 / 6.0 + 1.0 / 3.0, places=12)


class TestMeshProperties(unittest.TestCase):
    def test_linear_field_gradients_exact(self):
        tets = gum.gumTetrahedralize()
        tets.SetInputData(image(4, 4, 4))
        tets.Update()
        p = properties(tets.GetOutput())
        g = p.GetOutput().GetPointData().GetArray("gumGradient")
        cg = p.GetOutput().GetCellData().GetArray("gumCellGradient")
        for a in (g, cg):
            for i in range(a.GetNumberOfTuples()):
                gx, gy, gz = a.GetTuple3(i)
                self.assertAlmostEqual(gx, 1.0, places=10)
                self.assertAlmostEqual(gy, 2.0, places=10)
                self.assertAlmostEqual(gz, 3.0, places=10)

    def test_synthetic_meshes(self):
        expect = {  # mesh type: (convex, boundary surfaces, components)
            gum.gumMeshSource.SPHERE_DISTANCE: (True, 1, 1),
            gum.gumMeshSource.TREFOIL_TUBE: (False, 1, 1),
            gum.gumMeshSource.HEAT_SINK: (False, 2, 1),
            gum.gumMeshSource.THREE_TET_CYCLE: (False, 3, 3),
        }
        for kind, (convex, surfaces, components) in expect.items():
            src = gum.gumMeshSource()
            src.SetMeshType(kind)
            src.SetTargetNumberOfCells(3000)
            p = gum.gumMeshProperties()
            p.SetInputConnection(src.GetOutputPort())
            p.Update()
            out = p.GetOutput()
            self.assertEqual(bool(p.GetIsConvex()), convex, kind)
            self.assertEqual(field(out, "gumNumberOfBoundarySurfaces"), surfaces, kind)
            self.assertEqual(p.GetNumberOfComponents(), components, kind)
            self.assertEqual(field(out, "gumNumberOfNonManifoldFaces"), 0)
            self.assertEqual(field(out, "gumNumberOfFoldedFaces"), 0)
            self.assertEqual(field(out, "gumNumberOfInvertedCells"), 0)
            if not convex and kind != gum.gumMeshSource.THREE_TET_CYCLE:
                self.assertGreater(p.GetNumberOfNonConvexEdges(), 0, kind)
            boundary = p.GetBoundaryOutput()
            self.assertEqual(boundary.GetNumberOfPolys(), p.GetNumberOfBoundaryFaces())
            self.assertEqual(boundary.GetNumberOfLines(), p.GetNumberOfNonConvexEdges())

    def test_source_is_reproducible(self):
        def make(seed):
            s = gum.gumMeshSource()
            s.SetMeshType(gum.gumMeshSource.HEAT_SINK)
            s.SetTargetNumberOfCells(2000)
            s.SetJitter(0.2)
            s.SetSeed(seed)
            s.Update()
            return s.GetOutput()
        a, b, c = make(3), make(3), make(4)
        pa = [a.GetPoint(i) for i in range(a.GetNumberOfPoints())]
        self.assertEqual(pa, [b.GetPoint(i) for i in range(b.GetNumberOfPoints())])
        self.assertNotEqual(pa, [c.GetPoint(i) for i in range(c.GetNumberOfPoints())])


class TestProgressAndAbort(unittest.TestCase):
    """ParaView's progress bar and abort button: UpdateProgress events and AbortExecute."""

    def make(self):
        return generated(gum.gumMeshSource.SPHERE_DISTANCE, 200000)

    def test_progress_moves(self):
        mesh = self.make()
        for cls in (gum.gumCleanTetrahedra, gum.gumMeshProperties, gum.gumTetrahedralize):
            f = cls()
            f.SetInputData(mesh)
            seen = []
            f.AddObserver("ProgressEvent", lambda o, e: seen.append(o.GetProgress()))
            f.Update()
            inner = sorted({p for p in seen if 0.0 < p < 1.0})
            self.assertGreaterEqual(len(inner), 2, "%s reports progress: %r" % (cls.__name__, seen))
            self.assertEqual(seen, sorted(seen), "progress never goes back")
            self.assertEqual(seen[-1], 1.0)

    def test_abort_stops_with_empty_output(self):
        mesh = self.make()
        for cls in (gum.gumCleanTetrahedra, gum.gumMeshProperties, gum.gumTetrahedralize):
            f = cls()
            f.SetInputData(mesh)

            def stop(o, e):
                if 0.0 < o.GetProgress() < 1.0:
                    o.SetAbortExecute(1)
            f.AddObserver("ProgressEvent", stop)
            f.Update()
            self.assertEqual(f.GetOutput().GetNumberOfCells(), 0,
                             "%s stops when asked and leaves an empty output" % cls.__name__)


if __name__ == "__main__":
    unittest.main(verbosity=2)
