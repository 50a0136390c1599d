// SPDX-License-Identifier: BSD-3-Clause
// Edge collapses in convexified meshes (thesis §4.2, F5-F11). The results are checked
// independently: exact orientations, face pairing, convexity, the hull, an all-pairs
// intersection test of the real boundary, and the scalar error at every original point located
// by brute force.
#include "TestMeshes.h"

#include "gum/BoundarySurface.h"
#include "gum/ConvexHull.h"
#include "gum/Convexify.h"
#include "gum/EdgeCollapse.h"
#include "gum/MeshProperties.h"
#include "gum/Predicates.h"
#include "gum/Tetrahedralize.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>

using namespace gum;

namespace
{
using Clock = std::chrono::steady_clock;

/// A convexified generated mesh with its scalars.
struct Fixture
{
  TetMeshData input;      ///< the original (non-convex) mesh
  ConvexifiedMesh convex; ///< input + imaginary cells
};

Fixture Convexified(const TetMeshData& input)
{
  Fixture f;
  f.input = input;
  TetMesh mesh = input.View();
  ConvexifyOptions options;
  options.timeLimitSeconds = 20.0;
  ConvexifyResult result;
  const Status st = Convexify(mesh, options, result);
  EXPECT_TRUE(st.HasResult()) << st.message;
  AssembleConvexified(
    mesh, ScalarView(input.scalars.data(), input.NumberOfPoints()), result, f.convex);
  return f;
}

Fixture Trefoil(Index cells = 3000)
{
  return Convexified(test::Generated(GenerateTrefoilTube, cells));
}

struct Simplified
{
  Status status;
  EdgeCollapseResult result;
  double seconds = 0.0;
};

Simplified Simplify(
  const Fixture& f, const EdgeCollapseOptions& options, ProgressVisitor* progress = nullptr)
{
  TetMesh mesh = f.convex.View();
  Simplified s;
  const Clock::time_point start = Clock::now();
  s.status = SimplifyByEdgeCollapse(mesh, f.convex.imaginary.data(),
    ScalarView(f.convex.scalars.data(), Index(f.convex.scalars.size())), options, true, s.result,
    progress);
  s.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return s;
}

TetMesh View(const EdgeCollapseResult& r)
{
  return TetMesh(
    PointView(r.points.data(), r.NumberOfPoints()), TetView(r.tets.data(), r.NumberOfCells()));
}

/// The faces between real cells and imaginary cells or the outside, as point-id triples.
std::vector<std::array<Index, 3>> RealBoundary(TetMesh& mesh, const std::vector<std::uint8_t>& imag)
{
  EXPECT_TRUE(mesh.BuildAdjacency().IsOk());
  std::vector<std::array<Index, 3>> faces;
  for (Index t = 0; t < mesh.NumberOfCells(); ++t)
  {
    if (imag[t])
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      const Index u = mesh.Neighbor(t, i);
      if (u < 0 || imag[u])
      {
        faces.push_back(
          { mesh.FacePoint(t, i, 0), mesh.FacePoint(t, i, 1), mesh.FacePoint(t, i, 2) });
      }
    }
  }
  return faces;
}

/// RealBoundary, each face oriented outward from its real cell.
std::vector<std::array<Index, 3>> OutwardRealBoundary(
  TetMesh& mesh, const std::vector<std::uint8_t>& imag)
{
  EXPECT_TRUE(mesh.BuildAdjacency().IsOk());
  std::vector<std::array<Index, 3>> faces;
  for (Index t = 0; t < mesh.NumberOfCells(); ++t)
  {
    for (int i = 0; i < 4 && !imag[std::size_t(t)]; ++i)
    {
      const Index u = mesh.Neighbor(t, i);
      if (u >= 0 && !imag[std::size_t(u)])
      {
        continue;
      }
      std::array<Index, 3> f = { mesh.FacePoint(t, i, 0), mesh.FacePoint(t, i, 1),
        mesh.FacePoint(t, i, 2) };
      const Index opposite = mesh.Tets().Vertex(t, TetMesh::OppositeVertex[i]);
      if (Orient3D(mesh.Point(f[0]), mesh.Point(f[1]), mesh.Point(f[2]), mesh.Point(opposite)) > 0)
      {
        std::swap(f[1], f[2]);
      }
      faces.push_back(f);
    }
  }
  return faces;
}

/// Face-connected components of the real cells only.
Index RealComponents(const std::vector<double>& points, const std::vector<std::int64_t>& tets,
  const std::vector<std::uint8_t>& imag)
{
  std::vector<std::int64_t> real;
  for (std::size_t t = 0; t < imag.size(); ++t)
  {
    if (!imag[t])
    {
      real.insert(real.end(), tets.begin() + 4 * t, tets.begin() + 4 * t + 4);
    }
  }
  TetMesh m(PointView(points.data(), Index(points.size() / 3)),
    TetView(real.data(), Index(real.size() / 4)));
  MeshPropertiesOptions po;
  po.gradients = false;
  po.convexity = false;
  MeshPropertiesResult props;
  EXPECT_TRUE(ComputeMeshProperties(m, ScalarView(), po, props).HasResult());
  return props.numberOfComponents;
}

/// Independent checks of a simplification of `f`.
void CheckSimplified(const Fixture& f, const EdgeCollapseResult& r)
{
  SCOPED_TRACE("independent checks of the simplified mesh");
  TetMesh out = View(r);
  ASSERT_EQ(Index(r.imaginary.size()), out.NumberOfCells());
  // F5: no inverted (or flat) cell
  const std::vector<std::int8_t> orientation = out.ComputeOrientations();
  for (Index t = 0; t < out.NumberOfCells(); ++t)
  {
    ASSERT_GT(orientation[t], 0) << "cell " << t;
  }
  // a convex, conforming mesh
  MeshPropertiesOptions po;
  po.gradients = false;
  MeshPropertiesResult props;
  ASSERT_TRUE(ComputeMeshProperties(out, ScalarView(), po, props).HasResult());
  EXPECT_EQ(props.numberOfNonManifoldFaces, 0);
  EXPECT_EQ(props.numberOfFoldedFaces, 0);
  EXPECT_TRUE(props.isConvex);
  // the hull: every hull vertex of the input is still there, unmoved, and the volume is equal
  ConvexHullResult hull;
  TetMesh in = f.input.View();
  ASSERT_TRUE(ComputeConvexHull(in.Points(), {}, hull).IsOk());
  std::set<std::tuple<double, double, double>> outputPoints;
  for (Index p = 0; p < out.NumberOfPoints(); ++p)
  {
    const glm::dvec3 x = out.Point(p);
    outputPoints.insert({ x.x, x.y, x.z });
  }
  for (Index v : hull.vertices)
  {
    const glm::dvec3 x = in.Point(v);
    EXPECT_TRUE(outputPoints.count({ x.x, x.y, x.z })) << "hull vertex " << v;
  }
  double volume = 0.0;
  for (Index t = 0; t < out.NumberOfCells(); ++t)
  {
    volume += out.SignedVolume(t);
  }
  EXPECT_NEAR(volume, hull.volume, 1e-9 * hull.volume);
  // no self-intersection of the real boundary (all pairs, exact)
  const auto boundary = RealBoundary(out, r.imaginary);
  EXPECT_EQ(CountIntersectingTrianglePairs(out.Points(), boundary), 0);
  // collapse statistics
  EXPECT_EQ(Index(r.steps.size()), r.collapses);
  if (!r.steps.empty())
  {
    EXPECT_EQ(r.steps.back().realCells, r.NumberOfRealCells());
  }
  // stencils: convex combinations of input points that reproduce the scalars
  for (Index k = 0; k < r.NumberOfPoints(); ++k)
  {
    double sum = 0.0, s = 0.0;
    for (Index e = r.stencilOffsets[k]; e < r.stencilOffsets[k + 1]; ++e)
    {
      sum += r.stencilWeights[e];
      s += r.stencilWeights[e] * f.convex.scalars[r.stencilIds[e]];
    }
    ASSERT_NEAR(sum, 1.0, 1e-12);
    if (!r.scalars.empty())
    {
      ASSERT_NEAR(s, r.scalars[k], 1e-9);
    }
  }
}

