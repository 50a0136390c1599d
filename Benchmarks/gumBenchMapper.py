#!/usr/bin/env python3
"""Unstructured-grid volume mappers: frame time against error (issue 5's benchmark).

Renders the same scenes with gum's pre-integrated projected tetrahedra mapper in its three modes
(exact per-fragment, thesis PT, fast 2D), gum's tetrahedral ray caster (gum-ray-cast) and with
VTK's three unstructured-grid mappers
(projected tetrahedra, Bunyk ray cast, Z sweep), in one run, and measures for each

* the first frame (a fresh mapper: data upload, tables, first sort, first draw), separately;
* the median of `repeats` further frames while the camera turns by 0.5 degrees per frame (every
  frame needs a new visibility order, as in interaction), and the median processor time of
  those frames (`frame_cpu_s`: all threads of the process, so llvmpipe's rasteriser threads and
  the CPU mappers' threads count; less sensitive to other processes' load than the wall time;
  on a real GPU it is the driver's CPU part only); every renderer of a scene has its own
  window and the timed frames are interleaved, one frame of each renderer per round, so that
  the load of a shared machine falls on all of them alike;
* the error of the first frame's image against gum's exact reference renderer
  (gumReferenceRenderer, same camera, same transfer function; metrics of gumImageMetrics, in
  1/255): RMS, max, 99.9th percentile, SSIM.

For the ray caster (gum-ray-cast: EXACT integration across the control points; gum-ray-cast-table:
the 3D table) one more frame reads its counters back: `rays` (rays that entered the mesh),
`cell_steps` (cells visited, all rays) and both per second of the median draw time
(`rays_per_s`, `cell_steps_per_s`); nan for the other renderers.

Scenes: mesh (default TrefoilTube: non-convex, genus 1) x number of tetrahedra x image size x
projection (orthographic, perspective) x transfer function (smooth ramp, sharp peak).

Opacity model. VTK's scalar opacity o with unit distance u can mean the transmittance
1 - (1 - o)^(l / u) (VTK's ray casters of image data) or an attenuation coefficient o / u.
VTK's unstructured-grid mappers (projected tetrahedra, measured: 0.9/255 RMS against an exact
o / u image, 6.1/255 against the other; Bunyk and Z sweep, documented) use o / u, and so do
gum's mappers by default (their OpacityMapping, LINEAR_ATTENUATION). Each renderer is measured
against the exact image of its own model (column `opacity_model`, read from gum's mappers), so
that a convention is not counted as an error.

The image is the framebuffer (8 bits, black background) against the reference composited over
black; an exact renderer still shows up to 0.5/255 from rounding (RMS about 0.3/255).

Output: CSV on stdout (one row per scene and renderer), progress and the OpenGL renderer string
(GL_RENDERER, also in the `gl_renderer` column) on stderr. The same command runs on a machine
with a GPU. scripts/benchmark.sh runs it as
`gumBenchMapper.py REPEATS [MAXCELLS] $GUM_BENCH_PYTHON_ARGS` (MAXCELLS only where given).

    usage: gumBenchMapper.py [repeats=5] [maxCells=100000] [--cells N ...] [--images S ...]
                             [--cpu-images S ...] [--projections ortho persp]
                             [--tfs smooth sharp] [--mesh NAME] [--renderers NAME ...]
                             [--frames N] [--large] [--short] [--narrow]
                             [--gum-opacity-mapping linear|transmittance]

Default (sized for about 10 minutes on 2 idle CPU cores, estimated from the frame times): 100k
tetrahedra, 512² and 1024², both projections, both transfer functions; the CPU-only mappers
(Bunyk, Z sweep: 3 s and 15 s per frame at 100k tets and 512² on a loaded 2-core machine) only
at the `--cpu-images` sizes (default 512).
--large: the issue's full ladder 100k, 250k, 500k, 1M, 2M tetrahedra and every renderer at
every image size (hours on 2 CPU cores; Bunyk and Z sweep are CPU-only on any machine).
--short: 512² and the sharp-peak transfer function only (the run
committed in Documentation/benchmarks).
"""
import argparse
import csv
import math
import os
import statistics
import sys
import time

