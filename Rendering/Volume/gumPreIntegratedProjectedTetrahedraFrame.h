// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumPreIntegratedProjectedTetrahedraFrame.h
 * @brief What gumPreIntegratedProjectedTetrahedraMapper prepares on the CPU for a device
 * implementation (C++ only, not wrapped): per-cell data, tables, the sorted order with its
 * cyclic clusters, the camera in the data's coordinates, and version counters telling the
 * device what changed since it last uploaded.
 */
#ifndef gumPreIntegratedProjectedTetrahedraFrame_h
#define gumPreIntegratedProjectedTetrahedraFrame_h

#include "gumTetMeshAdapter.h"

#include "gum/PreIntegrationTable.h"
#include "gum/ProjectedTetrahedra.h"
#include "gum/TransferFunction.h"
#include "gum/VisibilitySort.h"

#include <vtkType.h>

#include <array>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

class vtkDataArray;
class vtkUnstructuredGrid;
class vtkVolumeProperty;

struct gumPTIso
{
  double value = 0.0;
  double color[3] = { -1.0, -1.0, -1.0 };     ///< < 0: from the colour transfer function
  double backColor[3] = { -1.0, -1.0, -1.0 }; ///< < 0: the front colour
  double opacity = 1.0;
};

struct gumPTFrame
{
  // ---- input and per-cell data (GeometryVersion) --------------------------------------------
  gumTetMeshAdapter Adapter;
  gum::ProjectedTetrahedraGeometry Geometry;
  double AverageThickness = 1.0; ///< l_bar in data units (FAST_2D)
  std::uint64_t GeometryVersion = 0;
  vtkUnstructuredGrid* Grid = nullptr;
  vtkMTimeType GridTime = 0;
  vtkDataArray* Scalars = nullptr;
  vtkMTimeType ScalarsTime = 0;
  std::string LastInputError; ///< reported once per input state

  // ---- transfer function and tables (TableVersion) ------------------------------------------
  gum::TransferFunction Function;
  gum::PreIntegrationTable Volume;   ///< Exact3D, LinearLength2D or IsoStoppedVolume
  gum::PreIntegrationTable Iso;      ///< Isosurfaces (empty without isovalues)
  bool VolumeIs2D = false;           ///< LinearLength2D
  bool HasVolume = true;             ///< false: isosurfaces only
  std::string TableKey;
  std::uint64_t TableVersion = 0;
  std::vector<gumPTIso> IsoValues;

  // ---- cull, imaginary flags and the sort (OrderVersion) ------------------------------------
  std::vector<std::uint8_t> Visible;
  std::vector<std::uint8_t> Imaginary;
  std::uint64_t FlagsVersion = 0;
  std::string FlagsKey;
  gum::VisibilitySorter Sorter;
  std::vector<std::int32_t> Order;                   ///< back to front
  std::vector<std::array<std::int64_t, 2>> Clusters; ///< (begin, size) in Order
  std::uint64_t OrderVersion = 0;

  // ---- camera, in the shifted data coordinates of Geometry ----------------------------------
  bool Parallel = false;
  double Eye[3] = { 0, 0, 0 };       ///< perspective eye
  double Direction[3] = { 0, 0, 1 }; ///< unit view direction
  double ModelToWorld[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  double LengthScale = 1.0;          ///< largest world length of a unit data vector (bound)
  bool CameraMoved = false;          ///< the viewpoint differs from the previous frame's
  double LastViewKey[7] = { 0, 0, 0, 0, 0, 0, 0 };

  std::set<std::string> Reported; ///< warnings already given (each is given once)
};

#endif
