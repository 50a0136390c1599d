// SPDX-License-Identifier: BSD-3-Clause
// Small hand-built meshes shared by the core unit tests.
#ifndef gum_TestMeshes_h
#define gum_TestMeshes_h

#include "gum/Generators.h"
#include "gum/Tetrahedralize.h"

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

inline double TotalVolume(const TetMesh& mesh)
{
  double v = 0.0;
  for (Index t = 0; t < mesh.NumberOfCells(); ++t)
  {
    v += mesh.SignedVolume(t);
  }
  return v;
}

} // namespace test
} // namespace gum

#endif
