#!/usr/bin/env python3
"""Progress of a mapper's first frame (issue 15 item 4): the frame that builds the per-cell data
(adjacency by position, cell data, tables, first sort, upload) takes seconds on large meshes, so
gum's mappers report it as their vtkCommand::ProgressEvent, rising from 0 to 1, and ParaView's
progress bar moves. Frames that only sort again report nothing; a data change reports again.

PrepareData builds the data stages ahead of the first frame (gum Volume calls it in its
RequestData): it reports 0 to 1 itself, nothing when called again; a render of a shallow copy of
the prepared grid reuses it (the same picture as a mapper that built in its frame), one of a deep
copy builds again (negative control), and bad input gets an error and False."""
import os
import sys
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import pt_scenes as S  # noqa: E402

import gum  # noqa: E402

CELLS = 100000


def frame_events(values):
    """The frame's own progress: the executive that brings the mapper's input up to date
    reports 0 and 1 for that update first (vtkAlgorithm's execution), before the render."""
    return values[2:] if values[:2] == [0.0, 1.0] else values


def progress_problem(values):
    """Why `values` is not a first frame's progress (None when it is): at least three reports,
    from at most 0.05, never falling, ending at exactly 1, all in [0, 1]."""
    if len(values) < 3:
        return "%d progress events" % len(values)
    if any(not (0.0 <= v <= 1.0) for v in values):
        return "a value outside [0, 1]: %r" % values
    if values[0] > 0.05:
        return "starts at %.3f" % values[0]
    for a, b in zip(values, values[1:]):
        if b < a:
            return "falls from %.4f to %.4f" % (a, b)
    if values[-1] != 1.0:
        return "ends at %.4f" % values[-1]
    if len(set(values)) < 3:
        return "only %d distinct values" % len(set(values))
    return None


def _wrong_length_array():
    from vtkmodules.vtkCommonCore import vtkFloatArray
    a = vtkFloatArray()
    a.SetNumberOfTuples(3)  # not one tuple per point
    return a


class TestMapperProgress(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.grid = S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, CELLS, 0.1)

    def check(self, mapper):
        values = []
        mapper.AddObserver("ProgressEvent", lambda o, e: values.append(o.GetProgress()))
        scene = S.Scene(self.grid, S.two_rings(), S.camera(parallel=True), size=(64, 64),
                        mode=0, mapper=mapper)
        scene.render()
        first = frame_events(values)
        problem = progress_problem(first)
        self.assertIsNone(problem, "first frame: %s (%r)" % (problem, values))
        # a later frame from another viewpoint sorts again but builds nothing: no events
        del values[:]
        scene.renderer.GetActiveCamera().Azimuth(5.0)
        scene.render()
        self.assertEqual(frame_events(values), [], "a frame that only sorts reports no progress")
        # a data change: the next frame reports again, from 0 to 1
        self.grid.GetPointData().GetScalars().Modified()
        scene.render()
        self.assertIsNone(progress_problem(frame_events(values)),
                          "after a data change: %r" % values)
        return first

    def test_projected_tetrahedra(self):
        self.check(gum.gumPreIntegratedProjectedTetrahedraMapper())

    def test_ray_caster(self):
        self.check(gum.gumTetrahedralRayCastMapper())

    def check_prepare(self, make):
        from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid

        prepared = make()
        prepared.CaptureImageOn()
        values = []
        prepared.AddObserver("ProgressEvent", lambda o, e: values.append(o.GetProgress()))
        self.assertTrue(prepared.PrepareData(self.grid))
        problem = progress_problem(values)
        self.assertIsNone(problem, "PrepareData: %s (%r)" % (problem, values))
        self.assertEqual(prepared.GetNumberOfDataBuilds(), 1)
        del values[:]
        self.assertTrue(prepared.PrepareData(self.grid))
        self.assertEqual(values, [], "PrepareData of prepared data reports nothing")
        self.assertEqual(prepared.GetNumberOfDataBuilds(), 1)
        # the render's piece in ParaView: a shallow copy of the prepared grid
        copy = vtkUnstructuredGrid()
        copy.ShallowCopy(self.grid)
        scene = S.Scene(copy, S.two_rings(), S.camera(parallel=True), size=(64, 64),
                        mode=0, mapper=prepared)
        image = scene.render()
        self.assertEqual(prepared.GetNumberOfDataBuilds(), 1, "the render reused the data")
        # the frame's own stages (tables, first sort, upload) still report, once
        run = frame_events(values)
        self.assertIsNone(progress_problem(run), "the first frame after PrepareData: %r" % values)
        lazy_mapper = make()
        lazy_mapper.CaptureImageOn()
        lazy = S.Scene(self.grid, S.two_rings(), S.camera(parallel=True), size=(64, 64),
                       mode=0, mapper=lazy_mapper)
        reference = lazy.render()
        self.assertGreater(reference[..., 3].max(), 0.05, "the scene shows the volume")
        self.assertEqual(np.abs(image - reference).max(), 0.0,
                         "prepared and lazily built data draw the same picture")
        # negative control: a deep copy has other arrays, so the data are built again
        deep = vtkUnstructuredGrid()
        deep.DeepCopy(self.grid)
        prepared.SetInputData(deep)
        scene.render()
        self.assertEqual(prepared.GetNumberOfDataBuilds(), 2, "a deep copy is built again")
        # bad input: an error, False, nothing built
        bad = make()
        errors = []
        bad.AddObserver("ErrorEvent", lambda o, e: errors.append(e))
        self.assertFalse(bad.PrepareData(None))
        self.assertFalse(bad.PrepareData(self.grid, _wrong_length_array()))
        self.assertEqual(len(errors), 2, "an error for each bad call")
        self.assertEqual(bad.GetNumberOfDataBuilds(), 0)

    def test_prepare_projected_tetrahedra(self):
        self.check_prepare(gum.gumPreIntegratedProjectedTetrahedraMapper)

    def test_prepare_ray_caster(self):
        self.check_prepare(gum.gumTetrahedralRayCastMapper)

    def test_check_rejects_wrong_progress(self):
        # negative controls: the check rejects what a broken report would look like
        self.assertIsNone(progress_problem([0.0, 0.2, 0.5, 1.0]))
        self.assertIsNotNone(progress_problem([0.0, 1.0, 0.0, 0.2, 0.5, 1.0]),
                             "two runs in one (the executive's pair not taken off)")
        self.assertIsNotNone(progress_problem([0.0, 0.5, 0.3, 1.0]), "falling")
        self.assertIsNotNone(progress_problem([0.0, 0.5, 0.9]), "not ending at 1")
        self.assertIsNotNone(progress_problem([0.0, 1.0]), "too few")
        self.assertIsNotNone(progress_problem([0.4, 0.6, 1.0]), "not starting at 0")
        self.assertIsNotNone(progress_problem([0.0, 0.0, 1.0, 1.0]), "no steps in between")


