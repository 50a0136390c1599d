#!/usr/bin/env python3
"""Image downsampling: time per level and topology kept (issue 16's benchmark; thesis §5.2.2).

Time rows (task=time): one level (2x2x2 -> 1) of a synthetic volume (gumImageSource, vessel
tree) at 128^3 .. 512^3 in uint8, uint16 and float, 2 threads, the median of `repeats` runs,
for gum's gumTopologyGuidedDownsampling (TOPOLOGY, AVERAGE, SUBSAMPLE) and, in the same run on
the same data, VTK's vtkImageShrink3D (averaging, subsampling) and vtkImageResample (linear,
magnification 0.5). Columns: seconds (wall), input voxels per second, ratio to vtkImageShrink3D
averaging of the same volume; and the same in processor time (time.process_time: all threads of
the process), which a loaded shared machine distorts far less than wall time. The methods run
interleaved, one run of each per round, so that the load of a shared machine falls on all of
them alike.

Quality rows (task=quality): the vessel tree and the three-material block at 64^3 (uint8),
one and two levels down, per method, measured independently of gum's classification:
* isosurface components (vtkContourFilter + vtkPolyDataConnectivityFilter) and Euler
  characteristic V - E + F of the isosurface at 32 isovalues spread over the data range:
  mean absolute difference to the original's, and at how many isovalues the method's component
  count is the closest of all methods (ties count for every tied method);
* global maximum and minimum kept exactly (1/0), number of local maxima kept (6-neighbour
  local maxima of the coarse level, strict) relative to the original's;
* RMS and max scalar error after upsampling back onto the original grid (vtkImageReslice,
  trilinear, mirrored borders), in data units.

Output: CSV on stdout, progress on stderr.

    usage: gumBenchDownsampling.py [repeats=3] [maxSize=512] [minSize=128] [time-only]
"""
import statistics
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkFiltersCore import vtkContourFilter, vtkPolyDataConnectivityFilter
from vtkmodules.vtkImagingCore import vtkImageReslice, vtkImageResample, vtkImageShrink3D

import gum

THREADS = 2
TYPES = {"uint8": 0, "uint16": 1, "float": 2}


def source(kind, n, scalar):
    s = gum.gumImageSource()
    s.SetImageType(kind)
    s.SetDimensions(n, n, n)
    s.SetOutputScalarType(scalar)
    s.Update()
    out = s.GetOutput()
    return out


def gum_filter(method, levels=1):
    def make():
        f = gum.gumTopologyGuidedDownsampling()
        f.SetMethod(method)
        f.SetNumberOfLevels(levels)
        f.SetNumberOfThreads(THREADS)
        return f
    return make


def shrink(averaging, levels=1):
    def make():
        f = vtkImageShrink3D()
        f.SetShrinkFactors(2 ** levels, 2 ** levels, 2 ** levels)
        f.SetAveraging(averaging)
        f.SetNumberOfThreads(THREADS)
        return f
    return make


def resample(levels=1):
    def make():
        f = vtkImageResample()
        f.SetAxisMagnificationFactor(0, 0.5 ** levels)
        f.SetAxisMagnificationFactor(1, 0.5 ** levels)
        f.SetAxisMagnificationFactor(2, 0.5 ** levels)
        f.SetInterpolationModeToLinear()
        f.SetNumberOfThreads(THREADS)
        return f
    return make


def methods(levels=1):
    return [("gum_topology", gum_filter(0, levels)), ("gum_average", gum_filter(1, levels)),
            ("gum_subsample", gum_filter(2, levels)), ("vtk_shrink_average", shrink(1, levels)),
            ("vtk_shrink_subsample", shrink(0, levels)), ("vtk_resample_linear", resample(levels))]


def run_once(make, img):
    f = make()
    f.SetInputData(img)
    c0, t0 = time.process_time(), time.perf_counter()
    f.Update()
    t, c = time.perf_counter() - t0, time.process_time() - c0
    return (t, c), f.GetOutput()


def isosurface_stats(img, iso):
    c = vtkContourFilter()
    c.SetInputData(img)
    c.SetValue(0, iso)
    c.ComputeNormalsOff()
    c.ComputeScalarsOff()
    c.Update()
    poly = c.GetOutput()
    conn = vtkPolyDataConnectivityFilter()
    conn.SetInputData(poly)
    conn.SetExtractionModeToAllRegions()
    conn.Update()
    comps = conn.GetNumberOfExtractedRegions()
    polys = poly.GetPolys()
    if polys.GetNumberOfCells() == 0:
        return comps, 0
    conn_arr = vtk_to_numpy(polys.GetConnectivityArray()).reshape(-1, 3)
    edges = np.concatenate([conn_arr[:, [0, 1]], conn_arr[:, [1, 2]], conn_arr[:, [2, 0]]])
    edges.sort(axis=1)
    e = len(np.unique(edges[:, 0].astype(np.int64) * (1 << 32) + edges[:, 1]))
    v = len(np.unique(conn_arr))
    return comps, v - e + len(conn_arr)


def local_maxima(a):
    """Strict 6-neighbour local maxima of a [z, y, x] array (border voxels excluded)."""
    c = a[1:-1, 1:-1, 1:-1]
    m = np.ones(c.shape, bool)
    for ax in range(3):
        for s in (-1, 1):
            m &= c > np.roll(a, s, axis=ax)[1:-1, 1:-1, 1:-1]
    return int(m.sum())


