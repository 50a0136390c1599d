// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshProperties.h
 * @brief Gradients, boundary, convexity and connectivity of a tetrahedral mesh (thesis §3.1.2,
 * §2.8 question 1, §4.1).
 *
 *  - per-cell gradient g_t of the linear interpolant (TetMesh::BuildLinearFunctions);
 *  - per-vertex gradient: plain average of the gradients of the incident non-degenerate cells
 *    with finite scalars (thesis §3.1.2, for smooth shading); 0 where no such cell exists;
 *  - boundary faces (faces without a neighbour) and boundary edges;
 *  - convexity: a boundary edge is *non-convex* (reflex) when the far vertex of one of its two
 *    boundary faces lies strictly outside the plane of the other (exact gum::Orient3D). The mesh
 *    is reported convex iff it has cells, all positively oriented (no inverted or degenerate
 *    cell), forms one face-connected component without non-manifold or folded faces, and its
 *    boundary is one closed 2-manifold surface with no non-convex edge; a locally convex closed
 *    connected boundary bounds a convex solid. Boundary faces of degenerate cells have no
 *    defined outside and are never counted as reflex;
 *  - connected components over shared faces (two cells touching only at an edge or a point are
 *    in different components);
 *  - folded faces: interior faces whose two cells lie on the same side of the face, i.e. cells
 *    that overlap their neighbour (self-overlapping meshes).
 */
#ifndef gum_MeshProperties_h
#define gum_MeshProperties_h

#include "gum/Status.h"
#include "gum/TetMesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace gum
{

struct MeshPropertiesOptions
{
  bool gradients = true; ///< needs scalars; skipped (with a warning) when none are given
  bool convexity = true;
  bool components = true;
};

struct MeshPropertiesResult
{
  std::vector<glm::dvec3> cellGradients;   ///< g_t per cell (empty without scalars)
  std::vector<glm::dvec3> vertexGradients; ///< per point (empty without scalars)
  std::vector<std::uint8_t> boundaryFacesPerCell;
  std::vector<Index> component;                     ///< face-connected component id per cell
  std::vector<std::array<Index, 2>> nonConvexEdges; ///< point ids of reflex boundary edges
  Index numberOfComponents = 0;
  Index numberOfBoundaryFaces = 0;
  Index numberOfBoundaryEdges = 0;
  Index numberOfBoundarySurfaces = 0;         ///< edge-connected components of the boundary
  Index numberOfNonManifoldBoundaryEdges = 0; ///< boundary edges not shared by exactly 2 faces
  Index numberOfNonManifoldFaces = 0;         ///< faces shared by more than two cells
  Index numberOfFoldedFaces = 0;
  Index numberOfDegenerateCells = 0; ///< Orient3D == 0
  Index numberOfInvertedCells = 0;   ///< Orient3D < 0
  Index numberOfNonFiniteCells = 0;  ///< cells with a NaN/Inf vertex scalar
  bool isConvex = false;
  Index NumberOfNonConvexEdges() const { return Index(this->nonConvexEdges.size()); }
};

/**
 * Computes the properties of `mesh`, building the adjacency it needs. `scalars` may be empty
 * (no gradients). Errors: point ids out of range, scalar array of the wrong size.
 */
Status ComputeMeshProperties(TetMesh& mesh, const ScalarView& scalars,
  const MeshPropertiesOptions& options, MeshPropertiesResult& out,
  ProgressVisitor* progress = nullptr);

} // namespace gum

#endif
