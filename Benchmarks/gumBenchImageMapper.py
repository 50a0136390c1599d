#!/usr/bin/env python3
"""Image-data volume mappers: frame time, GPU memory and error against the exact reference
(issue 18's benchmark).

In one run, for each scene (volume x transfer function x image size x projection), renders with
VTK's vtkOpenGLGPUVolumeRayCastMapper (what ParaView's vtkSmartVolumeMapper uses for image data
on a GPU) at its default sample distance and at 1/2, 1/4, 1/8 of it, and with gum's
gumPreIntegratedVolumeMapper (EXACT at 1 and 1/2 of it, FAST_2D at 1, 1/2 and 1/4; TextureMode
FULL, and ADAPTIVE rows where the package's mapper has that texture mode), and measures for each

* the first frame (a fresh mapper: texture upload, shader compile, first draw), separately;
* the median of `repeats` further frames of the same view, **interleaved**: every round renders
  one frame of every renderer of the scene, so a change of the machine's load during the run
  falls on all renderers alike;
* for gum, the volume texture's memory as a fraction of FULL's (texture_fraction) and, in
  ADAPTIVE, the scalar error the adaptive texture reached (adaptive_error, a fraction of the
  range; the bound is error_bound);
* a GPU memory estimate (the textures each mapper allocates, from their formats; see
  `gpu_memory`): the volume texture (VTK: the scalar type's size, R8 for uint8; gum FULL: the
  same for 8/16-bit integers since native texels (R32F, 4 B per voxel, before), R32F for the
  other types; ADAPTIVE: what the mapper reports), gum's block grid and FAST_2D table, and the
  per-viewport buffers (VTK: its depth texture; gum: its RGBA32F image, depth and counter
  targets). Transfer-function tables of a few KiB are not counted;
* the error of the first frame's 8-bit image against gum's image-data reference
  (gumReferenceRenderer on vtkImageData: the trilinear field, rays through pixel centres cut at
  every voxel face and transfer-function node, integrated to convergence in double precision;
  its residual, GetMaxResidual, is a column), composited over black, in 1/255 over the pixels
  either image covers: RMS and max. Each renderer is compared with the reference of its own
  opacity convention: both VTK's GPU ray caster (measured, RenderingReference.
  PythonImageOpacityMapping) and gum's mapper (its default) use TRANSMITTANCE, tau = -ln(1 - o) / u,
  so one reference per scene serves all rows (the column opacity_model says which). An exact
  renderer still shows about 0.3/255 RMS from the framebuffer's 8-bit rounding.

Volumes: `blobs` (gumImageSource NOISY_BLOBS, uint8, --dims points per axis, seed 1) and `frog`
(the committed real crop Data/frog_tissues_64.vti: 64^3 uint8 tissue labels 0-29, spacing
1 x 1 x 1.5; --frog takes a larger crop made as Data/README.md describes). Sample distances are
in voxels of the finest axis (1 = what VTK uses by default: AutoAdjustSampleDistances on at
full resolution, the smallest world spacing; here set explicitly with AutoAdjust off).

Transfer functions: `smooth` (colour and opacity ramps over the range, opacity 0.8 per unit
distance of 4 voxels), `tent200` and `tent1000` (a faint ramp plus one tent of 1/200 resp.
1/1000 of the scalar range at 60 % of it, peak opacity 0.9 per 0.05 voxels): the narrow
features that post-classification at a fixed sample distance misses or rings on, and that
pre-integration is for (thesis §5.1).

Sizes. Default (what scripts/benchmark.sh runs): blobs 64^3 and the frog crop, 512^2, parallel
projection, the three transfer functions; with 3 repeats it took 318 s of processor time (19.5
min of wall clock at a load of 13-18, 2-core llvmpipe machine) while EXACT integrated chords.
Since EXACT's exact voxel cells (ExactCells, on by default) an EXACT frame on the tents takes
about 23 s at 512^2 on llvmpipe (blobs), so the default run now takes several times longer
there; `--renderers vtk-gpu gum-fast-2d` or `--gum-distances 1` keep it short. `--large` (documented, not run here: the
reference alone needs hours at 512^3): blobs 128^3, 256^3, 512^3 and --frog if given, 512^2 and
1024^2, parallel and perspective; on a real GPU pass --reference-cache to keep the references
between runs.

Output: CSV on stdout (one row per scene and renderer), progress on stderr. The plots are
Benchmarks/plot_gumBenchImageMapper.py (time against error, memory against error) which also
prints the issue's targets.

    usage: gumBenchImageMapper.py [repeats=3] [--large] [--volumes blobs frog] [--dims N ...]
           [--images S ...] [--tfs smooth tent200 tent1000] [--projections ortho persp]
           [--distances D ...] [--gum-distances D ...] [--renderers NAME ...]
           [--frog FILE] [--reference-cache DIR] [--no-header]
"""
import argparse
import csv
import os
import statistics
import sys
import time

