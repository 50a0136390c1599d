#!/usr/bin/env python3
"""Meshes whose cells share no points (vtkShrinkFilter at factor 1, discontinuous-Galerkin and
many FEM exports; issue 15): the visibility sort, gum's mappers and the reference renderer pair
their faces by position (gum::TetMesh::FaceMatching::ByPosition), so such a mesh is sorted and
drawn as its merged twin, and a field that jumps across a face keeps both sides' values."""
import os
import sys
import unittest

import numpy as np

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkUnstructuredGrid

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import pt_scenes as S  # noqa: E402

import gum  # noqa: E402

EXACT = 0  # gumPreIntegratedProjectedTetrahedraMapper's per-fragment exact mode
RMS_BOUND, MAX_BOUND = 0.5, 4.0  # 1/255, the accuracy tests' bounds


def unshared(grid):
    """`grid` with every cell given its own copies of its points (bit-identical coordinates,
    point data copied), as discontinuous-Galerkin and FEM exports write it. (vtkShrinkFilter at
    factor 1 computes centre + (p - centre), which can move a point by a rounding step: such
    points are not equal and are not matched, as gumCleanTetrahedra would not merge them.)"""
    out = vtkUnstructuredGrid()
    pts = vtkPoints()
    pts.SetDataType(grid.GetPoints().GetDataType())
    pd_in, pd_out = grid.GetPointData(), out.GetPointData()
    pd_out.CopyAllocate(pd_in, 4 * grid.GetNumberOfCells())
    ids = vtkIdList()
    for c in range(grid.GetNumberOfCells()):
        grid.GetCellPoints(c, ids)
        new_ids = []
        for k in range(ids.GetNumberOfIds()):
            q = pts.InsertNextPoint(grid.GetPoint(ids.GetId(k)))
            pd_out.CopyData(pd_in, ids.GetId(k), q)
            new_ids.append(q)
        out.InsertNextCell(grid.GetCellType(c), len(new_ids), new_ids)
    out.SetPoints(pts)
    out.GetCellData().ShallowCopy(grid.GetCellData())
    assert out.GetNumberOfPoints() == 4 * out.GetNumberOfCells(), "no point is shared"
    return out


def sort_filter(grid, cam):
    f = gum.gumVisibilitySortFilter()
    f.SetInputData(grid)
    f.SetCamera(cam)
    f.Update()
    ids = f.GetOutput().GetCellData().GetArray("gumOriginalCellId")
    return f, [int(ids.GetValue(i)) for i in range(ids.GetNumberOfTuples())]


def ramp(rng, unit=0.5):
    """A smooth ramp over the scalar range: colour blue to orange, opacity 0.05 to 0.8."""
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty
    lo, hi = rng
    ctf = vtkColorTransferFunction()
    ctf.AddRGBPoint(lo, 0.2, 0.4, 1.0)
    ctf.AddRGBPoint(hi, 1.0, 0.6, 0.1)
    otf = vtkPiecewiseFunction()
    otf.AddPoint(lo, 0.05)
    otf.AddPoint(hi, 0.8)
    prop = vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetInterpolationTypeToLinear()
    return prop


def covered_errors(a, b):
    mask = (a[..., 3] > 0) | (b[..., 3] > 0)
    d = 255.0 * np.abs(a - b)[mask]
    return float(d.max()) if d.size else 0.0, float(np.sqrt(np.mean(d * d))) if d.size else 0.0


