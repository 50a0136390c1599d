// SPDX-License-Identifier: BSD-3-Clause
#include "TestMeshes.h"

#include "gum/TetMesh.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <set>

using namespace gum;

TEST(TetMesh, FaceConventionVertexInFace)
{
  for (int i = 0; i < 4; ++i)
  {
    bool has = false;
    for (int j = 0; j < 3; ++j)
    {
      has = has || TetMesh::FaceVertex[i][j] == i;
      EXPECT_NE(TetMesh::FaceVertex[i][j], TetMesh::OppositeVertex[i]);
    }
    EXPECT_TRUE(has) << "thesis §3.3: vertex v_{t,i} lies in face i (face " << i << ")";
    EXPECT_EQ(TetMesh::FaceOppositeVertex[TetMesh::OppositeVertex[i]], i);
  }
}

TEST(TetMesh, TwoTetsAdjacency)
{
  TetMeshData d = test::TwoTets();
  TetMesh m = d.View();
  ASSERT_TRUE(m.Validate().IsOk());
  ASSERT_TRUE(m.BuildAdjacency().IsOk());
  // the shared face (1,2,3) is face 1 in both cells
  EXPECT_EQ(m.Neighbor(0, 1), 1);
  EXPECT_EQ(m.NeighborFace(0, 1), 1);
  EXPECT_EQ(m.Neighbor(1, 1), 0);
  EXPECT_EQ(m.NeighborFace(1, 1), 1);
  EXPECT_EQ(m.BoundaryFaces().size(), 6u) << "8 faces, 2 of them shared";
  for (int i : { 0, 2, 3 })
  {
    EXPECT_EQ(m.Neighbor(0, i), TetMesh::NoNeighbor);
  }
}

TEST(TetMesh, AdjacencyInvariantsOnBlock)
{
  TetMeshData d = test::Block(5, 4, 3);
  TetMesh m = d.View();
  ASSERT_TRUE(m.BuildAdjacency().IsOk());
  const Index n = m.NumberOfCells();
  ASSERT_EQ(n, 4 * 3 * 2 * 5);
  for (Index t = 0; t < n; ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Index u = m.Neighbor(t, i);
      if (u == TetMesh::NoNeighbor)
        continue;
      const int j = m.NeighborFace(t, i);
      ASSERT_EQ(m.Neighbor(u, j), t) << "a[a[t][i]][f[t][i]] must be t";
      ASSERT_EQ(m.NeighborFace(u, j), i) << "f[a[t][i]][f[t][i]] must be i";
      std::set<Index> f1, f2;
      for (int k = 0; k < 3; ++k)
      {
        f1.insert(m.FacePoint(t, i, k));
        f2.insert(m.FacePoint(u, j, k));
      }
      ASSERT_EQ(f1, f2) << "neighbours across a face share its three points";
    }
  }
  // boundary of a 4x3x2 block: 2 triangles per unit square of its surface
  EXPECT_EQ(Index(m.BoundaryFaces().size()), 2 * 2 * (4 * 3 + 4 * 2 + 3 * 2));
}

TEST(TetMesh, NonManifoldFaceIsCountedNotPaired)
{
  TetMeshData d = test::TwoTets();
  d.points.insert(d.points.end(), { -1, -1, -1 });
  d.tets.insert(d.tets.end(), { 5, 1, 2, 3 }); // a third cell on face (1,2,3)
  TetMesh m = d.View();
  Status st = m.BuildAdjacency();
  EXPECT_EQ(st.code, Status::Code::Warning);
  EXPECT_EQ(m.NumberOfNonManifoldFaces(), 1);
  EXPECT_EQ(m.Neighbor(0, 1), TetMesh::NoNeighbor);
}

TEST(TetMesh, ValidateRejectsBadIds)
{
  TetMeshData d = test::UnitTet();
  d.tets[2] = 7;
  EXPECT_EQ(d.View().Validate().code, Status::Code::Error);
  d.tets[2] = -1;
  EXPECT_EQ(d.View().Validate().code, Status::Code::Error);
}