import numpy as np

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkColorTransferFunction, vtkRenderer,
                                         vtkRenderWindow, vtkVolume, vtkVolumeProperty,
                                         vtkWindowToImageFilter)
from vtkmodules.util.numpy_support import vtk_to_numpy
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (OpenGL factory overrides)
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

import gum

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
# sample distances in voxels of the finest axis: VTK's default (1) and 1/2, 1/4, 1/8 of it
DISTANCES = [1.0, 0.5, 0.25, 0.125]
# gum's: EXACT (the slow one on llvmpipe: ~10x VTK's frame at one voxel) at 1 and 1/2, FAST_2D
# also at 1/4 (--gum-distances sets one list for all modes)
GUM_DISTANCES = {"gum-exact": [1.0, 0.5], "gum-fast-2d": [1.0, 0.5, 0.25], "gum-hybrid": [1.0, 0.5]}
TFS = ["smooth", "tent200", "tent1000"]
VOLUMES = ["blobs", "frog"]
# gum's image-data mapper: (renderer name, mode setter)
GUM_MODES = [("gum-exact", "SetModeToExact"), ("gum-fast-2d", "SetModeToFast2D"),
             ("gum-hybrid", "SetModeToHybrid")]
# ADAPTIVE texture mode (issue 18 item 3), where the mapper has it: error bounds (fractions of
# the scalar range, L-infinity; blocks empty where the transfer function has zero extinction
# (AdaptiveEmptyFromTransferFunction) or all at the volume's minimum (AdaptiveEmptyRange [min,
# min]: the background, transparent in every transfer function here), block size 17) of the
# rows, each at the first sample distance only
ADAPTIVE_BOUNDS = [0.01, 0.05]
FIELDS = ["renderer", "mode", "texture_mode", "error_bound", "volume", "dims", "scalar_type",
          "tf", "width", "projection", "sample_distance", "sample_distance_world",
          "opacity_model", "first_frame_s", "median_frame_s", "frames", "gpu_volume_mib",
          "gpu_total_mib", "texture_fraction", "adaptive_error", "rms_covered", "max_error",
          "covered_pixels", "reference_s",
          "reference_residual", "load_1min", "gl_renderer"]
MIB = 1024.0 * 1024.0


def blobs(dims):
    src = gum.gumImageSource()
    src.SetImageType(src.NOISY_BLOBS)
    src.SetDimensions(dims, dims, dims)
    src.SetSeed(1)
    src.Update()
    return src.GetOutput()


def frog(path):
    r = vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    if img.GetPointData().GetArray("tissue") is not None:
        img.GetPointData().SetActiveScalars("tissue")
    return img


def volumes(args):
    """(name, dims label, vtkImageData) of the run."""
    out = []
    for name in args.volumes:
        if name == "blobs":
            for d in args.dims:
                out.append(("blobs", "%d^3" % d, blobs(d)))
        else:
            img = frog(args.frog)
            out.append(("frog", "x".join(str(n) for n in img.GetDimensions()), img))
    return out


