#!/usr/bin/env python3
"""Abort and the next Update (issue 14). VTK 9.2 leaves AbortExecute set after an abort; gum's
filters clear it when an execution starts (gumProgressAdapter), so an Update after Modified()
gives the full output without the caller touching the flag. An aborted sort leaves nothing
stale: the next sort equals a fresh filter's."""
import unittest

import gum


def generated(mesh_type, cells, seed=1):
    s = gum.gumMeshSource()
    s.SetMeshType(mesh_type)
    s.SetTargetNumberOfCells(cells)
    s.SetSeed(seed)
    s.Update()
    return s.GetOutput()


def add_stop(f):
    """An observer that aborts at the first progress strictly inside (0, 1); its tag."""
    def stop(o, e):
        if 0.0 < o.GetProgress() < 1.0:
            o.SetAbortExecute(1)
    return f.AddObserver("ProgressEvent", stop)


def sort_filter(mesh):
    f = gum.gumVisibilitySortFilter()
    f.SetInputData(mesh)
    f.SetCameraPosition(3.0, 0.7, 0.4)
    f.SetCameraFocalPoint(0.5, 0.5, 0.5)
    return f


def order(f):
    a = f.GetOutput().GetCellData().GetArray("gumOriginalCellId")
    return [a.GetValue(i) for i in range(a.GetNumberOfTuples())]


class TestAbortThenUpdate(unittest.TestCase):

    def test_update_after_abort_is_full(self):
        big = generated(gum.gumMeshSource.SPHERE_DISTANCE, 200000)
        small = generated(gum.gumMeshSource.SPHERE_DISTANCE, 20000)
        cases = [(cls, big, lambda o: o.GetNumberOfCells())
                 for cls in (gum.gumCleanTetrahedra, gum.gumMeshProperties,
                             gum.gumTetrahedralize)]
        cases.append((gum.gumVisibilitySortFilter, small, lambda o: o.GetNumberOfCells()))
        for cls, mesh, count in cases:
            f = cls()
            f.SetInputData(mesh)
            tag = add_stop(f)
            f.Update()
            self.assertEqual(count(f.GetOutput()), 0, "%s: the abort stops it" % cls.__name__)
            f.RemoveObserver(tag)
            f.Modified()  # AbortExecute is left as the abort set it
            f.Update()
            self.assertGreater(count(f.GetOutput()), 0,
                               "%s: the Update after an abort is full" % cls.__name__)
            fresh = cls()
            fresh.SetInputData(mesh)
            fresh.Update()
            self.assertEqual(count(f.GetOutput()), count(fresh.GetOutput()), cls.__name__)

    def test_mesh_source_honours_abort(self):
        s = gum.gumMeshSource()
        s.SetMeshType(gum.gumMeshSource.SPHERE_DISTANCE)
        s.SetTargetNumberOfCells(20000)
        tag = add_stop(s)
        s.Update()
        self.assertEqual(s.GetOutput().GetNumberOfCells(), 0, "the source stops when asked")
        s.RemoveObserver(tag)
        s.Modified()
        s.Update()
        self.assertGreater(s.GetOutput().GetNumberOfCells(), 10000)


class TestAbortedSortIsNotCached(unittest.TestCase):
    """The issue's case: 59,534 of 120,650 ray-ordered pairs wrong after abort + update."""

    def check(self, reset_by_hand):
        mesh = generated(gum.gumMeshSource.SPHERE_DISTANCE, 20000)
        fresh = sort_filter(mesh)
        fresh.Update()
        expected = order(fresh)
        self.assertEqual(len(expected), mesh.GetNumberOfCells())
        f = sort_filter(mesh)
        tag = add_stop(f)  # stops in phase I (the face adjacency), the first progress call
        f.Update()
        self.assertEqual(f.GetOutput().GetNumberOfCells(), 0)
        f.RemoveObserver(tag)
        if reset_by_hand:
            f.SetAbortExecute(0)
        f.Modified()
        f.Update()
        got = order(f)
        self.assertEqual(len(got), len(expected))
        wrong = sum(1 for a, b in zip(got, expected) if a != b)
        self.assertEqual(wrong, 0, "%d of %d ranks differ from a fresh filter" % (wrong, len(got)))

    def test_flag_reset_by_hand(self):
        self.check(True)

    def test_flag_left_set(self):
        self.check(False)


if __name__ == "__main__":
    unittest.main(verbosity=2)
