// SPDX-License-Identifier: BSD-3-Clause
// The boundary surface as an OpenMesh half-edge mesh (issue 6, item 3): manifoldness,
// orientation, open edges, surfaces and feature edges, on boundaries of hand-built blocks.
#include "TestMeshes.h"

#include "gum/BoundarySurface.h"
#include "gum/Predicates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace gum;

namespace
{
/// Outward boundary triangles of a tetrahedral mesh (the opposite vertex lies behind them).
std::vector<std::array<Index, 3>> Boundary(TetMeshData& d)
{
  TetMesh mesh = d.View();
  EXPECT_TRUE(mesh.BuildAdjacency().IsOk());
  std::vector<std::array<Index, 3>> faces;
  for (const FaceRef& f : mesh.BoundaryFaces())
  {
    std::array<Index, 3> t = { mesh.FacePoint(f.cell, f.face, 0), mesh.FacePoint(f.cell, f.face, 1),
      mesh.FacePoint(f.cell, f.face, 2) };
    const Index opposite = mesh.Tets().Vertex(f.cell, TetMesh::OppositeVertex[f.face]);
    if (Orient3D(mesh.Point(t[0]), mesh.Point(t[1]), mesh.Point(t[2]), mesh.Point(opposite)) > 0)
    {
      std::swap(t[1], t[2]);
    }
    faces.push_back(t);
  }
  return faces;
}

/// Two blocks of 2 x 2 x 2 unit cubes; the second moved by `shift`.
TetMeshData TwoBlocks(double sx, double sy, double sz)
{
  TetMeshData d = test::Block(3, 3, 3);
  const TetMeshData b = test::Block(3, 3, 3);
  const Index first = d.NumberOfPoints();
  for (std::size_t k = 0; k < b.points.size(); k += 3)
  {
    d.points.insert(
      d.points.end(), { b.points[k] + sx, b.points[k + 1] + sy, b.points[k + 2] + sz });
  }
  for (std::int64_t v : b.tets)
  {
    d.tets.push_back(v + first);
  }
  return d;
}

BoundarySurfaceResult Analyze(
  TetMeshData& d, const std::vector<std::array<Index, 3>>& faces, double featureAngle = 180.0)
{
  BoundarySurfaceOptions o;
  o.featureAngleDegrees = featureAngle;
  BoundarySurfaceResult r;
  EXPECT_TRUE(AnalyzeBoundarySurface(d.View().Points(), faces, o, r).IsOk());
  return r;
}
} // namespace

TEST(BoundarySurface, BlockIsAClosedOrientedManifoldWithTwelveFeatureLines)
{
  TetMeshData d = test::Block(3, 3, 3);
  const auto faces = Boundary(d);
  // 6 sides of 2 x 2 unit squares, 2 triangles each
  ASSERT_EQ(faces.size(), 48u);
  const BoundarySurfaceResult r = Analyze(d, faces, 60.0);
  EXPECT_TRUE(r.IsClosedOrientedManifold()) << r.Describe();
  EXPECT_EQ(r.numberOfSurfaces, 1);
  EXPECT_EQ(r.numberOfPoints, 26);           // 27 grid points less the centre
  EXPECT_EQ(r.numberOfHalfEdgeVertices, 26); // one fan each
  EXPECT_EQ(r.numberOfEdges, 72);            // Euler: V - E + F = 2
  // the 12 cube edges of two segments each are at 90 degrees; the diagonals inside the sides
  // and the grid lines are flat
  EXPECT_EQ(r.featureEdges.size(), 24u);
  EXPECT_TRUE(r.irregularPoints.empty());
  // a threshold above 90 degrees finds none
  EXPECT_EQ(Analyze(d, faces, 91.0).featureEdges.size(), 0u);
  EXPECT_EQ(Analyze(d, faces, 180.0).featureEdges.size(), 0u);
}

TEST(BoundarySurface, SeparateBlocksAreTwoSurfaces)
{
  TetMeshData d = TwoBlocks(5, 0, 0);
  const BoundarySurfaceResult r = Analyze(d, Boundary(d));
  EXPECT_TRUE(r.IsClosedOrientedManifold()) << r.Describe();
  EXPECT_EQ(r.numberOfSurfaces, 2);
}

