// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumPreIntegratedVolumeFrame.h
 * @brief What gumPreIntegratedVolumeMapper prepares on the CPU for a device implementation (C++
 * only, not wrapped): the volume as floats, its block grid and the blocks' visibility under the
 * transfer function, the step, and the common frame (tables, camera, warnings). Version counters
 * tell the device what changed since it last uploaded.
 */
#ifndef gumPreIntegratedVolumeFrame_h
#define gumPreIntegratedVolumeFrame_h

#include "gumVolumeRenderFrame.h"

#include "gum/AdaptiveVolumeTexture.h"
#include "gum/IsosurfaceShading.h"
#include "gum/VolumeBlocks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

struct gumPreIntegratedVolumeFrame : public gumVolumeRenderFrame
{
  // ---- the volume (GeometryVersion) ---------------------------------------------------------
  int Dimensions[3] = { 0, 0, 0 }; ///< points per axis
  /// continuous point index (i, j, k, 1) -> model coordinates (row-major 4x4): origin, spacing,
  /// direction matrix and extent of the image
  double IndexToModel[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  std::vector<float> Voxels;          ///< component 0 as floats, x fastest
  double DataRange[2] = { 0.0, 1.0 }; ///< finite range of the voxels
  std::int64_t NonFinite = 0;         ///< NaN / Inf voxels
  int Component = 0;
  gum::ScalarType ScalarType = gum::ScalarType::Float32; ///< the input's type
  /// the texels' format: 0 R32F (the float voxels), 1 R8, 2 R16 (normalized; NativeTextures);
  /// the shader's value is texel x TexelScale + TexelShift, the texel (value - TexelShift) /
  /// TexelScale
  int TexelFormat = 0;
  double TexelScale = 1.0;
  double TexelShift = 0.0;
  int BytesPerTexel() const { return this->TexelFormat == 0 ? 4 : this->TexelFormat; }

  // ---- block grid (GeometryVersion) and visibility (BlockVersion) ---------------------------
  gum::VolumeBlockGrid Blocks;
  std::vector<std::uint8_t> BlockVisible; ///< 1: integrate, 0: skip
  std::uint64_t BlockVersion = 0;
  bool BlockVisibleAdaptive = false; ///< BlockVisible is of the adaptive grid
  std::string BlockKey;

  // ---- TextureMode ADAPTIVE (AdaptiveVersion): the texture and its blocks' min / max ------
  bool Adaptive = false;               ///< this frame samples the adaptive texture
  gum::AdaptiveTexture Texture;        ///< index + packed texels (thesis §5.3)
  gum::VolumeBlockGrid AdaptiveBlocks; ///< the index grid, ranges of the blocks' packed texels
  std::uint64_t AdaptiveVersion = 0;
  std::string AdaptiveKey;   ///< what the texture was built from
  std::string AdaptiveError; ///< why the last build failed ("" when it did not)
  std::string FallbackKey;   ///< what FULL's fallback was decided for
  int FallbackStep = 0;      ///< its decision: 0 none, 1 lossless, 2 at the bound, -1 none fits
  std::string FallbackText;  ///< its message (or error)

  /// The grid empty-space skipping uses: the adaptive texture's blocks in ADAPTIVE.
  const gum::VolumeBlockGrid& SkipGrid() const
  {
    return this->Adaptive ? this->AdaptiveBlocks : this->Blocks;
  }

  // ---- the step -----------------------------------------------------------------------------
  double SampleDistance = 1.0; ///< Delta, world units
  double TableRange[2] = { 0.0, 1.0 };

  // ---- mode of this frame -------------------------------------------------------------------
  int EffectiveMode = 0;        ///< EXACT while isovalues are set, else the mapper's Mode
  bool Cells = false;           ///< exact voxel cells (ExactCells or isovalues; EXACT only)
  bool IsoSurfacesOnly = false; ///< no volume, the isosurfaces only
  /// Shaded isosurfaces (the property's Shade; world-space directional lights, thesis §5.1)
  gum::IsosurfaceLighting IsoLighting;
  /// The user's nodes of the opacity and colour functions (ascending, float): where the
  /// transfer function has its features. The adapter's own breakpoints (e.g. TRANSMITTANCE's
  /// subdivision of -ln(1 - o)) lie where it is smooth and do not make a cell exact.
  std::vector<float> FeaturePoints;

  // ---- HYBRID: integral functions and the cells' flags ---------------------------------------
  /// The integral functions (K.rgb, T) of the transfer function at IntegralNodes() nodes over
  /// TableRange, in rows of IntegralWidth texels that overlap by one node (so a row's hardware
  /// linear filter never interpolates across a row's end): node i of row r at texel i - r (W - 1).
  static constexpr int IntegralWidth = 1024;
  static constexpr int IntegralRows = 64;
  static constexpr int IntegralNodes() { return IntegralRows * (IntegralWidth - 1) + 1; }
  /// The shader's node coordinate u = s x + y (float; z: one node's scalar width) over
  /// TableRange, with x and y nudged by a few ulps so that the range's ends clamp exactly
  /// (u(TableRange[0]) <= 0, u(TableRange[1]) >= the last node, fused or not): a sample at an
  /// end of the range (a background at the data's minimum) then fetches that end's node alone,
  /// which lets HYBRID's empty-space skipping treat it exactly.
  std::array<float, 3> NodeMapping() const
  {
    const double nodes = double(IntegralNodes() - 1);
    const double range = this->TableRange[1] - this->TableRange[0];
    float x = float(nodes / range), y = float(-this->TableRange[0] * nodes / range);
    const float s0 = float(this->TableRange[0]), s1 = float(this->TableRange[1]);
    const float last = float(nodes);
    auto lowest = [&](float s) {
      volatile float p = s * x; // rounded, as an unfused multiply-add rounds it
      return std::max(std::fma(s, x, y), float(p + y));
    };
    auto highest = [&](float s) {
      volatile float p = s * x;
      return std::min(std::fma(s, x, y), float(p + y));
    };
    for (int i = 0; i < 256 && std::isfinite(x) && std::isfinite(y) &&
         (lowest(s0) > 0.0f || highest(s1) < last);
         ++i)
    {
      if (lowest(s0) > 0.0f)
      {
        y = std::nextafter(y, -std::numeric_limits<float>::infinity());
      }
      else
      {
        x = std::nextafter(x, std::numeric_limits<float>::infinity());
      }
    }
    return { { x, y, float(range / nodes) } };
  }
  std::vector<float> IntegralTable;
  std::vector<float> PointTable; ///< (emission rgb, tau) at the same nodes and texels
  std::uint64_t IntegralVersion = 0;
  std::uint64_t IntegralTableOf = ~std::uint64_t(0); ///< the table cache's version it was built of
  /// Per voxel cell (x fastest, (n - 1) per axis): bit 0 a feature point strictly inside the
  /// corners' range ("hot": the exact cubic), bit 1 a hot cell within `CellFlagsRadius` cells
  /// (a step starting in this cell may meet one).
  std::vector<std::uint8_t> CellFlags;
  std::uint64_t CellFlagsVersion = 0;
  std::string CellFlagsKey;
  std::int64_t HotCells = 0;
  std::int64_t NearHotCells = 0;
};

#endif