/// Largest |s_out(x) - s(x)| over the original points x of real cells, by brute-force location:
/// x lies in the cells whose four exact orientation signs (gum::Orient3D) are all >= 0, and its
/// value is interpolated in the best-shaped of them (largest volume / longest edge^3), where
/// floating-point barycentric coordinates are accurate. (Taking the cell with the largest
/// smallest floating-point coordinate instead trusts coordinates that mean nothing in a sliver:
/// in the curvilinear grid's test, an imaginary cell of the convexified input with a relative
/// volume of 4.8e-34, next to original point 766, gave 2.31 where the real cell there gives
/// 0.020.)
double MeasuredScalarError(const Fixture& f, const EdgeCollapseResult& r)
{
  TetMesh out = View(r);
  std::vector<char> real(std::size_t(f.convex.NumberOfPoints()), 0);
  for (Index t = 0; t < f.convex.NumberOfCells(); ++t)
  {
    if (!f.convex.imaginary[t])
    {
      for (int k = 0; k < 4; ++k)
      {
        real[f.convex.tets[4 * t + k]] = 1;
      }
    }
  }
  double worst = 0.0;
  for (Index p = 0; p < f.convex.NumberOfPoints(); ++p)
  {
    if (!real[p])
    {
      continue;
    }
    const glm::dvec3 x = f.convex.View().Point(p);
    double bestShape = -1.0, value = 0.0;
    for (Index t = 0; t < out.NumberOfCells(); ++t)
    {
      glm::dvec3 q[4];
      for (int k = 0; k < 4; ++k)
      {
        q[k] = out.CellPoint(t, k);
      }
      if (Orient3D(x, q[1], q[2], q[3]) < 0 || Orient3D(q[0], x, q[2], q[3]) < 0 ||
        Orient3D(q[0], q[1], x, q[3]) < 0 || Orient3D(q[0], q[1], q[2], x) < 0)
      {
        continue; // x is outside
      }
      const double v = SignedVolume(q[0], q[1], q[2], q[3]);
      double longest = 0.0;
      for (int i = 0; i < 4; ++i)
      {
        for (int j = i + 1; j < 4; ++j)
        {
          longest = std::max(longest, glm::length(q[i] - q[j]));
        }
      }
      const double shape = v / (longest * longest * longest);
      if (shape <= bestShape)
      {
        continue;
      }
      bestShape = shape;
      const double l[4] = { SignedVolume(x, q[1], q[2], q[3]) / v,
        SignedVolume(q[0], x, q[2], q[3]) / v, SignedVolume(q[0], q[1], x, q[3]) / v,
        SignedVolume(q[0], q[1], q[2], x) / v };
      value = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        value += l[k] * r.scalars[out.Tets().Vertex(t, k)];
      }
    }
    EXPECT_GT(bestShape, 0.0) << "original point " << p << " lies outside the simplified mesh";
    worst = std::max(worst, std::abs(value - f.convex.scalars[p]));
  }
  return worst;
}
} // namespace

TEST(EdgeCollapse, IndependentIntersectionCheckFindsCrossingTriangles)
{
  // the checker itself: crossing, touching-in-a-vertex and overlapping-coplanar pairs
  const std::vector<double> xyz = { 0, 0, 0, 2, 0, 0, 0, 2, 0, 0.5, 0.5, -1, 0.5, 0.5, 1, 3, 3, 3,
    1, 1, 0 };
  const PointView points(xyz.data(), 7);
  EXPECT_EQ(CountIntersectingTrianglePairs(points, { { 0, 1, 2 }, { 3, 4, 5 } }), 1);
  EXPECT_EQ(CountIntersectingTrianglePairs(points, { { 0, 1, 2 }, { 0, 4, 5 } }), 0);
  EXPECT_EQ(CountIntersectingTrianglePairs(points, { { 0, 1, 2 }, { 0, 1, 6 } }), 1);
  EXPECT_EQ(CountIntersectingTrianglePairs(points, { { 0, 1, 2 }, { 0, 1, 3 } }), 0);
}

TEST(EdgeCollapse, TrefoilHalved)
{
  const Fixture f = Trefoil();
  EdgeCollapseOptions o;
  o.targetFraction = 0.5;
  const Simplified s = Simplify(f, o);
  ASSERT_TRUE(s.status.HasResult()) << s.status.message;
  const Index real = s.result.NumberOfRealCells();
  EXPECT_LT(real, s.result.inputRealCells * 6 / 10) << s.status.message;
  EXPECT_GT(s.result.collapses, 100);
  CheckSimplified(f, s.result);
  EXPECT_EQ(RealComponents(s.result.points, s.result.tets, s.result.imaginary), 1)
    << "F8/F9 keep the knot in one piece";
  EXPECT_LT(s.seconds, 10.0);
  // the combinatorial conformity check never disagrees with the inversion test
  o.verifyConformity = true;
  const Simplified verified = Simplify(f, o);
  EXPECT_EQ(verified.result.rejectedConformity, 0);
  EXPECT_EQ(verified.result.collapses, s.result.collapses);
  EXPECT_EQ(verified.result.tets, s.result.tets);
}

Fixture HeatSink()
{
  return Convexified(test::Generated(GenerateHeatSink, 3000));
}

