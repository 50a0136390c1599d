#!/usr/bin/env python3
"""Issue 14 item 5 (bounded cost on legal input): the cases the outside trial found superlinear
or unfinished, each measured in its own process (processor time of the step, all threads; peak
resident size of the process). Results and their reading: Documentation/robustness.md, "Bounded
cost"; the last run: Documentation/benchmarks/gumBenchBoundedCost.csv.

Cases (column `case`, parameter `n`):
  reference_tf     gumReferenceRenderer's first Update, 64x64, a 5 k-tet trefoil tube, an opacity
                   function of n nodes (alternating 0.05 / 0.3 over the range; 3 colour nodes):
                   the trial's n^2 (1 k 6.4 s, 2 k 25 s, 4 k 99 s, 100 k unfinished)
  mapper_exact_tf  the same scene's first frame with gumPreIntegratedProjectedTetrahedraMapper,
  mapper_pt_tf     EXACT (no table; at most 21845 control points) and THESIS_PT (3D table; at
                   most 4096 control points at its default 128^2 x 64: beyond, an error, ok 0)
  table2d          gumPreIntegrationTable EXACT_2D, n x n nodes, length 1 (`length` column) or
                   1e12 (a huge length: every entry as deep as the truncation)
  sort_particles   gumVisibilitySortFilter on n separate tets (gumBenchSortParticles.py's scene)
  mapper_particles EXACT's first frame (sort included) on the same n separate tets, 256x256

    usage: gumBenchBoundedCost.py [--quick] [--only CASE ...] [--timeout S]
           (CSV on stdout, needs a display:
           run under scripts/with-xvfb.sh; --quick leaves out 100 k nodes, 1 M particles (sort and
           mapper) and 2048^2 at 1e12)
"""
import argparse
import os
import resource
import subprocess
import sys
import time

COLUMNS = ["case", "n", "length", "cpu_s", "wall_s", "peak_mb", "ok", "note"]
HERE = os.path.dirname(os.path.abspath(__file__))


def peak_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def tf_property(n, lo, hi):
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty
    import numpy as np
    ctf = vtkColorTransferFunction()
    ctf.AddRGBPoint(lo, 0.2, 0.3, 0.8)
    ctf.AddRGBPoint(0.5 * (lo + hi), 0.9, 0.9, 0.9)
    ctf.AddRGBPoint(hi, 0.7, 0.0, 0.1)
    # one sort for all nodes: vtkPiecewiseFunction::AddPoint sorts after every point (VTK 9.2),
    # which makes building the function itself quadratic (16 k points: minutes)
    nodes = np.empty(2 * n)
    nodes[0::2] = np.linspace(lo, hi, n)
    nodes[1::2] = np.where(np.arange(n) % 2 == 0, 0.05, 0.3)
    otf = vtkPiecewiseFunction()
    otf.FillFromDataPointer(n, nodes)
    prop = vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(0.5)
    return prop


def trefoil():
    import gum
    src = gum.gumMeshSource()
    src.SetMeshType(gum.gumMeshSource.TREFOIL_TUBE)
    src.SetTargetNumberOfCells(5000)
    src.SetSeed(1)
    src.Update()
    return src.GetOutput()


def first_frame(mapper, grid, prop, size):
    """Processor and wall time of the first Render of a fresh window; (cpu, wall, ok)."""
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
    from vtkmodules.vtkCommonCore import vtkCommand
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume
    errors = []
    mapper.AddObserver(vtkCommand.ErrorEvent, lambda *a: errors.append(1))
    mapper.SetInputData(grid)
    vol = vtkVolume()
    vol.SetMapper(mapper)
    vol.SetProperty(prop)
    ren = vtkRenderer()
    ren.AddVolume(vol)
    win = vtkRenderWindow()
    win.SetSize(size, size)
    win.AddRenderer(ren)
    ren.ResetCamera(grid.GetBounds())
    ren.GetActiveCamera().Azimuth(20.0)
    ren.GetActiveCamera().Elevation(15.0)
    ren.ResetCameraClippingRange(grid.GetBounds())
    win.Initialize()
    c0, w0 = time.process_time(), time.time()
    win.Render()
    return time.process_time() - c0, time.time() - w0, not errors


def particles(n):
    sys.path.insert(0, HERE)
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellArray, vtkUnstructuredGrid
    rng = np.random.default_rng(7)
    side = n ** (1.0 / 3.0)
    corner = 0.4 * np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    centres = rng.uniform(0, side, size=(n, 3))
    grid = vtkUnstructuredGrid()
    points = vtkPoints()
    xyz = (centres[:, None, :] + corner[None, :, :]).reshape(-1, 3)
    points.SetData(numpy_to_vtk(xyz, deep=1))
    grid.SetPoints(points)
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(np.arange(0, 4 * n + 1, 4, dtype=np.int64), deep=1),
                  numpy_to_vtkIdTypeArray(np.arange(4 * n, dtype=np.int64), deep=1))
    grid.SetCells(VTK_TETRA, cells)
    s = numpy_to_vtk(xyz[:, 0] / side, deep=1)
    s.SetName("s")
    grid.GetPointData().SetScalars(s)
    return grid, side


