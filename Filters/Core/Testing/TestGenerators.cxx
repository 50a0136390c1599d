// SPDX-License-Identifier: BSD-3-Clause
// Tests of the synthetic data sets: validity (positive, conforming, closed boundary of the right
// topology), exact sizes and volumes, determinism, jitter limits, and the three-tet cycle.
#include "gum/Generators.h"

#include "gum/Predicates.h"
#include "gum/TetMesh.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

using namespace gum;

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double TubeRadius = 0.35;

using Generator = std::function<Status(const GeneratorOptions&, TetMeshData&)>;

struct NamedGenerator
{
  const char* name;
  Generator generate;
};

const std::vector<NamedGenerator>& SizedGenerators()
{
  static const std::vector<NamedGenerator> all = { { "SphereDistance", GenerateSphereDistance },
    { "TrefoilTube", GenerateTrefoilTube }, { "HeatSink", GenerateHeatSink } };
  return all;
}

TetMeshData Make(
  const Generator& generate, Index target, double jitter = 0.0, std::uint64_t seed = 1)
{
  GeneratorOptions o;
  o.targetCells = target;
  o.jitter = jitter;
  o.seed = seed;
  TetMeshData m;
  const Status st = generate(o, m);
  EXPECT_TRUE(st.IsOk()) << "in-range options must give an Ok status: " << st.message;
  return m;
}

glm::dvec3 Point(const TetMeshData& m, Index p)
{
  return { m.points[3 * p], m.points[3 * p + 1], m.points[3 * p + 2] };
}

glm::dvec3 CellPoint(const TetMeshData& m, Index t, int k)
{
  return Point(m, m.tets[4 * t + k]);
}

double TotalVolume(const TetMeshData& m)
{
  const TetMesh mesh = m.View();
  double v = 0.0;
  for (Index t = 0; t < mesh.NumberOfCells(); ++t)
  {
    v += mesh.SignedVolume(t);
  }
  return v;
}

/// What the boundary surface (faces with no neighbour) looks like.
struct BoundarySurface
{
  Index faces = 0;
  Index vertices = 0;
  Index edges = 0;
  Index edgesNotSharedByTwo = 0; ///< a closed 2-manifold surface has none
  Index components = 0;          ///< connected through shared edges
  double area = 0.0;
  std::vector<char> onBoundary; ///< per point
  Index EulerCharacteristic() const { return this->vertices - this->edges + this->faces; }
};

