// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumEdgeCollapse
 * @brief Simplifies a convexified tetrahedral mesh by edge collapses whose validity is decided
 * locally, with imaginary cells taking part in the tests (Kraus 2003 §4.2).
 *
 * Input: the output of gumConvexify (a convex tetrahedral vtkUnstructuredGrid with the cell
 * array "Imaginary"; without it every cell counts as real, and the mesh must then be convex
 * itself), and the point scalar selected with SetInputArrayToProcess(0, 0, 0, POINTS, name)
 * (default: the active point scalars; optional). Output port 0: the simplified mesh, every cell
 * positively oriented, convex, with the same convex hull; cell array "Imaginary"; every input
 * point array carried over (moved points: the weighted average of the input points merged into
 * them); field data gumNumberOfCollapses, gumNumberOfRealCells, gumNumberOfInsertedHullCells,
 * gumMaximumScalarError (double, -1 when not tracked) and the rejection counts. Output port 1: a
 * vtkTable with one row per collapse (Step, RealCells, Cost, BoundaryError).
 *
 * A collapse is accepted when no vertex neighbour of the edge, imaginary ones included, inverts
 * (exact predicate: in a convexified mesh this excludes every self-intersection), the convex
 * hull is kept (hull vertices never move; with InsertHullCells, real cells may leave a hull
 * vertex, which keeps its hull faces through new imaginary cells), the endless-loop guard (§4.2.2) and the
 * selected topology tests pass, feature edges of the real boundary are kept and no boundary face
 * folds over (FeatureAngle, FoldOverAngle), and the error bounds hold. Edges are taken cheapest first
 * (quadric distance to the original boundary planes + ScalarWeight x scalar change), exactly
 * (EdgeSelection GREEDY) or by multiple-choice sampling (MULTIPLE_CHOICE, faster).
 * @sa gum::SimplifyByEdgeCollapse, gumConvexify
 */
#ifndef gumEdgeCollapse_h
#define gumEdgeCollapse_h

#include "gumFiltersEdgeCollapseModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

class vtkTable;

