// SPDX-License-Identifier: BSD-3-Clause
#include "TestMeshes.h"

#include "gum/MeshProperties.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace gum;

namespace
{
/// Removes the cells of `d` whose centroid c satisfies drop(c).
template <typename Predicate>
void DropCells(TetMeshData& d, Predicate drop)
{
  std::vector<std::int64_t> kept;
  for (std::size_t t = 0; t < d.tets.size(); t += 4)
  {
    glm::dvec3 c(0.0);
    for (int k = 0; k < 4; ++k)
      c += glm::dvec3(d.points[3 * d.tets[t + k]], d.points[3 * d.tets[t + k] + 1],
             d.points[3 * d.tets[t + k] + 2]) /
        4.0;
    if (!drop(c))
      kept.insert(kept.end(), d.tets.begin() + t, d.tets.begin() + t + 4);
  }
  d.tets = kept;
}
} // namespace

TEST(MeshProperties, ConvexBlock)
{
  TetMeshData d = test::Block(4, 4, 3);
  TetMesh m = d.View();
  MeshPropertiesResult r;
  ASSERT_TRUE(
    ComputeMeshProperties(m, ScalarView(d.scalars.data(), m.NumberOfPoints()), {}, r).IsOk());
  EXPECT_TRUE(r.isConvex);
  EXPECT_EQ(r.NumberOfNonConvexEdges(), 0);
  EXPECT_EQ(r.numberOfComponents, 1);
  EXPECT_EQ(r.numberOfBoundarySurfaces, 1);
  EXPECT_EQ(r.numberOfBoundaryFaces, 2 * 2 * (3 * 3 + 3 * 2 + 3 * 2));
  // Euler: a closed triangulated sphere has E = 3F/2
  EXPECT_EQ(r.numberOfBoundaryEdges, 3 * r.numberOfBoundaryFaces / 2);
  for (const glm::dvec3& g : r.vertexGradients)
  {
    EXPECT_NEAR(g.x, 1.0, 1e-12);
    EXPECT_NEAR(g.y, 2.0, 1e-12);
    EXPECT_NEAR(g.z, 3.0, 1e-12);
  }
}

TEST(MeshProperties, VertexGradientIsAverageOfCellGradients)
{
  TetMeshData d = test::TwoTets();
  d.scalars = { 0, 1, 0, 0, 5 };
  TetMesh m = d.View();
  MeshPropertiesResult r;
  ComputeMeshProperties(m, ScalarView(d.scalars.data(), 5), {}, r);
  const glm::dvec3 g0 = r.cellGradients[0], g1 = r.cellGradients[1];
  EXPECT_NEAR(g0.x, 1.0, 1e-12);
  const glm::dvec3 avg = 0.5 * (g0 + g1);
  EXPECT_NEAR(r.vertexGradients[1].x, avg.x, 1e-12) << "point 1 is in both cells";
  EXPECT_NEAR(r.vertexGradients[1].y, avg.y, 1e-12);
  EXPECT_NEAR(r.vertexGradients[0].x, g0.x, 1e-12) << "point 0 is only in cell 0";
  EXPECT_NEAR(r.vertexGradients[4].z, g1.z, 1e-12);
}

TEST(MeshProperties, LShapeIsNonConvex)
{
  // a 2x2x1 block minus one unit cube: an L-shaped prism with one reflex vertical edge
  TetMeshData d = test::Block(3, 3, 2);
  DropCells(d, [](const glm::dvec3& c) { return c.x > 1 && c.y > 1; });
  TetMesh m = d.View();
  MeshPropertiesResult r;
  ComputeMeshProperties(m, ScalarView(), {}, r);
  EXPECT_FALSE(r.isConvex);
  // the reflex edge runs from (1,1,0) to (1,1,1): one edge of the surface triangulation
  ASSERT_EQ(r.NumberOfNonConvexEdges(), 1);
  EXPECT_EQ(r.nonConvexEdges[0][0], 4) << "point (1,1,0)";
  EXPECT_EQ(r.nonConvexEdges[0][1], 13) << "point (1,1,1)";
  EXPECT_EQ(r.numberOfComponents, 1);
}

