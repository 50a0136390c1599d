// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumTetMeshAdapter.h
 * @brief Glue between VTK data and the VTK-free gum core (not wrapped, not installed API).
 *
 * Builds gum::PointView / TetView / ScalarView over a vtkUnstructuredGrid's own arrays without
 * copying when their types allow it (float or double points, 64-bit cell storage, float or
 * double scalars), and converts into owned buffers otherwise. Also maps the core's progress
 * visitor onto vtkAlgorithm::UpdateProgress and the abort flag.
 */
#ifndef gumTetMeshAdapter_h
#define gumTetMeshAdapter_h

#include "gumFiltersTetrahedraModule.h"

#include "gum/Status.h"
#include "gum/TetMesh.h"

#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkCellArray;
class vtkDataArray;
class vtkFieldData;
class vtkPoints;
class vtkUnstructuredGrid;

/// Progress visitor forwarding to a vtkAlgorithm (UpdateProgress; abort via AbortExecute).
class GUMFILTERSTETRAHEDRA_EXPORT gumProgressAdapter : public gum::ProgressVisitor
{
public:
  explicit gumProgressAdapter(vtkAlgorithm* algorithm, double begin = 0.0, double end = 1.0)
    : Algorithm(algorithm)
    , Begin(begin)
    , End(end)
  {
  }
  bool Progress(double fraction) override;

private:
  vtkAlgorithm* Algorithm;
  double Begin;
  double End;
};

/// Views of a tetrahedral vtkUnstructuredGrid for the core; keeps any converted copies alive.
class GUMFILTERSTETRAHEDRA_EXPORT gumTetMeshAdapter
{
public:
  /**
   * Builds the views. Fails (with a message) when the grid has non-tetrahedral cells or a point
   * id out of range. NaN/Inf coordinates are not checked here; the core calls that need finite
   * coordinates report them.
   */
  bool SetInput(vtkUnstructuredGrid* grid, std::string& error);
  const gum::TetMesh& Mesh() const { return this->TheMesh; }
  gum::TetMesh& Mesh() { return this->TheMesh; }

  /// A scalar view over a 1-component array (converted to double when needed).
  gum::ScalarView Scalars(vtkDataArray* array);

  /// Views of any vtkPoints (float and double zero-copy).
  static gum::PointView ViewPoints(vtkPoints* points, vtkSmartPointer<vtkDataArray>& keep);

  /// Number of cells of the grid that are not VTK_TETRA.
  static vtkIdType CountNonTetrahedra(vtkUnstructuredGrid* grid);

private:
  gum::TetMesh TheMesh;
  vtkSmartPointer<vtkDataArray> PointsKeep;
  vtkSmartPointer<vtkDataArray> ScalarsKeep;
  std::vector<std::int64_t> Connectivity;
};

/// What RequestData does after a check: go on, stop with an empty output (return 1), or fail
/// (return 0, after vtkErrorMacro).
enum class gumOutcome
{
  Continue,
  Empty,
  Fail
};

/// The value RequestData returns for an outcome other than Continue.
inline int gumRequestDataResult(gumOutcome outcome)
{
  return outcome == gumOutcome::Fail ? 0 : 1;
}

/**
 * The common start of every filter that needs tetrahedra: an input without cells gives a warning
 * and Empty; non-tetrahedral cells or point ids out of range give an error and Fail; otherwise the
 * adapter's views are set and the result is Continue.
 */
GUMFILTERSTETRAHEDRA_EXPORT gumOutcome gumPrepareTetrahedra(
  vtkAlgorithm* algorithm, vtkUnstructuredGrid* input, gumTetMeshAdapter& adapter);

/**
 * Reports a core status on `algorithm`: Error -> vtkErrorMacro "<what> failed: <message>" and
 * Fail; Warning -> vtkWarningMacro and Continue; Aborted -> Empty; Ok -> Continue.
 */
GUMFILTERSTETRAHEDRA_EXPORT gumOutcome gumCheckStatus(
  vtkAlgorithm* algorithm, const gum::Status& status, const char* what);

/// A vtkCellArray of tetrahedra from 4 point ids per cell.
GUMFILTERSTETRAHEDRA_EXPORT vtkSmartPointer<vtkCellArray> gumMakeTetCells(const std::vector<gum::Index>& tets);

/// Adds (or replaces) a one-value vtkIdTypeArray named `name` in field data.
GUMFILTERSTETRAHEDRA_EXPORT void gumSetFieldValue(vtkFieldData* fd, const char* name, long long value);

#endif
