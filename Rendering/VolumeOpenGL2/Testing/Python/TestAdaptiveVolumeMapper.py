#!/usr/bin/env python3
"""gumPreIntegratedVolumeMapper's TextureMode ADAPTIVE (thesis §5.3): the ray samples s through
an adaptive volume texture (index + packed textures, gumAdaptiveTextureLookup.glsl) instead of
the full R32F texture.

The image bound is derived from the data bound. The builder guarantees |s_A - s_F| <= delta at
every voxel outside empty blocks (AdaptiveMaxError <= AdaptiveErrorBound x range); on every
voxel cell both fields are trilinear (a fine cell lies inside one coarse cell), so the bound
holds at every point, in particular at the samples both modes take at the same positions, and
along each segment, where both take s linear between the samples. With the extinction tau(s)
Lipschitz in s with constant L_tau and the premultiplied emission g(s) = c(s) tau(s) with L_g,
over a ray of length l through the volume (at most the box's diagonal):
  alpha:  |e^-A - e^-B| <= |A - B| <= eps = delta L_tau l
  colour: |dC| <= int |dg| T + int g |dT| <= delta L_g l + (e^eps - 1) int g T
          <= delta L_g l + (e^eps - 1)          (int g T <= 1 for colours in [0, 1])
(early termination off; plus float noise). The constants come from the transfer function,
evaluated densely here."""
import math
import unittest

import numpy as np

import gum
import volume_scenes as V  # also puts Testing/Python on the path
from gum_test_grids import observe

NOISE = 2e-5  # float noise of a pixel's channel, well above what bound 0 shows (see below)


def half_empty(n=64):
    """A smooth compact bump in the x < 1/2 half (zero outside radius 0.4 of its centre),
    exactly 0 elsewhere: 80 % of the voxels are 0."""
    z, y, x = np.meshgrid(*(np.linspace(0.0, 1.0, n),) * 3, indexing="ij")
    r2 = ((x - 0.27) ** 2 + (y - 0.5) ** 2 + (z - 0.5) ** 2) / 0.4 ** 2
    s = np.where(r2 < 1.0, (1.0 - np.minimum(r2, 1.0)) ** 3, 0.0)
    s = s * (1.0 + 0.3 * np.sin(9.0 * y) * np.cos(7.0 * z))
    s[x > 0.5] = 0.0
    return V.image((s / s.max()).astype(np.float32))


def lipschitz(prop, lo, hi, mapping=0, n=200001):
    """(L_tau, L_g) of the transfer function over [lo, hi] (TRANSMITTANCE: tau = -ln(1 - o) / u),
    by dense sampling: the functions are piecewise smooth, their largest slope is attained."""
    s = np.linspace(lo, hi, n)
    otf = prop.GetScalarOpacity()
    ctf = prop.GetRGBTransferFunction()
    u = prop.GetScalarOpacityUnitDistance()
    o = np.array([otf.GetValue(v) for v in s])
    c = np.array([ctf.GetColor(v) for v in s])
    o = np.minimum(o, 1.0 - 1e-12)
    tau = -np.log1p(-o) / u if mapping == 0 else o / u
    g = c * tau[:, None]
    ds = s[1] - s[0]
    lt = float(np.abs(np.diff(tau)).max() / ds)
    lg = float(np.abs(np.diff(g, axis=0)).max() / ds)
    return lt, lg


def image_bound(delta, prop, img):
    """The derived bound (module docstring) on |ADAPTIVE - FULL| per pixel and channel."""
    lo, hi = img.GetPointData().GetScalars().GetRange()
    lt, lg = lipschitz(prop, lo, hi)
    b = img.GetBounds()
    length = math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
    eps = delta * lt * length
    return max(eps, delta * lg * length + math.expm1(eps)) + NOISE


def render(img, prop, cam, size=(96, 96), adaptive=True, bound=0.01, setup=None, skipping=True):
    def s(m):
        m.SetEarlyTerminationOpacity(1.0)
        m.SetTextureMode(m.ADAPTIVE if adaptive else m.FULL)
        m.SetAdaptiveErrorBound(bound)
        if setup:
            setup(m)
    return V.render(img, prop, cam, size=size, setup=s, skipping=skipping)


def empty_zero(m):
    m.UseAdaptiveEmptyRangeOn()
    m.SetAdaptiveEmptyRange(0.0, 0.0)