Index FindRoot(std::vector<Index>& parent, Index x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

/// Checks the mesh is a valid, conforming, positive tet mesh and returns its boundary surface.
BoundarySurface CheckMesh(const TetMeshData& m, const std::string& what)
{
  BoundarySurface b;
  SCOPED_TRACE(what);
  EXPECT_GT(m.NumberOfCells(), 0) << "a generator never returns an empty mesh";
  EXPECT_EQ(m.points.size() % 3, 0u) << "points are xyz triples";
  EXPECT_EQ(m.tets.size() % 4, 0u) << "cells are 4 ids each";
  EXPECT_FALSE(m.scalarName.empty()) << "the scalar array needs a name";
  EXPECT_EQ(Index(m.scalars.size()), m.NumberOfPoints()) << "one scalar per point";
  EXPECT_TRUE(
    std::all_of(m.scalars.begin(), m.scalars.end(), [](double s) { return std::isfinite(s); }))
    << "scalars must be finite";
  EXPECT_TRUE(
    std::all_of(m.points.begin(), m.points.end(), [](double x) { return std::isfinite(x); }))
    << "coordinates must be finite";

  TetMesh mesh = m.View();
  const Status valid = mesh.Validate();
  EXPECT_TRUE(valid.IsOk()) << "point ids must be in range: " << valid.message;
  if (!valid.IsOk())
  {
    return b;
  }
  std::vector<char> used(std::size_t(m.NumberOfPoints()), 0);
  Index notPositive = 0;
  for (Index t = 0; t < m.NumberOfCells(); ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      used[m.tets[4 * t + k]] = 1;
    }
    if (Orient3D(CellPoint(m, t, 0), CellPoint(m, t, 1), CellPoint(m, t, 2), CellPoint(m, t, 3)) !=
      1)
    {
      ++notPositive;
    }
  }
  EXPECT_EQ(notPositive, 0) << "every cell must be strictly positive (exact Orient3D > 0)";
  EXPECT_TRUE(std::all_of(used.begin(), used.end(), [](char u) { return u != 0; }))
    << "every point must belong to a cell (no unused points)";

  const Status adjacency = mesh.BuildAdjacency();
  EXPECT_TRUE(adjacency.IsOk()) << "adjacency must build cleanly: " << adjacency.message;
  EXPECT_EQ(mesh.NumberOfNonManifoldFaces(), 0)
    << "conforming: no triangle may be shared by more than two cells";

  // boundary surface: edges, components, area
  b.faces = Index(mesh.BoundaryFaces().size());
  b.onBoundary.assign(std::size_t(m.NumberOfPoints()), 0);
  std::map<std::pair<Index, Index>, std::vector<Index>> edgeFaces;
  for (Index f = 0; f < b.faces; ++f)
  {
    const FaceRef& face = mesh.BoundaryFaces()[f];
    Index v[3];
    for (int j = 0; j < 3; ++j)
    {
      v[j] = mesh.FacePoint(face.cell, face.face, j);
      b.onBoundary[v[j]] = 1;
    }
    for (int j = 0; j < 3; ++j)
    {
      const Index a = v[j], c = v[(j + 1) % 3];
      edgeFaces[{ std::min(a, c), std::max(a, c) }].push_back(f);
    }
    const glm::dvec3 p0 = mesh.Point(v[0]);
    b.area += 0.5 * glm::length(glm::cross(mesh.Point(v[1]) - p0, mesh.Point(v[2]) - p0));
  }
  b.vertices = Index(std::count(b.onBoundary.begin(), b.onBoundary.end(), 1));
  b.edges = Index(edgeFaces.size());
  std::vector<Index> parent(static_cast<std::size_t>(b.faces));
  std::iota(parent.begin(), parent.end(), Index(0));
  for (const auto& e : edgeFaces)
  {
    if (e.second.size() != 2)
    {
      ++b.edgesNotSharedByTwo;
    }
    for (std::size_t k = 1; k < e.second.size(); ++k)
    {
      parent[FindRoot(parent, e.second[k])] = FindRoot(parent, e.second[0]);
    }
  }
  for (Index f = 0; f < b.faces; ++f)
  {
    b.components += FindRoot(parent, f) == f ? 1 : 0;
  }
  EXPECT_EQ(b.edgesNotSharedByTwo, 0)
    << "the boundary must be a closed 2-manifold surface (each boundary edge in two faces)";
  return b;
}

/// Number of pairs of points with identical coordinates (a seam that was not identified).
Index DuplicatePoints(const TetMeshData& m)
{
  std::vector<std::array<double, 3>> p(static_cast<std::size_t>(m.NumberOfPoints()));
  for (Index i = 0; i < m.NumberOfPoints(); ++i)
  {
    p[i] = { m.points[3 * i], m.points[3 * i + 1], m.points[3 * i + 2] };
  }
  std::sort(p.begin(), p.end());
  Index duplicates = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
  {
    duplicates += p[i] == p[i - 1] ? 1 : 0;
  }
  return duplicates;
}

bool StrictlyInside(const glm::dvec3& x, const glm::dvec3 p[4])
{
  return Orient3D(x, p[1], p[2], p[3]) > 0 && Orient3D(p[0], x, p[2], p[3]) > 0 &&
    Orient3D(p[0], p[1], x, p[3]) > 0 && Orient3D(p[0], p[1], p[2], x) > 0;
}

/// Number of cells that contain x strictly inside.
Index CellsContaining(const TetMeshData& m, const glm::dvec3& x)
{
  Index n = 0;
  for (Index t = 0; t < m.NumberOfCells(); ++t)
  {
    const glm::dvec3 p[4] = { CellPoint(m, t, 0), CellPoint(m, t, 1), CellPoint(m, t, 2),
      CellPoint(m, t, 3) };
    n += StrictlyInside(x, p) ? 1 : 0;
  }
  return n;
}

// ---- the trefoil, independently of the generator --------------------------------------------

glm::dvec3 Trefoil(double t)
{
  return { std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t), -std::sin(3 * t) };
}

