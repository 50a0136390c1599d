// SPDX-License-Identifier: BSD-3-Clause
#include "TestMeshes.h"

#include "gum/Predicates.h"
#include "gum/Tetrahedralize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace gum;

namespace
{
/// An unstructured cell list, built cell by cell.
struct Cells
{
  std::vector<std::int64_t> offsets{ 0 };
  std::vector<std::int64_t> connectivity;
  std::vector<std::uint8_t> types;
  void Add(std::uint8_t type, std::initializer_list<std::int64_t> ids)
  {
    this->connectivity.insert(this->connectivity.end(), ids);
    this->offsets.push_back(std::int64_t(this->connectivity.size()));
    this->types.push_back(type);
  }
  CellArrayView View() const
  {
    return { this->offsets.data(), this->connectivity.data(), this->types.data(),
      Index(this->types.size()) };
  }
};

/// Checks every tet is positive and returns their total volume.
double CheckPositive(const std::vector<double>& pts, const TetrahedralizeResult& r)
{
  PointView pv(pts.data(), Index(pts.size() / 3));
  double v = 0.0;
  for (Index t = 0; t < r.NumberOfTets(); ++t)
  {
    const glm::dvec3 p[4] = { pv[r.tets[4 * t]], pv[r.tets[4 * t + 1]], pv[r.tets[4 * t + 2]],
      pv[r.tets[4 * t + 3]] };
    EXPECT_EQ(Orient3D(p[0], p[1], p[2], p[3]), 1) << "output tet " << t << " must be positive";
    v += SignedVolume(p[0], p[1], p[2], p[3]);
  }
  return v;
}

/// Boundary-face count of the tet output (cracks show up as extra boundary faces).
Index BoundaryFaces(const std::vector<double>& pts, const TetrahedralizeResult& r)
{
  TetMesh m(PointView(pts.data(), Index(pts.size() / 3)), TetView(r.tets.data(), r.NumberOfTets()));
  EXPECT_TRUE(m.BuildAdjacency().IsOk()) << "no non-manifold faces expected";
  return Index(m.BoundaryFaces().size());
}
} // namespace

TEST(Tetrahedralize, SingleCellsAllPermutations)
{
  // every cell type under many random relabellings of its point ids: positive tets, exact volume
  const std::vector<double> cube = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1,
    0, 1, 1 };
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial)
  {
    std::vector<std::int64_t> perm(8);
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    std::vector<double> pts(24);
    for (int k = 0; k < 8; ++k)
    {
      std::copy(cube.begin() + 3 * k, cube.begin() + 3 * k + 3, pts.begin() + 3 * perm[k]);
    }
    PointView pv(pts.data(), 8);
    auto id = [&](int k) { return perm[k]; };
    Cells hex, wedge, pyr, vox;
    hex.Add(Hexahedron, { id(0), id(1), id(2), id(3), id(4), id(5), id(6), id(7) });
    vox.Add(Voxel, { id(0), id(1), id(3), id(2), id(4), id(5), id(7), id(6) });
    wedge.Add(Wedge, { id(0), id(1), id(3), id(4), id(5), id(7) }); // half cube x + y <= 1
    pyr.Add(Pyramid, { id(0), id(1), id(2), id(3), id(4) });        // apex at a corner
    TetrahedralizeResult r;
    ASSERT_TRUE(TetrahedralizeCells(pv, hex.View(), r).IsOk());
    EXPECT_EQ(r.NumberOfTets(), 6);
    EXPECT_NEAR(CheckPositive(pts, r), 1.0, 1e-12);
    EXPECT_EQ(BoundaryFaces(pts, r), 12) << "2 triangles per cube face";
    ASSERT_TRUE(TetrahedralizeCells(pv, vox.View(), r).IsOk());
    EXPECT_NEAR(CheckPositive(pts, r), 1.0, 1e-12);
    ASSERT_TRUE(TetrahedralizeCells(pv, wedge.View(), r).IsOk());
    EXPECT_EQ(r.NumberOfTets(), 3);
    EXPECT_NEAR(CheckPositive(pts, r), 0.5, 1e-12);
    ASSERT_TRUE(TetrahedralizeCells(pv, pyr.View(), r).IsOk());
    EXPECT_EQ(r.NumberOfTets(), 2);
    EXPECT_NEAR(CheckPositive(pts, r), 1.0 / 3.0, 1e-12);
  }
}

TEST(Tetrahedralize, NoCracksInShuffledHexBlock)
{
  // a 4x3x3 block of hexahedra with randomly permuted point ids: neighbouring hexes must pick
  // the same diagonal on every shared face, or interior faces turn into boundary faces
  const int nx = 5, ny = 4, nz = 4;
  std::vector<std::int64_t> perm(nx * ny * nz);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(3));
  std::vector<double> pts(3 * perm.size());
  auto pid = [&](int i, int j, int k) { return perm[i + nx * (j + ny * k)]; };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
      {
        const std::int64_t p = pid(i, j, k);
        pts[3 * p] =
          i + ((i > 0 && i + 1 < nx) ? 0.1 * std::sin(3.0 * j + k) : 0.0); // curvilinear inside
        pts[3 * p + 1] = j;
        pts[3 * p + 2] = k;
      }
  Cells cells;
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i)
      {
        cells.Add(Hexahedron,
          { pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k), pid(i, j + 1, k),
            pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j + 1, k + 1),
            pid(i, j + 1, k + 1) });
      }
  TetrahedralizeResult r;
  ASSERT_TRUE(
    TetrahedralizeCells(PointView(pts.data(), Index(perm.size())), cells.View(), r).IsOk());
  EXPECT_EQ(r.NumberOfTets(), 6 * 4 * 3 * 3);
  EXPECT_NEAR(CheckPositive(pts, r), 4.0 * 3 * 3, 1e-9);
  EXPECT_EQ(BoundaryFaces(pts, r), 2 * 2 * (4 * 3 + 4 * 3 + 3 * 3))
    << "extra boundary faces would mean cracks between neighbouring hexahedra";
}

