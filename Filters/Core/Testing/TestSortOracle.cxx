// SPDX-License-Identifier: BSD-3-Clause
// Tests of the sort oracle: its ray sequences against a brute-force ray/tetrahedron clipper,
// the violation definition on hand-made sequences (order, clusters, skipped cells, direction),
// and that it tells a correct order from reversed and shuffled ones.
#include "SortOracle.h"
#include "SortTestSupport.h"
#include "TestMeshes.h"

#include "gum/VisibilitySort.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

using namespace gum;
using namespace gum::sorttest;

namespace
{
/// Every cell the line origin + t direction (t >= 0) crosses, by clipping against each cell.
std::vector<Index> BruteForceCells(
  const TetMeshData& m, const glm::dvec3& origin, const glm::dvec3& direction, double minimum)
{
  std::vector<std::pair<double, Index>> hits;
  for (Index t = 0; t < m.NumberOfCells(); ++t)
  {
    glm::dvec3 p[4];
    for (int k = 0; k < 4; ++k)
    {
      const Index v = m.tets[4 * t + k];
      p[k] = glm::dvec3(m.points[3 * v], m.points[3 * v + 1], m.points[3 * v + 2]);
    }
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4 && t0 < t1; ++i)
    {
      const glm::dvec3& a = p[TetMesh::FaceVertex[i][0]];
      glm::dvec3 n = glm::cross(p[TetMesh::FaceVertex[i][1]] - a, p[TetMesh::FaceVertex[i][2]] - a);
      if (glm::dot(n, p[TetMesh::OppositeVertex[i]] - a) > 0.0)
      {
        n = -n; // outward
      }
      const double nd = glm::dot(n, direction);
      const double na = glm::dot(n, a - origin);
      if (nd > 0.0)
      {
        t1 = std::min(t1, na / nd);
      }
      else if (nd < 0.0)
      {
        t0 = std::max(t0, na / nd);
      }
      else if (na < 0.0)
      {
        t1 = -1.0; // parallel and outside
      }
    }
    if (t1 - t0 > minimum)
    {
      hits.push_back({ t0, t });
    }
  }
  std::sort(hits.begin(), hits.end());
  std::vector<Index> cells;
  for (const auto& h : hits)
  {
    cells.push_back(h.second);
  }
  return cells;
}

RayCellSequences HandMade(const std::vector<std::vector<Index>>& rays)
{
  RayCellSequences s;
  s.width = int(rays.size());
  s.height = 1;
  s.offsets.push_back(0);
  for (const auto& r : rays)
  {
    s.cells.insert(s.cells.end(), r.begin(), r.end());
    s.offsets.push_back(Index(s.cells.size()));
  }
  return s;
}
} // namespace

TEST(SortOracle, RaySequencesMatchABruteForceClipper)
{
  for (int which = 0; which < 3; ++which)
  {
    TetMeshData data =
      which == 0 ? SphereMesh(800, 0.2) : (which == 1 ? Trefoil(1500) : HeatSink(1500));
    TetMesh mesh = data.View();
    SortOracle oracle(mesh);
    ASSERT_TRUE(oracle.Prepare().HasResult());
    const Bounds b = BoundsOf(data);
    Random random(100 + which);
    Index compared = 0;
    for (int v = 0; v < 4; ++v)
    {
      const Camera camera = RandomCamera(random, b, false, 12);
      SortOracleOptions options;
      options.minimumSegment = 1e-6;
      RayCellSequences sequences;
      ASSERT_TRUE(oracle.Trace(camera, options, sequences).IsOk());
      ASSERT_EQ(sequences.NumberOfRays(), 144);
      for (int j = 0; j < 12; ++j)
      {
        for (int i = 0; i < 12; ++i)
        {
          glm::dvec3 origin, direction;
          camera.Ray(i, j, origin, direction);
          const std::vector<Index> expected =
            BruteForceCells(data, origin, direction, 1e-6 * 2.0 * b.radius);
          const Index r = Index(j) * 12 + i;
          const std::vector<Index> got(sequences.cells.begin() + sequences.offsets[r],
            sequences.cells.begin() + sequences.offsets[r + 1]);
          EXPECT_EQ(got, expected)
            << "mesh " << which << " view " << v << " pixel " << i << "," << j;
          compared += Index(expected.size());
        }
      }
    }
    EXPECT_GT(compared, 500);
  }
}

