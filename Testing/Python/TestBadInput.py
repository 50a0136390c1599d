#!/usr/bin/env python3
"""Bad input: each case gets a clear error or warning, a defined (empty or passed-through)
output, and no crash. Messages are caught through VTK's ErrorEvent/WarningEvent observers."""
import math
import unittest

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_TETRA, VTK_TRIANGLE,
                                           vtkImageData, vtkPiecewiseFunction, vtkPolyData,
                                           vtkUnstructuredGrid)
from vtkmodules.vtkRenderingCore import vtkCamera, vtkColorTransferFunction, vtkVolumeProperty

import gum
from gum_test_grids import TWO, UNIT, observe, tets


def run(alg, data):
    alg.SetInputData(data)
    msgs = observe(alg)
    alg.Update()
    return msgs, alg.GetOutputDataObject(0)


ALL_FILTERS = (gum.gumTetrahedralize, gum.gumCleanTetrahedra, gum.gumMeshProperties)


class TestBadInput(unittest.TestCase):
    def test_empty_grid(self):
        for cls in ALL_FILTERS:
            msgs, out = run(cls(), vtkUnstructuredGrid())
            self.assertEqual(msgs.errors, [], cls.__name__)
            self.assertTrue(any("no cells" in w for w in msgs.warnings), (cls.__name__, msgs.warnings))
            self.assertEqual(out.GetNumberOfCells(), 0)

    def test_points_without_cells(self):
        ug = vtkUnstructuredGrid()
        pts = vtkPoints()
        for p in UNIT:
            pts.InsertNextPoint(p)
        ug.SetPoints(pts)
        for cls in ALL_FILTERS:
            msgs, out = run(cls(), ug)
            self.assertTrue(any("no cells" in w for w in msgs.warnings), cls.__name__)
            self.assertEqual(out.GetNumberOfCells(), 0)
            self.assertEqual(out.GetNumberOfPoints(), 0, "an empty output, not a half-filled one")

    def test_non_tetrahedral_cells(self):
        ug = tets(UNIT, TWO)
        ug.InsertNextCell(VTK_TRIANGLE, 3, [0, 1, 2])
        for cls in (gum.gumCleanTetrahedra, gum.gumMeshProperties):
            msgs, out = run(cls(), ug)
            self.assertEqual(len(msgs.errors), 1, cls.__name__)
            self.assertIn("not tetrahedra", msgs.errors[0])
            self.assertIn("gumTetrahedralize", msgs.errors[0], "the message says what to do")
            self.assertEqual(out.GetNumberOfCells(), 0)
        # gumTetrahedralize drops the triangle with a warning and keeps the tets
        msgs, out = run(gum.gumTetrahedralize(), ug)
        self.assertEqual(msgs.errors, [])
        self.assertTrue(any("dimension < 3" in w for w in msgs.warnings), msgs.warnings)
        self.assertEqual(out.GetNumberOfCells(), 2)

    def test_unsupported_inputs(self):
        img = vtkImageData()
        img.SetDimensions(4, 4, 1)  # a 2D image: no 3D cells
        msgs, out = run(gum.gumTetrahedralize(), img)
        self.assertEqual(len(msgs.errors), 1)
        self.assertIn("at least 2 points in every direction", msgs.errors[0])
        self.assertEqual(out.GetNumberOfCells(), 0)
        pd = vtkPolyData()
        pts = vtkPoints()
        pts.InsertNextPoint(0, 0, 0)
        pd.SetPoints(pts)
        pd.Allocate()
        pd.InsertNextCell(1, 1, [0])
        msgs, out = run(gum.gumTetrahedralize(), pd)
        self.assertEqual(len(msgs.errors), 1)
        self.assertIn("Unsupported input type vtkPolyData", msgs.errors[0])

    def test_nan_and_inf_scalars(self):
        ug = tets(UNIT, TWO, [0.0, 1.0, 2.0, math.nan, math.inf])
        msgs, out = run(gum.gumMeshProperties(), ug)
        self.assertEqual(msgs.errors, [])
        self.assertTrue(any("NaN or infinite" in w for w in msgs.warnings), msgs.warnings)
        g = out.GetPointData().GetArray("gumGradient")
        for i in range(g.GetNumberOfTuples()):
            self.assertTrue(all(math.isfinite(x) for x in g.GetTuple3(i)),
                            "no NaN leaks into the gradients")
        self.assertEqual(out.GetNumberOfCells(), 2, "the mesh passes through")

    def test_missing_scalars(self):
        ug = tets(UNIT, TWO)
        msgs, out = run(gum.gumMeshProperties(), ug)
        self.assertTrue(any("No point scalars" in w for w in msgs.warnings), msgs.warnings)
        self.assertIsNone(out.GetPointData().GetArray("gumGradient"))
        self.assertIsNotNone(out.GetCellData().GetArray("gumComponent"), "the rest is computed")
        p = gum.gumMeshProperties()
        p.SetInputArrayToProcess(0, 0, 0, 0, "doesNotExist")
        msgs, out = run(p, tets(UNIT, TWO, [0, 1, 2, 3, 4]))
        self.assertTrue(any("No point scalars" in w for w in msgs.warnings), msgs.warnings)

    def test_nan_coordinates(self):
        ug = tets([(0, 0, 0), (1, 0, 0), (0, math.nan, 0), (0, 0, 1)], [[0, 1, 2, 3]])
        msgs, out = run(gum.gumCleanTetrahedra(), ug)
        self.assertEqual(len(msgs.errors), 1)
        self.assertIn("NaN or infinite coordinate", msgs.errors[0])
        self.assertEqual(out.GetNumberOfCells(), 0)

    def test_self_overlapping_cells(self):
        # the second tet's apex is moved onto the first tet's side of the shared face: overlap
        pts = list(UNIT)
        pts[4] = (0.1, 0.1, 0.1)
        ug = tets(pts, TWO, [0, 1, 2, 3, 4])
        msgs, out = run(gum.gumMeshProperties(), ug)
        self.assertTrue(any("overlaps itself" in w for w in msgs.warnings), msgs.warnings)
        self.assertEqual(out.GetFieldData().GetArray("gumNumberOfFoldedFaces").GetValue(0), 1)
        self.assertEqual(out.GetFieldData().GetArray("gumIsConvex").GetValue(0), 0)
        msgs, out = run(gum.gumCleanTetrahedra(), ug)
        self.assertEqual(out.GetFieldData().GetArray("gumInvertedCells").GetValue(0), 1)
        self.assertEqual(out.GetNumberOfCells(), 1, "the overlapping (inverted) cell is removed")

    def test_degenerate_and_out_of_range(self):
        # all cells flat: the output is empty, counted, no crash
        flat = tets([(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)], [[0, 1, 2, 3]])
        msgs, out = run(gum.gumCleanTetrahedra(), flat)
        self.assertEqual(out.GetNumberOfCells(), 0)
        self.assertEqual(out.GetFieldData().GetArray("gumDegenerateCells").GetValue(0), 1)
        # a cell referring to a point that does not exist
        bad = tets(UNIT[:4], [[0, 1, 2, 7]])
        for cls in (gum.gumCleanTetrahedra, gum.gumMeshProperties, gum.gumTetrahedralize):
            msgs, out = run(cls(), bad)
            self.assertEqual(len(msgs.errors), 1, cls.__name__)
            self.assertIn("refers to point 7", msgs.errors[0])
            self.assertEqual(out.GetNumberOfCells(), 0)

    def test_inverted_hexahedron(self):
        # a hexahedron given in mirrored order is reoriented, not lost
        pts = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
        ug = vtkUnstructuredGrid()
        p = vtkPoints()
        for q in pts:
            p.InsertNextPoint(q)
        ug.SetPoints(p)
        ug.InsertNextCell(VTK_HEXAHEDRON, 8, [4, 5, 6, 7, 0, 1, 2, 3])
        f = gum.gumTetrahedralize()
        msgs, out = run(f, ug)
        self.assertEqual(f.GetNumberOfReorientedCells(), 1)
        self.assertEqual(out.GetNumberOfCells(), 6)
        c = gum.gumCleanTetrahedra()
        c.SetInputData(out)
        c.Update()
        self.assertEqual(c.GetOutput().GetNumberOfCells(), 6, "all six tets are positive")


