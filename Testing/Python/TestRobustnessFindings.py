#!/usr/bin/env python3
"""Regression tests of issue 14's findings at the VTK level (the outside trial of malformed and
extreme input): each reproduces one finding and failed before its fix. Messages are caught
through VTK's ErrorEvent/WarningEvent observers."""
import os
import subprocess
import sys
import textwrap
import unittest

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkCamera, vtkColorTransferFunction, vtkVolumeProperty

import gum
from gum_test_grids import generated, observe, with_vector_scalars


def volume_property(lo, hi, unit_distance=1.0):
    ctf = vtkColorTransferFunction()
    ctf.AddRGBPoint(lo, 1.0, 1.0, 1.0)
    ctf.AddRGBPoint(hi, 1.0, 0.3, 0.1)
    otf = vtkPiecewiseFunction()
    otf.AddPoint(lo, 0.2)
    otf.AddPoint(hi, 0.9)
    prop = vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(unit_distance)
    return prop


def reference(grid, size=(40, 40), position=(0.7, 0.5, 6.0), focal=(0.0, 0.0, 0.0)):
    """gumReferenceRenderer of `grid` (its active point scalars over their range); returns the
    filter, its messages and the RGBA values as a flat list."""
    r = gum.gumReferenceRenderer()
    lo, hi = grid.GetPointData().GetScalars().GetRange()
    r.SetVolumeProperty(volume_property(lo, hi))
    cam = vtkCamera()
    cam.SetPosition(*position)
    cam.SetFocalPoint(*focal)
    r.SetCamera(cam)
    r.SetSize(*size)
    r.SetInputData(grid)
    msgs = observe(r)
    r.Update()
    a = r.GetOutput().GetPointData().GetScalars()
    values = [] if a is None else [a.GetValue(i) for i in range(a.GetNumberOfValues())]
    return r, msgs, values


