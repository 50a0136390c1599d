// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumSortGlue.h
 * @brief What gumVisibilitySort and gumVisibilitySortFilter share (not wrapped, not installed
 * API): one mesh view + sorter per input, rebuilt only when the input changes, and the
 * per-cell flags (imaginary cells, cells made invisible by an opacity transfer function); the
 * sort options and the input flags taken from the properties both classes have (Method,
 * Occlusion, EdgeOnTolerance, ImaginaryArrayName, ScalarOpacity, ScalarArrayName), and their
 * statistics (gumSortStatistics) filled and printed.
 */
#ifndef gumSortGlue_h
#define gumSortGlue_h

#include "gumSortStatistics.h"
#include "gumTetMeshAdapter.h"

#include "gum/Camera.h"
#include "gum/VisibilitySort.h"

#include <vtkIndent.h>
#include <vtkType.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class vtkCamera;
class vtkMatrix4x4;
class vtkPiecewiseFunction;
class vtkUnstructuredGrid;

/// A gum::Camera from a vtkCamera, taken to model coordinates by `inverseModel` (may be null).
gum::Camera gumCameraFromVTK(vtkCamera* camera, vtkMatrix4x4* inverseModel);

/// One input grid viewed for the core, its sorter (phase I cached) and its cell flags.
class gumSortSession
{
public:
  gumSortSession();
  ~gumSortSession();

  /**
   * Points the session at `grid`. The mesh view and phase I are rebuilt only when the grid, its
   * points or its cells changed (MTime). The cell array named `imaginaryArray` (nonzero = an
   * imaginary cell of a convexified mesh) is used when present; `opacity` (may be null) with the
   * point scalars `scalars` (null: the active point scalars) marks fully transparent cells
   * invisible. Returns false with `error` set when the grid cannot be sorted (non-tetrahedral
   * cells, bad point ids).
   */
  bool Update(vtkUnstructuredGrid* grid, const char* imaginaryArray, vtkPiecewiseFunction* opacity,
    const char* scalars, std::string& error);

  gum::VisibilitySorter& Sorter() { return this->TheSorter; }
  const gum::TetMesh& Mesh() const { return this->Adapter.Mesh(); }
  /// Cells the opacity function hides (0 without a function).
  vtkIdType GetNumberOfInvisibleCells() const { return this->Invisible; }
  /// Cells flagged imaginary.
  vtkIdType GetNumberOfImaginaryCells() const { return this->ImaginaryCount; }

private:
  gumTetMeshAdapter Adapter;
  gum::VisibilitySorter TheSorter;
  vtkUnstructuredGrid* Grid = nullptr;
  vtkMTimeType GridTime = 0;
  vtkUnstructuredGrid* FailedGrid = nullptr; ///< the last grid that could not be viewed
  vtkMTimeType FailedTime = 0;
  std::string FailedError;
  std::uint64_t MeshVersion = 0;
  vtkMTimeType FlagsTime = 0;
  std::uint64_t FlagsVersion = 0;
  std::string FlagsKey;
  std::vector<std::uint8_t> Imaginary;
  std::vector<std::uint8_t> Visible;
  vtkIdType Invisible = 0;
  vtkIdType ImaginaryCount = 0;
};

/// The sort methods' VTK-side names, indexed by gum::SortMethod.
const char* gumSortMethodName(int method);

/**
 * The core's options from the properties gumVisibilitySort and gumVisibilitySortFilter share
 * (`Sort` is either class): method, occlusion mode and edge-on tolerance; the caller sets the
 * direction (and gumVisibilitySort the threading).
 */
template <class Sort>
gum::VisibilitySortOptions gumSortOptions(Sort* self)
{
  gum::VisibilitySortOptions options;
  options.method = gum::SortMethod(self->GetMethod());
  options.occlusion = gum::OcclusionConstraints(self->GetOcclusion());
  options.edgeOnTolerance = self->GetEdgeOnTolerance();
  return options;
}

/// gumSortSession::Update with the cell flags named by `self`'s ImaginaryArrayName,
/// ScalarOpacity and ScalarArrayName.
template <class Sort>
bool gumUpdateSortSession(
  gumSortSession& session, Sort* self, vtkUnstructuredGrid* grid, std::string& error)
{
  return session.Update(grid, self->GetImaginaryArrayName(), self->GetScalarOpacity(),
    self->GetScalarArrayName(), error);
}

/// PrintSelf lines of the shared properties.
template <class Sort>
void gumPrintSortProperties(ostream& os, vtkIndent indent, Sort* self)
{
  const char* imaginary = self->GetImaginaryArrayName();
  const char* scalars = self->GetScalarArrayName();
  os << indent << "Method: " << gumSortMethodName(self->GetMethod()) << "\n";
  os << indent << "Occlusion: " << self->GetOcclusion() << "\n";
  os << indent << "EdgeOnTolerance: " << self->GetEdgeOnTolerance() << "\n";
  os << indent << "ImaginaryArrayName: " << (imaginary ? imaginary : "(none)") << "\n";
  os << indent << "ScalarOpacity: " << self->GetScalarOpacity() << "\n";
  os << indent << "ScalarArrayName: " << (scalars ? scalars : "(none)") << "\n";
}

/// The statistics of a sort that computed its order (`emitted`: the cells in it).
void gumFillSortStatistics(
  gumSortStatistics& out, const gum::VisibilitySortStatistics& s, vtkIdType emitted);

/// PrintSelf lines of the statistics.
void gumPrintSortStatistics(ostream& os, vtkIndent indent, const gumSortStatistics& s);

#endif