TEST(TetMesh, VertexCells)
{
  TetMeshData d = test::TwoTets();
  TetMesh m = d.View();
  m.BuildVertexCells();
  EXPECT_EQ(m.NumberOfVertexCells(0), 1);
  EXPECT_EQ(m.NumberOfVertexCells(1), 2);
  EXPECT_EQ(m.NumberOfVertexCells(4), 1);
  EXPECT_EQ(*m.VertexCellsBegin(4), 1);
}

TEST(TetMesh, OutwardNormals)
{
  TetMeshData d = test::UnitTet();
  TetMesh m = d.View();
  m.BuildFaceNormals();
  const glm::dvec3 centroid(0.25);
  for (int i = 0; i < 4; ++i)
  {
    const glm::dvec3 n = m.FaceNormal(0, i);
    EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
    const glm::dvec3 onFace = m.Point(m.FacePoint(0, i, 0));
    EXPECT_GT(glm::dot(n, onFace - centroid), 0.0) << "normal of face " << i << " points outward";
  }
  // an inverted copy still gets outward normals
  std::swap(d.tets[1], d.tets[2]);
  TetMesh inv = d.View();
  inv.BuildFaceNormals();
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_GT(glm::dot(inv.FaceNormal(0, i), inv.Point(inv.FacePoint(0, i, 0)) - centroid), 0.0);
  }
}

TEST(TetMesh, LinearFunctionsReproduceLinearField)
{
  TetMeshData d = test::Block(3, 3, 3);
  TetMesh m = d.View();
  ASSERT_TRUE(m.BuildLinearFunctions(ScalarView(d.scalars.data(), m.NumberOfPoints())).IsOk());
  for (Index t = 0; t < m.NumberOfCells(); ++t)
  {
    const glm::dvec3 g = m.CellGradient(t);
    EXPECT_NEAR(g.x, 1.0, 1e-12);
    EXPECT_NEAR(g.y, 2.0, 1e-12);
    EXPECT_NEAR(g.z, 3.0, 1e-12);
    EXPECT_NEAR(m.CellOffset(t), 0.0, 1e-12) << "s = g.x + ghat with ghat = 0";
  }
}

TEST(TetMesh, LinearFunctionsFlagNonFinite)
{
  TetMeshData d = test::TwoTets();
  d.scalars[4] = std::nan("");
  TetMesh m = d.View();
  Status st = m.BuildLinearFunctions(ScalarView(d.scalars.data(), m.NumberOfPoints()));
  EXPECT_EQ(st.code, Status::Code::Warning);
  EXPECT_TRUE(std::isfinite(m.CellOffset(0)));
  EXPECT_TRUE(std::isnan(m.CellOffset(1)));
  EXPECT_EQ(m.CellGradient(1), glm::dvec3(0.0));
}

TEST(TetMesh, ViewsOverFloatAndInt32)
{
  const float pts[] = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const std::int32_t ids[] = { 0, 1, 2, 3 };
  TetMesh m(PointView(pts, 4), TetView(ids, 1));
  EXPECT_NEAR(m.SignedVolume(0), 1.0 / 6.0, 1e-7);
  ASSERT_TRUE(m.BuildAdjacency().IsOk());
  EXPECT_EQ(m.BoundaryFaces().size(), 4u);
}

TEST(TetMesh, CellRepeatingAPointIsNeverItsOwnNeighbour)
{
  TetMeshData d = test::UnitTet();
  d.tets = { 0, 1, 2, 1 }; // faces (1,2,1)... two of its faces have the same point set
  TetMesh m = d.View();
  EXPECT_EQ(m.BuildAdjacency().code, Status::Code::Warning);
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_NE(m.Neighbor(0, i), 0) << "face " << i << " must not be paired with its own cell";
  }
  EXPECT_GT(m.NumberOfNonManifoldFaces(), 0);
}

