// SPDX-License-Identifier: BSD-3-Clause
// Tests of gum::VisibilitySorter: known orders on hand-built meshes, exactness on convex acyclic
// meshes (checked by the ray oracle over random viewpoints, orthographic and perspective),
// Williams' three-tetrahedron cycle found as one cluster, MPVONC against the centroid sort on
// non-convex meshes, convexified meshes (imaginary cells), the visibility mask, the cache, and
// degenerate input.
#include "SortOracle.h"
#include "SortTestSupport.h"
#include "TestMeshes.h"

#include "gum/Predicates.h"
#include "gum/VisibilityPredicates.h"
#include "gum/VisibilitySort.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

using namespace gum;
using namespace gum::sorttest;

namespace
{
const SortMethod GraphMethods[] = { SortMethod::MpvoBfs, SortMethod::MpvoDfs, SortMethod::Mpvoc,
  SortMethod::Mpvonc, SortMethod::Mpvoncc };
const SortMethod AllMethods[] = { SortMethod::MpvoBfs, SortMethod::MpvoDfs, SortMethod::Mpvoc,
  SortMethod::Mpvonc, SortMethod::Mpvoncc, SortMethod::Centroid };

VisibilitySortResult SortWith(TetMesh& mesh, const Camera& camera, SortMethod method,
  Status* status = nullptr, OcclusionConstraints occlusion = OcclusionConstraints::Auto)
{
  VisibilitySortOptions o;
  o.method = method;
  o.occlusion = occlusion;
  VisibilitySortResult r;
  const Status st = SortCells(mesh, camera, o, r);
  if (status)
  {
    *status = st;
  }
  EXPECT_TRUE(st.HasResult()) << SortMethodName(method) << ": " << st.message;
  return r;
}

Camera LookFrom(const glm::dvec3& position, const glm::dvec3& focal, bool parallel)
{
  Camera c;
  c.position = position;
  c.focalPoint = focal;
  c.viewUp =
    std::fabs(glm::normalize(focal - position).z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  c.parallel = parallel;
  return c;
}

/// Positions in `order` (-1 for absent cells).
std::vector<Index> Ranks(const std::vector<Index>& order, Index n)
{
  std::vector<Index> rank(std::size_t(n), -1);
  for (std::size_t r = 0; r < order.size(); ++r)
  {
    rank[order[r]] = Index(r);
  }
  return rank;
}

/**
 * Independent check of phase III: every shared face's behind relation, computed here directly
 * with gum::Orient3D (the eye's side of the face plane), is respected by the order. Returns the
 * number of faces whose two cells are in the wrong order.
 */
Index FaceRelationsViolated(TetMesh& mesh, const Camera& camera, const std::vector<Index>& order)
{
  mesh.BuildAdjacency();
  const std::vector<Index> rank = Ranks(order, mesh.NumberOfCells());
  Index wrong = 0;
  for (Index t = 0; t < mesh.NumberOfCells(); ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Index u = mesh.Neighbor(t, i);
      if (u <= t)
      {
        continue;
      }
      const glm::dvec3 a = mesh.Point(mesh.FacePoint(t, i, 0));
      const glm::dvec3 b = mesh.Point(mesh.FacePoint(t, i, 1));
      const glm::dvec3 c = mesh.Point(mesh.FacePoint(t, i, 2));
      const glm::dvec3 opposite = mesh.CellPoint(t, TetMesh::OppositeVertex[i]);
      // a far eye for the parallel case: the sign is the same for all but edge-on faces
      const glm::dvec3 eye = camera.parallel
        ? camera.focalPoint - 1e6 * glm::normalize(camera.focalPoint - camera.position)
        : camera.position;
      const int eyeSide = Orient3D(a, b, c, eye);
      const int cellSide = Orient3D(a, b, c, opposite);
      if (eyeSide == 0 || cellSide == 0)
      {
        continue;
      }
      // eye on the other side than t: t is behind u, so t must come first (back to front)
      const bool tBehind = eyeSide != cellSide;
      if ((tBehind && rank[t] > rank[u]) || (!tBehind && rank[u] > rank[t]))
      {
        ++wrong;
      }
    }
  }
  return wrong;
}

struct ViolationTotals
{
  Index violated = 0;
  Index hit = 0;
  double Rate() const { return hit ? double(violated) / double(hit) : 0.0; }
};

/// Sorts with `method` from `views` random viewpoints and counts oracle violations.
ViolationTotals OracleOverViews(TetMeshData& data, SortMethod method, bool parallel, int views,
  int pixels, std::uint64_t seed, OcclusionConstraints occlusion = OcclusionConstraints::Auto,
  const VisibilitySortCells& cells = VisibilitySortCells(), Index* cycles = nullptr)
{
  TetMesh mesh = data.View();
  VisibilitySorter sorter;
  sorter.SetMesh(&mesh, 1);
  VisibilitySortOptions o;
  o.method = method;
  o.occlusion = occlusion;
  sorter.SetOptions(o);
  sorter.SetCells(cells);
  EXPECT_TRUE(sorter.Prepare().HasResult());
  SortOracle oracle(mesh);
  EXPECT_TRUE(oracle.Prepare().HasResult());
  const Bounds b = BoundsOf(data);
  Random random(seed);
  ViolationTotals totals;
  for (int v = 0; v < views; ++v)
  {
    const Camera camera = RandomCamera(random, b, parallel, pixels);
    const Status st = sorter.Sort(camera);
    EXPECT_TRUE(st.HasResult()) << st.message;
    if (cycles)
    {
      *cycles += sorter.Result().statistics.cycles;
    }
    SortOracleReport report;
    EXPECT_TRUE(oracle.Check(camera, sorter.Result(), false, SortOracleOptions(), report).IsOk());
    EXPECT_EQ(report.stuckWalks, 0);
    totals.violated += report.violatedPixels;
    totals.hit += report.pixelsHit;
  }
  return totals;
}
} // namespace

// ---- exact signs -----------------------------------------------------------------------------

