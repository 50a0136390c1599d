// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumTetrahedralRayCastFrame.h
 * @brief What gumTetrahedralRayCastMapper prepares on the CPU for a device implementation
 * beyond the shared gumVolumeRenderFrame (C++ only, not wrapped): the mesh's per-cell GPU
 * layout, the boundary faces to rasterise and the state bytes, with version counters telling
 * the device what changed since it last uploaded. The input, the transfer function with its
 * table (Tables, GetVersion()), the camera and the warnings given are the shared frame's.
 */
#ifndef gumTetrahedralRayCastFrame_h
#define gumTetrahedralRayCastFrame_h

#include "gumVolumeRenderFrame.h"

#include "gum/ProjectedTetrahedra.h"

#include <cstdint>
#include <string>
#include <vector>

/// One vertex of a boundary face: shifted data coordinates and the face (4 cell + face).
struct gumRayCastBoundaryVertex
{
  float x, y, z;
  std::int32_t face;
};

struct gumRayCastFrame : public gumVolumeRenderFrame
{
  // ---- per-cell layout (GeometryVersion) ------------------------------------------------------
  gum::ProjectedTetrahedraGeometry Geometry; ///< origin, functions, ranges (planes patched)
  std::vector<float> Planes;                 ///< 16 per cell: (outward unit n_i, d_i), face i
  std::vector<std::int32_t> Neighbors;       ///< 4 per cell: 4 a_{t,i} + f_{t,i}, or -1 (boundary)
  std::vector<float> Functions;              ///< 4 per cell: (g_t, ĝ_t) in shifted coordinates
  std::vector<gumRayCastBoundaryVertex> Boundary; ///< 3 per boundary face

  // ---- integration (Tables.GetVersion()) -------------------------------------------------------
  bool Exact = true; ///< EXACT: the device integrates across Tables.GetFunction()'s points
  double TableRange[2] = { 0.0, 1.0 };
  double TableLength = 1.0; ///< world units (TABLE)
  /// The isosurfaces ascending, 12 floats each (gumVolumeRenderFrame::PackIsosurfaces); empty:
  /// none (Tables.GetVersion())
  std::vector<float> IsoTexels;
  /// SMOOTH isosurfaces: lit with gumVolumeRenderFrame's GradientField
  bool LitIsos = false;

  // ---- camera inside the mesh ------------------------------------------------------------------
  /// Perspective: the cell containing the eye (all rays start there, t = 0), or -1.
  std::int64_t StartCell = -1;
  std::uint64_t StartCellGeometry = ~std::uint64_t(0); ///< GeometryVersion it was found for

  // ---- the near plane cutting the mesh ---------------------------------------------------------
  /// Where no ray starts at the eye (orthographic views, or the eye outside the mesh): the
  /// triangles of the near plane's cut through the cells it cuts (3 vertices each, face
  /// -(cell + 1)), rasterised in the first entry pass so that each covered pixel's ray starts in
  /// the cell its near-plane point lies in; empty when the near plane cuts no cell.
  std::vector<gumRayCastBoundaryVertex> NearCut;
  std::uint64_t NearCutVersion = 0;
  std::vector<double> NearCutKey; ///< the plane and GeometryVersion it was cut for

  // ---- state bytes (StateVersion): bit 1 integrate the volume, bit 2 the cell's scalar range
  // holds an isovalue; 0 walk through -------------------------------------------------------
  std::vector<std::uint8_t> State;
  std::string StateKey;
  std::uint64_t StateVersion = 0;
  /// JumpTransparentCells: the entry faces of the region of nonzero state (JumpBoundaryVersion)
  bool Jump = false;
  std::vector<gumRayCastBoundaryVertex> JumpBoundary;
  std::uint64_t JumpBoundaryState = ~std::uint64_t(0); ///< StateVersion it was built for
  std::uint64_t JumpBoundaryVersion = 0;
};

#endif
