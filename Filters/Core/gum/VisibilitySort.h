// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file VisibilitySort.h
 * @brief Visibility (depth) ordering of the cells of a tetrahedral mesh for cell projection:
 * MPVO (BFS and DFS), MPVOC, MPVONC, MPVONCC and a centroid-depth baseline (thesis §4.3.1-§4.3.3;
 * Williams 1992 [80]; Kraus & Ertl 2001 [31]).
 *
 * A back-to-front order lists cell b before cell a whenever a obstructs b. The sorter works in
 * the three phases of Williams' MPVO:
 *
 *  - **Phase I** (per mesh, cached): face adjacency (gum::TetMesh::BuildAdjacency), the exact
 *    orientation of every cell, and - only when asked for - the mesh's convexity.
 *  - **Phase II** (per view, parallel; every cell classifies its own four faces and writes
 *    only its own slots, so a shared face is tested from both sides - exactly, so both agree):
 *    for every face shared by cells a and b the *behind relation*: a is behind b when the eye
 *    lies on b's side of the face's plane (perspective),
 *    or when the view direction points from b into a (orthographic). The sign is exact: a
 *    floating-point determinant with Shewchuk's static error bound, and an exact fallback
 *    (gum::Orient3D, or exact rational arithmetic for a direction) when the bound cannot decide.
 *    On CPUs with AVX2 (detected at run time) a cell's four faces are filtered in the four lanes
 *    of one vector, with exactly the scalar filter's operations (bit-identical decisions).
 *    A face seen exactly edge-on gives no constraint (no ray crosses it); so does a face whose
 *    plane makes an angle below `edgeOnTolerance` with the view ray, when that tolerance is set.
 *    Boundary faces are classified as front- or back-facing by the same test.
 *  - **Phase III** (per view): a topological sort of the "behind graph". MPVO-BFS (Kahn's
 *    algorithm from the cells with nothing behind them), MPVO-DFS (post-order of a depth-first
 *    search over the reversed graph from the unobstructed cells), MPVOC (Tarjan's strongly
 *    connected components, Sedgewick's variant as in the thesis: every visibility cycle is
 *    emitted as one cluster, back to front with the rest). Without a cycle every component is
 *    one cell and Tarjan's order is the depth-first post-order, so MPVOC / MPVONCC run the
 *    cheaper depth-first search and switch to Tarjan's search (from scratch) only when a cycle
 *    shows up. All searches are iterative (explicit stacks): no recursion depth limit, O(n)
 *    time and memory. MPVONC / MPVONCC replace the root
 *    list by the cells with a front-facing boundary face, farthest centroid first (Williams'
 *    heuristic for non-convex meshes, inexact by design).
 *
 * **Occlusion constraints** (gum's extension, in the spirit of XMPVO [62]): on a non-convex
 * mesh two cells can overlap on screen without a path of shared faces between them - in the
 * gap between two parts of the mesh, or between disconnected pieces (Williams' three-tetrahedron
 * cycle is three disjoint cells). With `occlusion` on, every back-facing boundary face is
 * tested against every front-facing boundary face of another cell whose projection overlaps it
 * (screen-space bins, exact 2D clipping), and the cell whose face is nearer inside the overlap
 * is ordered in front. These are exactly the relations a ray needs when it leaves the mesh and
 * enters it again, so MPVO / MPVOC become exact on non-convex meshes too (cycles through such
 * gaps are found as clusters). `Auto` (the default) turns them on for MPVO-BFS, MPVO-DFS and
 * MPVOC when the mesh is not convex, and leaves MPVONC / MPVONCC as the thesis defines them.
 *
 * **Convexified meshes** (thesis §4.1, §4.3.3): a per-cell `imaginary` flag marks the cells
 * that fill the cavities; they are sorted like all others and never emitted. A per-cell
 * `visible` mask (zero = fully transparent under the current transfer function, see
 * ComputeVisibleCells) drops cells from the output in the same way: the order of the rest is
 * a sub-sequence of a valid order, hence valid.
 *
 * **Cache**: the sorter keeps phase I for a mesh (keyed on the caller's mesh version) and the
 * last order (keyed on the mesh version, the flags version, the options and the *viewpoint*:
 * the eye position for perspective, the view direction for orthographic; rotating the camera
 * about its eye, zooming or changing the view angle does not change the order). A Sort() that
 * finds the key unchanged returns at once (statistics.reused = true).
 *
 * **Memory** (MemoryInBytes; O(n)): 1 B exact orientation + 1 B "plain cell" flag (phase I) +
 * 4 B face sides + 16 B behind record (the up to four neighbours behind the cell) + 1 B search
 * state + 8 B output = 31 B per tet; the search path adds at most 12 B per tet (a path through
 * every cell; usually far less); a cycle (Tarjan's search) adds 4 B per tet of search numbers
 * and at most 16 B per tet of stacks, MPVO-BFS 4 B per tet of counts and its queue; all are kept
 * across sorts (no per-sort allocation once grown; ReleaseWorkMemory frees them); occlusion
 * constraints add 8 B per tet of list offsets and 16 B per constraint; the centroid sort needs
 * 25 B per tet. All of it is on top of the mesh's adjacency (36 B per tet, owned by
 * gum::TetMesh).
 *
 * @sa gum::SortOracle (Filters/Core/Testing/SortOracle.h, test support, not shipped) counts the
 * pixels whose order a sort gets wrong.
 */
#ifndef gum_VisibilitySort_h
#define gum_VisibilitySort_h

#include "gum/Camera.h"
#include "gum/Status.h"
#include "gum/TetMesh.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gum
{

/// The phase-III algorithm (thesis §4.3.1-§4.3.3).
enum class SortMethod : int
{
  MpvoBfs = 0, ///< MPVO, Kahn's breadth-first topological sort (convex, acyclic meshes)
  MpvoDfs = 1, ///< MPVO, depth-first post-order of the reversed graph
  Mpvoc = 2,   ///< MPVOC: Tarjan's SCCs, cycles emitted as clusters (convex meshes) - default
  Mpvonc = 3,  ///< MPVONC: DFS from the front-facing boundary cells, farthest first
  Mpvoncc = 4, ///< MPVONCC: MPVONC's roots with MPVOC's Tarjan search
  Centroid = 5 ///< baseline: cell centroids sorted by depth along the view direction, like
               ///< vtkCellCenterDepthSort (approximate; no graph, no cycles)
};

/// Printable name of a method ("MPVO-BFS", "MPVO-DFS", "MPVOC", "MPVONC", "MPVONCC", "Centroid").
const char* SortMethodName(SortMethod method);

/// Whether occlusion constraints between boundary faces of different cells are added.
enum class OcclusionConstraints : int
{
  Auto = 0, ///< on for MPVO-BFS / MPVO-DFS / MPVOC when the mesh is not convex, otherwise off
  Off = 1,  ///< never (the thesis's algorithms as published)
  On = 2    ///< always (any graph method, MPVONC / MPVONCC included)
};

struct VisibilitySortOptions
{
  SortMethod method = SortMethod::Mpvoc;
  OcclusionConstraints occlusion = OcclusionConstraints::Auto;
  /**
   * Faces whose plane makes an angle with the view ray whose sine is at or below this value give
   * no constraint. Unit: sine of the angle (dimensionless). Default 0: only faces seen *exactly*
   * edge-on (exact predicate) are dropped. Range [0, 0.01]. A positive value removes
   * near-degenerate constraints (it can only break cycles, never add them) at the price of
   * possibly wrong order for rays grazing those faces.
   */
  double edgeOnTolerance = 0.0;
  /// Run phase II and the occlusion tests on gum::NumberOfThreads() threads. Default true.
  bool parallel = true;
  /// Emit front to back instead of back to front. Default false.
  bool frontToBack = false;
};

/// Per-cell flags given by the caller (arrays of NumberOfCells() entries, or null).
struct VisibilitySortCells
{
  /// Nonzero: the cell is imaginary (fills a cavity of a convexified mesh): sorted, not emitted.
  const std::uint8_t* imaginary = nullptr;
  /// Zero: the cell is invisible (e.g. fully transparent): sorted, not emitted. Null: all visible.
  const std::uint8_t* visible = nullptr;
  /// Bump whenever the contents of either array change (part of the cache key).
  std::uint64_t version = 0;
};

/// What one sort did (thesis Tables 4.1 / 4.2 report phase II and phase III times).
struct VisibilitySortStatistics
{
  SortMethod method = SortMethod::Mpvoc;
  Index cells = 0;               ///< cells in the mesh
  Index emittedCells = 0;        ///< cells in the output (not imaginary, visible)
  Index components = 0;          ///< face-connected components of the mesh (phase I)
  Index sharedFaces = 0;         ///< faces shared by two cells
  Index edgeOnFaces = 0;         ///< shared faces seen edge-on (exactly or within the tolerance)
  Index degenerateFaces = 0;     ///< shared faces next to a flat or non-finite cell (no constraint)
  Index exactFallbacks = 0;      ///< sign tests the floating-point filter left to exact arithmetic
  Index frontBoundaryFaces = 0;  ///< boundary faces facing the viewer
  Index occlusionPairs = 0;      ///< overlapping boundary-face pairs tested
  Index occlusionEdges = 0;      ///< constraints added by them
  Index occlusionTies = 0;       ///< overlapping pairs at equal depth (touching or coplanar faces)
  Index roots = 0;               ///< search roots from the method's root list
  Index unreachedCells = 0;      ///< cells not reached from those roots (searched from extra roots)
  Index cycles = 0;              ///< visibility cycles (SCCs of >1 cell; MPVOC / MPVONCC)
  Index cellsInCycles = 0;       ///< cells in those cycles
  Index largestCycle = 0;        ///< cells in the largest one
  std::vector<Index> cycleSizes; ///< size of every cycle, in output order
  Index backEdges = 0;           ///< MPVO-DFS / MPVONC: edges closing a cycle (order inexact there)
  Index forcedCells = 0;         ///< MPVO-BFS: cells emitted to break a stall (cycle)
  bool occlusionUsed = false;    ///< occlusion constraints were computed for this sort
  bool reused = false;           ///< the cached order was returned: no phase II / III ran
  double phase1Seconds = 0.0;    ///< phase I (0 when cached)
  double phase2Seconds = 0.0;    ///< behind relations
  double occlusionSeconds = 0.0; ///< occlusion constraints
  double phase3Seconds = 0.0;    ///< topological sort (or the centroid sort)
  double totalSeconds = 0.0;     ///< the whole Sort() call
  std::size_t memoryBytes = 0;   ///< bytes held by the sorter after the sort (not the mesh)
};

/// A contiguous run of the output that forms one visibility cycle (cyclic cluster, §4.4).
struct SortCluster
{
  Index begin = 0; ///< position of its first cell in `order`
  Index size = 0;  ///< number of emitted cells (>= 2)
};

struct VisibilitySortResult
{
  /// Emitted cell ids, back to front (front to back with options.frontToBack).
  std::vector<Index> order;
  /// Cyclic clusters as ranges of `order`, in output order; cells outside them are single.
  std::vector<SortCluster> clusters;
  VisibilitySortStatistics statistics;
};

/**
 * The sorter: phase I cached per mesh, the last order cached per viewpoint.
 *
 *     gum::VisibilitySorter sorter;
 *     sorter.SetMesh(&mesh, meshVersion);
 *     gum::Status st = sorter.Sort(camera);
 *     const std::vector<gum::Index>& backToFront = sorter.Result().order;
 */
class VisibilitySorter
{
public:
  VisibilitySorter();
  ~VisibilitySorter();
  VisibilitySorter(const VisibilitySorter&) = delete;
  VisibilitySorter& operator=(const VisibilitySorter&) = delete;

  /**
   * The mesh to sort (not owned; it must outlive the sorter or the next SetMesh). The sorter
   * builds the mesh's adjacency if it is missing. `version` identifies the mesh's contents: a
   * different pointer or version discards phase I and the cached order.
   */
  void SetMesh(TetMesh* mesh, std::uint64_t version = 0);
  void SetOptions(const VisibilitySortOptions& options);
  const VisibilitySortOptions& GetOptions() const { return this->Options; }
  /// Imaginary / visible flags (the arrays must stay valid until the next SetCells).
  void SetCells(const VisibilitySortCells& cells);

  /// Phase I now (Sort runs it when needed). Errors: no mesh, bad point ids, too many cells.
  Status Prepare(ProgressVisitor* progress = nullptr);

  /**
   * Sorts for `camera` (position, focal point, parallel; view up, angles and image size do not
   * matter). Returns Ok, a Warning (valid order, see the message: edge-on faces, degenerate
   * cells, cycles, non-manifold faces), Error (no mesh, non-finite camera) or Aborted.
   */
  Status Sort(const Camera& camera, ProgressVisitor* progress = nullptr);

  /// The last result (valid after a Sort that returned Ok or Warning).
  const VisibilitySortResult& Result() const { return this->LastResult; }
  /// The status of the last Sort (returned again when the cached order is reused).
  const Status& LastStatus() const { return this->LastSortStatus; }
  /**
   * Of the last Sort's warnings, those that mean a picture composited in its order is or may
   * be wrong (Ok when none): flat, non-finite or non-manifold cells and faces, faces edge-on
   * only within a tolerance > 0, back edges (MPVO-DFS, MPVONC), forced cells (MPVO-BFS),
   * components without occlusion constraints, occlusion ties, and visibility cycles unless
   * `clustersComposited` (the caller composites the clusters, thesis §4.4 Eq. 4.1). Not: faces
   * exactly edge-on (their cells' projections only touch, so their order changes no pixel),
   * components ordered by occlusion constraints (exact). Those stay in Result().statistics and
   * in LastStatus().
   */
  Status PictureWarnings(bool clustersComposited) const;

  /// Forgets the cached order (phase I is kept).
  void InvalidateOrder() { this->OrderValid = false; }
  /// Frees the per-view work tables (the next Sort rebuilds them); keeps phase I and Result().
  void ReleaseWorkMemory();
  /// Bytes held by the sorter's own tables (not the mesh's).
  std::size_t MemoryInBytes() const;
  /// Whether the mesh counts as convex (computed on demand, cached with phase I).
  bool MeshIsConvex();

private:
  struct Internal;
  Internal* Impl;
  TetMesh* Mesh = nullptr;
  std::uint64_t MeshVersion = 0;
  VisibilitySortOptions Options;
  VisibilitySortCells Cells;
  bool Prepared = false;
  bool OrderValid = false;
  VisibilitySortResult LastResult;
  Status LastSortStatus;
};

/// One-shot convenience: a temporary sorter (phase I included in the statistics).
Status SortCells(TetMesh& mesh, const Camera& camera, const VisibilitySortOptions& options,
  VisibilitySortResult& out, const VisibilitySortCells& cells = VisibilitySortCells(),
  ProgressVisitor* progress = nullptr);

/**
 * Per-cell visibility for a piecewise-linear opacity transfer function: a cell is invisible (0)
 * when the opacity is zero over the whole range [min, max] of its four vertex scalars, i.e. the
 * cell adds nothing to any pixel. `opacityNodes` holds (scalar, opacity) pairs sorted by scalar;
 * outside the first / last node the opacity is constant (VTK's vtkPiecewiseFunction with
 * clamping on). Cells with a NaN vertex scalar stay visible. Errors: wrong scalar count,
 * unsorted nodes.
 */
Status ComputeVisibleCells(const TetMesh& mesh, const ScalarView& scalars,
  const std::vector<double>& opacityNodes, std::vector<std::uint8_t>& visible,
  Index* invisibleCount = nullptr);

namespace detail
{
/**
 * Testing hook: allow (true, the default) or forbid phase II's vector kernel (AVX2, chosen at
 * run time where the CPU has it; elsewhere the scalar kernel always runs). Both kernels give
 * bit-identical side codes and statistics. Returns the previous setting. Not thread-safe with
 * respect to sorts running at the same time.
 */
bool SetVectorPhaseTwo(bool allowed);
/// Whether phase II uses the vector kernel now (the CPU has AVX2 and it is allowed).
bool VectorPhaseTwoActive();
} // namespace detail

} // namespace gum

#endif
