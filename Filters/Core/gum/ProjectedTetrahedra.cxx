// SPDX-License-Identifier: BSD-3-Clause
#include "gum/ProjectedTetrahedra.h"

#include "gum/Parallel.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

namespace gum
{

namespace
{
bool Finite(const glm::dvec3& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

double Cross2(const glm::dvec2& a, const glm::dvec2& b)
{
  return a.x * b.y - a.y * b.x;
}
} // namespace

namespace
{
/// The points shifted by the centre of the finite points' bounding box (out.origin), with
/// their scalars, as float xyzs.
void ShiftPoints(const TetMesh& mesh, const ScalarView& scalars, ProjectedTetrahedraGeometry& out)
{
  const Index np = mesh.NumberOfPoints();
  glm::dvec3 lo(std::numeric_limits<double>::infinity());
  glm::dvec3 hi(-std::numeric_limits<double>::infinity());
  for (Index p = 0; p < np; ++p)
  {
    const glm::dvec3 x = mesh.Point(p);
    if (Finite(x))
    {
      lo = glm::min(lo, x);
      hi = glm::max(hi, x);
    }
  }
  out.origin = (lo.x <= hi.x) ? 0.5 * (lo + hi) : glm::dvec3(0.0);
  out.points.resize(4 * std::size_t(np));
  for (Index p = 0; p < np; ++p)
  {
    const glm::dvec3 x = mesh.Point(p) - out.origin;
    float* o = out.points.data() + 4 * p;
    o[0] = float(x.x);
    o[1] = float(x.y);
    o[2] = float(x.z);
    o[3] = float(scalars[p]);
  }
}

enum class CellKind
{
  Valid,
  NonFinite, ///< a NaN or infinite coordinate or scalar
  Flat       ///< |det| <= 1e-12 longest^3
};

/// The per-cell data of cell t (face triangles CCW from outside, face planes, the linear
/// scalar function and its range); `longest`, `lo`, `hi` of a valid cell: its longest edge and
/// scalar range.
CellKind BuildCell(const TetMesh& mesh, const ScalarView& scalars, Index t,
  ProjectedTetrahedraGeometry& out, double& longest, double& lo, double& hi)
{
  const std::array<Index, 4> v = mesh.Tets()[t];
  glm::dvec3 x[4];
  double s[4];
  bool finite = true;
  for (int k = 0; k < 4; ++k)
  {
    x[k] = mesh.Point(v[k]) - out.origin;
    s[k] = scalars[v[k]];
    finite = finite && Finite(x[k]) && std::isfinite(s[k]);
  }
  std::int32_t* tri = out.triangles.data() + 12 * t;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      tri[3 * i + j] = std::int32_t(v[TetMesh::FaceVertex[i][j]]);
    }
  }
  if (!finite)
  {
    return CellKind::NonFinite;
  }
  longest = 0.0;
  for (int a = 0; a < 4; ++a)
  {
    for (int b = a + 1; b < 4; ++b)
    {
      longest = std::max(longest, glm::length(x[b] - x[a]));
    }
  }
  const glm::dvec3 e1 = x[1] - x[0], e2 = x[2] - x[0], e3 = x[3] - x[0];
  const double det = glm::dot(e1, glm::cross(e2, e3));
  if (!(std::abs(det) > 1e-12 * longest * longest * longest))
  {
    return CellKind::Flat;
  }
  float* pl = out.planes.data() + 16 * t;
  for (int i = 0; i < 4; ++i)
  {
    const int a = TetMesh::FaceVertex[i][0], b = TetMesh::FaceVertex[i][1],
              c = TetMesh::FaceVertex[i][2], o = TetMesh::OppositeVertex[i];
    glm::dvec3 n = glm::cross(x[b] - x[a], x[c] - x[a]);
    const bool inward = glm::dot(n, x[o] - x[a]) > 0.0;
    if (inward)
    {
      n = -n;
      std::swap(tri[3 * i + 1], tri[3 * i + 2]); // CCW seen from outside
    }
    n = glm::normalize(n);
    // plane offset from the mean of the three vertices (symmetric rounding)
    const double d = glm::dot(n, (x[a] + x[b] + x[c]) / 3.0);
    pl[4 * i + 0] = float(n.x);
    pl[4 * i + 1] = float(n.y);
    pl[4 * i + 2] = float(n.z);
    pl[4 * i + 3] = float(d);
  }
  // gradient: [e1; e2; e3] g = (s1 - s0, s2 - s0, s3 - s0) by Cramer's rule
  const glm::dvec3 ds(s[1] - s[0], s[2] - s[0], s[3] - s[0]);
  const glm::dvec3 c23 = glm::cross(e2, e3), c31 = glm::cross(e3, e1), c12 = glm::cross(e1, e2);
  const glm::dvec3 g = (ds.x * c23 + ds.y * c31 + ds.z * c12) / det;
  const glm::dvec3 centroid = 0.25 * (x[0] + x[1] + x[2] + x[3]);
  const double sc = 0.25 * (s[0] + s[1] + s[2] + s[3]);
  const double c = sc - glm::dot(g, centroid);
  lo = std::min(std::min(s[0], s[1]), std::min(s[2], s[3]));
  hi = std::max(std::max(s[0], s[1]), std::max(s[2], s[3]));
  float* fn = out.functions.data() + 8 * t;
  fn[0] = float(g.x);
  fn[1] = float(g.y);
  fn[2] = float(g.z);
  fn[3] = float(c);
  fn[4] = float(lo);
  fn[5] = float(hi);
  out.valid[std::size_t(t)] = 1;
  return CellKind::Valid;
}

/// The counts of invalid cells, as warnings added to `valid` (the mesh's validation status).
Status CountInvalidCells(
  ProjectedTetrahedraGeometry& out, Index nonFinite, Index flat, Status valid)
{
  out.nonFiniteCells = nonFinite;
  out.flatCells = flat;
  out.invalidCells = out.nonFiniteCells + out.flatCells;
  Status st = valid;
  if (out.nonFiniteCells > 0)
  {
    st.AddWarning(std::to_string(out.nonFiniteCells) +
      " cells with a NaN or infinite coordinate or scalar are not drawn");
  }
  if (out.flatCells > 0)
  {
    st.AddWarning(std::to_string(out.flatCells) + " flat cells are not drawn");
  }
  return st;
}
} // namespace

