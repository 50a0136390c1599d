"""Where a gum mapper frame's processor time goes, thread by thread (Linux): the thread that
calls OpenGL (sort, uploads and, on Mesa llvmpipe, vertex shading, primitive setup and binning)
and llvmpipe's rasteriser threads (fragment shading and blending). Read from
/proc/self/task/*/stat before and after the timed frames, so it is processor time, which the
load of a shared machine disturbs far less than wall time.

  scripts/with-xvfb.sh python3 Benchmarks/mapper_thread_times.py [cells ...] [--size 512]
      [--frames 5] [--mode 0|1|2] [--projection persp|ortho] [--bunyk]

Prints one block per mesh size (trefoil tube, sharp-peak transfer function, the benchmark's
camera turning 0.5 degrees a frame so that every frame sorts again); with --bunyk also the
processor time of the whole process per frame for gum and for VTK's Bunyk ray caster
(vtkUnstructuredGridVolumeRayCastMapper, whose worker threads end with each frame, so only the
process total counts them), in the same run. Results are quoted in
Documentation/algorithms/projected-tetrahedra.md."""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gumBenchMapper as B  # noqa: E402  (the benchmark's scene, camera and window)
import numpy as np  # noqa: E402


def thread_times():
    """{(tid, name): user + system seconds} of this process's threads."""
    out = {}
    tick = float(os.sysconf("SC_CLK_TCK"))
    for tid in os.listdir("/proc/self/task"):
        try:
            with open("/proc/self/task/%s/stat" % tid) as f:
                stat = f.read()
        except OSError:
            continue  # the thread ended meanwhile
        name = stat[stat.index("(") + 1:stat.rindex(")")]
        fields = stat[stat.rindex(")") + 2:].split()
        out[(tid, name)] = (int(fields[11]) + int(fields[12])) / tick
    return out


def process_seconds(mapper, mesh, prop, args):
    """Median processor time of the whole process per frame (all threads, ended ones too)."""
    win, ren = B.volume_window(mapper, mesh, prop, args.projection, args.size)
    B.render_timed(win)
    spent = []
    for _ in range(args.frames):
        ren.GetActiveCamera().Azimuth(0.5)
        ren.ResetCameraClippingRange(mesh.GetBounds())
        start = time.process_time()
        win.Render()
        win.WaitForCompletion()
        spent.append(time.process_time() - start)
    B.close_window(win, ren, mapper)
    return sorted(spent)[len(spent) // 2]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cells", nargs="*", type=int, default=[100000, 1000000])
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--mode", type=int, default=0, help="0 EXACT, 1 THESIS_PT, 2 FAST_2D")
    ap.add_argument("--projection", default="persp", choices=["persp", "ortho"])
    ap.add_argument("--bunyk", action="store_true",
                    help="also the process time per frame of gum and of VTK's Bunyk ray caster")
    args = ap.parse_args()
    for cells in args.cells:
        mesh = B.make_mesh("TrefoilTube", cells)
        b = mesh.GetBounds()
        diagonal = float(np.linalg.norm([b[1] - b[0], b[3] - b[2], b[5] - b[4]]))
        prop = B.make_property("sharp", mesh.GetPointData().GetScalars().GetRange(), diagonal)
        mapper = B.gum.gumPreIntegratedProjectedTetrahedraMapper()
        mapper.SetMode(args.mode)
        process = {}
        if args.bunyk:
            process["vtk-bunyk"] = process_seconds(B.make_mapper("vtk-bunyk")[0], mesh, prop,
                                                   args)
            process["gum"] = process_seconds(mapper, mesh, prop, args)
        win, ren = B.volume_window(mapper, mesh, prop, args.projection, args.size)
        B.render_timed(win)  # first frame: tables, uploads, shader compilation
        before = thread_times()
        wall = time.perf_counter()
        sort = 0.0
        for _ in range(args.frames):
            ren.GetActiveCamera().Azimuth(0.5)
            ren.ResetCameraClippingRange(mesh.GetBounds())
            win.Render()
            win.WaitForCompletion()
            sort += mapper.GetLastSortTime()
        wall = (time.perf_counter() - wall) / args.frames
        after = thread_times()
        print("%d tets (%d drawn), %d^2, %s, mode %s: wall %.3f s/frame, sort %.3f s"
              % (mesh.GetNumberOfCells(), mapper.GetLastDrawnCells(), args.size,
                 args.projection, mapper.GetModeAsString(), wall, sort / args.frames))
        print("  renderer: %s" % mapper.GetRendererString())
        for key in sorted(after):
            spent = (after[key] - before.get(key, 0.0)) / args.frames
            if spent >= 0.001:
                print("  %-16s %.3f s/frame  %.2f us/tet" % (key[1], spent,
                                                           1e6 * spent / mesh.GetNumberOfCells()))
        for name, seconds in process.items():
            print("  process time, %-9s %.3f s/frame" % (name, seconds))
        if process:
            print("  Bunyk / gum process time: %.2f" % (process["vtk-bunyk"] / process["gum"]))
        B.close_window(win, ren, mapper)


if __name__ == "__main__":
    main()
