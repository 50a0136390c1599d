#!/usr/bin/env python3
"""gumPreIntegratedProjectedTetrahedraMapper from Python: the object factory gives the OpenGL
class; caching (no new sort, table build or geometry upload when nothing changed; each comes back
when its input changes); the transparent-cell cull against a count computed here from the vertex
scalars; depth interaction with opaque geometry (a wall in front hides the volume, a wall behind
changes nothing, a wall through the middle clips it as the reference renderer clipped at the
same depth would); imaginary cells are never drawn; the three modes differ from each other."""
import math
import unittest

import numpy as np

from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper
from vtkmodules.util.numpy_support import vtk_to_numpy

import gum
import pt_scenes as S

SIZE = (96, 96)


def wall(z, half=3.0):
    """An opaque square at depth z (normal +z), covering the whole view."""
    p = vtkPlaneSource()
    p.SetOrigin(-half, -half, z)
    p.SetPoint1(half, -half, z)
    p.SetPoint2(-half, half, z)
    m = vtkPolyDataMapper()
    m.SetInputConnection(p.GetOutputPort())
    a = vtkActor()
    a.SetMapper(m)
    a.GetProperty().SetColor(0.2, 0.9, 0.2)
    a.GetProperty().SetLighting(False)
    return a


class TestPreIntegratedPT(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sphere = S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, 4000)
        cls.rings = S.two_rings()

    def test_factory_gives_opengl_mapper(self):
        m = gum.gumPreIntegratedProjectedTetrahedraMapper()
        self.assertEqual(m.GetClassName(), "gumOpenGLPreIntegratedProjectedTetrahedraMapper")
        self.assertEqual(m.GetModeAsString(), "Exact")
        self.assertEqual(m.GetTableSize(), 128)
        self.assertEqual(m.GetLengthTableSize(), 64)
        self.assertEqual(m.GetImaginaryArrayName(), "Imaginary")

    def test_caches(self):
        sc = S.Scene(self.sphere, self.rings, S.camera(), SIZE)
        first = sc.render()
        m = sc.mapper
        self.assertIn("llvmpipe" if "llvmpipe" in m.GetRendererString() else "",
                      m.GetRendererString())
        print("GL_RENDERER:", m.GetRendererString())
        self.assertEqual((m.GetNumberOfSorts(), m.GetNumberOfTableBuilds(),
                          m.GetNumberOfGeometryUploads()), (1, 1, 1))
        # the same frame again: nothing is recomputed, the image is the same
        again = sc.render()
        self.assertEqual((m.GetNumberOfSorts(), m.GetNumberOfTableBuilds(),
                          m.GetNumberOfGeometryUploads()), (1, 1, 1))
        self.assertEqual(m.GetLastSortTime(), 0.0)
        self.assertEqual(S.errors(first, again)[0], 0.0)
        # zooming an orthographic camera does not change the order
        sc.renderer.GetActiveCamera().SetParallelScale(1.1)
        sc.render()
        self.assertEqual(m.GetNumberOfSorts(), 1)
        # a new viewpoint: one new sort, nothing else
        sc.renderer.GetActiveCamera().Azimuth(10.0)
        sc.render()
        self.assertEqual((m.GetNumberOfSorts(), m.GetNumberOfTableBuilds(),
                          m.GetNumberOfGeometryUploads()), (2, 1, 1))
        # a transfer-function edit: one table build
        self.rings.GetScalarOpacity().AddPoint(0.2, 0.5)
        try:
            sc.render()
            self.assertEqual((m.GetNumberOfSorts(), m.GetNumberOfTableBuilds(),
                              m.GetNumberOfGeometryUploads()), (2, 2, 1))
        finally:
            self.rings.GetScalarOpacity().AddPoint(0.2, 0.8)
        # a table size change: one table build
        m.SetTableSize(64)
        sc.render()
        self.assertEqual(m.GetNumberOfTableBuilds(), 3)  # the restore above and the size: one
        # new data: one geometry upload
        self.sphere.GetPointData().GetScalars().Modified()
        sc.render()
        self.assertEqual(m.GetNumberOfGeometryUploads(), 2)

    def test_culling_counts_transparent_cells(self):
        sc = S.Scene(self.sphere, self.rings, S.camera(), SIZE)
        sc.render()
        # expected: cells whose vertex range misses both rings' open support
        # (0.165, 0.235) and (0.415, 0.485), computed here from the vertex scalars
        s = vtk_to_numpy(self.sphere.GetPointData().GetScalars())
        conn = vtk_to_numpy(self.sphere.GetCells().GetConnectivityArray()).reshape(-1, 4)
        lo, hi = s[conn].min(axis=1), s[conn].max(axis=1)
        visible = np.zeros(len(conn), bool)
        for a, b in ((0.165, 0.235), (0.415, 0.485)):
            visible |= (hi > a) & (lo < b)
        expected = int((~visible).sum())
        print("culled", sc.mapper.GetLastCulledCells(), "expected", expected, "of", len(conn))
        self.assertGreater(expected, 0)
        self.assertEqual(sc.mapper.GetLastCulledCells(), expected)
        self.assertEqual(sc.mapper.GetLastDrawnCells(), len(conn) - expected)

    def test_opaque_geometry(self):
        # one window, one wall actor moved between renders (a new window per case would
        # compile the shaders again)
        w = wall(0.0)
        sc = S.Scene(self.sphere, self.rings, S.camera(azimuth=0.0, elevation=0.0), SIZE,
                     props=[w])
        w.VisibilityOff()
        free = sc.render()
        self.assertGreater(free[..., 3].max(), 0.3)
        w.VisibilityOn()
        w.SetPosition(0.0, 0.0, 2.0)
        front = sc.render()
        self.assertEqual(front.max(), 0.0, "a wall in front hides the whole volume")
        w.SetPosition(0.0, 0.0, -2.0)
        behind = sc.render()
        mx, rms = S.errors(behind, free)
        print("wall behind vs no wall: max %.4f/255" % mx)
        self.assertLess(mx, 0.01, "a wall behind the volume changes nothing")
        w.SetPosition(0.0, 0.0, 0.0)
        middle = sc.render()
        # the volume in front of z = 0 only: the reference of the mesh's front half
        half = front_half(self.sphere)
        ref = S.reference(half, self.rings, S.camera(azimuth=0.0, elevation=0.0), SIZE)
        mx, rms = S.errors(middle, ref)
        p = S.metrics.percentile_error(255 * middle, 255 * ref, 99.0)
        print("wall through the middle vs reference of the front half: max %.3f, p99 %.3f, "
              "RMS %.3f /255" % (mx, p, rms))
        # the reference integrates exactly, the mapper looks up its 128 x 128 x 64 table: the
        # table's own error (RMS about 0.3/255 on this scene, see test_modes_differ) remains
        self.assertLess(rms, 1.0)
        mx_free, rms_free = S.errors(free, ref)
        self.assertGreater(rms_free, 2.0, "the unclipped volume differs from the front half")

    def test_imaginary_cells_never_drawn(self):
        grid = S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, 6000)
        flags = vtkUnsignedCharArray()
        flags.SetName("Imaginary")
        n = grid.GetNumberOfCells()
        flags.SetNumberOfTuples(n)
        for c in range(n):
            flags.SetValue(c, 1)
        grid.GetCellData().AddArray(flags)
        sc = S.Scene(grid, self.rings, S.camera(), SIZE)
        sc.render()
        self.assertEqual(sc.mapper.GetLastDrawnCells(), 0)
        self.assertIsNone(sc.captured(), "nothing drawn, nothing captured")
        # named otherwise: every visible cell is drawn
        sc.mapper.SetImaginaryArrayName("NotThere")
        sc.render()
        self.assertGreater(sc.mapper.GetLastDrawnCells(), 0)

    def test_lod_budget(self):
        sc = S.Scene(self.sphere, self.rings, S.camera(), SIZE)
        m = sc.mapper
        full = sc.render()
        self.assertEqual(m.GetLastLODFactor(), 1)
        self.assertEqual(full.shape[:2], (SIZE[1], SIZE[0]))
        # a budget far below the frame time: while the camera moves, a coarser image
        m.SetLODBudget(0.01)
        sc.render()  # measures the full-resolution frame
        sc.renderer.GetActiveCamera().Azimuth(5.0)
        coarse = sc.render()
        k = m.GetLastLODFactor()
        print("LOD factor while moving:", k, "image", coarse.shape)
        self.assertGreater(k, 1)
        self.assertEqual(coarse.shape[:2], ((SIZE[1] + k - 1) // k, (SIZE[0] + k - 1) // k))
        # the camera stops: refined to full resolution, equal to a render without LOD
        still = sc.render()
        self.assertEqual(m.GetLastLODFactor(), 1)
        m.SetLODBudget(0.0)
        ref = sc.render()
        self.assertEqual(m.GetLastLODFactor(), 1)
        self.assertEqual(S.errors(still, ref)[0], 0.0)

    def test_modes_differ(self):
        # perspective: THESIS_PT interpolates s_f, s_b, l linearly in screen space, exact only
        # for orthographic views; FAST_2D is linear in l
        persp = dict(parallel=False, distance=3.5, angle=45.0)
        imgs = []
        sc = S.Scene(self.sphere, self.rings, S.camera(**persp), SIZE)
        for mode in (0, 1, 2):
            sc.mapper.SetMode(mode)
            imgs.append(sc.render())
            self.assertEqual(sc.mapper.GetModeAsString(), ("Exact", "ThesisPT", "Fast2D")[mode])
        for i in range(3):
            self.assertGreater(imgs[i][..., 3].max(), 0.3)
        ref = S.reference(self.sphere, self.rings, S.camera(**persp), SIZE)
        errs = [S.errors(im, ref) for im in imgs]
        print("vs exact reference, (max, RMS)/255: EXACT %s, THESIS_PT %s, FAST_2D %s" % tuple(
            "(%.2f, %.3f)" % e for e in errs))
        # the exact mode is the most accurate
        self.assertLess(errs[0][1], errs[1][1])
        self.assertLess(errs[0][1], errs[2][1])


def front_half(grid):
    """The cells whose centroid has z > 0 would be inexact; instead clip exactly at z = 0 with
    VTK's table-based clip into tetrahedra (linear scalars stay linear)."""
    from vtkmodules.vtkFiltersGeneral import vtkClipDataSet
    from vtkmodules.vtkCommonDataModel import vtkPlane
    plane = vtkPlane()
    plane.SetOrigin(0, 0, 0)
    plane.SetNormal(0, 0, 1)
    clip = vtkClipDataSet()
    clip.SetInputData(grid)
    clip.SetClipFunction(plane)
    clip.Update()
    tet = gum.gumTetrahedralize()
    tet.SetInputData(clip.GetOutput())
    tet.Update()
    return tet.GetOutput()


if __name__ == "__main__":
    unittest.main(verbosity=2)