TEST(VisibilityPredicates, FilteredSignsAreExactNearDegeneracy)
{
  // triangles on a plane and eyes / directions (almost) in it: the floating-point determinant
  // is pure rounding noise, the static filter must hand over to exact arithmetic
  Random random(77);
  std::int64_t fallbacks = 0;
  int mismatches = 0, nonzero = 0;
  auto onPlane = [&](double u, double v) {
    return glm::dvec3(1000.0 + u, 2000.0 + v, 0.1 * (1000.0 + u) + 0.3 * (2000.0 + v) + 0.7);
  };
  for (int k = 0; k < 20000; ++k)
  {
    const glm::dvec3 a = onPlane(random.Next(), random.Next());
    const glm::dvec3 b = onPlane(random.Next(), random.Next());
    const glm::dvec3 c = onPlane(random.Next(), random.Next());
    const glm::dvec3 e = onPlane(50.0 * random.Next() - 25.0, 50.0 * random.Next() - 25.0);
    const glm::dvec3 d = onPlane(random.Next(), random.Next()) - a; // a direction in the plane
    const int exactPoint = Orient3D(a, b, c, e);
    const int exactDirection = OrientDirection3DExact(a, b, c, d);
    mismatches += visibility::Orient3DFiltered(a, b, c, e, fallbacks) != exactPoint;
    mismatches += visibility::OrientDirectionFiltered(a, b, c, d, fallbacks) != exactDirection;
    nonzero += exactPoint != 0;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(fallbacks, 1000) << "the configurations must reach the exact fallback";
  EXPECT_GT(nonzero, 1000) << "rounding makes most of them non-coplanar";
  // far from degenerate: no fallback
  fallbacks = 0;
  EXPECT_EQ(visibility::Orient3DFiltered(glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0),
              glm::dvec3(0, 1, 0), glm::dvec3(0.2, 0.3, 1.0), fallbacks),
    1);
  EXPECT_EQ(visibility::OrientDirectionFiltered(glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0),
              glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1), fallbacks),
    -1);
  EXPECT_EQ(fallbacks, 0);
  EXPECT_EQ(
    visibility::Orient3DFiltered(glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0),
      glm::dvec3(std::numeric_limits<double>::quiet_NaN(), 0, 0), fallbacks),
    0)
    << "NaN gives 0, never an exception";
}

// ---- known orders ---------------------------------------------------------------------------

TEST(VisibilitySort, TwoTetsKnownOrderEveryMethodBothProjections)
{
  TetMeshData data = test::TwoTets(); // cell 0 apex at the origin, cell 1 apex at (1, 1, 1)
  TetMesh mesh = data.View();
  const glm::dvec3 centre(0.5, 0.5, 0.5);
  for (bool parallel : { false, true })
  {
    for (SortMethod method : AllMethods)
    {
      // eye on cell 1's side: cell 0 is behind, composited first
      std::vector<Index> order =
        SortWith(mesh, LookFrom(glm::dvec3(4, 4, 4.5), centre, parallel), method).order;
      EXPECT_EQ(order, (std::vector<Index>{ 0, 1 })) << SortMethodName(method) << parallel;
      order = SortWith(mesh, LookFrom(glm::dvec3(-3, -3.5, -3), centre, parallel), method).order;
      EXPECT_EQ(order, (std::vector<Index>{ 1, 0 })) << SortMethodName(method) << parallel;
    }
  }
}

TEST(VisibilitySort, FrontToBackIsTheReverse)
{
  TetMeshData data = SphereMesh(1500);
  TetMesh mesh = data.View();
  const Camera camera = LookFrom(glm::dvec3(3, 1, 2), glm::dvec3(0.0), false);
  VisibilitySortOptions o;
  VisibilitySortResult backToFront, frontToBack;
  ASSERT_TRUE(SortCells(mesh, camera, o, backToFront).HasResult());
  o.frontToBack = true;
  ASSERT_TRUE(SortCells(mesh, camera, o, frontToBack).HasResult());
  std::reverse(frontToBack.order.begin(), frontToBack.order.end());
  EXPECT_EQ(backToFront.order, frontToBack.order);
}

TEST(VisibilitySort, OrderRespectsEveryFaceRelation)
{
  // phase III against phase II computed independently (plain gum::Orient3D per face)
  TetMeshData data = SphereMesh(3000, 0.2);
  TetMesh mesh = data.View();
  const Bounds b = BoundsOf(data);
  Random random(11);
  for (int v = 0; v < 6; ++v)
  {
    for (bool parallel : { false, true })
    {
      const Camera camera = RandomCamera(random, b, parallel, 8);
      for (SortMethod method : { SortMethod::MpvoBfs, SortMethod::MpvoDfs, SortMethod::Mpvoc })
      {
        const VisibilitySortResult r = SortWith(mesh, camera, method);
        ASSERT_TRUE(IsPartialPermutation(r.order, mesh.NumberOfCells(), mesh.NumberOfCells()));
        EXPECT_EQ(FaceRelationsViolated(mesh, camera, r.order), 0)
          << SortMethodName(method) << " view " << v << (parallel ? " parallel" : "");
        EXPECT_EQ(r.statistics.cycles, 0);
        EXPECT_GT(r.statistics.sharedFaces, mesh.NumberOfCells());
      }
    }
  }
}

// ---- exactness on convex acyclic meshes (the oracle) ----------------------------------------

TEST(VisibilitySort, ConvexSphereMeshZeroViolations)
{
  TetMeshData data = SphereMesh(3000, 0.15);
  for (bool parallel : { false, true })
  {
    for (SortMethod method : { SortMethod::MpvoBfs, SortMethod::MpvoDfs, SortMethod::Mpvoc })
    {
      Index cycles = 0;
      const ViolationTotals t = OracleOverViews(data, method, parallel, 20, 40, 21,
        OcclusionConstraints::Auto, VisibilitySortCells(), &cycles);
      EXPECT_GT(t.hit, 20 * 400);
      EXPECT_EQ(t.violated, 0) << SortMethodName(method) << (parallel ? " parallel" : "");
      EXPECT_EQ(cycles, 0);
    }
  }
}

TEST(VisibilitySort, ConvexCurvilinearGridZeroViolations)
{
  TetMeshData data = CurvilinearMesh(9, 0.25);
  {
    TetMesh mesh = data.View();
    for (std::int8_t o : mesh.ComputeOrientations())
    {
      ASSERT_EQ(o, 1) << "the warp must keep every cell positive";
    }
  }
  for (bool parallel : { false, true })
  {
    for (SortMethod method : { SortMethod::MpvoBfs, SortMethod::MpvoDfs, SortMethod::Mpvoc })
    {
      const ViolationTotals t = OracleOverViews(data, method, parallel, 20, 40, 33);
      EXPECT_GT(t.hit, 20 * 300);
      EXPECT_EQ(t.violated, 0) << SortMethodName(method) << (parallel ? " parallel" : "");
    }
  }
}

TEST(VisibilitySort, CentroidSortIsNotExactOnACurvilinearGrid)
{
  // the baseline really is approximate: the oracle must see violations (shows the oracle bites)
  TetMeshData data = CurvilinearMesh(9, 0.25);
  const ViolationTotals t = OracleOverViews(data, SortMethod::Centroid, false, 10, 40, 33);
  EXPECT_GT(t.violated, 0);
}

// ---- cycles ---------------------------------------------------------------------------------