def transfer_function(name, lo, hi):
    """smooth: ramps, opacity 0.8 per unit distance 4 voxels; tents: a faint ramp (opacity
    <= 0.0005) plus the tent (peak 0.9) per unit distance 0.05 voxels."""
    unit = 4.0 if name == "smooth" else 0.05
    ctf = vtkColorTransferFunction()
    ctf.AddRGBPoint(lo, 0.1, 0.3, 0.9)
    ctf.AddRGBPoint(lo + 0.6 * (hi - lo), 0.9, 0.8, 0.1)
    ctf.AddRGBPoint(hi, 0.9, 0.2, 0.1)
    otf = vtkPiecewiseFunction()
    if name == "smooth":
        otf.AddPoint(lo, 0.0)
        otf.AddPoint(hi, 0.8)
    else:
        w = (hi - lo) / (200.0 if name == "tent200" else 1000.0)
        m = lo + 0.6 * (hi - lo)
        otf.AddPoint(lo, 0.0)
        otf.AddPoint(m - w / 2, 0.0002)
        otf.AddPoint(m, 0.9)
        otf.AddPoint(m + w / 2, 0.0002)
        otf.AddPoint(hi, 0.0005)
    prop = vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetInterpolationTypeToLinear()
    return prop


def camera(data, projection):
    b = data.GetBounds()
    c = [(b[0] + b[1]) / 2.0, (b[2] + b[3]) / 2.0, (b[4] + b[5]) / 2.0]
    size = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    cam = vtkCamera()
    cam.SetFocalPoint(*c)
    cam.SetPosition(c[0] + 2.2 * size, c[1] + 1.5 * size, c[2] + 3.0 * size)
    cam.SetViewUp(0, 1, 0)
    cam.SetParallelProjection(1 if projection == "ortho" else 0)
    cam.SetParallelScale(0.9 * size)
    cam.SetViewAngle(30.0)
    return cam


def reference(data, prop, cam, size):
    r = gum.gumReferenceRenderer()
    r.SetInputData(data)
    r.SetVolumeProperty(prop)
    r.SetCamera(cam)
    r.SetSize(size, size)
    r.SetOpacityMappingToTransmittance()  # the convention of both mappers measured here
    start = time.perf_counter()
    r.Update()
    seconds = time.perf_counter() - start
    out = r.GetOutput()
    img = vtk_to_numpy(out.GetPointData().GetArray("gumRGBA")).reshape(size, size, 4)
    return img.astype(np.float64), seconds, r.GetMaxResidual()


def cached_reference(args, key, data, prop, cam, size):
    """reference(), kept in --reference-cache (the image, its time and residual) if given."""
    if not args.reference_cache:
        return reference(data, prop, cam, size)
    os.makedirs(args.reference_cache, exist_ok=True)
    path = os.path.join(args.reference_cache, "ref_%s.npz" % key)
    if os.path.exists(path):
        z = np.load(path)
        return z["image"], float(z["seconds"]), float(z["residual"])
    img, seconds, residual = reference(data, prop, cam, size)
    np.savez(path, image=img, seconds=seconds, residual=residual)
    return img, seconds, residual