double RealVolume(const std::vector<double>& points, const std::vector<std::int64_t>& tets,
  const std::vector<std::uint8_t>& imag)
{
  const TetMesh m(PointView(points.data(), Index(points.size() / 3)),
    TetView(tets.data(), Index(tets.size() / 4)));
  double v = 0.0;
  for (Index t = 0; t < m.NumberOfCells(); ++t)
  {
    v += imag[std::size_t(t)] ? 0.0 : m.SignedVolume(t);
  }
  return v;
}

TEST(EdgeCollapse, HeatSinkWithCavity)
{
  // 2870 real cells; 40 % of them are reached by collapses inside the flat sides and the
  // interior alone, which cost nothing but rounding (about 4e-8). The queue takes them first:
  // an edge whose cheap placement is invalid waits, at the cost of its cheapest valid one, until
  // its turn. (Taking that dearer placement at once, out of order, moved the boundary by 0.139.)
  const Fixture f = HeatSink();
  EdgeCollapseOptions o;
  o.targetFraction = 0.4;
  o.placement = VertexPlacement::Best;
  const Simplified s = Simplify(f, o);
  ASSERT_TRUE(s.status.IsOk()) << s.status.message;
  EXPECT_GT(s.result.collapses, 600);
  EXPECT_LE(s.result.NumberOfRealCells(), Index(std::ceil(0.4 * 2870)));
  EXPECT_GT(s.result.requeued, 0) << "valid but dear placements waited for their turn";
  EXPECT_GT(s.result.featureEdges, 0) << "the fins' edges are feature edges";
  CheckSimplified(f, s.result);
  EXPECT_EQ(RealComponents(s.result.points, s.result.tets, s.result.imaginary), 1);
  EXPECT_LT(s.result.maxBoundaryError, 1e-6);
  for (const EdgeCollapseStep& step : s.result.steps)
  {
    ASSERT_LT(step.boundaryError, 1e-6);
  }
  // the bound above is not met by any run: simplifying on to 2 % has to move the boundary
  o.targetFraction = 0.02;
  const Simplified deep = Simplify(f, o);
  ASSERT_TRUE(deep.status.HasResult()) << deep.status.message;
  EXPECT_GT(deep.result.maxBoundaryError, 1e-3);
  CheckSimplified(f, deep.result);
  // the hull test itself refuses hull slides that would bend the hull (with the feature test
  // off, which would otherwise refuse them first: the hull's edges are feature edges)
  o.targetFraction = 0.4;
  o.featureAngleDegrees = 180.0;
  const Simplified plain = Simplify(f, o);
  ASSERT_TRUE(plain.status.IsOk()) << plain.status.message;
  EXPECT_EQ(plain.result.featureEdges, 0);
  EXPECT_GT(plain.result.rejectedHull, 0) << "hull edges that would bend the hull are refused";
  EXPECT_LT(plain.result.maxBoundaryError, 1e-6);
  CheckSimplified(f, plain.result);
}

TEST(EdgeCollapse, ZeroBoundaryErrorKeepsTheRealRegion)
{
  // with a boundary error bound of 0 only collapses that keep every moved boundary vertex in all
  // of its original planes pass: the heat sink's real region stays exactly where it was (its
  // volume to rounding), while most of its cells go
  const Fixture f = HeatSink();
  const double before = RealVolume(f.convex.points, f.convex.tets, f.convex.imaginary);
  EXPECT_NEAR(before, 31.5, 1e-12) << "the generator's heat sink at this size";
  EdgeCollapseOptions o;
  o.targetCells = 0;
  o.maxBoundaryError = 0.0;
  o.placement = VertexPlacement::Best;
  const Simplified s = Simplify(f, o);
  ASSERT_TRUE(s.status.HasResult()) << s.status.message;
  EXPECT_EQ(s.status.code, Status::Code::Warning) << "the bound, not the target, stopped it";
  EXPECT_GT(s.result.rejectedError, 0);
  EXPECT_LT(s.result.NumberOfRealCells(), s.result.inputRealCells / 4);
  EXPECT_EQ(s.result.maxBoundaryError, 0.0);
  const double after = RealVolume(s.result.points, s.result.tets, s.result.imaginary);
  EXPECT_NEAR(after, before, 1e-12 * before);
  CheckSimplified(f, s.result);
  // without the bound the same target changes the region
  o.maxBoundaryError = std::numeric_limits<double>::infinity();
  o.targetCells = 58;
  const Simplified free = Simplify(f, o);
  ASSERT_TRUE(free.status.HasResult()) << free.status.message;
  EXPECT_GT(
    std::abs(RealVolume(free.result.points, free.result.tets, free.result.imaginary) - before),
    0.01 * before);
}

TEST(EdgeCollapse, ScalarErrorBoundHolds)
{
  const Fixture f = Trefoil();
  EdgeCollapseOptions o;
  o.targetFraction = 0.1;
  const Simplified loose = Simplify(f, o);
  o.maxScalarError = 0.05;
  const Simplified bounded = Simplify(f, o);
  ASSERT_TRUE(bounded.status.HasResult()) << bounded.status.message;
  EXPECT_GT(bounded.result.collapses, 50);
  EXPECT_LT(bounded.result.collapses, loose.result.collapses) << "the bound stops collapses";
  EXPECT_GT(bounded.result.rejectedError, 0);
  CheckSimplified(f, bounded.result);
  const double measured = MeasuredScalarError(f, bounded.result);
  EXPECT_LE(measured, 0.05 + 1e-9);
  EXPECT_NEAR(bounded.result.maxScalarError, measured, 1e-9);
  EXPECT_GT(MeasuredScalarError(f, loose.result), 0.05) << "without the bound it is exceeded";
}

TEST(EdgeCollapse, HullCellsAreInsertedAndTheLoopGuardStopsThem)
{
  const Fixture f = Trefoil();
  EdgeCollapseOptions o;
  o.targetFraction = 0.3;
  const Simplified s = Simplify(f, o);
  ASSERT_TRUE(s.status.HasResult()) << s.status.message;
  EXPECT_GT(s.result.hullCellsInserted, 0) << "F6 moved real cells off hull vertices";
  EXPECT_GT(s.result.rejectedLoopGuard, 0) << "F7 refused to collapse the new edges";
  CheckSimplified(f, s.result);
  // without F6 the hull vertices keep their real cells: no cells are inserted
  o.insertHullCells = false;
  const Simplified plain = Simplify(f, o);
  ASSERT_TRUE(plain.status.HasResult()) << plain.status.message;
  EXPECT_EQ(plain.result.hullCellsInserted, 0);
  CheckSimplified(f, plain.result);
}

