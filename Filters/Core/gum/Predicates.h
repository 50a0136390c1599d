// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Predicates.h
 * @brief Exact orientation predicates (CGAL's filtered Epick kernel) for signed volumes.
 *
 * Orient3D gives the exact sign of det(b - a, c - a, d - a) for double input: positive when d
 * lies on the side of the plane (a, b, c) that the right-handed normal (b - a) x (c - a) points
 * to. gum's positive tetrahedron orientation is the one VTK uses for vtkTetra: Orient3D(p0, p1,
 * p2, p3) > 0. The sign is exact (interval filter, then exact arithmetic); the magnitude
 * returned by SignedVolume is the plain floating-point value.
 */
#ifndef gum_Predicates_h
#define gum_Predicates_h

#include <glm/vec3.hpp>

namespace gum
{

/// Exact sign of det(b - a, c - a, d - a): +1, 0 or -1; 0 when a coordinate is NaN or Inf.
int Orient3D(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

/// Exact sign of the 2D orientation of (a, b, c) in the plane: +1, 0 or -1; 0 when not finite.
int Orient2D(double ax, double ay, double bx, double by, double cx, double cy);

/// Floating-point signed volume det(b - a, c - a, d - a) / 6 (sign not guaranteed near 0).
double SignedVolume(
  const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

} // namespace gum

#endif