class Window:
    """One render window with one volume (kept for the timed re-renders)."""

    def __init__(self, mapper, data, prop, cam, size):
        mapper.SetInputData(data)
        self.mapper = mapper
        self.volume = vtkVolume()
        self.volume.SetMapper(mapper)
        self.volume.SetProperty(prop)
        self.renderer = vtkRenderer()
        self.renderer.AddVolume(self.volume)
        self.renderer.SetBackground(0, 0, 0)
        self.renderer.SetActiveCamera(cam)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(size, size)
        self.window.AddRenderer(self.renderer)
        self.size = size

    def frame(self):
        start = time.perf_counter()
        self.renderer.ResetCameraClippingRange()
        self.window.Render()
        self.window.WaitForCompletion()
        return time.perf_counter() - start

    def image(self):
        grab = vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.SetInputBufferTypeToRGB()
        grab.ReadFrontBufferOff()
        grab.Update()
        a = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())
        return a.reshape(self.size, self.size, 3).astype(np.float64)

    def gl_renderer(self):
        info = self.window.ReportCapabilities() or ""
        for line in info.splitlines():
            if "OpenGL renderer string" in line:
                return line.split(":", 1)[1].strip()
        return ""

    def release(self):
        self.window.Finalize()


def min_spacing(data):
    return min(abs(s) for s in data.GetSpacing())


def voxel_count(data):
    n = data.GetDimensions()
    return float(n[0]) * n[1] * n[2]


def gpu_memory(name, mapper, data, width):
    """(volume MiB, total MiB): the textures the mapper allocates, from their formats.

    VTK 9.2 (vtkVolumeTexture): one component in the scalar type's size (uint8 -> R8, 16-bit ->
    R16, float -> R32F; double becomes float), plus a depth texture of the viewport (4 B per
    pixel). gum FULL: the scalar type's native texels for 8/16-bit integers (R8 / R16,
    NativeTextures), R32F otherwise (GetTextureBytesPerVoxel), one byte per block, FAST_2D's RGBA32F
    table (TableSize^2 x 16 B), HYBRID's two RGBA32F node tables (2 MiB) and cell flags (one
    byte per voxel cell, counted with the volume), and per viewport RGBA32F image + 32-bit depth + RGBA32F counters
    (36 B per pixel). The volume's textures: the mapper's own figure (GetTextureMemoryBytes: FULL's
    texture, ADAPTIVE's packed and index textures) where it has one."""
    pixels = float(width) * width
    if name.startswith("vtk"):
        size = min(4, data.GetPointData().GetScalars().GetDataTypeSize())
        vol = voxel_count(data) * size
        return vol / MIB, (vol + 4.0 * pixels) / MIB
    if hasattr(mapper, "GetTextureMemoryBytes") and mapper.GetTextureMemoryBytes() > 0:
        vol = float(mapper.GetTextureMemoryBytes())  # FULL or ADAPTIVE's packed + index textures
    else:
        vol = voxel_count(data) * mapper.GetTextureBytesPerVoxel()
    vol += float(mapper.GetNumberOfBlocks())
    table = 16.0 * mapper.GetTableSize() ** 2 if mapper.GetMode() == mapper.FAST_2D else 0.0
    if getattr(mapper, "HYBRID", None) is not None and mapper.GetMode() == mapper.HYBRID:
        # the integral-function and point tables (2 x 1024 x 64 RGBA32F), one byte per cell
        n = data.GetDimensions()
        vol += float(max(1, n[0] - 1) * max(1, n[1] - 1) * max(1, n[2] - 1))
        table = 2.0 * 1024 * 64 * 16
    return vol / MIB, (vol + table + 36.0 * pixels) / MIB


def vtk_renderers(distances):
    """(name, mode, texture mode, bound, distance in voxels, factory(data)) for VTK's GPU ray
    caster at each sample distance."""
    def make(d):
        def factory(data):
            m = vtkOpenGLGPUVolumeRayCastMapper()
            m.SetAutoAdjustSampleDistances(0)
            m.SetSampleDistance(d * min_spacing(data))
            return m
        return factory
    return [("vtk-gpu", "post-classification", "full", "", d, make(d)) for d in distances]


