#!/usr/bin/env python3
"""EXACT mode of gumPreIntegratedProjectedTetrahedraMapper on narrow transfer-function features
(issue 13): each fragment's segment is cut at the transfer function's control points and
isovalues and integrated in closed form, so the float image it composites is exact for any
feature width. Measured against gum's reference renderer (float images, exact integration):

  over the covered pixels (either image's alpha > 1e-6), RMS <= 0.5/255 and max <= 4/255 over
  all channels; pixels above 4/255 (cell edges where the rasteriser and the reference's walker
  give a pixel to different faces) may be left out of the max only if they are counted and fewer
  than 0.1 % of the covered pixels.

Scenes: an opacity tent of full width 1/200, 1/1000 and 1/10000 of the scalar range (the unit
distance scaled with the width, so that the thin shell is seen: optical depth about 1 across
it), on the convex sphere-distance cube, the non-convex heat sink and the cube with no point
shared between cells, both projections; optically thick cells (opacity 0.9 to 0.99 per unit
distance of 1/25 of the mesh); the three-tetrahedron cycle with high opacity. Each bound is
shown to reject a wrong image: THESIS_PT's table, the tent 5 % wider, the camera turned 1 degree.
Also: isovalues split the segment exactly (an isosurface of opacity 0 changes nothing), and bad
input (NaN control points, a unit distance <= 0, a scalar range of zero width, 5000 control
points and more than the shader's bound), each with its message and a defined image.

The tents peak at opacity 0.95; with the TRANSMITTANCE mapping, peaks of 0.999 and 1 (the tent's
top a logarithmic spike of tau = -ln(1 - o) / u) are held to the same bounds, and the bounds are
shown to see the spike (the tent cut at 0.99 fails them)."""
import math
import os
import sys
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import pt_scenes as S  # noqa: E402  (also puts Testing/Python on the path)
from TestUnsharedPoints import unshared  # noqa: E402
from gum_test_grids import observe  # noqa: E402

import gum  # noqa: E402

M = gum.gumPreIntegratedProjectedTetrahedraMapper
SIZE = (128, 128)
CELLS = 3000
RMS_BOUND, MAX_BOUND, EDGE_FRACTION = 0.5, 4.0, 0.001
_meshes = {}


def mesh(kind):
    if kind not in _meshes:
        if kind == "UNSHARED":
            _meshes[kind] = unshared(mesh("SPHERE_DISTANCE"))
        elif kind == "COARSE":
            _meshes[kind] = S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, 300)
        else:
            _meshes[kind] = S.mesh(getattr(gum.gumMeshSource, kind), CELLS)
    return _meshes[kind]


def size_of(grid):
    b = grid.GetBounds()
    return max(b[1] - b[0], b[3] - b[2], b[5] - b[4])


def tent(grid, width, height=0.95, centre=0.5, widen=1.0):
    """One opacity tent of full width `width` of the scalar range (times `widen`), peak
    `height`, at `centre` of the range; colour ramps blue - yellow - red over the range. The
    unit distance is width x the mesh size: the shell is about one optical depth thick."""
    lo, hi = grid.GetPointData().GetScalars().GetRange()
    c, hw = lo + centre * (hi - lo), 0.5 * width * widen * (hi - lo)
    return S.volume_property([(lo, 0.2, 0.4, 1.0), (c, 1.0, 0.9, 0.3), (hi, 1.0, 0.3, 0.1)],
                             [(lo, 0.0), (c - hw, 0.0), (c, height), (c + hw, 0.0), (hi, 0.0)],
                             width * size_of(grid), linear=True)


def ramp(grid, low, high, unit_fraction):
    """Opacity from `low` to `high` over the scalar range, unit distance a fraction of the mesh."""
    lo, hi = grid.GetPointData().GetScalars().GetRange()
    return S.volume_property(
        [(lo, 0.1, 0.3, 1.0), (0.5 * (lo + hi), 0.9, 0.9, 0.2), (hi, 1.0, 0.2, 0.1)],
        [(lo, low), (hi, high)], unit_fraction * size_of(grid), linear=True)


def view(grid, parallel, azimuth=30.0):
    b = grid.GetBounds()
    c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    r = size_of(grid)
    return S.camera(parallel=parallel, focal=c, distance=3 * r, scale=0.6 * r, azimuth=azimuth)


