// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumProjectedTetrahedraFrame
 * @brief What gumPreIntegratedProjectedTetrahedraMapper prepares on the CPU for its device
 * implementation beyond the shared gumVolumeRenderFrame (C++ only, not wrapped): the per-cell
 * data of projection (gum::ProjectedTetrahedraGeometry), vertex gradient fields, the cull and
 * imaginary flags, and the sorted order with its cyclic clusters (thesis §4.4).
 */
#ifndef gumProjectedTetrahedraFrame_h
#define gumProjectedTetrahedraFrame_h

#include "gumVolumeRenderFrame.h"

#include "gum/ProjectedTetrahedra.h"
#include "gum/VisibilitySort.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class GUMRENDERINGVOLUME_EXPORT gumProjectedTetrahedraFrame : public gumVolumeRenderFrame
{
public:
  // ---- per-cell data (GeometryVersion) -------------------------------------------------------
  gum::ProjectedTetrahedraGeometry Geometry;
  /// Geometry's points, triangles and planes were freed after their upload (only the
  /// functions, which the cull and the gradient fields read, and the valid flags are kept);
  /// gumPreIntegratedProjectedTetrahedraMapper::RestoreHostGeometry rebuilds them from the
  /// mesh model when the device needs them again
  bool HostGeometryReleased = false;
  double AverageThickness = 1.0; ///< l_bar in data units (FAST_2D)
  /// The volume is integrated across the control points per fragment (EXACT; FAST_2D with
  /// isovalues): no volume table is built
  bool ExactVolume = false;

  // ---- cull, imaginary flags and the sort (OrderVersion) ------------------------------------
  std::vector<std::uint8_t> Visible;
  std::vector<std::uint8_t> Imaginary;
  std::uint64_t FlagsVersion = 0;
  std::string FlagsKey;
  gum::VisibilitySorter Sorter;
  std::vector<std::int32_t> Order;                   ///< back to front
  std::vector<std::array<std::int64_t, 2>> Clusters; ///< (begin, size) in Order
  std::uint64_t OrderVersion = 0;
};

#endif