def gum_renderers(distances):
    """gum's image-data mapper: each mode at each sample distance (SampleDistanceMode VOXELS,
    TRANSMITTANCE, statistics off: no read-back in the timed frames), TextureMode FULL, and
    ADAPTIVE at each of ADAPTIVE_BOUNDS where the mapper has it."""
    cls = getattr(gum, "gumPreIntegratedVolumeMapper", None)
    if cls is None:
        return []
    probe = cls()
    textures = [("full", None, "")]
    if hasattr(cls, "ADAPTIVE") and hasattr(probe, "SetAdaptiveErrorBound"):
        textures += [("adaptive", "SetAdaptiveErrorBound", b) for b in ADAPTIVE_BOUNDS]
    out = []
    for name, mode in GUM_MODES:
        if not hasattr(probe, mode):
            continue
        for texture, bound_setter, bound in textures:
            label = name if texture == "full" else "%s-adaptive-%g" % (name, bound)
            steps = distances or GUM_DISTANCES[name]
            if texture == "adaptive":
                steps = steps[:1]  # ADAPTIVE at the first (VTK's default) distance only
            for d in steps:
                def factory(data, mode=mode, d=d, texture=texture, bound_setter=bound_setter,
                            bound=bound):
                    m = cls()
                    getattr(m, mode)()
                    m.SetOpacityMappingToTransmittance()
                    m.SetSampleDistanceMode(cls.VOXELS)
                    m.SetSampleDistance(d)
                    m.ComputeStatisticsOff()
                    if texture == "adaptive":
                        m.SetTextureMode(cls.ADAPTIVE)
                        getattr(m, bound_setter)(bound)
                        m.AdaptiveEmptyFromTransferFunctionOn()
                        lo = data.GetPointData().GetScalars().GetRange()[0]
                        m.UseAdaptiveEmptyRangeOn()  # the background value: transparent in
                        m.SetAdaptiveEmptyRange(lo, lo)  # every transfer function here
                    return m
                out.append((label, name[4:], texture, bound, d, factory))
    return out


def errors(ref, shown):
    covered = (ref[:, :, 3] > 0) | (shown.max(axis=2) > 0)
    d = np.clip(ref[:, :, :3][covered], 0.0, 1.0) * 255.0 - shown[covered]
    if d.size == 0:
        return 0.0, 0.0, 0
    return float(np.sqrt((d ** 2).mean())), float(np.abs(d).max()), int(covered.sum())


