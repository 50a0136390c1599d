// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ImageGenerators.h
 * @brief Reproducible synthetic volumes with the character of the thesis's uniform-grid
 * examples (thesis §5.2.2: CTA vessels, engine block), for the downsampling tests and
 * benchmarks.
 *
 * Values are float in [0, 255] (QuantizeImage() turns them into 8- or 16-bit data). Every
 * volume is a function of (kind, dimensions, seed) only: the noise is a hash of the seed and
 * the voxel index (splitmix64), never a sequential random stream, so the result does not depend
 * on the number of threads. The scene is defined in the unit cube and sampled at any size
 * (1 to 1024 points per axis; 2D when an axis has one point), spacing 1, origin 0.
 */
#ifndef gum_ImageGenerators_h
#define gum_ImageGenerators_h

#include "gum/ImageGrid.h"
#include "gum/Status.h"

#include <array>
#include <cstdint>

namespace gum
{

enum class ImageKind
{
  NoisyBlobs,   ///< a dozen Gaussian blobs of different heights and widths plus grain noise
  VesselTree,   ///< CTA-like: a branching tree of tubes (radius down to about one voxel at 64^3,
                ///< a fixed fraction of the size), dark noisy background, small bright specks
  ThreeMaterial ///< engine-like: air, alloy A block with bores of alloy B and air holes, noise
};

/// Name of a kind ("NoisyBlobs", ...).
const char* ImageKindName(ImageKind kind);

/**
 * Generates a volume of `dimensions` points. Error: a dimension outside [1, 1024]. Aborted (and
 * an empty `out`) when `progress` stops it (asked per slice, from the calling thread).
 * Multithreaded.
 */
Status GenerateImage(ImageKind kind, const std::array<std::int64_t, 3>& dimensions,
  std::uint64_t seed, ImageBuffer<float>& out, int numberOfThreads = 0,
  ProgressVisitor* progress = nullptr);

/// Rounds a [0, 255] float image to uint8, or scaled by 257 to uint16 (values clamped).
void QuantizeImage(const ImageBuffer<float>& in, ImageBuffer<std::uint8_t>& out);
void QuantizeImage(const ImageBuffer<float>& in, ImageBuffer<std::uint16_t>& out);

} // namespace gum

#endif