/// Vertex-connected components of the real cells (the thesis's "connected", §4.2.4: cells of one
/// type that share a vertex, directly or through other cells of that type).
Index RealVertexComponents(const EdgeCollapseResult& r)
{
  std::vector<Index> parent(std::size_t(r.NumberOfPoints()));
  std::vector<char> used(parent.size(), 0);
  for (std::size_t p = 0; p < parent.size(); ++p)
  {
    parent[p] = Index(p);
  }
  auto root = [&](Index x) {
    while (parent[std::size_t(x)] != x)
    {
      x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
    }
    return x;
  };
  for (Index t = 0; t < r.NumberOfCells(); ++t)
  {
    if (r.imaginary[std::size_t(t)])
    {
      continue;
    }
    for (int k = 0; k < 4; ++k)
    {
      used[std::size_t(r.tets[std::size_t(4 * t + k)])] = 1;
      parent[std::size_t(root(r.tets[std::size_t(4 * t + k)]))] = root(r.tets[std::size_t(4 * t)]);
    }
  }
  Index n = 0;
  for (std::size_t p = 0; p < parent.size(); ++p)
  {
    n += used[p] && root(Index(p)) == Index(p);
  }
  return n;
}

/// Two 4 x 4 x 3 blocks half a unit apart along x (collapses in the convexified mesh could join
/// them).
TetMeshData TwoBlocks()
{
  TetMeshData d = test::Block(4, 4, 3);
  const Index first = d.NumberOfPoints();
  TetMeshData b = test::Block(4, 4, 3);
  for (std::size_t k = 0; k < b.points.size(); k += 3)
  {
    b.points[k] += 3.5;
  }
  for (std::int64_t v : b.tets)
  {
    d.tets.push_back(v + first);
  }
  d.points.insert(d.points.end(), b.points.begin(), b.points.end());
  d.scalars.insert(d.scalars.end(), b.scalars.begin(), b.scalars.end());
  return d;
}

/// F8/F9 keep the two blocks of `f` (TwoBlocks) apart in a run to 2 % with the `Best` placement
/// and no feature test, and without them the same run joins the blocks (both reach the target
/// of 4 real cells); returns the options of that run (topology tests on).
EdgeCollapseOptions ExpectTopologyTestsKeepBlocksApart(const Fixture& f, EdgeCollapseOptions o)
{
  o.targetFraction = 0.02;
  o.placement = VertexPlacement::Best;
  o.featureAngleDegrees = 180.0;
  const Simplified s = Simplify(f, o);
  EXPECT_TRUE(s.status.HasResult()) << s.status.message;
  EXPECT_GT(s.result.rejectedTopology, 0);
  CheckSimplified(f, s.result);
  EXPECT_EQ(RealVertexComponents(s.result), 2) << "F8/F9 keep the two blocks apart";
  EdgeCollapseOptions free = o;
  free.topologyTests = 0;
  const Simplified joined = Simplify(f, free);
  EXPECT_TRUE(joined.status.HasResult()) << joined.status.message;
  EXPECT_EQ(joined.result.rejectedTopology, 0);
  CheckSimplified(f, joined.result);
  EXPECT_EQ(RealVertexComponents(joined.result), 1) << "collapses across the gap joined them";
  return o;
}

TEST(EdgeCollapse, TopologyTestsKeepComponentsApart)
{
  // two blocks half a unit apart: collapses in the convexified mesh can join them. F8 and F9
  // keep edge (vertex) connectivity, the thesis's notion, so the components are counted by shared
  // vertices (blocks joined at a vertex still count two face-connected components). The
  // feature test is off: every edge of a block's boundary is a feature edge, so it alone would
  // stop the run long before the blocks could meet.
  const Fixture f = Convexified(TwoBlocks());
  ASSERT_EQ(RealComponents(f.convex.points, f.convex.tets, f.convex.imaginary), 2);
  EdgeCollapseOptions o = ExpectTopologyTestsKeepBlocksApart(f, EdgeCollapseOptions());
  // with the feature test on (the default) the blocks keep their shape and stay apart anyway
  o.featureAngleDegrees = 60.0;
  const Simplified features = Simplify(f, o);
  ASSERT_TRUE(features.status.HasResult()) << features.status.message;
  EXPECT_GT(features.result.rejectedFeature, 0);
  EXPECT_EQ(features.result.maxBoundaryError, 0.0) << "only in-plane collapses";
  EXPECT_EQ(RealVertexComponents(features.result), 2);
}

TEST(EdgeCollapse, EndpointPlacementKeepsPositions)
{
  const Fixture f = Trefoil();
  EdgeCollapseOptions o;
  o.placement = VertexPlacement::Endpoint;
  const Simplified s = Simplify(f, o);
  ASSERT_TRUE(s.status.HasResult()) << s.status.message;
  EXPECT_GT(s.result.collapses, 100);
  CheckSimplified(f, s.result);
  std::set<std::tuple<double, double, double>> inputPoints;
  for (Index p = 0; p < f.convex.NumberOfPoints(); ++p)
  {
    const glm::dvec3 x = f.convex.View().Point(p);
    inputPoints.insert({ x.x, x.y, x.z });
  }
  for (Index p = 0; p < s.result.NumberOfPoints(); ++p)
  {
    const glm::dvec3 x = View(s.result).Point(p);
    ASSERT_TRUE(inputPoints.count({ x.x, x.y, x.z })) << "point " << p << " moved";
  }
}

TEST(EdgeCollapse, TargetCountAndOptimalPlacement)
{
  const Fixture f = Trefoil();
  EdgeCollapseOptions o;
  o.targetCells = 1000;
  o.placement = VertexPlacement::Optimal;
  const Simplified s = Simplify(f, o);
  ASSERT_TRUE(s.status.IsOk()) << s.status.message;
  EXPECT_LE(s.result.NumberOfRealCells(), 1000);
  EXPECT_GT(s.result.NumberOfRealCells(), 990) << "collapses remove a few cells each";
  CheckSimplified(f, s.result);
  EXPECT_EQ(RealComponents(s.result.points, s.result.tets, s.result.imaginary), 1);
  // the quadric optimum is neither an input point nor an edge midpoint for some vertices (on the
  // curved tube the planes around a boundary vertex meet off the edge)
  std::set<std::tuple<double, double, double>> inputPoints;
  for (Index p = 0; p < f.convex.NumberOfPoints(); ++p)
  {
    const glm::dvec3 x = f.convex.View().Point(p);
    inputPoints.insert({ x.x, x.y, x.z });
  }
  Index moved = 0;
  for (Index k = 0; k < s.result.NumberOfPoints(); ++k)
  {
    const glm::dvec3 x = View(s.result).Point(k);
    const Index n =
      s.result.stencilOffsets[std::size_t(k + 1)] - s.result.stencilOffsets[std::size_t(k)];
    const bool midpointOfTwo = n == 2 &&
      s.result.stencilWeights[std::size_t(s.result.stencilOffsets[std::size_t(k)])] == 0.5;
    moved += !inputPoints.count({ x.x, x.y, x.z }) && !midpointOfTwo;
  }
  EXPECT_GT(moved, 0);
  // the same target with the midpoint reaches the same count through other collapses
  o.placement = VertexPlacement::Midpoint;
  const Simplified mid = Simplify(f, o);
  ASSERT_TRUE(mid.status.IsOk()) << mid.status.message;
  EXPECT_LE(mid.result.NumberOfRealCells(), 1000);
  EXPECT_NE(mid.result.points, s.result.points);
}