namespace
{
// the view of the three-tetrahedron cycle (GenerateThreeTetCycle, around z = 0.5) from +z
Camera CycleCamera(bool parallel)
{
  Camera camera = LookFrom(glm::dvec3(0, 0, 8), glm::dvec3(0, 0, 0.5), parallel);
  camera.viewUp = glm::dvec3(0, 1, 0);
  camera.parallelScale = 1.6;
  camera.viewAngle = 25.0;
  camera.width = camera.height = 64;
  return camera;
}

// the oracle's reports on `r` and on `r` without its clusters: the cycle tests show that the
// cluster makes the order right and that without it the order is wrong somewhere
struct ClusterReports
{
  SortOracleReport with, without;
};

// `requireOk`: each check must return Ok; otherwise a result (a warning too) is enough
ClusterReports CheckWithAndWithoutClusters(
  const TetMesh& mesh, const Camera& camera, const VisibilitySortResult& r, bool requireOk)
{
  ClusterReports reports;
  SortOracle oracle(mesh);
  const Status prepared = oracle.Prepare();
  EXPECT_TRUE(prepared.HasResult()) << prepared.message;
  if (!prepared.HasResult())
  {
    return reports; // no violated pixel without the clusters: the callers fail
  }
  auto check = [&](const VisibilitySortResult& result, SortOracleReport& report) {
    const Status st = oracle.Check(camera, result, false, SortOracleOptions(), report);
    EXPECT_TRUE(requireOk ? st.IsOk() : st.HasResult()) << st.message;
  };
  check(r, reports.with);
  VisibilitySortResult flat = r;
  flat.clusters.clear();
  check(flat, reports.without);
  return reports;
}
} // namespace

TEST(VisibilitySort, ThreeTetCycleIsOneClusterOfThree)
{
  TetMeshData data;
  ASSERT_TRUE(GenerateThreeTetCycle(data).IsOk());
  TetMesh mesh = data.View();
  for (bool parallel : { true, false })
  {
    const Camera camera = CycleCamera(parallel);
    Status st;
    const VisibilitySortResult r = SortWith(mesh, camera, SortMethod::Mpvoc, &st);
    EXPECT_EQ(st.code, Status::Code::Warning) << "a cycle is reported";
    EXPECT_TRUE(r.statistics.occlusionUsed) << "three disjoint cells: not convex";
    EXPECT_EQ(r.statistics.cycles, 1);
    EXPECT_EQ(r.statistics.largestCycle, 3);
    ASSERT_EQ(r.clusters.size(), 1u);
    EXPECT_EQ(r.clusters[0].begin, 0);
    EXPECT_EQ(r.clusters[0].size, 3);
    EXPECT_EQ(r.statistics.occlusionEdges, 3);
    // the oracle exempts the cluster: no violation; without the cluster every order is wrong
    const ClusterReports reports = CheckWithAndWithoutClusters(mesh, camera, r, true);
    EXPECT_EQ(reports.with.violatedPixels, 0);
    EXPECT_GT(reports.with.exemptPairs, 0);
    EXPECT_GT(reports.without.violatedPixels, 0);

    // MPVONCC finds it too when asked for the constraints; MPVO-DFS and MPVO-BFS report it
    const VisibilitySortResult ncc =
      SortWith(mesh, camera, SortMethod::Mpvoncc, nullptr, OcclusionConstraints::On);
    EXPECT_EQ(ncc.statistics.cycles, 1);
    Status dfsStatus, bfsStatus;
    const VisibilitySortResult dfs = SortWith(mesh, camera, SortMethod::MpvoDfs, &dfsStatus);
    EXPECT_GT(dfs.statistics.backEdges, 0);
    EXPECT_EQ(dfsStatus.code, Status::Code::Warning);
    const VisibilitySortResult bfs = SortWith(mesh, camera, SortMethod::MpvoBfs, &bfsStatus);
    EXPECT_GT(bfs.statistics.forcedCells, 0);
    EXPECT_TRUE(IsPartialPermutation(bfs.order, 3, 3));
    // without occlusion constraints the three cells share no face: no relation, no cycle
    const VisibilitySortResult off =
      SortWith(mesh, camera, SortMethod::Mpvoc, nullptr, OcclusionConstraints::Off);
    EXPECT_EQ(off.statistics.cycles, 0);
    EXPECT_TRUE(off.clusters.empty());
  }
  // seen from the side the cycle does not exist
  const VisibilitySortResult side = SortWith(
    mesh, LookFrom(glm::dvec3(8, 0.3, 0.5), glm::dvec3(0, 0, 0.5), false), SortMethod::Mpvoc);
  EXPECT_EQ(side.statistics.cycles, 0);
}

TEST(VisibilitySort, IterativeSearchOnADeepGraph)
{
  // a column of 60000 cubes (300k tets) seen along its axis: the depth-first searches go
  // ~300k cells deep, far beyond what a recursive implementation survives on an 8 MB stack
  TetMeshData data = test::Block(2, 2, 60001);
  TetMesh mesh = data.View();
  const Camera camera = LookFrom(glm::dvec3(0.3, 0.4, 70000), glm::dvec3(0.5, 0.5, 0), true);
  for (SortMethod method : { SortMethod::MpvoDfs, SortMethod::Mpvoc, SortMethod::Mpvoncc })
  {
    const VisibilitySortResult r = SortWith(mesh, camera, method);
    EXPECT_TRUE(IsPartialPermutation(r.order, mesh.NumberOfCells(), mesh.NumberOfCells()));
    EXPECT_EQ(r.statistics.cycles, 0);
    // stated memory bound (worst case: a search path through every cell): 31 B/tet of tables
    // plus at most 12 B/tet of search path, on top of the mesh's adjacency; MPVONCC's root list
    // (distance keys, grown by doubling: at most 2 x 16 B, and 4 B ids per root) on top
    const double roots = method == SortMethod::Mpvoncc ? 36.0 * r.statistics.roots : 0.0;
    EXPECT_LE(double(r.statistics.memoryBytes), (43.5 * mesh.NumberOfCells() + roots))
      << SortMethodName(method);
  }
}

// ---- non-convex meshes ----------------------------------------------------------------------

TEST(VisibilitySort, MpvoncBeatsCentroidOnNonConvexMeshes)
{
  for (int which = 0; which < 2; ++which)
  {
    TetMeshData data = which == 0 ? Trefoil(5000) : HeatSink(5000);
    const char* name = which == 0 ? "trefoil" : "heat sink";
    for (bool parallel : { false, true })
    {
      const ViolationTotals centroid =
        OracleOverViews(data, SortMethod::Centroid, parallel, 10, 40, 5);
      const ViolationTotals mpvonc = OracleOverViews(data, SortMethod::Mpvonc, parallel, 10, 40, 5);
      const ViolationTotals mpvoncc =
        OracleOverViews(data, SortMethod::Mpvoncc, parallel, 10, 40, 5);
      EXPECT_GT(centroid.violated, 0) << name;
      EXPECT_LT(mpvonc.Rate(), centroid.Rate()) << name << (parallel ? " parallel" : "");
      EXPECT_LT(mpvoncc.Rate(), centroid.Rate()) << name << (parallel ? " parallel" : "");
      // gum's occlusion constraints (on by default for MPVOC on non-convex meshes): exact
      const ViolationTotals mpvoc = OracleOverViews(data, SortMethod::Mpvoc, parallel, 10, 40, 5);
      EXPECT_EQ(mpvoc.violated, 0) << name << (parallel ? " parallel" : "");
    }
  }
}