glm::dvec3 TrefoilD1(double t)
{
  return { std::cos(t) + 4 * std::cos(2 * t), -std::sin(t) + 4 * std::sin(2 * t),
    -3 * std::cos(3 * t) };
}

glm::dvec3 TrefoilD2(double t)
{
  return { -std::sin(t) - 8 * std::sin(2 * t), -std::cos(t) + 8 * std::cos(2 * t),
    9 * std::sin(3 * t) };
}

double TrefoilLength()
{
  const int n = 20000; // periodic trapezoid rule: spectrally accurate
  double length = 0.0;
  for (int i = 0; i < n; ++i)
  {
    length += glm::length(TrefoilD1(2 * Pi * i / n));
  }
  return length * 2 * Pi / n;
}

/// Distance from x to the knot: dense sampling, then golden-section refinement near the best.
double DistanceToTrefoil(const glm::dvec3& x)
{
  const int n = 4000;
  int best = 0;
  double bestD = 1e300;
  for (int i = 0; i < n; ++i)
  {
    const double d = glm::length(x - Trefoil(2 * Pi * i / n));
    if (d < bestD)
    {
      bestD = d;
      best = i;
    }
  }
  double a = 2 * Pi * (best - 1) / n, b = 2 * Pi * (best + 1) / n;
  for (int k = 0; k < 60; ++k)
  {
    const double m1 = a + (b - a) * 0.382, m2 = a + (b - a) * 0.618;
    if (glm::length(x - Trefoil(m1)) < glm::length(x - Trefoil(m2)))
    {
      b = m2;
    }
    else
    {
      a = m1;
    }
  }
  return glm::length(x - Trefoil(0.5 * (a + b)));
}

// ---- three-tet helpers -----------------------------------------------------------------------

std::array<glm::dvec3, 4> Tet(const TetMeshData& m, Index t)
{
  return { CellPoint(m, t, 0), CellPoint(m, t, 1), CellPoint(m, t, 2), CellPoint(m, t, 3) };
}

/// Separating-axis test for two tets: face normals of both and all edge-edge cross products.
bool Separated(const std::array<glm::dvec3, 4>& a, const std::array<glm::dvec3, 4>& b)
{
  std::vector<glm::dvec3> axes;
  for (const auto* t : { &a, &b })
  {
    for (int f = 0; f < 4; ++f)
    {
      const auto& p = *t;
      axes.push_back(glm::cross(p[(f + 1) % 4] - p[f], p[(f + 2) % 4] - p[f]));
    }
  }
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
        for (int l = k + 1; l < 4; ++l)
        {
          axes.push_back(glm::cross(a[j] - a[i], b[l] - b[k]));
        }
  for (const glm::dvec3& axis : axes)
  {
    if (glm::length(axis) < 1e-12)
    {
      continue;
    }
    double loA = 1e300, hiA = -1e300, loB = 1e300, hiB = -1e300;
    for (int k = 0; k < 4; ++k)
    {
      loA = std::min(loA, glm::dot(axis, a[k]));
      hiA = std::max(hiA, glm::dot(axis, a[k]));
      loB = std::min(loB, glm::dot(axis, b[k]));
      hiB = std::max(hiB, glm::dot(axis, b[k]));
    }
    const double gap = 1e-9 * glm::length(axis);
    if (hiA < loB - gap || hiB < loA - gap)
    {
      return true;
    }
  }
  return false;
}

/// z interval of the vertical line through (x, y) inside tet p; false when the line misses it.
bool VerticalInterval(
  const std::array<glm::dvec3, 4>& p, double x, double y, double& lo, double& hi)
{
  lo = -1e300;
  hi = 1e300;
  for (int f = 0; f < 4; ++f)
  {
    const glm::dvec3& a = p[(f + 1) % 4];
    glm::dvec3 n = glm::cross(p[(f + 2) % 4] - a, p[(f + 3) % 4] - a);
    if (glm::dot(p[f] - a, n) > 0.0)
    {
      n = -n; // outward: away from the opposite vertex p[f]
    }
    // inside: n . ((x, y, z) - a) <= 0
    const double rest = n.x * (x - a.x) + n.y * (y - a.y) - n.z * a.z;
    if (n.z > 0.0)
    {
      hi = std::min(hi, -rest / n.z);
    }
    else if (n.z < 0.0)
    {
      lo = std::max(lo, -rest / n.z);
    }
    else if (rest > 0.0)
    {
      return false;
    }
  }
  return lo < hi;
}
} // namespace