TEST(BoundarySurface, BlocksTouchingAlongAnEdgeAreNonManifold)
{
  // the second block shares the edge x = 2, y = 2 (z from 0 to 2: two segments, three points)
  TetMeshData d = TwoBlocks(2, 2, 0);
  // merge the shared points so that the two boundaries really share the edge
  const Index n = 27;
  std::vector<std::int64_t> map(std::size_t(d.NumberOfPoints()));
  for (Index p = 0; p < d.NumberOfPoints(); ++p)
  {
    map[std::size_t(p)] = p;
    if (p >= n)
    {
      for (Index q = 0; q < n; ++q)
      {
        if (d.points[std::size_t(3 * p)] == d.points[std::size_t(3 * q)] &&
          d.points[std::size_t(3 * p + 1)] == d.points[std::size_t(3 * q + 1)] &&
          d.points[std::size_t(3 * p + 2)] == d.points[std::size_t(3 * q + 2)])
        {
          map[std::size_t(p)] = q;
        }
      }
    }
  }
  for (std::int64_t& v : d.tets)
  {
    v = map[std::size_t(v)];
  }
  const BoundarySurfaceResult r = Analyze(d, Boundary(d), 60.0);
  EXPECT_FALSE(r.IsClosedOrientedManifold());
  EXPECT_EQ(r.numberOfNonManifoldEdges, 2) << "two segments with four faces each";
  EXPECT_EQ(r.numberOfNonManifoldVertices, 3) << "the three points of the shared edge";
  EXPECT_EQ(r.numberOfMisorientedEdges, 0);
  EXPECT_EQ(r.numberOfOpenEdges, 0);
  EXPECT_EQ(r.numberOfRejectedTriangles, 0) << "split into fans, OpenMesh takes every face";
  EXPECT_EQ(r.numberOfSurfaces, 2) << "the half-edge mesh keeps the blocks apart";
  EXPECT_EQ(r.irregularPoints.size(), 3u);
  EXPECT_NE(r.Describe().find("2 edges shared by more than two faces"), std::string::npos)
    << r.Describe();
  // the shared edge is a feature edge (once, although OpenMesh holds it twice)
  EXPECT_EQ(
    std::count(r.featureEdges.begin(), r.featureEdges.end(), std::array<Index, 2>{ 8, 17 }), 1)
    << "points 8 = (2, 2, 0) and 17 = (2, 2, 1)";
}

TEST(BoundarySurface, BlocksTouchingAtAPointHaveOneNonManifoldVertex)
{
  TetMeshData d = TwoBlocks(2, 2, 2);
  const Index shared = 26; // (2, 2, 2) of the first block; (0, 0, 0) of the second is 27
  for (std::int64_t& v : d.tets)
  {
    v = v == 27 ? shared : v;
  }
  const BoundarySurfaceResult r = Analyze(d, Boundary(d));
  EXPECT_EQ(r.numberOfNonManifoldEdges, 0);
  EXPECT_EQ(r.numberOfNonManifoldVertices, 1);
  EXPECT_EQ(r.irregularPoints, std::vector<Index>{ shared });
  EXPECT_EQ(r.numberOfHalfEdgeVertices, r.numberOfPoints + 1) << "the point is split in two";
}

TEST(BoundarySurface, FlippedAndMissingFacesAreFound)
{
  TetMeshData d = test::Block(3, 3, 3);
  auto faces = Boundary(d);
  auto flipped = faces;
  std::swap(flipped[5][1], flipped[5][2]);
  const BoundarySurfaceResult f = Analyze(d, flipped);
  EXPECT_EQ(f.numberOfMisorientedEdges, 3) << "each edge of the flipped face";
  EXPECT_FALSE(f.IsClosedOrientedManifold());
  auto open = faces;
  open.erase(open.begin() + 5);
  const BoundarySurfaceResult o = Analyze(d, open);
  EXPECT_EQ(o.numberOfOpenEdges, 3);
  EXPECT_EQ(o.numberOfMisorientedEdges, 0);
  EXPECT_EQ(o.numberOfSurfaces, 1);
  auto repeated = faces;
  repeated[0][1] = repeated[0][0];
  EXPECT_EQ(Analyze(d, repeated).numberOfDegenerateTriangles, 1);
}

TEST(BoundarySurface, BadInput)
{
  TetMeshData d = test::Block(2, 2, 2);
  BoundarySurfaceResult r;
  EXPECT_EQ(
    AnalyzeBoundarySurface(d.View().Points(), { { 0, 1, 99 } }, {}, r).code, Status::Code::Error);
  BoundarySurfaceOptions o;
  o.featureAngleDegrees = 200.0;
  EXPECT_EQ(
    AnalyzeBoundarySurface(d.View().Points(), { { 0, 1, 2 } }, o, r).code, Status::Code::Error);
  d.points[0] = std::nan("");
  EXPECT_EQ(
    AnalyzeBoundarySurface(d.View().Points(), { { 0, 1, 2 } }, {}, r).code, Status::Code::Error);
  EXPECT_TRUE(AnalyzeBoundarySurface(d.View().Points(), {}, {}, r).IsOk());
  EXPECT_EQ(r.numberOfSurfaces, 0);
}