TEST(VisibilitySort, MpvoncIsInexactByDesign)
{
  // two disjoint cells: a long one whose near end covers a small one, but whose centroid is
  // farther away. MPVONC's roots (farthest centroid first) put the long cell behind the small
  // one; the occlusion constraints of MPVOC order them right.
  TetMeshData m;
  m.points = { -1, -1, 8, 1, -1, 8, 0, 1, 8.5, 40, 0, 40,    // long cell, near end at z = 8
    -0.5, -0.5, 10, 0.5, -0.5, 10, 0, 0.5, 10, 0, 0, 10.5 }; // small cell at z = 10
  m.tets = { 0, 1, 2, 3, 4, 5, 6, 7 };
  for (int t = 0; t < 2; ++t)
  {
    TetMesh view = m.View();
    if (view.SignedVolume(t) < 0)
    {
      std::swap(m.tets[4 * t + 2], m.tets[4 * t + 3]);
    }
  }
  TetMesh mesh = m.View();
  Camera camera = LookFrom(glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 1), false);
  camera.viewUp = glm::dvec3(0, 1, 0);
  camera.viewAngle = 12.0;
  camera.width = camera.height = 48;
  SortOracle oracle(mesh);
  ASSERT_TRUE(oracle.Prepare().HasResult());
  SortOracleReport report;
  const VisibilitySortResult nc = SortWith(mesh, camera, SortMethod::Mpvonc);
  EXPECT_EQ(nc.order, (std::vector<Index>{ 0, 1 })) << "farthest centroid first";
  ASSERT_TRUE(oracle.Check(camera, nc, false, SortOracleOptions(), report).IsOk());
  EXPECT_GT(report.violatedPixels, 50);
  const VisibilitySortResult c = SortWith(mesh, camera, SortMethod::Mpvoc);
  EXPECT_EQ(c.order, (std::vector<Index>{ 1, 0 }));
  ASSERT_TRUE(oracle.Check(camera, c, false, SortOracleOptions(), report).IsOk());
  EXPECT_EQ(report.violatedPixels, 0);
  EXPECT_GT(report.pixelsOrdered, 50);
}

TEST(VisibilitySort, ConvexifiedMeshEmitsOnlyRealCellsExactly)
{
  // a convex block whose cells inside a sphere and in one octant are imaginary: the real part
  // is non-convex (a cavity and a notch); MPVOC sorts everything and emits the real cells only
  TetMeshData data = SphereMesh(4000, 0.1);
  const Index n = data.NumberOfCells();
  std::vector<std::uint8_t> imaginary(std::size_t(n), 0);
  Index real = 0;
  for (Index t = 0; t < n; ++t)
  {
    const glm::dvec3 c = CellCentroid(data, t);
    imaginary[t] = glm::length(c) < 0.55 || (c.x > 0.2 && c.y > 0.2 && c.z > 0.2);
    real += !imaginary[t];
  }
  VisibilitySortCells cells;
  cells.imaginary = imaginary.data();
  for (bool parallel : { false, true })
  {
    TetMesh mesh = data.View();
    const Camera camera = LookFrom(glm::dvec3(2.5, 1.5, 2.0), glm::dvec3(0.0), parallel);
    VisibilitySortOptions o;
    VisibilitySortResult r;
    ASSERT_TRUE(SortCells(mesh, camera, o, r, cells).HasResult());
    ASSERT_TRUE(IsPartialPermutation(r.order, n, real));
    for (Index c : r.order)
    {
      ASSERT_FALSE(imaginary[c]);
    }
    EXPECT_FALSE(r.statistics.occlusionUsed) << "the whole mesh is convex";
    const ViolationTotals t = OracleOverViews(
      data, SortMethod::Mpvoc, parallel, 20, 40, 77, OcclusionConstraints::Off, cells);
    EXPECT_EQ(t.violated, 0);
    EXPECT_GT(t.hit, 0);
  }
}

// ---- what the scene does not need -----------------------------------------------------------

TEST(VisibilitySort, VisibilityMaskKeepsTheOrderOfTheRest)
{
  TetMeshData data = SphereMesh(3000, 0.1);
  TetMesh mesh = data.View();
  // opacity 0 below 0.3, 1 above 0.35: cells whose distance-to-sphere range lies below 0.3 go
  const std::vector<double> nodes = { 0.0, 0.0, 0.3, 0.0, 0.35, 1.0, 2.0, 1.0 };
  std::vector<std::uint8_t> visible;
  Index invisible = 0;
  ASSERT_TRUE(ComputeVisibleCells(
    mesh, ScalarView(data.scalars.data(), data.NumberOfPoints()), nodes, visible, &invisible)
                .IsOk());
  ASSERT_GT(invisible, 100);
  ASSERT_LT(invisible, data.NumberOfCells());
  const Camera camera = LookFrom(glm::dvec3(-2, 3, 1), glm::dvec3(0.0), false);
  VisibilitySortOptions o;
  VisibilitySortResult all, masked;
  ASSERT_TRUE(SortCells(mesh, camera, o, all).HasResult());
  VisibilitySortCells cells;
  cells.visible = visible.data();
  ASSERT_TRUE(SortCells(mesh, camera, o, masked, cells).HasResult());
  EXPECT_EQ(Index(masked.order.size()), data.NumberOfCells() - invisible);
  std::vector<Index> filtered;
  for (Index c : all.order)
  {
    if (visible[c])
    {
      filtered.push_back(c);
    }
  }
  EXPECT_EQ(masked.order, filtered) << "a sub-sequence of the full order";
  const ViolationTotals t =
    OracleOverViews(data, SortMethod::Mpvoc, false, 10, 40, 3, OcclusionConstraints::Auto, cells);
  EXPECT_EQ(t.violated, 0);
}

TEST(VisibilitySort, ComputeVisibleCellsRanges)
{
  TetMeshData data = test::TwoTets(); // scalars 0, 1, 1, 1 | 2, 1, 1, 1: ranges [0,1], [1,2]
  TetMesh mesh = data.View();
  const ScalarView s(data.scalars.data(), data.NumberOfPoints());
  std::vector<std::uint8_t> visible;
  // zero up to 1.5: cell 0's whole range is transparent, cell 1 reaches opacity > 0
  ASSERT_TRUE(ComputeVisibleCells(mesh, s, { 0.0, 0.0, 1.5, 0.0, 2.0, 1.0 }, visible).IsOk());
  EXPECT_EQ(visible, (std::vector<std::uint8_t>{ 0, 1 }));
  // a spike inside cell 0's range at 0.5 makes it visible
  ASSERT_TRUE(
    ComputeVisibleCells(mesh, s, { 0.0, 0.0, 0.4, 0.0, 0.5, 0.2, 0.6, 0.0, 3.0, 0.0 }, visible)
      .IsOk());
  EXPECT_EQ(visible, (std::vector<std::uint8_t>{ 1, 0 }));
  // clamped ends: opacity 1 beyond the last node
  ASSERT_TRUE(ComputeVisibleCells(mesh, s, { 0.0, 0.0, 1.0, 0.0, 1.2, 1.0 }, visible).IsOk());
  EXPECT_EQ(visible, (std::vector<std::uint8_t>{ 0, 1 }));
  EXPECT_EQ(
    ComputeVisibleCells(mesh, s, { 1.0, 0.0, 0.0, 0.0 }, visible).code, Status::Code::Error);
}

