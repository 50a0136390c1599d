// SPDX-License-Identifier: BSD-3-Clause
// Meshes whose cells share no points (vtkShrinkFilter at factor 1, discontinuous-Galerkin and
// many FEM exports; test::Unshared makes them): with TetMesh::FaceMatching::ByPosition the visibility sort (thesis §4.3)
// sees the face adjacency of the geometry and orders such a mesh exactly as its merged twin.
#include "SortTestSupport.h"
#include "TestMeshes.h"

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
