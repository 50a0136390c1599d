// SPDX-License-Identifier: BSD-3-Clause
#include "gum/Tetrahedralize.h"

#include "gum/Predicates.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <string>

namespace gum
{
namespace
{
/// A cell shape: local faces (vertex cycles, 3 or 4 long; -1 pads triangles) and reference
/// coordinates of its vertices, used only to order each output tet consistently.
struct Shape
{
  int numberOfVertices;
  int numberOfFaces;
  int faces[6][4];
  double ref[8][3];
};

// VTK point orderings (vtkCellType.h / the VTK cell classes); faces as vertex cycles.
const Shape HexShape = { 8, 6,
  { { 0, 4, 7, 3 }, { 1, 2, 6, 5 }, { 0, 1, 5, 4 }, { 3, 7, 6, 2 }, { 0, 3, 2, 1 },
    { 4, 5, 6, 7 } },
  { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 },
    { 0, 1, 1 } } };
const Shape WedgeShape = { 6, 5,
  { { 0, 1, 2, -1 }, { 3, 4, 5, -1 }, { 0, 1, 4, 3 }, { 1, 2, 5, 4 }, { 2, 0, 3, 5 } },
  { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 0, 1, 1 } } };
const Shape PyramidShape = { 5, 5,
  { { 0, 1, 2, 3 }, { 0, 1, 4, -1 }, { 1, 2, 4, -1 }, { 2, 3, 4, -1 }, { 3, 0, 4, -1 } },
  { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0.5, 0.5, 1 } } };

/// Voxel point order -> hexahedron point order.
const int VoxelToHex[8] = { 0, 1, 3, 2, 4, 5, 7, 6 };

double RefDet(const Shape& s, int a, int b, int c, int d)
{
  const glm::dvec3 pa(s.ref[a][0], s.ref[a][1], s.ref[a][2]);
  const glm::dvec3 pb(s.ref[b][0], s.ref[b][1], s.ref[b][2]);
  const glm::dvec3 pc(s.ref[c][0], s.ref[c][1], s.ref[c][2]);
  const glm::dvec3 pd(s.ref[d][0], s.ref[d][1], s.ref[d][2]);
  return glm::dot(glm::cross(pb - pa, pc - pa), pd - pa);
}

/// Appends the local tets (4 local indices each) to out, mapped to global ids, oriented as one.
void EmitCell(const PointView& points, const Shape& shape, const Index* ids,
  const std::vector<std::array<int, 4>>& local, Index parent, TetrahedralizeResult& out)
{
  const std::size_t first = out.tets.size();
  double total = 0.0;
  for (std::array<int, 4> t : local)
  {
    const Index g[4] = { ids[t[0]], ids[t[1]], ids[t[2]], ids[t[3]] };
    if (g[0] == g[1] || g[0] == g[2] || g[0] == g[3] || g[1] == g[2] || g[1] == g[3] ||
      g[2] == g[3])
    {
      ++out.collapsedTets;
      continue;
    }
    if (RefDet(shape, t[0], t[1], t[2], t[3]) < 0.0)
    {
      std::swap(t[1], t[2]);
    }
    for (int k = 0; k < 4; ++k)
    {
      out.tets.push_back(ids[t[k]]);
    }
    out.parentCell.push_back(parent);
    total +=
      SignedVolume(points[ids[t[0]]], points[ids[t[1]]], points[ids[t[2]]], points[ids[t[3]]]);
  }
  if (total < 0.0)
  {
    ++out.reorientedCells;
    for (std::size_t q = first; q < out.tets.size(); q += 4)
    {
      std::swap(out.tets[q + 1], out.tets[q + 2]);
    }
  }
}

/// Global-id rule: cone every face not containing the smallest id from that vertex.
void ConeSplit(const PointView& points, const Shape& shape, const Index* ids, Index parent,
  TetrahedralizeResult& out)
{
  int m = 0;
  for (int k = 1; k < shape.numberOfVertices; ++k)
  {
    if (ids[k] < ids[m])
    {
      m = k;
    }
  }
  std::vector<std::array<int, 4>> local;
  local.reserve(6);
  for (int f = 0; f < shape.numberOfFaces; ++f)
  {
    const int* fv = shape.faces[f];
    const int n = fv[3] < 0 ? 3 : 4;
    bool hasMin = false;
    for (int k = 0; k < n; ++k)
    {
      hasMin = hasMin || fv[k] == m || ids[fv[k]] == ids[m];
    }
    if (hasMin)
    {
      continue;
    }
    if (n == 3)
    {
      local.push_back({ fv[0], fv[1], fv[2], m });
      continue;
    }
    int q = 0; // diagonal through the face's smallest id
    for (int k = 1; k < 4; ++k)
    {
      if (ids[fv[k]] < ids[fv[q]])
      {
        q = k;
      }
    }
    local.push_back({ fv[q], fv[(q + 1) % 4], fv[(q + 2) % 4], m });
    local.push_back({ fv[q], fv[(q + 2) % 4], fv[(q + 3) % 4], m });
  }
  EmitCell(points, shape, ids, local, parent, out);
}

const std::vector<std::array<int, 4>> FiveEven = { { 0, 2, 5, 7 }, { 1, 0, 2, 5 }, { 3, 0, 2, 7 },
  { 4, 0, 5, 7 }, { 6, 2, 5, 7 } };