def criterion(img, ref):
    """(RMS, max over the pixels kept, pixels left out (above 4/255), covered pixels, mean alpha
    of the covered pixels), errors in 1/255."""
    covered = (ref[..., 3] > 1e-6) | (img[..., 3] > 1e-6)
    n = int(covered.sum())
    if n == 0:
        return 0.0, 0.0, 0, 0, 0.0
    d = 255.0 * np.abs(img - ref)
    per_pixel = d.max(axis=2)[covered]
    left_out = int((per_pixel > MAX_BOUND).sum())
    kept = per_pixel[per_pixel <= MAX_BOUND] if left_out <= EDGE_FRACTION * n else per_pixel
    return (math.sqrt((d[covered] ** 2).mean()), float(kept.max()) if kept.size else 0.0,
            left_out, n, float(ref[..., 3][covered].mean()))


def failed_bounds(img, ref):
    """The bounds an image breaks: a subset of {"RMS", "max"}."""
    rms, worst, left_out, n, _ = criterion(img, ref)
    broken = set()
    if rms > RMS_BOUND:
        broken.add("RMS")
    if worst > MAX_BOUND or left_out > EDGE_FRACTION * n:
        broken.add("max")
    return broken


def render(grid, prop, cam, mode=M.EXACT, setup=None):
    sc = S.Scene(grid, prop, cam, SIZE, mode=mode)
    if setup:
        setup(sc.mapper)
    return sc.render(), sc