// ---- validity of every generator at several sizes, with and without jitter --------------------

TEST(Generators, SphereDistanceCube)
{
  for (const Index target : { Index(1000), Index(20000) })
  {
    for (const double jitter : { 0.0, 0.25 })
    {
      const TetMeshData m = Make(GenerateSphereDistance, target, jitter, 3);
      const std::string what =
        "SphereDistance target " + std::to_string(target) + " jitter " + std::to_string(jitter);
      const BoundarySurface b = CheckMesh(m, what);
      const Index n = std::llround(std::cbrt(double(m.NumberOfCells()) / 5.0));
      EXPECT_EQ(m.NumberOfCells(), 5 * n * n * n) << what << ": n^3 hexes of five tets";
      EXPECT_EQ(m.NumberOfPoints(), (n + 1) * (n + 1) * (n + 1)) << what << ": (n+1)^3 points";
      EXPECT_EQ(b.faces, 12 * n * n) << what << ": 6 sides of n^2 squares, 2 triangles each";
      EXPECT_EQ(b.components, 1) << what << ": one boundary surface";
      EXPECT_EQ(b.EulerCharacteristic(), 2) << what << ": the boundary is a sphere";
      EXPECT_NEAR(b.area, 24.0, 1e-9) << what << ": the boundary is the cube's, 6 * 4";
      EXPECT_NEAR(TotalVolume(m), 8.0, 1e-9) << what << ": the cube [-1, 1]^3 has volume 8";
      for (Index p = 0; p < m.NumberOfPoints(); ++p)
      {
        ASSERT_EQ(m.scalars[p], std::abs(glm::length(Point(m, p)) - 0.6))
          << what << ": SphereDistance is | |x| - 0.6 | at point " << p;
      }
      EXPECT_EQ(m.scalarName, "SphereDistance") << "documented scalar name";
    }
  }
}

TEST(Generators, TrefoilTube)
{
  const double length = TrefoilLength();
  for (const Index target : { Index(1000), Index(20000) })
  {
    for (const double jitter : { 0.0, 0.25 })
    {
      const TetMeshData m = Make(GenerateTrefoilTube, target, jitter, 5);
      const std::string what =
        "TrefoilTube target " + std::to_string(target) + " jitter " + std::to_string(jitter);
      const BoundarySurface b = CheckMesh(m, what);
      EXPECT_EQ(b.components, 1) << what << ": one boundary surface";
      EXPECT_EQ(b.EulerCharacteristic(), 0)
        << what << ": the boundary is a torus (the tube closes on itself, genus 1)";
      EXPECT_EQ(b.faces, 2 * b.vertices) << what << ": a triangulated torus has F = 2 V";
      EXPECT_EQ(DuplicatePoints(m), 0)
        << what << ": the seam rings must be identified, not duplicated";
      // the cross-section is a polygon inscribed in the circle of radius R with at least 8
      // sides (area >= 2 sqrt 2 R^2); from 20 k cells on it has at least 16 (within 2.6 %)
      const double volume = TotalVolume(m);
      const double tube = Pi * TubeRadius * TubeRadius * length;
      EXPECT_LT(volume, 1.005 * tube) << what << ": the inscribed tube is not larger than pi R^2 L";
      EXPECT_GT(volume, 0.97 * 2.0 * std::sqrt(2.0) * TubeRadius * TubeRadius * length)
        << what << ": at least the octagonal tube's volume";
      if (target >= 20000)
      {
        EXPECT_NEAR(volume / tube, 1.0, 0.05) << what << ": volume ~ pi R^2 * curve length";
      }
      EXPECT_EQ(m.scalarName, "TubeField") << "documented scalar name";
      for (Index p = 0; p < m.NumberOfPoints(); ++p)
      {
        ASSERT_GE(m.scalars[p], -1e-12) << what << ": TubeField >= 0";
        ASSERT_LE(m.scalars[p], 2.0 + 1e-9) << what << ": TubeField <= 1 + 1";
      }
      if (target == 1000)
      {
        // Every surface vertex is at distance R from the knot (so no other part of the knot
        // comes closer: the tube is embedded), every other vertex closer than R.
        for (Index p = 0; p < m.NumberOfPoints(); ++p)
        {
          const double d = DistanceToTrefoil(Point(m, p));
          if (b.onBoundary[p])
          {
            ASSERT_NEAR(d, TubeRadius, 1e-6)
              << what << ": surface vertex " << p << " is on the tube";
          }
          else
          {
            ASSERT_LT(d, TubeRadius * (1 - 1e-3))
              << what << ": vertex " << p << " is inside the tube";
          }
        }
      }
    }
  }
}

