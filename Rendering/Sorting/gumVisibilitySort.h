// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumVisibilitySort
 * @brief Exact visibility sorting of tetrahedral meshes for VTK's cell-projection mappers: a
 * drop-in replacement for vtkCellCenterDepthSort (Kraus 2003 §4.3).
 *
 *     mapper = vtkProjectedTetrahedraMapper()
 *     mapper.SetVisibilitySort(gum.gumVisibilitySort())
 *
 * Methods (SetMethod): MPVO_BFS, MPVO_DFS, MPVOC (default: Tarjan's strongly connected
 * components; visibility cycles come out as contiguous clusters), MPVONC, MPVONCC (Williams'
 * heuristic for non-convex meshes) and CENTROID (cell centroids by depth, like
 * vtkCellCenterDepthSort). On a non-convex mesh MPVO and MPVOC add occlusion constraints between
 * boundary faces (Occlusion = AUTO), which makes them exact there too; see gum::VisibilitySorter.
 *
 * Input: a vtkUnstructuredGrid of tetrahedra. Other data sets (or other cells) are sorted by
 * the depth of their cells' bounding-box centres, with a warning.
 *
 * What the scene does not need is skipped:
 *  - phase I (adjacency, orientations) is computed once per input and kept until the grid, its
 *    points or its cells change;
 *  - the order is kept until the viewpoint changes (the eye in model coordinates for a
 *    perspective camera, the view direction for a parallel one): re-rendering with an unchanged
 *    camera, zooming or turning the camera about its eye costs no sort (GetNumberOfSorts);
 *  - with SetScalarOpacity, cells whose scalar range is fully transparent are not returned
 *    (the mapper would draw nothing for them); cells flagged in the cell array named by
 *    ImaginaryArrayName (default "Imaginary", as written by gumConvexify) are sorted but never
 *    returned.
 *
 * Warnings (edge-on faces, degenerate cells, visibility cycles) are reported once per message.
 */
#ifndef gumVisibilitySort_h
#define gumVisibilitySort_h

#include "gumRenderingSortingModule.h"
#include "gumSortStatistics.h"

#include <vtkVisibilitySort.h>

#include <cstdint>
#include <memory>

class vtkIdTypeArray;
class vtkPiecewiseFunction;

