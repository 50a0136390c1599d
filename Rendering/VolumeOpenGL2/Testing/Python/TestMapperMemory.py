#!/usr/bin/env python3
"""The PT mapper's memory accounting at 1 M tets (issue 15 item 2): the bytes per tet it reports
by category (GetMemoryInBytes) against what the process holds (malloc's bytes in use and VmRSS
after handing free pages back) and its peak (VmHWM, reset before the frame through
/proc/self/clear_refs), so that neither the accounting nor the budget can regress silently.

Two frames of one mapper in one window, after a first frame of a small mesh (the window and
llvmpipe's compiled shaders, about 90 MB that do not grow with the mesh, are held before):

1. every cell prepared and uploaded but culled (opacity zero below the top 0.001 of the range):
   the held bytes equal the reported host + GPU bytes (on Mesa llvmpipe the GPU's buffers are
   this process's memory) within 5 % + 10 MB: nothing per cell is left out of the report;
   and the peak of that first frame (the adjacency build's face records, freed before the
   per-cell data are built; the upload's staging copy of the corners on top of what it keeps;
   each host copy is freed once on the GPU)
   stays within its budget; the host's per-cell data is down
   to the functions and valid flags (the points, triangles and planes freed once uploaded);
2. a smooth ramp that draws every cell: what llvmpipe's rasterizer keeps per drawn triangle
   (vertex and bin data; a GPU's own memory elsewhere, and different from run to run: the peak
   over both frames is printed, 460-540 B/tet) comes on top, so this frame checks the reported
   bytes per tet only."""
import ctypes
import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import pt_scenes as S  # noqa: E402

import gum  # noqa: E402

CELLS = int(os.environ.get("GUM_MEMORY_TEST_CELLS", "1000000"))
# budgets in bytes per tet, measured at 976 k tets (Documentation/algorithms/
# projected-tetrahedra.md, "Memory"): about 10 % above the figures
REPORTED_BUDGET = 250.0  # measured 229.8 (every cell drawn; 345.1 before the host copies went)
# the host's per-cell data after the upload: the functions (32) and valid flags (1); with the
# host copies of the points, triangles and planes kept (before issue 15 item 2) it was 148.4
CELL_DATA_BUDGET = 40.0
# the first (culled) frame's peak above the process before it: 252.4 since the sort's phase I
# runs before the per-cell data are built and the upload frees the sort's work tables and the
# planes before the functions' GPU copy (301.8 before, when the adjacency build's face records
# met the per-cell host data; 414.1 before the upload freed each host copy once on the GPU)
PEAK_BUDGET = 280.0
AGREEMENT = 0.05
SLACK_MB = 10.0


class MallInfo2(ctypes.Structure):
    _fields_ = [(name, ctypes.c_size_t) for name in (
        "arena", "ordblks", "smblks", "hblks", "hblkhd", "usmblks", "fsmblks", "uordblks",
        "fordblks", "keepcost")]


def libc():
    try:
        c = ctypes.CDLL("libc.so.6")
        c.mallinfo2.restype = MallInfo2
        return c
    except (OSError, AttributeError):
        return None


LIBC = libc()


def held_bytes():
    """malloc's bytes in use (glibc mallinfo2), or VmRSS after malloc_trim where that is
    missing (glibc keeps freed large blocks in the heap once its mmap threshold has grown)."""
    if LIBC is not None:
        LIBC.malloc_trim(0)
        m = LIBC.mallinfo2()
        return float(m.uordblks + m.hblkhd)
    return status_kb("VmRSS") * 1024.0


def status_kb(field):
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(field + ":"):
                return float(line.split()[1])
    raise RuntimeError("no %s in /proc/self/status" % field)


def reset_peak():
    """Resets VmHWM to the current VmRSS (Linux 4.0 and later); False where it cannot."""
    if LIBC is not None:
        LIBC.malloc_trim(0)
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
        return True
    except OSError:
        return False


def accounting_problem(reported, held, cells):
    """Why the reported bytes do not account for the held bytes (None when they do)."""
    tolerance = AGREEMENT * reported + SLACK_MB * 1048576.0
    if abs(held - reported) > tolerance:
        return "held %.1f B/tet, reported %.1f B/tet (tolerance %.1f B/tet)" % (
            held / cells, reported / cells, tolerance / cells)
    return None


def budget_problem(per_tet, budget, what):
    if per_tet > budget:
        return "%s %.1f B/tet over the budget of %.0f B/tet" % (what, per_tet, budget)
    return None


def set_opacity(prop, points):
    otf = prop.GetScalarOpacity()
    otf.RemoveAllPoints()
    for s, o in points:
        otf.AddPoint(s, o)