class TestNarrow(unittest.TestCase):
    def check(self, kind, prop_of, parallel, what, mapping=None):
        grid = mesh(kind)
        prop = prop_of(grid)
        cam = view(grid, parallel)
        setup = (lambda m: m.SetOpacityMapping(mapping)) if mapping is not None else None
        img, sc = render(grid, prop, cam, setup=setup)
        ref = S.reference(grid, prop, cam, SIZE, mapping)
        rms, worst, left_out, n, alpha = criterion(img, ref)
        report = ("%s, %s, %s: RMS %.4f/255, max %.3f/255, %d of %d covered pixels above 4/255"
                  " (left out), mean alpha %.3f, %d control points" % (
                      kind, what, "orthographic" if parallel else "perspective", rms, worst,
                      left_out, n, alpha, sc.mapper.GetLastNumberOfControlPoints()))
        print(report)
        self.assertGreater(n, 0.05 * SIZE[0] * SIZE[1], "the scene covers too few pixels")
        self.assertGreater(alpha, 0.02, "the feature is not seen: " + report)
        self.assertEqual(failed_bounds(img, ref), set(), report)
        self.assertFalse(np.isnan(img).any())
        self.assertEqual(sc.mapper.GetNumberOfTableBuilds(), 1)
        return img, ref

    def tents(self, kind, width):
        for parallel in (True, False):
            self.check(kind, lambda g: tent(g, width), parallel, "tent 1/%d" % round(1 / width))

    def test_tent_1_200(self):
        self.tents("SPHERE_DISTANCE", 1 / 200)

    def test_tent_1_1000(self):
        self.tents("SPHERE_DISTANCE", 1 / 1000)

    def test_tent_1_10000(self):
        self.tents("SPHERE_DISTANCE", 1 / 10000)

    def test_non_convex(self):
        self.tents("HEAT_SINK", 1 / 1000)

    def test_unshared_points(self):
        self.tents("UNSHARED", 1 / 1000)

    def test_thick_cells(self):
        # 300 cells, opacity 0.9 to 0.99 per 1/25 of the mesh: a cell is several depths thick
        for parallel in (True, False):
            self.check("COARSE", lambda g: ramp(g, 0.9, 0.99, 1 / 25), parallel, "thick cells")

    def test_three_tet_cycle(self):
        for parallel in (True, False):
            self.check("THREE_TET_CYCLE", lambda g: ramp(g, 0.6, 0.99, 1 / 4), parallel,
                       "high opacity")

    def transmittance_near_one(self, peak, cases):
        # TRANSMITTANCE with the tent's peak within 1e-3 of 1: tau = -ln(1 - o) / u is a
        # logarithmic spike at the top (o = 1 is clamped to 1 - 1e-6, tau u = 13.8), which the
        # conversion follows with points down to 2^-14 of the interval (about 1.5e-7 of the
        # range for the 1/200 tent: one or two float ulps of the scalar). Returns the images.
        return [self.check("SPHERE_DISTANCE", lambda g: tent(g, width, height=peak), parallel,
                           "tent 1/%d, peak %g, TRANSMITTANCE" % (round(1 / width), peak),
                           M.TRANSMITTANCE) for width, parallel in cases]

    def test_transmittance_peak_0_999(self):
        self.transmittance_near_one(0.999, ((1 / 200, True), (1 / 200, False)))

    def test_transmittance_peak_1(self):
        (_, ref), _ = self.transmittance_near_one(1.0, ((1 / 200, True), (1 / 20, True)))
        # the bounds see the spike: the tent cut at 0.99 (what a renderer that loses the top of
        # the spike would draw; its exact image) fails against the peak-1 one (measured RMS 3.4,
        # max 5.8)
        grid = mesh("SPHERE_DISTANCE")
        cut = S.reference(grid, tent(grid, 1 / 200, height=0.99), view(grid, True), SIZE,
                          M.TRANSMITTANCE)
        rms, worst, left_out, n, _ = criterion(cut, ref)
        print("peak 0.99 against the peak-1 reference: RMS %.3f/255, max %.2f/255" % (rms, worst))
        self.assertEqual(failed_bounds(cut, ref), {"RMS", "max"})

    def test_bounds_reject_wrong_images(self):
        grid = mesh("SPHERE_DISTANCE")
        width = 1 / 1000
        prop = tent(grid, width)
        cam = view(grid, True)
        ref = S.reference(grid, prop, cam, SIZE)
        exact, _ = render(grid, prop, cam)
        self.assertEqual(failed_bounds(exact, ref), set())
        # THESIS_PT with the uniform 3D table (128 x 128 x 64, AdaptTableAxes off: the table
        # EXACT used before) cannot hold the tent; with the adapted axes (the default) it has a
        # node on every control point and comes within the bounds here (RMS 0.25, max 1.9)
        thesis, _ = render(grid, prop, cam, mode=M.THESIS_PT,
                           setup=lambda m: m.SetAdaptTableAxes(False))
        # the tent 5 % wider, and the camera turned by 1 degree, against the right reference
        wider = S.reference(grid, tent(grid, width, widen=1.05), cam, SIZE)
        turned = S.reference(grid, prop, view(grid, True, azimuth=31.0), SIZE)
        rejected = {}
        for name, img, against in (("THESIS_PT", thesis, ref), ("tent 5 % wider", exact, wider),
                                   ("camera turned 1 degree", exact, turned)):
            rms, worst, left_out, n, _ = criterion(img, against)
            rejected[name] = failed_bounds(img, against)
            print("%s: RMS %.3f/255, max %.2f/255, %d of %d pixels above 4/255: rejected by %s"
                  % (name, rms, worst, left_out, n, sorted(rejected[name])))
            self.assertTrue(rejected[name], name + " passes the bounds")
        # each bound rejects one of them
        self.assertTrue(any("RMS" in b for b in rejected.values()))
        self.assertTrue(any("max" in b for b in rejected.values()))

    def test_isovalues_split_exactly(self):
        """An isovalue inside the tent cuts every segment that crosses it; with opacity 0 the
        image is that without isovalues (the pieces on both sides integrated exactly), for the
        crossings found per fragment (FLAT) and the isosurface table (TABLE: the volume stops
        there, so it must not be hidden); no volume table is built. Opacity 0.5 is seen."""
        grid = mesh("SPHERE_DISTANCE")
        width = 1 / 200
        prop = tent(grid, width)
        lo, hi = grid.GetPointData().GetScalars().GetRange()
        cam = view(grid, True)
        plain, _ = render(grid, prop, cam)

        def iso(shading, opacity):
            def setup(m):
                m.SetIsoValue(0, lo + 0.5 * (hi - lo) + 0.25 * width * (hi - lo))
                m.SetIsoOpacity(0, opacity)
                m.SetIsoSurfaceShading(shading)
            return setup

        img, sc = render(grid, prop, cam, setup=iso(M.FLAT, 0.0))
        rms, worst, _, _, _ = criterion(img, plain)
        print("FLAT isovalue of opacity 0: RMS %.5f/255, max %.4f/255 from no isovalue"
              % (rms, worst))
        self.assertLess(worst, 0.05)
        self.assertEqual(sc.mapper.GetNumberOfTableBuilds(), 1)  # the isosurface table only
        seen, _ = render(grid, prop, cam, setup=iso(M.FLAT, 0.5))
        self.assertGreater(criterion(seen, plain)[1], 1.0)
        # TABLE: the volume stops at the isovalue; with opacity 0 what lies behind it in the
        # same segment is lost (the iso-stopped mix of thesis §3.1.2), seen only in the shell
        table, _ = render(grid, prop, cam, setup=iso(M.TABLE, 0.0))
        self.assertGreater(criterion(table, plain)[0], 0.0)
        self.assertFalse(np.isnan(table).any())