TEST(EdgeCollapse, FoldOverTestRefusesTurningFaces)
{
  const Fixture f = Trefoil();
  EdgeCollapseOptions o;
  o.targetFraction = 0.2;
  o.foldOverAngleDegrees = 180.0;
  const Simplified off = Simplify(f, o);
  ASSERT_TRUE(off.status.HasResult()) << off.status.message;
  EXPECT_EQ(off.result.rejectedFoldOver, 0);
  o.foldOverAngleDegrees = 20.0;
  const Simplified strict = Simplify(f, o);
  ASSERT_TRUE(strict.status.HasResult()) << strict.status.message;
  EXPECT_GT(strict.result.rejectedFoldOver, 0);
  CheckSimplified(f, strict.result);
  // independently: every real boundary face of the result that also was a real boundary face
  // of the input (same three points, unmoved) is unchanged; faces at moved vertices turned by
  // at most 20 degrees each step, so the boundary's total area changes little
  auto area = [](const std::vector<double>& xyz, const std::vector<std::array<Index, 3>>& faces) {
    const PointView p(xyz.data(), Index(xyz.size() / 3));
    double a = 0.0;
    for (const auto& t : faces)
    {
      a += 0.5 * glm::length(glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]));
    }
    return a;
  };
  TetMesh in = f.convex.View();
  TetMesh outStrict = View(strict.result), outOff = View(off.result);
  const double a0 = area(f.convex.points, RealBoundary(in, f.convex.imaginary));
  const double aStrict =
    area(strict.result.points, RealBoundary(outStrict, strict.result.imaginary));
  const double aOff = area(off.result.points, RealBoundary(outOff, off.result.imaginary));
  EXPECT_LT(std::abs(aStrict - a0), std::abs(aOff - a0))
    << "the strict test keeps the boundary closer to the original";
}

/// Recomputes the feature edges of the result's real boundary (independently, from its
/// geometry) and compares them with the input's: no corner moved (the guarantee) and, unless
/// `allowNew`, none appeared and every feature vertex of the result was one before. (New ones
/// are not excluded by the tests: the fold-over angle bounds how far a face turns, not the
/// dihedral angles it makes; in the greedy order the heat sink gets none.)
void CheckFeatureCorners(const Fixture& f, const EdgeCollapseResult& r, bool allowNew = false)
{
  SCOPED_TRACE("feature corners and lines");
  auto corners = [](const std::vector<double>& xyz, const std::vector<std::array<Index, 3>>& faces,
                   std::set<std::tuple<double, double, double>>& featurePoints) {
    // outward orientation is not needed for dihedral angles of a closed surface: orient each
    // face as RealBoundary gives it (FacePoint order) made outward by the test below
    BoundarySurfaceOptions bo;
    bo.featureAngleDegrees = 60.0;
    BoundarySurfaceResult r;
    EXPECT_TRUE(
      AnalyzeBoundarySurface(PointView(xyz.data(), Index(xyz.size() / 3)), faces, bo, r).IsOk());
    std::map<Index, int> degree;
    for (const auto& e : r.featureEdges)
    {
      ++degree[e[0]];
      ++degree[e[1]];
    }
    std::set<std::tuple<double, double, double>> result;
    for (const auto& d : degree)
    {
      const double* x = &xyz[std::size_t(3 * d.first)];
      featurePoints.insert({ x[0], x[1], x[2] });
      if (d.second != 2)
      {
        result.insert({ x[0], x[1], x[2] });
      }
    }
    return result;
  };
  TetMesh in = f.convex.View(), out = View(r);
  std::set<std::tuple<double, double, double>> featureIn, featureOut;
  const auto cornersIn =
    corners(f.convex.points, OutwardRealBoundary(in, f.convex.imaginary), featureIn);
  const auto cornersOut = corners(r.points, OutwardRealBoundary(out, r.imaginary), featureOut);
  EXPECT_GT(cornersIn.size(), 8u);
  for (const auto& x : cornersIn)
  {
    EXPECT_TRUE(cornersOut.count(x)) << "corner (" << std::get<0>(x) << ", " << std::get<1>(x)
                                     << ", " << std::get<2>(x) << ") moved or is no corner";
  }
  for (const auto& x : cornersOut)
  {
    if (allowNew)
    {
      break;
    }
    EXPECT_TRUE(cornersIn.count(x)) << "a new corner at (" << std::get<0>(x) << ", "
                                    << std::get<1>(x) << ", " << std::get<2>(x) << ")";
  }
  for (const auto& x : featureOut)
  {
    if (allowNew)
    {
      break;
    }
    EXPECT_TRUE(featureIn.count(x))
      << "a feature vertex of the result that was none before: (" << std::get<0>(x) << ", "
      << std::get<1>(x) << ", " << std::get<2>(x) << ")";
  }
}

TEST(EdgeCollapse, FeatureCornersStayAndFeatureEdgesStayOnTheirLines)
{
  // the heat sink simplified to 15 %
  const Fixture f = HeatSink();
  EdgeCollapseOptions o;
  o.targetFraction = 0.15;
  o.placement = VertexPlacement::Best;
  const Simplified s = Simplify(f, o);
  ASSERT_TRUE(s.status.HasResult()) << s.status.message;
  EXPECT_GT(s.result.rejectedFeature, 0);
  CheckSimplified(f, s.result);
  CheckFeatureCorners(f, s.result);
}

/// The smallest volume / longest edge^3 of the cells (a regular tetrahedron has 0.118).
double SmallestShape(const std::vector<double>& points, const std::vector<std::int64_t>& tets)
{
  const TetMesh m(PointView(points.data(), Index(points.size() / 3)),
    TetView(tets.data(), Index(tets.size() / 4)));
  double smallest = HUGE_VAL;
  for (Index t = 0; t < m.NumberOfCells(); ++t)
  {
    double longest = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        longest = std::max(longest, glm::length(m.CellPoint(t, i) - m.CellPoint(t, j)));
      }
    }
    smallest = std::min(smallest, m.SignedVolume(t) / (longest * longest * longest));
  }
  return smallest;
}

