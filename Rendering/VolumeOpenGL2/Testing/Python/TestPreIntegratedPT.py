#!/usr/bin/env python3
"""gumPreIntegratedProjectedTetrahedraMapper from Python: the object factory gives the OpenGL
class; caching (no new sort, table build or geometry upload when nothing changed; each comes back
when its input changes; a sub-range edit of the transfer function updates the tables locally);
smooth and semi-transparent isosurfaces; the transparent-cell cull against a count computed here
from the vertex scalars; depth interaction with opaque geometry (a wall in front hides the
volume, a wall behind changes nothing, a wall through the middle clips it as the reference
renderer clipped at the same depth would); imaginary cells are never drawn; the three modes
differ from each other."""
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
        cls.fine = S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, 12000)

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
        # a transfer-function edit of one ring: one local table update, no build
        self.rings.GetScalarOpacity().AddPoint(0.2, 0.5)
        try:
            sc.render()
            self.assertEqual((m.GetNumberOfSorts(), m.GetNumberOfTableBuilds(),
                              m.GetNumberOfTableUpdates(), m.GetNumberOfGeometryUploads()),
                             (2, 1, 1, 1))
        finally:
            self.rings.GetScalarOpacity().AddPoint(0.2, 0.8)
        # a table size change: one table build (the restore above and the size: one)
        m.SetTableSize(64)
        sc.render()
        self.assertEqual((m.GetNumberOfTableBuilds(), m.GetNumberOfTableUpdates()), (2, 1))
        # new data: one geometry upload
        self.sphere.GetPointData().GetScalars().Modified()
        sc.render()
        self.assertEqual(m.GetNumberOfGeometryUploads(), 2)

    def test_host_copies_released(self):
        """After the upload (EXACT, FAST_2D) the host keeps of the per-cell data only the linear
        functions (32 B per cell: the cull and the smooth isosurfaces read their ranges) and
        the valid flags (1 B): the points, triangles and planes live on the GPU only. They come
        back from the mesh model when needed, with the same values: THESIS_PT's per-frame
        decomposition (after a switch from EXACT) and an upload to a new context draw exactly
        what a fresh mapper draws."""
        M = gum.gumPreIntegratedProjectedTetrahedraMapper
        cells = self.sphere.GetNumberOfCells()
        sc = S.Scene(self.sphere, self.rings, S.camera(), SIZE, mode=M.EXACT)
        m = sc.mapper
        exact = sc.render()
        held = m.GetMemoryInBytes(M.MEMORY_CELL_DATA) / cells
        print("cell data after the upload: %.1f B/tet" % held)
        # 33 B/tet; with the points, triangles and planes still held it is above 140 B/tet
        self.assertLessEqual(held, 34.0)
        self.assertGreater(held, 32.0)
        self.assertEqual(m.GetNumberOfGeometryUploads(), 1)
        # THESIS_PT rebuilds the host copies (nothing uploaded, nothing sorted again) and keeps
        # them while it draws
        sorts = m.GetNumberOfSorts()
        m.SetMode(M.THESIS_PT)
        thesis = sc.render()
        self.assertGreater(m.GetMemoryInBytes(M.MEMORY_CELL_DATA) / cells, 140.0)
        self.assertEqual((m.GetNumberOfGeometryUploads(), m.GetNumberOfSorts()), (1, sorts))
        fresh = S.Scene(self.sphere, self.rings, S.camera(), SIZE, mode=M.THESIS_PT)
        self.assertEqual(S.errors(thesis, fresh.render())[0], 0.0)
        # back to EXACT: released after the frame, same image
        m.SetMode(M.EXACT)
        self.assertEqual(S.errors(sc.render(), exact)[0], 0.0)
        self.assertLessEqual(m.GetMemoryInBytes(M.MEMORY_CELL_DATA) / cells, 34.0)
        # a new context: the GPU's copies are gone, the host's are rebuilt and uploaded again
        m.ReleaseGraphicsResources(sc.window)
        again = sc.render()
        self.assertEqual(m.GetNumberOfGeometryUploads(), 2)
        self.assertEqual(S.errors(again, exact)[0], 0.0)
        self.assertLessEqual(m.GetMemoryInBytes(M.MEMORY_CELL_DATA) / cells, 34.0)
        # the image check can fail: the THESIS_PT image is not the EXACT one
        self.assertGreater(S.errors(thesis, exact)[0], 0.0)

    def test_table_local_update(self):
        """An edit of one ring of the transfer function updates the tables locally
        (gum::UpdatePreIntegrationTable) instead of rebuilding them, and the image is the one a
        fresh mapper renders with the edited function, exactly; an edit at both ends of the
        range (the first and last colour nodes) rebuilds. Small tables keep it fast."""
        # with an isovalue: both tables (the iso-stopped volume table and the isosurface one)
        for isos in ((0.3,),):
            prop = S.two_rings()
            # THESIS_PT: EXACT builds no volume table (it integrates across the control points)
            sc = S.Scene(self.sphere, prop, S.camera(), SIZE, mode=1)
            m = sc.mapper
            m.SetTableSize(48)
            m.SetLengthTableSize(16)
            for i, v in enumerate(isos):
                m.SetIsoValue(i, v)
                m.SetIsoColor(i, 0.9, 0.9, 0.9)
            before = sc.render()
            self.assertEqual((m.GetNumberOfTableBuilds(), m.GetNumberOfTableUpdates()), (1, 0))
            self.assertFalse(m.GetLastTableUploadWasPartial())
            # the outer ring (0.45 +- 0.035) twice as opaque, a new colour node inside it
            prop.GetScalarOpacity().AddPoint(0.45, 1.0)
            prop.GetRGBTransferFunction().AddRGBPoint(0.46, 0.1, 1.0, 0.1)
            edited = sc.render()
            fraction = m.GetLastTableUpdateFraction()
            print("isovalues %s: local update recomputed %.3f of the entries" % (isos, fraction))
            self.assertEqual((m.GetNumberOfTableBuilds(), m.GetNumberOfTableUpdates()), (1, 1))
            # only the updated entries went to the texture (two boxes); the image check below
            # compares the result with a fresh mapper's, bit for bit
            self.assertTrue(m.GetLastTableUploadWasPartial())
            # entries with an end below the changed interval's low edge stay: a sub-range
            self.assertGreater(fraction, 0.0)
            self.assertLess(fraction, 1.0)
            fresh = S.Scene(self.sphere, prop, S.camera(), SIZE, mode=1)
            fresh.mapper.SetTableSize(48)
            fresh.mapper.SetLengthTableSize(16)
            for i, v in enumerate(isos):
                fresh.mapper.SetIsoValue(i, v)
                fresh.mapper.SetIsoColor(i, 0.9, 0.9, 0.9)
            expected = fresh.render()
            self.assertEqual(fresh.mapper.GetNumberOfTableBuilds(), 1)
            # the update is bit for bit a rebuild: the same image
            self.assertEqual(S.errors(edited, expected)[0], 0.0)
            # the check can fail: the image before the edit is not the edited one
            self.assertGreater(S.errors(before, expected)[0], 1.0)
            # a property edit that leaves the function alone: neither update nor build
            prop.Modified()
            sc.render()
            self.assertEqual((m.GetNumberOfTableBuilds(), m.GetNumberOfTableUpdates()), (1, 1))
            # the whole range changed (colour nodes at both ends): a rebuild. (Scaling the
            # opacity unit distance would not do: the extinction stays 0 outside the rings, so
            # that edit is a sub-range one too.)
            prop.GetRGBTransferFunction().AddRGBPoint(0.0, 0.5, 0.5, 0.5)
            prop.GetRGBTransferFunction().AddRGBPoint(1.2, 0.5, 0.5, 0.5)
            sc.render()
            self.assertEqual((m.GetNumberOfTableBuilds(), m.GetNumberOfTableUpdates()), (2, 1))
            self.assertEqual(m.GetLastTableUpdateFraction(), 1.0)

    def iso_scene(self, opacity, shading, lighting=(0.0, 1.0, 0.0, 1.0), mode=None,
                  iso_only=True):
        """The isosurface 0.3 of the sphere distance |r - 0.6| alone (IsoSurfacesOnly): spheres
        of radius 0.9 and 0.3, white on both sides; lighting = ambient, diffuse, specular,
        power of the volume property; mode: the mapper's (default EXACT); iso_only False: with
        the two-ring volume in front of the isosurface."""
        prop = S.two_rings()
        prop.SetAmbient(lighting[0])
        prop.SetDiffuse(lighting[1])
        prop.SetSpecular(lighting[2])
        prop.SetSpecularPower(lighting[3])
        sc = S.Scene(self.fine, prop, S.camera(), SIZE)
        m = sc.mapper
        m.SetIsoValue(0, 0.3)
        m.SetIsoColor(0, 1.0, 1.0, 1.0)
        m.SetIsoBackColor(0, 1.0, 1.0, 1.0)
        m.SetIsoOpacity(0, opacity)
        m.SetIsoSurfacesOnly(iso_only)
        m.SetIsoSurfaceShading(shading)
        if mode is not None:
            m.SetMode(mode)
        img = sc.render()
        # rho: distance of each pixel centre from the sphere centre (the focal point, at the
        # image centre) over the outer radius 0.9; orthographic, half height 1.25 world units
        h, w = img.shape[:2]
        y, x = np.mgrid[0:h, 0:w] + 0.5
        rho = np.hypot(x - 0.5 * w, y - 0.5 * h) * (2.0 * 1.25 / h) / 0.9
        return img, rho

    def test_smooth_isosurface(self):
        """SMOOTH lights each isosurface crossing with the interpolated vertex gradient and a
        headlight: a Lambertian sphere's brightness is cos(angle to the view) =
        sqrt(1 - rho^2), falling off to the silhouette; FLAT is constant. The same surface
        with ambient 1 (no diffuse, no specular) is the flat image."""
        M = gum.gumPreIntegratedProjectedTetrahedraMapper
        smooth, rho = self.iso_scene(1.0, M.SMOOTH)
        flat, _ = self.iso_scene(1.0, M.FLAT)
        inside = rho < 0.9
        expected = np.sqrt(np.clip(1.0 - rho ** 2, 0.0, 1.0))
        dev_smooth = np.abs(smooth[..., 0] - expected)[inside].max()
        dev_flat = np.abs(flat[..., 0] - expected)[inside].max()
        rings = [smooth[..., 0][(rho >= a) & (rho < b)].mean()
                 for a, b in ((0.0, 0.3), (0.3, 0.6), (0.6, 0.8), (0.8, 0.95))]
        print("Lambert sphere: max |I - sqrt(1 - rho^2)| for rho < 0.9: SMOOTH %.4f, FLAT %.4f;"
              " ring means %s" % (dev_smooth, dev_flat, " ".join("%.3f" % r for r in rings)))
        # opaque inside the silhouette in both
        self.assertGreater(smooth[..., 3][inside].min(), 0.999)
        # the falloff: ring means strictly decrease; within 0.05 of the Lambert law (vertex
        # gradients of a 12 k-cell mesh: the normal error is of the order of the cell size /
        # the radius of curvature; measured 0.018); the flat image (constant 1) is rejected
        self.assertTrue(all(a > b for a, b in zip(rings, rings[1:])))
        self.assertLess(dev_smooth, 0.05)
        self.assertGreater(dev_flat, 0.05)
        # ambient 1, nothing else: shading factor 1, so SMOOTH equals FLAT (the same crossings)
        unlit, _ = self.iso_scene(1.0, M.SMOOTH, (1.0, 0.0, 0.0, 1.0))
        diff = np.abs(unlit - flat)[inside]
        print("SMOOTH(ambient 1) vs FLAT: mean |d| %.5f, max %.4f" % (diff.mean(), diff.max()))
        self.assertLess(diff.max(), 1e-6)
        self.assertGreater(np.abs(smooth - flat)[inside].mean(), 0.1)  # the bound can fail
        # a Lambertian surface lit with ambient + diffuse <= 1 is never brighter than flat
        self.assertLessEqual((smooth[..., :3] - flat[..., :3]).max(), 1e-3)
        # specular: a highlight at the centre (|n.v| = 1 there)
        shiny, _ = self.iso_scene(1.0, M.SMOOTH, (0.0, 0.5, 0.5, 20.0))
        centre, edge = shiny[..., 0][rho < 0.1].mean(), shiny[..., 0][(rho > 0.7) &
                                                                     (rho < 0.9)].mean()
        print("specular: centre %.3f, rho 0.7-0.9 %.3f" % (centre, edge))
        # diffuse alone is <= 0.5 everywhere: the highlight adds > 0.4 at the centre
        # (0.5 cos + 0.5 cos^20 >= 0.95 for rho < 0.1 with exact normals)
        self.assertGreater(centre, 0.9)
        self.assertLess(edge, 0.5 * 0.75)  # 0.5 cos: cos < 0.72 there, specular ~0

    def test_flat_isosurface_without_cracks(self):
        """FLAT finds each crossing per fragment, so an opaque white isosurface is opaque white
        on every pixel inside its silhouette; TABLE (the thesis's pre-integrated isosurface
        table, linear interpolation in (s_f, s_b)) shows faint cracks where a crossing lies
        near a cell face: the same check fails on it."""
        M = gum.gumPreIntegratedProjectedTetrahedraMapper
        flat, rho = self.iso_scene(1.0, M.FLAT)
        table, _ = self.iso_scene(1.0, M.TABLE)
        inside = rho < 0.9
        dev_flat = np.abs(flat[inside] - 1.0).max()
        dev_table = np.abs(table[inside] - 1.0).max()
        cracked = int((np.abs(table[inside] - 1.0).max(axis=1) > 1e-3).sum())
        print("opaque white isosurface, max |RGBA - 1| inside: FLAT %.2e, TABLE %.4f "
              "(%d of %d pixels off by > 1e-3)" % (dev_flat, dev_table, cracked,
                                                  int(inside.sum())))
        self.assertLess(dev_flat, 1e-6)
        self.assertGreater(dev_table, 0.01)
        self.assertEqual(table[..., 3][rho > 1.05].max(), 0.0)  # nothing outside the sphere
        self.assertEqual(flat[..., 3][rho > 1.05].max(), 0.0)

    def test_smooth_isosurface_fast_2d(self):
        """SMOOTH shading in every per-fragment mode. With isovalues set, FAST_2D mixes the
        volume with the isosurfaces through the iso-stopped 3D table, as EXACT does (the exact
        mix has no 2D form), and finds the crossings per fragment as EXACT does: the two images
        are the same, with the shading (the FLAT image differs) and with the volume (rays
        outside the isosurface see the two rings)."""
        M = gum.gumPreIntegratedProjectedTetrahedraMapper
        exact, rho = self.iso_scene(1.0, M.SMOOTH, mode=M.EXACT, iso_only=False)
        fast, _ = self.iso_scene(1.0, M.SMOOTH, mode=M.FAST_2D, iso_only=False)
        flat, _ = self.iso_scene(1.0, M.FLAT, mode=M.FAST_2D, iso_only=False)
        inside, outside = rho < 0.9, rho > 1.0
        d_modes = np.abs(fast - exact).max()
        d_shading = np.abs(fast - flat)[inside].mean()
        print("FAST_2D vs EXACT, SMOOTH isosurface with volume: max |d| %.2e; SMOOTH vs FLAT "
              "on the isosurface: mean |d| %.4f; volume alpha outside %.3f"
              % (d_modes, d_shading, fast[..., 3][outside].max()))
        self.assertGreater(fast[..., 3][inside].min(), 0.999)  # the opaque isosurface
        self.assertGreater(fast[..., 3][outside].max(), 0.3)   # the volume is drawn
        self.assertLess(d_modes, 1e-6)
        self.assertGreater(d_shading, 0.05)  # the shading is there (and the bound can fail)
        # without isovalues FAST_2D has its own table: the same volume alone differs
        sc = S.Scene(self.fine, S.two_rings(), S.camera(), SIZE)
        vol_exact = sc.render()
        sc.mapper.SetMode(M.FAST_2D)
        vol_fast = sc.render()
        self.assertGreater(np.abs(vol_fast - vol_exact).max(), 1e-3)

    def test_semi_transparent_isosurface(self):
        """A semi-transparent isosurface without double blending (thesis §3.1.2): every ray
        composites each crossing once, opacity 0.5: rays through the shell between the two
        spheres cross twice (alpha 1 - 0.5^2 = 0.75), rays through the inner sphere four times
        (1 - 0.5^4 = 0.9375). Tetrahedron faces that a crossing lies on would show as lines of
        higher or lower alpha if a crossing were counted twice or missed."""
        M = gum.gumPreIntegratedProjectedTetrahedraMapper
        for shading in (M.SMOOTH, M.FLAT):
            img, rho = self.iso_scene(0.5, shading, (1.0, 0.0, 0.0, 1.0))
            a = img[..., 3]
            shell = (rho > 0.38) & (rho < 0.95)       # 0.3 / 0.9 = 0.33 is the inner sphere
            core = rho < 0.28
            ds, dc = np.abs(a[shell] - 0.75), np.abs(a[core] - 0.9375)
            print("%s: alpha in the shell 0.75 +- max %.4f (%.1f %% of pixels off by > 0.01),"
                  " core 0.9375 +- %.4f" % ("SMOOTH" if shading else "FLAT", ds.max(),
                                           100.0 * (ds > 0.01).mean(), dc.max()))
            if shading == M.SMOOTH:
                # exact crossings per fragment: every pixel exact to float precision
                self.assertLess(ds.max(), 1e-3)
                self.assertLess(dc.max(), 1e-3)
            else:
                # the flat table is interpolated bilinearly: near a face the crossing lies on,
                # each of the two segments gets part of it; the sum stays close
                self.assertLess(np.median(ds), 1e-3)
                self.assertLess(ds.max(), 0.1)
        # the bounds can fail: opacity 0.55 (shell alpha 0.7975) is rejected by them
        wrong, rho = self.iso_scene(0.55, M.SMOOTH, (1.0, 0.0, 0.0, 1.0))
        shell = (rho > 0.38) & (rho < 0.95)
        self.assertGreater(np.median(np.abs(wrong[..., 3][shell] - 0.75)), 0.04)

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
        # no visible opaque prop: the fragments skip the scene's depth
        self.assertFalse(sc.mapper.GetLastFrameUsedSceneDepth())
        w.VisibilityOn()
        w.SetPosition(0.0, 0.0, 2.0)
        front = sc.render()
        self.assertTrue(sc.mapper.GetLastFrameUsedSceneDepth())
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