class TestAdaptiveVolume(unittest.TestCase):
    def check_within_bound(self, name, img, prop, cam, bound, stated, coarse, denser,
                           setup=None, native=True):
        """ADAPTIVE at `bound` against FULL: within the derived image bound (a guarantee, far
        above what is reached) and within `stated`, the image bound this scene is held to
        (measured, with a margin); a FULL image of a `denser` transfer function exceeds the
        derived bound and ADAPTIVE at the `coarse` bound exceeds the stated one."""
        if not native:
            # R32F texels: llvmpipe filters R8 texels to 8 bits (half a data unit), which the
            # derived bound (exact filtering) does not include
            user = setup
            setup = lambda m: ((user(m) if user else None), m.NativeTexturesOff())
        full, sf = render(img, prop, cam, adaptive=False, setup=setup)
        ada, sa = render(img, prop, cam, bound=bound, setup=setup)
        m = sa.mapper
        delta = max(m.GetAdaptiveMaxError(), m.GetAdaptiveEmptyError())
        lo, hi = img.GetPointData().GetScalars().GetRange()
        self.assertLessEqual(m.GetAdaptiveMaxError(), bound * (hi - lo) * (1 + 1e-6))
        self.assertAlmostEqual(m.GetAdaptiveAbsoluteBound(), bound * (hi - lo), places=6)
        derived = image_bound(delta, prop, img)
        d = np.abs(ada - full)
        diff, rms = float(d.max()), float(np.sqrt(np.mean(d * d)))
        ratio = m.GetTextureMemoryBytes() / m.GetFullTextureMemoryBytes()
        print("%s, bound %g: data error %.4g (bound %.4g), image max diff %.3f/255 (RMS %.3f) "
              "<= stated %.2f/255 <= derived %.1f/255; memory %.0f of %.0f bytes (%.1f %%), "
              "%d empty blocks" % (
                  name, bound, m.GetAdaptiveMaxError(), m.GetAdaptiveAbsoluteBound(), 255 * diff,
                  255 * rms, 255 * stated, 255 * derived, m.GetTextureMemoryBytes(),
                  m.GetFullTextureMemoryBytes(), 100 * ratio, m.GetAdaptiveEmptyBlocks()))
        self.assertGreater(full[..., 3].max(), 0.1)
        self.assertLessEqual(diff, derived)
        self.assertLessEqual(diff, stated)
        self.assertEqual(sf.mapper.GetTextureMemoryBytes(), sf.mapper.GetFullTextureMemoryBytes())
        # negative controls: each bound rejects a wrong image
        wrong, _ = render(img, denser, cam, adaptive=False, setup=setup)
        wdiff = float(np.abs(wrong - full).max())
        worse, _ = render(img, prop, cam, bound=coarse, setup=setup)
        cdiff = float(np.abs(worse - full).max())
        print("%s: a denser transfer function %.1f/255 > derived %.1f/255; bound %g %.2f/255 > "
              "stated %.2f/255" % (name, 255 * wdiff, 255 * derived, coarse, 255 * cdiff,
                                   255 * stated))
        self.assertGreater(wdiff, derived, "the derived bound rejects a wrong image")
        self.assertGreater(cdiff, stated, "the stated bound rejects a coarser texture")
        return ratio, m

    def test_half_empty_within_bound(self):
        img = half_empty()
        prop = V.ramp(unit=0.3, low=0.0, high=1.0, peak=0.6)
        cam = V.view_of(img, parallel=True)
        # measured (llvmpipe, 96^2): max 0.89/255, RMS 0.14 (block size 9, empty range [0, 0])
        ratio, m = self.check_within_bound(
            "half-empty 64^3", img, prop, cam, 0.01, 1.5 / 255, 0.05,
            V.ramp(unit=0.1, low=0.0, high=1.0, peak=0.9), setup=empty_zero)
        # the size target: <= 25 % of the full texture at 1 % L-infinity
        self.assertLessEqual(ratio, 0.25)
        self.assertGreater(m.GetAdaptiveEmptyBlocks(), 0)

    def test_frog_within_bound(self):
        img = V.frog()
        lo, hi = img.GetPointData().GetScalars().GetRange()
        size = max(img.GetBounds()[1::2])
        prop = V.ramp(unit=size / 4.0, low=lo, high=hi, peak=0.5)
        cam = V.view_of(img, parallel=False)
        # uint8 labels: at 1 % (0.29 of a label step) only constant blocks coarsen, the faces
        # of the others take interpolated values (error 0.11); block size 9. Measured: max
        # 0.03/255; the adaptive texture is larger than the full one here (labels, R32F texels)
        ratio, m = self.check_within_bound(
            "frog 64^3", img, prop, cam, 0.01, 1.5 / 255, 0.1,
            V.ramp(unit=size / 12.0, low=lo, high=hi, peak=0.9),
            setup=lambda m: (empty_zero(m), m.SetAdaptiveBlockSize(9)), native=False)
        self.assertGreater(m.GetAdaptiveMaxError(), 0.05, "not trivially exact")

    def test_bound_zero_is_full(self):
        # bound 0: every block that is not constant at full resolution, texels the voxels
        # themselves; the images differ by the trilinear filters' rounding only, for both
        # lookups (the hardware's filter, default, and eight fetches, the CPU mirror's)
        img = half_empty(48)
        prop = V.tents(0.05, centres=(0.3, 0.6), unit=0.1)
        cam = V.view_of(img, parallel=False)
        full, _ = render(img, prop, cam, adaptive=False)
        self.assertGreater(full[..., 3].max(), 0.05)
        for filtered in (True, False):
            msgs = []
            ada, sa = render(img, prop, cam, bound=0.0, setup=lambda m: (
                msgs.append(observe(m)), m.SetAdaptiveHardwareFiltering(filtered)))
            self.assertEqual((msgs[0].errors, msgs[0].warnings), ([], []))
            diff = float(np.abs(ada - full).max())
            print("bound 0, %s: max error %.3g, image max diff %.3g (%.4f/255)" % (
                "hardware filter" if filtered else "8 fetches", sa.mapper.GetAdaptiveMaxError(),
                diff, 255 * diff))
            # the float lookup's rounding only (and no warning that it did not settle below 0)
            self.assertLessEqual(sa.mapper.GetAdaptiveMaxError(), 1e-6)
            self.assertLessEqual(diff, NOISE)
        # the bound rejects a wrong image: the 1 % texture
        ada, _ = render(img, prop, cam, bound=0.01)
        self.assertGreater(float(np.abs(ada - full).max()), NOISE)

    def test_rebuilt_only_when_data_or_bound_change(self):
        img = half_empty(32)
        prop = V.ramp(unit=0.3)
        _, sc = render(img, prop, V.camera(distance=3.0))
        m = sc.mapper
        counts = lambda: (m.GetNumberOfAdaptiveBuilds(), m.GetNumberOfTextureUploads())
        self.assertEqual(counts(), (1, 1))
        sc.renderer.GetActiveCamera().Azimuth(25.0)
        sc.render()
        prop.GetScalarOpacity().AddPoint(0.5, 0.2)  # the transfer function: no rebuild
        sc.render()
        m.SetEmptySpaceSkipping(False)
        sc.render()
        self.assertEqual(counts(), (1, 1))
        m.SetAdaptiveErrorBound(0.05)
        sc.render()
        self.assertEqual(counts(), (2, 2))
        img.GetPointData().GetScalars().Modified()
        sc.render()
        self.assertEqual(counts(), (3, 3))
        m.SetTextureModeToFull()  # back to FULL: uploaded, nothing built
        sc.render()
        self.assertEqual(counts(), (3, 4))
        self.assertEqual(m.GetTextureMemoryBytes(), 4 * 32 ** 3)
        # emptiness from the transfer function: its zero intervals rebuild the texture
        m.SetTextureModeToAdaptive()
        m.AdaptiveEmptyFromTransferFunctionOn()
        sc.render()
        self.assertEqual(m.GetNumberOfAdaptiveBuilds(), 4)
        prop.GetScalarOpacity().RemovePoint(0.0)
        prop.GetScalarOpacity().AddPoint(0.0, 0.0)  # the same function again
        sc.render()
        self.assertEqual(m.GetNumberOfAdaptiveBuilds(), 4)
        prop.GetScalarOpacity().AddPoint(0.1, 0.0)  # zero up to 0.1: new intervals
        sc.render()
        self.assertEqual(m.GetNumberOfAdaptiveBuilds(), 5)

    def test_skipping_uses_the_adaptive_blocks(self):
        img = half_empty(64)
        prop = V.tents(0.1, centres=(0.4, 0.7), unit=0.1)
        cam = V.view_of(img, parallel=False)
        on, s_on = render(img, prop, cam, setup=lambda m: m.SetAdaptiveBlockSize(9))
        off, s_off = render(img, prop, cam, skipping=False,
                            setup=lambda m: m.SetAdaptiveBlockSize(9))
        m = s_on.mapper
        diff = float(np.abs(on - off).max())
        print("ADAPTIVE skipping: %d blocks (8^3), %d transparent, %d skips, %d vs %d samples, "
              "max diff %.2g" % (m.GetNumberOfBlocks(), m.GetLastTransparentBlocks(),
                                 m.GetLastBlockSkips(), m.GetLastSamples(),
                                 s_off.mapper.GetLastSamples(), diff))
        self.assertEqual(m.GetLastAdaptiveBlockSize(), 9)
        self.assertEqual(m.GetNumberOfBlocks(), 8 ** 3)  # the index grid: 63 cells / 8
        self.assertGreater(m.GetLastBlockSkips(), 0)
        self.assertLess(m.GetLastSamples(), 0.8 * s_off.mapper.GetLastSamples())
        self.assertLessEqual(diff, 1e-5)
        self.assertGreater(on[..., 3].max(), 0.01)

    def test_empty_range(self):
        img = half_empty(64)
        prop = V.ramp(unit=0.3)
        cam = V.view_of(img, parallel=True)
        plain, sp = render(img, prop, cam)
        empty, se = render(img, prop, cam, setup=lambda m: (
            m.UseAdaptiveEmptyRangeOn(), m.SetAdaptiveEmptyRange(0.0, 0.0)))
        a, b = sp.mapper, se.mapper
        print("empty range [0, 0]: %d empty blocks, %.0f bytes (without: %d, %.0f bytes)" % (
            b.GetAdaptiveEmptyBlocks(), b.GetTextureMemoryBytes(), a.GetAdaptiveEmptyBlocks(),
            a.GetTextureMemoryBytes()))
        self.assertGreater(b.GetAdaptiveEmptyBlocks(), 0)
        self.assertEqual(a.GetAdaptiveEmptyBlocks(), 0)
        self.assertLess(b.GetTextureMemoryBytes(), a.GetTextureMemoryBytes())
        self.assertEqual(b.GetAdaptiveEmptyError(), 0.0)
        self.assertLessEqual(float(np.abs(plain - empty).max()),
                             2 * image_bound(a.GetAdaptiveMaxError(), prop, img))

    def fallback(self, img, prop, cam, setup):
        """FULL under a limit (setup): the image, the messages, the mapper."""
        msgs = []
        a, sc = render(img, prop, cam, adaptive=False, setup=lambda m: (
            msgs.append(observe(m)), empty_zero(m), setup(m)))
        return a, msgs[0], sc.mapper

    def test_full_falls_back_to_adaptive(self):
        # TextureMode FULL with a volume over the texture limits (issue 18's bad input "a texture
        # larger than the GPU allows"): drawn adaptively, lossless (bound 0) where that fits,
        # with one message and no warning; else at AdaptiveErrorBound with one warning
        prop = V.ramp(unit=0.3)
        nbytes = 4 * 64 ** 3
        # a small bump in a constant volume: its lossless texture is small (constant blocks at
        # the coarsest level); the half-empty volume's is larger than FULL's (replicated faces)
        z, y, x = np.meshgrid(*(np.linspace(0.0, 1.0, 64),) * 3, indexing="ij")
        r2 = ((x - 0.3) ** 2 + (y - 0.3) ** 2 + (z - 0.3) ** 2) / 0.2 ** 2
        sparse = V.image(np.where(r2 < 1.0, (1.0 - np.minimum(r2, 1.0)) ** 2, 0.0).astype(
            np.float32))
        cases = (("sparse, bytes 60 %", sparse, lambda m: m.SetMaximumTextureBytes(0.6 * nbytes), 1),
                 ("sparse, 48 per dimension", sparse, lambda m: m.SetMaximumTextureSize(48), 1),
                 ("half-empty, bytes 60 %", half_empty(64),
                  lambda m: m.SetMaximumTextureBytes(0.6 * nbytes), 2),
                 ("half-empty, 48 per dimension", half_empty(64),
                  lambda m: m.SetMaximumTextureSize(48), 2))
        for name, img, setup, step in cases:
            cam = V.view_of(img, parallel=True)
            full, sf = render(img, prop, cam, adaptive=False)
            self.assertEqual(sf.mapper.GetLastTextureFallback(), sf.mapper.NO_FALLBACK)
            self.assertGreater(full[..., 3].max(), 0.05)
            a, msgs, m = self.fallback(img, prop, cam, setup)
            diff = float(np.abs(a - full).max())
            print("FULL under %s: fallback %d, %s, %.0f bytes (%.1f %% of FULL's), max diff "
                  "%.4f/255; %r" % (name, m.GetLastTextureFallback(),
                                     m.GetAdaptivePackedDimensions(), m.GetTextureMemoryBytes(),
                                     100 * m.GetTextureMemoryBytes() / nbytes, 255 * diff,
                                     m.GetTextureFallbackMessage()))
            self.assertEqual(msgs.errors, [])
            self.assertEqual(m.GetLastTextureFallback(), step, name)
            self.assertEqual(m.GetLastTextureMode(), m.ADAPTIVE)
            self.assertEqual(m.GetTextureMode(), m.FULL, "the user's mode is kept")
            self.assertIn("too large for one 3D texture", m.GetTextureFallbackMessage())
            if step == 1:
                # lossless: FULL's image up to float rounding, no warning
                self.assertEqual(msgs.warnings, [])
                self.assertIn("lossless", m.GetTextureFallbackMessage())
                self.assertLessEqual(diff, NOISE)
            else:
                self.assertEqual(len(msgs.warnings), 1, msgs.warnings)
                self.assertIn("may differ from FULL's", msgs.warnings[0])
                # at 1 %: within the bound half_empty_within_bound states; the lossless bound
                # rejects it (the two cases are told apart)
                self.assertLessEqual(diff, 1.5 / 255)
                self.assertGreater(diff, NOISE)
            self.assertLessEqual(max(m.GetAdaptivePackedDimensions()),
                                 m.GetMaximumTextureSize() or 1 << 30)
            if m.GetMaximumTextureBytes() > 0:
                self.assertLessEqual(m.GetTextureMemoryBytes(), m.GetMaximumTextureBytes())
        # decided once: another frame builds nothing and warns no more; lifted, FULL again
        img = half_empty(64)
        cam = V.view_of(img, parallel=True)
        m = V.mapper()
        m.SetEarlyTerminationOpacity(1.0)
        m.SetMaximumTextureSize(48)
        msgs = observe(m)
        sc = V.Scene(img, prop, cam, size=(96, 96), mapper=m)
        sc.render()
        builds = m.GetNumberOfAdaptiveBuilds()
        sc.renderer.GetActiveCamera().Azimuth(10.0)
        sc.render()
        self.assertEqual(m.GetNumberOfAdaptiveBuilds(), builds)
        self.assertEqual(len(msgs.warnings), 1)
        # the limit lifted: FULL again, no fallback
        m.SetMaximumTextureSize(0)
        sc.render()
        self.assertEqual(m.GetLastTextureFallback(), m.NO_FALLBACK)
        self.assertEqual(m.GetLastTextureMode(), m.FULL)
        self.assertEqual(m.GetTextureMemoryBytes(), nbytes)

    def test_full_falls_back_after_out_of_memory(self):
        # FULL's upload refused by the GPU (GL_OUT_OF_MEMORY, simulated by
        # SimulatedGPUMemoryBytes): the same frame falls back below the refused size, with the
        # fallback's one warning and no error; with the fallback off, the error
        img = half_empty(64)
        prop = V.ramp(unit=0.3)
        cam = V.view_of(img, parallel=True)
        full, _ = render(img, prop, cam, adaptive=False)
        gpu = 0.6 * 4 * 64 ** 3
        a, msgs, m = self.fallback(img, prop, cam, lambda m: m.SetSimulatedGPUMemoryBytes(gpu))
        diff = float(np.abs(a - full).max())
        print("FULL refused by the GPU (%.0f bytes): fallback %d, %.0f bytes, max diff %.3f/255; "
              "%r" % (gpu, m.GetLastTextureFallback(), m.GetTextureMemoryBytes(), 255 * diff,
                      m.GetTextureFallbackMessage()))
        self.assertEqual(msgs.errors, [])
        self.assertEqual(m.GetLastTextureFallback(), m.BOUNDED_ADAPTIVE)
        self.assertIn("the GPU could not hold FULL's texture", m.GetTextureFallbackMessage())
        self.assertEqual(len(msgs.warnings), 1)
        self.assertLessEqual(m.GetTextureMemoryBytes(), gpu)
        self.assertLessEqual(diff, 1.5 / 255)
        # negative control: without the fallback the refusal is an error and nothing is drawn
        a, msgs, m = self.fallback(img, prop, cam, lambda m: (
            m.SetSimulatedGPUMemoryBytes(gpu), m.AutomaticAdaptiveFallbackOff()))
        self.assertIsNone(a)
        self.assertTrue(any("the GPU could not hold the volume's textures" in e
                            for e in msgs.errors), msgs.errors)

    def test_volume_too_large_for_full(self):
        # 64^3 points under a texture limit of 48 with the fallback off: FULL refuses; ADAPTIVE's
        # packed texture (35 x 35 x 45 texels at 1 %) fits and draws FULL's image within the
        # stated bound
        img = half_empty(64)
        prop = V.ramp(unit=0.3)
        cam = V.view_of(img, parallel=True)
        full, _ = render(img, prop, cam, adaptive=False)
        results = {}
        for adaptive, limit in ((False, 48), (True, 48), (True, 40)):
            msgs = []
            img_, sc = render(img, prop, cam, adaptive=adaptive, setup=lambda m: (
                msgs.append(observe(m)), empty_zero(m), m.SetMaximumTextureSize(limit),
                m.AutomaticAdaptiveFallbackOff()))
            results[(adaptive, limit)] = (img_, msgs[0].errors, sc.mapper)
        self.assertIsNone(results[(False, 48)][0])
        self.assertTrue(any("too large for one 3D texture" in e for e in results[(False, 48)][1]))
        ada, errors, m = results[(True, 48)]
        self.assertEqual(errors, [])
        self.assertLessEqual(max(m.GetAdaptivePackedDimensions()), 48)
        diff = float(np.abs(ada - full).max())
        print("limit 48: FULL refused, ADAPTIVE packed %s, max diff %.3f/255" % (
            m.GetAdaptivePackedDimensions(), 255 * diff))
        self.assertLessEqual(diff, 1.5 / 255)
        # a limit below the packed texture: refused too (the check can fail)
        self.assertIsNone(results[(True, 40)][0])
        self.assertTrue(any("ADAPTIVE: the packed texture" in e for e in results[(True, 40)][1]))

    def test_native_texels(self):
        # NativeTextures: a uint16 volume keeps 2-byte texels in the packed texture too (rounded
        # to integers; the bound is checked with the rounded texels) and stays within the derived
        # bound of FULL's (R16) image; R16's filter interpolates in float (llvmpipe, GPUs)
        src = half_empty()
        v = src.GetPointData().GetScalars()
        from vtkmodules.util.numpy_support import vtk_to_numpy
        n = src.GetDimensions()
        vals = np.round(vtk_to_numpy(v).reshape(n[::-1]) * 65535.0).astype(np.uint16)
        img = V.image(vals)
        prop = V.ramp(unit=0.3, low=0.0, high=65535.0, peak=0.6)
        cam = V.view_of(img, parallel=True)
        ratio, m = self.check_within_bound(
            "half-empty 64^3 uint16", img, prop, cam, 0.01, 1.5 / 255, 0.05,
            V.ramp(unit=0.1, low=0.0, high=65535.0, peak=0.9), setup=empty_zero)
        self.assertEqual(m.GetTextureBytesPerVoxel(), 2)
        self.assertEqual(m.GetFullTextureMemoryBytes(), 2 * 64 ** 3)
        packed = m.GetAdaptivePackedDimensions()
        index = 16 * m.GetNumberOfBlocks()
        self.assertEqual(m.GetTextureMemoryBytes(), 2 * packed[0] * packed[1] * packed[2] + index)
        self.assertLessEqual(ratio, 0.25)
        # negative control: R32F texels (NativeTextures off) count 4 bytes
        _, so = render(img, prop, cam, setup=lambda m: (empty_zero(m), m.NativeTexturesOff()))
        self.assertEqual(so.mapper.GetTextureBytesPerVoxel(), 4)
        self.assertGreater(so.mapper.GetTextureMemoryBytes(), 1.5 * m.GetTextureMemoryBytes())


