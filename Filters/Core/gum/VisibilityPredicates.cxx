// SPDX-License-Identifier: BSD-3-Clause
#include "gum/VisibilityPredicates.h"

#include <CGAL/Mpzf.h>

#include <cmath>

namespace gum
{

int OrientDirection3DExact(
  const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d)
{
  for (const glm::dvec3* p : { &a, &b, &c, &d })
  {
    if (!std::isfinite(p->x) || !std::isfinite(p->y) || !std::isfinite(p->z))
    {
      return 0;
    }
  }
  // CGAL::Mpzf: exact sums and products of doubles (arbitrary-precision binary floating point)
  using Exact = CGAL::Mpzf;
  const Exact ux = Exact(b.x) - Exact(a.x), uy = Exact(b.y) - Exact(a.y),
              uz = Exact(b.z) - Exact(a.z);
  const Exact vx = Exact(c.x) - Exact(a.x), vy = Exact(c.y) - Exact(a.y),
              vz = Exact(c.z) - Exact(a.z);
  const Exact det = Exact(d.z) * (ux * vy - vx * uy) + Exact(d.y) * (vx * uz - ux * vz) +
    Exact(d.x) * (uy * vz - vy * uz);
  const int s = CGAL::sign(det);
  return s > 0 ? 1 : (s < 0 ? -1 : 0);
}

} // namespace gum
