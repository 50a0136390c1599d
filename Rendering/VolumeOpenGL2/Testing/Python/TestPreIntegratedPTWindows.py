#!/usr/bin/env python3
"""One gumPreIntegratedProjectedTetrahedraMapper drawn in more than one render window (a ParaView
representation that keeps its mapper across views, a mapper whose window was destroyed).

- alternating: two live windows render the same mapper in turn; each switch releases the
  resources in the old window's context and must draw in the new one (made current again), so
  every window shows the volume, as a mapper of its own draws it.
- context loss: the first window is destroyed while the mapper is not in it (its resources die
  with the context and are only forgotten), then a second window draws with changed isovalues
  (EXACT's isovalue buffer) or a changed transfer function (FAST_2D's scalar-axis knots): the
  image must be that of a fresh mapper, with no error, so no handle of the dead context is used
  and no upload is skipped.

Each comparison has its negative control: the reference differs from the empty image, and the
changed scene differs from the unchanged one."""
import contextlib
import gc
import os
import sys
import tempfile
import unittest

import numpy as np

import pt_scenes as S  # also puts Testing/Python on the path
from gum_test_grids import observe

import gum

from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer, vtkVolume

SIZE = (64, 64)
PT = gum.gumPreIntegratedProjectedTetrahedraMapper
TOLERANCE = 2.0 / 255  # the same scene drawn by two mappers: equal up to rounding


class Window:
    """A render window and renderer drawing `mapper` through a volume of its own."""

    def __init__(self, mapper, prop, cam):
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(*SIZE)
        self.window.SetMultiSamples(0)
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(0.0, 0.0, 0.0)
        self.window.AddRenderer(self.renderer)
        self.volume = vtkVolume()
        self.volume.SetMapper(mapper)
        self.volume.SetProperty(prop)
        self.renderer.AddVolume(self.volume)
        self.renderer.SetActiveCamera(cam)
        self.mapper = mapper

    def render(self):
        self.window.Render()
        return S.Scene.captured(self)

    def screenshot(self):
        return S.Scene.screenshot(self) / 255.0


def configured(grid, mode, isovalues=()):
    m = PT()
    m.SetInputData(grid)
    m.SetMode(mode)
    m.CaptureImageOn()
    m.SetIsoSurfaceShadingToTable()
    set_isovalues(m, isovalues)
    return m


def set_isovalues(mapper, values):
    mapper.SetNumberOfIsoValues(len(values))
    for k, v in enumerate(values):
        mapper.SetIsoValue(k, v)
        mapper.SetIsoColor(k, 1.0, 0.8, 0.2)
        mapper.SetIsoOpacity(k, 0.6)


@contextlib.contextmanager
def gl_complaints(found):
    """Collects in `found` VTK's reports of OpenGL errors and of a GL state that differs from
    its cache (a context that is not the window's), written to stderr meanwhile (and passed on)."""
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as f:
        os.dup2(f.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            f.seek(0)
            text = f.read().decode(errors="replace")
            sys.stderr.write(text)
            found += [line for line in text.splitlines()
                      if "OpenGL errors detected" in line or "Error in cache state" in line]


def worst(a, b):
    return float(np.abs(a - b).max())


class TestPTWindows(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.grid = S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, 3000, 0.1)
        cls.lo, cls.hi = cls.grid.GetPointData().GetScalars().GetRange()

    def test_windows_alternate(self):
        prop, cam = S.two_rings(), S.camera()
        reference = Window(configured(self.grid, PT.EXACT), prop, cam)
        reference.render()
        ref = reference.screenshot()
        self.assertGreater(ref.max(), 0.1, "negative control: the volume shows")
        shared = configured(self.grid, PT.EXACT)
        msgs = observe(shared)
        a, b = Window(shared, prop, cam), Window(shared, prop, cam)
        # both windows shown once before the mapper draws (as ParaView's views are): a
        # window's very first render after the mapper drew elsewhere gets VTK's state-cache
        # warnings at its Start, for the ray caster too, while the pictures are right; the
        # check below is on the switches
        for w in (a, b):
            w.volume.SetVisibility(0)
            w.render()
            w.volume.SetVisibility(1)
        shots, complaints = [], []
        with gl_complaints(complaints):
            for turn in range(4):
                w = (a, b)[turn % 2]
                w.render()
                shots.append(w.screenshot())
        self.assertEqual(msgs.errors, [])
        for turn, shot in enumerate(shots):
            self.assertLess(worst(shot, ref), TOLERANCE, "turn %d (window %s): the shared "
                            "mapper's picture" % (turn, "ab"[turn % 2]))
        self.assertFalse(complaints, "no GL error, the window's context drawn in: %s"
                         % complaints[:1])
        # the other window still shows what it drew (nothing was drawn into it on the switch)
        self.assertLess(worst(a.screenshot(), ref), TOLERANCE)

    def lost_context(self, mode, isovalues, change):
        """Draws `mode` in a window that is then destroyed without the mapper (only forgotten),
        applies `change(mapper, prop)`, draws in a new window; returns the images before and
        after and that of a fresh mapper on the changed scene."""
        cam = S.camera()
        prop = S.two_rings()
        shared = configured(self.grid, mode, isovalues)
        msgs = observe(shared)
        first = Window(shared, prop, cam)
        before = first.render()
        self.assertIsNotNone(before)
        # the volume drops the mapper before the window goes (as a representation switching
        # mappers; RemoveVolume would release them): the window's end does not reach the
        # mapper, its context takes the handles along
        first.volume.SetMapper(None)
        del first
        gc.collect()
        changed = S.two_rings()
        change(shared, changed)
        second = Window(shared, changed, cam)
        complaints = []
        with gl_complaints(complaints):
            after = second.render()
        self.assertFalse(complaints, "no GL error: no handle of the dead context used: %s"
                         % complaints[:1])
        self.assertEqual(msgs.errors, [])
        fresh = configured(self.grid, mode, isovalues)
        change(fresh, changed)
        expected = Window(fresh, changed, cam).render()
        self.assertIsNotNone(after)
        self.assertGreater(worst(expected, before), 0.05, "negative control: the change shows")
        self.assertLess(worst(after, expected), TOLERANCE, "the new window's picture")

    def test_lost_context_exact_isovalues(self):
        lo, hi = self.lo, self.hi
        values = [lo + 0.3 * (hi - lo), lo + 0.6 * (hi - lo)]
        moved = [lo + 0.45 * (hi - lo), lo + 0.8 * (hi - lo)]
        self.lost_context(PT.EXACT, values, lambda m, prop: set_isovalues(m, moved))

    def test_lost_context_fast_2d_knots(self):
        def change(mapper, prop):
            # other rings: other knots of the volume table's scalar axis
            rings = ((0.3, 0.035, 0.8), (0.7, 0.05, 0.6))
            other = S.two_rings(rings=rings)
            prop.SetScalarOpacity(other.GetScalarOpacity())
            prop.SetColor(other.GetRGBTransferFunction())

        self.lost_context(PT.FAST_2D, (), change)


if __name__ == "__main__":
    unittest.main(verbosity=2)
