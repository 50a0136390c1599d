// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Convexify.h
 * @brief Convexification of a non-convex tetrahedral mesh (Williams; Kraus 2003 §4.1): the
 * space between the convex hull and the mesh boundary, and every internal void, is filled with
 * *imaginary* tetrahedra, so that the mesh together with them is a convex, face-conforming
 * tetrahedralization of the convex hull of its points.
 *
 * Method (the "whole hull" variant):
 *  1. checks: point ids, finite coordinates, no inverted or degenerate cells, no face shared by
 *     more than two cells, no folded (self-overlapping) face, no two boundary points at the same
 *     position. A mesh that is already convex (gum::ComputeMeshProperties) is returned with no
 *     imaginary cell and TetGen is not called;
 *     The boundary triangles are loaded into an OpenMesh half-edge mesh
 *     (gum::AnalyzeBoundarySurface): it must be closed and consistently oriented; edges and points
 *     where parts of the mesh touch (non-manifold places) are counted and reported as a warning;
 *  2. the exact convex hull of the boundary points (gum::ComputeConvexHull, CGAL), used to
 *     check the result (the interior points of a valid mesh lie inside it);
 *  3. TetGen 1.5 tetrahedralizes the convex hull of the boundary points with every boundary
 *     triangle of the mesh as a constraint facet (switches `-pYcMJzQ`: PLC, keep the input
 *     surface mesh unsplit, keep the convex hull, no merging of coplanar facets or close points,
 *     no jettisoned points, zero-based, quiet). Because no boundary triangle is split, every
 *     TetGen cell lies either inside the real mesh or outside it. The interior points of the
 *     mesh are not passed to TetGen;
 *  4. every TetGen cell is classified: cells that share a face with a boundary triangle are
 *     inside when they lie on the same side of it as the real cell (exact orientation), and
 *     the label spreads over faces that are not boundary triangles. The inside cells are
 *     dropped (the real cells are kept unchanged); the outside cells are the imaginary cells;
 *  5. validation (optional): all cells positively oriented, every interior face shared by
 *     exactly two cells, one component whose boundary is one closed, locally convex surface
 *     (hence convex), every point inside the hull and the volume equal to the hull's.
 *
 * TetGen runs in a forked child process (POSIX) under an address-space limit and a wall-clock
 * limit (and a CPU-time limit), so a run-away or crashing TetGen never takes the caller with it;
 * its error codes and exceptions are turned into a Status (gum::RunTetGen, gum/TetGenRunner.h). On failure the boundary surfaces are
 * tried one by one, then the pairs of surfaces whose bounding boxes touch, to report which
 * region fails, and TetGen's self-intersection check (-d) is run on that region to say whether
 * (and near where) its boundary triangles intersect.
 *
 * **New points.** TetGen may add Steiner points strictly inside a gap (never on a boundary
 * triangle of the mesh) when a region cannot be tetrahedralized without them (e.g. Schönhardt
 * polyhedra). Their point data is defined by inverse-distance weighting (power 2) of the original
 * points connected to them by an edge of an imaginary cell; a Steiner point whose neighbours are
 * all Steiner points takes the weights of its neighbours, composed (so every new point is a
 * convex combination of original points). The weights are returned, the caller applies them to
 * every point array.
 *
 * Complexity: TetGen's work is that of a constrained Delaunay tetrahedralization of the
 * boundary points (in practice about O(b log b) for b boundary points), the checks and the
 * validation are O(n) in the number of cells (plus sorting). Measured: 1 M tets in 3-8 s on one
 * core (Documentation/algorithms/convexification.md).
 *
 * Thread safety: reentrant (no global state); the forked child inherits only the calling
 * thread.
 */
#ifndef gum_Convexify_h
#define gum_Convexify_h