class TestNarrowBadInput(unittest.TestCase):
    def assertMessage(self, messages, text):
        self.assertTrue(any(text in m for m in messages), "%r not in %r" % (text, messages))

    def scene(self, grid, prop):
        sc = S.Scene(grid, prop, view(grid, True), (64, 64), mode=M.EXACT)
        msgs = observe(sc.mapper)
        sc.render()
        return msgs, sc

    def test_nan_control_point(self):
        grid = mesh("COARSE")
        for what in ("opacity", "colour"):
            prop = tent(grid, 1 / 200)
            if what == "opacity":
                prop.GetScalarOpacity().AddPoint(0.3, math.nan)
            else:
                prop.GetRGBTransferFunction().AddRGBPoint(0.3, math.nan, 0.5, 0.5)
            msgs, sc = self.scene(grid, prop)
            self.assertMessage(msgs.errors, "NaN")
            self.assertIsNone(sc.captured(), what)  # nothing drawn
            self.assertEqual(sc.screenshot().max(), 0.0, what)

    def test_unit_distance_zero_or_negative(self):
        grid = mesh("COARSE")
        for unit in (0.0, -1.0):
            prop = tent(grid, 1 / 200)
            prop.SetScalarOpacityUnitDistance(unit)
            if prop.GetScalarOpacityUnitDistance() > 0.0:
                self.skipTest("vtkVolumeProperty clamps the unit distance")
            msgs, sc = self.scene(grid, prop)
            self.assertMessage(msgs.errors, "unit distance")
            self.assertIsNone(sc.captured())
            self.assertEqual(sc.screenshot().max(), 0.0)

    def test_zero_width_scalar_range(self):
        # every scalar equal: a homogeneous volume, rendered as the reference renders it
        grid = S.constant_scalars(mesh("COARSE"))
        prop = ramp(mesh("COARSE"), 0.3, 0.3, 1.0)  # constant opacity over any range
        msgs, sc = self.scene(grid, prop)
        self.assertMessage(msgs.warnings, "scalar range has zero width")
        img = sc.captured()
        ref = S.reference(grid, prop, view(grid, True), (64, 64))
        rms, worst, left_out, n, alpha = criterion(img, ref)
        print("constant scalars: RMS %.4f/255, max %.3f/255, mean alpha %.3f" % (
            rms, worst, alpha))
        self.assertGreater(alpha, 0.1)
        self.assertEqual(failed_bounds(img, ref), set())

    def colour_nodes(self, grid, count):
        """`count` RGB colour nodes alternating over the scalar range, opacity 0.3: linear in RGB
        and in tau = -ln(1 - o) / u, so each node is one control point."""
        lo, hi = grid.GetPointData().GetScalars().GetRange()
        return S.alternating_colour_nodes(ramp(grid, 0.3, 0.3, 1.0), lo, hi, count)

    def test_thousands_of_control_points(self):
        grid = mesh("COARSE")
        prop = self.colour_nodes(grid, 5000)
        msgs, sc = self.scene(grid, prop)
        self.assertEqual(msgs.errors, [])
        self.assertGreaterEqual(sc.mapper.GetLastNumberOfControlPoints(), 5000)
        img = sc.captured()
        ref = S.reference(grid, prop, view(grid, True), (64, 64))
        rms, worst, left_out, n, alpha = criterion(img, ref)
        print("5000 colour nodes: %d control points, RMS %.4f/255, max %.3f/255" % (
            sc.mapper.GetLastNumberOfControlPoints(), rms, worst))
        self.assertEqual(failed_bounds(img, ref), set())
        # beyond the shader's bound: an error, nothing drawn
        msgs, sc = self.scene(grid, self.colour_nodes(grid, M.MAXIMUM_CONTROL_POINTS + 10))
        self.assertMessage(msgs.errors, "at most %d control points" % M.MAXIMUM_CONTROL_POINTS)
        self.assertIsNone(sc.captured())
        self.assertEqual(sc.screenshot().max(), 0.0)

    def test_added_points_in_statistics(self):
        # an HSV colour map: the conversion adds points (reported in the statistics, silently)
        grid = mesh("COARSE")
        prop = ramp(grid, 0.2, 0.6, 1.0)
        prop.GetRGBTransferFunction().SetColorSpaceToHSV()
        msgs, sc = self.scene(grid, prop)
        hsv = sc.mapper.GetLastNumberOfAddedControlPoints()
        self.assertEqual((msgs.errors, msgs.warnings), ([], []))
        # the same map in RGB: only the opacity's points (tau = -ln(1 - o) / u is curved)
        msgs, sc = self.scene(grid, ramp(grid, 0.2, 0.6, 1.0))
        rgb = sc.mapper.GetLastNumberOfAddedControlPoints()
        print("added control points: HSV %d, RGB %d" % (hsv, rgb))
        self.assertGreater(hsv, rgb)


if __name__ == "__main__":
    unittest.main()
