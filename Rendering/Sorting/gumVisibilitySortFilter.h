// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumVisibilitySortFilter
 * @brief Outputs a tetrahedral mesh with its cells reordered back to front for a camera (Kraus
 * 2003 §4.3; for inspection, for renderers that draw cells in storage order, and for tests).
 *
 * Input: a vtkUnstructuredGrid of tetrahedra (anything else is an error). The camera is given
 * either by the properties CameraPosition, CameraFocalPoint, CameraViewUp and
 * ParallelProjection (what ParaView exposes; world units) or by SetCamera(vtkCamera*), which
 * overrides them. Output: the same points and point data; the cells the sort emits (imaginary
 * cells flagged in the cell array ImaginaryArrayName, default "Imaginary", are dropped, and so
 * are cells made fully transparent by ScalarOpacity when one is set), in compositing order,
 * with their cell data, plus the cell arrays
 *  - "gumSortRank" (vtkIdType): position in the back-to-front (or front-to-back) order;
 *  - "gumClusterId" (int): index of the visibility cycle the cell belongs to, -1 if none;
 *  - "gumOriginalCellId" (vtkIdType): the cell's id in the input;
 * and field data gumSortMethod (string), gumNumberOfCycles, gumLargestCycle,
 * gumNumberOfCellsInCycles, gumNumberOfEdgeOnFaces, gumNumberOfOcclusionEdges,
 * gumNumberOfEmittedCells, gumPhase2Seconds, gumPhase3Seconds, gumSortSeconds.
 *
 * The filter keeps phase I and the order between executions: changing only the camera re-sorts
 * without rebuilding the adjacency, and an unchanged viewpoint re-uses the order.
 * @sa gumVisibilitySort (the same sort for vtkProjectedTetrahedraMapper), gum::VisibilitySorter
 */
#ifndef gumVisibilitySortFilter_h
#define gumVisibilitySortFilter_h

#include "gumRenderingSortingModule.h"
#include "gumSortStatistics.h"

#include <vtkUnstructuredGridAlgorithm.h>

#include <memory>

class vtkCamera;
class vtkPiecewiseFunction;
class gumSortSession;

class GUMRENDERINGSORTING_EXPORT gumVisibilitySortFilter : public vtkUnstructuredGridAlgorithm
{
public:
  static gumVisibilitySortFilter* New();
  vtkTypeMacro(gumVisibilitySortFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Same values as gumVisibilitySort::Methods.
  enum Methods
  {
    MPVO_BFS = 0,
    MPVO_DFS = 1,
    MPVOC = 2,
    MPVONC = 3,
    MPVONCC = 4,
    CENTROID = 5
  };

  ///@{
  /// The phase-III algorithm (default MPVOC).
  vtkSetClampMacro(Method, int, MPVO_BFS, CENTROID);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /// Occlusion constraints: 0 auto (default), 1 off, 2 on (see gumVisibilitySort).
  vtkSetClampMacro(Occlusion, int, 0, 2);
  vtkGetMacro(Occlusion, int);
  ///@}

  ///@{
  /// Sine of the angle below which a face counts as edge-on; default 0 (exact), range
  /// [0, 0.01].
  vtkSetClampMacro(EdgeOnTolerance, double, 0.0, 0.01);
  vtkGetMacro(EdgeOnTolerance, double);
  ///@}

  ///@{
  /// Output front to back instead of back to front (default off).
  vtkSetMacro(FrontToBack, bool);
  vtkGetMacro(FrontToBack, bool);
  vtkBooleanMacro(FrontToBack, bool);
  ///@}

  ///@{
  /// The camera, world coordinates: eye position (default (0, 0, 10)), focal point (default
  /// origin), view up (default +y; does not change the order) and parallel projection
  /// (default off: perspective). Ignored when SetCamera gave a vtkCamera.
  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  vtkSetVector3Macro(CameraFocalPoint, double);
  vtkGetVector3Macro(CameraFocalPoint, double);
  vtkSetVector3Macro(CameraViewUp, double);
  vtkGetVector3Macro(CameraViewUp, double);
  vtkSetMacro(ParallelProjection, int);
  vtkGetMacro(ParallelProjection, int);
  vtkBooleanMacro(ParallelProjection, int);
  ///@}

  ///@{
  /// A vtkCamera whose parameters override the camera properties (default none).
  virtual void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /// Cell array flagging imaginary cells; default "Imaginary" (gumConvexify's). Empty: none.
  vtkSetStringMacro(ImaginaryArrayName);
  vtkGetStringMacro(ImaginaryArrayName);
  ///@}

  ///@{
  /// Optional opacity transfer function: cells fully transparent under it are dropped.
  virtual void SetScalarOpacity(vtkPiecewiseFunction* function);
  vtkGetObjectMacro(ScalarOpacity, vtkPiecewiseFunction);
  vtkSetStringMacro(ScalarArrayName);
  vtkGetStringMacro(ScalarArrayName);
  ///@}

  ///@{
  /// Statistics of the last execution.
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
  ///@}

  /// Includes the camera's modification time.
  vtkMTimeType GetMTime() override;

protected:
  gumVisibilitySortFilter();
  ~gumVisibilitySortFilter() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  gumVisibilitySortFilter(const gumVisibilitySortFilter&) = delete;
  void operator=(const gumVisibilitySortFilter&) = delete;

  int Method = MPVOC;
  int Occlusion = 0;
  double EdgeOnTolerance = 0.0;
  bool FrontToBack = false;
  double CameraPosition[3] = { 0.0, 0.0, 10.0 };
  double CameraFocalPoint[3] = { 0.0, 0.0, 0.0 };
  double CameraViewUp[3] = { 0.0, 1.0, 0.0 };
  int ParallelProjection = 0;
  vtkCamera* Camera = nullptr;
  char* ImaginaryArrayName = nullptr;
  char* ScalarArrayName = nullptr;
  vtkPiecewiseFunction* ScalarOpacity = nullptr;

  gumSortStatistics Statistics;

  std::unique_ptr<gumSortSession> Session;
};

#endif
