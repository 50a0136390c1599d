// SPDX-License-Identifier: BSD-3-Clause
#include "gum/MeshProperties.h"

#include "gum/Predicates.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

namespace gum
{
namespace
{
/// Union-find with path halving.
struct DisjointSets
{
  explicit DisjointSets(Index n) : Parent(std::size_t(n))
  {
    std::iota(this->Parent.begin(), this->Parent.end(), Index(0));
  }
  Index Find(Index x)
  {
    while (this->Parent[x] != x)
    {
      this->Parent[x] = this->Parent[this->Parent[x]];
      x = this->Parent[x];
    }
    return x;
  }
  void Union(Index a, Index b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
  }
  /// Relabels roots as 0..k-1 in order of first appearance; returns k.
  Index Label(std::vector<Index>& label)
  {
    const Index n = Index(this->Parent.size());
    label.assign(std::size_t(n), -1);
    std::vector<Index> rootLabel(std::size_t(n), -1);
    Index k = 0;
    for (Index x = 0; x < n; ++x)
    {
      const Index r = this->Find(x);
      if (rootLabel[r] < 0)
      {
        rootLabel[r] = k++;
      }
      label[x] = rootLabel[r];
    }
    return k;
  }
  std::vector<Index> Parent;
};

struct BoundaryEdge
{
  Index a, b; // point ids, a < b
  Index face; // index into the boundary-face list
};

/// Per-cell gradients of the linear interpolant and their plain average per vertex (over the
/// incident non-degenerate cells with finite scalars).
void ComputeGradients(TetMesh& mesh, const ScalarView& scalars,
  const std::vector<std::int8_t>& orientation, MeshPropertiesResult& out, Status& result)
{
  const Index n = mesh.NumberOfCells();
  const Index np = mesh.NumberOfPoints();
  Status lf = mesh.BuildLinearFunctions(scalars);
  if (!lf.IsOk())
  {
    result.AddWarning(lf.message);
  }
  out.cellGradients.resize(std::size_t(n));
  out.vertexGradients.assign(std::size_t(np), glm::dvec3(0.0));
  std::vector<Index> count(std::size_t(np), 0);
  for (Index t = 0; t < n; ++t)
  {
    out.cellGradients[t] = mesh.CellGradient(t);
    const bool finite = std::isfinite(mesh.CellOffset(t));
    out.numberOfNonFiniteCells += !finite;
    if (!finite || orientation[t] == 0)
    {
      continue;
    }
    for (int k = 0; k < 4; ++k)
    {
      const Index v = mesh.Tets().Vertex(t, k);
      out.vertexGradients[v] += mesh.CellGradient(t);
      ++count[v];
    }
  }
  for (Index p = 0; p < np; ++p)
  {
    if (count[p] > 0)
    {
      out.vertexGradients[p] /= double(count[p]);
    }
  }
}

/// Interior faces whose two cells lie on the same side of the face (exact).
Index CountFoldedFaces(const TetMesh& mesh)
{
  const Index n = mesh.NumberOfCells();
  Index folded = 0;
  for (Index t = 0; t < n; ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Index u = mesh.Neighbor(t, i);
      if (u <= t) // each interior face once (and skip the boundary: NoNeighbor < 0)
      {
        continue;
      }
      const int j = mesh.NeighborFace(t, i);
      const glm::dvec3 a = mesh.Point(mesh.FacePoint(t, i, 0));
      const glm::dvec3 b = mesh.Point(mesh.FacePoint(t, i, 1));
      const glm::dvec3 c = mesh.Point(mesh.FacePoint(t, i, 2));
      const int s1 = Orient3D(a, b, c, mesh.CellPoint(t, TetMesh::OppositeVertex[i]));
      const int s2 = Orient3D(a, b, c, mesh.CellPoint(u, TetMesh::OppositeVertex[j]));
      if (s1 != 0 && s1 == s2)
      {
        ++folded;
      }
    }
  }
  return folded;
}

/// Boundary edges (sorted by point ids), the non-manifold and reflex ones, and the
/// edge-connected boundary surfaces.
void AnalyzeBoundaryEdges(const TetMesh& mesh, MeshPropertiesResult& out)
{
  const std::vector<FaceRef>& boundary = mesh.BoundaryFaces();
  const Index nb = Index(boundary.size());
  // the boundary's point ids; with FaceMatching::ByPosition the smallest id among the boundary
  // points at the same coordinates stands for all of them, so that the boundary of a mesh whose
  // cells share no points is one surface with manifold edges, as its merged twin's
  std::vector<std::pair<Index, Index>> representative; // (id, representative), sorted by id
  if (mesh.GetFaceMatching() == TetMesh::FaceMatching::ByPosition)
  {
    std::vector<Index> ids;
    ids.reserve(std::size_t(3 * nb));
    for (const FaceRef& f : boundary)
    {
      for (int k = 0; k < 3; ++k)
      {
        ids.push_back(mesh.FacePoint(f.cell, f.face, k));
      }
    }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    std::vector<Index> byPosition;
    for (const Index p : ids)
    {
      const glm::dvec3 x = mesh.Point(p);
      if (std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z))
      {
        byPosition.push_back(p); // (a non-finite point stands for itself)
      }
    }
    std::sort(byPosition.begin(), byPosition.end(), [&mesh](Index p, Index q) {
      const glm::dvec3 a = mesh.Point(p), b = mesh.Point(q);
      return a.x < b.x ||
        (a.x == b.x && (a.y < b.y || (a.y == b.y && (a.z < b.z || (a.z == b.z && p < q)))));
    });
    representative.reserve(ids.size());
    for (std::size_t k = 0; k < byPosition.size();)
    {
      std::size_t e = k + 1;
      while (e < byPosition.size() && mesh.Point(byPosition[e]) == mesh.Point(byPosition[k]))
      {
        ++e;
      }
      for (std::size_t q = k; q < e; ++q)
      {
        representative.emplace_back(byPosition[q], byPosition[k]);
      }
      k = e;
    }
    std::sort(representative.begin(), representative.end());
  }
  const auto id = [&representative](Index p) {
    if (representative.empty())
    {
      return p;
    }
    const auto it =
      std::lower_bound(representative.begin(), representative.end(), std::make_pair(p, Index(-1)));
    return it != representative.end() && it->first == p ? it->second : p;
  };
  std::vector<BoundaryEdge> edges;
  edges.reserve(std::size_t(3 * nb));
  for (Index f = 0; f < nb; ++f)
  {
    for (int e = 0; e < 3; ++e)
    {
      Index a = id(mesh.FacePoint(boundary[f].cell, boundary[f].face, e));
      Index b = id(mesh.FacePoint(boundary[f].cell, boundary[f].face, (e + 1) % 3));
      if (a > b)
      {
        std::swap(a, b);
      }
      edges.push_back({ a, b, f });
    }
  }
  std::sort(edges.begin(), edges.end(), [](const BoundaryEdge& x, const BoundaryEdge& y) {
    return x.a < y.a || (x.a == y.a && (x.b < y.b || (x.b == y.b && x.face < y.face)));
  });
  DisjointSets surfaces(nb);
  // the vertex of boundary face f that is not on edge (a, b)
  auto farVertex = [&](Index f, Index a, Index b) {
    for (int k = 0; k < 3; ++k)
    {
      const Index v = id(mesh.FacePoint(boundary[f].cell, boundary[f].face, k));
      if (v != a && v != b)
      {
        return v;
      }
    }
    return Index(-1);
  };
  // +1 when point w is strictly outside the plane of boundary face f, 0 on it, -1 inside;
  // 2 when the face's cell is degenerate (no outside defined)
  auto outside = [&](Index f, Index w) {
    const Index t = boundary[f].cell;
    const int i = boundary[f].face;
    const glm::dvec3 a = mesh.Point(mesh.FacePoint(t, i, 0));
    const glm::dvec3 b = mesh.Point(mesh.FacePoint(t, i, 1));
    const glm::dvec3 c = mesh.Point(mesh.FacePoint(t, i, 2));
    const int inner = Orient3D(a, b, c, mesh.CellPoint(t, TetMesh::OppositeVertex[i]));
    if (inner == 0)
    {
      return 2;
    }
    return -inner * Orient3D(a, b, c, mesh.Point(w));
  };
  for (std::size_t k = 0; k < edges.size();)
  {
    std::size_t e = k + 1;
    while (e < edges.size() && edges[e].a == edges[k].a && edges[e].b == edges[k].b)
    {
      ++e;
    }
    ++out.numberOfBoundaryEdges;
    for (std::size_t q = k + 1; q < e; ++q)
    {
      surfaces.Union(edges[k].face, edges[q].face);
    }
    if (e - k != 2)
    {
      ++out.numberOfNonManifoldBoundaryEdges;
    }
    else
    {
      const Index f1 = edges[k].face, f2 = edges[k + 1].face;
      const int o1 = outside(f1, farVertex(f2, edges[k].a, edges[k].b));
      const int o2 = outside(f2, farVertex(f1, edges[k].a, edges[k].b));
      if (o1 == 1 || o2 == 1)
      {
        out.nonConvexEdges.push_back({ edges[k].a, edges[k].b });
      }
    }
    k = e;
  }
  std::vector<Index> surfaceLabel;
  out.numberOfBoundarySurfaces = nb > 0 ? surfaces.Label(surfaceLabel) : 0;
}
} // namespace

