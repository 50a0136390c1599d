#!/usr/bin/env python3
"""Memory and processor time of gumVisibilitySortFilter on N separate particle tets (issue 14
item 5: 10^6 disjoint tets cost ~220 B per occlusion constraint): tets of edge 0.4 at random
positions (seed 7) in a cube of side N^(1/3), perspective view from outside the cube, default
MPVOC with occlusion Auto. Each N runs in its own process, so the peak resident size is that
one sort's (plus Python and VTK, measured before the sort as base_mb).

    usage: gumBenchSortParticles.py [REPEATS] [MAX_N]   (default 300000; CSV on stdout)

REPEATS is accepted for scripts/benchmark.sh's convention (`script repeats [maxCells]`) and not
used: each size runs once, in its own process.

Columns: n, constraints (occlusion edges), cpu_s (processor time of Update), peak_mb,
base_mb, bytes_per_constraint ((peak - base) / constraints)."""
import resource
import subprocess
import sys
import time

COLUMNS = ["n", "constraints", "cpu_s", "peak_mb", "base_mb", "bytes_per_constraint"]


def one(n):
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellArray, vtkUnstructuredGrid

    import gum
    rng = np.random.default_rng(7)
    side = n ** (1.0 / 3.0)
    corner = 0.4 * np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    centres = rng.uniform(0, side, size=(n, 3))
    grid = vtkUnstructuredGrid()
    points = vtkPoints()
    points.SetData(numpy_to_vtk((centres[:, None, :] + corner[None, :, :]).reshape(-1, 3), deep=1))
    grid.SetPoints(points)
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(np.arange(0, 4 * n + 1, 4, dtype=np.int64), deep=1),
                  numpy_to_vtkIdTypeArray(np.arange(4 * n, dtype=np.int64), deep=1))
    grid.SetCells(VTK_TETRA, cells)
    base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    sort = gum.gumVisibilitySortFilter()
    sort.SetInputData(grid)
    sort.SetCameraPosition(-0.7 * side, -0.5 * side, 2.5 * side)
    sort.SetCameraFocalPoint(0.5 * side, 0.5 * side, 0.5 * side)
    start = time.process_time()
    sort.Update()
    cpu = time.process_time() - start
    k = int(sort.GetOutput().GetFieldData().GetArray("gumNumberOfOcclusionEdges").GetValue(0))
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    print(",".join(str(v) for v in (n, k, "%.3f" % cpu, "%.0f" % peak, "%.0f" % base,
                                      "%.1f" % ((peak - base) * 1048576.0 / max(k, 1)))))


def main():
    if len(sys.argv) > 2 and sys.argv[1] == "--one":
        one(int(sys.argv[2]))
        return
    max_n = int(sys.argv[2]) if len(sys.argv) > 2 else 300000
    print(",".join(COLUMNS), flush=True)
    for n in (1000, 10000, 100000, 300000, 1000000):
        if n > max_n:
            break
        out = subprocess.run([sys.executable, __file__, "--one", str(n)], capture_output=True,
                             text=True, check=True).stdout
        print(out.strip().splitlines()[-1], flush=True)


if __name__ == "__main__":
    main()
