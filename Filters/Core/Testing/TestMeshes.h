// SPDX-License-Identifier: BSD-3-Clause
// Small hand-built meshes shared by the core unit tests.
#ifndef gum_TestMeshes_h
#define gum_TestMeshes_h

#include "gum/Generators.h"
#include "gum/Tetrahedralize.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gum
{
namespace test
{

/// The unit tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1): positive, volume 1/6.
inline TetMeshData UnitTet()
{
  TetMeshData m;
  m.points = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  m.tets = { 0, 1, 2, 3 };
  m.scalars = { 0, 1, 2, 3 }; // s = x + 2 y + 3 z
  return m;
}

/// Two positive tets sharing the face (1, 2, 3): apexes 0 = origin and 4 = (1, 1, 1).
inline TetMeshData TwoTets()
{
  TetMeshData m;
  m.points = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1 };
  m.tets = { 0, 1, 2, 3, 4, 1, 3, 2 };
  m.scalars = { 0, 1, 1, 1, 2 };
  return m;
}

/// A structured block of (nx-1)(ny-1)(nz-1) unit cubes split into tets, scalar = x + 2y + 3z.
inline TetMeshData Block(int nx, int ny, int nz, HexSplit split = HexSplit::Five)
{
  TetMeshData m;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
      {
        m.points.insert(m.points.end(), { double(i), double(j), double(k) });
        m.scalars.push_back(i + 2.0 * j + 3.0 * k);
      }
  const int dims[3] = { nx, ny, nz };
  TetrahedralizeResult r;
  TetrahedralizeStructured(PointView(m.points.data(), Index(m.points.size() / 3)), dims, split, r);
  m.tets.assign(r.tets.begin(), r.tets.end());
  return m;
}

/// A generated mesh of about `cells` tets (GenerateTrefoilTube, GenerateHeatSink, ...); a
/// generator that gives no result fails the test.
inline TetMeshData Generated(Status (*generate)(const GeneratorOptions&, TetMeshData&), Index cells)
{
  GeneratorOptions g;
  g.targetCells = cells;
  TetMeshData m;
  const Status st = generate(g, m);
  EXPECT_TRUE(st.HasResult()) << st.message;
  return m;
}

/// A quarter of a thick annulus (radii 1 to 2, angle 0 to 90 degrees, height 1) as a
/// curvilinear grid of nr x nt x nz points split into tets (five per hexahedron): curved inner
/// and outer walls, non-convex at the inner one; scalar = radius.
inline TetMeshData QuarterAnnulus(int nr, int nt, int nz)
{
  TetMeshData m;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nt; ++j)
      for (int i = 0; i < nr; ++i)
      {
        const double r = 1.0 + double(i) / (nr - 1);
        const double t = 0.5 * M_PI * double(j) / (nt - 1);
        m.points.insert(m.points.end(), { r * std::cos(t), r * std::sin(t), double(k) / (nz - 1) });
        m.scalars.push_back(r);
      }
  const int dims[3] = { nr, nt, nz };
  TetrahedralizeResult r;
  TetrahedralizeStructured(PointView(m.points.data(), m.NumberOfPoints()), dims, HexSplit::Five, r);
  m.tets.assign(r.tets.begin(), r.tets.end());
  return m;
}

inline double TotalVolume(const TetMesh& mesh)
{
  double v = 0.0;
  for (Index t = 0; t < mesh.NumberOfCells(); ++t)
  {
    v += mesh.SignedVolume(t);
  }
  return v;
}

/// `d` with every cell given its own copies of its four points (bit-identical coordinates, as
/// discontinuous-Galerkin and many FEM exports write them): no point id is shared.
inline TetMeshData Unshared(const TetMeshData& d)
{
  TetMeshData u;
  for (Index t = 0; t < d.NumberOfCells(); ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      const std::int64_t p = d.tets[std::size_t(4 * t + k)];
      u.tets.push_back(std::int64_t(4 * t + k));
      for (int c = 0; c < 3; ++c)
      {
        u.points.push_back(d.points[std::size_t(3 * p + c)]);
      }
    }
  }
  return u;
}

} // namespace test
} // namespace gum

#endif