class GUMFILTERSEDGECOLLAPSE_EXPORT gumEdgeCollapse : public vtkUnstructuredGridAlgorithm
{
public:
  static gumEdgeCollapse* New();
  vtkTypeMacro(gumEdgeCollapse, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum VertexPlacements
  {
    MIDPOINT = 0, ///< the edge's midpoint (thesis default)
    ENDPOINT = 1, ///< the cheaper valid endpoint: points keep their positions
    BEST = 2,     ///< the cheapest valid of both endpoints and the midpoint
    OPTIMAL = 3   ///< the minimum of the edge's quadric (boundary + scalar), else as BEST
  };

  ///@{
  /// Fraction of the real cells to remove, [0, 1). Default 0.5.
  vtkSetClampMacro(TargetReduction, double, 0.0, 0.999);
  vtkGetMacro(TargetReduction, double);
  ///@}

  ///@{
  /**
   * Number of real cells to simplify to, >= 0; -1 (default) uses TargetReduction instead. With
   * 0 and an error bound the simplification goes on until the bound stops it.
   */
  vtkSetClampMacro(TargetNumberOfCells, vtkIdType, -1, VTK_ID_MAX);
  vtkGetMacro(TargetNumberOfCells, vtkIdType);
  ///@}

  ///@{
  /**
   * Largest change of the interpolated scalar at any original point, in the scalar's unit;
   * negative (default -1) means no bound.
   */
  vtkSetMacro(MaximumScalarError, double);
  vtkGetMacro(MaximumScalarError, double);
  ///@}

  ///@{
  /**
   * Largest quadric distance of a moved boundary vertex to the original boundary planes around
   * it, as a fraction of the bounding-box diagonal; negative (default -1) means no bound.
   */
  vtkSetMacro(MaximumBoundaryError, double);
  vtkGetMacro(MaximumBoundaryError, double);
  ///@}

  ///@{
  /// Weight of the scalar change against the geometric error in the cost, >= 0. Default 1.
  vtkSetClampMacro(ScalarWeight, double, 0.0, 1e12);
  vtkGetMacro(ScalarWeight, double);
  ///@}

  ///@{
  /// Where the merged vertex goes (§4.2.2 uses the midpoint); default MIDPOINT.
  vtkSetClampMacro(VertexPlacement, int, MIDPOINT, OPTIMAL);
  vtkGetMacro(VertexPlacement, int);
  ///@}

  /// How the next edge to collapse is chosen (EdgeSelection).
  enum EdgeSelections
  {
    GREEDY = 0,         ///< every edge in a priority queue by cost: the exact greedy order
    MULTIPLE_CHOICE = 1 ///< best of a few random edges per step below a rising cost threshold
  };

  ///@{
  /**
   * Edge selection: GREEDY (default) takes the globally cheapest edge every time (a priority
   * queue, re-costed after every collapse); MULTIPLE_CHOICE (after Wu & Kobbelt 2002) draws
   * CandidatesPerStep random edges per step (from windows of consecutive cells, with a
   * generator seeded with RandomSeed) and collapses the cheapest valid one that is no dearer
   * than a cost threshold, which starts at 0 and rises as the cheap edges are used up. Every
   * validity test and bound is the same; the fast mode gives about 1.2-2.2 x the collapses per
   * second (1 M cells, 90 %, optimal placement: 1.9 x at 1.3 x the boundary error; see the
   * edge-collapse documentation), and the same seed always gives the same mesh.
   */
  vtkSetClampMacro(EdgeSelection, int, GREEDY, MULTIPLE_CHOICE);
  vtkGetMacro(EdgeSelection, int);
  /// MULTIPLE_CHOICE: random edges drawn per step, [1, 64]. Default 8.
  vtkSetClampMacro(CandidatesPerStep, int, 1, 64);
  vtkGetMacro(CandidatesPerStep, int);
  /// MULTIPLE_CHOICE: seed of the random generator, >= 0. Default 1.
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Convex-hull preservation (§4.2.2, Fig. 4.10): let real cells leave a hull vertex, adding imaginary cells to keep the hull (default on).
  vtkSetMacro(InsertHullCells, bool);
  vtkGetMacro(InsertHullCells, bool);
  vtkBooleanMacro(InsertHullCells, bool);
  ///@}

  ///@{
  /// The endless-loop guard of §4.2.2, "Preservation of the Convex Hull" (default on).
  vtkSetMacro(LoopGuard, bool);
  vtkGetMacro(LoopGuard, bool);
  vtkBooleanMacro(LoopGuard, bool);
  ///@}

  ///@{
  /// Type-based topology tests of §4.2.2 ("Incomplete / Complete Topology Preservation"):
  /// no new connections (default on), no disconnections (default on), no new face connections
  /// (default off).
  vtkSetMacro(NoNewConnections, bool);
  vtkGetMacro(NoNewConnections, bool);
  vtkBooleanMacro(NoNewConnections, bool);
  vtkSetMacro(NoDisconnections, bool);
  vtkGetMacro(NoDisconnections, bool);
  vtkBooleanMacro(NoDisconnections, bool);
  vtkSetMacro(NoNewFaceConnections, bool);
  vtkGetMacro(NoNewFaceConnections, bool);
  vtkBooleanMacro(NoNewFaceConnections, bool);
  ///@}

  ///@{
  /**
   * Boundary-side tests on the real boundary (an OpenMesh half-edge mesh): edges whose dihedral
   * angle exceeds FeatureAngle (degrees, default 60; 180 turns the test off) are kept — their
   * vertices only slide along them — and no real boundary face may turn by more than
   * FoldOverAngle (degrees, default 90; 180 off).
   */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  vtkSetClampMacro(FoldOverAngle, double, 1.0, 180.0);
  vtkGetMacro(FoldOverAngle, double);
  ///@}

  ///@{
  /**
   * No slivers: a collapse may not leave a changed cell whose volume is below
   * MinimumRelativeVolume times the cube of its longest edge (a regular tetrahedron has 0.118;
   * default 1e-6, which refuses only near-flat cells; 0 turns the test off; clamped to
   * [0, 0.1)).
   */
  vtkSetClampMacro(MinimumRelativeVolume, double, 0.0, 0.0999);
  vtkGetMacro(MinimumRelativeVolume, double);
  ///@}

  ///@{
  /// Keep the imaginary cells in the output (default on); off outputs the real cells only.
  vtkSetMacro(KeepImaginaryCells, bool);
  vtkGetMacro(KeepImaginaryCells, bool);
  vtkBooleanMacro(KeepImaginaryCells, bool);
  ///@}

  ///@{
  /// Results of the last execution.
  vtkGetMacro(NumberOfCollapses, vtkIdType);
  vtkGetMacro(NumberOfRealCells, vtkIdType);
  vtkGetMacro(MeasuredScalarError, double);
  ///@}

  /// The per-collapse statistics (output port 1).
  vtkTable* GetStepsOutput();

protected:
  gumEdgeCollapse();
  ~gumEdgeCollapse() override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  gumEdgeCollapse(const gumEdgeCollapse&) = delete;
  void operator=(const gumEdgeCollapse&) = delete;

  double TargetReduction = 0.5;
  vtkIdType TargetNumberOfCells = -1;
  double FeatureAngle = 60.0;
  double FoldOverAngle = 90.0;
  double MinimumRelativeVolume = 1e-6;
  double MaximumScalarError = -1.0;
  double MaximumBoundaryError = -1.0;
  double ScalarWeight = 1.0;
  int VertexPlacement = MIDPOINT;
  int EdgeSelection = GREEDY;
  int CandidatesPerStep = 8;
  int RandomSeed = 1;
  bool InsertHullCells = true;
  bool LoopGuard = true;
  bool NoNewConnections = true;
  bool NoDisconnections = true;
  bool NoNewFaceConnections = false;
  bool KeepImaginaryCells = true;

  vtkIdType NumberOfCollapses = 0;
  vtkIdType NumberOfRealCells = 0;
  double MeasuredScalarError = -1.0;
};

#endif