TEST(EdgeCollapse, TetrahedralizedCurvilinearGrid)
{
  // a quarter annulus, r in [1, 2], 8 x 24 x 4 points, as tetrahedra: curved inner and outer
  // walls, the inner one non-convex (its gap to the hull is filled with imaginary cells);
  // scalar = r^2
  TetMeshData d = test::QuarterAnnulus(8, 24, 4);
  for (double& value : d.scalars)
  {
    value *= value;
  }
  const Fixture f = Convexified(d);
  ASSERT_GT(f.convex.NumberOfCells(), d.NumberOfCells()) << "the inner wall's gap is filled";
  EdgeCollapseOptions o;
  o.targetFraction = 0.3;
  o.placement = VertexPlacement::Optimal;
  o.maxScalarError = 0.05;
  const Simplified s = Simplify(f, o);
  ASSERT_TRUE(s.status.HasResult()) << s.status.message;
  EXPECT_GT(s.result.collapses, 300);
  CheckSimplified(f, s.result);
  EXPECT_EQ(RealComponents(s.result.points, s.result.tets, s.result.imaginary), 1);
  const double measured = MeasuredScalarError(f, s.result);
  EXPECT_LE(measured, 0.05 + 1e-9);
  EXPECT_NEAR(s.result.maxScalarError, measured, 1e-9);
  EXPECT_LT(s.seconds, 10.0);
}

TEST(EdgeCollapse, NoSlivers)
{
  // the heat sink at 15 %, optimal placement: without the sliver test, collapses next to the
  // flat fin sides leave imaginary cells that are flat up to rounding (all positive by the
  // exact test); with it no changed cell is flatter than the bound
  const Fixture f = HeatSink();
  const double input = SmallestShape(f.convex.points, f.convex.tets);
  EdgeCollapseOptions o;
  o.targetFraction = 0.15;
  o.placement = VertexPlacement::Optimal;
  o.minRelativeVolume = 0.0;
  const Simplified off = Simplify(f, o);
  ASSERT_TRUE(off.status.HasResult()) << off.status.message;
  CheckSimplified(f, off.result);
  EXPECT_EQ(off.result.rejectedSliver, 0);
  const double offShape = SmallestShape(off.result.points, off.result.tets);
  EXPECT_LT(offShape, 1e-12) << "the test needs a run that makes slivers";
  for (const double bound : { 1e-6, 1e-3 })
  {
    o.minRelativeVolume = bound;
    const Simplified on = Simplify(f, o);
    ASSERT_TRUE(on.status.HasResult()) << on.status.message;
    CheckSimplified(f, on.result);
    EXPECT_GT(on.result.rejectedSliver, 0);
    const double onShape = SmallestShape(on.result.points, on.result.tets);
    EXPECT_GE(onShape, std::min(bound, input)) << "bound " << bound;
    EXPECT_LE(
      on.result.NumberOfRealCells(), Index(std::ceil(0.15 * double(on.result.inputRealCells))))
      << "the target is still reached";
  }
  o.minRelativeVolume = 0.2;
  const Simplified bad = Simplify(f, o);
  EXPECT_FALSE(bad.status.HasResult());
  EXPECT_NE(bad.status.message.find("relative cell volume"), std::string::npos)
    << bad.status.message;
}

TEST(EdgeCollapse, AlreadyConvexMeshNeedsNoImaginaryCells)
{
  // a block is convex: no Imaginary flags needed, every cell real; the block's 8 corners and
  // its 12 edges (feature lines) stay, its flat sides are simplified in their planes
  TetMeshData d = test::Block(6, 6, 6);
  Fixture f;
  f.input = d;
  f.convex.points = d.points;
  f.convex.tets = d.tets;
  f.convex.scalars = d.scalars;
  f.convex.imaginary.assign(std::size_t(d.NumberOfCells()), 0);
  TetMesh mesh = d.View();
  EdgeCollapseResult r;
  EdgeCollapseOptions o;
  o.targetFraction = 0.2;
  o.placement = VertexPlacement::Best;
  const Status st = SimplifyByEdgeCollapse(
    mesh, nullptr, ScalarView(d.scalars.data(), d.NumberOfPoints()), o, true, r);
  ASSERT_TRUE(st.HasResult()) << st.message;
  EXPECT_GT(r.collapses, 100);
  EXPECT_EQ(r.hullCellsInserted, 0) << "the boundary is the hull: F6 cones need a real cell off it";
  EXPECT_EQ(r.NumberOfRealCells(), r.NumberOfCells());
  EXPECT_EQ(r.maxBoundaryError, 0.0) << "a block's boundary is its hull, which never bends";
  CheckSimplified(f, r);
}

TEST(EdgeCollapse, NonManifoldRealBoundaryIsKept)
{
  // two blocks sharing only an edge: the real boundary is not a 2-manifold there; the shared
  // edge's points never move and the blocks stay joined along it
  TetMeshData d = test::Block(3, 3, 3);
  const TetMeshData b = test::Block(3, 3, 3);
  std::vector<std::int64_t> map;
  for (Index p = 0; p < b.NumberOfPoints(); ++p)
  {
    const double x = b.points[std::size_t(3 * p)] + 2.0, y = b.points[std::size_t(3 * p + 1)] + 2.0,
                 z = b.points[std::size_t(3 * p + 2)];
    Index same = -1;
    for (Index q = 0; q < 27; ++q)
    {
      if (d.points[std::size_t(3 * q)] == x && d.points[std::size_t(3 * q + 1)] == y &&
        d.points[std::size_t(3 * q + 2)] == z)
      {
        same = q;
      }
    }
    if (same < 0)
    {
      same = d.NumberOfPoints();
      d.points.insert(d.points.end(), { x, y, z });
      d.scalars.push_back(b.scalars[std::size_t(p)]);
    }
    map.push_back(same);
  }
  for (std::int64_t v : b.tets)
  {
    d.tets.push_back(map[std::size_t(v)]);
  }
  ASSERT_EQ(d.NumberOfPoints(), 51);
  const Fixture f = Convexified(d);
  EdgeCollapseOptions o;
  o.targetFraction = 0.1;
  o.placement = VertexPlacement::Best;
  const Simplified s = Simplify(f, o);
  ASSERT_TRUE(s.status.HasResult()) << s.status.message;
  EXPECT_NE(
    s.result.boundaryDefects.find("2 edges shared by more than two faces"), std::string::npos)
    << s.result.boundaryDefects;
  EXPECT_GT(s.result.collapses, 10) << "the rest of the blocks is simplified";
  CheckSimplified(f, s.result);
  // the points (2, 2, z) of the shared edge are still there, used by real cells of both blocks
  for (double z : { 0.0, 1.0, 2.0 })
  {
    Index found = -1;
    for (Index p = 0; p < s.result.NumberOfPoints(); ++p)
    {
      const double* x = &s.result.points[std::size_t(3 * p)];
      found = x[0] == 2.0 && x[1] == 2.0 && x[2] == z ? p : found;
    }
    ASSERT_GE(found, 0) << "z = " << z;
    int left = 0, right = 0;
    for (Index t = 0; t < s.result.NumberOfCells(); ++t)
    {
      if (s.result.imaginary[std::size_t(t)])
      {
        continue;
      }
      double cx = 0.0;
      bool uses = false;
      for (int k = 0; k < 4; ++k)
      {
        const Index v = s.result.tets[std::size_t(4 * t + k)];
        cx += 0.25 * s.result.points[std::size_t(3 * v)];
        uses = uses || v == found;
      }
      left += uses && cx < 2.0;
      right += uses && cx > 2.0;
    }
    EXPECT_GT(left, 0) << "z = " << z;
    EXPECT_GT(right, 0) << "z = " << z;
  }
}

