// SPDX-License-Identifier: BSD-3-Clause
// Synthetic volumes for the uniform-grid algorithms; see ImageGenerators.h.
#include "gum/ImageGenerators.h"

#include "gum/Parallel.h"
#include "gum/SplitMix64.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace gum
{

namespace
{

/// Uniform in [-1, 1) from (seed, index): independent of evaluation order.
double HashNoise(std::uint64_t seed, std::uint64_t index)
{
  SplitMix64 r(seed * 0x632BE59BD9B4E019ull ^ (index + 0x9E3779B97F4A7C15ull));
  r.Next();
  return r.NextSigned();
}

struct Blob
{
  double c[3];
  double sigma;
  double height;
};

struct Segment
{
  double a[3];
  double b[3];
  double radius;
};

void GrowTree(SplitMix64& rng, const double start[3], const double dir[3], double length,
  double radius, int depth, std::vector<Segment>& out)
{
  Segment s;
  for (int a = 0; a < 3; ++a)
  {
    s.a[a] = start[a];
    s.b[a] = start[a] + dir[a] * length;
  }
  s.radius = radius;
  out.push_back(s);
  if (depth == 0)
  {
    return;
  }
  // two children, rotated about a random axis perpendicular to dir by +-(25..45) degrees
  double p[3] = { rng.NextSigned(), rng.NextSigned(), rng.NextSigned() };
  const double pd = p[0] * dir[0] + p[1] * dir[1] + p[2] * dir[2];
  for (int a = 0; a < 3; ++a)
  {
    p[a] -= pd * dir[a];
  }
  double pn = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  if (pn < 1e-6)
  {
    p[0] = dir[1];
    p[1] = -dir[0];
    p[2] = 0.0;
    pn = std::sqrt(p[0] * p[0] + p[1] * p[1]) + 1e-12;
  }
  for (double& x : p)
  {
    x /= pn;
  }
  for (int side : { 1, -1 })
  {
    const double angle = side * (0.45 + 0.35 * (0.5 + 0.5 * rng.NextSigned()));
    double d[3];
    for (int a = 0; a < 3; ++a)
    {
      d[a] = std::cos(angle) * dir[a] + std::sin(angle) * p[a];
    }
    const double ratio = 0.62 + 0.1 * rng.NextSigned();
    GrowTree(
      rng, s.b, d, length * (0.72 + 0.08 * rng.NextSigned()), radius * ratio, depth - 1, out);
  }
}

double SegmentDistance(const Segment& s, const double x[3])
{
  double ab[3], ax[3];
  double l2 = 0.0, t = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    ab[a] = s.b[a] - s.a[a];
    ax[a] = x[a] - s.a[a];
    l2 += ab[a] * ab[a];
    t += ab[a] * ax[a];
  }
  t = l2 > 0.0 ? std::min(1.0, std::max(0.0, t / l2)) : 0.0;
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double e = ax[a] - t * ab[a];
    d2 += e * e;
  }
  return std::sqrt(d2);
}

/// Voxel centre -> unit cube (an axis of one point sits at 0.5).
struct UnitCoordinates
{
  const std::array<std::int64_t, 3>& dimensions;
  double operator()(int a, std::int64_t i) const
  {
    return dimensions[a] > 1 ? double(i) / double(dimensions[a] - 1) : 0.5;
  }
};

/// The 14 Gaussian blobs of ImageKind::NoisyBlobs, drawn from `rng`.
std::vector<Blob> MakeBlobs(SplitMix64& rng)
{
  std::vector<Blob> blobs;
  for (int b = 0; b < 14; ++b)
  {
    Blob blob;
    for (double& c : blob.c)
    {
      c = 0.5 + 0.4 * rng.NextSigned();
    }
    blob.sigma = 0.05 + 0.04 * (1.0 + rng.NextSigned());
    blob.height = 90.0 + 70.0 * (1.0 + rng.NextSigned());
    blobs.push_back(blob);
  }
  return blobs;
}

/// The two branching trees of ImageKind::VesselTree, drawn from `rng`.
std::vector<Segment> MakeVesselTree(SplitMix64& rng)
{
  std::vector<Segment> segments;
  const double start[3] = { 0.5, 0.5, 0.03 };
  for (int root = 0; root < 2; ++root)
  {
    double dir[3] = { 0.25 * rng.NextSigned(), 0.25 * rng.NextSigned(), 1.0 };
    const double n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    for (double& x : dir)
    {
      x /= n;
    }
    double s[3] = { start[0] + 0.2 * (root ? 1 : -1), start[1], start[2] };
    GrowTree(rng, s, dir, 0.3, 0.045, 5, segments);
  }
  return segments;
}

