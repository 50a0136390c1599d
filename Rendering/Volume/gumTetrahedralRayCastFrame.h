// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumTetrahedralRayCastFrame.h
 * @brief What gumTetrahedralRayCastMapper prepares on the CPU for a device implementation (C++
 * only, not wrapped): the mesh's per-cell GPU layout, the boundary faces to rasterise, the
 * table, the camera in the data's coordinates, and version counters telling the device what
 * changed since it last uploaded.
 */
#ifndef gumTetrahedralRayCastFrame_h
#define gumTetrahedralRayCastFrame_h

#include "gumTetMeshAdapter.h"

#include "gum/PreIntegrationTable.h"
#include "gum/ProjectedTetrahedra.h"
#include "gum/TransferFunction.h"

#include <vtkType.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

class vtkDataArray;
class vtkUnstructuredGrid;

/// One vertex of a boundary face: shifted data coordinates and the face (4 cell + face).
struct gumRayCastBoundaryVertex
{
  float x, y, z;
  std::int32_t face;
};

struct gumRayCastFrame
{
  // ---- input and per-cell layout (GeometryVersion) ------------------------------------------
  gumTetMeshAdapter Adapter;
  gum::ProjectedTetrahedraGeometry Geometry; ///< origin, functions, ranges (planes patched)
  std::vector<float> Planes;                 ///< 16 per cell: (outward unit n_i, d_i), face i
  std::vector<std::int32_t> Neighbors;       ///< 4 per cell: 4 a_{t,i} + f_{t,i}, or -1 (boundary)
  std::vector<float> Functions;              ///< 4 per cell: (g_t, ĝ_t) in shifted coordinates
  std::vector<gumRayCastBoundaryVertex> Boundary; ///< 3 per boundary face
  std::uint64_t GeometryVersion = 0;
  vtkUnstructuredGrid* Grid = nullptr;
  vtkMTimeType GridTime = 0;
  vtkDataArray* Scalars = nullptr;
  vtkMTimeType ScalarsTime = 0;
  std::string LastInputError;

  // ---- table (TableVersion) -----------------------------------------------------------------
  gum::TransferFunction Function;
  bool Exact = true;               ///< EXACT: the device integrates across Function's points
  gum::PreIntegrationTable Volume; ///< TABLE: Exact3D; EXACT: empty
  std::string TableKey;
  vtkMTimeType PropertyTime = 0;
  std::uint64_t TableVersion = 0;
  double TableRange[2] = { 0.0, 1.0 };
  double TableLength = 1.0; ///< world units

  // ---- state bytes (StateVersion): 1 integrate, 0 walk through --------------------------------
  std::vector<std::uint8_t> State;
  std::string StateKey;
  std::uint64_t StateVersion = 0;

  // ---- camera, in the shifted data coordinates -----------------------------------------------
  bool Parallel = false;
  double Eye[3] = { 0, 0, 0 };
  double Direction[3] = { 0, 0, 1 };
  double ModelToWorld[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };

  std::set<std::string> Reported; ///< warnings already given (each once)
};

#endif
