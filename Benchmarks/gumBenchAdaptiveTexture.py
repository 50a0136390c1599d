#!/usr/bin/env python3
"""Adaptive volume textures (thesis §5.3; issue 18's memory benchmark): memory against error
bound, for gum's gumAdaptiveVolumeTexture, the full texture and OpenVDB's tolerance-pruned tree
of the same volume, in the same run.

Volumes:
* synthetic: gumImageSource's noisy blobs (float, SIZE^3, default 128), Gaussian-smoothed
  (sigma 1.5 voxels) and shifted so that the lower half of its values becomes exactly 0
  (v = max(v - median, 0)): at least half empty space, empty range [0, 0];
* frog: PyVista's frog_tissues.vti (500 x 470 x 136 uint8 labels, 0 = background, empty range
  [0, 0]); channels: PyVista's channels.vti (251 x 251 x 101, the cell array `facies` turned
  into point data by vtkCellDataToPointData, as float32; no empty range). Both are read from
  $GUM_PYVISTA_EXAMPLES or /tmp/pv/pyvista/examples, extracted offline from the wheel as
  Data/README.md says (`pip download --no-deps pyvista==0.49.3 -d /tmp/pv && cd /tmp/pv &&
  unzip -q pyvista-*.whl 'pyvista/examples/*.vti'`); missing files are skipped with a note on
  stderr. Nothing is committed.

For each volume and L-infinity bound (a fraction of the value range), block sizes 9 and 17:
bytes of packed + index texture (float32 texels, RGBA32F index), the error reached (max and RMS
over points outside empty blocks, measured by the texture lookup itself) and the processor
seconds of the build (2 threads; the machine is shared, so only a rough figure).
`full` rows: the full texture at the input's type and as float32. `openvdb` rows:
build/bin/gumOpenVDBMemory (Benchmarks/OpenVDBMemory.cxx; built on demand when OpenVDB is
installed), a FloatGrid with background = the empty value and tolerance = the same bound
(half for copyFromDense, half for prune), its memUsage() and its measured error; skipped when
the program cannot be built.

Output: CSV on stdout, progress on stderr.

    usage: gumBenchAdaptiveTexture.py [repeats=1] [size=128] [volume-name-filter]

`--mapper [size=128] [frames=3] [pixels=256]`: the mapper's TextureMode FULL against ADAPTIVE
(gumPreIntegratedVolumeMapper, EXACT, one voxel per step, early termination at 0.998) in one
run, frames interleaved (FULL, ADAPTIVE 1 % with the hardware filter, ADAPTIVE 1 % by eight
texel fetches, ADAPTIVE 5 %, FULL, ...; empty range [0, 0]) after one untimed frame
each (uploads, the build, shader compilation), camera turning 10 degrees per frame; on the
half-empty synthetic volume above and the committed frog crop Data/frog_tissues_64.vti, with a
smooth opacity ramp over the values above the empty range, and the synthetic volume as uint16
(scaled to 0 - 65535: R16 texels, NativeTextures). Rows: texture bytes (what the mapper
uploads: 1, 2 or 4 per voxel (R8 for the uint8 frog, R16, R32F), or packed texels at that size
+ index x 16), the error reached, the build's
processor seconds, the median frame time (LastDrawTime: uploads and rays, read-back of the
counters off), the largest pixel difference from FULL's image, the GL renderer and the load.
"""
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkCellDataToPointData
from vtkmodules.vtkImagingGeneral import vtkImageGaussianSmooth
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData

import gum

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(HERE)
BUILD = os.environ.get("GUM_BUILD_DIR", os.path.join(SRC, "build"))
EXAMPLES = os.environ.get("GUM_PYVISTA_EXAMPLES", "/tmp/pv/pyvista/examples")
BOUNDS = [0.0025, 0.005, 0.01, 0.02, 0.05, 0.1]
BLOCKS = [9, 17]
THREADS = 2


def log(*a):
    print(*a, file=sys.stderr, flush=True)