TEST(Generators, TrefoilTubeIsEmbeddedAndItsFrameIsRegular)
{
  // The tube of radius R = 0.35 is embedded when R is below the reach of the curve: below the
  // smallest radius of curvature and below half the distance of any two far-apart parts.
  const int n = 1200;
  std::vector<glm::dvec3> c(n);
  std::vector<double> arc(n + 1, 0.0);
  double minimumCurvatureRadius = 1e300;
  double minimumAngleToZ = 90.0;
  for (int i = 0; i < n; ++i)
  {
    const double t = 2 * Pi * i / n;
    c[i] = Trefoil(t);
    const glm::dvec3 d1 = TrefoilD1(t), d2 = TrefoilD2(t);
    const double speed = glm::length(d1);
    minimumCurvatureRadius =
      std::min(minimumCurvatureRadius, speed * speed * speed / glm::length(glm::cross(d1, d2)));
    minimumAngleToZ = std::min(minimumAngleToZ, std::acos(std::abs(d1.z) / speed) * 180.0 / Pi);
    arc[i + 1] = arc[i] + glm::length(TrefoilD1(t)) * 2 * Pi / n;
  }
  const double length = arc[n];
  EXPECT_GT(minimumCurvatureRadius, 3 * TubeRadius)
    << "the knot bends gently compared with the tube radius (min radius of curvature ~1.29)";
  EXPECT_GE(minimumAngleToZ, 45.0 - 1e-9)
    << "the tangent stays >= 45 degrees away from +-z, so the frame projected from z is smooth";
  double closest = 1e300;
  for (int i = 0; i < n; ++i)
  {
    for (int j = i + 1; j < n; ++j)
    {
      const double separation = std::min(arc[j] - arc[i], length - (arc[j] - arc[i]));
      if (separation > 2.0)
      {
        closest = std::min(closest, glm::length(c[i] - c[j]));
      }
    }
  }
  EXPECT_GT(closest, 2 * TubeRadius * 1.5)
    << "far-apart parts of the knot stay well over 2 R apart (closest approach ~1.21)";
}