const std::vector<std::array<int, 4>> FiveOdd = { { 1, 3, 4, 6 }, { 0, 1, 3, 4 }, { 2, 1, 3, 6 },
  { 5, 1, 4, 6 }, { 7, 3, 4, 6 } };
} // namespace

Status TetrahedralizeCells(const PointView& points, const CellArrayView& cells,
  TetrahedralizeResult& out, ProgressVisitor* progress)
{
  out = TetrahedralizeResult();
  const Index n = cells.numberOfCells;
  out.tets.reserve(std::size_t(n) * 4 * 5);
  out.parentCell.reserve(std::size_t(n) * 5);
  ProgressReporter reporter(progress, std::size_t(n));
  const Index np = points.Size();
  for (Index c = 0; c < n; ++c)
  {
    if (!reporter.Tick(std::size_t(c)))
    {
      out = TetrahedralizeResult();
      return Status::Aborted();
    }
    const Index b = cells.offsets[c];
    const Index count = cells.offsets[c + 1] - b;
    const std::int64_t* conn = cells.connectivity + b;
    for (Index k = 0; k < count; ++k)
    {
      if (conn[k] < 0 || conn[k] >= np)
      {
        out = TetrahedralizeResult();
        return Status::Error("cell " + std::to_string(c) + " refers to point " +
          std::to_string(conn[k]) + ", but there are " + std::to_string(np) + " points");
      }
    }
    Index ids[8];
    const std::uint8_t type = cells.types[c];
    switch (type)
    {
      case Tetra:
        if (count != 4)
        {
          ++out.unsupportedCells;
          break;
        }
        for (int k = 0; k < 4; ++k)
        {
          out.tets.push_back(conn[k]);
        }
        out.parentCell.push_back(c);
        break;
      case Hexahedron:
      case Voxel:
        if (count != 8)
        {
          ++out.unsupportedCells;
          break;
        }
        for (int k = 0; k < 8; ++k)
        {
          ids[k] = conn[type == Voxel ? VoxelToHex[k] : k];
        }
        ConeSplit(points, HexShape, ids, c, out);
        break;
      case Wedge:
        if (count != 6)
        {
          ++out.unsupportedCells;
          break;
        }
        std::copy(conn, conn + 6, ids);
        ConeSplit(points, WedgeShape, ids, c, out);
        break;
      case Pyramid:
        if (count != 5)
        {
          ++out.unsupportedCells;
          break;
        }
        std::copy(conn, conn + 5, ids);
        ConeSplit(points, PyramidShape, ids, c, out);
        break;
      case EmptyCell:
      case Vertex:
      case 2: // poly-vertex
      case Line:
      case 4: // poly-line
      case Triangle:
      case 6: // triangle strip
      case 7: // polygon
      case 8: // pixel
      case Quad:
        ++out.skippedCells;
        break;
      default:
        ++out.unsupportedCells;
        break;
    }
  }
  Status st;
  if (out.skippedCells)
  {
    st.AddWarning(std::to_string(out.skippedCells) + " cells of dimension < 3 were dropped");
  }
  if (out.unsupportedCells)
  {
    st.AddWarning(std::to_string(out.unsupportedCells) +
      " 3D cells of an unsupported type (only tetra, voxel, hexahedron, wedge and pyramid are "
      "split) were dropped");
  }
  if (out.collapsedTets)
  {
    st.AddWarning(std::to_string(out.collapsedTets) +
      " tets were not created because their cell repeats a point id");
  }
  return st;
}

Status TetrahedralizeStructured(const PointView& points, const int dims[3], HexSplit split,
  TetrahedralizeResult& out, ProgressVisitor* progress, const std::uint8_t* cellMask)
{
  out = TetrahedralizeResult();
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    return Status::Error("a structured grid needs at least 2 points in every direction to have "
                         "3D cells; dimensions are " +
      std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]));
  }
  const Index nx = dims[0], ny = dims[1], nz = dims[2];
  if (points.Size() != nx * ny * nz)
  {
    return Status::Error("the grid has " + std::to_string(points.Size()) + " points, expected " +
      std::to_string(nx * ny * nz));
  }
  const Index cells = (nx - 1) * (ny - 1) * (nz - 1);
  const int perCell = split == HexSplit::Five ? 5 : 6;
  out.tets.reserve(std::size_t(cells) * 4 * perCell);
  out.parentCell.reserve(std::size_t(cells) * perCell);
  ProgressReporter reporter(progress, std::size_t(nz - 1), 0.0, 1.0, 1);
  Index c = 0;
  for (Index k = 0; k + 1 < nz; ++k)
  {
    if (!reporter.Tick(std::size_t(k)))
    {
      out = TetrahedralizeResult();
      return Status::Aborted();
    }
    for (Index j = 0; j + 1 < ny; ++j)
    {
      for (Index i = 0; i + 1 < nx; ++i, ++c)
      {
        if (cellMask && !cellMask[c])
        {
          ++out.skippedCells;
          continue;
        }
        const Index p0 = i + nx * (j + ny * k);
        const Index ids[8] = { p0, p0 + 1, p0 + 1 + nx, p0 + nx, p0 + nx * ny, p0 + 1 + nx * ny,
          p0 + 1 + nx + nx * ny, p0 + nx + nx * ny };
        if (split == HexSplit::Six)
        {
          ConeSplit(points, HexShape, ids, c, out);
        }
        else
        {
          EmitCell(points, HexShape, ids, ((i + j + k) % 2 == 0) ? FiveEven : FiveOdd, c, out);
        }
      }
    }
  }
  return Status::Ok();
}

} // namespace gum