TEST(Tetrahedralize, MixedCellsShareFaces)
{
  // a hexahedron, a pyramid on its top face, and a wedge on its +x face
  std::vector<double> pts = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1,
    1, 0.5, 0.5, 1.8, 2, 0, 0.5, 2, 1, 0.5 };
  Cells cells;
  cells.Add(Hexahedron, { 0, 1, 2, 3, 4, 5, 6, 7 });
  cells.Add(Pyramid, { 4, 5, 6, 7, 8 });
  // wedge: triangle (1, 5, 9) at y = 0 and (2, 6, 10) at y = 1; its quad (1,5,6,2) is the hex face
  cells.Add(Wedge, { 1, 9, 5, 2, 10, 6 });
  TetrahedralizeResult r;
  ASSERT_TRUE(TetrahedralizeCells(PointView(pts.data(), 11), cells.View(), r).IsOk());
  EXPECT_EQ(r.NumberOfTets(), 6 + 2 + 3);
  EXPECT_NEAR(CheckPositive(pts, r), 1.0 + 0.8 / 3.0 + 0.5, 1e-12);
  // outer surface: hex 4 free quads (8 tris) + pyramid 4 sides + wedge 2 tris + 2 quads (4 tris)
  EXPECT_EQ(BoundaryFaces(pts, r), 8 + 4 + 2 + 4) << "shared faces must be split the same way";
}

TEST(Tetrahedralize, StructuredFiveAndSix)
{
  TetMeshData five = test::Block(4, 5, 3, HexSplit::Five);
  TetMeshData six = test::Block(4, 5, 3, HexSplit::Six);
  EXPECT_EQ(five.NumberOfCells(), 5 * 3 * 4 * 2);
  EXPECT_EQ(six.NumberOfCells(), 6 * 3 * 4 * 2);
  for (TetMeshData* d : { &five, &six })
  {
    TetMesh m = d->View();
    ASSERT_TRUE(m.BuildAdjacency().IsOk());
    EXPECT_EQ(Index(m.BoundaryFaces().size()), 2 * 2 * (3 * 4 + 3 * 2 + 4 * 2)) << "no cracks";
    EXPECT_NEAR(test::TotalVolume(m), 24.0, 1e-12);
    for (std::int8_t o : m.ComputeOrientations())
    {
      ASSERT_EQ(o, 1);
    }
  }
}

TEST(Tetrahedralize, LeftHandedGridIsReoriented)
{
  TetMeshData d = test::Block(3, 3, 3);
  for (std::size_t p = 0; p < d.points.size(); p += 3)
  {
    d.points[p] = -d.points[p]; // mirror: every hexahedron becomes left-handed
  }
  const int dims[3] = { 3, 3, 3 };
  TetrahedralizeResult r;
  ASSERT_TRUE(
    TetrahedralizeStructured(PointView(d.points.data(), 27), dims, HexSplit::Five, r).IsOk());
  EXPECT_EQ(r.reorientedCells, 8);
  EXPECT_NEAR(CheckPositive(d.points, r), 8.0, 1e-12);
}

TEST(Tetrahedralize, BadInput)
{
  std::vector<double> pts = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  PointView pv(pts.data(), 4);
  TetrahedralizeResult r;
  const int flat[3] = { 2, 2, 1 };
  EXPECT_EQ(TetrahedralizeStructured(pv, flat, HexSplit::Five, r).code, Status::Code::Error)
    << "a 2D grid has no 3D cells";
  Cells tri;
  tri.Add(Triangle, { 0, 1, 2 });
  tri.Add(Tetra, { 0, 1, 2, 3 });
  Status st = TetrahedralizeCells(pv, tri.View(), r);
  EXPECT_EQ(st.code, Status::Code::Warning);
  EXPECT_EQ(r.skippedCells, 1);
  EXPECT_EQ(r.NumberOfTets(), 1);
  Cells bad;
  bad.Add(Tetra, { 0, 1, 2, 9 });
  EXPECT_EQ(TetrahedralizeCells(pv, bad.View(), r).code, Status::Code::Error);
  EXPECT_EQ(r.NumberOfTets(), 0) << "an error leaves an empty result";
  Cells poly;
  poly.Add(42, { 0, 1, 2, 3 }); // VTK_POLYHEDRON
  EXPECT_EQ(TetrahedralizeCells(pv, poly.View(), r).code, Status::Code::Warning);
  EXPECT_EQ(r.unsupportedCells, 1);
}