TEST(EdgeCollapse, DropImaginaryCells)
{
  const Fixture f = Trefoil();
  TetMesh mesh = f.convex.View();
  EdgeCollapseResult r;
  const Status st = SimplifyByEdgeCollapse(mesh, f.convex.imaginary.data(),
    ScalarView(f.convex.scalars.data(), f.convex.NumberOfPoints()), {}, false, r);
  ASSERT_TRUE(st.HasResult()) << st.message;
  EXPECT_EQ(r.NumberOfRealCells(), r.NumberOfCells());
  EXPECT_LE(r.NumberOfCells(), r.inputRealCells / 2 + 1);
}

TEST(EdgeCollapseBadInput, NonConvexMeshIsRejected)
{
  const TetMeshData d = test::Generated(GenerateTrefoilTube, 3000);
  TetMesh mesh = d.View();
  EdgeCollapseResult r;
  const Clock::time_point start = Clock::now();
  const Status st = SimplifyByEdgeCollapse(mesh, nullptr, ScalarView(), {}, true, r);
  EXPECT_EQ(st.code, Status::Code::Error);
  EXPECT_NE(st.message.find("run gumConvexify first"), std::string::npos) << st.message;
  EXPECT_EQ(r.NumberOfCells(), 0);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 5.0);
}

TEST(EdgeCollapseBadInput, BadOptions)
{
  const Fixture f = Trefoil(1000);
  EdgeCollapseOptions o;
  o.targetFraction = 0.0;
  EXPECT_EQ(Simplify(f, o).status.code, Status::Code::Error);
  o.targetFraction = 0.5;
  o.maxScalarError = -1.0;
  EXPECT_EQ(Simplify(f, o).status.code, Status::Code::Error);
}

TEST(EdgeCollapseBadInput, AbortStopsQuickly)
{
  class Stop : public ProgressVisitor
  {
  public:
    bool Progress(double f) override { return f < 0.2; }
  } stop;
  const Fixture f = Trefoil(20000);
  EdgeCollapseOptions o;
  o.targetFraction = 0.1;
  const Simplified s = Simplify(f, o, &stop);
  EXPECT_EQ(s.status.code, Status::Code::Aborted);
  EXPECT_EQ(s.result.NumberOfCells(), 0);
  EXPECT_LT(s.seconds, 10.0);
}

// ---- multiple-choice selection (EdgeSelection::MultipleChoice) ------------------------------
// The fast mode changes only which edge is tried next; every test of a collapse is the same.
// So its results go through the same independent checks as the greedy mode's, on the same
// meshes, and it must be reproducible: a seed always gives the same mesh.

EdgeCollapseOptions MultipleChoice(std::uint64_t seed = 1)
{
  EdgeCollapseOptions o;
  o.selection = EdgeSelection::MultipleChoice;
  o.seed = seed;
  return o;
}

TEST(EdgeCollapseMultipleChoice, TrefoilHalvedValidAndReproducible)
{
  const Fixture f = Trefoil();
  EdgeCollapseOptions o = MultipleChoice();
  o.targetFraction = 0.5;
  const Simplified s = Simplify(f, o);
  ASSERT_TRUE(s.status.IsOk()) << s.status.message;
  EXPECT_LE(s.result.NumberOfRealCells(), Index(std::ceil(0.5 * double(s.result.inputRealCells))))
    << "the target is reached";
  // the random steps did the work (a greedy finish only follows a stall)
  EXPECT_EQ(s.result.multipleChoiceCollapses, s.result.collapses);
  EXPECT_GE(s.result.multipleChoiceSteps, s.result.collapses);
  EXPECT_GT(s.result.thresholdRaises, 0) << "the cost threshold rose from 0";
  CheckSimplified(f, s.result);
  EXPECT_EQ(RealComponents(s.result.points, s.result.tets, s.result.imaginary), 1)
    << "F8/F9 keep the knot in one piece";
  // the threshold orders the collapses by cost bands: the first tenth's dearest collapse is
  // cheaper than the last tenth's
  double early = 0.0, late = 0.0;
  const std::size_t tenth = s.result.steps.size() / 10;
  for (std::size_t k = 0; k < tenth; ++k)
  {
    early = std::max(early, s.result.steps[k].cost);
    late = std::max(late, s.result.steps[s.result.steps.size() - 1 - k].cost);
  }
  EXPECT_LT(early, late) << "cheap collapses first";
  // reproducible: the same seed gives the same mesh and steps; another seed another mesh
  const Simplified again = Simplify(f, o);
  EXPECT_EQ(again.result.points, s.result.points);
  EXPECT_EQ(again.result.tets, s.result.tets);
  ASSERT_EQ(again.result.steps.size(), s.result.steps.size());
  for (std::size_t k = 0; k < s.result.steps.size(); ++k)
  {
    ASSERT_EQ(again.result.steps[k].kept, s.result.steps[k].kept) << "step " << k;
    ASSERT_EQ(again.result.steps[k].removed, s.result.steps[k].removed) << "step " << k;
  }
  o.seed = 2;
  const Simplified other = Simplify(f, o);
  ASSERT_TRUE(other.status.IsOk()) << other.status.message;
  EXPECT_NE(other.result.tets, s.result.tets) << "the seed decides the draws";
  CheckSimplified(f, other.result);
  // the combinatorial conformity check never disagrees with the inversion test here either
  o.seed = 1;
  o.verifyConformity = true;
  const Simplified verified = Simplify(f, o);
  EXPECT_EQ(verified.result.rejectedConformity, 0);
  EXPECT_EQ(verified.result.tets, s.result.tets);
}

