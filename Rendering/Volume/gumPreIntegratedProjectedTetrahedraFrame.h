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
  std::string TableKey;               ///< the tables' options (all but the function)
  vtkMTimeType PropertyTime = 0;      ///< the volume property's MTime at the last check
  std::vector<gum::Isosurface> TableIsos; ///< the isosurfaces the tables were built with
  std::uint64_t TableVersion = 0;
  /// The last TableVersion step was a local update of the volume table (the isosurface table
  /// unchanged) that rewrote only the entries (front f, back b) with f <= UpdatedHigh and
  /// b >= UpdatedLow, or b <= UpdatedHigh and f >= UpdatedLow (node indices): a device may
  /// upload those two boxes instead of the whole table.
  bool TableUpdateIsLocal = false;
  int UpdatedLow = 0;
  int UpdatedHigh = -1;
  std::vector<gumPTIso> IsoValues;

  // ---- isosurfaces crossed per fragment (FLAT, SMOOTH) ---------------------------------------
  bool PerFragmentIsos = false;          ///< crossings found per fragment (FLAT or SMOOTH)
  bool LightIsos = false;                ///< ... and lit (SMOOTH; gradient fields needed)
  std::vector<gum::Isosurface> SortedIsos; ///< TableIsos ascending (with PerFragmentIsos)
  double Lighting[4] = { 0, 1, 0, 1 };   ///< ambient, diffuse, specular, specular power
  std::vector<float> GradientField;      ///< gum::BuildVertexGradientFields (12 per cell)
  std::uint64_t GradientGeometry = ~std::uint64_t(0); ///< GeometryVersion it was built for
  std::uint64_t GradientVersion = 0;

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
