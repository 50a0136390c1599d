// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ConvexHull.h
 * @brief Exact 3D convex hull of a set of mesh points (CGAL quickhull, filtered exact
 * predicates), returned as point ids of the input (thesis §4.1).
 *
 * Used by gum::Convexify to check its input (every hull vertex must be a boundary point of the
 * mesh) and its result (the convexified mesh must fill exactly this hull). The hull is kept in
 * this translation unit only, because CGAL's convex hull headers compile slowly.
 */
#ifndef gum_ConvexHull_h
#define gum_ConvexHull_h

#include "gum/Status.h"
#include "gum/TetMesh.h"

#include <array>
#include <vector>

namespace gum
{

struct ConvexHullResult
{
  /// Ids (into the input point view) of the hull's vertices, sorted ascending: every extreme
  /// point, and possibly some points that lie on a hull edge or inside a hull facet.
  std::vector<Index> vertices;
  /// Hull triangles as input point ids, counter-clockwise seen from outside (outward normal
  /// (b - a) x (c - a)). A planar hull facet with more than three vertices is split into
  /// triangles.
  std::vector<std::array<Index, 3>> triangles;
  /// Volume enclosed by the triangles (floating point, >= 0), in the unit of the coordinates
  /// cubed.
  double volume = 0.0;
};

/**
 * Convex hull of the points `ids` of `points` (all points when `ids` is empty).
 * Errors: fewer than four points, non-finite coordinates, all points coplanar (a flat hull has
 * no volume), or two listed ids with identical coordinates.
 */
Status ComputeConvexHull(
  const PointView& points, const std::vector<Index>& ids, ConvexHullResult& out);

/**
 * Exact position of point `p` against the hull: +1 strictly outside, 0 on its boundary, -1
 * strictly inside. `hull` must come from ComputeConvexHull over the same `points`.
 */
int ClassifyAgainstHull(const PointView& points, const ConvexHullResult& hull, const glm::dvec3& p);

/**
 * Number of pairs of triangles (point ids into `points`) that intersect other than in the
 * vertices or the edge they share: two triangles with a common edge intersect when they are
 * coplanar and on the same side of it, triangles with a common vertex when the edge opposite it
 * in one meets the other, disjoint ones when they meet at all; a triangle listed twice counts
 * too. Exact (CGAL's filtered predicates); the candidate pairs are those whose bounding boxes
 * meet (CGAL's box intersection, O(n log^3 n + k)). Used to check meshes independently of the
 * algorithms (e.g. the boundary after simplification) and, by gum::Convexify, before TetGen runs
 * in this process. Degenerate (zero-area) triangles are skipped. `first` (optional) receives the
 * lowest intersecting pair (i < j), when there is one.
 */
Index CountIntersectingTrianglePairs(const PointView& points,
  const std::vector<std::array<Index, 3>>& triangles, std::array<Index, 2>* first = nullptr);

} // namespace gum

#endif