Status BuildProjectedTetrahedraGeometry(const TetMesh& mesh, const ScalarView& scalars,
  ProjectedTetrahedraGeometry& out, ProgressVisitor* progress)
{
  out = ProjectedTetrahedraGeometry();
  const Index np = mesh.NumberOfPoints();
  const Index nc = mesh.NumberOfCells();
  if (scalars.Size() != np)
  {
    return Status::Error("the scalar array has " + std::to_string(scalars.Size()) + " values for " +
      std::to_string(np) + " points");
  }
  if (np > Index(std::numeric_limits<std::int32_t>::max()))
  {
    return Status::Error("more than 2^31 - 1 points");
  }
  Status valid = mesh.Validate();
  if (!valid.HasResult())
  {
    return valid;
  }
  ShiftPoints(mesh, scalars, out);
  out.triangles.assign(12 * std::size_t(nc), 0);
  out.planes.assign(16 * std::size_t(nc), 0.0f);
  out.functions.assign(8 * std::size_t(nc), 0.0f);
  out.valid.assign(std::size_t(nc), 0);

  std::atomic<Index> nonFinite{ 0 }, flat{ 0 };
  std::atomic<bool> stop{ false };
  const unsigned threads = NumberOfThreads();
  std::vector<double> maxEdge(threads + 1, 0.0);
  std::vector<double> sMin(threads + 1, std::numeric_limits<double>::infinity());
  std::vector<double> sMax(threads + 1, -std::numeric_limits<double>::infinity());
  std::atomic<unsigned> slotCounter{ 0 };
  ProgressReporter reporter(progress, std::size_t(nc));
  const Index grain = 8192;
  auto body = [&](std::int64_t begin, std::int64_t end) {
    const unsigned slot = std::min(threads, slotCounter.fetch_add(1));
    const bool caller = (begin == 0);
    for (Index t = begin; t < end; ++t)
    {
      if (caller && (t % 16384) == 0)
      {
        if (!reporter.Tick(std::size_t(t)))
        {
          stop = true;
        }
      }
      if (stop)
      {
        return;
      }
      double longest = 0.0, lo = 0.0, hi = 0.0;
      switch (BuildCell(mesh, scalars, t, out, longest, lo, hi))
      {
        case CellKind::NonFinite:
          ++nonFinite;
          break;
        case CellKind::Flat:
          ++flat;
          break;
        case CellKind::Valid:
          maxEdge[slot] = std::max(maxEdge[slot], longest);
          sMin[slot] = std::min(sMin[slot], lo);
          sMax[slot] = std::max(sMax[slot], hi);
          break;
      }
    }
  };
  ParallelFor(nc, body, grain);
  if (stop)
  {
    out = ProjectedTetrahedraGeometry();
    return Status::Aborted();
  }
  double smin = std::numeric_limits<double>::infinity();
  double smax = -smin;
  for (std::size_t k = 0; k < maxEdge.size(); ++k)
  {
    out.maximumEdgeLength = std::max(out.maximumEdgeLength, maxEdge[k]);
    smin = std::min(smin, sMin[k]);
    smax = std::max(smax, sMax[k]);
  }
  if (smin <= smax)
  {
    out.scalarRange[0] = smin;
    out.scalarRange[1] = smax;
  }
  return CountInvalidCells(out, nonFinite, flat, valid);
}