def one(case, n, length):
    import gum
    from vtkmodules.vtkRenderingCore import vtkCamera
    note = ""
    if case == "reference_tf":
        grid = trefoil()
        lo, hi = grid.GetPointData().GetScalars().GetRange()
        r = gum.gumReferenceRenderer()
        r.SetVolumeProperty(tf_property(n, lo, hi))
        b = grid.GetBounds()
        cam = vtkCamera()
        cam.SetFocalPoint((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2)
        cam.SetPosition(b[1] + 2 * (b[1] - b[0]), b[3] + (b[3] - b[2]), b[5] + 3 * (b[5] - b[4]))
        r.SetCamera(cam)
        r.SetSize(64, 64)
        r.SetInputData(grid)
        c0, w0 = time.process_time(), time.time()
        r.Update()
        cpu, wall = time.process_time() - c0, time.time() - w0
        ok = r.GetOutput().GetNumberOfPoints() > 0
    elif case in ("mapper_exact_tf", "mapper_pt_tf"):
        grid = trefoil()
        lo, hi = grid.GetPointData().GetScalars().GetRange()
        m = gum.gumPreIntegratedProjectedTetrahedraMapper()
        m.SetMode(0 if case == "mapper_exact_tf" else 1)
        cpu, wall, ok = first_frame(m, grid, tf_property(n, lo, hi), 128)
        note = "%d control points" % m.GetLastNumberOfControlPoints()
    elif case == "table2d":
        from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
        from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty
        ctf = vtkColorTransferFunction()
        for s, rgb in ((0.0, (0.2, 0.3, 0.8)), (0.5, (0.9, 0.9, 0.9)), (1.0, (0.7, 0.0, 0.1))):
            ctf.AddRGBPoint(s, *rgb)
        otf = vtkPiecewiseFunction()
        for s, o in ((0.0, 0.0), (0.3, 0.5), (0.6, 0.1), (1.0, 0.9)):
            otf.AddPoint(s, o)
        prop = vtkVolumeProperty()
        prop.SetColor(ctf)
        prop.SetScalarOpacity(otf)
        t = gum.gumPreIntegrationTable()
        t.SetVolumeProperty(prop)
        t.SetMethod(t.EXACT_2D)
        t.SetScalarResolution(n)
        t.SetLength(length)
        c0, w0 = time.process_time(), time.time()
        ok = t.Update()
        cpu, wall = time.process_time() - c0, time.time() - w0
    elif case == "sort_particles":
        grid, side = particles(n)
        sort = gum.gumVisibilitySortFilter()
        sort.SetInputData(grid)
        sort.SetCameraPosition(-0.7 * side, -0.5 * side, 2.5 * side)
        sort.SetCameraFocalPoint(0.5 * side, 0.5 * side, 0.5 * side)
        c0, w0 = time.process_time(), time.time()
        sort.Update()
        cpu, wall = time.process_time() - c0, time.time() - w0
        k = sort.GetOutput().GetFieldData().GetArray("gumNumberOfOcclusionEdges")
        ok = k is not None
        note = "%d occlusion constraints" % (k.GetValue(0) if k else -1)
    elif case == "mapper_particles":
        grid, side = particles(n)
        m = gum.gumPreIntegratedProjectedTetrahedraMapper()
        cpu, wall, ok = first_frame(m, grid, tf_property(4, 0.0, 1.0), 256)
    else:
        raise ValueError(case)
    print(",".join(str(v) for v in (case, n, length, "%.3f" % cpu, "%.3f" % wall,
                                      "%.0f" % peak_mb(), int(bool(ok)), note)), flush=True)


PLAN = [("reference_tf", n, 0) for n in (1000, 2000, 4000, 100000)] + \
       [("mapper_exact_tf", n, 0) for n in (1000, 2000, 4000)] + \
       [("mapper_pt_tf", n, 0) for n in (1000, 2000, 4000, 100000)] + \
       [("table2d", 1024, 1.0), ("table2d", 4096, 1.0), ("table2d", 1024, 1e12),
        ("table2d", 2048, 1e12)] + \
       [("sort_particles", n, 0) for n in (100000, 1000000)] + \
       [("mapper_particles", n, 0) for n in (100000, 1000000)]
LARGE = {("reference_tf", 100000), ("mapper_pt_tf", 100000), ("sort_particles", 1000000),
         ("table2d", 2048), ("mapper_particles", 1000000)}


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "--one":
        one(sys.argv[2], int(sys.argv[3]), float(sys.argv[4]))
        return
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--only", nargs="+", default=None)
    ap.add_argument("--timeout", type=int, default=400, help="wall seconds per case")
    args = ap.parse_args()
    print(",".join(COLUMNS), flush=True)
    for case, n, length in PLAN:
        if args.only and case not in args.only:
            continue
        if args.quick and (case, n) in LARGE:
            continue
        try:
            p = subprocess.run([sys.executable, __file__, "--one", case, str(n), repr(length)],
                               capture_output=True, text=True, timeout=args.timeout)
        except subprocess.TimeoutExpired:
            print("%s,%d,%g,nan,nan,nan,0,not finished in %d s wall" % (case, n, length,
                                                                       args.timeout), flush=True)
            continue
        rows = [l for l in p.stdout.splitlines() if l.startswith(case + ",")]
        last = (p.stderr.strip().splitlines() or [""])[-1].replace(",", ";")[:120]
        print(rows[-1] if rows else "%s,%d,%g,nan,nan,nan,0,exit %d: %s" % (
            case, n, length, p.returncode, last), flush=True)


if __name__ == "__main__":
    main()
