// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file EdgeCollapse.h
 * @brief Edge-collapse simplification of a convexified tetrahedral mesh (Kraus 2003 §4.2).
 *
 * In a non-convex mesh an edge collapse can make cells intersect without inverting any of them;
 * in a convexified mesh (gum::Convexify) every such self-intersection inverts at least one
 * imaginary cell, so a local test suffices (§4.2.2, "Geometric Tests"). Each collapse of an
 * edge (a, b) removes the cells that contain both vertices, merges the vertices into one at the
 * placed position, and is accepted only when
 *  1. inversion (§4.2.2, "Geometric Tests"): every vertex neighbour of the edge, imaginary cells
 *     included, stays positively oriented (exact gum::Orient3D, sign only);
 *  2. local conformity: the new cells around the merged vertex tile exactly the region the old
 *     ones covered. Renaming a vertex keeps the boundary of the region as a chain, and positive
 *     cells with that boundary cover the region exactly once, so test 1 implies it: the result
 *     is a valid tetrahedralization of the same domain (no duplicate, overlapping or non-manifold
 *     cells), which Dey et al.'s link condition [16] guarantees combinatorially. An explicit
 *     check (same oriented boundary faces, inner faces shared by two cells) is available as a
 *     safeguard (verifyConformity);
 *  3. convex-hull preservation (§4.2.2, "Preservation of the Convex Hull"): a vertex on the
 *     convex hull never moves off it. An edge with one hull vertex h either collapses onto h
 *     (endpoint placement) or, as in the thesis (Fig. 4.10), its real cells move to the new
 *     vertex while h stays: new imaginary cells join the new vertex to every hull face around
 *     h. An edge with two hull vertices collapses only onto one of them, and only when every
 *     hull face around the other stays in its plane (exact), so flat hull patches and straight
 *     hull edges can be simplified and the hull is unchanged;
 *  4. the endless-loop guard (ibid.): no collapse when all edge neighbours are imaginary, a vertex
 *     is on the hull and all of that vertex's neighbours are imaginary;
 *     A changed cell must also keep a volume of at least minRelativeVolume times the cube of
 *     its longest edge (no slivers);
 *  5. optional type-based topology tests of the real / imaginary cells (§4.2.2, "Incomplete
 *     Topology Preservation" and "Complete Topology Preservation"): no new connection, no
 *     disconnection (no isolated edge neighbour), no new face connection (no actively isolated
 *     edge neighbour); a face without neighbour counts as "not of the same type" for the second
 *     and as "no neighbour" (so not actively isolating) for the third;
 *  6. boundary-side tests on the real boundary surface (the faces between real and imaginary
 *     cells or the outside), which is loaded into an OpenMesh half-edge mesh once at the start
 *     (gum::AnalyzeBoundarySurface): its feature edges (dihedral angle above
 *     featureAngleDegrees, and every non-manifold edge) are kept — a vertex on a feature line
 *     only slides along a feature edge onto its neighbour, a feature corner or a non-manifold
 *     point never moves, hull preservation never takes the real cells away from a feature
 *     vertex — and no real boundary face around the merged vertex may turn its normal by more
 *     than foldOverAngleDegrees (no fold-over). The hull is kept by test 3;
 *  7. optional error bounds: the interpolated scalar at every original point, evaluated in the
 *     simplified mesh, stays within maxScalarError of its original value (checked exactly for
 *     the points inside the changed region at every collapse), and the quadric distance of the
 *     moved real-boundary vertex to the original boundary planes stays within maxBoundaryError.
 *     The quadric distance (square root of the sum of squared distances to the planes of the
 *     original real boundary faces merged into the vertex) bounds the distance of the vertex to
 *     each of those planes; it is not a bound on the Hausdorff distance between the surfaces,
 *     which the benchmark measures separately. A bound of 0 allows only collapses that keep the
 *     real boundary in its planes (flat patches, straight feature lines).
 *
 * Order (EdgeSelection::Greedy, the default): a priority queue of edges by cost = geometric
 * error + scalarWeight x field error.
 * Geometric error: square root of the Garland-Heckbert quadric of the original real-boundary face
 * planes around the merged vertices (their distance sum), relative to the bounding-box diagonal.
 * Field error: the same for the hyperplanes (x, s(x)) of the original real cells' linear
 * functions, in coordinates divided by the diagonal and scalars divided by the scalar range
 * (Garland-Heckbert with the scalar as a fourth coordinate), so it grows with the deviation from
 * the original field accumulated by earlier collapses. Both quadrics add up as vertices merge.
 * An edge is collapsed at its cheapest valid placement; a valid placement dearer than the edge's
 * queue position goes back into the queue at its own cost. Placement: the edge midpoint (the
 * thesis's choice; §4.2.2 notes that other positions allow more collapses), an endpoint, the
 * cheapest valid of both endpoints and the midpoint, or
 * (Optimal) first the minimum of the summed quadrics (boundary planes / diagonal^2 + scalarWeight^2
 * x field hyperplanes, with the scalar interpolated linearly along the edge; a tiny pull to the
 * midpoint keeps empty quadrics well posed; discarded when farther than the edge's length from
 * the midpoint), then the other three. Hull vertices never move, whatever the placement.
 * EdgeSelection::MultipleChoice replaces the queue by random draws below a rising cost
 * threshold (see there): fewer instructions and cache misses per collapse, a different order
 * (so a different mesh and somewhat larger errors), the same tests.
 * The target is a number of real cells (targetCells) or a fraction of them (targetFraction);
 * the error bounds stop the simplification earlier when they are reached first.
 *
 * Point data of a moved vertex is an average of original points (midpoint: the mean of the two
 * merged vertices' averages; optimal: weighted by the projection of the new position onto the
 * edge); the result lists those weights, and `steps` records every collapse (real cells left,
 * cost, boundary error, the two vertices).
 */
#ifndef gum_EdgeCollapse_h
#define gum_EdgeCollapse_h

#include "gum/Status.h"
#include "gum/TetMesh.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace gum
{

enum class VertexPlacement
{
  Midpoint, ///< the edge's midpoint (thesis default)
  Endpoint, ///< one of the two vertices (the cheaper valid one): vertices keep their positions
  Best,     ///< the cheapest valid of midpoint and both endpoints
  Optimal   ///< the minimum of the edge's quadric (boundary planes + scalar field), else Best
};

/// How the next edge to collapse is chosen.
enum class EdgeSelection
{
  /// A priority queue of every edge by cost (exact greedy order; the default). Every collapse
  /// re-costs and re-queues the merged vertex's edges.
  Greedy,
  /// Multiple-choice selection (after Wu & Kobbelt 2002): each step draws candidatesPerStep
  /// random edges (random live cells of a window of 4096 consecutive cells, a random edge of
  /// each; a seeded generator, so a seed always gives the same mesh), costs them and collapses
  /// the cheapest valid one that is no dearer than a cost threshold. A window is left after 8
  /// steps in a row without a collapse; after a circuit over all windows that made at most 8
  /// collapses per window the threshold rises (from 0, to the cheapest edge drawn above it, by
  /// a factor 1.25 at least), so the collapses follow the greedy order in cost bands. No queue,
  /// no re-queueing, and successive collapses share the cache; every validity test and bound of
  /// the greedy mode applies unchanged. After a circuit without a collapse and with nothing
  /// dearer drawn the run finishes with greedy passes, so it stops only where no collapse
  /// passes any more, as the greedy mode does.
  MultipleChoice
};

/// Type-based topology tests of §4.2.4 (bit flags).
enum TopologyTest : unsigned
{
  NoNewConnections = 1u,    ///< thesis §4.2.2, "Incomplete Topology Preservation"
  NoDisconnections = 2u,    ///< ibid.
  NoNewFaceConnections = 4u ///< thesis §4.2.2, "Complete Topology Preservation"
};

struct EdgeCollapseOptions
{
  /// Stop when at most this fraction of the real cells is left, in (0, 1]. Default 0.5.
  double targetFraction = 0.5;
  /// Stop when at most this many real cells are left, >= 0; -1 (default): use targetFraction.
  /// With an error bound and a target of 0 the simplification runs until the bound stops it.
  Index targetCells = -1;
  /// Largest change of the interpolated scalar at any original point, in the scalar's unit,
  /// >= 0. Default: unbounded. Needs scalars.
  double maxScalarError = std::numeric_limits<double>::infinity();
  /// Largest quadric distance of a moved real-boundary vertex to the original boundary planes
  /// around it, relative to the bounding-box diagonal, >= 0. Default: unbounded.
  double maxBoundaryError = std::numeric_limits<double>::infinity();
  /// Weight of the scalar term of the cost against the geometric term, >= 0. Default 1.
  double scalarWeight = 1.0;
  VertexPlacement placement = VertexPlacement::Midpoint;
  /// Hull preservation for edges with one hull vertex off the hull vertex: insert imaginary
  /// cells (default).
  /// When false such edges may only collapse onto the hull vertex.
  bool insertHullCells = true;
  /// The endless-loop guard (default on).
  bool loopGuard = true;
  /// Bit set of TopologyTest; default NoNewConnections | NoDisconnections (keeps the real
  /// part's edge connectivity).
  unsigned topologyTests = NoNewConnections | NoDisconnections;
  /// Boundary-side tests on the real boundary surface (gum::AnalyzeBoundarySurface, OpenMesh):
  /// edges of the real boundary whose dihedral angle exceeds this (degrees, [0, 180]) are
  /// feature edges, as are non-manifold ones. A feature vertex only slides along a feature edge
  /// onto its neighbour; a corner (1 or 3+ feature edges) never moves. 180 turns it off.
  /// Default 60.
  double featureAngleDegrees = 60.0;
  /// No fold-over: no real boundary face around the merged vertex may turn its normal by more
  /// than this (degrees, (0, 180]); 180 turns it off. Default 90.
  double foldOverAngleDegrees = 90.0;
  /// No slivers: refuse a collapse that leaves a changed or new cell (real or imaginary) with a
  /// volume below this times the cube of its longest edge, >= 0 (a regular tetrahedron has
  /// 1 / (6 sqrt 2) = 0.118). The exact inversion test alone lets near-flat cells through
  /// (volumes of 1e-30 and less), in which floating-point barycentric coordinates, ray
  /// intersections and pre-integration lose all accuracy. Default 1e-6 (only slivers); 0 off.
  double minRelativeVolume = 1e-6;
  /// Also check combinatorially that each collapse re-tetrahedralizes its region (test 2 above).
  /// The renaming leaves the boundary of the region unchanged, so with test 1 this holds anyway;
  /// the check is a safeguard for debugging. Default off (it costs about a quarter of the time).
  bool verifyConformity = false;
  /// Edge selection (default Greedy: the exact priority-queue order).
  EdgeSelection selection = EdgeSelection::Greedy;
  /// MultipleChoice: random edges drawn per step, in [1, 64]. Default 8.
  int candidatesPerStep = 8;
  /// MultipleChoice: seed of the random generator (splitmix64; the same seed gives the same
  /// result on every platform). Default 1.
  std::uint64_t seed = 1;
};

struct EdgeCollapseStep
{
  Index realCells;      ///< real cells after this collapse
  double cost;          ///< cost of the collapsed edge
  double boundaryError; ///< its quadric distance to the original boundary (relative)
  Index kept;           ///< input point id of the vertex that stays (at its new position)
  Index removed;        ///< input point id of the other (hull preservation: the hull vertex)
};

struct EdgeCollapseResult
{
  std::vector<double> points;          ///< xyz of the output points
  std::vector<std::int64_t> tets;      ///< 4 output point ids per cell, positively oriented
  std::vector<std::uint8_t> imaginary; ///< per output cell: 1 imaginary, 0 real
  std::vector<double> scalars;         ///< per output point (when scalars were given)
  /// Output point k is the average of input points stencilIds[o[k] .. o[k+1]) with weights
  /// stencilWeights (summing to 1), o = stencilOffsets; an unmoved point has itself, weight 1.
  std::vector<Index> stencilOffsets;
  std::vector<Index> stencilIds;
  std::vector<double> stencilWeights;
  std::vector<EdgeCollapseStep> steps; ///< one entry per collapse, in order

  Index inputRealCells = 0;
  Index collapses = 0;
  Index hullCellsInserted = 0;  ///< imaginary cells added by hull preservation
  Index rejectedInversion = 0;  ///< inversion test
  Index rejectedConformity = 0; ///< not a valid local re-tetrahedralization
  Index rejectedHull = 0;       ///< hull edges whose collapse would bend the hull
  Index rejectedLoopGuard = 0;  ///< endless-loop guard
  Index rejectedTopology = 0;   ///< topology tests
  Index rejectedFeature = 0;    ///< would move a feature vertex off its feature line
  Index rejectedFoldOver = 0;   ///< a real boundary face would turn too far
  Index rejectedSliver = 0;     ///< a changed cell would be flatter than minRelativeVolume
  /// valid, but dearer than its queue position (greedy: re-queued at its cost) or than the
  /// next candidate drawn (multiple choice: passed over)
  Index requeued = 0;
  /// MultipleChoice: steps drawn, and the collapses they made (the rest: greedy finish)
  Index multipleChoiceSteps = 0;
  Index multipleChoiceCollapses = 0;
  Index thresholdRaises = 0;     ///< MultipleChoice: how often the cost threshold rose
  Index featureEdges = 0;        ///< feature edges of the input's real boundary
  Index boundaryFaces = 0;       ///< real boundary faces of the input
  std::string boundaryDefects;   ///< non-manifold places of the real boundary (empty: none)
  Index rejectedError = 0;       ///< error bounds
  double maxScalarError = 0.0;   ///< largest scalar change at an original point (tracked)
  double maxBoundaryError = 0.0; ///< largest accepted quadric distance (relative)
  /// Time of the three phases, wall clock and processor time of the calling thread (seconds):
  /// setup = validation (mesh, convexity), incidence lists, the OpenMesh boundary surface and
  /// the quadrics; loop = the simplification loop: filling the priority queue at the start of
  /// each pass, popping it, testing candidates, committing collapses and re-queueing their
  /// edges; output = assembling the result. Collapses per second are collapses / loop time.
  double setupSeconds = 0.0, setupCpuSeconds = 0.0;
  double loopSeconds = 0.0, loopCpuSeconds = 0.0;
  /// the part of the loop spent filling the queue with every edge at the start of a pass
  double queueSeconds = 0.0, queueCpuSeconds = 0.0;
  double outputSeconds = 0.0, outputCpuSeconds = 0.0;
  Index NumberOfPoints() const { return Index(this->points.size() / 3); }
  Index NumberOfCells() const { return Index(this->tets.size() / 4); }
  Index NumberOfRealCells() const;
};

/**
 * Simplifies a convexified mesh: `imaginary` has one flag per cell (null: all real), `scalars`
 * may be empty. The mesh must be convex, face-conforming and positively oriented (the output of
 * gum::Convexify); anything else is an Error ("convexify first"). `keepImaginary` false drops
 * the imaginary cells from the output (points used only by them too).
 */
Status SimplifyByEdgeCollapse(TetMesh& mesh, const std::uint8_t* imaginary,
  const ScalarView& scalars, const EdgeCollapseOptions& options, bool keepImaginary,
  EdgeCollapseResult& out, ProgressVisitor* progress = nullptr);

} // namespace gum

#endif