TEST(Generators, HeatSink)
{
  for (const Index target : { Index(1000), Index(20000) })
  {
    for (const double jitter : { 0.0, 0.25 })
    {
      const TetMeshData m = Make(GenerateHeatSink, target, jitter, 11);
      const std::string what =
        "HeatSink target " + std::to_string(target) + " jitter " + std::to_string(jitter);
      const BoundarySurface b = CheckMesh(m, what);
      EXPECT_EQ(b.components, 2) << what << ": outer surface and the closed cavity's surface";
      EXPECT_EQ(b.EulerCharacteristic(), 4) << what << ": two spheres (the fins add no genus)";
      // bottom 16, plate top between fins 16 - 5 * 1.6, plate sides 16, fins 5 * (2 * 8 + 1.6 +
      // 1.6), cavity 2 * 1 + 4 * 0.5
      EXPECT_NEAR(b.area, 16 + 8 + 16 + 96 + 4, 1e-9)
        << what << ": the surface area of plate, fins and cavity";
      EXPECT_NEAR(TotalVolume(m), 16 - 0.5 + 5 * 0.4 * 4 * 2, 1e-9)
        << what << ": plate 16 - cavity 1 * 1 * 0.5 + fins 5 * 0.4 * 4 * 2";
      EXPECT_EQ(DuplicatePoints(m), 0) << what << ": unused grid points are compacted away";
      EXPECT_EQ(m.scalarName, "Temperature") << "documented scalar name";
      for (Index p = 0; p < m.NumberOfPoints(); ++p)
      {
        ASSERT_GT(m.scalars[p], 0.0) << what << ": Temperature is positive";
        ASSERT_LE(m.scalars[p], 1.0) << what << ": Temperature is at most 1";
        if (m.points[3 * p + 2] == 0.0)
        {
          ASSERT_EQ(m.scalars[p], 1.0) << what << ": Temperature is 1 on the bottom";
        }
      }
    }
  }
  const TetMeshData m = Make(GenerateHeatSink, 1000);
  // (generic coordinates: on no grid plane, so strictly inside exactly one cell when solid)
  EXPECT_EQ(CellsContaining(m, { 2.0137, 1.9731, 0.5123 }), 0) << "the cavity's centre is empty";
  EXPECT_EQ(CellsContaining(m, { 2.0137, 1.9731, 0.1123 }), 1) << "the plate under it is solid";
  EXPECT_EQ(CellsContaining(m, { 2.0137, 1.9731, 0.8723 }), 1) << "the plate over it is solid";
  EXPECT_EQ(CellsContaining(m, { 0.6537, 1.9731, 2.0123 }), 0) << "the gap between fins is empty";
  EXPECT_EQ(CellsContaining(m, { 1.1137, 1.9731, 2.0123 }), 1) << "the second fin is solid";
  EXPECT_EQ(CellsContaining(m, { 1.1137, 1.9731, 3.0123 }), 0) << "nothing above the fins";
}

TEST(Generators, ThreeTetCycle)
{
  TetMeshData m;
  const Status st = GenerateThreeTetCycle(m);
  ASSERT_TRUE(st.IsOk()) << st.message;
  ASSERT_EQ(m.NumberOfCells(), 3) << "three tetrahedra";
  ASSERT_EQ(m.NumberOfPoints(), 12) << "twelve points, none shared";
  const BoundarySurface b = CheckMesh(m, "ThreeTetCycle");
  EXPECT_EQ(b.faces, 12) << "disjoint tets: every face is a boundary face";
  EXPECT_EQ(b.components, 3) << "three separate tets";
  EXPECT_EQ(m.scalarName, "CellIndex") << "documented scalar name";
  for (Index t = 0; t < 3; ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      EXPECT_EQ(m.scalars[m.tets[4 * t + k]], double(t)) << "CellIndex is the cell's index";
    }
  }

  for (Index a = 0; a < 3; ++a)
  {
    const Index c = (a + 1) % 3;
    const auto ta = Tet(m, a), tc = Tet(m, c);
    const std::string pair = "tets " + std::to_string(a) + " and " + std::to_string(c);
    EXPECT_TRUE(Separated(ta, tc)) << pair << " are disjoint (a separating plane exists)";
    for (int k = 0; k < 4; ++k)
    {
      EXPECT_FALSE(StrictlyInside(ta[k], tc.data())) << pair << ": no vertex inside the other";
      EXPECT_FALSE(StrictlyInside(tc[k], ta.data())) << pair << ": no vertex inside the other";
    }
    // their z ranges overlap, so no horizontal plane separates them ...
    double loA = 1e300, hiA = -1e300, loC = 1e300, hiC = -1e300;
    for (int k = 0; k < 4; ++k)
    {
      loA = std::min(loA, ta[k].z), hiA = std::max(hiA, ta[k].z);
      loC = std::min(loC, tc[k].z), hiC = std::max(hiC, tc[k].z);
    }
    EXPECT_LT(std::max(loA, loC), std::min(hiA, hiC)) << pair << ": overlapping z ranges";
    // ... and, looking down from +z, a is in front of (above) the next one c wherever both cover
    // the same (x, y); never the other way round
    Index overlap = 0, aAbove = 0, cAbove = 0;
    for (int i = 0; i <= 800; ++i)
    {
      for (int j = 0; j <= 800; ++j)
      {
        const double x = -2.0 + 4.0 * i / 800, y = -2.0 + 4.0 * j / 800;
        double la, ha, lc, hc;
        if (VerticalInterval(ta, x, y, la, ha) && VerticalInterval(tc, x, y, lc, hc))
        {
          ++overlap;
          aAbove += la > hc ? 1 : 0;
          cAbove += lc > ha ? 1 : 0;
        }
      }
    }
    EXPECT_GT(overlap, 0) << pair << ": their xy projections overlap";
    EXPECT_EQ(aAbove, overlap) << pair << ": tet " << a << " is above tet " << c
                               << " wherever both cover an (x, y)";
    EXPECT_EQ(cAbove, 0) << pair << ": never the reverse";
  }
}