TEST(VisibilitySort, CacheReusesTheOrderForTheSameViewpoint)
{
  TetMeshData data = SphereMesh(2000);
  TetMesh mesh = data.View();
  VisibilitySorter sorter;
  sorter.SetMesh(&mesh, 1);
  Camera camera = LookFrom(glm::dvec3(3, 2, 1), glm::dvec3(0.0), false);
  ASSERT_TRUE(sorter.Sort(camera).HasResult());
  EXPECT_FALSE(sorter.Result().statistics.reused);
  EXPECT_GT(sorter.Result().statistics.phase1Seconds, 0.0);
  const std::vector<Index> first = sorter.Result().order;
  ASSERT_TRUE(sorter.Sort(camera).HasResult());
  EXPECT_TRUE(sorter.Result().statistics.reused);
  EXPECT_EQ(sorter.Result().order, first);
  // perspective: only the eye matters; turning the camera about its eye reuses the order
  camera.focalPoint = glm::dvec3(0.25, -0.125, 0.25); // dyadic: exact shifts below
  camera.viewAngle = 50.0;
  ASSERT_TRUE(sorter.Sort(camera).HasResult());
  EXPECT_TRUE(sorter.Result().statistics.reused);
  // moving the eye sorts again (phase I stays cached)
  camera.position = glm::dvec3(3, 2, 1.5);
  ASSERT_TRUE(sorter.Sort(camera).HasResult());
  EXPECT_FALSE(sorter.Result().statistics.reused);
  EXPECT_EQ(sorter.Result().statistics.phase1Seconds, 0.0);
  // parallel: the direction matters, the position along it does not
  camera.parallel = true;
  ASSERT_TRUE(sorter.Sort(camera).HasResult());
  EXPECT_FALSE(sorter.Result().statistics.reused);
  const glm::dvec3 d = camera.focalPoint - camera.position;
  camera.position -= 2.0 * d;
  camera.focalPoint -= 2.0 * d;
  ASSERT_TRUE(sorter.Sort(camera).HasResult());
  EXPECT_TRUE(sorter.Result().statistics.reused);
  // a new mesh version, new flags or new options sort again
  sorter.SetMesh(&mesh, 2);
  ASSERT_TRUE(sorter.Sort(camera).HasResult());
  EXPECT_FALSE(sorter.Result().statistics.reused);
  EXPECT_GT(sorter.Result().statistics.phase1Seconds, 0.0);
  std::vector<std::uint8_t> visible(std::size_t(data.NumberOfCells()), 1);
  visible[0] = 0;
  VisibilitySortCells cells;
  cells.visible = visible.data();
  sorter.SetCells(cells);
  ASSERT_TRUE(sorter.Sort(camera).HasResult());
  EXPECT_FALSE(sorter.Result().statistics.reused);
  EXPECT_EQ(Index(sorter.Result().order.size()), data.NumberOfCells() - 1);
  cells.version = 1;
  sorter.SetCells(cells);
  ASSERT_TRUE(sorter.Sort(camera).HasResult());
  EXPECT_FALSE(sorter.Result().statistics.reused);
  VisibilitySortOptions o;
  o.method = SortMethod::MpvoBfs;
  sorter.SetOptions(o);
  ASSERT_TRUE(sorter.Sort(camera).HasResult());
  EXPECT_FALSE(sorter.Result().statistics.reused);
  EXPECT_EQ(sorter.Result().statistics.method, SortMethod::MpvoBfs);
}

TEST(VisibilitySort, SerialAndParallelPhaseTwoAgree)
{
  TetMeshData data = SphereMesh(60000, 0.2); // large enough to use several threads
  TetMesh mesh = data.View();
  const Camera camera = LookFrom(glm::dvec3(2, -3, 1.5), glm::dvec3(0.0), false);
  VisibilitySortOptions o;
  VisibilitySortResult serial, parallel;
  o.parallel = false;
  ASSERT_TRUE(SortCells(mesh, camera, o, serial).HasResult());
  o.parallel = true;
  ASSERT_TRUE(SortCells(mesh, camera, o, parallel).HasResult());
  EXPECT_EQ(serial.order, parallel.order);
  EXPECT_EQ(serial.statistics.sharedFaces, parallel.statistics.sharedFaces);
  // stated memory, typical case: 31 B/tet (+ shallow search stacks)
  EXPECT_LT(double(parallel.statistics.memoryBytes) / mesh.NumberOfCells(), 32.0);
}

TEST(VisibilitySort, VectorAndScalarPhaseTwoAgree)
{
  // phase II's AVX2 kernel must reproduce the scalar kernel bit for bit: same side codes (hence
  // the same order for every method), same exact fallbacks, edge-on and front-facing counts;
  // on jittered meshes from random viewpoints and on an axis-aligned block seen along an axis
  // or from inside grid planes (exactly edge-on faces: the exact fallback runs)
  if (!detail::VectorPhaseTwoActive())
  {
    GTEST_SKIP() << "this CPU has no AVX2: only the scalar kernel runs";
  }
  TetMeshData sphere = SphereMesh(20000, 0.2), block = AxisBlock(6);
  struct Case
  {
    TetMeshData* data;
    Camera camera;
  };
  std::vector<Case> cases;
  Random random(99);
  for (int k = 0; k < 12; ++k)
  {
    const glm::dvec3 d = glm::normalize(
      glm::dvec3(2.0 * random.Next() - 1.0, 2.0 * random.Next() - 1.0, 2.0 * random.Next() - 1.0));
    cases.push_back({ &sphere, LookFrom(4.0 * d, glm::dvec3(0.0), k % 2 == 0) });
  }
  const glm::dvec3 centre(2.5, 2.5, 2.5);
  for (bool parallel : { false, true })
  {
    cases.push_back({ &block, LookFrom(glm::dvec3(2.5, 2.5, 40), centre, parallel) });
    cases.push_back({ &block, LookFrom(glm::dvec3(2, 30, 3), centre, parallel) });
    cases.push_back({ &block, LookFrom(glm::dvec3(3, 3, 3), centre + 1.0, parallel) });
  }
  Index fallbacks = 0, edgeOn = 0, front = 0;
  for (const Case& c : cases)
  {
    TetMesh mesh = c.data->View();
    for (SortMethod method : GraphMethods)
    {
      VisibilitySortOptions o;
      o.method = method;
      VisibilitySortResult vector, scalar;
      ASSERT_TRUE(SortCells(mesh, c.camera, o, vector).HasResult());
      const bool before = detail::SetVectorPhaseTwo(false);
      EXPECT_TRUE(before);
      EXPECT_FALSE(detail::VectorPhaseTwoActive());
      const Status st = SortCells(mesh, c.camera, o, scalar);
      detail::SetVectorPhaseTwo(true);
      ASSERT_TRUE(st.HasResult());
      EXPECT_EQ(vector.order, scalar.order) << SortMethodName(method);
      EXPECT_EQ(vector.statistics.exactFallbacks, scalar.statistics.exactFallbacks);
      EXPECT_EQ(vector.statistics.edgeOnFaces, scalar.statistics.edgeOnFaces);
      EXPECT_EQ(vector.statistics.frontBoundaryFaces, scalar.statistics.frontBoundaryFaces);
      EXPECT_EQ(vector.statistics.roots, scalar.statistics.roots);
      fallbacks += vector.statistics.exactFallbacks;
      edgeOn += vector.statistics.edgeOnFaces;
      front += vector.statistics.frontBoundaryFaces;
    }
  }
  // the cases reach the exact fallback, edge-on faces and boundary faces of both kinds
  EXPECT_GT(fallbacks, 0);
  EXPECT_GT(edgeOn, 0);
  EXPECT_GT(front, 0);
}