std::vector<std::array<double, 2>> ZeroExtinctionIntervals(const TransferFunction& tf)
{
  std::vector<std::array<double, 2>> out;
  if (!tf.IsValid())
  {
    return out;
  }
  const double inf = std::numeric_limits<double>::infinity();
  auto add = [&out](double a, double b) {
    if (!out.empty() && out.back()[1] >= a)
    {
      out.back()[1] = std::max(out.back()[1], b);
    }
    else
    {
      out.push_back({ { a, b } });
    }
  };
  const std::size_t n = tf.NumberOfPieces();
  for (std::size_t k = 0; k < n; ++k)
  {
    const TransferFunction::Piece& p = tf.GetPiece(k);
    const double a = (k == 0) ? -inf : p.low;
    const double b = (k + 1 == n) ? inf : p.high;
    if (p.extinctionLow == 0.0 && p.extinctionHigh == 0.0)
    {
      add(a, b);
    }
    else if (k > 0 && p.extinctionLow == 0.0)
    {
      add(a, a); // touches zero at its lower end
    }
    else if (k + 1 < n && p.extinctionHigh == 0.0)
    {
      add(b, b);
    }
  }
  return out;
}

Status BuildVertexGradientFields(const TetMesh& mesh, const ProjectedTetrahedraGeometry& geometry,
  const std::vector<glm::dvec3>& vertexGradients, std::vector<float>& out)
{
  const Index cells = mesh.NumberOfCells();
  out.clear();
  if (Index(vertexGradients.size()) != mesh.NumberOfPoints())
  {
    return Status::Error("vertex gradients: " + std::to_string(vertexGradients.size()) + " for " +
      std::to_string(mesh.NumberOfPoints()) + " points");
  }
  if (Index(geometry.valid.size()) != cells || Index(geometry.functions.size()) != 8 * cells)
  {
    return Status::Error("vertex gradients: the geometry is not the mesh's");
  }
  out.assign(std::size_t(12 * cells), 0.0f);
  ParallelFor(cells, [&](std::int64_t b, std::int64_t e) {
    for (Index t = b; t < e; ++t)
    {
      float* o = out.data() + 12 * t;
      glm::dvec3 g[4], x[4];
      bool ok = geometry.valid[std::size_t(t)] != 0;
      for (int k = 0; k < 4 && ok; ++k)
      {
        g[k] = vertexGradients[std::size_t(mesh.Tets().Vertex(t, k))];
        x[k] = mesh.CellPoint(t, k) - geometry.origin;
        ok = Finite(g[k]);
      }
      glm::dmat3 a(0.0);
      glm::dvec3 c(0.0);
      if (ok)
      {
        // A (x_k - x_0) = g_k - g_0 for k = 1..3: A = D E^-1 (columns: edges / differences)
        const glm::dmat3 edges(x[1] - x[0], x[2] - x[0], x[3] - x[0]);
        const glm::dmat3 diffs(g[1] - g[0], g[2] - g[0], g[3] - g[0]);
        a = diffs * glm::inverse(edges);
        c = g[0] - a * x[0];
        for (int r = 0; r < 3 && ok; ++r)
        {
          ok = Finite(glm::dvec3(a[0][r], a[1][r], a[2][r])) && std::isfinite(c[r]);
        }
      }
      if (!ok)
      {
        // the cell's own gradient, constant (flat or NaN cells: zero, never drawn anyway)
        a = glm::dmat3(0.0);
        const float* f = geometry.functions.data() + 8 * t;
        c = glm::dvec3(f[0], f[1], f[2]);
        if (!Finite(c))
        {
          c = glm::dvec3(0.0);
        }
      }
      for (int r = 0; r < 3; ++r)
      {
        o[4 * r] = float(a[0][r]); // glm is column-major: a[column][row]
        o[4 * r + 1] = float(a[1][r]);
        o[4 * r + 2] = float(a[2][r]);
        o[4 * r + 3] = float(c[r]);
      }
    }
  });
  return Status::Ok();
}

