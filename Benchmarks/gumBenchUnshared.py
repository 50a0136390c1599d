#!/usr/bin/env python3
"""Meshes whose cells share no points against their merged twin (issue 15 item 1): the frame
time of gum's mappers on the same cells with merged points and with every cell owning its own
copies of its points (bit-identical coordinates, as discontinuous-Galerkin and FEM exports write
them; the mappers pair such faces by position, gum::TetMesh::FaceMatching::ByPosition).

For each size N of the sphere-distance cube (gumMeshSource SPHERE_DISTANCE, seed 1) and each
renderer (gum-exact: gumPreIntegratedProjectedTetrahedraMapper in EXACT mode; gum-ray-cast:
gumTetrahedralRayCastMapper, EXACT integration), the merged and the unshared mesh are drawn in
windows of their own, in one run and interleaved:

* the first frame of a fresh mapper (adjacency by position, per-cell data, tables, upload, first
  sort, draw), merged and unshared one after the other;
* then `repeats` rounds, each turning every camera by 0.5 degrees (a new visibility order every
  frame) and drawing one frame of every case, so the load of this shared machine falls on all
  of them alike; the median of those frames.

Times are both wall time and processor time of the whole process (llvmpipe draws in threads of
this process, so processor time includes the draw; on a loaded machine it is the steadier
figure). sort_s is the PT mapper's GetLastSortTime (first frame; median of the later frames).
ratio columns: unshared over merged, per renderer and size (target <= 1.3).

    usage: gumBenchUnshared.py [repeats=5] [maxCells=200000] [--cells N ...] [--size S]
                               [--renderers gum-exact gum-ray-cast]

CSV on stdout, progress on stderr."""
import argparse
import csv
import os
import statistics
import sys
import time

import numpy as np

from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellArray, vtkUnstructuredGrid

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gumBenchMapper as B  # noqa: E402  (mesh, property, windows, camera of the mapper bench)

LADDER = [10000, 50000, 200000, 1000000]
COLUMNS = ["renderer", "cells", "points", "twin", "width", "first_wall_s", "first_cpu_s",
           "first_sort_s", "frame_median_wall_s", "frame_median_cpu_s", "sort_median_s",
           "frames", "first_cpu_ratio", "frame_cpu_ratio", "frame_wall_ratio", "load1"]


def unshared(grid):
    """`grid` with every cell given its own copies of its points: coordinates copied bit for
    bit, point data copied, cell data shared."""
    conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).astype(np.int64)
    pts = vtk_to_numpy(grid.GetPoints().GetData())
    out = vtkUnstructuredGrid()
    p = vtkPoints()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(pts[conn]), deep=1))
    out.SetPoints(p)
    cells = vtkCellArray()
    n = grid.GetNumberOfCells()
    cells.SetData(numpy_to_vtkIdTypeArray(np.arange(0, 4 * n + 1, 4, dtype=np.int64), deep=1),
                  numpy_to_vtkIdTypeArray(np.arange(4 * n, dtype=np.int64), deep=1))
    out.SetCells(VTK_TETRA, cells)
    pd = grid.GetPointData()
    for a in range(pd.GetNumberOfArrays()):
        arr = pd.GetArray(a)
        v = numpy_to_vtk(np.ascontiguousarray(vtk_to_numpy(arr)[conn]), deep=1)
        v.SetName(arr.GetName())
        out.GetPointData().AddArray(v)
        if pd.GetScalars() is not None and arr.GetName() == pd.GetScalars().GetName():
            out.GetPointData().SetActiveScalars(arr.GetName())
    out.GetCellData().ShallowCopy(grid.GetCellData())
    return out


def load1():
    return os.getloadavg()[0]


def timed(win):
    w, c = time.perf_counter(), time.process_time()
    win.Render()
    win.WaitForCompletion()
    return time.perf_counter() - w, time.process_time() - c


def sort_time(mapper):
    return mapper.GetLastSortTime() if hasattr(mapper, "GetLastSortTime") else float("nan")


