// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file VolumeBlocks.h
 * @brief The device-free preparation of a uniform grid for pre-integrated GPU ray casting
 * (thesis §5.1): the scalars as floats (one 3D texture) and a min / max grid of blocks for
 * empty-space skipping.
 *
 * Blocks: block (a, b, c) of size B covers the cells [aB, (a + 1)B] x ... (clamped to the grid),
 * i.e. the points aB .. min((a + 1)B, n - 1) per axis: neighbouring blocks share their face
 * points, so every point of a cell lies in the cell's block and the trilinear field inside a
 * block stays within the block's [minimum, maximum] (trilinear interpolation is a convex
 * combination of the cell's corners). A segment between two samples of the same block, with s
 * linear between them, therefore stays in that range too: when the transfer function's
 * extinction is zero over the whole range (ClassifyVolumeBlocks), the segment adds nothing, and
 * a ray may skip it without changing the pixel. NaN / Inf values are left out of the ranges
 * (segments touching them are not integrated); a block with no finite value has minimum > maximum.
 */
#ifndef gum_VolumeBlocks_h
#define gum_VolumeBlocks_h

#include "gum/ImageGrid.h"
#include "gum/Parallel.h"
#include "gum/Status.h"

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <vector>

namespace gum
{

/// The min / max grid of a volume's blocks.
struct VolumeBlockGrid
{
  std::array<std::int64_t, 3> dimensions{ { 0, 0, 0 } }; ///< points per axis
  int blockSize = 8;                                     ///< cells per block edge
  std::array<std::int64_t, 3> blocks{ { 0, 0, 0 } };     ///< blocks per axis (at least 1)
  std::vector<float> minimum;                            ///< per block, x fastest
  std::vector<float> maximum;
  std::int64_t NumberOfBlocks() const
  {
    return this->blocks[0] * this->blocks[1] * this->blocks[2];
  }
};

/**
 * Component `component` of an image as floats (x fastest), in parallel; `nonFinite` counts the
 * NaN / Inf values after the conversion (a double beyond the float range becomes Inf).
 */
template <typename T>
Status ConvertImageToFloat(
  const ImageGrid<T>& grid, std::vector<float>& out, std::int64_t& nonFinite)
{
  Status st = grid.Validate();
  if (!st.HasResult())
  {
    return st;
  }
  const std::int64_t n = grid.geometry.NumberOfPoints();
  out.resize(std::size_t(n));
  std::atomic<std::int64_t> bad{ 0 };
  ParallelFor(n, [&](std::int64_t b, std::int64_t e) {
    std::int64_t local = 0;
    for (std::int64_t p = b; p < e; ++p)
    {
      const float v = static_cast<float>(grid.Value(p));
      out[std::size_t(p)] = v;
      local += std::isfinite(v) ? 0 : 1;
    }
    bad += local;
  });
  nonFinite = bad.load();
  return Status::Ok();
}

/// The blocks of a float volume of `dimensions` points (each >= 1); blockSize >= 1.
Status BuildVolumeBlocks(const float* values, const std::array<std::int64_t, 3>& dimensions,
  int blockSize, VolumeBlockGrid& out);

/**
 * visible[b] = 0 where block b's [minimum - widen, maximum + widen] lies inside one of the
 * sorted, disjoint closed intervals `zero` (the scalars where the extinction is zero, e.g.
 * gum::ZeroExtinctionIntervals), or where the block has no finite value; 1 otherwise.
 * `transparent` (optional) receives the number of zeros.
 */
Status ClassifyVolumeBlocks(const VolumeBlockGrid& grid,
  const std::vector<std::array<double, 2>>& zero, double widen, std::vector<std::uint8_t>& visible,
  std::int64_t* transparent = nullptr);

} // namespace gum

#endif
