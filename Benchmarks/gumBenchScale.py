#!/usr/bin/env python3
"""Scale: 100 k to 10 M tetrahedra on this machine (issue 15 item 2 and its Benchmark section).

Every configuration runs in a process of its own (this script started again with --child), so
that each has its own memory peak; the driver collects one CSV row per configuration:

* stage `write`: gumMeshSource's trefoil tube (non-convex, seed 1) written to a .vtu (binary,
  appended, uncompressed) and the file's size; the render rows with --from-vtu read it back;
* stage `render`: a renderer draws the mesh offscreen (512², perspective, the smooth ramp of
  gumBenchMapper.py): the first frame of a fresh mapper (per-cell data, adjacency, first sort,
  upload, draw) and then `frames` frames with the camera turned by 0.5° each (a new visibility
  order every frame), their median; wall and processor time (all threads: llvmpipe's too).
  Renderers: gum-exact (gumPreIntegratedProjectedTetrahedraMapper, EXACT) and vtk-pt
  (vtkProjectedTetrahedraMapper, what ParaView's "Volume" uses for unstructured grids); twins:
  merged (the source's shared points) and unshared (every cell its own bit-identical copies of
  its points, as vtkShrinkFilter with factor 1 writes them);
* stage `pvbatch`: ParaView's *gum Volume* representation under pvbatch, on 1 rank or under
  `mpirun --oversubscribe -np 2 pvbatch --symmetric` (gumMeshSource makes the whole mesh on
  rank 0, RedistributeDataSet spreads it, the view composites in visibility order; FXAA off as
  in Plugin/Testing/TestVolumeMPI.py): first frame and median frame on rank 0, the peak of
  each rank;
* stages `convexify` and `edge-collapse`: gumConvexify (TetGen in its child process, TimeLimit
  and MemoryLimit as given) and then gumEdgeCollapse of its output (MULTIPLE_CHOICE, midpoint,
  --reduction of the real cells): wall and processor time, cells out.

Memory columns, all over the input mesh's cells: mesh_B_per_tet (vtkUnstructuredGrid's
GetActualMemorySize of the input), peak_B_per_tet (getrusage ru_maxrss of the whole process:
Python, VTK, the mesh and everything the stage made), stage_peak_B_per_tet (VmHWM reset through
/proc/self/clear_refs just before the stage, minus VmRSS then: what the stage itself added at
its peak, the mesh it was handed not counted), child_peak_MB (ru_maxrss of the child processes:
the TetGen run of gumConvexify; a forked child counts the parent's pages it touches; its
processor time in child_cpu_s), and for gum-exact the mapper's GetMemoryInBytes per category
after the last frame (mem_* columns), their sum (mem_reported) and first_phase_peaks: the first
frame's VmHWM above the mesh at each of the mapper's progress steps ("progress:B/tet"; cell data
0.3, tables 0.4, sort 0.85, upload 0.95, drawn 1). The mapper's budget (issue 15):
mem_reported <= 250 B/tet. The render rows' first frame follows a warm-up frame of a 2 k-tet
mesh in the same window and mapper (the context and shaders: fixed costs).

    usage: gumBenchScale.py [repeats=3] [maxCells=1000000] [--tets N ...]
                            [--stages write render pvbatch convexify edge-collapse]
                            [--renderers gum-exact vtk-pt] [--twins merged unshared]
                            [--ranks 1 2] [--pvbatch-max N] [--filters-max N]
                            [--from-vtu DIR] [--size S] [--timeout S]

repeats is the number of timed frames after the first. Default: 100 k .. maxCells of the ladder
100 k, 300 k, 1 M, 3 M, 10 M, the render stage only. CSV on stdout (the header first, a row as
each configuration ends), progress on stderr. scripts/benchmark.sh runs it as
`gumBenchScale.py REPEATS [MAXCELLS]`; the committed run is in Documentation/benchmarks/README.md.
"""
import argparse
import csv
import json
import os
import resource
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
LADDER = [100000, 300000, 1000000, 3000000, 10000000]
STAGES = ["write", "render", "pvbatch", "convexify", "edge-collapse"]
RENDERERS = ["gum-exact", "vtk-pt"]
TWINS = ["merged", "unshared"]
MEM_NAMES = ["mesh_model", "cell_data", "sort", "tables", "device_host_copies",
             "gpu_cell_data", "gpu_tables", "gpu_images"]