import numpy as np

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkColorTransferFunction, vtkRenderer,
                                         vtkRenderWindow, vtkVolume, vtkVolumeProperty,
                                         vtkWindowToImageFilter)
from vtkmodules.vtkRenderingVolume import (vtkProjectedTetrahedraMapper,
                                           vtkUnstructuredGridVolumeRayCastMapper,
                                           vtkUnstructuredGridVolumeZSweepMapper)
from vtkmodules.util.numpy_support import vtk_to_numpy
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (OpenGL factory overrides)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

import gum

LADDER = [100000, 250000, 500000, 1000000, 2000000]
MESHES = {"TrefoilTube": gum.gumMeshSource.TREFOIL_TUBE,
          "SphereDistance": gum.gumMeshSource.SPHERE_DISTANCE,
          "HeatSink": gum.gumMeshSource.HEAT_SINK}
GUM_MODES = [("gum-exact", 0), ("gum-thesis-pt", 1), ("gum-fast-2d", 2)]
VTK_RENDERERS = ["vtk-projected-tetra", "vtk-bunyk", "vtk-zsweep"]
# gum's GPU ray casting in the tetrahedral mesh (thesis §3.3; gumTetrahedralRayCastMapper)
# (EXACT: each segment integrated across the control points; -table: the 3D table)
GUM_RAY_CAST = "gum-ray-cast"
GUM_RAY_CAST_TABLE = "gum-ray-cast-table"
ALL_RENDERERS = [n for n, _ in GUM_MODES] + [GUM_RAY_CAST, GUM_RAY_CAST_TABLE] + VTK_RENDERERS
TRANSMITTANCE, ATTENUATION = "transmittance", "attenuation"
COLUMNS = ["mesh", "cells", "width", "height", "projection", "tf", "renderer", "mode",
           "opacity_model", "first_frame_s", "frame_median_s", "frames", "rms_err_255",
           "max_err_255", "p999_err_255", "ssim", "sort_s", "draw_s", "reference_s", "lit_pixels",
           "gl_renderer", "rays", "cell_steps", "rays_per_s", "cell_steps_per_s",
           "frame_cpu_s"]


def log(*a):
    print(*a, file=sys.stderr, flush=True)


def gum_mapper_class():
    """gum's mapper class, or None where this build has none (rows are then left out)."""
    return getattr(gum, "gumPreIntegratedProjectedTetrahedraMapper", None)


def make_mesh(name, cells):
    src = gum.gumMeshSource()
    src.SetMeshType(MESHES[name])
    src.SetTargetNumberOfCells(cells)
    src.SetSeed(1)
    src.Update()
    mesh = src.GetOutput()
    if mesh.GetPointData().GetScalars() is None:
        raise RuntimeError("the generated mesh has no point scalars")
    return mesh


