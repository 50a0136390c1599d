// SPDX-License-Identifier: BSD-3-Clause
// gum's projected-tetrahedra geometry: planes, winding, linear functions and exit distances of
// hand-built cells against closed forms; NaN and flat cells flagged; the transparent-cell cull
// against hand-checked ranges; Shirley-Tuchman classes 1 and 2 with their thick-point values.
#include "gum/ProjectedTetrahedra.h"

#include "TestMeshes.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace gum;

namespace
{
glm::dvec3 P(const ProjectedTetrahedraGeometry& g, std::int32_t id)
{
  const float* p = g.points.data() + 4 * id;
  return { p[0], p[1], p[2] };
}

/// Exit distance of the ray p + t r from cell t, by the planes (what the fragment shader does).
double Exit(const ProjectedTetrahedraGeometry& g, Index t, glm::dvec3 p, glm::dvec3 r)
{
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
  {
    const float* pl = g.planes.data() + 16 * t + 4 * i;
    const glm::dvec3 n(pl[0], pl[1], pl[2]);
    const double den = glm::dot(n, r);
    if (den > 0.0)
    {
      best = std::min(best, (pl[3] - glm::dot(n, p)) / den);
    }
  }
  return best;
}
} // namespace

TEST(ProjectedTetrahedra, UnitTetPlanesFunctionAndExit)
{
  TetMeshData m = test::UnitTet(); // s = x + 2y + 3z
  TetMesh mesh = m.View();
  ProjectedTetrahedraGeometry g;
  ASSERT_TRUE(BuildProjectedTetrahedraGeometry(mesh, ScalarView(m.scalars.data(), 4), g).IsOk());
  // origin: centre of the bounding box [0,1]^3
  EXPECT_DOUBLE_EQ(g.origin.x, 0.5);
  EXPECT_DOUBLE_EQ(g.origin.z, 0.5);
  ASSERT_EQ(g.valid.size(), 1u);
  EXPECT_EQ(g.valid[0], 1);
  // longest edge sqrt(2)
  EXPECT_NEAR(g.maximumEdgeLength, std::sqrt(2.0), 1e-12);
  EXPECT_EQ(g.scalarRange[0], 0.0);
  EXPECT_EQ(g.scalarRange[1], 3.0);
  // gradient (1, 2, 3); c: s at the shifted origin (0.5, 0.5, 0.5) is 3
  EXPECT_NEAR(g.functions[0], 1.0, 1e-6);
  EXPECT_NEAR(g.functions[1], 2.0, 1e-6);
  EXPECT_NEAR(g.functions[2], 3.0, 1e-6);
  EXPECT_NEAR(g.functions[3], 3.0, 1e-6);
  EXPECT_EQ(g.functions[4], 0.0f);
  EXPECT_EQ(g.functions[5], 3.0f);
  for (int i = 0; i < 4; ++i)
  {
    const float* pl = g.planes.data() + 4 * i;
    const glm::dvec3 n(pl[0], pl[1], pl[2]);
    EXPECT_NEAR(glm::length(n), 1.0, 1e-6);
    // the opposite vertex lies strictly inside: n . x < d
    const Index opp = mesh.Tets().Vertex(0, TetMesh::OppositeVertex[i]);
    EXPECT_LT(glm::dot(n, P(g, std::int32_t(opp))), pl[3] - 0.1);
    // the triangle is wound CCW seen from outside: its right-hand normal is n
    const std::int32_t* tri = g.triangles.data() + 3 * i;
    const glm::dvec3 rh = glm::cross(P(g, tri[1]) - P(g, tri[0]), P(g, tri[2]) - P(g, tri[0]));
    EXPECT_GT(glm::dot(rh, n), 0.0);
  }
  // the ray from (0.1, 0.1, -1) along +z enters at z = 0 and leaves through x + y + z = 1
  // at z = 0.8: exit distance from the entry point 0.8
  const glm::dvec3 entry = glm::dvec3(0.1, 0.1, 0.0) - g.origin;
  EXPECT_NEAR(Exit(g, 0, entry, { 0, 0, 1 }), 0.8, 1e-6);
  // s_f = 0.3 and s_b = 0.3 + 3 * 0.8 = 2.7 from the function
  const glm::dvec3 gr(g.functions[0], g.functions[1], g.functions[2]);
  EXPECT_NEAR(glm::dot(gr, entry) + g.functions[3], 0.3, 1e-6);
  EXPECT_NEAR(glm::dot(gr, entry + glm::dvec3(0, 0, 0.8)) + g.functions[3], 2.7, 1e-6);
}

