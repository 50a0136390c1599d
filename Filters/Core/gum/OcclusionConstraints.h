// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OcclusionConstraints.h
 * @brief Visibility constraints between cells that overlap on screen without sharing a face:
 * what MPVO's face-adjacency graph misses on non-convex and disconnected meshes (thesis §4.3.3;
 * object-space counterpart of XMPVO's ray-shooting constraints [62], cited in thesis §4.3.1 and
 * §4.3.3).
 *
 * A ray that leaves the mesh through a back-facing boundary face F of cell a and re-enters it
 * through a front-facing boundary face G of cell b needs "a in front of b"; no chain of shared
 * faces may say so. For every such pair (F, G) of different cells whose projections overlap
 * with positive area, the order of the two faces inside the overlap is decided exactly where
 * one face lies entirely on one side of the other's plane (gum::Orient3D signs against the
 * eye's side), and otherwise by the depths of both planes on the ray through the centroid of
 * the clipped overlap. The constraint "a in front of b" is kept when F is nearer: exactly the
 * exit-then-re-entry relations a ray needs. (When G is nearer, the ray passes through b and
 * other cells before it leaves a, and that order already follows from the consecutive
 * relations along it.) For cells that do not overlap in space every kept relation is true
 * along some ray, so no cycle is invented, and together with MPVO's shared-face relations
 * they contain every pair of consecutive cells along every ray: a topological order of the
 * enlarged graph is exact at every pixel (up to overlaps thinner than the area tolerance, a
 * relative 1e-10 of the smaller face's projected area).
 *
 * Candidate pairs come from a uniform screen grid over the face bounding boxes (each pair is
 * tested in exactly one bin); perspective faces are clipped at a near plane in front of the eye.
 * Cost O(B + P) for B boundary faces and P overlapping candidate pairs (P grows with the depth
 * complexity of the boundary, not with the number of cells).
 */
#ifndef gum_OcclusionConstraints_h
#define gum_OcclusionConstraints_h

#include "gum/Camera.h"
#include "gum/Status.h"
#include "gum/TetMesh.h"

#include <cstdint>
#include <vector>

namespace gum
{

/// "front obstructs behind" (front is nearer along some ray).
struct OcclusionEdge
{
  std::uint32_t front;
  std::uint32_t behind;
  bool operator<(const OcclusionEdge& o) const
  {
    return this->front < o.front || (this->front == o.front && this->behind < o.behind);
  }
  bool operator==(const OcclusionEdge& o) const
  {
    return this->front == o.front && this->behind == o.behind;
  }
};

struct OcclusionStatistics
{
  Index frontFaces = 0; ///< front-facing boundary faces considered
  Index backFaces = 0;  ///< back-facing boundary faces considered
  Index pairs = 0;      ///< pairs clipped on screen (boxes overlap, back face possibly nearer)
  Index edges = 0;      ///< distinct constraints returned
  Index ties = 0;       ///< overlapping pairs at equal depth (touching or coplanar faces)
};

/**
 * Computes the occlusion constraints for one view.
 * @param faceSides per (cell, local face), 4 * NumberOfCells() entries: +2 a front-facing
 *        boundary face, -2 a back-facing one; other values are ignored (as phase II of
 *        gum::VisibilitySorter writes them).
 * @param parallel test the screen bins on gum::NumberOfThreads() threads
 * @param edges sorted, without duplicates
 */
Status ComputeOcclusionConstraints(const TetMesh& mesh, const Camera& camera,
  const std::vector<std::int8_t>& faceSides, bool parallel, std::vector<OcclusionEdge>& edges,
  OcclusionStatistics& statistics);

} // namespace gum

#endif