TEST(TetMesh, FacesMatchedByPositionWhenCellsShareNoPoints)
{
  const TetMeshData merged = test::Block(5, 4, 3);
  const TetMeshData unshared = test::Unshared(merged);
  TetMesh a = merged.View();
  TetMesh b = unshared.View();
  ASSERT_TRUE(a.BuildAdjacency().IsOk());
  ASSERT_TRUE(b.BuildAdjacency().IsOk());
  EXPECT_EQ(b.BoundaryFaces().size(), std::size_t(4 * b.NumberOfCells()))
    << "by point id every face of a mesh without shared points is a boundary face";
  EXPECT_EQ(b.NumberOfFacesPairedByPosition(), 0);

  b.SetFaceMatching(TetMesh::FaceMatching::ByPosition);
  EXPECT_FALSE(b.HasAdjacency()) << "a new rule drops the old adjacency";
  ASSERT_TRUE(b.BuildAdjacency().IsOk());
  EXPECT_EQ(b.BoundaryFaces().size(), a.BoundaryFaces().size());
  EXPECT_EQ(b.NumberOfFacesPairedByPosition(),
    Index(4 * a.NumberOfCells() - Index(a.BoundaryFaces().size())));
  for (Index t = 0; t < a.NumberOfCells(); ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      ASSERT_EQ(b.Neighbor(t, i), a.Neighbor(t, i)) << "cell " << t << " face " << i;
      ASSERT_EQ(b.NeighborFace(t, i), a.NeighborFace(t, i)) << "cell " << t << " face " << i;
    }
  }

  // on the merged mesh the rule changes nothing (all faces are paired by id first)
  a.SetFaceMatching(TetMesh::FaceMatching::ByPosition);
  ASSERT_TRUE(a.BuildAdjacency().IsOk());
  EXPECT_EQ(a.NumberOfFacesPairedByPosition(), 0);
}

TEST(TetMesh, FacesByPositionKeepNonManifoldAndSeparatePartsApart)
{
  // two tets touching at a face through duplicated points, and a third copy of that face: three
  // coincident faces are non-manifold (unpaired, not boundary), as with shared ids
  TetMeshData d;
  d.points = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, // cell 0: 0..3
    1, 1, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0,            // cell 1: apex (1,1,1), face copies 5..7
    -1, -1, -1, 1, 0, 0, 0, 1, 0, 0, 0, 1 };       // cell 2: apex (-1,-1,-1), face copies 9..11
  d.tets = { 0, 1, 2, 3, 4, 5, 7, 6 };
  {
    TetMesh m = d.View();
    m.SetFaceMatching(TetMesh::FaceMatching::ByPosition);
    ASSERT_TRUE(m.BuildAdjacency().IsOk());
    EXPECT_EQ(m.NumberOfFacesPairedByPosition(), 2);
    EXPECT_EQ(m.BoundaryFaces().size(), 6u);
    EXPECT_EQ(m.Neighbor(0, 1), 1) << "face (1, 2, 3) of cell 0 meets cell 1";
    EXPECT_EQ(m.Neighbor(1, m.NeighborFace(0, 1)), 0);
  }
  d.tets.insert(d.tets.end(), { 8, 9, 10, 11 });
  TetMesh m = d.View();
  m.SetFaceMatching(TetMesh::FaceMatching::ByPosition);
  EXPECT_EQ(m.BuildAdjacency().code, Status::Code::Warning);
  EXPECT_EQ(m.NumberOfNonManifoldFaces(), 1);
  EXPECT_EQ(m.NumberOfFacesPairedByPosition(), 0);
  EXPECT_EQ(m.BoundaryFaces().size(), 9u) << "12 faces, 3 of them non-manifold";
}

TEST(TetMesh, AbortedAdjacencyLeavesNoTables)
{
  // a visitor that stops at its k-th call: every abort point of BuildAdjacency leaves no
  // half-built tables behind (HasAdjacency() false), and a later build gives the full result
  struct StopAt : ProgressVisitor
  {
    int calls = 0, stop = 0;
    bool Progress(double) override { return ++this->calls < this->stop; }
  };
  const TetMeshData d = test::Block(4, 3, 3);
  TetMesh reference = d.View();
  ASSERT_TRUE(reference.BuildAdjacency().IsOk());
  for (int stop = 1; stop <= 3; ++stop)
  {
    TetMesh m = d.View();
    StopAt visitor;
    visitor.stop = stop;
    EXPECT_EQ(m.BuildAdjacency(&visitor).code, Status::Code::Aborted) << "stop " << stop;
    EXPECT_FALSE(m.HasAdjacency()) << "stop " << stop << ": no half-built adjacency";
    ASSERT_TRUE(m.BuildAdjacency().IsOk());
    EXPECT_EQ(m.NeighborTableData(), reference.NeighborTableData()) << "stop " << stop;
  }
}