def image_from(values, dims, name="s"):
    img = vtkImageData()
    img.SetDimensions(*dims)
    a = numpy_to_vtk(np.ascontiguousarray(values).ravel(), deep=1)
    a.SetName(name)
    img.GetPointData().SetScalars(a)
    return img


def synthetic(n):
    s = gum.gumImageSource()
    s.SetImageType(gum.gumImageSource.NOISY_BLOBS)
    s.SetOutputScalarType(gum.gumImageSource.FLOAT)
    s.SetDimensions(n, n, n)
    s.SetSeed(1)
    g = vtkImageGaussianSmooth()
    g.SetInputConnection(s.GetOutputPort())
    g.SetStandardDeviations(1.5, 1.5, 1.5)
    g.Update()
    v = vtk_to_numpy(g.GetOutput().GetPointData().GetScalars()).astype(np.float32)
    v = np.maximum(v - np.median(v), 0.0).astype(np.float32)
    return image_from(v, (n, n, n)), (0.0, 0.0)


def read(name):
    path = os.path.join(EXAMPLES, name)
    if not os.path.exists(path):
        log("missing %s: skipped (see the usage note)" % path)
        return None
    r = vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def frog():
    img = read("frog_tissues.vti")
    return None if img is None else (img, (0.0, 0.0))


def channels():
    img = read("channels.vti")
    if img is None:
        return None
    c = vtkCellDataToPointData()
    c.SetInputData(img)
    c.Update()
    # the averaged labels arrive as int64, which no GPU texture holds: float32, as a full
    # texture of them would be
    facies = vtk_to_numpy(c.GetOutput().GetPointData().GetArray("facies")).astype(np.float32)
    return image_from(facies, c.GetOutput().GetDimensions(), "facies"), None