/// One z slice (index k, coordinate z) of ImageKind::NoisyBlobs into row0.
void BlobsSlice(const std::array<std::int64_t, 3>& dimensions, const std::vector<Blob>& blobs,
  std::uint64_t noiseSeed, std::int64_t k, double z, float* row0)
{
  const UnitCoordinates unit{ dimensions };
  const std::int64_t nx = dimensions[0], ny = dimensions[1];
  for (std::int64_t j = 0; j < ny; ++j)
  {
    const double y = unit(1, j);
    for (std::int64_t i = 0; i < nx; ++i)
    {
      const double x = unit(0, i);
      double v = 0.0;
      for (const Blob& b : blobs)
      {
        const double d2 =
          (x - b.c[0]) * (x - b.c[0]) + (y - b.c[1]) * (y - b.c[1]) + (z - b.c[2]) * (z - b.c[2]);
        v += b.height * std::exp(-d2 / (2.0 * b.sigma * b.sigma));
      }
      const std::uint64_t idx = std::uint64_t(i + nx * (j + ny * k));
      v += 12.0 * HashNoise(noiseSeed, idx);
      row0[i + nx * j] = float(std::min(255.0, std::max(0.0, v)));
    }
  }
}

/// One z slice (index k, coordinate z) of ImageKind::VesselTree into row0.
void VesselSlice(const std::array<std::int64_t, 3>& dimensions,
  const std::vector<Segment>& segments, double size, std::uint64_t noiseSeed, std::int64_t k,
  double z, float* row0)
{
  const UnitCoordinates unit{ dimensions };
  const std::int64_t nx = dimensions[0], ny = dimensions[1];
  // background: dark, noisy, with rare bright specks (CTA noise components)
  for (std::int64_t j = 0; j < ny; ++j)
  {
    for (std::int64_t i = 0; i < nx; ++i)
    {
      const std::uint64_t idx = std::uint64_t(i + nx * (j + ny * k));
      const double h = HashNoise(noiseSeed, idx);
      double v = 30.0 + 14.0 * h;
      if (HashNoise(noiseSeed + 7, idx) > 0.996)
      {
        v = 120.0 + 80.0 * (0.5 + 0.5 * h);
      }
      row0[i + nx * j] = float(v);
    }
  }
  // tubes: a bright core with a one-voxel ramp, rasterized per segment within its box
  const double voxel = 1.0 / std::max(1.0, size - 1.0);
  for (const Segment& s : segments)
  {
    const double reach = s.radius + 2.0 * voxel;
    if (z < std::min(s.a[2], s.b[2]) - reach || z > std::max(s.a[2], s.b[2]) + reach)
    {
      continue;
    }
    auto range = [&](int a, std::int64_t n, std::int64_t& lo, std::int64_t& hi) {
      const double mn = std::min(s.a[a], s.b[a]) - reach;
      const double mx = std::max(s.a[a], s.b[a]) + reach;
      if (n == 1)
      {
        lo = 0;
        hi = (mn <= 0.5 && mx >= 0.5) ? 1 : 0;
        return;
      }
      lo = std::max<std::int64_t>(0, std::int64_t(std::floor(mn * double(n - 1))));
      hi = std::min<std::int64_t>(n, std::int64_t(std::ceil(mx * double(n - 1))) + 1);
    };
    std::int64_t i0, i1, j0, j1;
    range(0, nx, i0, i1);
    range(1, ny, j0, j1);
    for (std::int64_t j = j0; j < j1; ++j)
    {
      for (std::int64_t i = i0; i < i1; ++i)
      {
        const double p[3] = { unit(0, i), unit(1, j), z };
        const double d = SegmentDistance(s, p);
        const double w = std::min(1.0, std::max(0.0, 0.5 + (s.radius - d) / voxel));
        if (w > 0.0)
        {
          const double core = 200.0 + 40.0 * std::max(0.0, 1.0 - d / s.radius);
          float& dst = row0[i + nx * j];
          dst = std::max(dst, float(w * core + (1.0 - w) * dst));
        }
      }
    }
  }
}

