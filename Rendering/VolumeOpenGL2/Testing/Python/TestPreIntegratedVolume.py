#!/usr/bin/env python3
"""gumPreIntegratedVolumeMapper (pre-integrated GPU ray casting of image data, thesis §5.1):
accuracy against gum's exact references, empty-space skipping, caching, opaque geometry, the
sample distance and the opacity mappings. Every bound is shown to reject a wrong image."""
import math
import unittest

import numpy as np

from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkCamera, vtkPolyDataMapper
from vtkmodules.vtkCommonTransforms import vtkTransform

import gum
import volume_scenes as V


def exact_setup(m):
    m.SetEarlyTerminationOpacity(1.0)  # the last 0.002 of opacity counts at 0.05/255


class TestPreIntegratedVolume(unittest.TestCase):
    def test_factory_gives_opengl_mapper(self):
        m = gum.gumPreIntegratedVolumeMapper()
        self.assertEqual(m.GetClassName(), "gumOpenGLPreIntegratedVolumeMapper")
        self.assertEqual(m.GetTextureBytesPerVoxel(), 4)
        self.assertEqual(m.GetMode(), m.EXACT)
        self.assertEqual(m.GetOpacityMapping(), m.TRANSMITTANCE)

    def check_linear_field(self, width, parallel):
        # s linear in x, y, z: trilinear interpolation is exact and s is linear between samples,
        # so EXACT must match the tetrahedralised grid's exact reference to float precision
        img = V.linear_ramp(32)
        cam = V.camera(parallel=parallel, azimuth=30.0, elevation=20.0, distance=3.0, scale=0.9)
        prop = V.tents(width)
        ref = V.tetrahedral_reference(img, prop, cam)
        a, sc = V.render(img, prop, cam, setup=exact_setup)
        mx, rms = V.covered_errors(a, ref)
        print("linear field, tents %g, %s: max %.4f RMS %.5f /255" % (
            width, "parallel" if parallel else "perspective", mx, rms))
        self.assertLessEqual(rms, 0.05)
        self.assertLessEqual(mx, 0.5)
        self.assertGreater(ref[..., 3].max(), 0.04)
        # the bound rejects a wrong image: the tents moved by one width
        wrong, _ = V.render(img, V.tents(width, centres=(0.35 + width, 0.62 + width)), cam,
                            setup=exact_setup)
        self.assertGreater(V.covered_errors(wrong, ref)[1], 0.05)

    def test_linear_field_narrow_200_parallel(self):
        self.check_linear_field(1.0 / 200.0, True)

    def test_linear_field_narrow_1000_perspective(self):
        self.check_linear_field(1.0 / 1000.0, False)

    def check_trilinear(self, img, prop, parallel, bound, size=(96, 96), wrong=None):
        """RMS over covered pixels against the image-data reference (the true trilinear field)
        at Delta = 1 voxel; `wrong` renders an image the bound must reject."""
        cam = V.view_of(img, parallel=parallel)
        ref = V.reference(img, prop, cam, size)
        a, _ = V.render(img, prop, cam, size=size, setup=lambda m: (
            exact_setup(m), m.SetSampleDistanceToOneVoxel()))
        mx, rms = V.covered_errors(a, ref)
        if wrong is not None:
            w, _ = V.render(img, wrong, cam, size=size, setup=lambda m: (
                exact_setup(m), m.SetSampleDistanceToOneVoxel()))
            self.assertGreater(V.covered_errors(w, ref)[1], bound, "the bound rejects it")
        self.assertGreater(ref[..., 3].max(), 0.05)
        return rms, mx, a, ref, cam

    def test_trilinear_smooth_ramp(self):
        # the target, RMS <= 0.5/255 at one voxel, on a synthetic and a real volume
        for name, img, parallel in (("blobs", V.blobs(), True), ("blobs", V.blobs(), False),
                                    ("frog", V.frog(), False)):
            lo, hi = img.GetPointData().GetScalars().GetRange()
            size = max(img.GetBounds()[1::2])
            prop = V.ramp(unit=size / 4.0, low=lo, high=hi, peak=0.5)
            wrong = V.ramp(unit=size / 4.4, low=lo, high=hi, peak=0.5)  # 10 % denser
            rms, mx, _, _, _ = self.check_trilinear(img, prop, parallel, 0.5, wrong=wrong)
            print("trilinear ramp, %s, %s: RMS %.3f max %.2f /255" % (
                name, "parallel" if parallel else "perspective", rms, mx))
            self.assertLessEqual(rms, 0.5)

    def check_narrow(self, name, width, parallel):
        """Narrow tents on the true trilinear field at one voxel (issue 18): EXACT's exact cells
        (the cell's cubic cut at its extrema and crossings, thesis §2.4) against the reference.
        The issue's bound, RMS <= 0.5/255, rejects the chord between two samples (ExactCells
        off: 1.0 - 9.8/255 here). Rays meet the reference to 0.005/255 in both projections (the
        perspective rays' set-up in double on the host: 0.027 - 0.177 with the old float inverse
        projection), so a bound of 0.05 also rejects tents 5 % wider (0.08 - 0.76); in
        perspective tents moved by one width are rejected too."""
        if name == "blobs":
            img, lo, hi, unit = V.blobs(32), 0.0, 255.0, 2.0
        else:
            img = V.frog()
            (lo, hi), unit = img.GetPointData().GetScalars().GetRange(), 4.0
        size = (48, 48)
        cam = V.view_of(img, parallel=parallel)
        ref = V.reference(img, V.tents(width, unit=unit, low=lo, high=hi), cam, size)
        self.assertGreater(ref[..., 3].max(), 0.04)

        def rms(cells=True, scale=1.0, shift=0.0):
            prop = V.tents(width * scale, centres=(0.35 + shift, 0.62 + shift), unit=unit, low=lo,
                           high=hi)
            a, _ = V.render(img, prop, cam, size=size, setup=lambda m: (
                exact_setup(m), m.SetSampleDistanceToOneVoxel(), m.SetExactCells(cells)))
            return V.covered_errors(a, ref)

        mx, exact = rms()
        chord = rms(cells=False)[1]
        print("%s tents 1/%d %s: exact cells RMS %.3f max %.2f, chord RMS %.3f /255" % (
            name, round(1.0 / width), "parallel" if parallel else "perspective", exact, mx, chord))
        self.assertLessEqual(exact, 0.5)
        self.assertGreater(chord, 0.5, "the bound rejects the chord")
        wider = rms(scale=1.05)[1]
        print("  tents 5 %% wider: RMS %.3f" % wider)
        self.assertLessEqual(exact, 0.05)
        self.assertGreater(wider, 0.05, "the bound rejects tents 5 % wider")
        if not parallel:
            moved = rms(shift=width)[1]
            print("  tents moved by one width: RMS %.3f" % moved)
            self.assertGreater(moved, 0.5, "the bound rejects moved tents")

    def test_narrow_blobs_200_parallel(self):
        self.check_narrow("blobs", 1.0 / 200.0, True)

    def test_narrow_blobs_200_perspective(self):
        self.check_narrow("blobs", 1.0 / 200.0, False)

    def test_narrow_blobs_1000_parallel(self):
        self.check_narrow("blobs", 1.0 / 1000.0, True)

    def test_narrow_blobs_1000_perspective(self):
        self.check_narrow("blobs", 1.0 / 1000.0, False)

    def test_narrow_frog_200_parallel(self):
        self.check_narrow("frog", 1.0 / 200.0, True)

    def test_narrow_frog_200_perspective(self):
        self.check_narrow("frog", 1.0 / 200.0, False)

    def test_narrow_frog_1000_parallel(self):
        self.check_narrow("frog", 1.0 / 1000.0, True)

    def test_narrow_frog_1000_perspective(self):
        self.check_narrow("frog", 1.0 / 1000.0, False)

    def test_hybrid_narrow_tents(self):
        """HYBRID: every step one chord from the integral functions, the exact cubic only in the
        voxel cells whose range holds a feature point. The issue's bound, RMS <= 0.5/255 at one
        voxel, on narrow tents (synthetic and real volume) and a smooth ramp; it rejects the
        chord (FAST_2D: 1-9/255) and tents moved by one width. The ramp's nodes lie at the
        data's ends: no cell is hot there."""
        cases = (("blobs", 1.0 / 200.0, True), ("frog", 1.0 / 1000.0, True),
                 ("blobs", 1.0 / 1000.0, False))
        for name, width, parallel in cases:
            if name == "blobs":
                img, lo, hi, unit = V.blobs(32), 0.0, 255.0, 2.0
            else:
                img = V.frog()
                (lo, hi), unit = img.GetPointData().GetScalars().GetRange(), 4.0
            size = (48, 48)
            cam = V.view_of(img, parallel=parallel)
            ref = V.reference(img, V.tents(width, unit=unit, low=lo, high=hi), cam, size)
            self.assertGreater(ref[..., 3].max(), 0.04)
            hot = []

            def rms(mode, shift=0.0):
                prop = V.tents(width, centres=(0.35 + shift, 0.62 + shift), unit=unit, low=lo,
                               high=hi)
                used = []
                a, _ = V.render(img, prop, cam, size=size, mode=mode, setup=lambda m: (
                    exact_setup(m), m.SetSampleDistanceToOneVoxel(), used.append(m)))
                hot.append(used[0].GetLastHotCells())
                return V.covered_errors(a, ref)

            mx, hybrid = rms(2)
            self.assertGreater(hot[0], 0, "the tents make cells hot")
            fast = rms(1)[1]
            moved = rms(2, shift=width)[1]
            print("HYBRID %s tents 1/%d %s: RMS %.3f max %.2f (%d hot cells); FAST_2D %.3f, "
                  "moved tents %.3f /255" % (name, round(1.0 / width),
                                            "parallel" if parallel else "perspective", hybrid,
                                            mx, hot[0], fast, moved))
            self.assertLessEqual(hybrid, 0.5)
            self.assertGreater(fast, 0.5, "the bound rejects FAST_2D's chord")
            self.assertGreater(moved, 0.5, "the bound rejects moved tents")
        img = V.blobs()
        lo, hi = img.GetPointData().GetScalars().GetRange()
        size = max(img.GetBounds()[1::2])
        cam = V.view_of(img, parallel=False)
        prop = V.ramp(unit=size / 4.0, low=lo, high=hi, peak=0.5)
        ref = V.reference(img, prop, cam, (64, 64))
        used = []
        a, _ = V.render(img, prop, cam, size=(64, 64), mode=2, setup=lambda m: (
            exact_setup(m), m.SetSampleDistanceToOneVoxel(), used.append(m)))
        m = used[0]
        mx, rms_ramp = V.covered_errors(a, ref)
        print("HYBRID smooth ramp, perspective: RMS %.3f max %.2f, %d hot cells" % (
            rms_ramp, mx, m.GetLastHotCells()))
        self.assertLessEqual(rms_ramp, 0.5)
        self.assertEqual(m.GetLastHotCells(), 0)

    def test_hybrid_skipping_changes_no_pixel(self):
        """HYBRID with empty-space skipping: the same image as without. Three frog scenes: tents
        that start above the background; the benchmark's, where the background (the data's
        minimum) is the one zero-opacity value (its blocks are transparent: their fetches clamp
        to node 0 alone); and a background inside the range (one voxel set to -1) with the zero
        interval ending 0.3 of a node above it, where the node above is not transparent: the
        mapper must not skip those blocks, and classifying them by their own range
        (HybridSkipByNodes off, the negative control) must change pixels."""
        img = V.frog()
        lo, hi = img.GetPointData().GetScalars().GetRange()
        cam = V.view_of(img, parallel=False)
        nodes = 65472.0  # gumPreIntegratedVolumeFrame::IntegralNodes() - 1

        def rising(low, high, start, steep):
            """zero up to `start`, then (steep) 0.5 within 4 nodes or the benchmark's faint
            ramp, a tent of 1/200 at 0.6 of the range"""
            prop = V.tents(1.0 / 200.0, centres=(0.6,), peaks=(0.9,), unit=4.0, low=low,
                           high=high)
            otf = prop.GetScalarOpacity()
            otf.RemoveAllPoints()
            span, w = high - low, (high - low) / 200.0
            if start > low:
                otf.AddPoint(low, 0.0)
            otf.AddPoint(start, 0.0)
            if steep:
                otf.AddPoint(start + 4.0 * span / nodes, 0.5)
            otf.AddPoint(low + 0.6 * span - w / 2, 0.0002)
            otf.AddPoint(low + 0.6 * span, 0.9)
            otf.AddPoint(low + 0.6 * span + w / 2, 0.0002)
            otf.AddPoint(high, 0.0005)
            return prop

        from vtkmodules.vtkCommonDataModel import vtkImageData
        from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
        values = vtk_to_numpy(img.GetPointData().GetScalars()).astype(np.float32)
        values[0] = -1.0  # the range starts at -1
        inner = vtkImageData()
        inner.CopyStructure(img)
        array = numpy_to_vtk(values, deep=1)
        array.SetName("tissue")
        inner.GetPointData().SetScalars(array)
        span = hi + 1.0
        scenes = [
            ("above", img, V.tents(1.0 / 200.0, unit=4.0, low=lo + 0.02 * (hi - lo), high=hi)),
            ("minimum", img, rising(lo, hi, lo, False)),
            ("inside", inner, rising(-1.0, hi, 0.3 * span / nodes, True)),
        ]

        def draw(data, prop, skipping, by_nodes=True):
            used = []
            a, _ = V.render(data, prop, cam, size=(64, 64), mode=2, skipping=skipping,
                            setup=lambda m: (exact_setup(m), m.SetHybridSkipByNodes(by_nodes),
                                             used.append(m)))
            return a, used[0].GetLastBlockSkips(), used[0].GetLastTransparentBlocks()

        for name, data, prop in scenes:
            a, skips, transparent = draw(data, prop, True)
            b, none, _ = draw(data, prop, False)
            print("HYBRID skipping, %s: %d transparent blocks, %d block skips, max difference "
                  "%.3g" % (name, transparent, skips, np.abs(a - b).max()))
            self.assertEqual(none, 0)
            self.assertEqual(np.abs(a - b).max(), 0.0, name)
            if name == "inside":
                self.assertEqual(transparent, 0)  # the node above the background is not zero
                wrong, wrong_skips, wrong_transparent = draw(data, prop, True, by_nodes=False)
                print("  by the blocks' own ranges: %d transparent, %d skips, max difference "
                      "%.3g" % (wrong_transparent, wrong_skips, np.abs(wrong - b).max()))
                self.assertGreater(wrong_skips, 0)
                self.assertGreater(255.0 * np.abs(wrong - b).max(), 1.0)
            else:
                self.assertGreater(transparent, 0, name)
                self.assertGreater(skips, 0, name)

    def check_isosurfaces(self, name, parallel, only, bound, wrong):
        """Flat isosurfaces through the exact cells against the image-data reference's (same
        crossings, IsoColor running up, IsoBackColor down, opacity), a semi-transparent one with
        two colours and an opaque one in the transfer function's colour; `wrong` (moved by 1 %
        of the range, or the two sides swapped) must exceed the bound."""
        img = V.blobs(32) if name == "blobs" else V.frog()
        lo, hi = img.GetPointData().GetScalars().GetRange()
        values = (lo + 0.45 * (hi - lo) + 0.0137, lo + 0.7 * (hi - lo) + 0.0137)
        front, back = (1.0, 0.2, 0.1), (0.1, 0.3, 1.0)
        prop = V.ramp(unit=max(img.GetBounds()[1::2]) / 4.0, low=lo, high=hi, peak=0.3)
        size = (48, 48)
        cam = V.view_of(img, parallel=parallel)

        def setup(r, shift=0.0, swap=False):
            r.SetNumberOfIsoValues(2)
            r.SetIsoValue(0, values[0] + shift)
            r.SetIsoValue(1, values[1] + shift)
            r.SetIsoColor(0, *(back if swap else front))
            r.SetIsoBackColor(0, *(front if swap else back))
            r.SetIsoOpacity(0, 0.4)
            r.SetIsoSurfacesOnly(only)

        ref = gum.gumReferenceRenderer()
        ref.SetOpacityMapping(ref.TRANSMITTANCE)
        ref.SetInputData(img)
        ref.SetVolumeProperty(prop)
        ref.SetCamera(cam)
        ref.SetSize(*size)
        setup(ref)
        ref.Update()
        from vtkmodules.util.numpy_support import vtk_to_numpy
        r = vtk_to_numpy(ref.GetOutput().GetPointData().GetArray("gumRGBA")).reshape(
            size[1], size[0], 4).astype(np.float64)
        self.assertGreater(r[..., 3].max(), 0.9)

        def rms(**kw):
            a, sc = V.render(img, prop, cam, size=size, setup=lambda m: (
                exact_setup(m), m.SetSampleDistanceToOneVoxel(), setup(m, **kw)))
            return V.covered_errors(a, r), sc

        (mx, err), sc = rms()
        bad = rms(**wrong)[0][1]
        print("isosurfaces %s %s %s: RMS %.3f max %.2f, %s: %.3f /255, %d exact blocks" % (
            name, "parallel" if parallel else "perspective", "only" if only else "mixed", err, mx,
            wrong, bad, sc.mapper.GetLastExactCellBlocks()))
        self.assertLessEqual(err, bound)
        self.assertGreater(bad, bound, "the bound rejects it")

    def test_isosurfaces_mixed(self):
        # measured 0.044 (blobs) and 0.038 (frog); moved by 1 %: 9.1 and 5.8
        for name in ("blobs", "frog"):
            self.check_isosurfaces(name, True, False, 0.5, dict(shift=0.01 * (
                255.0 if name == "blobs" else 29.0)))

    def test_isosurfaces_frog_perspective(self):
        # the perspective rays set up in double (host): measured 0.034 mixed, 0.000 only (the
        # float inverse projection gave 2.8 / 3.7: grazing rays that met the surface in the
        # reference and missed it here); moved by 1 % of the range: 6.2, sides swapped: 43
        self.check_isosurfaces("frog", False, False, 0.1, dict(shift=0.29))
        self.check_isosurfaces("frog", False, True, 0.1, dict(swap=True))

    def test_isosurfaces_only(self):
        # measured 0.000 (the isosurfaces' colours exactly); sides swapped: 46 and 42
        self.check_isosurfaces("blobs", False, True, 0.1, dict(swap=True))
        self.check_isosurfaces("frog", True, True, 0.1, dict(swap=True))

    def test_fast_2d_table(self):
        # FAST_2D: the 2D table of length Delta; its resolution limits narrow features, so it is
        # held to a smooth tent here
        img = V.linear_ramp(32)
        cam = V.camera(parallel=True, distance=3.0, scale=0.9)
        prop = V.tents(0.2)
        ref = V.tetrahedral_reference(img, prop, cam)
        a, sc = V.render(img, prop, cam, mode=1, setup=lambda m: (exact_setup(m),
                                                                   m.SetTableSize(128)))
        mx, rms = V.covered_errors(a, ref)
        print("FAST_2D, tent 0.2: max %.4f RMS %.5f /255" % (mx, rms))
        self.assertLessEqual(rms, 0.15)  # measured 0.091 (TableSize 128)
        self.assertGreater(V.covered_errors(a, V.tetrahedral_reference(
            img, V.tents(0.2, centres=(0.36, 0.63)), cam))[1], 0.15)
        exact, _ = V.render(img, prop, cam, setup=exact_setup)
        self.assertGreater(np.abs(exact - a).max(), 0.0, "the modes are different code paths")

    def test_empty_space_skipping_changes_no_pixel(self):
        img = V.linear_ramp(48)
        cam = V.camera(parallel=False, distance=3.0)
        prop = V.tents(1.0 / 200.0)
        on, s_on = V.render(img, prop, cam, skipping=True)
        off, s_off = V.render(img, prop, cam, skipping=False)
        diff = float(np.abs(on - off).max()) * 255.0
        print("skipping: %d of %d blocks transparent, %d skips, %d vs %d samples, max diff "
              "%.2g/255" % (s_on.mapper.GetLastTransparentBlocks(), s_on.mapper.GetNumberOfBlocks(),
                            s_on.mapper.GetLastBlockSkips(), s_on.mapper.GetLastSamples(),
                            s_off.mapper.GetLastSamples(), diff))
        self.assertGreater(s_on.mapper.GetLastBlockSkips(), 0)
        self.assertEqual(s_off.mapper.GetLastBlockSkips(), 0)
        self.assertLess(s_on.mapper.GetLastSamples(), 0.8 * s_off.mapper.GetLastSamples())
        self.assertLessEqual(diff, 1e-3)
        self.assertGreater(on[..., 3].max(), 0.01)

    def test_caches(self):
        img = V.linear_ramp(16)
        prop = V.tents(0.1)
        a, sc = V.render(img, prop, V.camera(distance=3.0))
        m = sc.mapper
        self.assertEqual((m.GetNumberOfTextureUploads(), m.GetNumberOfBlockGridBuilds(),
                          m.GetNumberOfTransferFunctionUpdates()), (1, 1, 1))
        sc.renderer.GetActiveCamera().Azimuth(20.0)
        sc.render()
        self.assertEqual((m.GetNumberOfTextureUploads(), m.GetNumberOfBlockGridBuilds(),
                          m.GetNumberOfTransferFunctionUpdates()), (1, 1, 1))
        prop.GetScalarOpacity().AddPoint(0.8, 0.3)
        sc.render()
        self.assertEqual((m.GetNumberOfTextureUploads(), m.GetNumberOfBlockGridBuilds(),
                          m.GetNumberOfTransferFunctionUpdates()), (1, 1, 2))
        img.GetPointData().GetScalars().Modified()
        sc.render()
        self.assertEqual((m.GetNumberOfTextureUploads(), m.GetNumberOfBlockGridBuilds()), (2, 2))

    def test_opaque_geometry(self):
        img = V.linear_ramp(32)
        prop = V.ramp(unit=0.3)
        cam = V.camera(parallel=True, distance=3.0, azimuth=0.0, elevation=0.0, scale=0.8)
        alone, sa = V.render(img, prop, cam)
        sphere = vtkSphereSource()
        sphere.SetRadius(0.2)
        sphere.SetThetaResolution(32)
        sphere.SetPhiResolution(32)
        pm = vtkPolyDataMapper()
        pm.SetInputConnection(sphere.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(pm)
        m = V.mapper()
        scene = V.Scene(img, prop, cam, size=(128, 128), mapper=m, props=(actor,))
        clipped = scene.render()
        self.assertTrue(m.GetLastFrameUsedSceneDepth())
        self.assertFalse(sa.mapper.GetLastFrameUsedSceneDepth())
        # at the centre the ray stops at the sphere (radius 0.2 of the box's half width 0.5):
        # about 0.3 of the 1.0 length remains in front
        c = clipped[64, 64, 3]
        full = alone[64, 64, 3]
        print("opaque sphere: centre alpha %.3f clipped, %.3f alone" % (c, full))
        self.assertLess(c, 0.8 * full)
        self.assertGreater(c, 0.0)
        # away from the sphere nothing changes
        self.assertLess(abs(clipped[64, 10, 3] - alone[64, 10, 3]), 1e-6)

    def test_opacity_mappings(self):
        img = V.linear_ramp(24)
        cam = V.camera(parallel=True, distance=3.0, scale=0.9)
        prop = V.ramp(unit=0.4)
        results = {}
        for mapping in (0, 1):
            r = gum.gumTetrahedralize()
            r.SetInputData(img)
            r.Update()
            ref = gum.gumReferenceRenderer()
            ref.SetInputData(r.GetOutput())
            ref.SetVolumeProperty(prop)
            ref.SetCamera(cam)
            ref.SetSize(128, 128)
            ref.SetOpacityMapping(mapping)
            ref.Update()
            from vtkmodules.util.numpy_support import vtk_to_numpy
            ref_img = vtk_to_numpy(ref.GetOutput().GetPointData().GetArray("gumRGBA")).reshape(
                128, 128, 4)
            a, _ = V.render(img, prop, cam, setup=lambda m: (exact_setup(m),
                                                             m.SetOpacityMapping(mapping)))
            results[mapping] = (a, ref_img)
            self.assertLessEqual(V.covered_errors(a, ref_img)[1], 0.05)
        # the two mappings differ by far more than the bound
        self.assertGreater(V.covered_errors(results[0][0], results[1][1])[1], 1.0)

    def test_camera_inside_the_box(self):
        img = V.linear_ramp(32)
        prop = V.ramp(unit=0.5)
        cam = vtkCamera()
        cam.SetPosition(0.1, 0.05, 0.2)
        cam.SetFocalPoint(0.1, 0.05, -1.0)
        cam.SetViewAngle(60.0)
        cam.SetClippingRange(1e-4, 10.0)
        ref = V.tetrahedral_reference(img, prop, cam, (96, 96))
        a, sc = V.render(img, prop, cam, size=(96, 96), setup=exact_setup)
        mx, rms = V.covered_errors(a, ref)
        print("camera inside: max %.4f RMS %.5f /255, %d rays" % (mx, rms, sc.mapper.GetLastRays()))
        self.assertEqual(sc.mapper.GetLastRays(), 96 * 96)
        self.assertLessEqual(rms, 0.05)

    def test_sample_distance(self):
        # AUTOMATIC is vtkOpenGLGPUVolumeRayCastMapper's rule: the smallest world spacing
        values = np.zeros((9, 7, 5), np.float32)
        img = V.image(values, spacing=(0.5, 0.2, 0.3))
        prop = V.ramp()
        vol_matrix = vtkTransform()
        vol_matrix.Scale(1.0, 3.0, 0.5)
        m = V.mapper()
        scene = V.Scene(img, prop, V.camera(distance=20.0, scale=3.0), size=(32, 32), mapper=m)
        scene.volume.SetUserTransform(vol_matrix)
        scene.render()
        self.assertAlmostEqual(m.GetLastSampleDistance(), min(0.5, 0.6, 0.15), places=12)
        m.SetSampleDistanceToOneVoxel()
        m.SetSampleDistance(0.25)
        scene.render()
        self.assertAlmostEqual(m.GetLastSampleDistance(), 0.25 * 0.15, places=12)
        m.SetSampleDistanceMode(m.WORLD)
        m.SetSampleDistance(0.07)
        scene.render()
        self.assertAlmostEqual(m.GetLastSampleDistance(), 0.07, places=12)

    def test_scalar_types(self):
        # point scalars of any type: 8- and 16-bit integers in native R8 / R16 texels
        # (NativeTextures), the others converted to R32F; the same image up to the filter's
        # precision: R16 and R32F filter in float (int16's offset 32768 leaves 65535 x 2^-24 =
        # 0.004 data units: measured 0.0018/255), llvmpipe filters R8 to 8 bits (half a data
        # unit: measured 0.37/255 here)
        z, y, x = np.meshgrid(*(np.arange(16),) * 3, indexing="ij")
        vals = x * 8 + y * 4 + z * 2
        images = {}
        for dtype, bpv, bound in ((np.float32, 4, 0.0), (np.float64, 4, 1e-6), (np.int32, 4, 1e-6),
                                  (np.uint16, 2, 1e-6), (np.int16, 2, 2e-5),
                                  (np.uint8, 1, 1.0 / 255), (np.int8, 1, 1.0 / 255)):
            shift = -100 if dtype == np.int8 else 0
            img = V.image((vals + shift).astype(dtype))
            prop = V.ramp(low=0.0 + shift, high=210.0 + shift, unit=0.3)
            a, sc = V.render(img, prop, V.camera(distance=3.0), size=(64, 64))
            images[dtype] = a
            d = float(np.abs(a - images[np.float32]).max())
            print("%s: %d bytes per voxel, max diff to float32 %.5f/255" % (
                dtype.__name__, sc.mapper.GetTextureBytesPerVoxel(), 255 * d))
            self.assertEqual(sc.mapper.GetTextureBytesPerVoxel(), bpv, str(dtype))
            self.assertEqual(sc.mapper.GetTextureMemoryBytes(), bpv * 16 ** 3)
            self.assertLessEqual(d, bound, str(dtype))
        self.assertGreater(images[np.float32][..., 3].max(), 0.1)
        # the bound of the 8-bit types rejects a wrong image (the ramp shifted by 3 units)
        a, _ = V.render(V.image(vals.astype(np.uint8)), V.ramp(low=3.0, high=213.0, unit=0.3),
                        V.camera(distance=3.0), size=(64, 64))
        self.assertGreater(float(np.abs(a - images[np.float32]).max()), 1.0 / 255)


class TestNativeTextures(unittest.TestCase):
    """NativeTextures (default on): uint8 / uint16 volumes in R8 / R16 texels, 1 / 2 bytes per
    voxel instead of R32F's 4, held to the accuracy tests' bounds against the reference."""

    def test_uint8_and_uint16_within_bounds(self):
        from vtkmodules.util.numpy_support import vtk_to_numpy
        src = V.blobs(32)
        n = src.GetDimensions()
        f = vtk_to_numpy(src.GetPointData().GetScalars()).reshape(n[::-1])  # float, 0 - 255
        width, unit, size = 1.0 / 200.0, 2.0, (48, 48)
        for dtype, scale, bpv in ((np.uint8, 1.0, 1), (np.uint16, 257.0, 2)):
            img = V.image(np.round(f * scale).astype(dtype), spacing=src.GetSpacing(),
                          origin=src.GetOrigin())
            cam = V.view_of(img, parallel=True)
            hi = 255.0 * scale
            tents = V.tents(width, unit=unit, low=0.0, high=hi)
            extent = max(img.GetBounds()[1::2])
            ramp = V.ramp(unit=extent / 4.0, low=0.0, high=hi, peak=0.5)  # trilinear_smooth_ramp's

            def go(prop, native=True):
                a, sc = V.render(img, prop, cam, size=size, setup=lambda m: (
                    exact_setup(m), m.SetSampleDistanceToOneVoxel(), m.SetNativeTextures(native)))
                return a, sc.mapper

            rows = []
            for name, prop, bound in (("tents 1/200", tents, 0.05), ("smooth ramp", ramp, 0.5)):
                ref = V.reference(img, prop, cam, size)
                self.assertGreater(ref[..., 3].max(), 0.04)
                a, m = go(prop)
                mx, rms = V.covered_errors(a, ref)
                b, m32 = go(prop, native=False)
                rms32 = V.covered_errors(b, ref)[1]
                rows.append("%s RMS %.3f max %.2f (R32F %.3f)" % (name, rms, mx, rms32))
                self.assertLessEqual(rms, bound, name)
                # the memory accounting: native size; the negative control, R32F, is 4 bytes
                self.assertEqual(m.GetTextureBytesPerVoxel(), bpv)
                self.assertEqual(m.GetTextureMemoryBytes(), bpv * 32 ** 3)
                self.assertEqual(m.GetFullTextureMemoryBytes(), bpv * 32 ** 3)
                self.assertEqual(m32.GetTextureMemoryBytes(), 4 * 32 ** 3)
                # the bound rejects a wrong image: the features moved by one tent width / the ramp
                # 10 % denser
                wrong = (V.tents(width, centres=(0.35 + width, 0.62 + width), unit=unit, low=0.0,
                                 high=hi) if prop is tents else
                         V.ramp(unit=extent / 4.4, low=0.0, high=hi, peak=0.5))
                w, _ = go(wrong)
                self.assertGreater(V.covered_errors(w, ref)[1], bound, name + " rejects")
            print("%s blobs 32^3, parallel, %d bytes per voxel: %s" % (
                dtype.__name__, bpv, "; ".join(rows)))


if __name__ == "__main__":
    unittest.main(verbosity=2)