#include "gum/Status.h"
#include "gum/TetMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace gum
{

struct ConvexifyOptions
{
  /// Wall-clock limit of one TetGen run, in seconds, > 0. Default 300. TetGen is killed when it
  /// runs longer and the call returns an Error naming the region it was working on.
  double timeLimitSeconds = 300.0;
  /// Memory TetGen may allocate, in MiB, >= 1 (address space of its child process beyond what the
  /// caller maps already). Default 8192. TetGen then runs out of memory (an Error) instead of
  /// exhausting the machine.
  double memoryLimitMiB = 8192.0;
  /// Run TetGen in a forked child process with the limits above (default, POSIX only). When
  /// false (or where fork is unavailable) TetGen runs in the calling process: faster for tiny
  /// meshes, but without the time and memory bounds.
  bool isolate = true;
  /// Largest number of Steiner points the imaginary cells may use (points TetGen adds strictly
  /// inside the gaps); -1 (default) means no limit, 0 forbids them: a gap that cannot be
  /// tetrahedralized without one (a Schönhardt polyhedron) then fails with an Error.
  Index maxSteinerPoints = -1;
  /// Check the result (convex, conforming, equal to the hull). Default true; O(n) plus the cost
  /// of gum::ComputeMeshProperties on the convexified mesh.
  bool validate = true;
  /// When the input is non-convex, try each boundary surface alone after a failed TetGen run to
  /// report which one fails (costs up to one more TetGen run per surface, each bounded by the
  /// limits above). Default true.
  bool localizeFailures = true;
};

struct ConvexifyResult
{
  Index numberOfInputPoints = 0; ///< the output's first points are the input points, unchanged
  Index numberOfRealCells = 0;   ///< the output's first cells are the input cells, unchanged
  /// Points added by TetGen inside the gaps (xyz interleaved), output ids numberOfInputPoints...
  std::vector<double> newPoints;
  /// Interpolation stencil of new point k: input point ids newPointIds[o[k] .. o[k+1]) with
  /// weights newPointWeights[...] (summing to 1), o = newPointOffsets (size: new points + 1).
  std::vector<Index> newPointOffsets{ 0 };
  std::vector<Index> newPointIds;
  std::vector<double> newPointWeights;
  /// 4 output point ids per imaginary cell, positively oriented (gum::Orient3D > 0).
  std::vector<Index> imaginaryTets;

  bool alreadyConvex = false;      ///< the input was convex: no imaginary cell, TetGen not run
  Index numberOfBoundaryFaces = 0; ///< boundary triangles of the input (TetGen constraints)
  Index numberOfBoundaryPoints = 0;
  Index numberOfBoundarySurfaces = 0; ///< edge-connected components of the input boundary
  /// Places where the boundary is not a 2-manifold (gum::AnalyzeBoundarySurface, OpenMesh):
  /// edges with more than two boundary faces, points with more than one fan of them.
  Index numberOfNonManifoldBoundaryEdges = 0;
  Index numberOfNonManifoldBoundaryVertices = 0;
  Index numberOfHullVertices = 0;
  Index numberOfHullTriangles = 0;
  Index numberOfGapRegions = 0;  ///< face-connected groups of imaginary cells (pockets, voids)
  Index numberOfTetGenCells = 0; ///< cells TetGen produced (inside and outside the mesh)
  double realVolume = 0.0;       ///< sum of the input cells' volumes
  double imaginaryVolume = 0.0;  ///< sum of the imaginary cells' volumes
  double hullVolume = 0.0;       ///< volume of the exact convex hull
  double tetgenSeconds = 0.0;    ///< wall-clock time of the TetGen run(s)
  bool validated = false;        ///< the validation ran and passed

  Index NumberOfNewPoints() const { return Index(this->newPoints.size() / 3); }
  Index NumberOfImaginaryCells() const { return Index(this->imaginaryTets.size() / 4); }
};

/**
 * Convexifies `mesh` (its views; derived tables are built as needed). On an Error or Aborted
 * status `out` holds no imaginary cell, so the caller can pass the input on unchanged; the
 * message says what was wrong with the input or which region TetGen failed on. A Warning (e.g.
 * a boundary that is not a 2-manifold: surfaces touching at an edge or a point) comes with a
 * valid result.
 */
Status Convexify(TetMesh& mesh, const ConvexifyOptions& options, ConvexifyResult& out,
  ProgressVisitor* progress = nullptr);

/// An owning convexified mesh (see AssembleConvexified).
struct ConvexifiedMesh
{
  std::vector<double> points;          ///< input points, then the new points
  std::vector<std::int64_t> tets;      ///< input cells, then the imaginary cells
  std::vector<std::uint8_t> imaginary; ///< per cell: 1 imaginary, 0 real
  std::vector<double> scalars;         ///< when scalars were given: input values + interpolated
  Index NumberOfPoints() const { return Index(this->points.size() / 3); }
  Index NumberOfCells() const { return Index(this->tets.size() / 4); }
  TetMesh View() const
  {
    return TetMesh(PointView(this->points.data(), this->NumberOfPoints()),
      TetView(this->tets.data(), this->NumberOfCells()));
  }
};

/// The input mesh and a result combined into one mesh (scalars optional, may be empty).
void AssembleConvexified(const TetMesh& mesh, const ScalarView& scalars,
  const ConvexifyResult& result, ConvexifiedMesh& out);

} // namespace gum

#endif