TEST(ProjectedTetrahedra, InvertedCellGetsOutwardPlanes)
{
  TetMeshData m = test::UnitTet();
  std::swap(m.tets[1], m.tets[2]); // negative orientation
  TetMesh mesh = m.View();
  ProjectedTetrahedraGeometry g;
  ASSERT_TRUE(BuildProjectedTetrahedraGeometry(mesh, ScalarView(m.scalars.data(), 4), g).IsOk());
  const glm::dvec3 entry = glm::dvec3(0.1, 0.1, 0.0) - g.origin;
  EXPECT_NEAR(Exit(g, 0, entry, { 0, 0, 1 }), 0.8, 1e-6);
}

TEST(ProjectedTetrahedra, NaNAndFlatCellsAreFlagged)
{
  TetMeshData m = test::TwoTets();
  m.scalars[4] = std::numeric_limits<double>::quiet_NaN(); // only in the second cell
  TetMesh mesh = m.View();
  ProjectedTetrahedraGeometry g;
  Status st = BuildProjectedTetrahedraGeometry(mesh, ScalarView(m.scalars.data(), 5), g);
  EXPECT_EQ(st.code, Status::Code::Warning);
  EXPECT_NE(st.message.find("NaN"), std::string::npos) << st.message;
  EXPECT_EQ(g.valid[0], 1);
  EXPECT_EQ(g.valid[1], 0);
  EXPECT_EQ(g.nonFiniteCells, 1);
  EXPECT_EQ(g.flatCells, 0);

  TetMeshData f = test::UnitTet();
  f.points[11] = 0.0; // vertex 3 to (0.3, 0, 0): on the edge (0, 1), a flat cell
  f.points[9] = 0.3;
  TetMesh flat = f.View();
  st = BuildProjectedTetrahedraGeometry(flat, ScalarView(f.scalars.data(), 4), g);
  EXPECT_EQ(st.code, Status::Code::Warning);
  EXPECT_EQ(g.flatCells, 1);
  EXPECT_EQ(g.valid[0], 0);
  // wrong scalar count is an error
  st = BuildProjectedTetrahedraGeometry(flat, ScalarView(f.scalars.data(), 3), g);
  EXPECT_EQ(st.code, Status::Code::Error);
}

