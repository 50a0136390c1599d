// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file VisibilityPredicates.h
 * @brief Exact signs for the behind relation of visibility sorting (thesis §4.3.1, phase II):
 * on which side of a face's plane the eye lies (perspective) or which way the view direction
 * crosses it (orthographic).
 *
 * Both tests are a floating-point determinant checked against Shewchuk's static error bound
 * (J. R. Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
 * Predicates", 1997: errboundA = (7 + 56 eps) eps times the permanent of the matrix); when the
 * bound cannot decide, exact arithmetic answers (gum::Orient3D, or CGAL::Mpzf for a direction).
 * The sign is therefore exact for the double input; it is zero only when the eye lies exactly in
 * the plane, or the direction is exactly parallel to it. Non-finite input gives 0.
 */
#ifndef gum_VisibilityPredicates_h
#define gum_VisibilityPredicates_h

#include "gum/Predicates.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>

namespace gum
{

/// Exact sign of det(b - a, c - a, d) for a direction d (no filter; for the fallback).
int OrientDirection3DExact(
  const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

namespace visibility
{
/**
 * The unit vector from `from` to `to`, without overflow or underflow: the difference is scaled
 * by its largest component before it is normalized, so an eye at 1e300 or a focal point 1e-300
 * away still gives a direction (glm::normalize squares the components: inf or 0 there). The
 * zero vector when the difference is zero or not finite. Where the plain normalization neither
 * overflows nor underflows, the result is glm::normalize's, bit for bit.
 */
inline glm::dvec3 UnitDirection(const glm::dvec3& from, const glm::dvec3& to)
{
  const glm::dvec3 d = to - from;
  const double m = std::fmax(std::fabs(d.x), std::fmax(std::fabs(d.y), std::fabs(d.z)));
  if (!(m > 0.0) || !std::isfinite(m))
  {
    return glm::dvec3(0.0);
  }
  const double length2 = d.x * d.x + d.y * d.y + d.z * d.z;
  if (length2 > 1e-280 && length2 < 1e280)
  {
    return glm::normalize(d);
  }
  const glm::dvec3 s = d / m;
  return s / std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z);
}

/// Shewchuk's errboundA for the 3x3 orientation determinant.
constexpr double OrientErrorBound = (7.0 + 56.0 * 1.1102230246251565e-16) * 1.1102230246251565e-16;

/**
 * Sign of gum::Orient3D(a, b, c, e) = det(b - a, c - a, e - a): +1 when e is on the side the
 * right-handed normal (b - a) x (c - a) points to. Increments `fallbacks` when the filter could
 * not decide.
 */
inline int Orient3DFiltered(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
  const glm::dvec3& e, std::int64_t& fallbacks)
{
  // Shewchuk's form det(a - e, b - e, c - e) = -Orient3D(a, b, c, e)
  const double adx = a.x - e.x, ady = a.y - e.y, adz = a.z - e.z;
  const double bdx = b.x - e.x, bdy = b.y - e.y, bdz = b.z - e.z;
  const double cdx = c.x - e.x, cdy = c.y - e.y, cdz = c.z - e.z;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
    (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
    (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
  const double bound = OrientErrorBound * permanent;
  if (det > bound)
  {
    return -1;
  }
  if (-det > bound)
  {
    return 1;
  }
  if (!std::isfinite(permanent))
  {
    return 0;
  }
  ++fallbacks;
  return Orient3D(a, b, c, e);
}

/**
 * Sign of det(b - a, c - a, d) = ((b - a) x (c - a)) . d for a direction d: +1 when d points to
 * the side of the right-handed normal. Increments `fallbacks` when the filter could not decide.
 */
inline int OrientDirectionFiltered(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
  const glm::dvec3& d, std::int64_t& fallbacks)
{
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  const double uxvy = ux * vy, vxuy = vx * uy;
  const double vxuz = vx * uz, uxvz = ux * vz;
  const double uyvz = uy * vz, vyuz = vy * uz;
  // det(u, v, d) expanded along d: d.z (ux vy - vx uy) + d.y (vx uz - ux vz) + d.x (uy vz - vy uz)
  const double det = d.z * (uxvy - vxuy) + d.y * (vxuz - uxvz) + d.x * (uyvz - vyuz);
  const double permanent = (std::fabs(uxvy) + std::fabs(vxuy)) * std::fabs(d.z) +
    (std::fabs(vxuz) + std::fabs(uxvz)) * std::fabs(d.y) +
    (std::fabs(uyvz) + std::fabs(vyuz)) * std::fabs(d.x);
  // one row is exact input, so Shewchuk's bound for three differenced rows is safe; doubled
  const double bound = 2.0 * OrientErrorBound * permanent;
  if (det > bound)
  {
    return 1;
  }
  if (-det > bound)
  {
    return -1;
  }
  if (!std::isfinite(permanent))
  {
    return 0;
  }
  ++fallbacks;
  return OrientDirection3DExact(a, b, c, d);
}
} // namespace visibility

} // namespace gum

#endif
