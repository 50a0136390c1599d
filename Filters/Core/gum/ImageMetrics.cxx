// SPDX-License-Identifier: BSD-3-Clause
#include "gum/ImageMetrics.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace gum
{

namespace
{
constexpr int SSIMWindow = 11;
constexpr double SSIMSigma = 1.5;
constexpr double SSIMRange = 255.0;
constexpr double SSIMK1 = 0.01;
constexpr double SSIMK2 = 0.03;

/// Normalised Gaussian weights of the largest odd window <= min(SSIMWindow, extent).
std::vector<double> GaussianWindow(int extent)
{
  int size = std::min(SSIMWindow, extent);
  if (size % 2 == 0)
  {
    --size;
  }
  size = std::max(size, 1);
  std::vector<double> w(size);
  const int half = size / 2;
  double sum = 0.0;
  for (int k = 0; k < size; ++k)
  {
    const double x = double(k - half);
    w[k] = std::exp(-x * x / (2.0 * SSIMSigma * SSIMSigma));
    sum += w[k];
  }
  for (double& v : w)
  {
    v /= sum;
  }
  return w;
}

/// 'valid' separable filtering of a width x height field: (width - wx + 1) x (height - wy + 1).
std::vector<double> FilterValid(const std::vector<double>& f, int width, int height,
  const std::vector<double>& wx, const std::vector<double>& wy)
{
  const int ox = width - int(wx.size()) + 1;
  const int oy = height - int(wy.size()) + 1;
  std::vector<double> rows(std::size_t(ox) * height);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < ox; ++i)
    {
      double s = 0.0;
      for (std::size_t k = 0; k < wx.size(); ++k)
      {
        s += wx[k] * f[std::size_t(j) * width + i + k];
      }
      rows[std::size_t(j) * ox + i] = s;
    }
  }
  std::vector<double> out(std::size_t(ox) * oy);
  for (int j = 0; j < oy; ++j)
  {
    for (int i = 0; i < ox; ++i)
    {
      double s = 0.0;
      for (std::size_t k = 0; k < wy.size(); ++k)
      {
        s += wy[k] * rows[(std::size_t(j) + k) * ox + i];
      }
      out[std::size_t(j) * ox + i] = s;
    }
  }
  return out;
}
} // namespace

double ImageView::Luminance(std::int64_t p) const
{
  if (this->Components >= 3)
  {
    return 0.299 * this->Value(p, 0) + 0.587 * this->Value(p, 1) + 0.114 * this->Value(p, 2);
  }
  return this->Value(p, 0);
}

Status CheckComparable(const ImageView& a, const ImageView& b)
{
  if (!a.HasData() || !b.HasData())
  {
    return Status::Error("an image has no data");
  }
  if (a.GetWidth() != b.GetWidth() || a.GetHeight() != b.GetHeight())
  {
    return Status::Error("image sizes differ: " + std::to_string(a.GetWidth()) + "x" +
      std::to_string(a.GetHeight()) + " vs " + std::to_string(b.GetWidth()) + "x" +
      std::to_string(b.GetHeight()));
  }
  if (a.GetComponents() != b.GetComponents())
  {
    return Status::Error("numbers of components differ: " + std::to_string(a.GetComponents()) +
      " vs " + std::to_string(b.GetComponents()));
  }
  if (a.GetComponents() < 1 || a.GetComponents() > 4)
  {
    return Status::Error(
      "images must have 1 to 4 components, not " + std::to_string(a.GetComponents()));
  }
  if (a.GetWidth() <= 0 || a.GetHeight() <= 0)
  {
    return Status::Error("images are empty");
  }
  const std::int64_t n = a.NumberOfPixels();
  for (std::int64_t p = 0; p < n; ++p)
  {
    for (int c = 0; c < a.GetComponents(); ++c)
    {
      if (!std::isfinite(a.Value(p, c)) || !std::isfinite(b.Value(p, c)))
      {
        return Status::Error("pixel " + std::to_string(p) + " has a non-finite value");
      }
    }
  }
  return Status::Ok();
}

Status CompareImages(const ImageView& a, const ImageView& b, ImageErrors& errors)
{
  errors = ImageErrors();
  Status status = CheckComparable(a, b);
  if (!status.IsOk())
  {
    return status;
  }
  const std::int64_t n = a.NumberOfPixels();
  const int components = a.GetComponents();
  std::array<double, 4> sum{};
  for (std::int64_t p = 0; p < n; ++p)
  {
    double pixel = 0.0;
    for (int c = 0; c < components; ++c)
    {
      const double e = std::abs(a.Value(p, c) - b.Value(p, c));
      errors.channelMax[c] = std::max(errors.channelMax[c], e);
      sum[c] += e * e;
      pixel = std::max(pixel, e);
    }
    errors.differingPixels += pixel > 0.0;
  }
  double all = 0.0;
  for (int c = 0; c < components; ++c)
  {
    errors.channelRMS[c] = std::sqrt(sum[c] / double(n));
    errors.maxError = std::max(errors.maxError, errors.channelMax[c]);
    all += sum[c];
  }
  errors.rmsError = std::sqrt(all / (double(n) * components));
  errors.pixels = n;
  errors.components = components;
  return status;
}