TEST(ProjectedTetrahedra, TransparentCellsAreCulled)
{
  // three cells with scalar ranges [0, 3], [1, 2], [3, 4]... built from a block of scalars
  TetMeshData m;
  m.points = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 0, 0, 6, 0, 0, 5, 1, 0, 5, 0, 1 };
  m.tets = { 0, 1, 2, 3, 4, 5, 6, 7 };
  m.scalars = { 0, 1, 2, 3, 3, 3.5, 3.2, 4 };
  TetMesh mesh = m.View();
  ProjectedTetrahedraGeometry g;
  ASSERT_TRUE(BuildProjectedTetrahedraGeometry(mesh, ScalarView(m.scalars.data(), 8), g).IsOk());
  TransferFunction tf;
  // extinction zero up to 2.5, ramps to 1 at 2.6, zero again from 2.9 on
  ASSERT_TRUE(
    tf.Set({ { 0.0, glm::dvec3(1.0) } }, { { 0.0, 0.0 }, { 2.5, 0.0 }, { 2.6, 1.0 }, { 2.9, 0.0 } },
        ColorKind::NonAssociated)
      .IsOk());
  const auto zero = ZeroExtinctionIntervals(tf);
  ASSERT_EQ(zero.size(), 2u);
  EXPECT_EQ(zero[0][1], 2.5);
  EXPECT_EQ(zero[1][0], 2.9);
  std::vector<std::uint8_t> visible;
  Index culled = -1;
  ASSERT_TRUE(ComputeTransparentCells(g, tf, {}, true, visible, &culled).IsOk());
  // cell 0 ([0, 3]) crosses the ramp: visible; cell 1 ([3, 4]) is in the zero tail: culled
  EXPECT_EQ(visible[0], 1);
  EXPECT_EQ(visible[1], 0);
  EXPECT_EQ(culled, 1);
  // an isovalue in [3, 4] keeps cell 1
  ASSERT_TRUE(ComputeTransparentCells(g, tf, { 3.7 }, true, visible, &culled).IsOk());
  EXPECT_EQ(visible[1], 1);
  EXPECT_EQ(culled, 0);
  // isosurfaces only, isovalue 1.5: cell 0 only
  ASSERT_TRUE(ComputeTransparentCells(g, tf, { 1.5 }, false, visible, &culled).IsOk());
  EXPECT_EQ(visible[0], 1);
  EXPECT_EQ(visible[1], 0);
}

TEST(ProjectedTetrahedra, ShirleyTuchmanClasses)
{
  // class 1: apex (0.25, 0.25) projects inside the base triangle; orthographic along z
  std::array<ProjectedVertex, 4> v;
  const double xy[4][3] = { { 0.25, 0.25, 2.0 }, { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  const double s[4] = { 4.0, 0.0, 1.0, 2.0 };
  for (int k = 0; k < 4; ++k)
  {
    v[k].screen = { xy[k][0], xy[k][1] };
    v[k].world = { xy[k][0], xy[k][1], xy[k][2] };
    v[k].depth = -xy[k][2]; // viewer at +z looking down: larger z is nearer
    v[k].scalar = s[k];
  }
  ShirleyTuchmanDecomposition d = ClassifyProjectedTetrahedron(v);
  EXPECT_EQ(d.profileClass, 1);
  EXPECT_EQ(d.silhouetteSize, 3);
  EXPECT_DOUBLE_EQ(d.thickLength, 2.0);
  EXPECT_DOUBLE_EQ(d.thickFront, 4.0); // the apex is nearer
  // base scalar at (0.25, 0.25): 0.5 * 0 + 0.25 * 1 + 0.25 * 2 = 0.75
  EXPECT_DOUBLE_EQ(d.thickBack, 0.75);
  // class 2: edges (0,1) and (2,3) cross at (0.5, 0.5) in projection, at z = 0 and z = 1
  const double q[4][3] = { { 0, 0, 0 }, { 1, 1, 0 }, { 1, 0, 1 }, { 0, 1, 1 } };
  for (int k = 0; k < 4; ++k)
  {
    v[k].screen = { q[k][0], q[k][1] };
    v[k].world = { q[k][0], q[k][1], q[k][2] };
    v[k].depth = -q[k][2];
    v[k].scalar = double(k);
  }
  d = ClassifyProjectedTetrahedron(v);
  EXPECT_EQ(d.profileClass, 2);
  EXPECT_EQ(d.silhouetteSize, 4);
  EXPECT_DOUBLE_EQ(d.thickLength, 1.0);
  EXPECT_DOUBLE_EQ(d.thickFront, 2.5); // on edge (2,3), nearer
  EXPECT_DOUBLE_EQ(d.thickBack, 0.5);
  EXPECT_DOUBLE_EQ(d.thickScreen.x, 0.5);
  // no area: class 0
  for (auto& x : v)
  {
    x.screen = { 0.0, 0.0 };
  }
  EXPECT_EQ(ClassifyProjectedTetrahedron(v).profileClass, 0);
}