TEST(SortOracle, ViolationDefinition)
{
  // one ray meeting cells 0, 1, 2 front to back (0 nearest); another meeting 3 then 0
  const RayCellSequences s = HandMade({ { 0, 1, 2 }, { 3, 0 } });
  SortOracleReport r;
  // back to front 2, 1, 0 and 3 nearer than 0: correct
  ASSERT_TRUE(SortOracle::Count(s, 4, { 2, 1, 0, 3 }, false, {}, r).IsOk());
  EXPECT_EQ(r.pixels, 2);
  EXPECT_EQ(r.pixelsHit, 2);
  EXPECT_EQ(r.pixelsOrdered, 2);
  EXPECT_EQ(r.violatedPixels, 0);
  EXPECT_EQ(r.violatedPairs, 0);
  // the same order given front to back is wrong everywhere
  ASSERT_TRUE(SortOracle::Count(s, 4, { 2, 1, 0, 3 }, true, {}, r).IsOk());
  EXPECT_EQ(r.violatedPixels, 2);
  EXPECT_EQ(r.violatedPairs, 3);
  // 1 and 2 swapped: the first ray is violated (one pair), the second is not
  ASSERT_TRUE(SortOracle::Count(s, 4, { 1, 2, 0, 3 }, false, {}, r).IsOk());
  EXPECT_EQ(r.violatedPixels, 1);
  EXPECT_EQ(r.violatedPairs, 1);
  // ... unless 1 and 2 form a cyclic cluster (positions 0-1 of the order): exempt
  ASSERT_TRUE(SortOracle::Count(s, 4, { 1, 2, 0, 3 }, false, { { 0, 2 } }, r).IsOk());
  EXPECT_EQ(r.violatedPixels, 0);
  EXPECT_EQ(r.exemptPairs, 1);
  // a violation across a non-adjacent pair is still caught (2 composited after 0)
  ASSERT_TRUE(SortOracle::Count(s, 4, { 1, 0, 2, 3 }, false, {}, r).IsOk());
  EXPECT_EQ(r.violatedPixels, 1);
  // cells absent from the order (imaginary, invisible) are skipped, not violations
  ASSERT_TRUE(SortOracle::Count(s, 4, { 2, 0 }, false, {}, r).IsOk());
  EXPECT_EQ(r.violatedPixels, 0);
  EXPECT_EQ(r.skippedSegments, 2);
  EXPECT_EQ(r.pixelsOrdered, 1);
  ASSERT_TRUE(SortOracle::Count(s, 4, { 0, 2 }, false, {}, r).IsOk());
  EXPECT_EQ(r.violatedPixels, 1);
  // bad input
  EXPECT_EQ(SortOracle::Count(s, 4, { 0, 7 }, false, {}, r).code, Status::Code::Error);
  EXPECT_EQ(SortOracle::Count(s, 4, { 0, 1 }, false, { { 1, 3 } }, r).code, Status::Code::Error);
}

TEST(SortOracle, TellsCorrectFromReversedAndShuffledOrders)
{
  TetMeshData data = SphereMesh(2000, 0.1);
  TetMesh mesh = data.View();
  const Bounds b = BoundsOf(data);
  Random random(5);
  const Camera camera = RandomCamera(random, b, false, 48);
  VisibilitySortResult sorted;
  ASSERT_TRUE(SortCells(mesh, camera, VisibilitySortOptions(), sorted).HasResult());
  SortOracle oracle(mesh);
  ASSERT_TRUE(oracle.Prepare().HasResult());
  RayCellSequences sequences;
  ASSERT_TRUE(oracle.Trace(camera, SortOracleOptions(), sequences).IsOk());
  SortOracleReport good, reversed, shuffled;
  std::vector<std::uint8_t> image;
  ASSERT_TRUE(
    SortOracle::Count(sequences, mesh.NumberOfCells(), sorted.order, false, {}, good, &image)
      .IsOk());
  EXPECT_EQ(good.violatedPixels, 0);
  EXPECT_EQ(std::count(image.begin(), image.end(), 1), 0);
  EXPECT_GT(good.pixelsOrdered, 500);
  ASSERT_TRUE(
    SortOracle::Count(sequences, mesh.NumberOfCells(), sorted.order, true, {}, reversed, &image)
      .IsOk());
  EXPECT_EQ(reversed.violatedPixels, reversed.pixelsOrdered) << "every ordered pixel is wrong";
  EXPECT_EQ(Index(std::count(image.begin(), image.end(), 1)), reversed.violatedPixels);
  std::vector<Index> order = sorted.order;
  Random shuffle(9);
  for (std::size_t i = order.size(); i > 1; --i)
  {
    std::swap(order[i - 1], order[std::size_t(shuffle.Next() * double(i))]);
  }
  ASSERT_TRUE(
    SortOracle::Count(sequences, mesh.NumberOfCells(), order, false, {}, shuffled).IsOk());
  EXPECT_GT(shuffled.ViolationRate(), 0.9);
}

TEST(SortOracle, PixelStrideAndEyeInsideTheMesh)
{
  TetMeshData data = SphereMesh(3000, 0.1);
  TetMesh mesh = data.View();
  Camera camera;
  camera.position = glm::dvec3(0.1, 0.2, -0.15); // inside the cube
  camera.focalPoint = glm::dvec3(0.6, 0.1, 0.3);
  camera.viewAngle = 70.0;
  camera.width = 60;
  camera.height = 40;
  VisibilitySortResult sorted;
  ASSERT_TRUE(SortCells(mesh, camera, VisibilitySortOptions(), sorted).HasResult());
  SortOracle oracle(mesh);
  ASSERT_TRUE(oracle.Prepare().HasResult());
  SortOracleOptions options;
  options.pixelStride = 3;
  SortOracleReport report;
  ASSERT_TRUE(oracle.Check(camera, sorted, false, options, report).IsOk());
  EXPECT_EQ(report.pixels, 20 * 14);
  EXPECT_EQ(report.pixelsHit, report.pixels) << "every ray starts inside the mesh";
  EXPECT_EQ(report.violatedPixels, 0);
  options.pixelStride = 0;
  RayCellSequences unused;
  EXPECT_EQ(oracle.Trace(camera, options, unused).code, Status::Code::Error);
}