/// One z slice (index k, coordinate z) of ImageKind::ThreeMaterial into row0.
void ThreeMaterialSlice(const std::array<std::int64_t, 3>& dimensions, std::uint64_t noiseSeed,
  std::int64_t k, double z, float* row0)
{
  const UnitCoordinates unit{ dimensions };
  const std::int64_t nx = dimensions[0], ny = dimensions[1];
  for (std::int64_t j = 0; j < ny; ++j)
  {
    const double y = unit(1, j);
    for (std::int64_t i = 0; i < nx; ++i)
    {
      const double x = unit(0, i);
      double v = 10.0; // air
      const bool block = x > 0.12 && x < 0.88 && y > 0.18 && y < 0.82 && z > 0.1 && z < 0.9;
      if (block)
      {
        v = 120.0; // alloy A
        // four vertical bores of alloy B (liners)
        for (int b = 0; b < 4; ++b)
        {
          const double cx = 0.27 + 0.153 * b, cy = 0.5;
          const double r = std::sqrt((x - cx) * (x - cx) + (y - cy) * (y - cy));
          if (r < 0.07)
          {
            v = r < 0.05 ? 10.0 : 210.0; // air inside the liner
          }
        }
        // horizontal oil channels (air) along x
        for (int c = 0; c < 3; ++c)
        {
          const double cy = 0.28 + 0.22 * c, cz = 0.25 + 0.25 * c;
          if ((y - cy) * (y - cy) + (z - cz) * (z - cz) < 0.0009)
          {
            v = 10.0;
          }
        }
      }
      const std::uint64_t idx = std::uint64_t(i + nx * (j + ny * k));
      v += 28.0 * HashNoise(noiseSeed, idx);
      row0[i + nx * j] = float(std::min(255.0, std::max(0.0, v)));
    }
  }
}

} // namespace

const char* ImageKindName(ImageKind kind)
{
  switch (kind)
  {
    case ImageKind::NoisyBlobs:
      return "NoisyBlobs";
    case ImageKind::VesselTree:
      return "VesselTree";
    case ImageKind::ThreeMaterial:
      return "ThreeMaterial";
  }
  return "unknown";
}

Status GenerateImage(ImageKind kind, const std::array<std::int64_t, 3>& dimensions,
  std::uint64_t seed, ImageBuffer<float>& out, int numberOfThreads, ProgressVisitor* progress)
{
  out = ImageBuffer<float>();
  for (std::int64_t d : dimensions)
  {
    if (d < 1 || d > 1024)
    {
      return Status::Error(
        "generated image dimensions must be in [1, 1024] (got " + std::to_string(d) + ")");
    }
  }
  out.geometry.dimensions = dimensions;
  const std::int64_t nx = dimensions[0], ny = dimensions[1], nz = dimensions[2];
  out.values.assign(std::size_t(nx * ny * nz), 0.0f);
  const UnitCoordinates unit{ dimensions };
  const double size = double(std::max(nx, std::max(ny, nz)));
  SplitMix64 rng(seed ^ (0xA5A5A5A5ull + std::uint64_t(kind) * 0x1234567ull));

  std::vector<Blob> blobs;
  std::vector<Segment> segments;
  if (kind == ImageKind::NoisyBlobs)
  {
    blobs = MakeBlobs(rng);
  }
  else if (kind == ImageKind::VesselTree)
  {
    segments = MakeVesselTree(rng);
  }

  const std::uint64_t noiseSeed = seed * 31 + std::uint64_t(kind);
  auto slice = [&](std::int64_t k0, std::int64_t k1) {
    for (std::int64_t k = k0; k < k1; ++k)
    {
      const double z = unit(2, k);
      float* row0 = out.values.data() + k * nx * ny;
      if (kind == ImageKind::NoisyBlobs)
      {
        BlobsSlice(dimensions, blobs, noiseSeed, k, z, row0);
      }
      else if (kind == ImageKind::VesselTree)
      {
        VesselSlice(dimensions, segments, size, noiseSeed, k, z, row0);
      }
      else
      {
        ThreeMaterialSlice(dimensions, noiseSeed, k, z, row0);
      }
    }
  };
  const std::int64_t threads = numberOfThreads > 0 ? numberOfThreads : NumberOfThreads();
  if (!ParallelDynamic(
        nz, threads, progress, [&](std::int64_t k, std::int64_t) { slice(k, k + 1); }))
  {
    out = ImageBuffer<float>();
    return Status::Aborted();
  }
  return Status::Ok();
}

void QuantizeImage(const ImageBuffer<float>& in, ImageBuffer<std::uint8_t>& out)
{
  out.geometry = in.geometry;
  out.values.resize(in.values.size());
  for (std::size_t p = 0; p < in.values.size(); ++p)
  {
    out.values[p] = std::uint8_t(std::lround(std::min(255.0f, std::max(0.0f, in.values[p]))));
  }
}

void QuantizeImage(const ImageBuffer<float>& in, ImageBuffer<std::uint16_t>& out)
{
  out.geometry = in.geometry;
  out.values.resize(in.values.size());
  for (std::size_t p = 0; p < in.values.size(); ++p)
  {
    out.values[p] =
      std::uint16_t(std::lround(257.0f * std::min(255.0f, std::max(0.0f, in.values[p]))));
  }
}

} // namespace gum