# ---- malformed cells and arrays (issue 14's findings): every filter that views a tetrahedral
# mesh goes through one adapter, which must reject them before anything reads past an array


def tet_filters():
    """Every filter and renderer that reads a tetrahedral mesh through gumTetMeshAdapter."""
    sort = gum.gumVisibilitySortFilter()
    ref = gum.gumReferenceRenderer()
    ctf = vtkColorTransferFunction()
    ctf.AddRGBPoint(0.0, 1.0, 1.0, 1.0)
    otf = vtkPiecewiseFunction()
    otf.AddPoint(0.0, 0.5)
    prop = vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    ref.SetVolumeProperty(prop)
    cam = vtkCamera()
    cam.SetPosition(0.3, 0.4, 5.0)
    ref.SetCamera(cam)
    ref.SetSize(8, 8)
    return [gum.gumCleanTetrahedra(), gum.gumMeshProperties(), gum.gumConvexify(),
            gum.gumEdgeCollapse(), sort, ref]


def with_scalars(ug, n=None):
    a = vtkDoubleArray()
    a.SetName("s")
    for i in range(ug.GetNumberOfPoints() if n is None else n):
        a.InsertNextValue(float(i))
    ug.GetPointData().SetScalars(a)
    return ug


def grid_with_cell(ids, extra_cells=()):
    """UNIT's five points, the cells `extra_cells` and then one VTK_TETRA with `ids` (any
    count), with point scalars."""
    ug = tets(UNIT, list(extra_cells))
    ug.InsertNextCell(VTK_TETRA, len(ids), ids)
    return with_scalars(ug)


