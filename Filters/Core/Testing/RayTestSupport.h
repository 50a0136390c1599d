// SPDX-License-Identifier: BSD-3-Clause
// Independent ray geometry shared by the ray-walker and reference-renderer tests: exact lengths
// of a line inside a box or inside a mesh's closed boundary, computed without the walker.
#ifndef gum_RayTestSupport_h
#define gum_RayTestSupport_h

#include "gum/TetMesh.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace gum
{
namespace test
{

/// Clips the line a + t d, t in [t0, t1], to the axis-aligned box [lo, hi] (slabs): t0, t1
/// become the clipped interval. @return its length in t (0 when it misses).
inline double BoxClip(const glm::dvec3& a, const glm::dvec3& d, const glm::dvec3& lo,
  const glm::dvec3& hi, double& t0, double& t1)
{
  for (int k = 0; k < 3; ++k)
  {
    if (d[k] == 0.0)
    {
      if (a[k] < lo[k] || a[k] > hi[k])
      {
        return 0.0;
      }
      continue;
    }
    double u = (lo[k] - a[k]) / d[k];
    double v = (hi[k] - a[k]) / d[k];
    if (u > v)
    {
      std::swap(u, v);
    }
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
  }
  return std::max(0.0, t1 - t0);
}

/// Length in t of the line a + t d, t in [t0, t1], inside the box [lo, hi].
inline double BoxLength(const glm::dvec3& a, const glm::dvec3& d, const glm::dvec3& lo,
  const glm::dvec3& hi, double t0 = -std::numeric_limits<double>::infinity(),
  double t1 = std::numeric_limits<double>::infinity())
{
  return BoxClip(a, d, lo, hi, t0, t1);
}

/// Ray parameters of every crossing of the line with the mesh's boundary triangles, sorted
/// (Moller-Trumbore in plain double; meant for rays in general position).
inline std::vector<double> BoundaryCrossings(
  const TetMesh& mesh, const glm::dvec3& a, const glm::dvec3& d)
{
  std::vector<double> ts;
  for (const FaceRef& f : mesh.BoundaryFaces())
  {
    const glm::dvec3 p0 = mesh.Point(mesh.FacePoint(f.cell, f.face, 0));
    const glm::dvec3 e1 = mesh.Point(mesh.FacePoint(f.cell, f.face, 1)) - p0;
    const glm::dvec3 e2 = mesh.Point(mesh.FacePoint(f.cell, f.face, 2)) - p0;
    const glm::dvec3 h = glm::cross(d, e2);
    const double det = glm::dot(e1, h);
    if (std::abs(det) < 1e-300)
    {
      continue;
    }
    const glm::dvec3 s = a - p0;
    const double u = glm::dot(s, h) / det;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(d, q) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0)
    {
      continue;
    }
    ts.push_back(glm::dot(e2, q) / det);
  }
  std::sort(ts.begin(), ts.end());
  return ts;
}

/// Length inside a closed boundary for t in [t0, t1]: crossings alternate out -> in -> out.
inline double LengthFromCrossings(const std::vector<double>& ts, double t0, double t1)
{
  double l = 0.0;
  for (std::size_t k = 0; k + 1 < ts.size(); k += 2)
  {
    l += std::max(0.0, std::min(ts[k + 1], t1) - std::max(ts[k], t0));
  }
  return l;
}

} // namespace test
} // namespace gum

#endif