def run_size(n, renderers, repeats, size, out):
    t = time.perf_counter()
    merged = B.make_mesh("SphereDistance", n)
    split = unshared(merged)
    b = merged.GetBounds()
    diagonal = sum((b[2 * k + 1] - b[2 * k]) ** 2 for k in range(3)) ** 0.5
    prop = B.make_property("smooth", merged.GetPointData().GetScalars().GetRange(), diagonal)
    B.log("%d tets, %d / %d points (%.1f s)" % (merged.GetNumberOfCells(),
                                               merged.GetNumberOfPoints(),
                                               split.GetNumberOfPoints(),
                                               time.perf_counter() - t))
    cases = []
    for name in renderers:
        for twin, mesh in (("merged", merged), ("unshared", split)):
            made = B.make_mapper(name)
            if made is None:
                continue
            mapper = made[0]
            win, ren = B.volume_window(mapper, mesh, prop, "persp", size)
            wall, cpu = timed(win)
            cases.append({"name": name, "twin": twin, "mesh": mesh, "mapper": mapper,
                          "win": win, "ren": ren, "first": (wall, cpu),
                          "first_sort": sort_time(mapper), "wall": [], "cpu": [], "sort": []})
            B.log("  %-13s %-8s first frame %.3f s (cpu %.3f s, sort %.3f s)" % (
                name, twin, wall, cpu, cases[-1]["first_sort"]))
    for _ in range(repeats):
        for c in cases:
            c["ren"].GetActiveCamera().Azimuth(0.5)
            c["ren"].ResetCameraClippingRange(c["mesh"].GetBounds())
            wall, cpu = timed(c["win"])
            c["wall"].append(wall)
            c["cpu"].append(cpu)
            c["sort"].append(sort_time(c["mapper"]))
    med = statistics.median
    rows = {}
    for c in cases:
        B.close_window(c["win"], c["ren"], c["mapper"])
        rows[(c["name"], c["twin"])] = c
    w = csv.writer(out, lineterminator="\n")
    for (name, twin), c in rows.items():
        m = rows.get((name, "merged"))

        def ratio(key, idx=None):
            if m is None:
                return float("nan")
            a = c[key] if idx is None else c[key][idx]
            z = m[key] if idx is None else m[key][idx]
            a = med(a) if isinstance(a, list) else a
            z = med(z) if isinstance(z, list) else z
            return a / z if z > 0 else float("nan")

        w.writerow([name, c["mesh"].GetNumberOfCells(), c["mesh"].GetNumberOfPoints(), twin, size,
                    "%.4f" % c["first"][0], "%.4f" % c["first"][1], "%.4f" % c["first_sort"],
                    "%.4f" % med(c["wall"]), "%.4f" % med(c["cpu"]), "%.4f" % med(c["sort"]),
                    len(c["wall"]), "%.3f" % ratio("first", 1), "%.3f" % ratio("cpu"),
                    "%.3f" % ratio("wall"), "%.1f" % load1()])
        B.log("  %-13s %-8s median %.3f s (cpu %.3f s, sort %.4f s); unshared / merged cpu: "
              "first %.2f, frame %.2f" % (name, twin, med(c["wall"]), med(c["cpu"]),
                                         med(c["sort"]), ratio("first", 1), ratio("cpu")))
    out.flush()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("repeats", nargs="?", type=int, default=5)
    ap.add_argument("max_cells", nargs="?", type=int, default=200000)
    ap.add_argument("--cells", type=int, nargs="+")
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--renderers", nargs="+", default=["gum-exact", B.GUM_RAY_CAST],
                    choices=["gum-exact", B.GUM_RAY_CAST])
    args = ap.parse_args(argv)
    cells = args.cells or [c for c in LADDER if c <= args.max_cells]
    win, _ = B.make_window(64)
    win.Render()
    B.log("GL_RENDERER: " + B.gl_renderer_string(win))
    csv.writer(sys.stdout, lineterminator="\n").writerow(COLUMNS)
    for n in cells:
        run_size(n, args.renderers, max(1, args.repeats), args.size, sys.stdout)
    win.Finalize()
    return 0


if __name__ == "__main__":
    sys.exit(main())
