#!/usr/bin/env python3
"""The table modes of gum's projected tetrahedra (THESIS_PT, FAST_2D) with the table's nodes
placed where the transfer function changes (AdaptTableAxes, default on: every control point a
node, lengths even in optical depth): on a convex ball with one opacity tent of 1/200 of the
scalar range, float capture against gum's reference renderer; the bounds are the measured
errors with a margin, each shown to reject a wrong image (the uniform axes of before, the tent
5 % wider), and the mapper's table statistics (the estimated error against the exact integral)
reported and consistent."""
import unittest

import numpy as np

import pt_scenes as S

import gum

SIZE = (128, 128)
# the scenes were measured (and the bounds set) with tau = -ln(1 - o)/u, the denser of the two
# conventions, where a tent of peak 1 is optically thickest; both mapper and reference use it
TRANSMITTANCE = gum.gumPreIntegratedProjectedTetrahedraMapper.TRANSMITTANCE


def tent(grid, width=1.0 / 200, centre=0.55, unit=0.25, peak=1.0):
    """One opacity tent of full width `width` of the scalar range, height `peak`, at `centre`
    of the range; colour ramp over the range (the issue's scene: peak 1)."""
    lo, hi = grid.GetPointData().GetScalars().GetRange()
    c = lo + centre * (hi - lo)
    hw = 0.5 * width * (hi - lo)
    return S.volume_property(
        [(lo, 0.2, 0.4, 1.0), (0.5 * (lo + hi), 1.0, 0.9, 0.3), (hi, 1.0, 0.3, 0.1)],
        [(lo, 0.0), (c - hw, 0.0), (c, peak), (c + hw, 0.0), (hi, 0.0)], unit, linear=True)


# the scenes: the (peak opacity 1, i.e. 1 - 1e-6 after the clamp, unit distance 0.25:
# optically thick; EXACT itself is 1.56/255 RMS off there, on cell-edge pixels) and a
# translucent one (peak 0.9, unit distance 1)
SCENES = {"thick": dict(unit=0.25, peak=1.0), "translucent": dict(unit=1.0, peak=0.9)}
# measured on llvmpipe, RMS / max in 1/255 (new axes; uniform axes of before):
#   thick:       THESIS_PT 2.21 / 43.4 (3.57 / 68.9), FAST_2D 2.37 / 43.4 (3.59 / 69.2)
#   translucent: THESIS_PT 0.04 / 1   (0.93 / 24),   FAST_2D 0.04 / 1   (0.93 / 23)
# bounds with a margin, below the uniform axes' and the 5 % wider tent's RMS (translucent:
# 0.19 for both modes; thick, measured once: 2.71 and 2.87)
RMS_BOUND = {"thick": 2.6, "translucent": 0.15}
MAX_BOUND = {"thick": 50.0, "translucent": 3.0}


def covered(a, b):
    return (a[..., 3] > 0.0) | (b[..., 3] > 0.0)


def criterion(img, ref):
    """(RMS over covered pixels, largest channel error), in 1/255."""
    m = covered(img, ref)
    d = 255.0 * np.abs(img - ref)[m]
    return float(np.sqrt(np.mean(d ** 2))), float(d.max())


class TestTableAxes(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.ball = S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, 6000)
        cls.cam = S.camera()
        cls.refs = {}

    def ref(self, scene):
        if scene not in self.refs:
            self.refs[scene] = S.reference(self.ball, tent(self.ball, **SCENES[scene]), self.cam,
                                           SIZE, TRANSMITTANCE)
        return self.refs[scene]

    def render(self, mode, scene, adapt=True, width=1.0 / 200):
        prop = tent(self.ball, width=width, **SCENES[scene])
        sc = S.Scene(self.ball, prop, self.cam, SIZE, mode=mode)
        sc.mapper.SetAdaptTableAxes(adapt)
        sc.mapper.SetOpacityMapping(TRANSMITTANCE)
        img = sc.render()
        return img, sc.mapper

    def check(self, mode):
        for scene in SCENES:
            ref = self.ref(scene)
            rms_bound, max_bound = RMS_BOUND[scene], MAX_BOUND[scene]
            new, m = self.render(mode, scene)
            old, mo = self.render(mode, scene, adapt=False)
            rms, worst = criterion(new, ref)
            rms_old, worst_old = criterion(old, ref)
            # the wider tent on the cheaper translucent scene only (measured thick: RMS 2.71
            # THESIS_PT, 2.87 FAST_2D, both above the thick bound)
            rms_w, worst_w = float("inf"), float("inf")
            if scene == "translucent":
                wider, _ = self.render(mode, scene, width=1.05 / 200)
                rms_w, worst_w = criterion(wider, ref)
            print("%s, 1/200 tent on the ball, %s: RMS %.2f/255, max %.1f/255 (uniform axes: RMS "
                  "%.2f, max %.1f; tent 5 %% wider: RMS %.2f, max %.1f); table estimate max "
                  "%.1f/255, RMS %.2f/255" % (
                      m.GetModeAsString(), scene, rms, worst, rms_old, worst_old, rms_w, worst_w,
                      m.GetLastTableMaximumError(), m.GetLastTableRMSError()))
            self.assertGreater(ref[..., 3].max(), 0.1, "the tent is visible")
            self.assertLessEqual(rms, rms_bound)
            self.assertLessEqual(worst, max_bound)
            # the bounds reject the uniform axes of before and a tent 5 % wider
            self.assertGreater(rms_old, rms_bound, "the RMS bound must reject the uniform table")
            self.assertGreater(rms_w, rms_bound, "the RMS bound must reject a tent 5 % wider")
            # the statistics: estimated with the adapted axes, not without them
            self.assertGreater(m.GetLastTableMaximumError(), 0.0)
            self.assertLessEqual(m.GetLastTableRMSError(), m.GetLastTableMaximumError())
            self.assertEqual(mo.GetLastTableMaximumError(), -1.0)

    def test_thesis_pt_narrow_tent(self):
        self.check(1)

    def test_fast_2d_narrow_tent(self):
        self.check(2)

    def test_exact_has_no_table_estimate(self):
        img, m = self.render(0, "translucent")
        self.assertEqual(m.GetLastTableMaximumError(), -1.0)
        self.assertLess(criterion(img, self.ref("translucent"))[0], 0.05)


if __name__ == "__main__":
    unittest.main()