Status PixelErrors(const ImageView& a, const ImageView& b, std::vector<double>& errors)
{
  errors.clear();
  Status status = CheckComparable(a, b);
  if (!status.IsOk())
  {
    return status;
  }
  const std::int64_t n = a.NumberOfPixels();
  errors.resize(std::size_t(n));
  for (std::int64_t p = 0; p < n; ++p)
  {
    double e = 0.0;
    for (int c = 0; c < a.GetComponents(); ++c)
    {
      e = std::max(e, std::abs(a.Value(p, c) - b.Value(p, c)));
    }
    errors[std::size_t(p)] = e;
  }
  return status;
}

Status PercentilePixelError(const ImageView& a, const ImageView& b, double q, double& value)
{
  value = 0.0;
  if (!(q >= 0.0 && q <= 100.0))
  {
    return Status::Error("the percentile must be in [0, 100]");
  }
  std::vector<double> e;
  Status status = PixelErrors(a, b, e);
  if (!status.IsOk())
  {
    return status;
  }
  const double rank = q / 100.0 * double(e.size() - 1);
  const std::size_t lo = std::size_t(std::floor(rank));
  const std::size_t hi = std::min(e.size() - 1, lo + 1);
  std::nth_element(e.begin(), e.begin() + lo, e.end());
  const double vlo = e[lo];
  double vhi = vlo;
  if (hi != lo)
  {
    vhi = *std::min_element(e.begin() + lo + 1, e.end());
  }
  // numpy's lerp: from the nearer end, so the result is exact at the order statistics
  const double t = rank - double(lo);
  value = t >= 0.5 ? vhi - (vhi - vlo) * (1.0 - t) : vlo + (vhi - vlo) * t;
  return status;
}

Status StructuralSimilarity(const ImageView& a, const ImageView& b, double& ssim)
{
  ssim = 0.0;
  Status status = CheckComparable(a, b);
  if (!status.IsOk())
  {
    return status;
  }
  const int width = a.GetWidth();
  const int height = a.GetHeight();
  const std::size_t n = std::size_t(a.NumberOfPixels());
  std::vector<double> x(n), y(n), xx(n), yy(n), xy(n);
  for (std::size_t p = 0; p < n; ++p)
  {
    x[p] = a.Luminance(std::int64_t(p));
    y[p] = b.Luminance(std::int64_t(p));
    xx[p] = x[p] * x[p];
    yy[p] = y[p] * y[p];
    xy[p] = x[p] * y[p];
  }
  const std::vector<double> wx = GaussianWindow(width);
  const std::vector<double> wy = GaussianWindow(height);
  const std::vector<double> mx = FilterValid(x, width, height, wx, wy);
  const std::vector<double> my = FilterValid(y, width, height, wx, wy);
  const std::vector<double> sxx = FilterValid(xx, width, height, wx, wy);
  const std::vector<double> syy = FilterValid(yy, width, height, wx, wy);
  const std::vector<double> sxy = FilterValid(xy, width, height, wx, wy);
  const double c1 = (SSIMK1 * SSIMRange) * (SSIMK1 * SSIMRange);
  const double c2 = (SSIMK2 * SSIMRange) * (SSIMK2 * SSIMRange);
  double sum = 0.0;
  for (std::size_t k = 0; k < mx.size(); ++k)
  {
    const double vx = sxx[k] - mx[k] * mx[k];
    const double vy = syy[k] - my[k] * my[k];
    const double cxy = sxy[k] - mx[k] * my[k];
    const double num = (2.0 * mx[k] * my[k] + c1) * (2.0 * cxy + c2);
    const double den = (mx[k] * mx[k] + my[k] * my[k] + c1) * (vx + vy + c2);
    sum += num / den;
  }
  ssim = sum / double(mx.size());
  return status;
}

double MaxError(const ImageView& a, const ImageView& b)
{
  ImageErrors e;
  return CompareImages(a, b, e).IsOk() ? e.maxError : -1.0;
}

double RMSError(const ImageView& a, const ImageView& b)
{
  ImageErrors e;
  return CompareImages(a, b, e).IsOk() ? e.rmsError : -1.0;
}

double SSIM(const ImageView& a, const ImageView& b)
{
  double s = 0.0;
  return StructuralSimilarity(a, b, s).IsOk() ? s : -1.0;
}

} // namespace gum