def run_scene(args, writer, vol_name, dims, data, tf, size, projection, renderers):
    lo, hi = data.GetPointData().GetScalars().GetRange()
    prop = transfer_function(tf, lo, hi)
    cam = camera(data, projection)
    key = "%s_%s_%d_%s_%s" % (vol_name, dims, size, tf, projection)
    ref, ref_s, residual = cached_reference(args, key, data, prop, cam, size)
    print("%s: reference %.1f s, residual %.1e, load %.1f" % (key, ref_s, residual,
                                                              os.getloadavg()[0]),
          file=sys.stderr)
    windows, firsts, shown = [], [], []
    for entry in renderers:
        w = Window(entry[5](data), data, prop, cam, size)
        firsts.append(w.frame())
        shown.append(w.image())
        windows.append(w)
    times = [[] for _ in windows]
    for _ in range(max(1, args.repeats)):  # interleaved rounds
        for k, w in enumerate(windows):
            times[k].append(w.frame())
    gl = windows[0].gl_renderer() if windows else ""
    for k, (name, mode, texture, bound, distance, _) in enumerate(renderers):
        w = windows[k]
        rms, worst, covered = errors(ref, shown[k])
        vol_mib, total_mib = gpu_memory(name, w.mapper, data, size)
        gum_mapper = not name.startswith("vtk")
        world = (w.mapper.GetLastSampleDistance() if gum_mapper
                 else w.mapper.GetSampleDistance())
        fraction, reached = "", ""
        if gum_mapper and hasattr(w.mapper, "GetFullTextureMemoryBytes"):
            if w.mapper.GetFullTextureMemoryBytes() > 0:
                fraction = "%.4f" % (w.mapper.GetTextureMemoryBytes() /
                                     w.mapper.GetFullTextureMemoryBytes())
            if texture == "adaptive":
                reached = "%.3g" % (w.mapper.GetAdaptiveMaxError() / max(hi - lo, 1e-300))
        row = dict(renderer=name, mode=mode, texture_mode=texture, error_bound=bound,
                   volume=vol_name, dims=dims,
                   scalar_type=data.GetPointData().GetScalars().GetDataTypeAsString(), tf=tf,
                   width=size, projection=projection, sample_distance=distance,
                   sample_distance_world="%.4g" % world, opacity_model="transmittance",
                   first_frame_s="%.4f" % firsts[k],
                   median_frame_s="%.4f" % statistics.median(times[k]), frames=len(times[k]),
                   gpu_volume_mib="%.3f" % vol_mib, gpu_total_mib="%.3f" % total_mib,
                   texture_fraction=fraction, adaptive_error=reached,
                   rms_covered="%.4f" % rms, max_error="%.2f" % worst, covered_pixels=covered,
                   reference_s="%.2f" % ref_s, reference_residual="%.2e" % residual,
                   load_1min="%.1f" % os.getloadavg()[0], gl_renderer=gl)
        writer.writerow(row)
        print("  %-22s d=%-6g %.3f s/frame, %.2f MiB, RMS %.2f/255, max %.1f/255"
              % (name, distance, statistics.median(times[k]), total_mib, rms, worst),
              file=sys.stderr)
    sys.stdout.flush()
    for w in windows:
        w.release()


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("repeats", nargs="?", type=int, default=3)
    p.add_argument("maxCells", nargs="?", type=int, default=None, help="ignored (benchmark.sh)")
    p.add_argument("--large", action="store_true",
                   help="blobs 128^3-512^3, 512^2 and 1024^2, both projections (not run here)")
    p.add_argument("--volumes", nargs="+", default=VOLUMES, choices=VOLUMES)
    p.add_argument("--dims", type=int, nargs="+", default=None, help="blobs: points per axis")
    p.add_argument("--frog", default=os.path.join(ROOT, "Data", "frog_tissues_64.vti"))
    p.add_argument("--images", type=int, nargs="+", default=None)
    p.add_argument("--distances", type=float, nargs="+", default=DISTANCES,
                   help="VTK's sample distances in voxels of the finest axis")
    p.add_argument("--gum-distances", type=float, nargs="+", default=None,
                   help="gum's sample distances, all modes (default: EXACT 1 0.5, FAST_2D "
                   "1 0.5 0.25)")
    p.add_argument("--tfs", nargs="+", default=TFS, choices=TFS)
    p.add_argument("--projections", nargs="+", default=None, choices=["ortho", "persp"])
    p.add_argument("--renderers", nargs="+", default=None,
                   help="only these (vtk-gpu, gum-exact, gum-fast-2d, ...); default all")
    p.add_argument("--reference-cache", default=None,
                   help="folder to keep the reference images in (.npz per scene) between runs")
    p.add_argument("--no-header", action="store_true", help="append to an earlier CSV")
    args = p.parse_args(argv)
    args.dims = args.dims or ([128, 256, 512] if args.large else [64])
    args.images = args.images or ([512, 1024] if args.large else [512])
    args.projections = args.projections or (["ortho", "persp"] if args.large else ["ortho"])
    writer = csv.DictWriter(sys.stdout, fieldnames=FIELDS)
    if not args.no_header:
        writer.writeheader()
    renderers = vtk_renderers(args.distances) + gum_renderers(args.gum_distances)
    if args.renderers:
        renderers = [r for r in renderers if r[0] in args.renderers]
    start = time.process_time()
    for vol_name, dims, data in volumes(args):
        for tf in args.tfs:
            for size in args.images:
                for projection in args.projections:
                    run_scene(args, writer, vol_name, dims, data, tf, size, projection,
                              renderers)
    print("processor time of this process: %.0f s" % (time.process_time() - start),
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