TEST(MeshProperties, TwoComponentsAreNotConvex)
{
  TetMeshData d = test::UnitTet();
  d.points.insert(d.points.end(), { 5, 0, 0, 6, 0, 0, 5, 1, 0, 5, 0, 1 });
  d.tets.insert(d.tets.end(), { 4, 5, 6, 7 });
  TetMesh m = d.View();
  MeshPropertiesResult r;
  ComputeMeshProperties(m, ScalarView(), {}, r);
  EXPECT_EQ(r.numberOfComponents, 2);
  EXPECT_EQ(r.component[0], 0);
  EXPECT_EQ(r.component[1], 1);
  EXPECT_FALSE(r.isConvex) << "each piece is convex, their union is not";
  EXPECT_EQ(r.NumberOfNonConvexEdges(), 0);
}

TEST(MeshProperties, InternalCavityIsNonConvex)
{
  // 3x3x3 cubes with the middle one removed: the cavity's edges are reflex seen from the mesh
  TetMeshData d = test::Block(4, 4, 4);
  DropCells(d, [](const glm::dvec3& c) {
    return c.x > 1 && c.x < 2 && c.y > 1 && c.y < 2 && c.z > 1 && c.z < 2;
  });
  TetMesh m = d.View();
  MeshPropertiesResult r;
  ComputeMeshProperties(m, ScalarView(), {}, r);
  EXPECT_FALSE(r.isConvex);
  EXPECT_EQ(r.numberOfBoundarySurfaces, 2) << "outer surface and the cavity's surface";
  EXPECT_EQ(r.NumberOfNonConvexEdges(), 12) << "the 12 edges of the cubic cavity";
}

TEST(MeshProperties, FoldedFaceIsDetected)
{
  TetMeshData d = test::TwoTets();
  d.points[12] = 0.1; // move apex 4 to (0.1, 0.1, 0.1): both cells on the same side of (1,2,3)
  d.points[13] = 0.1;
  d.points[14] = 0.1;
  TetMesh m = d.View();
  MeshPropertiesResult r;
  Status st = ComputeMeshProperties(m, ScalarView(), {}, r);
  EXPECT_EQ(st.code, Status::Code::Warning);
  EXPECT_EQ(r.numberOfFoldedFaces, 1);
  EXPECT_EQ(r.numberOfInvertedCells, 1);
  EXPECT_FALSE(r.isConvex);
}

TEST(MeshProperties, NonFiniteScalars)
{
  TetMeshData d = test::TwoTets();
  d.scalars[4] = INFINITY;
  TetMesh m = d.View();
  MeshPropertiesResult r;
  Status st = ComputeMeshProperties(m, ScalarView(d.scalars.data(), 5), {}, r);
  EXPECT_EQ(st.code, Status::Code::Warning);
  EXPECT_EQ(r.numberOfNonFiniteCells, 1);
  EXPECT_TRUE(std::isfinite(r.vertexGradients[1].x)) << "no NaN leaks into the vertex gradients";
  EXPECT_EQ(r.vertexGradients[4], glm::dvec3(0.0));
}

TEST(MeshProperties, EmptyMesh)
{
  TetMesh m;
  MeshPropertiesResult r;
  Status st = ComputeMeshProperties(m, ScalarView(), {}, r);
  EXPECT_TRUE(st.HasResult());
  EXPECT_FALSE(r.isConvex);
  EXPECT_EQ(r.numberOfComponents, 0);
}

TEST(MeshProperties, FlatCellIsNotConvex)
{
  TetMeshData d = test::UnitTet();
  d.points[11] = 0.0; // apex into the base plane
  TetMesh m = d.View();
  MeshPropertiesResult r;
  ComputeMeshProperties(m, ScalarView(), {}, r);
  EXPECT_EQ(r.numberOfDegenerateCells, 1);
  EXPECT_FALSE(r.isConvex) << "a flat cell bounds no solid";
}
