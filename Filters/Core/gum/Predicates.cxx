// SPDX-License-Identifier: BSD-3-Clause
#include "gum/Predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <glm/geometric.hpp>

#include <cmath>

namespace gum
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = Kernel::Point_3;
using P2 = Kernel::Point_2;

int Sign(CGAL::Orientation o)
{
  return o == CGAL::POSITIVE ? 1 : (o == CGAL::NEGATIVE ? -1 : 0);
}

bool Finite(const glm::dvec3& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}
} // namespace

int Orient3D(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d)
{
  // CGAL's exact fallback asserts on NaN and Inf (an exception that ended the process:
  // gumMeshProperties on a mesh with a NaN point, issue 14's sanitizer driver); such a cell has
  // no orientation: 0, as a flat one
  if (!Finite(a) || !Finite(b) || !Finite(c) || !Finite(d))
  {
    return 0;
  }
  // CGAL::orientation(p, q, r, s) is POSITIVE when s lies on the positive side of the
  // oriented plane through p, q, r, i.e. det(q - p, r - p, s - p) > 0.
  return Sign(
    CGAL::orientation(P3(a.x, a.y, a.z), P3(b.x, b.y, b.z), P3(c.x, c.y, c.z), P3(d.x, d.y, d.z)));
}

int Orient2D(double ax, double ay, double bx, double by, double cx, double cy)
{
  if (!std::isfinite(ax) || !std::isfinite(ay) || !std::isfinite(bx) || !std::isfinite(by) ||
    !std::isfinite(cx) || !std::isfinite(cy))
  {
    return 0; // as Orient3D
  }
  return Sign(CGAL::orientation(P2(ax, ay), P2(bx, by), P2(cx, cy)));
}

double SignedVolume(
  const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d)
{
  return glm::dot(glm::cross(b - a, c - a), d - a) / 6.0;
}

} // namespace gum