TEST(VisibilitySort, CycleAfterManyCellsRestartsWithTarjan)
{
  // MPVOC runs a plain depth-first search until it meets a cycle, then Tarjan's search from
  // scratch. Here the cells of a convex block come first: the search emits all of them before
  // it reaches the three-tetrahedron cycle. The result must still be a permutation of all
  // cells with exactly one cluster - the three cycle cells - and no wrong pixel.
  TetMeshData cycle;
  ASSERT_TRUE(GenerateThreeTetCycle(cycle).IsOk());
  TetMeshData data = SphereMesh(400, 0.1);
  const Index blockCells = data.NumberOfCells(), offset = data.NumberOfPoints();
  for (std::size_t k = 0; k < data.points.size(); k += 3)
  {
    // a small cube beside the cycle (no overlap on screen: the searches from its cells, the
    // first roots, emit it completely before any of them reaches the cycle)
    data.points[k] = 0.3 * data.points[k] + 2.5;
    data.points[k + 1] = 0.3 * data.points[k + 1];
    data.points[k + 2] = 0.3 * data.points[k + 2] + 0.5;
  }
  data.points.insert(data.points.end(), cycle.points.begin(), cycle.points.end());
  for (std::int64_t id : cycle.tets)
  {
    data.tets.push_back(id + offset);
  }
  TetMesh mesh = data.View();
  const Index n = mesh.NumberOfCells();
  for (bool parallel : { true, false })
  {
    const Camera camera = CycleCamera(parallel);
    const VisibilitySortResult r = SortWith(mesh, camera, SortMethod::Mpvoc);
    ASSERT_TRUE(IsPartialPermutation(r.order, n, n));
    EXPECT_EQ(r.statistics.cycles, 1);
    ASSERT_EQ(r.clusters.size(), 1u);
    ASSERT_EQ(r.clusters[0].size, 3);
    std::vector<Index> members(
      r.order.begin() + r.clusters[0].begin, r.order.begin() + r.clusters[0].begin + 3);
    std::sort(members.begin(), members.end());
    EXPECT_EQ(members, (std::vector<Index>{ blockCells, blockCells + 1, blockCells + 2 }));
    // without the cluster the order is wrong somewhere (the cycle is real)
    const ClusterReports reports = CheckWithAndWithoutClusters(mesh, camera, r, false);
    EXPECT_GT(reports.with.pixelsHit, 0);
    EXPECT_EQ(reports.with.violatedPixels, 0);
    EXPECT_GT(reports.without.violatedPixels, 0);
  }
}

TEST(VisibilitySort, TarjanMethodsEqualTheDepthFirstOrderWithoutCycles)
{
  // without cycles every strongly connected component is one cell and Tarjan's search emits
  // the depth-first post-order: MPVOC = MPVO-DFS and MPVONCC = MPVONC, cell for cell (the
  // property MPVOC's implementation relies on); no clusters, no back edges
  TetMeshData data = SphereMesh(5000, 0.2);
  TetMesh mesh = data.View();
  Random random(5);
  for (int k = 0; k < 8; ++k)
  {
    const glm::dvec3 d = glm::normalize(
      glm::dvec3(2.0 * random.Next() - 1.0, 2.0 * random.Next() - 1.0, 2.0 * random.Next() - 1.0));
    const Camera camera = LookFrom(4.0 * d, glm::dvec3(0.0), k % 2 == 1);
    const VisibilitySortResult c = SortWith(mesh, camera, SortMethod::Mpvoc);
    const VisibilitySortResult dfs = SortWith(mesh, camera, SortMethod::MpvoDfs);
    EXPECT_EQ(c.order, dfs.order);
    EXPECT_EQ(c.statistics.cycles, 0);
    EXPECT_EQ(dfs.statistics.backEdges, 0);
    EXPECT_TRUE(c.clusters.empty());
    const VisibilitySortResult ncc = SortWith(mesh, camera, SortMethod::Mpvoncc);
    const VisibilitySortResult nc = SortWith(mesh, camera, SortMethod::Mpvonc);
    EXPECT_EQ(ncc.order, nc.order);
    // and the order is not trivial: it differs between two viewpoints
    if (k == 1)
    {
      const VisibilitySortResult other =
        SortWith(mesh, LookFrom(-4.0 * d, glm::dvec3(0.0), true), SortMethod::Mpvoc);
      EXPECT_NE(other.order, c.order);
    }
  }
}

// ---- degenerate input -----------------------------------------------------------------------

TEST(VisibilitySort, ViewDirectionInsideFacePlanes)
{
  // an axis-aligned block seen exactly along an axis, and from an eye inside a grid plane: many
  // faces are exactly edge-on; the order is valid, a warning says so, the oracle sees no error
  TetMeshData data = AxisBlock(5);
  TetMesh mesh = data.View();
  const glm::dvec3 centre(2.0, 2.0, 2.0);
  const Camera cameras[] = { LookFrom(glm::dvec3(2, 2, 30), centre, true),
    LookFrom(glm::dvec3(2, 2, 30), centre, false), LookFrom(glm::dvec3(2, 12, 3), centre, false),
    LookFrom(glm::dvec3(12, 12, 2), centre, true) };
  SortOracle oracle(mesh);
  mesh.BuildAdjacency();
  ASSERT_TRUE(oracle.Prepare().HasResult());
  for (const Camera& base : cameras)
  {
    Camera camera = base;
    camera.width = camera.height = 48;
    camera.parallelScale = 4.0;
    camera.viewAngle = 30.0;
    for (SortMethod method : GraphMethods)
    {
      Status st;
      const VisibilitySortResult r = SortWith(mesh, camera, method, &st);
      ASSERT_TRUE(IsPartialPermutation(r.order, mesh.NumberOfCells(), mesh.NumberOfCells()));
      EXPECT_GT(r.statistics.edgeOnFaces, 0);
      EXPECT_EQ(st.code, Status::Code::Warning);
      EXPECT_NE(st.message.find("edge-on"), std::string::npos) << st.message;
      SortOracleReport report;
      ASSERT_TRUE(oracle.Check(camera, r, false, SortOracleOptions(), report).HasResult());
      EXPECT_EQ(report.violatedPixels, 0) << SortMethodName(method);
    }
  }
}