Status ComputeTransparentCells(const ProjectedTetrahedraGeometry& geometry,
  const TransferFunction& tf, const std::vector<double>& isovalues, bool volume,
  std::vector<std::uint8_t>& visible, Index* culled)
{
  const Index nc = Index(geometry.valid.size());
  visible.assign(std::size_t(nc), 0);
  if (culled)
  {
    *culled = 0;
  }
  if (volume && !tf.IsValid())
  {
    return Status::Error("invalid transfer function");
  }
  std::vector<std::array<double, 2>> zero;
  if (volume)
  {
    zero = ZeroExtinctionIntervals(tf);
  }
  else
  {
    zero.push_back(
      { { -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() } });
  }
  std::vector<double> iso;
  for (double v : isovalues)
  {
    if (std::isfinite(v))
    {
      iso.push_back(v);
    }
  }
  std::sort(iso.begin(), iso.end());
  std::atomic<Index> count{ 0 };
  ParallelFor(nc, [&](std::int64_t begin, std::int64_t end) {
    Index local = 0;
    for (Index t = begin; t < end; ++t)
    {
      if (!geometry.valid[std::size_t(t)])
      {
        continue;
      }
      const double lo = geometry.functions[8 * t + 4];
      const double hi = geometry.functions[8 * t + 5];
      bool hidden = false;
      // the last interval starting at or below lo
      auto it = std::upper_bound(zero.begin(), zero.end(), lo,
        [](double x, const std::array<double, 2>& z) { return x < z[0]; });
      if (it != zero.begin())
      {
        --it;
        hidden = lo >= (*it)[0] && hi <= (*it)[1];
      }
      if (hidden && !iso.empty())
      {
        auto j = std::lower_bound(iso.begin(), iso.end(), lo);
        hidden = (j == iso.end() || *j > hi);
      }
      visible[std::size_t(t)] = hidden ? 0 : 1;
      local += hidden ? 1 : 0;
    }
    count += local;
  });
  if (culled)
  {
    *culled = count;
  }
  return Status::Ok();
}

