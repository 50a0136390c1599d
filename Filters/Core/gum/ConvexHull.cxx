// SPDX-License-Identifier: BSD-3-Clause
#include "gum/ConvexHull.h"

#include "gum/Predicates.h"

#include <glm/common.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <tuple>

namespace gum
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;

struct KeyedPoint
{
  double x, y, z;
  Index id;
  bool operator<(const KeyedPoint& other) const
  {
    return std::tie(this->x, this->y, this->z) < std::tie(other.x, other.y, other.z);
  }
};
} // namespace

Status ComputeConvexHull(
  const PointView& points, const std::vector<Index>& ids, ConvexHullResult& out)
{
  out = ConvexHullResult();
  std::vector<KeyedPoint> keyed;
  const Index n = ids.empty() ? points.Size() : Index(ids.size());
  keyed.reserve(std::size_t(n));
  for (Index k = 0; k < n; ++k)
  {
    const Index id = ids.empty() ? k : ids[std::size_t(k)];
    if (id < 0 || id >= points.Size())
    {
      return Status::Error("convex hull: point id " + std::to_string(id) + " is out of range");
    }
    const glm::dvec3 p = points[id];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    {
      return Status::Error(
        "convex hull: point " + std::to_string(id) + " has a non-finite coordinate");
    }
    keyed.push_back({ p.x, p.y, p.z, id });
  }
  if (n < 4)
  {
    return Status::Error("convex hull: " + std::to_string(n) + " points cannot span a volume");
  }
  std::sort(keyed.begin(), keyed.end());
  for (std::size_t k = 1; k < keyed.size(); ++k)
  {
    if (!(keyed[k - 1] < keyed[k]))
    {
      return Status::Error("convex hull: points " + std::to_string(keyed[k - 1].id) + " and " +
        std::to_string(keyed[k].id) + " have the same coordinates");
    }
  }

  std::vector<Point3> input;
  input.reserve(keyed.size());
  for (const KeyedPoint& p : keyed)
  {
    input.emplace_back(p.x, p.y, p.z);
  }
  // CGAL 5.5's indexed-triangle-set output of convex_hull_3 can orient a triangle wrongly when
  // points lie on hull edges; its Surface_mesh output is consistent
  CGAL::Surface_mesh<Point3> surface;
  try
  {
    CGAL::convex_hull_3(input.begin(), input.end(), surface);
  }
  catch (const std::exception& e)
  {
    return Status::Error(std::string("convex hull: CGAL failed: ") + e.what());
  }
  if (surface.number_of_faces() < 4)
  {
    return Status::Error("convex hull: all points are coplanar (the hull has no volume)");
  }

  // hull vertices are input points, bit for bit: find their ids by coordinates
  auto idOf = [&](const Point3& p) {
    const KeyedPoint key{ p.x(), p.y(), p.z(), -1 };
    auto it = std::lower_bound(keyed.begin(), keyed.end(), key);
    return (it == keyed.end() || key < *it) ? Index(-1) : it->id;
  };
  glm::dvec3 centre(0.0);
  for (auto v : surface.vertices())
  {
    const Index id = idOf(surface.point(v));
    if (id < 0)
    {
      return Status::Error("convex hull: a hull vertex is not an input point (internal error)");
    }
    out.vertices.push_back(id);
    centre += points[id];
  }
  centre /= double(out.vertices.size());
  std::sort(out.vertices.begin(), out.vertices.end());

  // the volume of points scaled by a power of two (exact) so that it neither underflows (a hull
  // of extent 1e-150 has volume 1e-450: issue 14's false "coplanar") nor overflows, scaled back
  double largest = 0.0;
  for (const Index id : out.vertices)
  {
    const glm::dvec3 p = points[id];
    largest = std::max({ largest, std::abs(p.x), std::abs(p.y), std::abs(p.z) });
  }
  const int exponent = largest > 0.0 ? std::ilogb(largest) : 0;
  const auto scaled = [exponent](const glm::dvec3& p) {
    return glm::dvec3(
      std::ldexp(p.x, -exponent), std::ldexp(p.y, -exponent), std::ldexp(p.z, -exponent));
  };
  const glm::dvec3 scaledCentre = scaled(centre);
  double volume = 0.0;
  out.triangles.reserve(surface.number_of_faces());
  for (auto f : surface.faces())
  {
    std::array<Index, 3> tri;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(surface.halfedge(f), surface))
    {
      if (k < 3)
      {
        tri[std::size_t(k)] = idOf(surface.point(v));
      }
      ++k;
    }
    if (k != 3)
    {
      return Status::Error("convex hull: CGAL returned a face that is not a triangle");
    }
    // outward: the centre of the vertices (strictly inside a hull with volume) is behind it
    if (Orient3D(points[tri[0]], points[tri[1]], points[tri[2]], centre) > 0)
    {
      return Status::Error("convex hull: CGAL returned an inconsistently oriented hull");
    }
    out.triangles.push_back(tri);
    volume -= SignedVolume(
      scaled(points[tri[0]]), scaled(points[tri[1]]), scaled(points[tri[2]]), scaledCentre);
  }
  if (!(std::abs(volume) > 0.0))
  {
    return Status::Error("convex hull: all points are coplanar (the hull has no volume)");
  }
  // may underflow to 0 or overflow to infinity where the extent is beyond 1e+-100
  out.volume = std::ldexp(std::abs(volume), 3 * exponent);
  return Status::Ok();
}