class TestReferenceRendererFindings(unittest.TestCase):
    def test_huge_image_is_an_error_not_an_abort(self):
        # was "Unable to allocate" and then SIGABRT inside RequestData (30000^2 and 65536^2);
        # run in a child whose address space is bounded, so that an allocation fails there as
        # it did in the trial instead of filling this machine's memory
        child = textwrap.dedent("""
            import resource, sys
            sys.path[:0] = %r
            import gum
            from gum_test_grids import TWO, UNIT, observe, tets
            from vtkmodules.vtkRenderingCore import vtkCamera, vtkVolumeProperty
            from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
            with open("/proc/self/statm") as f:
                mapped = int(f.read().split()[0]) * resource.getpagesize()
            limit = mapped + (2 << 30)
            resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
            for side in (30000, 65536):
                r = gum.gumReferenceRenderer()
                otf = vtkPiecewiseFunction(); otf.AddPoint(0.0, 0.5)
                prop = vtkVolumeProperty(); prop.SetScalarOpacity(otf)
                r.SetVolumeProperty(prop)
                r.SetCamera(vtkCamera())
                r.SetSize(side, side)
                r.SetInputData(tets(UNIT, TWO, [0, 1, 2, 3, 4]))
                m = observe(r)
                r.Update()
                out = r.GetOutput()
                print("side", side, "points", out.GetNumberOfPoints(), "errors", m.errors)
            print("survived")
            """ % sys.path)
        p = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True,
                           timeout=120)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertIn("survived", p.stdout)
        for side in (30000, 65536):
            line = [l for l in p.stdout.splitlines() if l.startswith("side %d " % side)]
            self.assertEqual(len(line), 1, p.stdout)
            self.assertIn("points 0", line[0], "a defined, empty output")
            self.assertIn("larger than the reference renderer's limit of 268435456 pixels",
                          line[0])

    def test_imaginary_cells_are_not_drawn(self):
        # the reference drew the imaginary cells of a convexified mesh (the mappers skip them):
        # the convexified heat sink must render as the heat sink
        mesh = generated(2, 1500)
        conv = gum.gumConvexify()
        conv.SetInputData(mesh)
        conv.Update()
        self.assertGreater(conv.GetNumberOfImaginaryCells(), 0)
        hull = conv.GetOutput()
        b = mesh.GetBounds()
        centre = ((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2)
        eye = (centre[0] + 3.0 * (b[1] - b[0]), centre[1] + 2.0 * (b[3] - b[2]),
               centre[2] + 4.0 * (b[5] - b[4]))
        _, m0, original = reference(mesh, position=eye, focal=centre)
        r, m1, convexified = reference(hull, position=eye, focal=centre)
        self.assertEqual(m0.errors + m1.errors, [])
        worst = max(abs(x - y) for x, y in zip(original, convexified))
        self.assertLess(worst, 1e-4, "the imaginary cells add nothing to the image")
        # the same mesh with the flags ignored shows them: the comparison can fail
        r.SetImaginaryArrayName("")
        r.Update()
        a = r.GetOutput().GetPointData().GetScalars()
        drawn = [a.GetValue(i) for i in range(a.GetNumberOfValues())]
        self.assertGreater(max(abs(x - y) for x, y in zip(original, drawn)), 0.05)


    def test_tiny_scenes(self):
        # mesh, camera and unit distance scaled by 1e-25 gave a wrong image without a message:
        # vtkCamera keeps its focal point at least 1e-20 from its position (moving it, which
        # turns the view), so such scenes are an error; down to that scale the image is the
        # unit scene's
        base = generated(0, 800)

        def scaled(s):
            from vtkmodules.vtkCommonTransforms import vtkTransform
            from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
            t = vtkTransform()
            t.Scale(s, s, s)
            f = vtkTransformFilter()
            f.SetTransform(t)
            f.SetOutputPointsPrecision(1)  # double
            f.SetInputData(base)
            f.Update()
            return f.GetOutput()

        def render(s):
            r = gum.gumReferenceRenderer()
            lo, hi = base.GetPointData().GetScalars().GetRange()
            r.SetVolumeProperty(volume_property(lo, hi, 0.5 * s))
            cam = vtkCamera()
            cam.SetFocalPoint(0.0, 0.0, 0.0)
            cam.SetPosition(0.3 * s, 0.2 * s, 4.0 * s)
            r.SetCamera(cam)
            r.SetSize(24, 24)
            r.SetInputData(scaled(s))
            msgs = observe(r)
            r.Update()
            a = r.GetOutput().GetPointData().GetScalars()
            return msgs, [a.GetValue(i) for i in range(a.GetNumberOfValues())]

        _, unit = render(1.0)
        msgs, small = render(1e-18)
        self.assertEqual(msgs.errors, [])
        self.assertLess(max(abs(x - y) for x, y in zip(unit, small)), 1e-5)
        for s in (1e-21, 1e-25):
            msgs, image = render(s)
            self.assertTrue(any("vtkCamera's smallest distance" in e for e in msgs.errors),
                            (s, msgs))
            self.assertEqual(max(image), 0.0, "a defined, transparent image")

    def test_vector_scalars_use_component_0(self):
        # the reference rejected a 3-component array ("must have one component") while the
        # mapper drew its magnitude; both use component 0 now (gumTetMeshAdapter::Scalars)
        mesh = generated(0, 800)
        vec = with_vector_scalars(mesh)
        _, m1, one = reference(mesh, size=(24, 24), position=(0.3, 0.2, 4.0))
        _, m3, three = reference(vec, size=(24, 24), position=(0.3, 0.2, 4.0))
        self.assertEqual(m1.errors + m3.errors, [])
        self.assertGreater(max(one), 0.1)
        self.assertLess(max(abs(x - y) for x, y in zip(one, three)), 1e-7)


    def test_scalars_near_the_largest_double(self):
        # point scalars x 1e307 with the transfer function left on the unit range gave a blank
        # image without a message (each cell's gradient overflowed, the scalars came out NaN);
        # the scalars all lie beyond the function's last (first) node, so the image is that of
        # a constant field there
        from vtkmodules.vtkCommonCore import vtkDoubleArray
        base = generated(0, 800)
        lo, hi = base.GetPointData().GetScalars().GetRange()

        def render(values):
            g = base.NewInstance()
            g.DeepCopy(base)
            a = vtkDoubleArray()
            a.SetName("s")
            a.SetNumberOfTuples(len(values))
            for i, v in enumerate(values):
                a.SetValue(i, v)
            g.GetPointData().SetScalars(a)
            r = gum.gumReferenceRenderer()
            r.SetVolumeProperty(volume_property(lo, hi))
            cam = vtkCamera()
            cam.SetPosition(0.3, 0.2, 4.0)
            cam.SetFocalPoint(0.0, 0.0, 0.0)
            r.SetCamera(cam)
            r.SetSize(24, 24)
            r.SetInputData(g)
            msgs = observe(r)
            r.Update()
            out = r.GetOutput().GetPointData().GetScalars()
            return msgs, [out.GetValue(i) for i in range(out.GetNumberOfValues())]

        s = base.GetPointData().GetScalars()
        unit = [s.GetValue(i) for i in range(s.GetNumberOfTuples())]
        for factor in (1e307, -1e307):
            msgs, image = render([factor * v for v in unit])
            _, constant = render([2.0 * hi if factor > 0 else -2.0 * hi] * len(unit))
            self.assertEqual(msgs.errors, [])
            self.assertGreater(max(constant), 0.1, "the constant field is visible")
            self.assertLess(max(abs(x - y) for x, y in zip(image, constant)), 1e-5, factor)
        # and the comparison can fail: the unit scalars give another image
        _, own = render(unit)
        self.assertGreater(max(abs(x - y) for x, y in zip(own, constant)), 0.01)


class TestSortFindings(unittest.TestCase):
    def test_missing_opacity_array_is_an_error(self):
        # a ScalarArrayName that names no array was ignored: nothing was culled, no message
        mesh = generated(0, 600)
        lo, hi = mesh.GetPointData().GetScalars().GetRange()
        otf = vtkPiecewiseFunction()
        otf.AddPoint(lo, 0.0)
        otf.AddPoint(0.5 * (lo + hi), 0.0)
        otf.AddPoint(hi, 1.0)
        sort = gum.gumVisibilitySortFilter()
        sort.SetInputData(mesh)
        sort.SetScalarOpacity(otf)
        sort.SetScalarArrayName(mesh.GetPointData().GetScalars().GetName())
        msgs = observe(sort)
        sort.Update()
        culled = sort.GetOutput().GetNumberOfCells()
        self.assertEqual(msgs.errors, [])
        self.assertLess(culled, mesh.GetNumberOfCells(), "the right name culls cells")
        sort.SetScalarArrayName("doesNotExist")
        sort.Update()
        self.assertTrue(any("ScalarArrayName 'doesNotExist' names no point array" in e
                            for e in msgs.errors), msgs.errors)
        self.assertEqual(sort.GetOutput().GetNumberOfCells(), 0, "a defined, empty output")


def progress_events(alg, abort_from=None):
    """Updates `alg` (after Modified) and returns the progress values it reported; with
    abort_from = p, an observer sets AbortExecute at the first report of at least p."""
    seen = []

    def on_progress(caller, event):
        seen.append(caller.GetProgress())
        if abort_from is not None and seen[-1] >= abort_from and not caller.GetAbortExecute():
            caller.SetAbortExecute(1)
    tag = alg.AddObserver(vtkCommand.ProgressEvent, on_progress)
    alg.Modified()
    alg.Update()
    alg.RemoveObserver(tag)
    return seen


class TestAbortLeavesEmptyOutput(unittest.TestCase):
    def check(self, make, size):
        """An abort at any progress report inside RequestData empties the output of a new
        filter `make()` (new each time: a cached result would report less). The abort is asked
        at the first report of at least p, for every p > 0 a normal run reports (0.0 comes
        first from the executive, before RequestData, whose start clears the flag; the first
        1.0 is the filter's own, the executive's comes after RequestData returned)."""
        alg = make()
        normal = progress_events(alg)
        self.assertGreater(size(alg.GetOutputDataObject(0)), 0, alg.GetClassName())
        self.assertEqual((normal[0], normal[-2:]), (0.0, [1.0, 1.0]), alg.GetClassName())
        for p in sorted(set(normal) - {0.0}):
            alg = make()
            progress_events(alg, abort_from=p)
            self.assertEqual(size(alg.GetOutputDataObject(0)), 0,
                             "%s aborted at %g of %r" % (alg.GetClassName(), p, normal))
            progress_events(alg)  # the flag does not outlive the abort: the next update is whole
            self.assertGreater(size(alg.GetOutputDataObject(0)), 0, alg.GetClassName())

    def test_tetrahedral_filters(self):
        # gumConvexify aborted at progress 0.85-0.9 (after the core's last check) kept its
        # cells; so did gumCleanTetrahedra, gumMeshProperties, gumTetrahedralize and
        # gumEdgeCollapse aborted at their last reports
        mesh = generated(2, 400)
        conv = gum.gumConvexify()
        conv.SetInputData(mesh)
        conv.Update()
        cells = lambda d: d.GetNumberOfCells()
        for cls, grid in ((gum.gumConvexify, mesh), (gum.gumCleanTetrahedra, mesh),
                          (gum.gumMeshProperties, mesh), (gum.gumTetrahedralize, mesh),
                          (gum.gumEdgeCollapse, conv.GetOutput()),
                          (gum.gumVisibilitySortFilter, mesh)):
            def make(cls=cls, grid=grid):
                alg = cls()
                alg.SetInputData(grid)
                return alg
            self.check(make, cells)

        def source():
            src = gum.gumMeshSource()
            src.SetTargetNumberOfCells(300)
            return src
        self.check(source, cells)

    def test_image_source(self):
        # gumImageSource ignored abort
        def source():
            src = gum.gumImageSource()
            src.SetDimensions(24, 20, 16)
            return src
        self.check(source, lambda d: d.GetNumberOfPoints())


if __name__ == "__main__":
    unittest.main(verbosity=2)
