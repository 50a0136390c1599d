// SPDX-License-Identifier: BSD-3-Clause
// Meshes whose cells share no points (vtkShrinkFilter at factor 1, discontinuous-Galerkin and
// many FEM exports; test::Unshared makes them): with TetMesh::FaceMatching::ByPosition the visibility sort (thesis §4.3)
// sees the face adjacency of the geometry and orders such a mesh exactly as its merged twin.
#include "SortTestSupport.h"
#include "TestMeshes.h"

#include "gum/MeshProperties.h"
#include "gum/TetMesh.h"
#include "gum/VisibilitySort.h"

#include <gtest/gtest.h>

#include <vector>

using namespace gum;
using namespace gum::sorttest;

namespace
{
std::vector<Index> Order(TetMesh& mesh, const Camera& camera, SortMethod method)
{
  VisibilitySortOptions o;
  o.method = method;
  VisibilitySortResult r;
  const Status st = SortCells(mesh, camera, o, r);
  EXPECT_TRUE(st.HasResult()) << st.message;
  return r.order;
}
} // namespace

TEST(UnsharedPoints, SortedLikeTheirMergedTwin)
{
  const TetMeshData meshes[] = { SphereMesh(2000), Trefoil(3000), HeatSink(3000) };
  const char* names[] = { "sphere (convex)", "trefoil (non-convex)", "heat sink (cavity)" };
  int differentById = 0;
  for (int m = 0; m < 3; ++m)
  {
    const TetMeshData& merged = meshes[m];
    const TetMeshData unshared = test::Unshared(merged);
    Random random(17 + m);
    const Bounds b = BoundsOf(merged);
    for (int view = 0; view < 6; ++view)
    {
      const Camera camera = RandomCamera(random, b, view % 2 == 1, 64);
      for (SortMethod method : { SortMethod::Mpvoc, SortMethod::Mpvonc })
      {
        TetMesh a = merged.View();
        TetMesh u = unshared.View();
        u.SetFaceMatching(TetMesh::FaceMatching::ByPosition);
        const std::vector<Index> expected = Order(a, camera, method);
        EXPECT_EQ(Order(u, camera, method), expected)
          << names[m] << ", view " << view << ", " << SortMethodName(method);
        if (m == 0 && view < 2 && method == SortMethod::Mpvoc)
        {
          // the same mesh matched by id is a cloud of separate cells: another order (what the
          // test would see without the rule; slow, as issue 15 measured, so only twice)
          TetMesh byId = unshared.View();
          differentById += Order(byId, camera, method) != expected;
        }
      }
    }
  }
  EXPECT_GT(differentById, 0) << "the comparison can fail: by id the orders differ";
}

TEST(UnsharedPoints, ConvexLikeTheirMergedTwin)
{
  // the boundary's edges are matched by position too: an unshared convex mesh is one convex
  // surface, so the sort needs no occlusion constraints on it (issue 15: by id every boundary
  // edge was open, the mesh counted as non-convex, and every frame computed constraints)
  const TetMeshData merged = SphereMesh(2000);
  const TetMeshData unshared = test::Unshared(merged);
  MeshPropertiesOptions o;
  o.gradients = false;
  MeshPropertiesResult a, u, byId;
  TetMesh ma = merged.View();
  ASSERT_TRUE(ComputeMeshProperties(ma, ScalarView(), o, a).HasResult());
  TetMesh mu = unshared.View();
  mu.SetFaceMatching(TetMesh::FaceMatching::ByPosition);
  ASSERT_TRUE(ComputeMeshProperties(mu, ScalarView(), o, u).HasResult());
  EXPECT_TRUE(a.isConvex);
  EXPECT_TRUE(u.isConvex);
  EXPECT_EQ(u.numberOfBoundarySurfaces, 1);
  EXPECT_EQ(u.numberOfBoundaryEdges, a.numberOfBoundaryEdges);
  EXPECT_EQ(u.numberOfNonManifoldBoundaryEdges, 0);
  EXPECT_EQ(u.nonConvexEdges.size(), a.nonConvexEdges.size());
  // negative control: matched by id, the same cells are a cloud, not convex
  TetMesh mi = unshared.View();
  ASSERT_TRUE(ComputeMeshProperties(mi, ScalarView(), o, byId).HasResult());
  EXPECT_FALSE(byId.isConvex);

  // and the sorter (occlusion Auto) adds no constraints on the unshared convex mesh
  Random random(5);
  const Camera camera = RandomCamera(random, BoundsOf(merged), false, 64);
  VisibilitySortOptions so;
  so.method = SortMethod::Mpvoc;
  VisibilitySortResult r;
  TetMesh s = unshared.View();
  s.SetFaceMatching(TetMesh::FaceMatching::ByPosition);
  ASSERT_TRUE(SortCells(s, camera, so, r).HasResult());
  EXPECT_FALSE(r.statistics.occlusionUsed);
}

TEST(UnsharedPoints, NonConvexStaysNonConvex)
{
  // the heat sink's reflex edges are found by position as by id
  const TetMeshData merged = HeatSink(3000);
  const TetMeshData unshared = test::Unshared(merged);
  MeshPropertiesOptions o;
  o.gradients = false;
  MeshPropertiesResult a, u;
  TetMesh ma = merged.View();
  ASSERT_TRUE(ComputeMeshProperties(ma, ScalarView(), o, a).HasResult());
  TetMesh mu = unshared.View();
  mu.SetFaceMatching(TetMesh::FaceMatching::ByPosition);
  ASSERT_TRUE(ComputeMeshProperties(mu, ScalarView(), o, u).HasResult());
  EXPECT_FALSE(a.isConvex);
  EXPECT_FALSE(u.isConvex);
  EXPECT_EQ(u.nonConvexEdges.size(), a.nonConvexEdges.size());
  EXPECT_EQ(u.numberOfBoundarySurfaces, a.numberOfBoundarySurfaces);
  EXPECT_EQ(u.numberOfNonManifoldBoundaryEdges, a.numberOfNonManifoldBoundaryEdges);
}