def make_property(kind, scalar_range, diagonal):
    """smooth: a blue-white-red ramp with an opacity ramp; sharp: a thin, nearly opaque shell
    (2 % of the range wide) that vertex-colour interpolation misses between vertex values."""
    lo, hi = scalar_range
    d = hi - lo
    ctf = vtkColorTransferFunction()
    otf = vtkPiecewiseFunction()
    if kind == "smooth":
        ctf.AddRGBPoint(lo, 0.23, 0.30, 0.75)
        ctf.AddRGBPoint(lo + 0.5 * d, 0.87, 0.87, 0.87)
        ctf.AddRGBPoint(hi, 0.71, 0.02, 0.15)
        otf.AddPoint(lo, 0.0)
        otf.AddPoint(hi, 0.6)
        unit = diagonal / 10.0
    elif kind == "sharp":
        c = lo + 0.55 * d
        w = 0.01 * d
        ctf.AddRGBPoint(lo, 0.2, 0.4, 1.0)
        ctf.AddRGBPoint(c - w, 0.2, 0.4, 1.0)
        ctf.AddRGBPoint(c, 1.0, 0.85, 0.3)
        ctf.AddRGBPoint(c + w, 1.0, 0.3, 0.1)
        ctf.AddRGBPoint(hi, 1.0, 0.3, 0.1)
        otf.AddPoint(lo, 0.0)
        otf.AddPoint(c - w, 0.02)
        otf.AddPoint(c, 0.95)
        otf.AddPoint(c + w, 0.02)
        otf.AddPoint(hi, 0.02)
        unit = diagonal / 100.0
    elif kind in ("tent200", "tent1000"):
        # issue 13: one opacity tent, full width 1/200 or 1/1000 of the range, height 1
        c = lo + 0.55 * d
        hw = 0.5 * d / (200.0 if kind == "tent200" else 1000.0)
        ctf.AddRGBPoint(lo, 0.2, 0.4, 1.0)
        ctf.AddRGBPoint(c, 1.0, 0.85, 0.3)
        ctf.AddRGBPoint(hi, 1.0, 0.3, 0.1)
        for s, o in ((lo, 0.0), (c - hw, 0.0), (c, 1.0), (c + hw, 0.0), (hi, 0.0)):
            otf.AddPoint(s, o)
        unit = diagonal / 100.0
    elif kind == "rings":
        # thesis Fig. 3.3: two narrow tents (1/16 of the range wide) on the colour ramp
        ctf.AddRGBPoint(lo, 1.0, 0.9, 0.3)
        ctf.AddRGBPoint(lo + 0.27 * d, 1.0, 0.3, 0.1)
        ctf.AddRGBPoint(lo + 0.53 * d, 0.2, 0.4, 1.0)
        ctf.AddRGBPoint(hi, 0.2, 0.8, 1.0)
        otf.AddPoint(lo, 0.0)
        for c, peak in ((0.18, 0.8), (0.40, 0.6)):
            otf.AddPoint(lo + (c - 0.031) * d, 0.0)
            otf.AddPoint(lo + c * d, peak)
            otf.AddPoint(lo + (c + 0.031) * d, 0.0)
        otf.AddPoint(hi, 0.0)
        unit = diagonal / 20.0
    else:
        raise ValueError(kind)
    prop = vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    return prop


def opacity_model(mapper):
    """The opacity model of a gum mapper (its OpacityMapping property)."""
    return ATTENUATION if mapper.GetOpacityMapping() == mapper.LINEAR_ATTENUATION \
        else TRANSMITTANCE


# --gum-opacity-mapping: the OpacityMapping of gum's mappers (None: their default)
GUM_OPACITY_MAPPING = None


def make_mapper(name):
    """(mapper, mode string, opacity model) for a renderer name; None where unavailable."""
    for gname, mode in GUM_MODES:
        if name == gname:
            cls = gum_mapper_class()
            if cls is None:
                return None
            m = cls()
            m.SetMode(mode)
            if GUM_OPACITY_MAPPING is not None:
                m.SetOpacityMapping(GUM_OPACITY_MAPPING)
            return m, m.GetModeAsString(), opacity_model(m)
    if name in (GUM_RAY_CAST, GUM_RAY_CAST_TABLE):
        cls = getattr(gum, "gumTetrahedralRayCastMapper", None)
        if cls is None:
            return None
        m = cls()
        m.ComputeStatisticsOff()  # no read-back of the rays' counters in timed frames
        if GUM_OPACITY_MAPPING is not None:
            m.SetOpacityMapping(GUM_OPACITY_MAPPING)
        if name == GUM_RAY_CAST_TABLE:
            m.SetIntegrationMode(cls.TABLE)
            return m, "RayCastTable", opacity_model(m)
        return m, "RayCast", opacity_model(m)
    if name == "vtk-projected-tetra":
        return vtkProjectedTetrahedraMapper(), "-", ATTENUATION
    if name == "vtk-bunyk":
        return vtkUnstructuredGridVolumeRayCastMapper(), "-", ATTENUATION
    if name == "vtk-zsweep":
        return vtkUnstructuredGridVolumeZSweepMapper(), "-", ATTENUATION
    raise ValueError("unknown renderer " + name)


