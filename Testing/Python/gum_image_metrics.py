"""Image error metrics shared by gum's image tests and benchmarks, in units of 1/255.

    max_error(a, b)   largest per-pixel, per-channel difference
    rms_error(a, b)   root mean square over all pixels and channels
    percentile_error(a, b, q)  q-th percentile of the per-pixel max-channel difference
    ssim(a, b)        mean structural similarity of the luminances (1 = identical)
    compare(a, b, ...) -> (ok, report)   the regression criterion used by the image tests

Images are numpy arrays (H x W x C with C = 1..4, or H x W; uint8 or float in [0, 255]). The
numbers come from gum's C++ metrics (gum.gumImageMetrics, i.e. gum/ImageMetrics.h in the core),
so a test, a benchmark and a C++ caller all measure the same thing.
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


def _as_image(a):
    """A vtkImageData (double scalars, values as given, i.e. already in 1/255) of an array."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.util.numpy_support import numpy_to_vtk
    a = np.asarray(a, dtype=np.float64)
    if a.ndim == 2:
        a = a[:, :, np.newaxis]
    if a.ndim != 3 or not 1 <= a.shape[2] <= 4:
        raise ValueError("images must be H x W or H x W x C with 1 to 4 channels, not %s"
                         % (a.shape,))
    h, w, c = a.shape
    image = vtkImageData()
    image.SetDimensions(w, h, 1)
    scalars = numpy_to_vtk(np.ascontiguousarray(a.reshape(h * w, c)), deep=1)
    scalars.SetName("values")
    image.GetPointData().SetScalars(scalars)
    return image


def _pair(a, b):
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    if a.shape != b.shape:
        raise ValueError("image sizes differ: %s vs %s" % (a.shape, b.shape))
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
        raise ValueError("an image has NaN or infinite values")
    return _as_image(a), _as_image(b)


def _metrics():
    import gum
    return gum.gumImageMetrics


def _checked(value, what):
    if value < 0.0 and what != "ssim":
        raise ValueError("gumImageMetrics could not compare the images (%s)" % what)
    return float(value)


def max_error(a, b):
    ia, ib = _pair(a, b)
    return _checked(_metrics().MaxError(ia, ib, 1.0), "max")


def rms_error(a, b):
    ia, ib = _pair(a, b)
    return _checked(_metrics().RMSError(ia, ib, 1.0), "rms")


def percentile_error(a, b, q=99.9):
    ia, ib = _pair(a, b)
    return _checked(_metrics().PercentileError(ia, ib, float(q), 1.0), "percentile")


def ssim(a, b):
    ia, ib = _pair(a, b)
    return _checked(_metrics().SSIM(ia, ib, 1.0), "ssim")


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
