"""Image error metrics shared by gum's image tests and benchmarks, in units of 1/255.

    max_error(a, b)   largest per-pixel, per-channel difference
    rms_error(a, b)   root mean square over all pixels and channels
    percentile_error(a, b, q)  q-th percentile of the per-pixel max-channel difference
    compare(a, b, ...) -> (ok, report)   the regression criterion used by the image tests

Images are numpy arrays (H x W x C, uint8 or float in [0, 255]).
"""
import numpy as np


def read_png(path):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    if w == 0 or h == 0:
        raise IOError("cannot read image %s" % path)
    a = vtk_to_numpy(img.GetPointData().GetScalars())
    return a.reshape(h, w, -1)[:, :, :3].astype(np.float64)


def _diff(a, b):
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    if a.shape != b.shape:
        raise ValueError("image sizes differ: %s vs %s" % (a.shape, b.shape))
    return np.abs(a - b)


def max_error(a, b):
    return float(_diff(a, b).max())


def rms_error(a, b):
    return float(np.sqrt(np.mean(_diff(a, b) ** 2)))


def percentile_error(a, b, q=99.9):
    return float(np.percentile(_diff(a, b).max(axis=2), q))


def compare(result, baseline, rms_tolerance=1.0, percentile=99.9, percentile_tolerance=8.0):
    """Regression criterion: RMS <= rms_tolerance and the `percentile`-th percentile of the
    per-pixel error <= percentile_tolerance (both in 1/255). The percentile lets a handful of
    rasterisation-edge pixels differ while any visible change of 0.1 % of the pixels fails."""
    if np.shape(result) != np.shape(baseline):
        return False, "size %s differs from baseline %s" % (np.shape(result), np.shape(baseline))
    rms = rms_error(result, baseline)
    p = percentile_error(result, baseline, percentile)
    mx = max_error(result, baseline)
    ok = rms <= rms_tolerance and p <= percentile_tolerance
    return ok, "RMS %.3f/255 (<= %.2f), p%.1f %.1f/255 (<= %.1f), max %.0f/255" % (
        rms, rms_tolerance, percentile, p, percentile_tolerance, mx)
