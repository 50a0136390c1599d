// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumConvexify
 * @brief Fills the space between a tetrahedral mesh and its convex hull, and every internal
 * void, with imaginary tetrahedra, so that the result is a convex, face-conforming mesh.
 *
 * Kraus 2003 §4.1 (after Williams): a convexified mesh lets algorithms written for convex meshes
 * run on non-convex ones — exact visibility sorting (MPVO, §4.3), ray casting without re-entry
 * (§3.3), and edge collapses whose self-intersections show up as inverted imaginary cells
 * (§4.2). Imaginary cells are sorted and traversed like real ones but are not rendered.
 *
 * Input: a vtkUnstructuredGrid of tetrahedra only (run gumTetrahedralize and
 * gumCleanTetrahedra first). Output: the input points and cells, unchanged and in the same order,
 * followed by
 *  - the imaginary cells, constrained to the mesh's boundary triangles (none is split) and
 *    computed by TetGen's constrained tetrahedralization of the convex hull (CGAL computes the
 *    exact hull used to check the result);
 *  - new points only where TetGen needs Steiner points strictly inside a gap (rare); their point
 *    data is interpolated from the original points they are connected to, by inverse squared
 *    distance. The points become double precision when new points are added.
 * Cell data: "Imaginary" (unsigned char, 1 = imaginary, 0 = real); the input's cell arrays are
 * copied for the real cells and are 0 on the imaginary ones. Field data (vtkIdType):
 * gumNumberOfImaginaryCells, gumNumberOfNewPoints, gumNumberOfGapRegions, gumAlreadyConvex.
 *
 * An input that is already convex passes through with every cell real. On an error (inverted,
 * degenerate or duplicate cells, duplicate points, a self-intersecting boundary, TetGen out of
 * time or memory) the filter reports it with vtkErrorMacro, naming the boundary surface that
 * failed; the output is then empty, RequestData returns 0 (the executive reports the failed
 * request) and GetConvexified() is false. TetGen runs in a child process bounded by TimeLimit and MemoryLimit, so it can never
 * hang or exhaust the caller. Progress is reported and the abort flag is honoured (an aborted
 * run gives an empty output).
 * @sa gum::Convexify, gumMeshProperties (IsConvex)
 */
#ifndef gumConvexify_h
#define gumConvexify_h

#include "gumFiltersConvexifyModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

class GUMFILTERSCONVEXIFY_EXPORT gumConvexify : public vtkUnstructuredGridAlgorithm
{
public:
  static gumConvexify* New();
  vtkTypeMacro(gumConvexify, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Wall-clock limit for one TetGen run, in seconds. Default 300; range [0.01, 1e6]. When it is
   * exceeded TetGen is stopped and the filter fails with a message.
   */
  vtkSetClampMacro(TimeLimit, double, 0.01, 1e6);
  vtkGetMacro(TimeLimit, double);
  ///@}

  ///@{
  /**
   * Memory TetGen may allocate, in MiB. Default 8192; range [1, 1e7]. TetGen runs in a child
   * process whose address space is limited to what this process maps plus this amount.
   */
  vtkSetClampMacro(MemoryLimit, double, 1.0, 1e7);
  vtkGetMacro(MemoryLimit, double);
  ///@}

  ///@{
  /**
   * Largest number of Steiner points TetGen may add strictly inside the gaps. Default -1 (no
   * limit); 0 forbids them, and a region that needs one then fails. Never on a boundary face.
   */
  vtkSetClampMacro(MaximumNumberOfSteinerPoints, vtkIdType, -1, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfSteinerPoints, vtkIdType);
  ///@}

  ///@{
  /**
   * Check the result: every cell positive, every interior face shared by exactly two cells, one
   * convex boundary equal to the convex hull. Default on (costs about one mesh analysis).
   */
  vtkSetMacro(Validate, bool);
  vtkGetMacro(Validate, bool);
  vtkBooleanMacro(Validate, bool);
  ///@}

  ///@{
  /**
   * Run TetGen in a forked child process, where TimeLimit and MemoryLimit apply (default on).
   * Off runs it in this process: slightly faster, but unbounded.
   */
  vtkSetMacro(RunInChildProcess, bool);
  vtkGetMacro(RunInChildProcess, bool);
  vtkBooleanMacro(RunInChildProcess, bool);
  ///@}

  ///@{
  /// Results of the last execution.
  vtkGetMacro(Convexified, bool);
  vtkGetMacro(AlreadyConvex, bool);
  vtkGetMacro(NumberOfImaginaryCells, vtkIdType);
  vtkGetMacro(NumberOfNewPoints, vtkIdType);
  vtkGetMacro(NumberOfGapRegions, vtkIdType);
  vtkGetMacro(ImaginaryVolume, double);
  ///@}

protected:
  gumConvexify();
  ~gumConvexify() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  gumConvexify(const gumConvexify&) = delete;
  void operator=(const gumConvexify&) = delete;

  double TimeLimit = 300.0;
  double MemoryLimit = 8192.0;
  vtkIdType MaximumNumberOfSteinerPoints = -1;
  bool Validate = true;
  bool RunInChildProcess = true;

  bool Convexified = false;
  bool AlreadyConvex = false;
  vtkIdType NumberOfImaginaryCells = 0;
  vtkIdType NumberOfNewPoints = 0;
  vtkIdType NumberOfGapRegions = 0;
  double ImaginaryVolume = 0.0;
};

#endif