int ClassifyAgainstHull(const PointView& points, const ConvexHullResult& hull, const glm::dvec3& p)
{
  bool onBoundary = false;
  for (const auto& tri : hull.triangles)
  {
    // outward normal: Orient3D(a, b, c, p) > 0 means p is on the outer side
    const int side = Orient3D(points[tri[0]], points[tri[1]], points[tri[2]], p);
    if (side > 0)
    {
      return 1;
    }
    onBoundary = onBoundary || side == 0;
  }
  return onBoundary ? 0 : -1;
}

Index CountIntersectingTrianglePairs(const PointView& points,
  const std::vector<std::array<Index, 3>>& triangles, std::array<Index, 2>* first)
{
  const std::size_t n = triangles.size();
  std::vector<Kernel::Triangle_3> tri(n);
  std::vector<glm::dvec3> lo(n), hi(n);
  std::vector<char> valid(n, 1);
  auto point = [&](Index id) {
    const glm::dvec3 p = points[id];
    return Point3(p.x, p.y, p.z);
  };
  for (std::size_t k = 0; k < n; ++k)
  {
    const auto& t = triangles[k];
    tri[k] = Kernel::Triangle_3(point(t[0]), point(t[1]), point(t[2]));
    valid[k] = !tri[k].is_degenerate();
    lo[k] = glm::min(glm::min(points[t[0]], points[t[1]]), points[t[2]]);
    hi[k] = glm::max(glm::max(points[t[0]], points[t[1]]), points[t[2]]);
  }
  // the pairs whose bounding boxes meet (CGAL's box intersection, O(n log^3 n + k); was all
  // n^2 pairs), each tested exactly
  auto crossing = [&](std::size_t i, std::size_t j) {
    const auto& a = triangles[i];
    const auto& b = triangles[j];
    int shared = 0;
    int inA[3] = { -1, -1, -1 }; // for each vertex of a: its index in b, or -1
    for (int p = 0; p < 3; ++p)
    {
      for (int q = 0; q < 3; ++q)
      {
        if (a[std::size_t(p)] == b[std::size_t(q)])
        {
          inA[p] = q;
          ++shared;
        }
      }
    }
    bool hit = false;
    if (shared == 3)
    {
      hit = true;
    }
    else if (shared == 2)
    {
      // common edge (p, q); the triangles overlap when coplanar and on the same side
      int free = 0;
      while (inA[free] >= 0)
      {
        ++free;
      }
      const Index r1 = a[std::size_t(free)];
      Index r2 = -1;
      for (int q = 0; q < 3; ++q)
      {
        if (b[std::size_t(q)] != a[0] && b[std::size_t(q)] != a[1] && b[std::size_t(q)] != a[2])
        {
          r2 = b[std::size_t(q)];
        }
      }
      const Index p = a[std::size_t((free + 1) % 3)], q = a[std::size_t((free + 2) % 3)];
      hit = CGAL::orientation(point(p), point(q), point(r1), point(r2)) == CGAL::COPLANAR &&
        CGAL::coplanar_orientation(point(p), point(q), point(r1), point(r2)) == CGAL::POSITIVE;
    }
    else if (shared == 1)
    {
      // common vertex v: the edge opposite v in one triangle must miss the other triangle
      int va = 0;
      while (inA[va] < 0)
      {
        ++va;
      }
      const int vb = inA[va];
      const Kernel::Segment_3 ea(
        point(a[std::size_t((va + 1) % 3)]), point(a[std::size_t((va + 2) % 3)]));
      const Kernel::Segment_3 eb(
        point(b[std::size_t((vb + 1) % 3)]), point(b[std::size_t((vb + 2) % 3)]));
      hit = CGAL::do_intersect(ea, tri[j]) || CGAL::do_intersect(eb, tri[i]);
    }
    else
    {
      hit = CGAL::do_intersect(tri[i], tri[j]);
    }
    return hit;
  };
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  std::vector<Box> boxes;
  boxes.reserve(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    if (valid[k])
    {
      boxes.emplace_back(CGAL::Bbox_3(lo[k].x, lo[k].y, lo[k].z, hi[k].x, hi[k].y, hi[k].z), k);
    }
  }
  Index count = 0;
  std::array<std::size_t, 2> lowest{ n, n };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
    const std::size_t i = std::min(x.info(), y.info());
    const std::size_t j = std::max(x.info(), y.info());
    if (crossing(i, j))
    {
      ++count;
      if (std::make_pair(i, j) < std::make_pair(lowest[0], lowest[1]))
      {
        lowest = { i, j };
      }
    }
  });
  if (first)
  {
    *first = { Index(lowest[0]), Index(lowest[1]) };
  }
  return count;
}

} // namespace gum