class TestAdaptiveVolumeBadInput(unittest.TestCase):
    def bad(self, setup, img=None):
        img = half_empty(16) if img is None else img
        m = V.mapper()
        m.SetTextureModeToAdaptive()
        setup(m)
        msgs = observe(m)
        sc = V.Scene(img, V.ramp(unit=0.3), V.camera(distance=3.0), size=(32, 32), mapper=m)
        sc.render()
        return msgs, sc

    def assertRefused(self, msgs, sc, text):
        self.assertTrue(any(text in e for e in msgs.errors), "%r not in %r" % (text, msgs.errors))
        self.assertIsNone(sc.captured(), "nothing drawn")

    def test_good_input_is_silent(self):
        msgs, sc = self.bad(lambda m: None)
        self.assertEqual((msgs.errors, msgs.warnings), ([], []))
        self.assertGreater(sc.captured()[..., 3].max(), 0.05)

    def test_negative_bound(self):
        msgs, sc = self.bad(lambda m: m.SetAdaptiveErrorBound(-0.01))
        self.assertRefused(msgs, sc, "AdaptiveErrorBound must be a finite fraction >= 0")
        # corrected, the same mapper draws
        sc.mapper.SetAdaptiveErrorBound(0.01)
        sc.render()
        self.assertGreater(sc.captured()[..., 3].max(), 0.05)

    def test_nan_bound(self):
        msgs, sc = self.bad(lambda m: m.SetAdaptiveErrorBound(math.nan))
        self.assertRefused(msgs, sc, "AdaptiveErrorBound must be a finite fraction >= 0")
        msgs, sc = self.bad(lambda m: m.SetAdaptiveErrorBound(math.inf))
        self.assertRefused(msgs, sc, "AdaptiveErrorBound must be a finite fraction >= 0")

    def test_nan_voxels(self):
        v = np.zeros((16, 16, 16), np.float32)
        v[4:12, 4:12, 4:12] = 0.7
        v[8, 8, 8] = math.nan
        msgs, sc = self.bad(lambda m: None, img=V.image(v))
        self.assertRefused(msgs, sc, "1 voxels are NaN or Inf")
        self.assertTrue(any("TextureMode FULL" in e for e in msgs.errors))

    def test_bad_block_size(self):
        msgs, sc = self.bad(lambda m: m.SetAdaptiveBlockSize(10))
        self.assertRefused(msgs, sc, "is not 2^k + 1")

    def test_nothing_fits(self):
        # FULL over the limit and its adaptive textures too (lossless and at 1 %): one clear
        # error, nothing drawn; with the fallback off the error at once
        img = half_empty(64)
        for setup, texts in (
                (lambda m: (m.SetTextureModeToFull(), m.SetMaximumTextureBytes(0.05 * 4 * 64 ** 3)),
                 ("too large for one 3D texture", "and so is its adaptive texture",
                  "raise AdaptiveErrorBound")),
                (lambda m: (m.SetTextureModeToFull(), m.SetMaximumTextureSize(16)),
                 ("the limit is 16 per dimension", "and so is its adaptive texture")),
                (lambda m: (m.SetTextureModeToFull(), m.AutomaticAdaptiveFallbackOff(),
                            m.SetMaximumTextureBytes(0.5 * 4 * 64 ** 3)),
                 ("FULL: the volume's texture (1 MiB) exceeds MaximumTextureBytes",))):
            msgs, sc = self.bad(setup, img=img)
            print(msgs.errors)
            self.assertEqual(len(msgs.errors), 1, msgs.errors)
            for t in texts:
                self.assertRefused(msgs, sc, t)
            self.assertEqual(msgs.warnings, [])
        # the check can fail: within the limit the same mapper draws
        sc.mapper.SetMaximumTextureBytes(0)
        sc.render()
        self.assertGreater(sc.captured()[..., 3].max(), 0.05)

    def test_bad_empty_range(self):
        msgs, sc = self.bad(lambda m: (m.UseAdaptiveEmptyRangeOn(),
                                       m.SetAdaptiveEmptyRange(1.0, 0.0)))
        self.assertRefused(msgs, sc, "needs lo <= hi")


if __name__ == "__main__":
    unittest.main()
