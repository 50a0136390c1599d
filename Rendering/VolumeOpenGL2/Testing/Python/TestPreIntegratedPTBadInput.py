#!/usr/bin/env python3
"""Bad input to gumPreIntegratedProjectedTetrahedraMapper: each case renders without a crash,
draws nothing (or only the good cells) and gives a clear error or warning, caught through the
mapper's ErrorEvent / WarningEvent observers and checked by its text."""
import math
import unittest

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, vtkUnstructuredGrid

import pt_scenes as S  # also puts Testing/Python on the path
from gum_test_grids import TWO, UNIT, observe, tets


def render(grid, size=(64, 64)):
    """Renders grid with a plain transfer function; returns (messages, scene)."""
    prop = S.two_rings(rings=((0.5, 0.5, 0.5),))
    sc = S.Scene(grid, prop, S.camera(focal=(0.4, 0.4, 0.4), scale=1.0), size)
    msgs = observe(sc.mapper)
    sc.render()
    return msgs, sc


class TestBadInput(unittest.TestCase):
    def assertMessage(self, messages, text):
        self.assertTrue(any(text in m for m in messages), "%r not in %r" % (text, messages))

    def test_good_input_is_silent(self):
        msgs, sc = render(tets(UNIT, TWO, [0, 0.5, 1, 0.5, 0.2]))
        self.assertEqual((msgs.errors, msgs.warnings), ([], []))
        self.assertEqual(sc.mapper.GetLastDrawnCells(), 2)

    def test_no_scalars(self):
        msgs, sc = render(tets(UNIT, TWO))
        self.assertMessage(msgs.errors, "no point scalars")
        self.assertEqual(sc.mapper.GetLastDrawnCells(), 0)
        self.assertIsNone(sc.captured())

    def test_cell_scalars_only(self):
        grid = tets(UNIT, TWO, cell_scalars=[0.2, 0.7])
        msgs, sc = render(grid)
        self.assertMessage(msgs.errors, "cell scalars are not supported")
        self.assertMessage(msgs.errors, "vtkCellDataToPointData")
        self.assertIsNone(sc.captured())

    def test_non_tetrahedral_cells(self):
        cube = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1),
                (0, 1, 1)]
        grid = tets(cube, [list(range(8))], [0, 1, 0, 1, 0, 1, 0, 1], kind=VTK_HEXAHEDRON)
        msgs, sc = render(grid)
        self.assertMessage(msgs.errors, "cells are not tetrahedra; run gumTetrahedralize first")
        self.assertIsNone(sc.captured())

    def test_nan_scalars(self):
        # the second cell has a NaN vertex: not drawn, the first one is
        msgs, sc = render(tets(UNIT, TWO, [0, 0.5, 1, 0.5, math.nan]))
        self.assertMessage(msgs.warnings, "NaN or infinite")
        self.assertEqual(sc.mapper.GetLastDrawnCells(), 1)
        img = sc.captured()
        self.assertIsNotNone(img)
        self.assertFalse((img != img).any(), "no NaN reaches the image")
        self.assertGreater(img[..., 3].max(), 0.0)
        # all NaN: nothing drawable
        msgs, sc = render(tets(UNIT, TWO, [math.nan] * 5))
        self.assertMessage(msgs.warnings, "no cell can be drawn")
        self.assertIsNone(sc.captured())

    def test_empty_mesh(self):
        msgs, sc = render(vtkUnstructuredGrid())
        self.assertMessage(msgs.warnings, "empty")
        self.assertIsNone(sc.captured())
        # points but no cells
        grid = tets(UNIT, [], [0, 1, 2, 3, 4])
        msgs, sc = render(grid)
        self.assertMessage(msgs.warnings, "empty")

    def test_zero_size_window(self):
        grid = tets(UNIT, TWO, [0, 0.5, 1, 0.5, 0.2])
        prop = S.two_rings(rings=((0.5, 0.5, 0.5),))
        sc = S.Scene(grid, prop, S.camera(focal=(0.4, 0.4, 0.4)), (64, 64))
        sc.renderer.SetViewport(0.2, 0.2, 0.2, 0.6)  # zero width
        msgs = []

        def on_warning(obj, event, data):
            msgs.append(data)
        on_warning.CallDataType = 'string0'
        sc.mapper.AddObserver(vtkCommand.WarningEvent, on_warning)
        sc.render()
        self.assertTrue(any("zero size" in m for m in msgs), msgs)
        self.assertIsNone(sc.captured())

    def test_flat_cell(self):
        flat = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0.3, 0.3, 0.0), (1, 1, 1)]
        msgs, sc = render(tets(flat, TWO, [0, 0.5, 1, 0.5, 0.2]))
        self.assertMessage(msgs.warnings, "flat cells are not drawn")
        self.assertEqual(sc.mapper.GetLastDrawnCells(), 1)


if __name__ == "__main__":
    unittest.main(verbosity=2)