Status ComputeMeshProperties(TetMesh& mesh, const ScalarView& scalars,
  const MeshPropertiesOptions& options, MeshPropertiesResult& out, ProgressVisitor* progress)
{
  out = MeshPropertiesResult();
  Status st = mesh.Validate();
  if (!st.HasResult())
  {
    return st;
  }
  const Index n = mesh.NumberOfCells();
  const Index np = mesh.NumberOfPoints();
  if (!scalars.Empty() && scalars.Size() != np)
  {
    return Status::Error("the scalar array has " + std::to_string(scalars.Size()) +
      " values but the mesh has " + std::to_string(np) + " points");
  }
  Status result;
  // the adjacency the mesh already holds (the sorter's, by position) is reused: a second build
  // would cost as much as the first
  Status adjacency;
  if (!mesh.HasAdjacency())
  {
    adjacency = mesh.BuildAdjacency();
  }
  else if (mesh.NumberOfNonManifoldFaces() > 0)
  {
    adjacency = Status::Warn(std::to_string(mesh.NumberOfNonManifoldFaces()) +
      " non-manifold faces (a triangle shared by more than two cells); they were left unpaired");
  }
  if (!adjacency.HasResult())
  {
    return adjacency;
  }
  if (!adjacency.IsOk())
  {
    result.AddWarning(adjacency.message);
  }
  out.numberOfNonManifoldFaces = mesh.NumberOfNonManifoldFaces();
  if (progress && !progress->Progress(0.2))
  {
    out = MeshPropertiesResult();
    return Status::Aborted();
  }

  // orientation of every cell (exact), needed for convexity and folds
  const std::vector<std::int8_t> orientation = mesh.ComputeOrientations();
  for (std::int8_t o : orientation)
  {
    out.numberOfDegenerateCells += o == 0;
    out.numberOfInvertedCells += o < 0;
  }

  // gradients
  if (options.gradients && !scalars.Empty())
  {
    ComputeGradients(mesh, scalars, orientation, out, result);
  }
  else if (options.gradients)
  {
    result.AddWarning("no point scalars: gradients were not computed");
  }
  if (progress && !progress->Progress(0.4))
  {
    out = MeshPropertiesResult();
    return Status::Aborted();
  }

  // boundary faces per cell, folded interior faces
  out.boundaryFacesPerCell.assign(std::size_t(n), 0);
  const std::vector<FaceRef>& boundary = mesh.BoundaryFaces();
  out.numberOfBoundaryFaces = Index(boundary.size());
  for (const FaceRef& f : boundary)
  {
    ++out.boundaryFacesPerCell[f.cell];
  }
  out.numberOfFoldedFaces = CountFoldedFaces(mesh);
  if (out.numberOfFoldedFaces > 0)
  {
    result.AddWarning(std::to_string(out.numberOfFoldedFaces) +
      " interior faces are folded (both cells on the same side): the mesh overlaps itself");
  }
  if (progress && !progress->Progress(0.6))
  {
    out = MeshPropertiesResult();
    return Status::Aborted();
  }

  // components over shared faces
  if (options.components || options.convexity)
  {
    DisjointSets cells(n);
    for (Index t = 0; t < n; ++t)
    {
      for (int i = 0; i < 4; ++i)
      {
        const Index u = mesh.Neighbor(t, i);
        if (u > t)
        {
          cells.Union(t, u);
        }
      }
    }
    out.numberOfComponents = cells.Label(out.component);
  }

  // boundary edges and convexity
  if (options.convexity)
  {
    AnalyzeBoundaryEdges(mesh, out);
    out.isConvex = n > 0 && out.numberOfComponents == 1 && out.numberOfBoundarySurfaces == 1 &&
      out.nonConvexEdges.empty() && out.numberOfNonManifoldBoundaryEdges == 0 &&
      out.numberOfNonManifoldFaces == 0 && out.numberOfFoldedFaces == 0 &&
      out.numberOfInvertedCells == 0 && out.numberOfDegenerateCells == 0;
    if (out.numberOfNonManifoldBoundaryEdges > 0)
    {
      result.AddWarning(std::to_string(out.numberOfNonManifoldBoundaryEdges) +
        " boundary edges are not shared by exactly two boundary faces (non-manifold boundary)");
    }
  }
  if (progress && !progress->Progress(1.0))
  {
    out = MeshPropertiesResult();
    return Status::Aborted();
  }
  return result;
}

} // namespace gum