TEST(EdgeCollapseMultipleChoice, HeatSinkKeepsFeaturesAndTheFlatSidesFirst)
{
  // as HeatSinkWithCavity: 40 % of the heat sink's cells go by collapses that cost only rounding.
  // The threshold starts at 0 and rises only when the draws find nothing below it, so the fast
  // mode also takes them first and the boundary stays put
  const Fixture f = HeatSink();
  EdgeCollapseOptions o = MultipleChoice();
  o.targetFraction = 0.4;
  o.placement = VertexPlacement::Best;
  const Simplified s = Simplify(f, o);
  ASSERT_TRUE(s.status.IsOk()) << s.status.message;
  EXPECT_LE(s.result.NumberOfRealCells(), Index(std::ceil(0.4 * 2870)));
  CheckSimplified(f, s.result);
  EXPECT_EQ(RealComponents(s.result.points, s.result.tets, s.result.imaginary), 1);
  EXPECT_LT(s.result.maxBoundaryError, 1e-6);
  CheckFeatureCorners(f, s.result);
  // on to 15 % (as FeatureCornersStayAndFeatureEdgesStayOnTheirLines): every corner stays; in
  // this order a few collapses fold faces of the sides by more than the feature angle (within
  // the fold-over angle), so new feature vertices appear, which the greedy order avoids here
  o.targetFraction = 0.15;
  const Simplified deep = Simplify(f, o);
  ASSERT_TRUE(deep.status.HasResult()) << deep.status.message;
  EXPECT_GT(deep.result.rejectedFeature, 0);
  CheckSimplified(f, deep.result);
  CheckFeatureCorners(f, deep.result, true);
}

TEST(EdgeCollapseMultipleChoice, BoundsHoldAndTheGreedyFinishReachesThem)
{
  // a scalar bound: the random steps stall when most draws break it; the greedy passes finish
  // the run, so it stops where no collapse passes any more, as in the greedy mode
  const Fixture f = Trefoil();
  EdgeCollapseOptions o = MultipleChoice();
  o.targetFraction = 0.1;
  o.maxScalarError = 0.05;
  const Simplified s = Simplify(f, o);
  ASSERT_TRUE(s.status.HasResult()) << s.status.message;
  EXPECT_EQ(s.status.code, Status::Code::Warning) << "the bound, not the target, stopped it";
  EXPECT_GT(s.result.rejectedError, 0);
  EXPECT_GT(s.result.multipleChoiceCollapses, 50);
  EXPECT_LT(s.result.multipleChoiceCollapses, s.result.collapses) << "greedy passes finished";
  CheckSimplified(f, s.result);
  const double measured = MeasuredScalarError(f, s.result);
  EXPECT_LE(measured, 0.05 + 1e-9);
  EXPECT_NEAR(s.result.maxScalarError, measured, 1e-9);
  // a boundary bound of 0 on the heat sink: the real region stays exactly, and the run gets as
  // far as the greedy one (below a quarter of the cells)
  const Fixture h = HeatSink();
  const double before = RealVolume(h.convex.points, h.convex.tets, h.convex.imaginary);
  EdgeCollapseOptions z = MultipleChoice();
  z.targetCells = 0;
  z.maxBoundaryError = 0.0;
  z.placement = VertexPlacement::Best;
  const Simplified zero = Simplify(h, z);
  ASSERT_TRUE(zero.status.HasResult()) << zero.status.message;
  EXPECT_EQ(zero.status.code, Status::Code::Warning);
  EXPECT_LT(zero.result.NumberOfRealCells(), zero.result.inputRealCells / 4);
  EXPECT_EQ(zero.result.maxBoundaryError, 0.0);
  EXPECT_NEAR(RealVolume(zero.result.points, zero.result.tets, zero.result.imaginary), before,
    1e-12 * before);
  CheckSimplified(h, zero.result);
}

TEST(EdgeCollapseMultipleChoice, HullTopologyAndTargetCount)
{
  // F6 cones and the F7 guard
  const Fixture f = Trefoil();
  EdgeCollapseOptions o = MultipleChoice();
  o.targetFraction = 0.3;
  const Simplified s = Simplify(f, o);
  ASSERT_TRUE(s.status.IsOk()) << s.status.message;
  EXPECT_GT(s.result.hullCellsInserted, 0);
  EXPECT_GT(s.result.rejectedLoopGuard, 0);
  CheckSimplified(f, s.result);
  // a target count with the optimal placement
  o.targetFraction = 0.5;
  o.targetCells = 1000;
  o.placement = VertexPlacement::Optimal;
  const Simplified count = Simplify(f, o);
  ASSERT_TRUE(count.status.IsOk()) << count.status.message;
  EXPECT_LE(count.result.NumberOfRealCells(), 1000);
  EXPECT_GT(count.result.NumberOfRealCells(), 990) << "collapses remove a few cells each";
  CheckSimplified(f, count.result);
  // F8/F9 keep two blocks apart (as TopologyTestsKeepComponentsApart)
  ExpectTopologyTestsKeepBlocksApart(Convexified(TwoBlocks()), MultipleChoice());
}

TEST(EdgeCollapseMultipleChoice, CurvilinearGridWithScalarBound)
{
  TetMeshData d = test::QuarterAnnulus(8, 24, 4);
  for (double& value : d.scalars)
  {
    value *= value;
  }
  const Fixture f = Convexified(d);
  EdgeCollapseOptions o = MultipleChoice(7);
  o.targetFraction = 0.3;
  o.placement = VertexPlacement::Optimal;
  o.maxScalarError = 0.05;
  const Simplified s = Simplify(f, o);
  ASSERT_TRUE(s.status.HasResult()) << s.status.message;
  EXPECT_GT(s.result.collapses, 300);
  CheckSimplified(f, s.result);
  const double measured = MeasuredScalarError(f, s.result);
  EXPECT_LE(measured, 0.05 + 1e-9);
  EXPECT_NEAR(s.result.maxScalarError, measured, 1e-9);
}

TEST(EdgeCollapseMultipleChoiceBadInput, OptionsAndAbort)
{
  const Fixture f = Trefoil(1000);
  EdgeCollapseOptions o = MultipleChoice();
  o.candidatesPerStep = 0;
  EXPECT_EQ(Simplify(f, o).status.code, Status::Code::Error);
  o.candidatesPerStep = 65;
  EXPECT_EQ(Simplify(f, o).status.code, Status::Code::Error);
  o.candidatesPerStep = 64;
  EXPECT_TRUE(Simplify(f, o).status.HasResult()) << "64 is allowed";
  class Stop : public ProgressVisitor
  {
  public:
    bool Progress(double fraction) override { return fraction < 0.2; }
  } stop;
  const Fixture big = Trefoil(20000);
  EdgeCollapseOptions a = MultipleChoice();
  a.targetFraction = 0.1;
  const Simplified s = Simplify(big, a, &stop);
  EXPECT_EQ(s.status.code, Status::Code::Aborted);
  EXPECT_EQ(s.result.NumberOfCells(), 0);
  EXPECT_LT(s.seconds, 10.0);
}
