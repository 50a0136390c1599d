// SPDX-License-Identifier: BSD-3-Clause
// Meshes and cameras shared by the visibility-sorting and sort-oracle tests (Random, Bounds and
// RandomCamera also by Benchmarks/BenchVisibilitySort.cxx).
#ifndef gum_SortTestSupport_h
#define gum_SortTestSupport_h

#include "gum/Camera.h"
#include "gum/Generators.h"
#include "gum/Tetrahedralize.h"
#include "gum/VisibilitySort.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace gum
{
namespace sorttest
{
constexpr double Pi = 3.14159265358979323846;

/// Deterministic uniform doubles in [0, 1) (64-bit LCG; no std:: distributions).
class Random
{
public:
  explicit Random(std::uint64_t seed)
    : State(seed * 6364136223846793005ULL + 1442695040888963407ULL)
  {
  }
  double Next()
  {
    this->State = this->State * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(this->State >> 11) * (1.0 / 9007199254740992.0);
  }

private:
  std::uint64_t State;
};

struct Bounds
{
  glm::dvec3 center{ 0.0 };
  double radius = 1.0;
};

/// Centre and half diagonal of the bounding box of interleaved xyz coordinates.
inline Bounds BoundsOf(const std::vector<double>& points)
{
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (std::size_t p = 0; p + 2 < points.size(); p += 3)
  {
    const glm::dvec3 x(points[p], points[p + 1], points[p + 2]);
    lo = glm::min(lo, x);
    hi = glm::max(hi, x);
  }
  return { 0.5 * (lo + hi), 0.5 * glm::length(hi - lo) };
}

inline Bounds BoundsOf(const TetMeshData& m)
{
  return BoundsOf(m.points);
}

/// A camera on a random direction at `distance` radii from the centre, looking at it.
inline Camera RandomCamera(
  Random& random, const Bounds& b, bool parallel, int pixels, double distance = 3.0)
{
  const double z = 2.0 * random.Next() - 1.0;
  const double phi = 2.0 * Pi * random.Next();
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const glm::dvec3 d(r * std::cos(phi), r * std::sin(phi), z);
  Camera c;
  c.focalPoint = b.center;
  c.position = b.center + distance * b.radius * d;
  c.viewUp = std::fabs(d.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
  c.parallel = parallel;
  c.parallelScale = 1.05 * b.radius;
  c.viewAngle = 2.0 * std::asin(std::min(1.0, 1.05 / distance)) * 180.0 / Pi;
  c.width = pixels;
  c.height = pixels;
  return c;
}

/// Sphere-distance cube [-1, 1]^3 (convex), jittered interior points.
inline TetMeshData SphereMesh(Index cells = 3000, double jitter = 0.15)
{
  GeneratorOptions o;
  o.targetCells = cells;
  o.jitter = jitter;
  o.seed = 7;
  TetMeshData m;
  GenerateSphereDistance(o, m);
  return m;
}

/// Sets m.tets: m.points as an n x n x n structured grid (i fastest), five tets per hexahedron.
inline void TetrahedralizeGrid(TetMeshData& m, int n)
{
  const int dims[3] = { n, n, n };
  TetrahedralizeResult r;
  TetrahedralizeStructured(PointView(m.points.data(), m.NumberOfPoints()), dims, HexSplit::Five, r);
  m.tets.assign(r.tets.begin(), r.tets.end());
}

/**
 * A tetrahedralized curvilinear grid: n^3 points of [0, 1]^3 displaced by a smooth field that
 * vanishes on the boundary (so the boundary stays the planar faces of a box: convex), then
 * sheared. Scalar = x.
 */
inline TetMeshData CurvilinearMesh(int n = 9, double amplitude = 0.25)
{
  TetMeshData m;
  const double h = 1.0 / (n - 1);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double x = i * h, y = j * h, z = k * h;
        const double bump = std::sin(Pi * x) * std::sin(Pi * y) * std::sin(Pi * z);
        const double a = amplitude * h * bump;
        glm::dvec3 p(
          x + a * std::sin(2 * Pi * y), y + a * std::sin(2 * Pi * z), z + a * std::sin(2 * Pi * x));
        p = glm::dvec3(p.x + 0.3 * p.y, p.y + 0.2 * p.z, p.z); // shear: still a convex box
        m.points.insert(m.points.end(), { p.x, p.y, p.z });
        m.scalars.push_back(x);
      }
    }
  }
  TetrahedralizeGrid(m, n);
  return m;
}

/// The same as CurvilinearMesh on an n x n x n block of unit cubes, not warped (axis aligned).
inline TetMeshData AxisBlock(int n = 5)
{
  TetMeshData m;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        m.points.insert(m.points.end(), { double(i), double(j), double(k) });
        m.scalars.push_back(double(i + j + k));
      }
    }
  }
  TetrahedralizeGrid(m, n);
  return m;
}

inline TetMeshData Trefoil(Index cells = 6000)
{
  GeneratorOptions o;
  o.targetCells = cells;
  TetMeshData m;
  GenerateTrefoilTube(o, m);
  return m;
}

inline TetMeshData HeatSink(Index cells = 6000)
{
  GeneratorOptions o;
  o.targetCells = cells;
  TetMeshData m;
  GenerateHeatSink(o, m);
  return m;
}

inline glm::dvec3 CellCentroid(const TetMeshData& m, Index t)
{
  glm::dvec3 c(0.0);
  for (int k = 0; k < 4; ++k)
  {
    const Index p = m.tets[4 * t + k];
    c += glm::dvec3(m.points[3 * p], m.points[3 * p + 1], m.points[3 * p + 2]);
  }
  return 0.25 * c;
}

/// True when `order` lists every cell of [0, n) at most once and exactly `expected` cells.
inline bool IsPartialPermutation(const std::vector<Index>& order, Index n, Index expected)
{
  if (Index(order.size()) != expected)
  {
    return false;
  }
  std::vector<std::uint8_t> seen(std::size_t(n), 0);
  for (Index c : order)
  {
    if (c < 0 || c >= n || seen[c])
    {
      return false;
    }
    seen[c] = 1;
  }
  return true;
}

} // namespace sorttest
} // namespace gum

#endif
