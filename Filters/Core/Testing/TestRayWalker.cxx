// SPDX-License-Identifier: BSD-3-Clause
// Tests of gum::RayWalker: exact perturbed sides, hand-built meshes with rays through vertices,
// edges and faces, non-convex generated meshes (re-entry), rays starting inside, robustness.
#include "RayTestSupport.h"
#include "TestMeshes.h"

#include "gum/Generators.h"
#include "gum/Predicates.h"
#include "gum/RayWalker.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <vector>

using namespace gum;
using test::BoundaryCrossings;
using test::BoxLength;
using test::LengthFromCrossings;

namespace
{
constexpr double Inf = std::numeric_limits<double>::infinity();

double TotalLength(const std::vector<RaySegment>& segments)
{
  double l = 0.0;
  for (const RaySegment& s : segments)
  {
    l += s.tOut - s.tIn;
  }
  return l;
}

/// Segments are sorted, disjoint, of positive length, within [t0, t1].
void ExpectWellFormed(const std::vector<RaySegment>& segments, double t0, double t1)
{
  for (std::size_t k = 0; k < segments.size(); ++k)
  {
    EXPECT_GT(segments[k].tOut, segments[k].tIn);
    EXPECT_GE(segments[k].tIn, t0);
    EXPECT_LE(segments[k].tOut, t1);
    if (k > 0)
    {
      EXPECT_GE(segments[k].tIn, segments[k - 1].tOut - 1e-12);
    }
  }
}

/// Integer-valued orient determinant (exact for small integer input).
double OrientValue(
  const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& p, const glm::dvec3& q)
{
  return glm::dot(b - a, glm::cross(p - a, q - a));
}

/// The side the symbolic expansion predicts: the sign of the first nonzero coefficient of the
/// polynomial in e, from exact finite differences (orient is affine in A and in B).
int ExpandedSide(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& p, const glm::dvec3& q)
{
  const glm::dvec3 e[3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  const double o = OrientValue(a, b, p, q);
  auto dA = [&](int i) { return OrientValue(a + e[i], b, p, q) - o; };
  auto dB = [&](int j) { return OrientValue(a, b + e[j], p, q) - o; };
  auto dAB = [&](int i, int j) {
    return OrientValue(a + e[i], b + e[j], p, q) - OrientValue(a + e[i], b, p, q) -
      OrientValue(a, b + e[j], p, q) + o;
  };
  // powers: A (1, 2, 4), B (8, 16, 32); cross terms at the sums
  const double terms[] = { o, dA(0), dA(1), dA(2), dB(0), dAB(1, 0), dAB(2, 0), dB(1), dAB(0, 1),
    dAB(2, 1), dB(2), dAB(0, 2), dAB(1, 2) };
  for (double t : terms)
  {
    if (t != 0.0)
    {
      return t > 0 ? 1 : -1;
    }
  }
  return 0;
}
} // namespace

TEST(RayWalker, PerturbedSideMatchesSymbolicExpansion)
{
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> small(-2, 2);
  auto point = [&]() { return glm::dvec3(small(rng), small(rng), small(rng)); };
  int degenerate = 0;
  for (int k = 0; k < 20000; ++k)
  {
    glm::dvec3 a = point(), b = point(), p = point(), q = point();
    // force many degenerate configurations: q in the plane of (a, b, p), or on a line
    const int mode = k % 4;
    if (mode == 1)
    {
      q = a + double(small(rng)) * (b - a) + double(small(rng)) * (p - a);
    }
    else if (mode == 2)
    {
      q = p + double(small(rng)) * (b - a);
    }
    else if (mode == 3)
    {
      p = a + double(small(rng)) * (b - a);
      q = a + double(small(rng)) * (b - a);
    }
    if (a == b)
    {
      continue;
    }
    degenerate += OrientValue(a, b, p, q) == 0.0;
    const int expected = ExpandedSide(a, b, p, q);
    ASSERT_EQ(RayWalker::PerturbedSide(a, b, p, q), expected)
      << "a " << a.x << " " << a.y << " " << a.z << " b " << b.x << " " << b.y << " " << b.z
      << " p " << p.x << " " << p.y << " " << p.z << " q " << q.x << " " << q.y << " " << q.z;
    ASSERT_EQ(RayWalker::PerturbedSide(a, b, q, p), -expected) << "antisymmetric";
    ASSERT_EQ(expected == 0, p == q) << "zero only for coincident edge ends";
  }
  EXPECT_GT(degenerate, 5000) << "the test must exercise the degenerate branches";
}

TEST(RayWalker, SingleTetAnalytic)
{
  TetMeshData d = test::UnitTet();
  TetMesh m = d.View();
  RayWalker w(m);
  ASSERT_TRUE(w.Prepare().IsOk());
  std::vector<RaySegment> seg;
  // along +x at (y, z) = (0.2, 0.3): in at x = 0, out at x + y + z = 1, x = 0.5
  w.Walk({ -1.0, 0.2, 0.3 }, { 1.0, 0.0, 0.0 }, 0.0, Inf, seg);
  ASSERT_EQ(seg.size(), 1u);
  EXPECT_EQ(seg[0].cell, 0);
  EXPECT_NEAR(seg[0].tIn, 1.0, 1e-15);
  EXPECT_NEAR(seg[0].tOut, 1.5, 1e-15);
  // the same ray backwards
  w.Walk({ 2.0, 0.2, 0.3 }, { -1.0, 0.0, 0.0 }, 0.0, Inf, seg);
  ASSERT_EQ(seg.size(), 1u);
  EXPECT_NEAR(seg[0].tIn, 1.5, 1e-15);
  EXPECT_NEAR(seg[0].tOut, 2.0, 1e-15);
  // a miss
  w.Walk({ -1.0, 0.7, 0.7 }, { 1.0, 0.0, 0.0 }, 0.0, Inf, seg);
  EXPECT_TRUE(seg.empty());
  // clipped by tMin / tMax
  w.Walk({ -1.0, 0.2, 0.3 }, { 1.0, 0.0, 0.0 }, 1.1, 1.4, seg);
  ASSERT_EQ(seg.size(), 1u);
  EXPECT_DOUBLE_EQ(seg[0].tIn, 1.1);
  EXPECT_DOUBLE_EQ(seg[0].tOut, 1.4);
  // a non-unit direction: t is the parameter, not the length
  w.Walk({ -1.0, 0.2, 0.3 }, { 2.0, 0.0, 0.0 }, 0.0, Inf, seg);
  ASSERT_EQ(seg.size(), 1u);
  EXPECT_NEAR(seg[0].tIn, 0.5, 1e-15);
  EXPECT_NEAR(seg[0].tOut, 0.75, 1e-15);
}

TEST(RayWalker, SingleTetThroughVertexAndAlongEdge)
{
  TetMeshData d = test::UnitTet();
  TetMesh m = d.View();
  RayWalker w(m);
  ASSERT_TRUE(w.Prepare().IsOk());
  std::vector<RaySegment> seg;
  // through vertex 0 along (1, 1, 1): inside from the origin to (1/3, 1/3, 1/3)
  const glm::dvec3 diag = glm::normalize(glm::dvec3(1.0));
  w.Walk({ -1.0, -1.0, -1.0 }, diag, 0.0, Inf, seg);
  ASSERT_EQ(seg.size(), 1u);
  EXPECT_NEAR(seg[0].tIn, std::sqrt(3.0), 1e-14);
  EXPECT_NEAR(TotalLength(seg), std::sqrt(3.0) / 3.0, 1e-14);
  // only touching vertex 1 (1, 0, 0) from outside: no positive length
  w.Walk({ 1.0, -1.0, 0.0 }, { 0.0, 1.0, 0.0 }, 0.0, Inf, seg);
  EXPECT_NEAR(TotalLength(seg), 0.0, 1e-15);
  // through the midpoint of edge (1, 2) into the interior, from outside: enters at the edge
  const glm::dvec3 from(1.0, 1.0, -0.5), to(0.0, 0.0, 0.5);
  w.Walk(from, glm::normalize(to - from), 0.0, Inf, seg);
  ASSERT_EQ(seg.size(), 1u);
  // enters at (0.5, 0.5, 0) (edge), leaves through face x = 0 ... at the point where the line
  // meets the first of x = 0, y = 0: (0, 0, 0.5) (edge 0-3's midpoint)
  EXPECT_NEAR(seg[0].tIn, glm::length(glm::dvec3(0.5, 0.5, 0.0) - from), 1e-14);
  EXPECT_NEAR(TotalLength(seg), glm::length(glm::dvec3(0.5, 0.5, -0.5)), 1e-14);
}

TEST(RayWalker, TwoTetsThroughSharedFaceAndItsEdges)
{
  TetMeshData d = test::TwoTets();
  TetMesh m = d.View();
  RayWalker w(m);
  ASSERT_TRUE(w.Prepare().IsOk());
  std::vector<RaySegment> seg;
  // from the origin (apex of cell 0) to (1, 1, 1) (apex of cell 1): through the shared face's
  // centroid (1/3, 1/3, 1/3), vertex to vertex
  const glm::dvec3 dir = glm::normalize(glm::dvec3(1.0));
  w.Walk({ -1.0, -1.0, -1.0 }, dir, 0.0, Inf, seg);
  ASSERT_EQ(seg.size(), 2u);
  EXPECT_EQ(seg[0].cell, 0);
  EXPECT_EQ(seg[1].cell, 1);
  EXPECT_DOUBLE_EQ(seg[0].tOut, seg[1].tIn);
  EXPECT_NEAR(TotalLength(seg), std::sqrt(3.0), 1e-14);
  EXPECT_NEAR(seg[0].tOut, std::sqrt(3.0) * 4.0 / 3.0, 1e-14);
  // through the shared edge (1, 2) midpoint (0.5, 0.5, 0), from cell 0's side to cell 1's:
  // (0.4, 0.4, 0) is in cell 0's face z = 0 ... use a line crossing the edge transversally
  const glm::dvec3 from(0.25, 0.25, 0.25), to(0.75, 0.75, -0.25);
  w.Walk(from - 2.0 * (to - from), glm::normalize(to - from), 0.0, Inf, seg);
  // inside cell 0 from its face y = 0 ... the analytic length inside the union equals the
  // length inside cell 0 (the line leaves the union at the edge)
  double inside = 0.0;
  for (const RaySegment& s : seg)
  {
    inside += s.tOut - s.tIn;
    EXPECT_EQ(s.cell, 0) << "the line only touches cell 1 at the edge";
  }
  // cell 0 is x, y, z >= 0, x + y + z <= 1; the line p(u) = from + u (to - from) has
  // x = y = 0.25 + 0.5 u, z = 0.25 - 0.5 u: inside for u in [-0.5 (x = 0), 0.5 (z = 0 and
  // x + y + z = 1 at once)], length |to - from|
  EXPECT_NEAR(inside, glm::length(to - from), 1e-14);
}

TEST(RayWalker, BlockRaysThroughVerticesEdgesAndFaces)
{
  TetMeshData d = test::Block(5, 4, 3); // [0,4] x [0,3] x [0,2]
  TetMesh m = d.View();
  RayWalker w(m);
  ASSERT_TRUE(w.Prepare().IsOk());
  const glm::dvec3 lo(0.0), hi(4.0, 3.0, 2.0);
  std::vector<RaySegment> seg;
  std::vector<std::pair<glm::dvec3, glm::dvec3>> rays;
  // along grid lines (through every vertex on them), inside faces, through edges and along
  // boundary edges and faces, and face / space diagonals through vertices
  for (double y : { 0.0, 1.0, 2.0, 3.0, 1.5 })
  {
    for (double z : { 0.0, 1.0, 2.0, 0.5 })
    {
      rays.push_back({ { -1.0, y, z }, { 1.0, 0.0, 0.0 } });
      rays.push_back({ { 5.0, y, z }, { -1.0, 0.0, 0.0 } });
    }
  }
  for (double x : { 0.0, 1.0, 2.5, 4.0 })
  {
    rays.push_back({ { x, -1.0, 1.0 }, { 0.0, 1.0, 0.0 } });
    rays.push_back({ { x, 1.0, -1.0 }, { 0.0, 0.0, 1.0 } });
  }
  rays.push_back({ { -1.0, -1.0, -1.0 }, glm::normalize(glm::dvec3(1.0)) });
  rays.push_back({ { -1.0, -1.0, 0.0 }, glm::normalize(glm::dvec3(1.0, 1.0, 0.0)) });
  rays.push_back({ { -1.0, 0.0, -1.0 }, glm::normalize(glm::dvec3(1.0, 0.0, 1.0)) });
  rays.push_back({ { 5.0, 4.0, 3.0 }, glm::normalize(glm::dvec3(-1.0)) });
  rays.push_back({ { -2.0, 1.0, -1.0 }, glm::normalize(glm::dvec3(2.0, 0.0, 1.0)) });
  for (const auto& r : rays)
  {
    w.Walk(r.first, r.second, -Inf, Inf, seg);
    ExpectWellFormed(seg, -Inf, Inf);
    const double expected = BoxLength(r.first, r.second, lo, hi);
    // a ray along the boundary (e.g. y = 0) may pass just outside or just inside: 0 or full
    const bool onBoundary = (r.second.x == 0.0 && (r.first.x == 0.0 || r.first.x == 4.0)) ||
      (r.second.y == 0.0 && (r.first.y == 0.0 || r.first.y == 3.0)) ||
      (r.second.z == 0.0 && (r.first.z == 0.0 || r.first.z == 2.0));
    const double got = TotalLength(seg);
    if (onBoundary)
    {
      EXPECT_TRUE(std::abs(got) < 1e-12 || std::abs(got - expected) < 1e-12)
        << "boundary ray " << r.first.x << " " << r.first.y << " " << r.first.z << ": " << got;
    }
    else
    {
      EXPECT_NEAR(got, expected, 1e-12)
        << "ray " << r.first.x << " " << r.first.y << " " << r.first.z << " dir " << r.second.x
        << " " << r.second.y << " " << r.second.z;
    }
    std::set<Index> cells;
    for (const RaySegment& s : seg)
    {
      EXPECT_TRUE(cells.insert(s.cell).second) << "a cell met twice";
    }
  }
}

TEST(RayWalker, BlockRandomRaysOrthoAndFromInside)
{
  TetMeshData d = test::Block(6, 5, 4, HexSplit::Six);
  TetMesh m = d.View();
  ASSERT_TRUE(m.BuildAdjacency().IsOk()); // the caller's adjacency is used as it is
  RayWalker w(m);
  ASSERT_TRUE(w.Prepare().IsOk());
  EXPECT_EQ(&w.Mesh(), &m);
  const glm::dvec3 lo(0.0), hi(5.0, 4.0, 3.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<RaySegment> seg;
  for (int k = 0; k < 300; ++k)
  {
    const glm::dvec3 dir = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
    // origins inside (the walk starts behind them) and outside; t ranges clipped
    const glm::dvec3 jitter(u(rng), u(rng), u(rng));
    const glm::dvec3 origin = k % 2 ? glm::dvec3(2.5, 2.0, 1.5) + glm::dvec3(2.0, 1.5, 1.0) * jitter
                                    : glm::dvec3(2.5, 2.0, 1.5) - 8.0 * dir + jitter;
    const double t0 = k % 3 == 0 ? 0.0 : -Inf;
    const double t1 = k % 5 == 0 ? 2.0 : Inf;
    w.Walk(origin, dir, t0, t1, seg);
    ExpectWellFormed(seg, t0, t1);
    EXPECT_NEAR(TotalLength(seg), BoxLength(origin, dir, lo, hi, t0, t1), 1e-12);
  }
}

TEST(RayWalker, HeatSinkLeavesAndReentersThroughFins)
{
  GeneratorOptions o;
  o.targetCells = 20000;
  TetMeshData d;
  ASSERT_TRUE(GenerateHeatSink(o, d).HasResult());
  TetMesh m = d.View();
  RayWalker w(m); // builds its own adjacency
  ASSERT_TRUE(w.Prepare().IsOk());
  EXPECT_NE(&w.Mesh(), &m);
  std::vector<RaySegment> seg;
  WalkStatistics stats;
  // across the five fins (x in [0, .4], [.9, 1.3], [1.8, 2.2], [2.7, 3.1], [3.6, 4]) at z = 2.1
  w.Walk({ -1.0, 1.234, 2.1 }, { 1.0, 0.0, 0.0 }, 0.0, Inf, seg, &stats);
  EXPECT_EQ(stats.entries, 5);
  EXPECT_NEAR(TotalLength(seg), 2.0, 1e-12);
  ExpectWellFormed(seg, 0.0, Inf);
  // along a fin's face plane x = 0.4 (edge-on boundary faces) and through the fin's top edge
  w.Walk({ 0.4, -1.0, 2.0 }, { 0.0, 1.0, 0.0 }, 0.0, Inf, seg);
  EXPECT_TRUE(std::abs(TotalLength(seg)) < 1e-12 || std::abs(TotalLength(seg) - 4.0) < 1e-12);
  // down through the cavity [1.5, 2.5]^2 x [0.25, 0.75] and the middle fin
  w.Walk({ 2.0, 2.01, 4.0 }, { 0.0, 0.0, -1.0 }, 0.0, Inf, seg);
  EXPECT_NEAR(TotalLength(seg), 2.0 + 0.25 + 0.25, 1e-12);
  ASSERT_FALSE(seg.empty());
  EXPECT_NEAR(seg.back().tOut, 4.0, 1e-12);

  // random oblique rays against the analytic solid: plate - cavity + fins
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 200; ++k)
  {
    const glm::dvec3 target(4.0 * u(rng), 4.0 * u(rng), 3.0 * u(rng));
    const glm::dvec3 away(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    const glm::dvec3 from = target + 10.0 * glm::normalize(away);
    const glm::dvec3 dir = glm::normalize(target - from);
    double expected = BoxLength(from, dir, { 0, 0, 0 }, { 4, 4, 1 }) -
      BoxLength(from, dir, { 1.5, 1.5, 0.25 }, { 2.5, 2.5, 0.75 });
    for (int f = 0; f < 5; ++f)
    {
      expected += BoxLength(from, dir, { 0.9 * f, 0, 1 }, { 0.9 * f + 0.4, 4, 3 });
    }
    w.Walk(from, dir, 0.0, Inf, seg);
    ExpectWellFormed(seg, 0.0, Inf);
    EXPECT_NEAR(TotalLength(seg), expected, 1e-11) << "ray " << k;
  }
}

TEST(RayWalker, TrefoilMatchesBoundaryIntersections)
{
  GeneratorOptions o;
  o.targetCells = 20000;
  o.jitter = 0.15;
  o.seed = 5;
  TetMeshData d;
  ASSERT_TRUE(GenerateTrefoilTube(o, d).HasResult());
  TetMesh m = d.View();
  ASSERT_TRUE(m.BuildAdjacency().HasResult());
  RayWalker w(m);
  ASSERT_TRUE(w.Prepare().HasResult());
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<RaySegment> seg;
  int reentering = 0;
  for (int k = 0; k < 150; ++k)
  {
    const glm::dvec3 target(2.5 * u(rng), 2.5 * u(rng), 0.8 * u(rng));
    const glm::dvec3 dir = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
    const glm::dvec3 from = target - 8.0 * dir;
    const std::vector<double> ts = BoundaryCrossings(m, from, dir);
    ASSERT_EQ(ts.size() % 2, 0u) << "ray " << k << " is not in general position";
    reentering += ts.size() >= 4;
    WalkStatistics stats;
    w.Walk(from, dir, 0.0, Inf, seg, &stats);
    ExpectWellFormed(seg, 0.0, Inf);
    EXPECT_EQ(std::size_t(stats.entries), ts.size() / 2);
    EXPECT_NEAR(TotalLength(seg), LengthFromCrossings(ts, 0.0, Inf), 1e-10) << "ray " << k;
    // from inside: start at the target with tMin = 0
    w.Walk(target, dir, 0.0, Inf, seg);
    EXPECT_NEAR(TotalLength(seg), LengthFromCrossings(ts, 8.0, Inf), 1e-10) << "ray " << k;
  }
  EXPECT_GT(reentering, 10) << "rays must leave and re-enter the knot";
}

TEST(RayWalker, NonManifoldFaceIsWalkedOnBothSides)
{
  // cells 0 and 1 on opposite sides of the triangle (1, 2, 3), cell 2 on cell 1's side,
  // overlapping it: the triangle is shared by three cells
  TetMeshData d;
  d.points = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 0.8, 0.8, 0.8 };
  d.tets = { 0, 1, 2, 3, 4, 1, 3, 2, 5, 1, 3, 2 };
  d.scalars = { 0, 0, 0, 0, 0, 0 };
  TetMesh m = d.View();
  RayWalker w(m);
  const Status st = w.Prepare();
  EXPECT_EQ(st.code, Status::Code::Warning) << st.message;
  std::vector<RaySegment> seg;
  WalkStatistics stats;
  const glm::dvec3 dir = glm::normalize(glm::dvec3(1.0, 1.0, 1.0));
  const glm::dvec3 from = glm::dvec3(0.3, 0.3, 0.3) - 2.0 * dir;
  w.Walk(from, dir, 0.0, Inf, seg, &stats);
  // cells 1 and 2 overlap, so their segments overlap too: only the order is checked
  for (std::size_t k = 1; k < seg.size(); ++k)
  {
    EXPECT_LE(seg[k - 1].tIn, seg[k].tIn);
  }
  // along x = y = z, through vertices 0, 5 and 4 and the shared face's centroid: cell 0 from
  // the origin to the face (1/3 each), cell 1 on to (1, 1, 1), cell 2 on to (0.8, 0.8, 0.8):
  // both overlapping cells are reported
  std::set<Index> cells;
  double l[3] = { 0, 0, 0 };
  for (const RaySegment& s : seg)
  {
    cells.insert(s.cell);
    l[s.cell] += s.tOut - s.tIn;
  }
  EXPECT_EQ(cells.size(), 3u);
  EXPECT_NEAR(l[0], std::sqrt(3.0) / 3.0, 1e-12);
  EXPECT_NEAR(l[1], std::sqrt(3.0) * 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(l[2], std::sqrt(3.0) * (0.8 - 1.0 / 3.0), 1e-12);
  EXPECT_EQ(stats.stuck, 0);
}

TEST(RayWalker, DegenerateAndFoldedMeshesTerminate)
{
  // a flat cell (four coplanar points) alone, and glued to a positive cell
  {
    TetMeshData d;
    d.points = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0.3, 0.3, 1 };
    d.tets = { 0, 1, 2, 3, 0, 1, 2, 4 };
    d.scalars = { 0, 0, 0, 0, 0 };
    TetMesh m = d.View();
    RayWalker w(m);
    EXPECT_EQ(w.Prepare().code, Status::Code::Warning);
    std::vector<RaySegment> seg;
    WalkStatistics stats;
    for (const glm::dvec3& o : { glm::dvec3(0.2, 0.2, 2.0), glm::dvec3(0.7, 0.7, 2.0),
           glm::dvec3(0.5, 0.5, 2.0), glm::dvec3(0.0, 0.0, 2.0) })
    {
      w.Walk(o, { 0.0, 0.0, -1.0 }, 0.0, Inf, seg, &stats);
      ExpectWellFormed(seg, 0.0, Inf);
      for (const RaySegment& s : seg)
      {
        EXPECT_EQ(s.cell, 1) << "the flat cell has no positive length";
      }
    }
    EXPECT_LE(stats.steps, 4 * 8);
  }
  // folded: TwoTets with the apex of the second cell moved through the shared face, so that
  // cell 1 is inverted and overlaps cell 0; both walks get stuck at the fold and end
  {
    TetMeshData d;
    d.points = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.1, 0.1, 0.1 };
    d.tets = { 0, 1, 2, 3, 4, 1, 3, 2 };
    d.scalars = { 0, 0, 0, 0, 0 };
    TetMesh m = d.View();
    RayWalker w(m);
    EXPECT_EQ(w.Prepare().code, Status::Code::Warning) << "an inverted cell";
    std::vector<RaySegment> seg;
    WalkStatistics stats;
    const glm::dvec3 dir = glm::normalize(glm::dvec3(1.0, 0.9, 1.1));
    w.Walk(glm::dvec3(0.2) - dir, dir, 0.0, Inf, seg, &stats);
    EXPECT_LE(stats.steps, 6);
    EXPECT_EQ(stats.entries, 2);
    EXPECT_EQ(stats.stuck, 2);
    ASSERT_EQ(seg.size(), 2u) << "both overlapping cells are reported";
    EXPECT_LE(seg[0].tIn, seg[1].tIn) << "merged in order of tIn";
  }
  // repeated point ids: faces of a collapsed cell are never crossed
  {
    TetMeshData d = test::UnitTet();
    d.tets = { 0, 1, 2, 3, 0, 0, 1, 2 };
    TetMesh m = d.View();
    RayWalker w(m);
    w.Prepare();
    std::vector<RaySegment> seg;
    w.Walk({ 0.2, 0.2, -1.0 }, { 0.0, 0.0, 1.0 }, 0.0, Inf, seg);
    EXPECT_NEAR(TotalLength(seg), 0.6, 1e-14);
  }
}

