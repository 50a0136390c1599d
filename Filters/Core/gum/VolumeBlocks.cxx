// SPDX-License-Identifier: BSD-3-Clause
#include "gum/VolumeBlocks.h"

#include <algorithm>
#include <atomic>
#include <limits>

namespace gum
{

Status BuildVolumeBlocks(const float* values, const std::array<std::int64_t, 3>& dimensions,
  int blockSize, VolumeBlockGrid& out)
{
  out = VolumeBlockGrid();
  if (blockSize < 1)
  {
    return Status::Error("the block size must be at least 1");
  }
  for (std::int64_t d : dimensions)
  {
    if (d < 1)
    {
      return Status::Error("every dimension of the volume must be at least 1");
    }
  }
  if (!values)
  {
    return Status::Error("no values");
  }
  out.dimensions = dimensions;
  out.blockSize = blockSize;
  for (int a = 0; a < 3; ++a)
  {
    out.blocks[std::size_t(a)] =
      std::max<std::int64_t>(1, (dimensions[std::size_t(a)] - 1 + blockSize - 1) / blockSize);
  }
  const std::int64_t nb = out.NumberOfBlocks();
  out.minimum.assign(std::size_t(nb), std::numeric_limits<float>::infinity());
  out.maximum.assign(std::size_t(nb), -std::numeric_limits<float>::infinity());
  const std::int64_t nx = dimensions[0], ny = dimensions[1], nz = dimensions[2];
  const std::int64_t bx = out.blocks[0], by = out.blocks[1];
  // one item per block row (fixed b, c): the rows write disjoint blocks
  ParallelFor(out.blocks[1] * out.blocks[2], [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t row = begin; row < end; ++row)
    {
      const std::int64_t b = row % by, c = row / by;
      const std::int64_t j0 = b * blockSize, j1 = std::min(ny - 1, (b + 1) * blockSize);
      const std::int64_t k0 = c * blockSize, k1 = std::min(nz - 1, (c + 1) * blockSize);
      for (std::int64_t a = 0; a < bx; ++a)
      {
        const std::int64_t i0 = a * blockSize, i1 = std::min(nx - 1, (a + 1) * blockSize);
        float lo = std::numeric_limits<float>::infinity();
        float hi = -std::numeric_limits<float>::infinity();
        for (std::int64_t k = k0; k <= k1; ++k)
        {
          for (std::int64_t j = j0; j <= j1; ++j)
          {
            const float* line = values + (k * ny + j) * nx;
            for (std::int64_t i = i0; i <= i1; ++i)
            {
              const float v = line[i];
              if (std::isfinite(v))
              {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
              }
            }
          }
        }
        const std::size_t index = std::size_t((c * by + b) * bx + a);
        out.minimum[index] = lo;
        out.maximum[index] = hi;
      }
    }
  });
  return Status::Ok();
}

Status ClassifyVolumeBlocks(const VolumeBlockGrid& grid,
  const std::vector<std::array<double, 2>>& zero, double widen, std::vector<std::uint8_t>& visible,
  std::int64_t* transparent)
{
  const std::int64_t nb = grid.NumberOfBlocks();
  visible.assign(std::size_t(nb), 1);
  if (transparent)
  {
    *transparent = 0;
  }
  if (std::int64_t(grid.minimum.size()) != nb || std::int64_t(grid.maximum.size()) != nb)
  {
    return Status::Error("the block grid's ranges do not match its size");
  }
  if (!(widen >= 0.0))
  {
    return Status::Error("the widening must be >= 0");
  }
  std::atomic<std::int64_t> count{ 0 };
  ParallelFor(nb, [&](std::int64_t begin, std::int64_t end) {
    std::int64_t local = 0;
    for (std::int64_t b = begin; b < end; ++b)
    {
      const double lo = double(grid.minimum[std::size_t(b)]) - widen;
      const double hi = double(grid.maximum[std::size_t(b)]) + widen;
      bool hidden = !(grid.minimum[std::size_t(b)] <= grid.maximum[std::size_t(b)]);
      if (!hidden)
      {
        // the last interval starting at or below lo
        auto it = std::upper_bound(zero.begin(), zero.end(), lo,
          [](double x, const std::array<double, 2>& z) { return x < z[0]; });
        if (it != zero.begin())
        {
          --it;
          hidden = lo >= (*it)[0] && hi <= (*it)[1];
        }
      }
      visible[std::size_t(b)] = hidden ? 0 : 1;
      local += hidden ? 1 : 0;
    }
    count += local;
  });
  if (transparent)
  {
    *transparent = count.load();
  }
  return Status::Ok();
}

} // namespace gum