class TestMalformedCells(unittest.TestCase):
    def expect_error(self, ug, text):
        for alg in tet_filters():
            name = alg.GetClassName()
            msgs, out = run(alg, ug)
            self.assertTrue(any(text in e for e in msgs.errors), (name, text, msgs))
            if out.IsA("vtkUnstructuredGrid"):
                self.assertEqual(out.GetNumberOfCells(), 0, name + ": a defined, empty output")

    def test_tetra_with_no_point_ids(self):
        # was SIGSEGV in TetMesh::Validate in every tet filter, the mapper and the reference
        self.expect_error(grid_with_cell([]), "cell 0 is a VTK_TETRA with 0 point ids")

    def test_tetra_with_three_point_ids(self):
        # was an error naming a garbage point id read past the connectivity array
        self.expect_error(grid_with_cell([0, 1, 2], TWO), "cell 2 is a VTK_TETRA with 3 point ids")

    def test_tetra_with_five_point_ids(self):
        # was misread with a 4-id stride: gumCleanTetrahedra output 1 of 2 tets, no message
        self.expect_error(grid_with_cell([0, 1, 2, 3, 4], TWO[:1]),
                          "cell 1 is a VTK_TETRA with 5 point ids")

    def test_point_scalars_of_the_wrong_length(self):
        # were accepted silently by gumCleanTetrahedra and the sort
        ug = with_scalars(tets(UNIT, TWO), n=3)
        self.expect_error(ug, "point array 's' has 3 tuples, but the grid has 5 points")

    def test_imaginary_array_of_one_tuple(self):
        # gumEdgeCollapse read past it: 257-349 of 1.7 k cells came out imaginary
        ug = with_scalars(tets(UNIT, TWO))
        flags = vtkUnsignedCharArray()
        flags.SetName("Imaginary")
        flags.InsertNextValue(0)
        ug.GetCellData().AddArray(flags)
        self.expect_error(ug, "cell array 'Imaginary' has 1 tuples, but the grid has 2 cells")

    def test_tetrahedralize_checks_array_lengths(self):
        # gumTetrahedralize (any vtkDataSet, not through gumTetMeshAdapter) passed a 3-tuple
        # point array on 5 points on as it was, and a 1-tuple cell array on 2 cells came out
        # with 0 tuples (issue 14's sanitizer driver, Testing/Sanitizers)
        ug = with_scalars(tets(UNIT, TWO), n=3)
        msgs, out = run(gum.gumTetrahedralize(), ug)
        self.assertTrue(any("point array 's' has 3 tuples, but the grid has 5 points" in e
                            for e in msgs.errors), msgs)
        self.assertEqual(out.GetNumberOfCells(), 0)
        ug = with_scalars(tets(UNIT, TWO))
        flags = vtkUnsignedCharArray()
        flags.SetName("Imaginary")
        flags.InsertNextValue(0)
        ug.GetCellData().AddArray(flags)
        msgs, out = run(gum.gumTetrahedralize(), ug)
        self.assertTrue(any("cell array 'Imaginary' has 1 tuples" in e for e in msgs.errors), msgs)
        self.assertEqual(out.GetNumberOfCells(), 0)
        # arrays of the right length still pass (the check is what rejects the two above)
        msgs, out = run(gum.gumTetrahedralize(), with_scalars(tets(UNIT, TWO)))
        self.assertEqual(msgs.errors, [])
        self.assertEqual(out.GetNumberOfCells(), 2)
        self.assertEqual(out.GetPointData().GetScalars().GetNumberOfTuples(), 5)


if __name__ == "__main__":
    unittest.main(verbosity=2)