TEST(VisibilitySort, PictureWarningsOnlyWhereTheOrderMayBeWrong)
{
  // what a renderer warns about (VisibilitySorter::PictureWarnings): not faces exactly edge-on
  // (an axis-aligned view of a block), not components ordered by occlusion constraints, not a
  // cycle whose clusters the caller composites (Eq. 4.1); the sort's own status reports them all
  TetMeshData block = AxisBlock(4);
  TetMesh blockMesh = block.View();
  VisibilitySorter sorter;
  sorter.SetMesh(&blockMesh);
  const Camera axis = LookFrom(glm::dvec3(1.5, 1.5, 10), glm::dvec3(1.5, 1.5, 1.5), true);
  ASSERT_EQ(sorter.Sort(axis).code, Status::Code::Warning);
  EXPECT_GT(sorter.Result().statistics.edgeOnFaces, 0);
  EXPECT_TRUE(sorter.PictureWarnings(false).IsOk()) << sorter.PictureWarnings(false).message;
  // within a tolerance > 0 nearly edge-on faces overlap a little: that one is kept
  VisibilitySortOptions tolerant;
  tolerant.edgeOnTolerance = 1e-3;
  sorter.SetOptions(tolerant);
  ASSERT_TRUE(sorter.Sort(axis).HasResult());
  EXPECT_EQ(sorter.PictureWarnings(true).code, Status::Code::Warning);

  TetMeshData cycle;
  ASSERT_TRUE(GenerateThreeTetCycle(cycle).IsOk());
  TetMesh cycleMesh = cycle.View();
  VisibilitySorter cycles;
  cycles.SetMesh(&cycleMesh);
  ASSERT_EQ(cycles.Sort(CycleCamera(true)).code, Status::Code::Warning);
  EXPECT_EQ(cycles.Result().statistics.cycles, 1);
  EXPECT_TRUE(cycles.PictureWarnings(true).IsOk()) << cycles.PictureWarnings(true).message;
  const Status notComposited = cycles.PictureWarnings(false);
  EXPECT_EQ(notComposited.code, Status::Code::Warning);
  EXPECT_NE(notComposited.message.find("cycle"), std::string::npos) << notComposited.message;
  // MPVO-DFS: back edges make the order inexact, whoever composites
  VisibilitySortOptions dfs;
  dfs.method = SortMethod::MpvoDfs;
  cycles.SetOptions(dfs);
  ASSERT_TRUE(cycles.Sort(CycleCamera(true)).HasResult());
  EXPECT_NE(cycles.PictureWarnings(true).message.find("back edges"), std::string::npos);
}

TEST(VisibilitySort, EdgeOnToleranceDropsNearlyEdgeOnFaces)
{
  TetMeshData data = AxisBlock(4);
  TetMesh mesh = data.View();
  // almost along z: vertical faces are seen at ~1e-4 rad
  Camera camera = LookFrom(glm::dvec3(1.5 + 1e-3, 1.5, 10), glm::dvec3(1.5, 1.5, 1.5), true);
  VisibilitySortOptions o;
  VisibilitySortResult exact, tolerant;
  ASSERT_TRUE(SortCells(mesh, camera, o, exact).HasResult());
  o.edgeOnTolerance = 1e-3;
  ASSERT_TRUE(SortCells(mesh, camera, o, tolerant).HasResult());
  EXPECT_GT(tolerant.statistics.edgeOnFaces, exact.statistics.edgeOnFaces);
  o.edgeOnTolerance = 0.5;
  VisibilitySortResult bad;
  EXPECT_EQ(SortCells(mesh, camera, o, bad).code, Status::Code::Error);
}

namespace
{
/// Sorts `mesh` with every method; each must give a valid order (a permutation of all cells)
/// and a warning whose message contains `expected`.
void ExpectValidOrderAndWarning(
  TetMesh& mesh, const Camera& camera, const char* expected, const SortMethod* methods, int count)
{
  for (int k = 0; k < count; ++k)
  {
    Status st;
    const VisibilitySortResult r = SortWith(mesh, camera, methods[k], &st);
    EXPECT_TRUE(IsPartialPermutation(r.order, mesh.NumberOfCells(), mesh.NumberOfCells()))
      << SortMethodName(methods[k]);
    EXPECT_EQ(st.code, Status::Code::Warning) << SortMethodName(methods[k]);
    EXPECT_NE(st.message.find(expected), std::string::npos)
      << SortMethodName(methods[k]) << ": " << st.message;
  }
}

const Camera DegenerateCamera = LookFrom(glm::dvec3(3, 2, 4), glm::dvec3(0.3, 0.3, 0.3), false);
} // namespace

TEST(VisibilitySortDegenerate, CoplanarFaces)
{
  // a flat cell (four coplanar points: its four faces lie in one plane) glued to face (1, 2, 3)
  TetMeshData m = test::TwoTets();
  m.points.insert(m.points.end(), { 0.2, 0.2, 0.6 }); // on the plane x + y + z = 1
  m.tets.insert(m.tets.end(), { 1, 2, 3, 5 });
  TetMesh mesh = m.View();
  ExpectValidOrderAndWarning(mesh, DegenerateCamera, "flat (zero-volume) cells", AllMethods, 6);
}

TEST(VisibilitySortDegenerate, ZeroAreaFaces)
{
  // a collapsed cell: a repeated point id gives faces of zero area
  TetMeshData m = test::TwoTets();
  m.tets.insert(m.tets.end(), { 0, 1, 2, 2 });
  TetMesh mesh = m.View();
  ExpectValidOrderAndWarning(mesh, DegenerateCamera, "flat (zero-volume) cells", AllMethods, 6);
}

TEST(VisibilitySortDegenerate, DuplicateCells)
{
  // cell 1 twice: its faces are shared by three cells (non-manifold, no constraint)
  TetMeshData m = test::TwoTets();
  m.tets.insert(m.tets.end(), { 4, 1, 3, 2 });
  TetMesh mesh = m.View();
  ExpectValidOrderAndWarning(mesh, DegenerateCamera, "non-manifold", GraphMethods, 5);
}

TEST(VisibilitySortDegenerate, NaNCoordinate)
{
  TetMeshData m = test::TwoTets();
  m.points[3 * 4] = std::numeric_limits<double>::quiet_NaN();
  TetMesh mesh = m.View();
  ExpectValidOrderAndWarning(mesh, DegenerateCamera, "NaN", GraphMethods, 5);
}

