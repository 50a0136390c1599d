// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RayWalker.h
 * @brief Walks a ray through a tetrahedral mesh cell by cell (face-neighbour traversal), also
 * through non-convex meshes, several components and cavities (thesis §2.8 question 1, §3.3).
 *
 * The walker is the geometric half of gum's reference renderer (gum::ReferenceRenderer) and the
 * correctness oracle of the visibility-sorting code: for one ray it returns, front to back, every
 * cell the ray passes through with positive length and the ray parameters where it enters and
 * leaves that cell.
 *
 * **Algorithm.** Thesis §3.3 walks from cell to cell through the exit face (the face with the
 * smallest plane intersection among the back faces) and stops at the boundary, which is only
 * correct for convex meshes. gum's walker keeps the cell-to-cell walk but
 *  1. decides *which* face the ray crosses with exact predicates instead of comparing plane
 *     intersections, so that neighbouring cells always agree (no skipped material, no cycles),
 *     and
 *  2. starts a walk at *every* boundary face through which the ray enters the mesh, found with a
 *     bounding-volume hierarchy (BVH) over the boundary faces. A ray that leaves a non-convex
 *     mesh and re-enters it, crosses several components or passes through a cavity thus gets one
 *     walk per entry.
 *
 * **Exact face crossings (conventions).** The ray is the line L through A = origin and
 * B = origin + k direction, B rounded to double and chosen outside the mesh's bounding box. The
 * side of L relative to a directed mesh edge p->q is the sign of Orient3D(A, B, p, q)
 * (= direction . ((p - A) x (q - A)), the permuted inner product of their Plücker coordinates),
 * computed exactly: in floating point with an error bound (which also covers the rounding of B),
 * and with gum::Orient3D where the bound cannot decide. L passes through the interior of a
 * triangle iff its three directed edges all have the same nonzero side; the common side says in
 * which direction. A zero
 * side (a ray through an edge or a vertex, or along the plane of a face) is resolved by
 * *simulation of simplicity*: A and B are perturbed symbolically, A by (e, e^2, e^4), B by
 * (e^8, e^16, e^32) along the axes, and the sign of the first nonzero coefficient of the
 * perturbed determinant is used (its coefficients are exact Orient2D signs and coordinate
 * differences). The perturbed line is a real line that avoids every edge; every decision of the
 * walker is exact for that line, and each edge's side is computed from the edge's two global
 * point ids only, so two cells sharing a face always agree whether the ray crosses it. Since A's
 * perturbation dominates, the perturbed line pivots about B, outside the mesh: it never crosses
 * a face seen exactly edge-on.
 *
 * Consequences: every cell whose interior the true ray meets is visited (interior crossing is
 * stable under perturbation), each cell at most once per walk in a conforming mesh of positive
 * cells, and a walk can only end at a boundary (or non-manifold) face. Cells the true ray only
 * touches (an edge, a vertex, a face seen edge-on) may be visited with zero length; they are not
 * reported.
 *
 * **Ray parameters.** tIn and tOut are the parameters t of origin + t direction (lengths when
 * direction is a unit vector). The crossing point of a face is computed in floating point from
 * the barycentric weights the Plücker products give, so a crossing's t is a convex combination
 * of the face vertices' depths (bounded even for faces seen almost edge-on), and t never
 * decreases along a walk. Segments are clipped to [tMin, tMax]; the part of the line before
 * tMin is walked (not reported) when the ray starts inside the mesh.
 *
 * **Degenerate input.** Cell orientations come from gum::Orient3D: inverted cells are walked
 * with their faces' outward directions reversed, flat cells with their combinatorial
 * orientation (a line crosses as many of their faces inwards as outwards, so a walk passes
 * through them with zero length). Faces with a repeated or coincident vertex are never crossed.
 * Non-manifold faces (shared by three or more cells, a_{t,i} = NoNeighbor, f_{t,i} = -2) are
 * treated as boundary faces of each of their cells: they end walks and start new ones. Walks
 * that find no exit face (only possible in inconsistent meshes: folded cells, overlapping
 * components) end there; walks are bounded by the number of cells; both are counted in
 * WalkStatistics and the ray goes on with its next boundary entry, so the walker always
 * terminates. Segments of overlapping walks are merged in order of tIn.
 *
 * Thread safety: after Prepare, Walk is const and may run concurrently on many threads.
 *
 * @sa gum::ReferenceRenderer, gum::TetMesh (face convention), gum::Orient3D
 */
#ifndef gum_RayWalker_h
#define gum_RayWalker_h