class TestUnsharedPoints(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.meshes = {
            "sphere (convex)": (S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, 3000, 0.1),
                                S.camera(parallel=True)),
            "trefoil (non-convex)": (S.mesh(gum.gumMeshSource.TREFOIL_TUBE, 3000),
                                     S.camera(parallel=False, distance=6.0, scale=2.5)),
            "three-tet cycle": (S.mesh(gum.gumMeshSource.THREE_TET_CYCLE, 3),
                                S.camera(parallel=True, azimuth=10.0, elevation=80.0)),
        }

    def test_sorted_as_the_merged_twin(self):
        for name, (grid, cam) in self.meshes.items():
            merged, order = sort_filter(grid, cam)
            split, split_order = sort_filter(unshared(grid), cam)
            self.assertEqual(split_order, order, name + ": the same order as the merged mesh")
            self.assertEqual(split.GetNumberOfOcclusionEdges(), merged.GetNumberOfOcclusionEdges(),
                             name + ": no occlusion constraints between cells that touch")
            self.assertEqual(split.GetNumberOfCycles(), merged.GetNumberOfCycles(), name)

    def test_rendered_as_the_merged_twin(self):
        # gum's exact mapper and the reference renderer: the unshared mesh's picture equals the
        # merged mesh's within the accuracy bounds (float capture)
        for name, (grid, cam) in self.meshes.items():
            rng = grid.GetPointData().GetScalars().GetRange()
            prop = S.two_rings() if "sphere" in name else ramp(rng)
            a = S.Scene(grid, prop, cam, size=(96, 96), mode=EXACT).render()
            b = S.Scene(unshared(grid), prop, cam, size=(96, 96), mode=EXACT).render()
            mx, rms = covered_errors(a, b)
            self.assertLessEqual(rms, RMS_BOUND, "%s: mapper RMS %.3f" % (name, rms))
            self.assertLessEqual(mx, MAX_BOUND, "%s: mapper max %.3f" % (name, mx))
            ra = S.reference(grid, prop, cam, size=(48, 48))
            rb = S.reference(unshared(grid), prop, cam, size=(48, 48))
            mx, rms = covered_errors(ra, rb)
            self.assertLessEqual(rms, RMS_BOUND, "%s: reference RMS %.3f" % (name, rms))
            self.assertLessEqual(mx, MAX_BOUND, "%s: reference max %.3f" % (name, mx))

    def test_gpu_points_merged_on_upload(self):
        # EXACT reads only the points' positions on the GPU: the unshared twin's points go up
        # merged by position, so its GPU cell data take the merged mesh's bytes (before: every
        # cell's own 4 points, 64 B per cell instead of 16 per merged point), and the same
        # coordinates give the same picture bit for bit
        grid, cam = self.meshes["trefoil (non-convex)"]
        rng = grid.GetPointData().GetScalars().GetRange()
        gpu = gum.gumPreIntegratedProjectedTetrahedraMapper.MEMORY_GPU_CELL_DATA
        a_scene = S.Scene(grid, ramp(rng), cam, size=(96, 96), mode=EXACT)
        b_scene = S.Scene(unshared(grid), ramp(rng), cam, size=(96, 96), mode=EXACT)
        a, b = a_scene.render(), b_scene.render()
        merged_bytes = a_scene.mapper.GetMemoryInBytes(gpu)
        split_bytes = b_scene.mapper.GetMemoryInBytes(gpu)
        cells, points = grid.GetNumberOfCells(), grid.GetNumberOfPoints()

        def problem(split):
            return None if split <= merged_bytes + 256 else "%d GPU bytes, merged %d" % (
                split, merged_bytes)

        self.assertIsNone(problem(split_bytes))
        # negative control: the points as they were uploaded before (4 per cell) are rejected
        self.assertIsNotNone(problem(merged_bytes - 16 * points + 64 * cells))
        self.assertEqual(np.abs(a - b).max(), 0.0, "the same picture as the merged mesh")

    def ray_cast(self, grid, prop, cam, size=(96, 96)):
        m = gum.gumTetrahedralRayCastMapper()
        m.CaptureImageOn()
        return S.Scene(grid, prop, cam, size=size, mapper=m).render()

    def test_ray_cast_as_the_merged_twin(self):
        # gum's ray caster walks from cell to cell across faces paired by position: the
        # unshared mesh's picture equals the merged mesh's within the accuracy bounds
        for name, (grid, cam) in self.meshes.items():
            rng = grid.GetPointData().GetScalars().GetRange()
            prop = S.two_rings() if "sphere" in name else ramp(rng)
            a = self.ray_cast(grid, prop, cam)
            b = self.ray_cast(unshared(grid), prop, cam)
            self.assertIsNotNone(a, name)
            self.assertGreater(float(a[..., 3].max()), 0.05, name + ": the picture is not empty")
            mx, rms = covered_errors(a, b)
            self.assertLessEqual(rms, RMS_BOUND, "%s: ray caster RMS %.3f" % (name, rms))
            self.assertLessEqual(mx, MAX_BOUND, "%s: ray caster max %.3f" % (name, mx))
        # negative control: the bounds reject the merged picture against one with the opacity
        # halved
        grid, cam = self.meshes["sphere (convex)"]
        prop = S.two_rings()
        a = self.ray_cast(grid, prop, cam)
        half = S.two_rings(scale=0.5)
        c = self.ray_cast(grid, half, cam)
        mx, rms = covered_errors(a, c)
        self.assertGreater(rms, RMS_BOUND, "a picture half as opaque is rejected (RMS %.3f)" % rms)

    def test_discontinuous_field_keeps_both_sides(self):
        # two cells sharing the face x + y + z = 1 through duplicated points; the scalar is 0.2
        # on one side and 0.8 on the other: both values must show, in the mapper as in the
        # reference (which has to handle the same input)
        pts = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1),
               (1, 1, 1), (1, 0, 0), (0, 0, 1), (0, 1, 0)]
        ug = vtkUnstructuredGrid()
        p = vtkPoints()
        p.SetDataTypeToDouble()
        for q in pts:
            p.InsertNextPoint(q)
        ug.SetPoints(p)
        ug.InsertNextCell(VTK_TETRA, 4, [0, 1, 2, 3])
        ug.InsertNextCell(VTK_TETRA, 4, [4, 5, 6, 7])
        s = vtkDoubleArray()
        s.SetName("s")
        for v in (0.2,) * 4 + (0.8,) * 4:
            s.InsertNextValue(v)
        ug.GetPointData().SetScalars(s)
        prop = S.two_rings(unit=0.5, rings=((0.2, 0.05, 0.9), (0.8, 0.05, 0.9)))
        cam = S.camera(parallel=True, azimuth=45.0, elevation=35.26, scale=1.0,
                       focal=(0.5, 0.5, 0.5))
        ref = S.reference(ug, prop, cam, size=(64, 64))
        img = S.Scene(ug, prop, cam, size=(64, 64), mode=EXACT).render()
        mx, rms = covered_errors(img, ref)
        self.assertLessEqual(rms, RMS_BOUND, "mapper against reference, RMS %.3f" % rms)
        self.assertLessEqual(mx, MAX_BOUND, "mapper against reference, max %.3f" % mx)
        # each side's value is drawn: with one side's scalars set to the other's, the picture
        # changes by far more than the bounds
        for k in range(4, 8):
            s.SetValue(k, 0.2)
        s.Modified()
        same = S.reference(ug, prop, cam, size=(64, 64))
        mx2, rms2 = covered_errors(same, ref)
        self.assertGreater(rms2, 10 * RMS_BOUND, "the second cell's own values matter")


if __name__ == "__main__":
    unittest.main(verbosity=2)