TEST(RayWalker, BadInputGivesNoSegments)
{
  TetMeshData d = test::UnitTet();
  TetMesh m = d.View();
  RayWalker w(m);
  std::vector<RaySegment> seg{ { 0, 0.0, 1.0 } };
  w.Walk({ -1.0, 0.2, 0.3 }, { 1.0, 0.0, 0.0 }, 0.0, Inf, seg);
  EXPECT_TRUE(seg.empty()) << "not prepared";
  ASSERT_TRUE(w.Prepare().IsOk());
  w.Walk({ -1.0, 0.2, 0.3 }, { 0.0, 0.0, 0.0 }, 0.0, Inf, seg);
  EXPECT_TRUE(seg.empty());
  w.Walk({ -1.0, std::nan(""), 0.3 }, { 1.0, 0.0, 0.0 }, 0.0, Inf, seg);
  EXPECT_TRUE(seg.empty());
  w.Walk({ -1.0, 0.2, 0.3 }, { 1.0, 0.0, 0.0 }, 2.0, 1.0, seg);
  EXPECT_TRUE(seg.empty());
  TetMeshData bad = test::UnitTet();
  bad.points[4] = std::numeric_limits<double>::infinity();
  TetMesh mb = bad.View();
  RayWalker wb(mb);
  EXPECT_EQ(wb.Prepare().code, Status::Code::Error);
  TetMeshData ids = test::UnitTet();
  ids.tets[2] = 7;
  TetMesh mi = ids.View();
  RayWalker wi(mi);
  EXPECT_EQ(wi.Prepare().code, Status::Code::Error);
}