// ---- sizes, determinism, jitter, options ----------------------------------------------------

TEST(Generators, SizeFollowsTarget)
{
  for (const NamedGenerator& g : SizedGenerators())
  {
    for (const Index target : { Index(1000), Index(20000), Index(200000) })
    {
      const TetMeshData m = Make(g.generate, target);
      const double ratio = double(m.NumberOfCells()) / double(target);
      EXPECT_GT(ratio, 1 / 1.5) << g.name << " target " << target << " gave " << m.NumberOfCells()
                                << " cells: within a factor 1.5";
      EXPECT_LT(ratio, 1.5) << g.name << " target " << target << " gave " << m.NumberOfCells()
                            << " cells: within a factor 1.5";
      if (target == 200000)
      {
        CheckMesh(m, std::string(g.name) + " target 200000");
      }
    }
  }
}

TEST(Generators, TinyTargetsStillGiveValidMeshes)
{
  for (const NamedGenerator& g : SizedGenerators())
  {
    for (const Index target : { Index(1), Index(7), Index(100), Index(500), Index(3000) })
    {
      const TetMeshData m = Make(g.generate, target, 0.25, 9);
      CheckMesh(m, std::string(g.name) + " target " + std::to_string(target) + " jitter 0.25");
    }
  }
}

TEST(Generators, Deterministic)
{
  for (const NamedGenerator& g : SizedGenerators())
  {
    const TetMeshData a = Make(g.generate, 5000, 0.2, 42);
    const TetMeshData b = Make(g.generate, 5000, 0.2, 42);
    EXPECT_TRUE(a.points == b.points) << g.name << ": same options, same points bit for bit";
    EXPECT_TRUE(a.tets == b.tets) << g.name << ": same options, same cells";
    EXPECT_TRUE(a.scalars == b.scalars) << g.name << ": same options, same scalars";
    EXPECT_EQ(std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(double)), 0)
      << g.name << ": bitwise identical coordinates";

    const TetMeshData c = Make(g.generate, 5000, 0.2, 43);
    EXPECT_TRUE(a.tets == c.tets) << g.name << ": the seed moves points, not the connectivity";
    EXPECT_FALSE(a.points == c.points) << g.name << ": another seed gives other jittered points";

    const TetMeshData r1 = Make(g.generate, 5000, 0.0, 42);
    const TetMeshData r2 = Make(g.generate, 5000, 0.0, 43);
    EXPECT_TRUE(r1.points == r2.points) << g.name << ": without jitter the seed does not matter";
  }
}

TEST(Generators, JitterMovesOnlyInteriorPointsWithinTheLimit)
{
  for (const NamedGenerator& g : SizedGenerators())
  {
    const TetMeshData regular = Make(g.generate, 4000);
    const TetMeshData jittered = Make(g.generate, 4000, 0.25, 77);
    ASSERT_EQ(regular.tets, jittered.tets) << g.name << ": jitter keeps the connectivity";
    const BoundarySurface b = CheckMesh(regular, g.name);
    // shortest edge at every point, in the regular mesh
    std::vector<double> spacing(std::size_t(regular.NumberOfPoints()), 1e300);
    for (Index t = 0; t < regular.NumberOfCells(); ++t)
    {
      for (int i = 0; i < 4; ++i)
      {
        for (int j = i + 1; j < 4; ++j)
        {
          const Index p = regular.tets[4 * t + i], q = regular.tets[4 * t + j];
          const double l = glm::length(Point(regular, p) - Point(regular, q));
          spacing[p] = std::min(spacing[p], l);
          spacing[q] = std::min(spacing[q], l);
        }
      }
    }
    Index interior = 0, moved = 0;
    for (Index p = 0; p < regular.NumberOfPoints(); ++p)
    {
      const double d = glm::length(Point(jittered, p) - Point(regular, p));
      if (b.onBoundary[p])
      {
        ASSERT_EQ(d, 0.0) << g.name << ": boundary point " << p << " must not move";
        continue;
      }
      ++interior;
      moved += d > 0.0 ? 1 : 0;
      ASSERT_LE(d, 0.25 * spacing[p] * (1 + 1e-12))
        << g.name << ": point " << p << " moved more than jitter * local spacing";
    }
    EXPECT_GT(interior, 0) << g.name << ": there are interior points at 4000 cells";
    EXPECT_GT(moved, interior * 9 / 10) << g.name << ": jitter moves (nearly) all interior points";
    CheckMesh(jittered, std::string(g.name) + " jittered");
    EXPECT_NEAR(TotalVolume(jittered), TotalVolume(regular), 1e-9 * TotalVolume(regular))
      << g.name << ": with a fixed boundary, jitter keeps the total volume";
  }
}