COLUMNS = (["stage", "renderer", "twin", "ranks", "target", "cells", "points", "width",
            "status", "source", "warmup_s", "read_s", "write_s", "file_MB", "first_wall_s", "first_cpu_s",
            "first_sort_s", "frame_wall_s", "frame_cpu_s", "sort_s", "frames", "stage_wall_s",
            "stage_cpu_s", "cells_out", "imaginary_cells", "mesh_B_per_tet",
            "stage_peak_B_per_tet", "peak_MB", "peak_B_per_tet", "child_peak_MB", "child_cpu_s"]
           + ["mem_" + n for n in MEM_NAMES] + ["mem_reported", "first_phase_peaks", "gl_renderer", "load1",
                                                "commit"])


def log(*a):
    print(*a, file=sys.stderr, flush=True)


# ---- memory of this process --------------------------------------------------------------------

def status_kb(field):
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(field + ":"):
                return float(line.split()[1])
    return float("nan")


def trim():
    try:
        import ctypes
        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except (OSError, AttributeError):
        pass


def reset_peak():
    """VmHWM := VmRSS (Linux >= 4.0); returns VmRSS in bytes after handing free pages back."""
    trim()
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
    except OSError:
        pass
    return status_kb("VmRSS") * 1024.0


def stage_peak(rss0):
    return status_kb("VmHWM") * 1024.0 - rss0


def process_peak():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024.0


def children_peak():
    return resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024.0