def gl_renderer_string(win):
    caps = win.ReportCapabilities() or ""
    for line in caps.splitlines():
        if "renderer string" in line.lower():
            return line.split(":", 1)[1].strip()
    return "unknown"


def set_camera(ren, mesh, projection, azimuth):
    """A fresh camera: the same view for every renderer of a scene."""
    cam = vtkCamera()
    ren.SetActiveCamera(cam)
    ren.ResetCamera(mesh.GetBounds())
    cam.SetParallelProjection(1 if projection == "ortho" else 0)
    cam.Azimuth(azimuth)
    cam.Elevation(25.0)
    cam.OrthogonalizeViewUp()
    # off the bounding-box centre: rays exactly through the symmetric meshes' vertices are
    # a separate question (see Documentation/algorithms/reference-renderer.md)
    fp = np.array(cam.GetFocalPoint()) + 0.0123 * np.array([1.0, 0.7, 0.3])
    cam.SetFocalPoint(*fp)
    cam.Zoom(1.25)
    ren.ResetCameraClippingRange(mesh.GetBounds())


def grab(win):
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(win)
    w2i.SetInputBufferTypeToRGB()
    w2i.ReadFrontBufferOff()
    w2i.Update()
    img = w2i.GetOutput()
    w, h, _ = img.GetDimensions()
    return vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, 3).astype(np.float64)


def reference(mesh, prop, cam, size, model):
    ref = gum.gumReferenceRenderer()
    ref.SetInputData(mesh)
    ref.SetCamera(cam)
    ref.SetVolumeProperty(prop)
    ref.SetSize(size, size)
    if model == ATTENUATION:
        ref.SetOpacityMappingToLinearAttenuation()
    else:
        ref.SetOpacityMappingToTransmittance()
    t = time.perf_counter()
    ref.Update()
    dt = time.perf_counter() - t
    out = ref.GetOutput()
    rgba = vtk_to_numpy(out.GetPointData().GetArray("gumRGBA")).reshape(size, size, 4)
    # premultiplied colour over black = the RGB channels, in 1/255
    return np.clip(rgba[:, :, :3].astype(np.float64), 0.0, 1.0) * 255.0, dt


def metrics_of(image, ref):
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..",
                                    "Testing", "Python"))
    import gum_image_metrics as gm
    return (gm.rms_error(image, ref), gm.max_error(image, ref),
            gm.percentile_error(image, ref, 99.9), gm.ssim(image, ref))


def make_window(size):
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetMultiSamples(0)
    ren = vtkRenderer()
    ren.SetBackground(0.0, 0.0, 0.0)
    win.AddRenderer(ren)
    win.SetSize(size, size)
    return win, ren


def volume_window(mapper, mesh, prop, projection, size):
    """(window, renderer) of its own showing `mesh` through `mapper` with the scene's camera."""
    mapper.SetInputData(mesh)
    win, ren = make_window(size)
    vol = vtkVolume()
    vol.SetMapper(mapper)
    vol.SetProperty(prop)
    ren.AddVolume(vol)
    set_camera(ren, mesh, projection, 30.0)
    return win, ren


def close_window(win, ren, mapper):
    """Frees the mapper's graphics resources and the window."""
    ren.RemoveAllViewProps()
    mapper.ReleaseGraphicsResources(win)
    win.Finalize()


def render_timed(win, cpu=None):
    """Wall seconds of one frame; with a list `cpu`, the frame's processor seconds (all
    threads of this process: llvmpipe's and the CPU mappers' included) are appended to it."""
    t, c = time.perf_counter(), time.process_time()
    win.Render()
    win.WaitForCompletion()
    if cpu is not None:
        cpu.append(time.process_time() - c)
    return time.perf_counter() - t