TEST(Generators, OutOfRangeOptionsAreClampedWithAWarning)
{
  for (const NamedGenerator& g : SizedGenerators())
  {
    GeneratorOptions o;
    o.targetCells = 0;
    TetMeshData m;
    Status st = g.generate(o, m);
    EXPECT_EQ(st.code, Status::Code::Warning) << g.name << ": targetCells 0 is clamped to 1";
    EXPECT_TRUE(st.HasResult()) << g.name << ": a clamped request still gives a mesh";
    CheckMesh(m, std::string(g.name) + " target 0");

    o.targetCells = 2000;
    o.jitter = 3.0;
    TetMeshData big;
    st = g.generate(o, big);
    EXPECT_EQ(st.code, Status::Code::Warning) << g.name << ": jitter 3 is clamped to 0.25";
    o.jitter = 0.25;
    TetMeshData quarter;
    EXPECT_TRUE(g.generate(o, quarter).IsOk()) << g.name << ": jitter 0.25 is in range";
    EXPECT_TRUE(big.points == quarter.points) << g.name << ": jitter 3 behaves as jitter 0.25";

    o.jitter = std::nan("");
    TetMeshData nan;
    st = g.generate(o, nan);
    EXPECT_EQ(st.code, Status::Code::Warning) << g.name << ": a NaN jitter is replaced by 0";
    o.jitter = 0.0;
    TetMeshData none;
    g.generate(o, none);
    EXPECT_TRUE(nan.points == none.points) << g.name << ": a NaN jitter behaves as no jitter";
  }
}

TEST(Generators, ByName)
{
  GeneratorOptions o;
  o.targetCells = 3000;
  o.jitter = 0.1;
  for (const NamedGenerator& g : SizedGenerators())
  {
    TetMeshData byName, direct;
    EXPECT_TRUE(GenerateByName(g.name, o, byName).IsOk()) << g.name << " is a valid name";
    g.generate(o, direct);
    EXPECT_TRUE(byName.points == direct.points && byName.tets == direct.tets)
      << g.name << ": GenerateByName dispatches to the same generator";
    EXPECT_EQ(byName.scalarName,
      g.name == std::string("TrefoilTube")  ? "TubeField"
        : g.name == std::string("HeatSink") ? "Temperature"
                                            : "SphereDistance")
      << g.name << ": scalar name";
  }
  TetMeshData cycle;
  EXPECT_TRUE(GenerateByName("ThreeTetCycle", o, cycle).IsOk()) << "ThreeTetCycle is valid";
  EXPECT_EQ(cycle.NumberOfCells(), 3) << "ThreeTetCycle ignores the size";

  TetMeshData bad = cycle;
  const Status st = GenerateByName("Sphere", o, bad);
  EXPECT_EQ(st.code, Status::Code::Error) << "an unknown name is an error";
  EXPECT_EQ(bad.NumberOfCells(), 0) << "an error leaves the output empty";
  for (const char* name : { "SphereDistance", "TrefoilTube", "HeatSink", "ThreeTetCycle" })
  {
    EXPECT_NE(st.message.find(name), std::string::npos)
      << "the error names the valid generator " << name << ": " << st.message;
  }
}

// Not run by default (seconds in Release, much longer in Debug): the 5 M-cell meshes.
// Run with --gtest_also_run_disabled_tests --gtest_filter='Generators.DISABLED_*'.
