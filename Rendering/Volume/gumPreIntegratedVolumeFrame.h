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

#include "gum/VolumeBlocks.h"

#include <cstdint>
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

  // ---- block grid (GeometryVersion) and visibility (BlockVersion) ---------------------------
  gum::VolumeBlockGrid Blocks;
  std::vector<std::uint8_t> BlockVisible; ///< 1: integrate, 0: skip
  std::uint64_t BlockVersion = 0;
  std::string BlockKey;

  // ---- the step -----------------------------------------------------------------------------
  double SampleDistance = 1.0; ///< Delta, world units
  double TableRange[2] = { 0.0, 1.0 };
};

#endif