#include "gum/Status.h"
#include "gum/TetMesh.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace gum
{

/// One cell met by a ray: the ray is inside cell `cell` for t in [tIn, tOut], tOut > tIn.
struct RaySegment
{
  Index cell;  ///< cell id
  double tIn;  ///< ray parameter where the ray enters the cell (or tMin)
  double tOut; ///< ray parameter where the ray leaves the cell (or tMax)
};

/// Counters of one or many walks (summed over rays by the renderer).
struct WalkStatistics
{
  std::int64_t entries = 0;   ///< boundary faces through which rays entered the mesh
  std::int64_t steps = 0;     ///< cells visited (including zero-length visits)
  std::int64_t stuck = 0;     ///< walks that found no exit face (inconsistent meshes)
  std::int64_t truncated = 0; ///< walks stopped by the step bound
  void Add(const WalkStatistics& o)
  {
    this->entries += o.entries;
    this->steps += o.steps;
    this->stuck += o.stuck;
    this->truncated += o.truncated;
  }
};

class RayWalker
{
public:
  /**
   * @param mesh the mesh to walk; it must outlive the walker. If it has no face adjacency yet,
   * Prepare builds one in a private copy of the views (the caller's mesh is not modified).
   */
  explicit RayWalker(const TetMesh& mesh);
  RayWalker(const RayWalker&) = delete;
  RayWalker& operator=(const RayWalker&) = delete;

  /**
   * Builds what Walk needs: face adjacency (unless the mesh has it), exact cell orientations and
   * a BVH over the boundary and non-manifold faces. O(n log n) in the boundary faces, O(n) in
   * the cells. Errors: point ids out of range, non-finite coordinates. Warning: non-manifold
   * faces, inverted or flat cells (walked as documented above).
   */
  Status Prepare(ProgressVisitor* progress = nullptr);
  bool IsPrepared() const { return this->Prepared; }

  /**
   * The cells the ray origin + t direction passes through with positive length, for t in
   * [tMin, tMax], front to back (sorted by tIn). `segments` is cleared first. A zero direction
   * or a NaN input gives no segments. Must be called after a successful Prepare.
   * @param statistics optional counters, added to.
   */
  void Walk(const glm::dvec3& origin, const glm::dvec3& direction, double tMin, double tMax,
    std::vector<RaySegment>& segments, WalkStatistics* statistics = nullptr) const;

  /// The mesh walked (the caller's, or the private copy with adjacency).
  const TetMesh& Mesh() const { return *this->Walked; }

  /// Number of faces in the BVH (boundary faces plus non-manifold face copies).
  Index NumberOfBoundaryFaces() const { return Index(this->Faces.size()); }

  /// Bytes held by the walker (BVH, orientations, private adjacency if any).
  std::size_t MemoryInBytes() const;

  /// The exact, perturbed side of the line (a, b) relative to the directed segment p -> q:
  /// +1 or -1, or 0 only when p == q. Exposed for tests.
  static int PerturbedSide(
    const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& p, const glm::dvec3& q);

private:
  struct Node
  {
    glm::dvec3 lo, hi;
    std::int32_t first; ///< leaves: first face; inner: left child (the right one is first + 1)
    std::int32_t count; ///< leaves: number of faces (> 0); inner: 0
  };
  struct Crossing
  {
    double t;
    Index cell;
    int face;
  };
  struct RayContext; // per-ray line data, defined in the .cxx
  struct CellSides;  // the sides of one cell's edges, defined in the .cxx

  void CollectEntries(const RayContext& ray, double tMax, std::vector<Crossing>& entries) const;
  /// Side of the line relative to the directed edge between global points p -> q.
  int EdgeSide(const RayContext& ray, Index p, Index q) const;
  /// +1: the line leaves `cell` through `face`, -1: enters it, 0: does not cross it.
  int FaceCrossing(const RayContext& ray, Index cell, int face) const;
  int LocalSide(
    const RayContext& ray, CellSides& cell, const CellSides* previous, int j, int k) const;
  /// The face other than `in` through which the line leaves cell t, or -1.
  int ExitFace(
    const RayContext& ray, Index t, int in, CellSides& cell, const CellSides* previous) const;
  double CrossingParameter(const RayContext& ray, Index cell, int face) const;
  int OutwardSign(Index cell, int face) const;

  const TetMesh& Input;
  TetMesh Own;
  const TetMesh* Walked;
  bool Prepared = false;
  std::vector<std::int8_t> Orientation;
  std::vector<FaceRef> Faces;
  std::vector<Node> Nodes;
  glm::dvec3 BoundsLo{ 0.0 }, BoundsHi{ 0.0 };
  double Diagonal = 0.0;
};

} // namespace gum

#endif