def run_scene(mesh, prop, names, projection, repeats, size):
    """Every renderer of one scene, each in its own window; the timed frames interleaved (one
    frame of each renderer per round), so that the load of a shared machine falls on all of
    them alike and their ratios hold. Returns {name: result} for the renderers this build
    has."""
    cases = []
    for name in names:
        made = make_mapper(name)
        if made is None:
            continue
        mapper, mode, model = made
        win, ren = volume_window(mapper, mesh, prop, projection, size)
        cam = ren.GetActiveCamera()
        first = render_timed(win)
        cam0 = vtkCamera()  # camera of the first frame, for the reference
        cam0.DeepCopy(cam)
        cases.append({"name": name, "mapper": mapper, "win": win, "ren": ren, "mode": mode,
                      "model": model, "first": first, "image": grab(win), "camera": cam0,
                      "times": [], "cpu": [], "sorts": [], "draws": []})
    for _ in range(repeats):
        for c in cases:
            c["ren"].GetActiveCamera().Azimuth(0.5)
            c["ren"].ResetCameraClippingRange(mesh.GetBounds())
            c["times"].append(render_timed(c["win"], c["cpu"]))
            m = c["mapper"]
            if hasattr(m, "GetLastSortTime") and hasattr(m, "GetLastDrawTime"):
                c["sorts"].append(m.GetLastSortTime())
                c["draws"].append(m.GetLastDrawTime())
            elif hasattr(m, "GetLastDrawTime"):  # the ray caster: no sort
                c["sorts"].append(0.0)
                c["draws"].append(m.GetLastDrawTime())
    for c in cases:
        # the ray caster: one more frame with its counters read back (rays that entered, cell
        # steps), for rays and steps per second of the median draw time
        m = c["mapper"]
        c["rays"] = c["steps"] = float("nan")
        if hasattr(m, "GetLastSkippedSteps"):
            m.ComputeStatisticsOn()
            c["win"].Render()
            c["rays"], c["steps"] = float(m.GetLastRays()), float(m.GetLastSteps())
            m.ComputeStatisticsOff()
    results = {}
    med = statistics.median
    for c in cases:
        close_window(c["win"], c["ren"], c["mapper"])
        results[c["name"]] = {
            "mode": c["mode"], "model": c["model"], "first": c["first"],
            "median": med(c["times"]) if c["times"] else float("nan"),
            "frames": len(c["times"]), "image": c["image"], "camera": c["camera"],
            "cpu": med(c["cpu"]) if c["cpu"] else float("nan"),
            "sort": med(c["sorts"]) if c["sorts"] else float("nan"),
            "draw": med(c["draws"]) if c["draws"] else float("nan"),
            "rays": c["rays"], "steps": c["steps"]}
    return results