class TestMapperMemory(unittest.TestCase):
    def test_reported_bytes_per_tet(self):
        grid = S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, CELLS, 0.1)
        n = grid.GetNumberOfCells()
        lo, hi = grid.GetPointData().GetScalars().GetRange()
        mapper = gum.gumPreIntegratedProjectedTetrahedraMapper()
        prop = S.two_rings()
        scene = S.Scene(S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, 2000, 0.1), prop,
                        S.camera(parallel=True), size=(64, 64), mode=0, mapper=mapper)
        scene.render()
        mapper.SetInputData(grid)
        # 1. everything prepared and uploaded, (almost) nothing drawn
        set_opacity(prop, ((lo - 1.0, 0.0), (hi - 1e-3 * (hi - lo), 0.0), (hi, 0.5)))
        held0 = held_bytes()
        rss0 = status_kb("VmRSS") * 1024.0
        can_reset = reset_peak()
        scene.render()
        first_peak = (status_kb("VmHWM") * 1024.0 - rss0) / n
        held = held_bytes() - held0
        self.assertGreater(mapper.GetLastCulledCells(), 0.99 * n)
        cats = {mapper.GetMemoryCategoryName(c): mapper.GetMemoryInBytes(c)
                for c in range(mapper.NUMBER_OF_MEMORY_CATEGORIES)}
        reported = mapper.GetHostMemoryInBytes() + mapper.GetGPUMemoryInBytes()
        print("%d tets (input mesh %.1f B/tet), culled frame: reported %.1f B/tet (%s), "
              "held %.1f B/tet" % (n, grid.GetActualMemorySize() * 1024.0 / n, reported / n,
                                   ", ".join("%s %.1f" % (k, v / n) for k, v in cats.items()),
                                   held / n))
        print("first frame's peak %.1f B/tet above the process before it%s" % (
            first_peak, "" if can_reset else " (VmHWM not reset)"))
        self.assertEqual(reported, sum(cats.values()))
        for name in ("mesh model", "cell data", "sort", "GPU cell data"):
            self.assertGreater(cats[name], 0, name + " reported")
        # the points, triangles and planes were freed once uploaded (EXACT)
        self.assertIsNone(budget_problem(cats["cell data"] / n, CELL_DATA_BUDGET, "cell data"))
        self.assertEqual(cats["device host copies"], 0)
        if "llvmpipe" in mapper.GetRendererString():
            self.assertIsNone(accounting_problem(reported, held, n))
        else:
            # a GPU keeps the GPU categories in its own memory (its driver may shadow them):
            # the process holds at least the host categories
            host = mapper.GetHostMemoryInBytes()
            self.assertGreaterEqual(held, host - AGREEMENT * host - SLACK_MB * 1048576.0)
        # 2. every cell drawn: the budgets
        set_opacity(prop, ((lo, 0.05), (hi, 0.5)))
        scene.render()
        self.assertGreater(mapper.GetLastDrawnCells(), 0.99 * n)
        reported = mapper.GetHostMemoryInBytes() + mapper.GetGPUMemoryInBytes()
        peak = (status_kb("VmHWM") * 1024.0 - rss0) / n
        # (llvmpipe's rasterizer memory varies from run to run: printed, not held to a budget)
        print("drawn frame: reported %.1f B/tet, peak over both frames %.1f B/tet above the "
              "process before them" % (reported / n, peak))
        self.assertIsNone(budget_problem(reported / n, REPORTED_BUDGET, "reported"))
        if can_reset:
            self.assertIsNone(budget_problem(first_peak, PEAK_BUDGET, "first frame's peak"))
        # negative controls: a report that missed the GPU's per-cell data, a budget a few
        # bytes per tet too small, and the host copies kept after the upload (their 115.4
        # B/tet on top of the cell data's 33.0, measured before they were freed) are rejected
        culled = sum(cats.values())
        measured = held if "llvmpipe" in mapper.GetRendererString() else culled
        self.assertIsNotNone(accounting_problem(culled - cats["GPU cell data"], measured, n))
        self.assertIsNotNone(budget_problem(reported / n, 0.95 * reported / n, "reported"))
        self.assertIsNotNone(budget_problem(cats["cell data"] / n + 115.4, CELL_DATA_BUDGET,
                                            "cell data"))
        self.assertIsNotNone(budget_problem(reported / n + 115.4, REPORTED_BUDGET, "reported"))
        # and the first frame's peak as it was before the sort's phase I came first (301.8
        # B/tet) and before the upload freed the host copies one by one (414.1) is over budget
        self.assertIsNotNone(budget_problem(301.8, PEAK_BUDGET, "first frame's peak"))
        self.assertIsNotNone(budget_problem(414.1, PEAK_BUDGET, "first frame's peak"))


if __name__ == "__main__":
    unittest.main(verbosity=2)