class GUMRENDERINGSORTING_EXPORT gumVisibilitySort : public vtkVisibilitySort
{
public:
  static gumVisibilitySort* New();
  vtkTypeMacro(gumVisibilitySort, vtkVisibilitySort);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    MPVO_BFS = 0,
    MPVO_DFS = 1,
    MPVOC = 2,
    MPVONC = 3,
    MPVONCC = 4,
    CENTROID = 5
  };
  enum OcclusionModes
  {
    OCCLUSION_AUTO = 0,
    OCCLUSION_OFF = 1,
    OCCLUSION_ON = 2
  };

  ///@{
  /// The phase-III algorithm (default MPVOC).
  vtkSetClampMacro(Method, int, MPVO_BFS, CENTROID);
  vtkGetMacro(Method, int);
  void SetMethodToMPVOBFS() { this->SetMethod(MPVO_BFS); }
  void SetMethodToMPVODFS() { this->SetMethod(MPVO_DFS); }
  void SetMethodToMPVOC() { this->SetMethod(MPVOC); }
  void SetMethodToMPVONC() { this->SetMethod(MPVONC); }
  void SetMethodToMPVONCC() { this->SetMethod(MPVONCC); }
  void SetMethodToCentroid() { this->SetMethod(CENTROID); }
  /// "MPVO-BFS", "MPVO-DFS", "MPVOC", "MPVONC", "MPVONCC" or "Centroid".
  const char* GetMethodAsString();
  ///@}

  ///@{
  /// Occlusion constraints between boundary faces: AUTO (default: on for MPVO / MPVOC on
  /// non-convex meshes), OFF, ON.
  vtkSetClampMacro(Occlusion, int, OCCLUSION_AUTO, OCCLUSION_ON);
  vtkGetMacro(Occlusion, int);
  ///@}

  ///@{
  /// Faces whose plane makes an angle with the view ray with a sine at or below this give no
  /// constraint. Unit: sine (dimensionless). Default 0 (exact: only faces exactly edge-on).
  /// Range [0, 0.01].
  vtkSetClampMacro(EdgeOnTolerance, double, 0.0, 0.01);
  vtkGetMacro(EdgeOnTolerance, double);
  ///@}

  ///@{
  /// Run phase II on all cores (default on).
  vtkSetMacro(Parallel, bool);
  vtkGetMacro(Parallel, bool);
  vtkBooleanMacro(Parallel, bool);
  ///@}

  ///@{
  /// Cell array flagging imaginary cells (nonzero); default "Imaginary". Empty: none.
  vtkSetStringMacro(ImaginaryArrayName);
  vtkGetStringMacro(ImaginaryArrayName);
  ///@}

  ///@{
  /// Opacity transfer function (scalar -> opacity, clamped): cells whose whole scalar range has
  /// opacity 0 are not returned. Default none (every cell is returned).
  virtual void SetScalarOpacity(vtkPiecewiseFunction* function);
  vtkGetObjectMacro(ScalarOpacity, vtkPiecewiseFunction);
  /// Point scalars the opacity applies to; default empty: the active point scalars.
  vtkSetStringMacro(ScalarArrayName);
  vtkGetStringMacro(ScalarArrayName);
  ///@}

  void InitTraversal() override;
  vtkIdTypeArray* GetNextCells() override;

  ///@{
  /// Statistics of the last InitTraversal.
  /// (the struct gumSortStatistics documents each; VTK's wrappers need the getters spelt out)
  virtual vtkIdType GetNumberOfCycles() { return this->Statistics.NumberOfCycles; }
  virtual vtkIdType GetLargestCycle() { return this->Statistics.LargestCycle; }
  virtual vtkIdType GetNumberOfCellsInCycles() { return this->Statistics.NumberOfCellsInCycles; }
  virtual vtkIdType GetNumberOfEdgeOnFaces() { return this->Statistics.NumberOfEdgeOnFaces; }
  virtual vtkIdType GetNumberOfOcclusionEdges() { return this->Statistics.NumberOfOcclusionEdges; }
  virtual vtkIdType GetNumberOfEmittedCells() { return this->Statistics.NumberOfEmittedCells; }
  virtual double GetPhase2Time() { return this->Statistics.Phase2Time; }
  virtual double GetPhase3Time() { return this->Statistics.Phase3Time; }
  virtual double GetSortTime() { return this->Statistics.SortTime; }
  virtual bool GetLastSortReused() { return this->Statistics.LastSortReused; }
  vtkGetMacro(NumberOfSorts, vtkIdType);         ///< sorts actually computed since creation
  vtkGetMacro(NumberOfTraversals, vtkIdType);    ///< InitTraversal calls since creation
  vtkGetMacro(NumberOfCellsReturned, vtkIdType); ///< by GetNextCells since InitTraversal
  vtkGetMacro(MemoryInBytes, vtkIdType);         ///< held by the sorter
  ///@}

  /// The cluster boundaries: (first position, size) pairs of cyclic clusters in the order.
  void GetClusters(vtkIdTypeArray* clusters);
  /// A copy of the whole order of the last InitTraversal (in the traversal's direction).
  void GetSortedCells(vtkIdTypeArray* cells);

protected:
  gumVisibilitySort();
  ~gumVisibilitySort() override;

private:
  gumVisibilitySort(const gumVisibilitySort&) = delete;
  void operator=(const gumVisibilitySort&) = delete;

  void SortFallback();

  int Method = MPVOC;
  int Occlusion = OCCLUSION_AUTO;
  double EdgeOnTolerance = 0.0;
  bool Parallel = true;
  char* ImaginaryArrayName = nullptr;
  char* ScalarArrayName = nullptr;
  vtkPiecewiseFunction* ScalarOpacity = nullptr;

  gumSortStatistics Statistics;
  vtkIdType NumberOfSorts = 0;
  vtkIdType NumberOfTraversals = 0;
  vtkIdType NumberOfCellsReturned = 0;
  vtkIdType MemoryInBytes = 0;

  struct Internals;
  std::unique_ptr<Internals> Internal;
  const std::int64_t* Order = nullptr; ///< the traversal: the sorter's order or the fallback's
  vtkIdType OrderSize = 0;
  vtkIdType Cursor = 0;
  vtkIdTypeArray* Batch = nullptr;
};

#endif