def array_of(img):
    d = img.GetDimensions()
    return vtk_to_numpy(img.GetPointData().GetScalars()).reshape(d[2], d[1], d[0]).astype(np.float64)


def upsample_error(coarse, fine):
    r = vtkImageReslice()
    r.SetInputData(coarse)
    r.SetOutputExtent(fine.GetExtent())
    r.SetOutputOrigin(fine.GetOrigin())
    r.SetOutputSpacing(fine.GetSpacing())
    r.SetInterpolationModeToLinear()
    r.MirrorOn()
    r.Update()
    d = array_of(r.GetOutput()) - array_of(fine)
    return float(np.sqrt((d * d).mean())), float(np.abs(d).max())


def time_rows(repeats, sizes, out):
    for n in sizes:
        for tname, scalar in TYPES.items():
            img = source(1, n, scalar)
            voxels = n ** 3
            times = {name: [] for name, _ in methods()}
            cpus = {name: [] for name, _ in methods()}
            for _ in range(repeats):
                for name, make in methods():
                    (t, c), _ = run_once(make, img)
                    times[name].append(t)
                    cpus[name].append(c)
            ref = statistics.median(times["vtk_shrink_average"])
            cref = statistics.median(cpus["vtk_shrink_average"])
            for name, _ in methods():
                med = statistics.median(times[name])
                cmed = max(statistics.median(cpus[name]), 1e-6)
                out.append(dict(task="time", volume="VesselTree", size=n, dtype=tname, method=name,
                                levels=1, seconds="%.4f" % med,
                                mvoxels_per_s="%.1f" % (voxels / med / 1e6),
                                ratio_vs_shrink_avg="%.2f" % (med / ref),
                                cpu_seconds="%.4f" % cmed,
                                mvoxels_per_cpu_s="%.1f" % (voxels / cmed / 1e6),
                                cpu_ratio_vs_shrink_avg="%.2f" % (cmed / max(cref, 1e-6))))
                print("time %d^3 %s %s: %.3f s (%.0f Mvox/s, %.2fx shrink-avg), processor %.3f s "
                      "(%.0f Mvox/processor-s, %.2fx)"
                      % (n, tname, name, med, voxels / med / 1e6, med / ref, cmed,
                         voxels / cmed / 1e6, cmed / max(cref, 1e-6)), file=sys.stderr)
            del img


def quality_rows(out, n=64):
    for kind, kname in ((1, "VesselTree"), (2, "ThreeMaterial")):
        img = source(kind, n, 0)
        orig = array_of(img)
        lo, hi = orig.min(), orig.max()
        isos = [lo + (hi - lo) * (k + 0.5) / 32 for k in range(32)]
        ref = [isosurface_stats(img, iso) for iso in isos]
        ref_max = local_maxima(orig)
        for levels in (1, 2):
            results = {}
            for name, make in methods(levels):
                _, coarse = run_once(make, img)
                coarse_copy = coarse.NewInstance()
                coarse_copy.DeepCopy(coarse)
                stats = [isosurface_stats(coarse_copy, iso) for iso in isos]
                results[name] = (coarse_copy, stats)
            for name, (coarse, stats) in results.items():
                dc = [abs(s[0] - r[0]) for s, r in zip(stats, ref)]
                de = [abs(s[1] - r[1]) for s, r in zip(stats, ref)]
                closest = sum(1 for k in range(32)
                              if dc[k] <= min(abs(results[m][1][k][0] - ref[k][0]) for m in results))
                a = array_of(coarse)
                rms, mx = upsample_error(coarse, img)
                out.append(dict(task="quality", volume=kname, size=n, dtype="uint8", method=name,
                                levels=levels,
                                mean_abs_dcomponents="%.1f" % statistics.mean(dc),
                                mean_abs_deuler="%.1f" % statistics.mean(de),
                                closest_components=closest,
                                max_kept=int(a.max() == hi), min_kept=int(a.min() == lo),
                                local_maxima_ratio="%.3f" % (local_maxima(a) / max(ref_max, 1)),
                                rms_error="%.2f" % rms, max_error="%.1f" % mx))
                print("quality %s L%d %s: |dcomp| %.1f |dEuler| %.1f closest %d/32 rms %.2f"
                      % (kname, levels, name, statistics.mean(dc), statistics.mean(de), closest, rms),
                      file=sys.stderr)


COLUMNS = ["task", "volume", "size", "dtype", "method", "levels", "seconds", "mvoxels_per_s",
           "ratio_vs_shrink_avg", "cpu_seconds", "mvoxels_per_cpu_s", "cpu_ratio_vs_shrink_avg", "mean_abs_dcomponents", "mean_abs_deuler", "closest_components",
           "max_kept", "min_kept", "local_maxima_ratio", "rms_error", "max_error"]


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    max_size = int(sys.argv[2]) if len(sys.argv) > 2 else 512
    min_size = int(sys.argv[3]) if len(sys.argv) > 3 else 128
    sizes = [s for s in (128, 256, 512) if min_size <= s <= max_size]
    rows = []
    if "time-only" not in sys.argv[4:]:
        quality_rows(rows)
    time_rows(repeats, sizes, rows)
    print(",".join(COLUMNS))
    for r in rows:
        print(",".join(str(r.get(c, "")) for c in COLUMNS))


if __name__ == "__main__":
    main()