def openvdb_program():
    exe = os.environ.get("GUM_OPENVDB_MEMORY", os.path.join(BUILD, "bin", "gumOpenVDBMemory"))
    if not os.path.exists(exe) and "GUM_OPENVDB_MEMORY" not in os.environ:
        subprocess.run(["cmake", "--build", BUILD, "--target", "gumOpenVDBMemory"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if not os.path.exists(exe):
        log("gumOpenVDBMemory not available (OpenVDB not installed?): openvdb rows skipped")
        return None
    return exe


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    size = int(sys.argv[2]) if len(sys.argv) > 2 else 128
    vdb = openvdb_program()
    print("volume,dims,dtype,empty_fraction,method,block_size,bound_rel,bound_abs,bytes,"
          "ratio_to_full,ratio_to_full_float,max_error,rms_error,cpu_seconds")
    volumes = [("synthetic%d" % size, lambda: synthetic(size)), ("frog", frog), ("channels", channels)]
    only = sys.argv[3] if len(sys.argv) > 3 else ""
    for name, make in volumes:
        if only not in name:
            continue
        made = make()
        if made is None:
            continue
        img, empty = made
        arr = img.GetPointData().GetScalars()
        values = vtk_to_numpy(arr).astype(np.float64)
        lo, hi = float(values.min()), float(values.max())
        dims = img.GetDimensions()
        dtype = arr.GetDataTypeAsString()
        full = values.size * arr.GetDataTypeSize()
        full_float = values.size * 4
        empty_fraction = float(np.mean((values >= empty[0]) & (values <= empty[1]))) if empty else 0.0
        tag = "%dx%dx%d" % dims
        log("== %s %s %s empty %.3f" % (name, tag, dtype, empty_fraction))
        print("%s,%s,%s,%.4f,full,0,0,0,%d,1,%.6f,0,0,0" % (name, tag, dtype, empty_fraction, full,
                                                           full / full_float))
        raw = None
        if vdb:
            raw = tempfile.NamedTemporaryFile(suffix=".raw", delete=False)
            raw.write(values.astype(np.float32).tobytes())
            raw.close()
        for bound in BOUNDS:
            for b in BLOCKS:
                times = []
                for _ in range(repeats):
                    f = gum.gumAdaptiveVolumeTexture()
                    f.SetInputData(img)
                    f.SetBlockSize(b)
                    f.SetErrorBound(bound)
                    f.SetNumberOfThreads(THREADS)
                    if empty:
                        f.SetUseEmptyRange(True)
                        f.SetEmptyRange(*empty)
                    t0 = time.process_time()
                    f.Update()
                    times.append(time.process_time() - t0)
                out = f.GetOutput()
                fd = out.GetFieldData()
                mem = fd.GetArray("gumAdaptiveMemoryBytes").GetValue(0)
                print("%s,%s,%s,%.4f,adaptive,%d,%g,%.9g,%d,%.6f,%.6f,%.9g,%.9g,%.3f" % (
                    name, tag, dtype, empty_fraction, b, bound, bound * (hi - lo), mem, mem / full,
                    mem / full_float, fd.GetArray("gumMaxError").GetValue(0),
                    fd.GetArray("gumRMSError").GetValue(0), sorted(times)[len(times) // 2]))
                sys.stdout.flush()
                log("  adaptive b=%d bound %g: %.3f of full, error %.4g" % (
                    b, bound, mem / full, fd.GetArray("gumMaxError").GetValue(0)))
            if vdb:
                background = empty[0] if empty else 0.0
                r = subprocess.run([vdb, raw.name, str(dims[0]), str(dims[1]), str(dims[2]),
                                    repr(background), repr(bound * (hi - lo))],
                                   capture_output=True, text=True)
                if r.returncode == 0:
                    mem, err, rms, _active, secs = r.stdout.strip().split(",")
                    mem = int(mem)
                    print("%s,%s,%s,%.4f,openvdb,8,%g,%.9g,%d,%.6f,%.6f,%s,%s,%s" % (
                        name, tag, dtype, empty_fraction, bound, bound * (hi - lo), mem, mem / full,
                        mem / full_float, err, rms, secs))
                    log("  openvdb bound %g: %.3f of full, error %s" % (bound, mem / full, err))
                else:
                    log("  openvdb failed: %s" % r.stderr.strip())
        if raw:
            os.unlink(raw.name)


def frog_crop():
    r = vtkXMLImageDataReader()
    r.SetFileName(os.path.join(SRC, "Data", "frog_tissues_64.vti"))
    r.Update()
    img = r.GetOutput()
    img.GetPointData().SetActiveScalars("tissue")
    return img


def mapper_benchmark(size=128, frames=3, pixels=256):
    """FULL against ADAPTIVE frame times, interleaved (see the module's usage)."""
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer,
                                             vtkRenderWindow, vtkVolume, vtkVolumeProperty)
    from vtkmodules.util.numpy_support import vtk_to_numpy as v2n
    print("volume,dims,scalar_type,texture_mode,lookup,bound_rel,texture_bytes,bytes_per_texel,"
          "ratio_to_full,max_error,build_cpu_seconds,frame_ms_median,frame_ms_all,"
          "max_pixel_diff_255,renderer,load")
    # (mode, bound, hardware filtering of the packed texture)
    modes = [("FULL", 0.0, True), ("ADAPTIVE", 0.01, True), ("ADAPTIVE", 0.01, False),
             ("ADAPTIVE", 0.05, True)]
    syn = synthetic(size)[0]
    v = vtk_to_numpy(syn.GetPointData().GetScalars())
    # the same volume as uint16 (a CT's type): R16 texels in FULL and ADAPTIVE (NativeTextures)
    u16 = image_from(np.round(v * (65535.0 / v.max())).astype(np.uint16), syn.GetDimensions())
    for name, img in (("synthetic%d" % size, syn), ("synthetic%d-uint16" % size, u16),
                      ("frog64", frog_crop())):
        lo, hi = img.GetPointData().GetScalars().GetRange()
        b = img.GetBounds()
        extent = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
        ctf = vtkColorTransferFunction()
        ctf.AddRGBPoint(lo, 1.0, 0.3, 0.1)
        ctf.AddRGBPoint(hi, 0.2, 0.4, 1.0)
        otf = vtkPiecewiseFunction()
        otf.AddPoint(lo, 0.0)
        otf.AddPoint(lo + 1e-3 * (hi - lo), 0.0)
        otf.AddPoint(hi, 0.5)
        prop = vtkVolumeProperty()
        prop.SetColor(ctf)
        prop.SetScalarOpacity(otf)
        prop.SetScalarOpacityUnitDistance(extent / 4.0)
        prop.SetInterpolationTypeToLinear()
        scenes = []
        for mode, bound, filtered in modes:
            m = gum.gumPreIntegratedVolumeMapper()
            m.SetAdaptiveHardwareFiltering(filtered)
            m.UseAdaptiveEmptyRangeOn()  # both volumes: 0 is empty
            m.SetAdaptiveEmptyRange(0.0, 0.0)
            m.SetInputData(img)
            m.SetSampleDistanceToOneVoxel()
            m.SetTextureMode(m.FULL if mode == "FULL" else m.ADAPTIVE)
            m.SetAdaptiveErrorBound(bound)
            m.ComputeStatisticsOff()
            m.CaptureImageOn()
            vol = vtkVolume()
            vol.SetMapper(m)
            vol.SetProperty(prop)
            ren = vtkRenderer()
            ren.AddVolume(vol)
            win = vtkRenderWindow()
            win.SetOffScreenRendering(1)
            win.SetMultiSamples(0)
            win.SetSize(pixels, pixels)
            win.AddRenderer(ren)
            ren.ResetCamera()
            ren.GetActiveCamera().Elevation(20.0)
            ren.ResetCameraClippingRange()
            t0 = time.process_time()
            win.Render()  # untimed: uploads, the build, shaders
            scenes.append((mode, bound, filtered, m, ren, win, time.process_time() - t0, []))
        images = {}
        for k in range(frames):
            for mode, bound, filtered, m, ren, win, _, times in scenes:
                ren.GetActiveCamera().Azimuth(10.0)
                ren.ResetCameraClippingRange()
                win.Render()
                times.append(1000.0 * m.GetLastDrawTime())
                if k == frames - 1:
                    w, h = m.GetCapturedImageSize()
                    images[(mode, bound, filtered)] = v2n(m.GetCapturedImage()).reshape(h, w, 4).copy()
        full_image = images[("FULL", 0.0, True)]
        dims = "%dx%dx%d" % img.GetDimensions()
        for mode, bound, filtered, m, ren, win, build, times in scenes:
            diff = 255.0 * float(np.abs(images[(mode, bound, filtered)] - full_image).max())
            lookup = "texture" if mode == "FULL" else ("filtered" if filtered else "8 fetches")
            load = os.getloadavg()[0]
            print("%s,%s,%s,%s,%s,%g,%d,%d,%.4f,%.6g,%.2f,%.1f,%s,%.3f,%s,%.1f" % (
                name, dims, img.GetPointData().GetScalars().GetDataTypeAsString(), mode,
                lookup, bound, m.GetTextureMemoryBytes(), m.GetTextureBytesPerVoxel(),
                m.GetTextureMemoryBytes() / m.GetFullTextureMemoryBytes(),
                m.GetAdaptiveMaxError() if mode != "FULL" else 0.0,
                build if mode != "FULL" else 0.0, sorted(times)[len(times) // 2],
                " ".join("%.0f" % t for t in times), diff,
                m.GetRendererString().split(" (")[0].replace(",", ";"), load))
            sys.stdout.flush()
            log("  %s %s %s %g: %.1f ms, %.3f of full, diff %.2f/255" % (
                name, mode, lookup, bound, sorted(times)[len(times) // 2],
                m.GetTextureMemoryBytes() / m.GetFullTextureMemoryBytes(), diff))


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--mapper":
        mapper_benchmark(*[int(a) for a in sys.argv[2:5]])
    else:
        main()