class TestMapperProgressBadInput(unittest.TestCase):
    """A first frame that builds the data and then fails at the camera step (here a volume
    scaled by 0 and a camera at a non-finite position: UpdateCamera's errors) still ends its
    progress at 1, as after a normal frame, so that ParaView's progress bar does not hang. The
    next, good frame draws the volume."""

    @classmethod
    def setUpClass(cls):
        cls.grid = S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, 3000, 0.1)

    def check(self, mapper, spoil, restore, message):
        from gum_test_grids import observe

        mapper.CaptureImageOn()
        values = []
        mapper.AddObserver("ProgressEvent", lambda o, e: values.append(o.GetProgress()))
        msgs = observe(mapper)
        scene = S.Scene(self.grid, S.two_rings(), S.camera(parallel=True), size=(48, 48),
                        mode=0, mapper=mapper)
        spoil(scene)
        scene.render()
        self.assertTrue(any(message in e for e in msgs.errors), msgs.errors)
        frame = frame_events(values)
        self.assertGreaterEqual(len(frame), 2, "the frame that built the data reported: %r"
                                % values)
        self.assertLess(frame[0], 1.0, "the frame's progress started: %r" % values)
        self.assertEqual(frame[-1], 1.0, "progress ends at 1 after the error: %r" % values)
        self.assertIsNone(scene.captured(), "nothing is drawn")
        # the scene put right: drawn, on the data already built (no progress to report)
        restore(scene)
        del values[:], msgs.errors[:]
        image = scene.render()
        self.assertEqual(msgs.errors, [])
        self.assertIsNotNone(image)
        self.assertGreater(image[..., 3].max(), 0.05)
        self.assertEqual(mapper.GetNumberOfDataBuilds(), 1)

    def check_both(self, make):
        singular = "the volume's matrix is singular"
        self.check(make(), lambda sc: sc.volume.SetScale(0.0),
                   lambda sc: sc.volume.SetScale(1.0), singular)
        camera = "the camera's focal point is nan from its position"
        nan = float("nan")
        self.check(make(),
                   lambda sc: sc.renderer.GetActiveCamera().SetPosition(nan, nan, nan),
                   lambda sc: sc.renderer.SetActiveCamera(S.camera(parallel=True)), camera)

    def test_camera_error_projected_tetrahedra(self):
        self.check_both(gum.gumPreIntegratedProjectedTetrahedraMapper)

    def test_camera_error_ray_caster(self):
        self.check_both(gum.gumTetrahedralRayCastMapper)


if __name__ == "__main__":
    unittest.main(verbosity=2)