TEST(VisibilitySortDegenerate, DisconnectedComponents)
{
  // two blocks sharing no face: occlusion constraints order them; the oracle agrees
  TetMeshData a = AxisBlock(3), b = AxisBlock(3);
  TetMeshData m = a;
  const Index offset = a.NumberOfPoints();
  for (Index p = 0; p < b.NumberOfPoints(); ++p)
  {
    m.points.insert(m.points.end(),
      { b.points[3 * p] + 3.0, b.points[3 * p + 1] + 0.5, b.points[3 * p + 2] + 0.7 });
  }
  for (std::int64_t v : b.tets)
  {
    m.tets.push_back(v + offset);
  }
  TetMesh mesh = m.View();
  Camera view = LookFrom(glm::dvec3(12, 2.2, 1.9), glm::dvec3(2.5, 1.2, 1.3), false);
  view.width = view.height = 48;
  view.viewAngle = 35.0;
  ExpectValidOrderAndWarning(mesh, view, "2 face-connected components", GraphMethods, 5);
  Status st;
  const VisibilitySortResult r = SortWith(mesh, view, SortMethod::Mpvoc, &st);
  EXPECT_NE(st.message.find("ordered against each other by occlusion"), std::string::npos);
  EXPECT_EQ(r.statistics.components, 2);
  EXPECT_TRUE(r.statistics.occlusionUsed);
  EXPECT_GT(r.statistics.occlusionEdges, 0);
  SortOracle oracle(mesh);
  ASSERT_TRUE(oracle.Prepare().HasResult());
  SortOracleReport report;
  ASSERT_TRUE(oracle.Check(view, r, false, SortOracleOptions(), report).IsOk());
  EXPECT_GT(report.pixelsOrdered, 100);
  EXPECT_EQ(report.violatedPixels, 0);
  // without the constraints the warning says the pieces' order may be wrong
  const VisibilitySortResult nc =
    SortWith(mesh, view, SortMethod::Mpvonc, &st, OcclusionConstraints::Off);
  EXPECT_NE(st.message.find("MPVONC heuristic (may be wrong)"), std::string::npos) << st.message;
  // one connected block: no such warning
  TetMesh single = a.View();
  SortWith(single, view, SortMethod::Mpvoc, &st);
  EXPECT_EQ(st.message.find("components"), std::string::npos) << st.message;
}

TEST(VisibilitySort, ErrorsAndEmptyInput)
{
  VisibilitySorter sorter;
  Camera camera;
  EXPECT_EQ(sorter.Sort(camera).code, Status::Code::Error) << "no mesh";
  TetMeshData empty;
  TetMesh emptyMesh = empty.View();
  sorter.SetMesh(&emptyMesh);
  ASSERT_TRUE(sorter.Sort(camera).IsOk());
  EXPECT_TRUE(sorter.Result().order.empty());
  TetMeshData bad = test::TwoTets();
  bad.tets[7] = 99;
  TetMesh badMesh = bad.View();
  sorter.SetMesh(&badMesh);
  EXPECT_EQ(sorter.Sort(camera).code, Status::Code::Error) << "point id out of range";
  TetMeshData good = test::TwoTets();
  TetMesh goodMesh = good.View();
  sorter.SetMesh(&goodMesh);
  camera.focalPoint = camera.position;
  EXPECT_EQ(sorter.Sort(camera).code, Status::Code::Error) << "position == focal point";
  camera.focalPoint = glm::dvec3(std::numeric_limits<double>::infinity(), 0, 0);
  EXPECT_EQ(sorter.Sort(camera).code, Status::Code::Error) << "non-finite camera";
}

TEST(VisibilitySort, AbortStopsTheSort)
{
  struct Stop : ProgressVisitor
  {
    bool Progress(double) override { return false; }
  } stop;
  TetMeshData data = SphereMesh(3000);
  TetMesh mesh = data.View();
  VisibilitySorter sorter;
  sorter.SetMesh(&mesh);
  EXPECT_EQ(sorter.Sort(LookFrom(glm::dvec3(3, 0, 0), glm::dvec3(0.0), false), &stop).code,
    Status::Code::Aborted);
}

TEST(VisibilitySort, AbortedSortLeavesNothingStale)
{
  // issue 14: a sort stopped at any progress call (phase I's adjacency build included), then
  // run again to the end, must give the order of a fresh sorter on a fresh mesh view
  struct StopAt : ProgressVisitor
  {
    int calls = 0;
    int stopAt = 0;
    bool Progress(double) override { return ++this->calls < this->stopAt; }
  };
  TetMeshData data = SphereMesh(3000);
  const Camera camera = LookFrom(glm::dvec3(3, 0.4, 0.2), glm::dvec3(0.0), false);
  TetMesh fresh = data.View();
  VisibilitySorter reference;
  reference.SetMesh(&fresh);
  ASSERT_TRUE(reference.Sort(camera).HasResult());
  const std::vector<Index> expected = reference.Result().order;
  ASSERT_EQ(expected.size(), std::size_t(fresh.NumberOfCells()));
  int aborted = 0;
  for (int stopAt = 1; stopAt < 64; ++stopAt)
  {
    TetMesh mesh = data.View();
    VisibilitySorter sorter;
    sorter.SetMesh(&mesh);
    StopAt stop;
    stop.stopAt = stopAt;
    const Status first = sorter.Sort(camera, &stop);
    if (first.code != Status::Code::Aborted)
    {
      break; // the sort finished before the visitor stopped it: every stop point is covered
    }
    ++aborted;
    ASSERT_TRUE(sorter.Sort(camera).HasResult()) << "stopped at progress call " << stopAt;
    EXPECT_EQ(sorter.Result().order, expected) << "stopped at progress call " << stopAt;
  }
  EXPECT_GE(aborted, 3) << "the adjacency build and the sort's phases were each stopped";
}

TEST(VisibilitySort, FarEyeIsNotAnOverflow)
{
  // issue 14: an eye at z = 1e300 was rejected as "not finite" (the squared offset overflowed).
  // A parallel view sorts at any distance; a perspective eye is exact up to 1e100 and beyond it
  // a clear error (the eye-relative sign products overflow: at (-1e300, 1e300, 1e300) the order
  // broke 1273 face relations when it was let through)
  TetMeshData data = SphereMesh(2000, 0.2);
  TetMesh mesh = data.View();
  // not along an axis: this mesh has faces exactly edge-on to an axis-parallel view
  const glm::dvec3 directions[] = { glm::dvec3(0.3, -0.2, 1), glm::dvec3(-1, 1, 1),
    glm::dvec3(0.1, 0.2, -1) };
  for (const glm::dvec3& dir : directions)
  {
    for (const double distance : { 1e100, 1e300, 1.7e308 })
    {
      for (const bool parallel : { false, true })
      {
        const Camera camera = LookFrom(dir * distance, glm::dvec3(0.0), parallel);
        Status st;
        VisibilitySortOptions o;
        o.method = SortMethod::MpvoBfs;
        VisibilitySortResult r;
        st = SortCells(mesh, camera, o, r);
        if (!parallel && distance > 1e100)
        {
          EXPECT_EQ(st.code, Status::Code::Error) << distance;
          EXPECT_NE(st.message.find("within 1e100"), std::string::npos) << st.message;
          EXPECT_EQ(st.message.find("finite"), std::string::npos) << st.message;
          continue;
        }
        ASSERT_TRUE(st.HasResult()) << st.message << " distance " << distance;
        ASSERT_TRUE(IsPartialPermutation(r.order, mesh.NumberOfCells(), mesh.NumberOfCells()));
        // the oracle's exact arithmetic reaches 1e100; a parallel view depends on the direction
        const Camera check = LookFrom(dir * 1e100, glm::dvec3(0.0), parallel);
        EXPECT_EQ(FaceRelationsViolated(mesh, check, r.order), 0)
          << "distance " << distance << (parallel ? " parallel" : "") << " dir " << dir.x << dir.y
          << dir.z;
      }
    }
  }
}