def children_cpu():
    """Processor seconds of the ended child processes (gumConvexify's TetGen run)."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def emit(row):
    print("ROW " + json.dumps(row), flush=True)


# ---- the meshes ----------------------------------------------------------------------------------

def vtu_path(directory, target):
    return os.path.join(directory, "gumBenchScale-trefoil-%d.vtu" % target)


def make_mesh(target):
    import gum
    src = gum.gumMeshSource()
    src.SetMeshType(gum.gumMeshSource.TREFOIL_TUBE)
    src.SetTargetNumberOfCells(target)
    src.SetSeed(1)
    src.Update()
    mesh = src.GetOutput()
    out = type(mesh)()
    out.ShallowCopy(mesh)
    return out


def read_vtu(path):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    mesh = r.GetOutput()
    out = type(mesh)()
    out.ShallowCopy(mesh)
    if out.GetPointData().GetScalars() is None and out.GetPointData().GetNumberOfArrays() > 0:
        out.GetPointData().SetActiveScalars(out.GetPointData().GetArrayName(0))
    return out


def child_write(args):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    mesh = make_mesh(args.tets)
    n = mesh.GetNumberOfCells()
    rss0 = reset_peak()
    path = vtu_path(args.vtu_dir, args.tets)
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(mesh)
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOff()
    w.SetCompressorTypeToNone()
    w.SetHeaderTypeToUInt64()
    t, c = time.perf_counter(), time.process_time()
    ok = w.Write()
    row = {"stage": "write", "cells": n, "points": mesh.GetNumberOfPoints(),
           "status": "ok" if ok else "write failed", "source": path,
           "write_s": time.perf_counter() - t, "stage_cpu_s": time.process_time() - c,
           "file_MB": os.path.getsize(path) / 1048576.0 if ok else float("nan"),
           "mesh_B_per_tet": mesh.GetActualMemorySize() * 1024.0 / n,
           "stage_peak_B_per_tet": stage_peak(rss0) / n, "peak_MB": process_peak() / 1048576.0}
    emit(row)


def child_render(args):
    import gumBenchMapper as B
    import gumBenchUnshared as U
    row = {"stage": "render", "renderer": args.renderer, "twin": args.twin}
    t = time.perf_counter()
    path = vtu_path(args.from_vtu, args.tets) if args.from_vtu else None
    if path and os.path.exists(path):  # (no file of this size written: generated instead)
        mesh = read_vtu(path)
        row["read_s"] = time.perf_counter() - t
        row["source"] = path
    else:
        mesh = make_mesh(args.tets)
        row["source"] = "gumMeshSource"
    if args.twin == "unshared":
        mesh = U.unshared(mesh)
    n = mesh.GetNumberOfCells()
    row.update(cells=n, points=mesh.GetNumberOfPoints(),
               mesh_B_per_tet=mesh.GetActualMemorySize() * 1024.0 / n)
    log("  %d tets, %d points (%.1f s)" % (n, mesh.GetNumberOfPoints(), time.perf_counter() - t))
    b = mesh.GetBounds()
    diagonal = sum((b[2 * k + 1] - b[2 * k]) ** 2 for k in range(3)) ** 0.5
    prop = B.make_property("smooth", mesh.GetPointData().GetScalars().GetRange(), diagonal)
    made = B.make_mapper("gum-exact" if args.renderer == "gum-exact" else
                         "vtk-projected-tetra")
    mapper = made[0]
    # the window, llvmpipe's context and the mapper's shaders first, on a small mesh (fixed
    # costs, about 0.3 s and 90 MB, that do not grow with the mesh), then the mesh itself
    small = make_mesh(2000)
    win, ren = B.volume_window(mapper, small, prop, "persp", args.size)
    t = time.perf_counter()
    win.Render()
    win.WaitForCompletion()
    row["warmup_s"] = time.perf_counter() - t
    mapper.SetInputData(mesh)
    B.set_camera(ren, mesh, "persp", 30.0)
    del small
    rss0 = reset_peak()
    # where the first frame's peak comes from: VmHWM at each of the mapper's progress steps
    # (cell data 0.3, tables 0.4, sort 0.85, upload 0.95, drawn 1), B/tet above rss0
    phases = []
    if hasattr(mapper, "GetLastSortTime"):
        def on_progress(obj, _event):
            entry = (obj.GetProgress(), stage_peak(rss0) / n)
            if phases and round(phases[-1][1]) == round(entry[1]):
                phases[-1] = entry  # the last progress at the same peak
            else:
                phases.append(entry)
        mapper.AddObserver("ProgressEvent", on_progress)
    t, c = time.perf_counter(), time.process_time()
    win.Render()
    win.WaitForCompletion()
    row["first_phase_peaks"] = " ".join("%.2f:%.0f" % e for e in phases)
    mapper.RemoveAllObservers()
    row["first_wall_s"] = time.perf_counter() - t
    row["first_cpu_s"] = time.process_time() - c
    gum_mapper = hasattr(mapper, "GetLastSortTime")
    if gum_mapper:
        row["first_sort_s"] = mapper.GetLastSortTime()
    log("  first frame %.2f s (cpu %.2f s)" % (row["first_wall_s"], row["first_cpu_s"]))
    walls, cpus, sorts = [], [], []
    for _ in range(args.frames):
        ren.GetActiveCamera().Azimuth(0.5)
        ren.ResetCameraClippingRange(mesh.GetBounds())
        t, c = time.perf_counter(), time.process_time()
        win.Render()
        win.WaitForCompletion()
        walls.append(time.perf_counter() - t)
        cpus.append(time.process_time() - c)
        if gum_mapper:
            sorts.append(mapper.GetLastSortTime())
        log("  frame %.2f s (cpu %.2f s)" % (walls[-1], cpus[-1]))
    med = statistics.median
    row.update(frames=len(walls), frame_wall_s=med(walls) if walls else float("nan"),
               frame_cpu_s=med(cpus) if cpus else float("nan"),
               sort_s=med(sorts) if sorts else float("nan"),
               stage_peak_B_per_tet=stage_peak(rss0) / n, gl_renderer=B.gl_renderer_string(win),
               peak_MB=process_peak() / 1048576.0)
    if gum_mapper:
        total = 0
        for k, name in enumerate(MEM_NAMES):
            v = mapper.GetMemoryInBytes(k)
            total += v
            row["mem_" + name] = v / n
        row["mem_reported"] = total / n
        drawn = mapper.GetLastDrawnCells() if hasattr(mapper, "GetLastDrawnCells") else n
        row["status"] = "ok" if drawn > 0 else "nothing drawn"
    else:
        row["status"] = "ok"
    emit(row)
    B.close_window(win, ren, mapper)


def child_filters(args):
    import gum
    mesh = make_mesh(args.tets)
    n = mesh.GetNumberOfCells()
    base = {"cells": n, "points": mesh.GetNumberOfPoints(), "source": "gumMeshSource",
            "mesh_B_per_tet": mesh.GetActualMemorySize() * 1024.0 / n}
    cvx = gum.gumConvexify()
    cvx.SetInputData(mesh)
    cvx.SetTimeLimit(args.tetgen_time_limit)
    cvx.SetMemoryLimit(args.tetgen_memory_limit)
    rss0 = reset_peak()
    t, c, cc = time.perf_counter(), time.process_time(), children_cpu()
    cvx.Update()
    row = dict(base, stage="convexify", stage_wall_s=time.perf_counter() - t,
               stage_cpu_s=time.process_time() - c, stage_peak_B_per_tet=stage_peak(rss0) / n,
               child_peak_MB=children_peak() / 1048576.0, child_cpu_s=children_cpu() - cc)
    conv = cvx.GetOutput()
    row.update(cells_out=conv.GetNumberOfCells(),
               imaginary_cells=cvx.GetNumberOfImaginaryCells(),
               status="ok" if cvx.GetConvexified() else "not convexified")
    emit(dict(row, peak_MB=process_peak() / 1048576.0, peak_B_per_tet=process_peak() / n))
    log("  convexify %.1f s, %d imaginary cells" % (row["stage_wall_s"], row["imaginary_cells"]))
    if not cvx.GetConvexified() or "edge-collapse" not in args.stages:
        return
    conv_copy = type(conv)()
    conv_copy.ShallowCopy(conv)
    del cvx
    ec = gum.gumEdgeCollapse()
    ec.SetInputData(conv_copy)
    ec.SetTargetReduction(args.reduction)
    ec.SetEdgeSelection(ec.MULTIPLE_CHOICE)
    ec.SetVertexPlacement(ec.MIDPOINT)
    rss0 = reset_peak()
    t, c = time.perf_counter(), time.process_time()
    ec.Update()
    out = ec.GetOutput()
    row = dict(base, stage="edge-collapse", stage_wall_s=time.perf_counter() - t,
               stage_cpu_s=time.process_time() - c, stage_peak_B_per_tet=stage_peak(rss0) / n,
               cells_out=ec.GetNumberOfRealCells(),
               imaginary_cells=out.GetNumberOfCells() - ec.GetNumberOfRealCells(),
               status="ok" if out.GetNumberOfCells() > 0 else "empty output",
               peak_MB=process_peak() / 1048576.0, peak_B_per_tet=process_peak() / n)
    log("  edge collapse %.1f s, %d real cells left" % (row["stage_wall_s"], row["cells_out"]))
    emit(row)


def child_pvbatch(args):
    """Runs inside pvbatch (serial or one rank of mpirun -np N pvbatch --symmetric)."""
    from paraview.simple import (LoadPlugin, RedistributeDataSet, Show, Render, ColorBy,
                                 GetColorTransferFunction, GetOpacityTransferFunction)
    from paraview.modules.vtkRemotingCore import vtkProcessModule
    pm = vtkProcessModule.GetProcessModule()
    rank, nranks = pm.GetPartitionId(), pm.GetNumberOfLocalPartitions()
    LoadPlugin(args.plugin, remote=False, ns=globals())
    src = globals()["gumMeshSource"](MeshType=1, TargetNumberOfCells=args.tets, Seed=1)
    t, c = time.perf_counter(), time.process_time()
    src.UpdatePipeline()
    data = src
    if nranks > 1:
        data = RedistributeDataSet(Input=src)
        data.UpdatePipeline()
    prep = time.perf_counter() - t
    # the range, size and bounds of the whole mesh from rank 0, which holds it (the source
    # makes piece 0), to every rank
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkParallelCore import vtkMultiProcessController
    array = src.PointData.keys()[0] if rank == 0 else ""
    info = vtkDoubleArray()
    info.SetNumberOfValues(9)
    if rank == 0:
        di = src.GetDataInformation()
        values = list(src.PointData[array].GetRange()) + [di.GetNumberOfCells()] + \
            list(di.GetBounds())
        for i, v in enumerate(values):
            info.SetValue(i, v)
    ctrl = vtkMultiProcessController.GetGlobalController()
    if ctrl is not None and nranks > 1:
        ctrl.Broadcast(info, 0)
    lo, hi, cells_here = info.GetValue(0), info.GetValue(1), int(info.GetValue(2))
    bounds = [info.GetValue(3 + i) for i in range(6)]
    array = "TrefoilTube" if not array else array
    diagonal = sum((bounds[2 * k + 1] - bounds[2 * k]) ** 2 for k in range(3)) ** 0.5
    sys.path.insert(0, os.path.join(ROOT, "Plugin", "Testing"))
    from pv_test_support import new_view  # black, no axes, no palette (the plugin tests' view)
    view = new_view(args.size)
    view.UseFXAA = 0
    disp = Show(data, view)
    disp.SetRepresentationType("gum Volume")
    ColorBy(disp, ("POINTS", array))
    lut = GetColorTransferFunction(array)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ColorSpace = "RGB"
    d = hi - lo
    lut.RGBPoints = [lo, 0.23, 0.30, 0.75, lo + 0.5 * d, 0.87, 0.87, 0.87, hi, 0.71, 0.02, 0.15]
    pwf = GetOpacityTransferFunction(array)
    pwf.Points = [lo, 0.0, 0.5, 0.0, hi, 0.6, 0.5, 0.0]
    disp.ScalarOpacityUnitDistance = diagonal / 10.0
    disp.gumMode = "Exact per-fragment"
    disp.gumLODBudget = 0.0
    view.ResetCamera()
    cam = view.GetActiveCamera()
    cam.Azimuth(30.0)
    cam.Elevation(25.0)
    cam.OrthogonalizeViewUp()
    cam.Zoom(1.25)
    rss0 = reset_peak()
    t, c = time.perf_counter(), time.process_time()
    Render(view)
    first_wall, first_cpu = time.perf_counter() - t, time.process_time() - c
    walls, cpus = [], []
    for _ in range(args.frames):
        cam.Azimuth(0.5)
        t, c = time.perf_counter(), time.process_time()
        Render(view)
        walls.append(time.perf_counter() - t)
        cpus.append(time.process_time() - c)
    med = statistics.median
    row = {"stage": "pvbatch", "renderer": "gum Volume", "twin": "merged", "ranks": nranks,
          "rank": rank, "cells": cells_here, "prepare_s": prep, "first_wall_s": first_wall,
          "first_cpu_s": first_cpu, "frame_wall_s": med(walls) if walls else float("nan"),
          "frame_cpu_s": med(cpus) if cpus else float("nan"), "frames": len(walls),
          "stage_peak_MB": stage_peak(rss0) / 1048576.0, "peak_MB": process_peak() / 1048576.0,
          "status": "ok"}
    # one file per rank: the ranks' stdout lines interleave under mpirun
    with open(os.path.join(args.row_dir, "rank-%d.json" % rank), "w") as f:
        json.dump(row, f)


# ---- the driver --------------------------------------------------------------------------------

def mem_available():
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemAvailable:"):
                return float(line.split()[1]) * 1024.0
    return float("inf")


def wait_for_memory(need, what):
    """Waits (up to 10 minutes) until `need` bytes are available; False if they never are."""
    for i in range(60):
        if mem_available() >= need:
            return True
        if i == 0:
            log("  waiting for %.1f GB of free memory for %s (%.1f GB available)" % (
                need / 1e9, what, mem_available() / 1e9))
        time.sleep(10)
    return False


def commit():
    try:
        return subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True).stdout.strip() or "none"
    except OSError:
        return "none"


def run_child(cmd, timeout, env=None):
    """The ROW dicts a child printed, and a status ('ok', 'timeout', 'exit N')."""
    t = time.perf_counter()
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           timeout=timeout, env=env)
        out, err, status = p.stdout, p.stderr, "ok" if p.returncode == 0 else \
            "exit %d" % p.returncode
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        err = e.stderr.decode() if isinstance(e.stderr, bytes) else (e.stderr or "")
        status = "timeout %.0f s" % timeout
    for line in err.splitlines():
        if line.startswith("  ") or "rror" in line:
            log(line)
    rows = [json.loads(line[4:]) for line in out.splitlines() if line.startswith("ROW ")]
    log("  (%s, %.1f s)" % (status, time.perf_counter() - t))
    return rows, status


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("repeats", nargs="?", type=int, default=3)
    ap.add_argument("max_cells", nargs="?", type=int, default=1000000)
    ap.add_argument("--tets", type=int, nargs="+")
    ap.add_argument("--stages", nargs="+", default=["render"], choices=STAGES)
    ap.add_argument("--renderers", nargs="+", default=RENDERERS, choices=RENDERERS)
    ap.add_argument("--twins", nargs="+", default=TWINS, choices=TWINS)
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--pvbatch-max", type=int, default=3000000,
                    help="largest size of the pvbatch stage")
    ap.add_argument("--filters-max", type=int, default=10000000,
                    help="largest size of the convexify / edge-collapse stages")
    ap.add_argument("--from-vtu", metavar="DIR",
                    help="render rows of gum-exact, merged, read the mesh from the .vtu that "
                    "the write stage left in DIR (sizes without one: generated)")
    ap.add_argument("--vtu-dir", default="/tmp", help="where the write stage writes")
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--reduction", type=float, default=0.5)
    ap.add_argument("--tetgen-time-limit", type=float, default=1800.0)
    ap.add_argument("--tetgen-memory-limit", type=float, default=8192.0)
    ap.add_argument("--timeout", type=float, default=1800.0, help="seconds per configuration")
    ap.add_argument("--pvbatch", default="pvbatch")
    ap.add_argument("--plugin", default=os.path.join(
        ROOT, "build", "lib", "paraview-5.11", "plugins", "gumPlugin", "gumPlugin.so"))
    ap.add_argument("--child", choices=["write", "render", "filters", "pvbatch"],
                    help=argparse.SUPPRESS)
    ap.add_argument("--renderer", help=argparse.SUPPRESS)
    ap.add_argument("--twin", help=argparse.SUPPRESS)
    ap.add_argument("--frames", type=int, help=argparse.SUPPRESS)
    ap.add_argument("--row-dir", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        sys.path.insert(0, HERE)
        args.tets = args.tets[0]
        {"write": child_write, "render": child_render, "filters": child_filters,
         "pvbatch": child_pvbatch}[args.child](args)
        return None

    ladder = args.tets or [n for n in LADDER if n <= args.max_cells] or [args.max_cells]
    me = [sys.executable, os.path.abspath(__file__)]
    common = ["--size", str(args.size), "--frames", str(args.repeats), "--vtu-dir",
              args.vtu_dir]
    out = csv.DictWriter(sys.stdout, COLUMNS, extrasaction="ignore", lineterminator="\n")
    out.writeheader()
    sys.stdout.flush()
    rev = commit()

    def write(row, target, status):
        row.setdefault("target", target)
        row.setdefault("width", args.size)
        if status != "ok" or "status" not in row:
            row["status"] = status if status != "ok" else row.get("status", "no row")
        row.setdefault("peak_B_per_tet", (row["peak_MB"] * 1048576.0 / row["cells"])
                       if row.get("peak_MB") and row.get("cells") else "")
        row.update(load1="%.1f" % os.getloadavg()[0], commit=rev)
        out.writerow({k: ("%.4g" % v if isinstance(v, float) else v) for k, v in row.items()})
        sys.stdout.flush()

    def run(cmd, target, template, need, env=None, rows_on_stdout=True):
        if not wait_for_memory(need, template.get("stage", "")):
            write(dict(template), target, "skipped: %.1f GB not available" % (need / 1e9))
            return []
        rows, status = run_child(cmd, args.timeout, env)
        if not rows and rows_on_stdout:
            write(dict(template), target, status)
        return rows, status

    for n in ladder:
        log("== %d tets" % n)
        if "write" in args.stages:
            log(" write")
            got = run(me + ["--child", "write", "--tets", str(n)] + common, n,
                      {"stage": "write"}, 150.0 * n)
            for r in (got[0] if got else []):
                write(r, n, got[1])
        if "render" in args.stages:
            for twin in args.twins:
                for renderer in args.renderers:
                    log(" render %s %s" % (renderer, twin))
                    cmd = me + ["--child", "render", "--tets", str(n), "--renderer", renderer,
                                "--twin", twin] + common
                    if args.from_vtu and twin == "merged" and renderer == "gum-exact":
                        cmd += ["--from-vtu", args.from_vtu]
                    need = (900.0 if renderer == "gum-exact" else 300.0) * n \
                        * (2.0 if twin == "unshared" else 1.0)
                    got = run(cmd, n, {"stage": "render", "renderer": renderer, "twin": twin},
                              need)
                    for r in (got[0] if got else []):
                        write(r, n, got[1])
        if "pvbatch" in args.stages and n <= args.pvbatch_max:
            for ranks in args.ranks:
                log(" pvbatch %d rank(s)" % ranks)
                xvfb = os.path.join(ROOT, "scripts", "with-xvfb.sh")
                import tempfile
                row_dir = tempfile.mkdtemp(prefix="gumBenchScale-")
                script = [os.path.abspath(__file__), "--child", "pvbatch", "--tets", str(n),
                          "--plugin", args.plugin, "--row-dir", row_dir] + common
                if ranks == 1:
                    cmd = [xvfb, args.pvbatch, "--force-offscreen-rendering"] + script
                else:
                    root = ["--allow-run-as-root"] if os.getuid() == 0 else []
                    cmd = (["mpirun"] + root + ["--oversubscribe", "-np", str(ranks), xvfb,
                                                args.pvbatch, "--symmetric",
                                                "--force-offscreen-rendering"] + script)
                env = {k: v for k, v in os.environ.items()
                       if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
                env.pop("PYTHONPATH", None)  # pvbatch's own Python modules
                got = run(cmd, n, {"stage": "pvbatch", "renderer": "gum Volume",
                                   "ranks": ranks}, 1000.0 * n, env, False)
                rs = []
                for k in range(ranks):
                    try:
                        with open(os.path.join(row_dir, "rank-%d.json" % k)) as f:
                            rs.append(json.load(f))
                        os.remove(os.path.join(row_dir, "rank-%d.json" % k))
                    except (OSError, ValueError):
                        pass
                os.rmdir(row_dir) if not os.listdir(row_dir) else None
                if got and len(rs) < ranks:
                    write({"stage": "pvbatch", "renderer": "gum Volume", "ranks": ranks}, n,
                          "%s, %d of %d ranks reported" % (got[1], len(rs), ranks))
                elif got:
                    r0 = dict(rs[0])
                    # the peak of all ranks together; each rank's in stage_peak
                    r0["peak_MB"] = sum(r["peak_MB"] for r in rs)
                    r0["peak_B_per_tet"] = r0["peak_MB"] * 1048576.0 / r0["cells"]
                    r0["child_peak_MB"] = "/".join("%.0f" % r["peak_MB"] for r in rs)
                    r0["stage_peak_B_per_tet"] = sum(r["stage_peak_MB"] for r in rs) \
                        * 1048576.0 / r0["cells"]
                    r0["stage_wall_s"] = r0.pop("prepare_s")
                    # pvbatch often fails at exit (a GLX or MPI_Finalize error) after the
                    # script has finished: every rank's row is there, so it counts as run
                    write(r0, n, "ok" if got[1] == "ok" else "ok (%s at exit)" % got[1])
        if ("convexify" in args.stages or "edge-collapse" in args.stages) \
                and n <= args.filters_max:
            log(" convexify + edge collapse")
            stages = [s for s in ("convexify", "edge-collapse") if s in args.stages]
            got = run(me + ["--child", "filters", "--tets", str(n), "--stages"] + stages
                      + ["--reduction", str(args.reduction), "--tetgen-time-limit",
                         str(args.tetgen_time_limit), "--tetgen-memory-limit",
                         str(args.tetgen_memory_limit)] + common, n,
                      {"stage": "convexify"}, 1500.0 * n)
            for r in (got[0] if got else []):
                write(r, n, got[1])
    return 0


if __name__ == "__main__":
    # a child under pvbatch ends without sys.exit (which crashes there at exit: see
    # Plugin/Testing/TestVolumeMPI.py)
    status = main()
    if status is not None:
        sys.exit(status)