ShirleyTuchmanDecomposition ClassifyProjectedTetrahedron(const std::array<ProjectedVertex, 4>& v)
{
  ShirleyTuchmanDecomposition out;
  // twice the signed area of the projection's hull must be positive
  double area = 0.0;
  for (int a = 0; a < 4; ++a)
  {
    for (int b = a + 1; b < 4; ++b)
    {
      for (int c = b + 1; c < 4; ++c)
      {
        area =
          std::max(area, std::abs(Cross2(v[b].screen - v[a].screen, v[c].screen - v[a].screen)));
      }
    }
  }
  if (!(area > 0.0))
  {
    return out;
  }
  auto setThick = [&out](const glm::dvec3& p, double dp, double sp, const glm::dvec3& q, double dq,
                    double sq) {
    out.thickLength = glm::length(q - p);
    if (dp <= dq)
    {
      out.thickFront = sp;
      out.thickBack = sq;
      out.thickDepth = dp;
    }
    else
    {
      out.thickFront = sq;
      out.thickBack = sp;
      out.thickDepth = dq;
    }
  };
  // class 1: vertex k inside (or on) the triangle of the other three
  for (int k = 0; k < 4; ++k)
  {
    const int a = (k + 1) % 4, b = (k + 2) % 4, c = (k + 3) % 4;
    const glm::dvec2 pa = v[a].screen, pb = v[b].screen, pc = v[c].screen, p = v[k].screen;
    const double full = Cross2(pb - pa, pc - pa);
    if (full == 0.0)
    {
      continue;
    }
    const double wa = Cross2(pb - p, pc - p) / full;
    const double wb = Cross2(pc - p, pa - p) / full;
    const double wc = 1.0 - wa - wb;
    if (wa >= 0.0 && wb >= 0.0 && wc >= 0.0)
    {
      out.profileClass = 1;
      out.thickScreen = p;
      const glm::dvec3 q = wa * v[a].world + wb * v[b].world + wc * v[c].world;
      const double dq = wa * v[a].depth + wb * v[b].depth + wc * v[c].depth;
      const double sq = wa * v[a].scalar + wb * v[b].scalar + wc * v[c].scalar;
      setThick(v[k].world, v[k].depth, v[k].scalar, q, dq, sq);
      out.silhouette = { { a, b, c, a } };
      out.silhouetteSize = 3;
      return out;
    }
  }
  // class 2: one pair of opposite edges crosses
  static const int pairs[3][4] = { { 0, 1, 2, 3 }, { 0, 2, 1, 3 }, { 0, 3, 1, 2 } };
  for (const auto& pr : pairs)
  {
    const int A = pr[0], B = pr[1], C = pr[2], D = pr[3];
    const glm::dvec2 r = v[B].screen - v[A].screen, s = v[D].screen - v[C].screen;
    const double den = Cross2(r, s);
    if (den == 0.0)
    {
      continue;
    }
    const glm::dvec2 ac = v[C].screen - v[A].screen;
    const double ta = Cross2(ac, s) / den;
    const double tc = Cross2(ac, r) / den;
    if (ta >= 0.0 && ta <= 1.0 && tc >= 0.0 && tc <= 1.0)
    {
      out.profileClass = 2;
      out.thickScreen = v[A].screen + ta * r;
      const glm::dvec3 p = v[A].world + ta * (v[B].world - v[A].world);
      const glm::dvec3 q = v[C].world + tc * (v[D].world - v[C].world);
      setThick(p, v[A].depth + ta * (v[B].depth - v[A].depth),
        v[A].scalar + ta * (v[B].scalar - v[A].scalar), q,
        v[C].depth + tc * (v[D].depth - v[C].depth),
        v[C].scalar + tc * (v[D].scalar - v[C].scalar));
      out.silhouette = { { A, C, B, D } };
      out.silhouetteSize = 4;
      return out;
    }
  }
  return out;
}

} // namespace gum
