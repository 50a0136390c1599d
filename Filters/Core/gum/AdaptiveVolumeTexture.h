// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AdaptiveVolumeTexture.h
 * @brief Adaptive volume textures (thesis §5.3): a coarse index texture that points every block
 * of a volume to its data, at the coarsest resolution that keeps a user's error bound, packed
 * with all other blocks into one 3D texture; empty blocks share one packed block.
 *
 * The seven steps of thesis §5.3.1, in 3D (§5.3.2):
 *  1. **Level hierarchy.** The volume (N_a points per axis) is enlarged to
 *     P_a = n_a (b - 1) + 1 points, n_a = ceil((N_a - 1) / (b - 1)) blocks, by repeating its last
 *     layer (edge clamping; the thesis pads with the empty value, which would make blocks at the
 *     border look non-smooth to the level choice). Level i has n_a (b - 1) / 2^i + 1 points per
 *     axis; its point j lies on level-0 point 2^i j (the downsampled vertices are a subset of the
 *     original ones, the thesis's recommended arrangement). Level sources: AVERAGE (default; the
 *     thesis's "average neighbours"): every coarse point is the (1, 2, 1) / 4 tensor filter of the
 *     finer level around it, i.e. the average of the eight 2x2x2 cell averages that touch it;
 *     SUBSAMPLE: the finer level's value at the same point; TOPOLOGY_GUIDED: the levels of
 *     gum::Downsample with the six rules of thesis §5.2.2 (its coarse point j is the selection
 *     from the 2x2x2 group whose first point is 2j, here placed at 2j).
 *  2. **Blocks** of b x b x b points, b = 2^k + 1 (3 ... 129), neighbours sharing their face
 *     layer (the replicated boundary voxels of the thesis: b points span b - 1 intervals). A block
 *     at level i is a (2^-i (b - 1) + 1)^3 array of texels, scale factor m = 2^-i.
 *  3. **Per block** the coarsest level i (largest) whose reconstruction error against the
 *     full-resolution data, over the block's points (faces included), stays <= errorBound: L∞
 *     (the largest absolute difference) or L2 (root mean square over the block's points). A block
 *     whose points are all empty (in one of emptyRanges, or where emptyPredicate says so: e.g.
 *     transparent under a transfer function) is marked empty.
 *  4. **Empty block**: one packed block of 2 x 2 x 2 texels holding emptyValue, referenced by
 *     every empty block (shareEmptyBlock; off only to measure what sharing saves).
 *  5. **Consistent shared faces** (thesis: neighbouring blocks must agree on shared boundaries,
 *     method of Westermann et al.): every shared face, edge and corner takes the function of the
 *     coarsest block that shares it — the finer blocks' texels on it are that function, bilinearly
 *     (linearly) interpolated from the coarse texels, recursively for the edges of a face and the
 *     corners of an edge. An element shared with an empty block is emptyValue (the empty block is
 *     never modified). Trilinear reconstruction is then continuous across every block face.
 *     Because the constraints change texels, every block's error is measured again with them; a
 *     block over the bound makes its coarser neighbours (those that constrain it) one level finer,
 *     or, when none is coarser, itself, until no block is over the bound (level 0 with level-0
 *     neighbours is exact).
 *  6. **Packing** into one 3D texture: blocks sorted by size, placed in grids of equal blocks
 *     into the free boxes of a guillotine partition (the thesis's recursive filling of
 *     rectilinear regions with the largest block that still fits).
 *  7. **Index texture**: n_x x n_y x n_z RGBA texels, (s'_o, t'_o, r'_o) = packed texel origin /
 *     packed size, and m.
 *
 * **Lookup** (Eqs. 5.1-5.3, with the thesis's corrected factors — the published paper's
 * reciprocal factors are wrong): for (s, t, r) in [0, 1]^3 over the padded domain
 * (s = x / (n_x (b - 1)) for a point x in voxel units),
 *   (5.1) s_o = floor(s n_s) / n_s                     (clamped to the last block at s = 1)
 *   (5.2) s'  = s'_o + (s - s_o) m n_s (b - 1) / n'_s  (+ 1 / (2 n'_s): texel centres)
 *   (5.3) t', r' likewise,
 * then a trilinear interpolation at (s', t', r') in the packed texture. The interpolation is
 * done from eight nearest-texel fetches, with the texel index clamped to the block (the thesis's
 * precision pitfall at block boundaries, §5.3.1, is thus avoided without moving the coordinate):
 * hardware trilinear filtering uses 8-bit fixed-point weights on current GPUs.
 * AdaptiveLookup() is that computation in single precision, line by line the same as
 * Rendering/VolumeOpenGL2/shaders/gumAdaptiveTextureLookup.glsl.
 *
 * **Guarantee**: after packing, every block's error is measured once more with AdaptiveLookup
 * itself (float rounding included) and blocks over the bound are refined again, so the
 * reconstruction by the lookup stays within errorBound at every point outside empty blocks.
 * Points of empty blocks (their faces included) reconstruct to emptyValue exactly;
 * AdaptiveTexture::emptyError reports how far they were from it.
 *
 * Memory: packed texels x 4 bytes (float32, so shared faces agree exactly) + index texels x 16
 * bytes (RGBA float32), against the full texture N_x N_y N_z x the input's bytes per value. With
 * nativeTexels (default) an 8- or 16-bit integer input keeps its type in the packed texture:
 * texels are rounded to integers (the faces of blocks at different levels then agree up to half
 * a unit; the bound is still checked with the rounded texels) and count 1 or 2 bytes.
 * Input: a 3D volume, at least 2 points per axis, any scalar type (values converted to float for
 * the texture); NaN is an error. Multithreaded (gum/Parallel.h), progress and abort.
 */
#ifndef gum_AdaptiveVolumeTexture_h
#define gum_AdaptiveVolumeTexture_h

#include "gum/ImageGrid.h"
#include "gum/Status.h"

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace gum
{

enum class AdaptiveLevelSource
{
  Average,       ///< (1, 2, 1) / 4 filtered levels (the average of the 2x2x2 cells at a point)
  Subsample,     ///< the finer level's point
  TopologyGuided ///< gum::Downsample with DownsamplingMethod::Topology (thesis §5.2.2)
};

enum class AdaptiveNorm
{
  LInfinity, ///< largest absolute difference over a block's points
  L2         ///< root mean square difference over a block's points
};

struct AdaptiveTextureOptions
{
  int blockSize = 17;      ///< b: points per block edge, replicated face included; 2^k + 1, 3..129
  double errorBound = 0.0; ///< bound of the chosen norm, in scalar units (>= 0)
  AdaptiveNorm norm = AdaptiveNorm::LInfinity;
  AdaptiveLevelSource levelSource = AdaptiveLevelSource::Average;
  /// a point is empty when its value lies in one of these closed ranges [lo, hi] ...
  std::vector<std::array<double, 2>> emptyRanges;
  /// ... or when this predicate (if set) returns true (e.g. transparent under a transfer function)
  std::function<bool(double)> emptyPredicate;
  /// value of the empty block; NaN = the lower end of the first empty range (0 without ranges)
  double emptyValue = std::numeric_limits<double>::quiet_NaN();
  bool shareEmptyBlock = true; ///< all empty blocks reference one packed block
  /// int8/uint8/int16/uint16 input: texels rounded to the input's integers and counted at its
  /// size (a GPU stores them as R8/R16); faces then agree up to half a unit. Off: float32 texels.
  bool nativeTexels = true;
  int numberOfThreads = 0; ///< 0 = all hardware threads
  /// refuse (Error, before allocating) when the padded volume and its levels need more bytes
  std::uint64_t memoryLimitBytes = std::uint64_t(16) << 30;
};

/// The packed and index textures with what they cost and the error they reach.
struct AdaptiveTexture
{
  int blockSize = 0;                             ///< b
  std::array<std::int64_t, 3> inputDimensions{}; ///< N (points of the input volume)
  std::array<int, 3> indexDimensions{};          ///< n_s, n_t, n_r (blocks per axis)
  std::array<int, 3> packedDimensions{};         ///< n'_s, n'_t, n'_r (packed texels)
  std::vector<float> packed;                     ///< packed texels, x fastest
  std::vector<float> index;                      ///< 4 per block: s'_o, t'_o, r'_o, m
  std::vector<int> levels;                       ///< per block: level i (m = 2^-i), -1 empty
  std::vector<std::array<int, 3>> packedOrigins; ///< per block: its first texel in packed
  double emptyValue = 0.0;

  int bytesPerTexel = 4;         ///< 4 (float32) or the input's 1 or 2 bytes (nativeTexels)
  std::uint64_t packedBytes = 0; ///< packed texels x bytesPerTexel
  std::uint64_t indexBytes = 0;  ///< index texels x 16
  std::uint64_t fullBytes = 0;   ///< N_x N_y N_z x bytes per input value
  double errorBound = 0.0;
  AdaptiveNorm norm = AdaptiveNorm::LInfinity;
  double maxError = 0.0;    ///< L∞ error of the lookup over points outside empty blocks
  double rmsError = 0.0;    ///< RMS error of the lookup over the same points
  double maxBlockRms = 0.0; ///< largest per-block RMS (what the L2 bound limits)
  double emptyError = 0.0;  ///< largest |value - emptyValue| over points of empty blocks
  std::int64_t emptyBlocks = 0;
  std::vector<std::int64_t> blocksPerLevel; ///< [i]: non-empty blocks at level i
  int refinementPasses = 0;                 ///< passes of step 5's re-measurement
  int verificationRounds = 0;               ///< rounds of the final lookup check

  /// The error the chosen norm reached (maxError for L∞, maxBlockRms for L2).
  double ErrorReached() const { return norm == AdaptiveNorm::L2 ? maxBlockRms : maxError; }
  /// (packed + index bytes) / full bytes.
  double MemoryRatio() const
  {
    return fullBytes ? double(packedBytes + indexBytes) / double(fullBytes) : 0.0;
  }
  /// Texture coordinate (s, t, r) of a point given in voxel units of the input.
  std::array<float, 3> TextureCoordinate(double x, double y, double z) const;
  /// Index of the block at integer block coordinates.
  std::int64_t BlockIndex(int bx, int by, int bz) const
  {
    return bx + std::int64_t(indexDimensions[0]) * (by + std::int64_t(indexDimensions[1]) * bz);
  }
};

/**
 * Builds the adaptive texture of `input` (the seven steps above). Errors: an invalid view, a
 * volume thinner than 2 points along an axis, NaN values, a block size that is not 2^k + 1 in
 * [3, 129] or larger than the volume needs (b - 1 > the next power of two >= the largest N_a - 1),
 * a negative or NaN bound, memory over the limit. Warning: the final lookup check did not settle
 * within its rounds (the error reached is reported). Aborted: the visitor asked to stop.
 */
template <typename T>
Status BuildAdaptiveTexture(const ImageGrid<T>& input, const AdaptiveTextureOptions& options,
  AdaptiveTexture& texture, ProgressVisitor* progress = nullptr);

/**
 * The value of the texture at (s, t, r) (see TextureCoordinate), computed exactly as the shader
 * gumAdaptiveTextureLookup.glsl does: Eqs. 5.1-5.3 and eight texel fetches, in float.
 */
float AdaptiveLookup(const AdaptiveTexture& texture, const std::array<float, 3>& str);

/**
 * Reconstructs the whole input grid by AdaptiveLookup (values, N_x N_y N_z, x fastest) and,
 * when `levelMap` is given, the level of the block the lookup used at every point (-1: empty).
 */
void ReconstructAdaptiveTexture(
  const AdaptiveTexture& texture, std::vector<float>& values, std::vector<int>* levelMap = nullptr);

namespace detail
{
/// AdaptiveLookup with the factors of Eq. 5.2/5.3 given (n_s (b - 1) / n'_s per axis for the
/// thesis's version); exists so tests can show a wrong factor is caught.
float AdaptiveLookupWithFactors(
  const AdaptiveTexture& texture, const std::array<float, 3>& str, const std::array<float, 3>& k);
} // namespace detail

} // namespace gum

#endif