def box_mesh(cells_per_axis):
    """The box [0, 1]^3 tetrahedralised (5 tets per cube), scalar = x."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkCommonDataModel import vtkImageData
    n = cells_per_axis + 1
    img = vtkImageData()
    img.SetDimensions(n, n, n)
    img.SetSpacing(1.0 / cells_per_axis, 1.0 / cells_per_axis, 1.0 / cells_per_axis)
    a = vtkDoubleArray()
    a.SetName("x")
    a.SetNumberOfTuples(n ** 3)
    for k in range(n ** 3):
        a.SetValue(k, (k % n) / cells_per_axis)
    img.GetPointData().SetScalars(a)
    t = gum.gumTetrahedralize()
    t.SetInputData(img)
    t.Update()
    return t.GetOutput()


def control_point_cost(counts, size, repeats):
    """EXACT's frame time with N control points crossed by every ray: a box with scalar x seen
    orthographically along x (each ray crosses the range once, 16 cells), the opacity function
    N evenly spaced nodes alternating 0.05 / 0.15 (linear in tau with LINEAR-like small o).
    CSV: control_points, frame_median_s, us_per_ray, us_per_ray_per_point (the slope against
    the smallest N), and the error against the reference."""
    mesh = box_mesh(16)
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["control_points", "cells", "width", "frame_median_s", "us_per_ray",
                  "us_per_ray_per_point", "rms_err_255", "max_err_255", "gl_renderer"])
    base = None
    for count in counts:
        prop = make_property("smooth", (0.0, 1.0), math.sqrt(3.0))
        otf = prop.GetScalarOpacity()
        otf.RemoveAllPoints()
        for k in range(count):
            otf.AddPoint(k / max(1, count - 1), 0.05 if k % 2 == 0 else 0.15)
        prop.SetScalarOpacityUnitDistance(1.0)
        m = gum.gumPreIntegratedProjectedTetrahedraMapper()
        m.SetMode(0)
        win, ren = volume_window(m, mesh, prop, "ortho", size)
        cam = ren.GetActiveCamera()
        cam.SetFocalPoint(0.5, 0.5, 0.5)
        cam.SetPosition(5.0, 0.5123, 0.5077)  # along x, off the grid lines
        cam.SetViewUp(0.0, 0.0, 1.0)
        cam.SetParallelScale(0.45)  # the box covers the image
        ren.ResetCameraClippingRange(mesh.GetBounds())
        render_timed(win)
        image = grab(win)
        times = []
        for _ in range(repeats):
            cam.Azimuth(0.0)
            m.Modified()  # redraw, same view
            times.append(render_timed(win))
        med = statistics.median(times)
        cam0 = vtkCamera()
        cam0.DeepCopy(cam)
        ref, _ = reference(mesh, prop, cam0, size, opacity_model(m))
        rms, mx, _, _ = metrics_of(image, ref)
        points = m.GetLastNumberOfControlPoints()
        per_ray = 1e6 * med / (size * size)
        if base is None:
            base = (points, per_ray)
        slope = (per_ray - base[1]) / (points - base[0]) if points > base[0] else float("nan")
        out.writerow([points, mesh.GetNumberOfCells(), size, "%.4f" % med, "%.3f" % per_ray,
                      "%.4f" % slope, "%.3f" % rms, "%.1f" % mx, gl_renderer_string(win)])
        sys.stdout.flush()
        log("  %5d control points: median %.3f s, %.3f us per ray, RMS %.3f" % (
            points, med, per_ray, rms))
        close_window(win, ren, m)
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("repeats", nargs="?", type=int, default=5)
    ap.add_argument("max_cells", nargs="?", type=int, default=100000)
    ap.add_argument("--cells", type=int, nargs="+")
    ap.add_argument("--images", type=int, nargs="+", default=[512, 1024])
    ap.add_argument("--cpu-images", type=int, nargs="+", default=[512],
                    help="image sizes at which Bunyk and Z sweep run (all with --large)")
    ap.add_argument("--projections", nargs="+", default=["ortho", "persp"],
                    choices=["ortho", "persp"])
    ap.add_argument("--tfs", nargs="+", default=["smooth", "sharp"],
                    choices=["smooth", "sharp", "tent200", "tent1000", "rings"])
    ap.add_argument("--mesh", default="TrefoilTube", choices=sorted(MESHES))
    ap.add_argument("--renderers", nargs="+", default=ALL_RENDERERS, choices=ALL_RENDERERS)
    ap.add_argument("--frames", type=int, metavar="N",
                    help="timed frames per renderer, fewer than 5 allowed (a loaded machine)")
    ap.add_argument("--large", action="store_true",
                    help="cells 100k .. 2M (ignores maxCells), every renderer at every size")
    ap.add_argument("--short", action="store_true", help="512x512 and the sharp TF only")
    ap.add_argument("--narrow", action="store_true",
                    help="issue 13: gum EXACT against VTK's projected tetra on the narrow "
                    "transfer functions (tents 1/200 and 1/1000 of the range, two rings)")
    ap.add_argument("--gum-opacity-mapping", choices=["linear", "transmittance"],
                    help="the OpacityMapping of gum's mappers (default theirs, linear); each "
                    "renderer is measured against the reference of its own model")
    ap.add_argument("--control-points", type=int, nargs="+", metavar="N",
                    help="instead: the cost of EXACT's control-point loop, a box whose scalar "
                    "is x seen along x, N control points evenly over the range (every ray "
                    "crosses all N)")
    args = ap.parse_args(argv)
    global GUM_OPACITY_MAPPING
    if args.gum_opacity_mapping == "transmittance":
        GUM_OPACITY_MAPPING = gum.gumPreIntegratedProjectedTetrahedraMapper.TRANSMITTANCE
    elif args.gum_opacity_mapping == "linear":
        GUM_OPACITY_MAPPING = gum.gumPreIntegratedProjectedTetrahedraMapper.LINEAR_ATTENUATION
    # the issue asks for the median of at least 5 frames; --frames allows fewer on a loaded
    # machine (then compare the interleaved ratios and the processor time per frame)
    repeats = args.frames if args.frames else max(5, args.repeats)
    if args.cells:
        cells = args.cells
    elif args.large:
        cells = LADDER
    else:
        cells = [c for c in LADDER if c <= args.max_cells] or [args.max_cells]
    images = [512] if args.short else args.images
    tfs = ["sharp"] if args.short else args.tfs
    if args.narrow:
        # the narrow functions, or those of --tfs where it names some of them
        narrow = ["tent200", "tent1000", "rings"]
        tfs = [t for t in args.tfs if t in narrow] or narrow
        if args.renderers == ALL_RENDERERS:
            args.renderers = ["gum-exact", "vtk-projected-tetra"]
    if args.control_points:
        return control_point_cost(args.control_points, images[0], repeats)
    cpu_images = images if args.large else args.cpu_images
    if gum_mapper_class() is None:
        log("note: this build has no gumPreIntegratedProjectedTetrahedraMapper; gum rows are "
            "left out")

    win, _ = make_window(64)
    win.Render()
    gl = gl_renderer_string(win)
    log("GL_RENDERER: " + gl)
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(COLUMNS)
    sys.stdout.flush()

    for n in cells:
        t = time.perf_counter()
        mesh = make_mesh(args.mesh, n)
        b = mesh.GetBounds()
        diagonal = math.sqrt(sum((b[2 * k + 1] - b[2 * k]) ** 2 for k in range(3)))
        rng = mesh.GetPointData().GetScalars().GetRange()
        log("%s: %d tets (%.1f s)" % (args.mesh, mesh.GetNumberOfCells(),
                                      time.perf_counter() - t))
        for size in images:
            for projection in args.projections:
                for tf in tfs:
                    prop = make_property(tf, rng, diagonal)
                    names = [nm for nm in args.renderers
                             if size in cpu_images or nm not in ("vtk-bunyk", "vtk-zsweep")]
                    results = run_scene(mesh, prop, names, projection, repeats, size)
                    refs = {}
                    for name in names:
                        r = results.get(name)
                        if r is None:
                            continue
                        key = r["model"]
                        if key not in refs:
                            refs[key] = reference(mesh, prop, r["camera"], size, key)
                        ref, ref_s = refs[key]
                        rms, mx, p999, ssim = metrics_of(r["image"], ref)
                        lit = int(np.count_nonzero(r["image"].max(axis=2) > 2))
                        row = [args.mesh, mesh.GetNumberOfCells(), size, size, projection, tf,
                               name, r["mode"], key, "%.4f" % r["first"],
                               "%.4f" % r["median"], r["frames"], "%.3f" % rms, "%.1f" % mx,
                               "%.2f" % p999, "%.4f" % ssim, "%.4f" % r["sort"], "%.4f" % r["draw"],
                               "%.3f" % ref_s, lit, gl, "%.0f" % r["rays"], "%.0f" % r["steps"],
                               "%.4g" % (r["rays"] / r["draw"]),
                               "%.4g" % (r["steps"] / r["draw"]), "%.4f" % r["cpu"]]
                        out.writerow(row)
                        sys.stdout.flush()
                        log("  %4d² %-5s %-6s %-20s first %7.3f s  median %7.3f s  cpu %7.3f s"
                            "  RMS %6.2f  max %5.1f" % (size, projection, tf, name, r["first"],
                                                        r["median"], r["cpu"], rms, mx))
    win.Finalize()
    return 0


if __name__ == "__main__":
    sys.exit(main())
