// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumTetMeshAdapter.h
 * @brief Views of a tetrahedral vtkUnstructuredGrid for the VTK-free gum core (C++ only).
 *
 * Builds gum::PointView / TetView / ScalarView over a vtkUnstructuredGrid's own arrays without
 * copying when their types allow it (float or double points, 64-bit cell storage, float or
 * double scalars), and converts into owned buffers otherwise.
 */
#ifndef gumTetMeshAdapter_h
#define gumTetMeshAdapter_h

#include "gumFiltersAdaptorsModule.h"

#include "gum/TetMesh.h"

#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkDataArray;
class vtkDataSet;
class vtkPoints;
class vtkUnstructuredGrid;

/// Views of a tetrahedral vtkUnstructuredGrid for the core; keeps any converted copies alive.
class GUMFILTERSADAPTORS_EXPORT gumTetMeshAdapter
{
public:
  /**
   * Builds the views. Fails (with a message naming the first offender, and an empty mesh) when
   * the grid has non-tetrahedral cells, a VTK_TETRA whose point count is not 4, a point id out of
   * range, or a point-data (cell-data) array whose tuple count differs from the number of points
   * (cells): nothing is ever read past an array's end. NaN/Inf coordinates are not rejected
   * here; the core calls that need finite coordinates report them (the mapper and the sort skip
   * such cells with a warning).
   */
  bool SetInput(vtkUnstructuredGrid* grid, std::string& error);
  const gum::TetMesh& Mesh() const { return this->TheMesh; }
  gum::TetMesh& Mesh() { return this->TheMesh; }

  /**
   * A scalar view of component 0 of `array` (zero-copy for 1-component float and double arrays,
   * else converted to double). Component 0, not the magnitude, for every gum filter and
   * renderer: as VTK's unstructured-grid volume mappers with independent components map a
   * multi-component array through component 0's transfer function (issue 14: the mapper drew
   * the magnitude while its header said component 0).
   */
  gum::ScalarView Scalars(vtkDataArray* array);

  /// Bytes the adapter holds beyond the grid's own arrays: the mesh's derived tables
  /// (gum::TetMesh::MemoryInBytes) and the converted copies (points, connectivity, scalars).
  std::size_t MemoryInBytes() const;

  /// Views of any vtkPoints (float and double zero-copy).
  static gum::PointView ViewPoints(vtkPoints* points, vtkSmartPointer<vtkDataArray>& keep);

  /// Number of cells of the grid that are not VTK_TETRA.
  static vtkIdType CountNonTetrahedra(vtkUnstructuredGrid* grid);

  /// False, with the message SetInput gives ("point (cell) array 'name' has N tuples, but the
  /// grid has M points (cells)"), when a point- or cell-data array of any data set has a tuple
  /// count other than its number of points or cells (also for gumTetrahedralize, which takes
  /// any vtkDataSet and passed such an array on).
  static bool CheckArrayLengths(vtkDataSet* data, std::string& error);

private:
  gum::TetMesh TheMesh;
  vtkSmartPointer<vtkDataArray> PointsKeep;
  vtkSmartPointer<vtkDataArray> ScalarsKeep;
  std::vector<std::int64_t> Connectivity;
};

#endif
