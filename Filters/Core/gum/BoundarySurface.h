// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BoundarySurface.h
 * @brief The boundary surface of a tetrahedral mesh as a half-edge mesh (OpenMesh 9): checks of
 * manifoldness and orientation, connected surfaces, and feature edges (thesis §4.1-4.2;
 * issue 6, item 3).
 *
 * The input is a list of oriented triangles (point ids; outward orientation, as the boundary
 * faces of positively oriented cells have). The triangles are loaded into an OpenMesh triangle
 * mesh; places where the surface is not a closed, consistently oriented 2-manifold are found
 * first and *split* so that OpenMesh can hold them:
 *  - an edge used by more than two triangles (parts touching along an edge) is non-manifold;
 *  - an edge used by two triangles in the same direction is misoriented (an inverted cell or a
 *    folded surface);
 *  - an edge used by one triangle is open (the surface has a hole; never the case for the
 *    boundary of a conforming tetrahedral mesh, but possible for a part of it);
 *  - a vertex whose triangles form more than one fan (around manifold edges) is non-manifold
 *    (parts touching at a point).
 * Each fan of triangles around a point becomes one half-edge vertex, so the half-edge mesh is
 * manifold with open borders at the places above, and the counts say where the input was not.
 *
 * Feature edges: manifold edges whose dihedral angle (angle between the two triangles' normals)
 * exceeds a threshold, plus every non-manifold, misoriented or open edge. Edge-collapse
 * simplification keeps them (gum::SimplifyByEdgeCollapse).
 *
 * Complexity O(b log b) for b triangles (sorting of edges), plus OpenMesh's O(b) construction.
 * OpenMesh is used in this translation unit only; nothing of it appears in the header.
 */
#ifndef gum_BoundarySurface_h
#define gum_BoundarySurface_h

#include "gum/Status.h"
#include "gum/TetMesh.h"

#include <array>
#include <vector>

namespace gum
{

struct BoundarySurfaceOptions
{
  /// Dihedral angle, in degrees in [0, 180], above which a manifold edge is a feature edge.
  /// Default 180: no manifold edge is a feature (only non-manifold, misoriented and open ones).
  double featureAngleDegrees = 180.0;
};

struct BoundarySurfaceResult
{
  Index numberOfTriangles = 0;
  Index numberOfPoints = 0;              ///< distinct mesh points used by the triangles
  Index numberOfHalfEdgeVertices = 0;    ///< OpenMesh vertices (one per fan of triangles)
  Index numberOfEdges = 0;               ///< distinct undirected edges
  Index numberOfSurfaces = 0;            ///< edge-connected components (in OpenMesh)
  Index numberOfNonManifoldEdges = 0;    ///< used by more than two triangles
  Index numberOfMisorientedEdges = 0;    ///< two triangles, same direction
  Index numberOfOpenEdges = 0;           ///< one triangle
  Index numberOfNonManifoldVertices = 0; ///< more than one fan of triangles
  Index numberOfRejectedTriangles = 0;   ///< triangles OpenMesh refused (0 unless degenerate ids)
  Index numberOfDegenerateTriangles = 0; ///< a point id repeated, skipped
  /// Feature edges as point-id pairs (smaller id first), sorted.
  std::vector<std::array<Index, 2>> featureEdges;
  /// Point ids at a non-manifold, misoriented or open edge, or a non-manifold vertex (sorted).
  std::vector<Index> irregularPoints;

  bool IsClosedOrientedManifold() const
  {
    return this->numberOfNonManifoldEdges == 0 && this->numberOfMisorientedEdges == 0 &&
      this->numberOfOpenEdges == 0 && this->numberOfNonManifoldVertices == 0 &&
      this->numberOfRejectedTriangles == 0 && this->numberOfDegenerateTriangles == 0;
  }
  /// One sentence listing what is not a closed oriented 2-manifold (empty when it is one).
  std::string Describe() const;
};

/**
 * Loads `triangles` (point ids into `points`) into an OpenMesh half-edge mesh and checks it.
 * Errors: a point id out of range, non-finite coordinates, a feature angle outside [0, 180].
 * The counts are returned with an Ok status whatever the surface is; callers decide which
 * defects they accept.
 */
Status AnalyzeBoundarySurface(const PointView& points,
  const std::vector<std::array<Index, 3>>& triangles, const BoundarySurfaceOptions& options,
  BoundarySurfaceResult& out);

} // namespace gum

#endif
