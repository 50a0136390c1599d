// SPDX-License-Identifier: BSD-3-Clause
#include "gum/BoundarySurface.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <tuple>

namespace gum
{
namespace
{
struct SurfaceTraits : public OpenMesh::DefaultTraits
{
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using HalfEdgeMesh = OpenMesh::TriMesh_ArrayKernelT<SurfaceTraits>;

Index Root(std::vector<Index>& parent, Index x)
{
  while (parent[std::size_t(x)] != x)
  {
    parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
    x = parent[std::size_t(x)];
  }
  return x;
}

void Unite(std::vector<Index>& parent, Index x, Index y)
{
  x = Root(parent, x);
  y = Root(parent, y);
  if (x != y)
  {
    parent[std::size_t(std::max(x, y))] = std::min(x, y);
  }
}

/// One use of an undirected edge by a triangle: the triangle, the local index k of the edge
/// (from corner k to corner k+1), and whether it runs from the smaller to the larger id.
struct EdgeUse
{
  Index lo, hi;
  Index triangle;
  int local;
  bool forward;
};

void Append(std::string& text, Index count, const char* what)
{
  if (count > 0)
  {
    text += (text.empty() ? "" : ", ") + std::to_string(count) + " " + what;
  }
}
/// Point ids in range, finite coordinates; flags (and counts) triangles with a repeated point
/// id and counts the distinct points.
Status CheckTriangles(const PointView& points, const std::vector<std::array<Index, 3>>& triangles,
  std::vector<char>& degenerate, BoundarySurfaceResult& out)
{
  const Index nt = Index(triangles.size());
  std::vector<Index> used;
  used.reserve(std::size_t(3 * nt));
  degenerate.assign(std::size_t(nt), 0);
  for (Index t = 0; t < nt; ++t)
  {
    const auto& tri = triangles[std::size_t(t)];
    for (Index v : tri)
    {
      if (v < 0 || v >= points.Size())
      {
        return Status::Error("face " + std::to_string(t) + " uses point " + std::to_string(v) +
          ", outside [0, " + std::to_string(points.Size()) + ")");
      }
      const glm::dvec3 p = points[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      {
        return Status::Error("point " + std::to_string(v) + " has a non-finite coordinate");
      }
      used.push_back(v);
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
    {
      degenerate[std::size_t(t)] = 1;
      ++out.numberOfDegenerateTriangles;
    }
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  out.numberOfPoints = Index(used.size());
  return Status::Ok();
}

/// Classifies every undirected edge by how the triangles use it (open, non-manifold,
/// misoriented, regular) and unites, across each regular edge, the corners that lie in one
/// fan around their point (`parent`: union-find over 3 t + k); the ends of the other edges go
/// to `irregular`.
void ClassifyEdges(const std::vector<std::array<Index, 3>>& triangles,
  const std::vector<char>& degenerate, std::vector<Index>& parent, std::vector<Index>& irregular,
  BoundarySurfaceResult& out)
{
  const Index nt = Index(triangles.size());
  std::vector<EdgeUse> uses;
  uses.reserve(std::size_t(3 * nt));
  for (Index t = 0; t < nt; ++t)
  {
    if (degenerate[std::size_t(t)])
    {
      continue;
    }
    const auto& tri = triangles[std::size_t(t)];
    for (int k = 0; k < 3; ++k)
    {
      const Index a = tri[std::size_t(k)], b = tri[std::size_t((k + 1) % 3)];
      uses.push_back({ std::min(a, b), std::max(a, b), t, k, a < b });
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return std::tie(x.lo, x.hi, x.triangle, x.local) < std::tie(y.lo, y.hi, y.triangle, y.local);
  });
  for (std::size_t r = 0; r < uses.size();)
  {
    std::size_t e = r + 1;
    while (e < uses.size() && uses[e].lo == uses[r].lo && uses[e].hi == uses[r].hi)
    {
      ++e;
    }
    ++out.numberOfEdges;
    const std::size_t count = e - r;
    bool regular = false;
    if (count == 1)
    {
      ++out.numberOfOpenEdges;
    }
    else if (count > 2)
    {
      ++out.numberOfNonManifoldEdges;
    }
    else if (uses[r].forward == uses[r + 1].forward)
    {
      ++out.numberOfMisorientedEdges;
    }
    else
    {
      regular = true;
      const EdgeUse& u = uses[r];
      const EdgeUse& w = uses[r + 1];
      // u runs a -> b from its corner `local`, w runs b -> a: a is u's corner local and w's
      // corner local + 1
      Unite(parent, 3 * u.triangle + u.local, 3 * w.triangle + (w.local + 1) % 3);
      Unite(parent, 3 * u.triangle + (u.local + 1) % 3, 3 * w.triangle + w.local);
    }
    if (!regular)
    {
      irregular.push_back(uses[r].lo);
      irregular.push_back(uses[r].hi);
    }
    r = e;
  }
}

/// Face-connected components of the half-edge mesh.
Index CountSurfaces(const HalfEdgeMesh& mesh)
{
  Index surfaces = 0;
  std::vector<char> seen(mesh.n_faces(), 0);
  std::vector<HalfEdgeMesh::FaceHandle> stack;
  for (HalfEdgeMesh::FaceHandle f : mesh.faces())
  {
    if (seen[std::size_t(f.idx())])
    {
      continue;
    }
    ++surfaces;
    seen[std::size_t(f.idx())] = 1;
    stack.push_back(f);
    while (!stack.empty())
    {
      const HalfEdgeMesh::FaceHandle g = stack.back();
      stack.pop_back();
      for (auto it = mesh.cff_iter(g); it.is_valid(); ++it)
      {
        if (!seen[std::size_t(it->idx())])
        {
          seen[std::size_t(it->idx())] = 1;
          stack.push_back(*it);
        }
      }
    }
  }
  return surfaces;
}

/// Feature edges (point-id pairs, sorted, distinct): every border edge of the half-edge mesh
/// and, below 180 degrees, every edge whose dihedral angle exceeds the threshold.
void CollectFeatureEdges(const HalfEdgeMesh& mesh, const OpenMesh::VPropHandleT<Index>& pointId,
  double featureAngleDegrees, BoundarySurfaceResult& out)
{
  const double threshold = featureAngleDegrees * M_PI / 180.0;
  for (HalfEdgeMesh::EdgeHandle e : mesh.edges())
  {
    const HalfEdgeMesh::HalfedgeHandle h = mesh.halfedge_handle(e, 0);
    Index a = mesh.property(pointId, mesh.from_vertex_handle(h));
    Index b = mesh.property(pointId, mesh.to_vertex_handle(h));
    bool feature = mesh.is_boundary(e);
    if (!feature && featureAngleDegrees < 180.0)
    {
      feature = std::abs(mesh.calc_dihedral_angle(e)) > threshold;
    }
    if (feature)
    {
      out.featureEdges.push_back({ std::min(a, b), std::max(a, b) });
    }
  }
  std::sort(out.featureEdges.begin(), out.featureEdges.end());
  out.featureEdges.erase(
    std::unique(out.featureEdges.begin(), out.featureEdges.end()), out.featureEdges.end());
}
} // namespace

std::string BoundarySurfaceResult::Describe() const
{
  std::string text;
  Append(text, this->numberOfNonManifoldEdges, "edges shared by more than two faces");
  Append(text, this->numberOfMisorientedEdges, "edges whose two faces are oriented alike");
  Append(text, this->numberOfOpenEdges, "open edges (one face)");
  Append(text, this->numberOfNonManifoldVertices, "points where parts touch (several fans)");
  Append(text, this->numberOfDegenerateTriangles, "faces with a repeated point");
  Append(text, this->numberOfRejectedTriangles, "faces the half-edge mesh refused");
  return text;
}

Status AnalyzeBoundarySurface(const PointView& points,
  const std::vector<std::array<Index, 3>>& triangles, const BoundarySurfaceOptions& options,
  BoundarySurfaceResult& out)
{
  out = BoundarySurfaceResult();
  if (!(options.featureAngleDegrees >= 0.0 && options.featureAngleDegrees <= 180.0))
  {
    return Status::Error("the feature angle must lie in [0, 180] degrees");
  }
  const Index nt = Index(triangles.size());
  out.numberOfTriangles = nt;
  std::vector<char> degenerate;
  const Status st = CheckTriangles(points, triangles, degenerate, out);
  if (!st.HasResult())
  {
    return st;
  }

  // ---- edges: classify every undirected edge by how the triangles use it --------------------
  // corners (triangle, local vertex) that lie in one fan around their point are united across
  // every manifold, consistently oriented edge
  std::vector<Index> parent(std::size_t(3 * nt));
  std::iota(parent.begin(), parent.end(), Index(0));
  std::vector<Index> irregular;
  ClassifyEdges(triangles, degenerate, parent, irregular, out);

  // ---- half-edge mesh: one vertex per fan --------------------------------------------------
  HalfEdgeMesh mesh;
  OpenMesh::VPropHandleT<Index> pointId;
  mesh.add_property(pointId);
  std::vector<HalfEdgeMesh::VertexHandle> fanVertex(std::size_t(3 * nt));
  std::vector<Index> fansOfPoint; // (point id) per created vertex, to count fans
  for (Index t = 0; t < nt; ++t)
  {
    if (degenerate[std::size_t(t)])
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const Index c = 3 * t + k;
      const Index root = Root(parent, c);
      if (root == c)
      {
        const Index p = triangles[std::size_t(t)][std::size_t(k)];
        const glm::dvec3 x = points[p];
        fanVertex[std::size_t(c)] = mesh.add_vertex(HalfEdgeMesh::Point(x.x, x.y, x.z));
        mesh.property(pointId, fanVertex[std::size_t(c)]) = p;
        fansOfPoint.push_back(p);
      }
    }
  }
  out.numberOfHalfEdgeVertices = Index(mesh.n_vertices());
  std::sort(fansOfPoint.begin(), fansOfPoint.end());
  for (std::size_t k = 1; k < fansOfPoint.size(); ++k)
  {
    if (fansOfPoint[k] == fansOfPoint[k - 1] &&
      (k == 1 || fansOfPoint[k - 1] != fansOfPoint[k - 2]))
    {
      ++out.numberOfNonManifoldVertices;
      irregular.push_back(fansOfPoint[k]);
    }
  }
  for (Index t = 0; t < nt; ++t)
  {
    if (degenerate[std::size_t(t)])
    {
      continue;
    }
    HalfEdgeMesh::VertexHandle v[3];
    for (int k = 0; k < 3; ++k)
    {
      v[k] = fanVertex[std::size_t(Root(parent, 3 * t + k))];
    }
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2] || !mesh.add_face(v[0], v[1], v[2]).is_valid())
    {
      ++out.numberOfRejectedTriangles;
      for (int k = 0; k < 3; ++k)
      {
        irregular.push_back(triangles[std::size_t(t)][std::size_t(k)]);
      }
    }
  }

  // ---- surfaces: face-connected over half-edges --------------------------------------------
  out.numberOfSurfaces = CountSurfaces(mesh);

  // ---- feature edges: sharp manifold edges and every border of the half-edge mesh ----------
  CollectFeatureEdges(mesh, pointId, options.featureAngleDegrees, out);
  std::sort(irregular.begin(), irregular.end());
  irregular.erase(std::unique(irregular.begin(), irregular.end()), irregular.end());
  out.irregularPoints = std::move(irregular);
  return Status::Ok();
}

} // namespace gum
