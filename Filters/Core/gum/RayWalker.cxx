// SPDX-License-Identifier: BSD-3-Clause
#include "gum/RayWalker.h"

#include "gum/Predicates.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace gum
{

namespace
{
constexpr int LeafSize = 4;

int SignOf(double v)
{
  return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0);
}

bool IsFinite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Local edges of a tet as (j, k), j < k, and the slot of each ordered pair.
constexpr int EdgeSlot[4][4] = { { -1, 0, 1, 2 }, { 0, -1, 3, 4 }, { 1, 3, -1, 5 },
  { 2, 4, 5, -1 } };

/// Every face without a neighbour: boundary faces and the copies of non-manifold faces.
void CollectOpenFaces(const TetMesh& mesh, std::vector<FaceRef>& faces)
{
  const Index n = mesh.NumberOfCells();
  for (Index t = 0; t < n; ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (mesh.Neighbor(t, i) == TetMesh::NoNeighbor)
      {
        faces.push_back({ t, i });
      }
    }
  }
}

/// Bounds of the whole mesh; both zero for a mesh without points.
void MeshBounds(const TetMesh& mesh, glm::dvec3& boundsLo, glm::dvec3& boundsHi)
{
  boundsLo = glm::dvec3(std::numeric_limits<double>::max());
  boundsHi = glm::dvec3(-std::numeric_limits<double>::max());
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    boundsLo = glm::min(boundsLo, mesh.Point(p));
    boundsHi = glm::max(boundsHi, mesh.Point(p));
  }
  if (mesh.NumberOfPoints() == 0)
  {
    boundsLo = boundsHi = glm::dvec3(0.0);
  }
}

/// Warnings for inverted and flat cells.
void WarnAboutOrientations(const std::vector<std::int8_t>& orientation, Status& status)
{
  Index inverted = 0, flat = 0;
  for (std::int8_t o : orientation)
  {
    inverted += o < 0;
    flat += o == 0;
  }
  if (inverted > 0)
  {
    status.AddWarning(std::to_string(inverted) + " inverted cells");
  }
  if (flat > 0)
  {
    status.AddWarning(std::to_string(flat) + " flat (degenerate) cells");
  }
}

/**
 * BVH over `faces`: median split along the longest axis of the centroids' bounds, leaves of
 * LeafSize. Fills `nodes` (NodeT is RayWalker's private node type) and returns the leaf order
 * of the faces.
 */
template <class NodeT>
std::vector<std::int32_t> BuildFaceBvh(
  const TetMesh& mesh, const std::vector<FaceRef>& faces, std::vector<NodeT>& nodes)
{
  const std::size_t m = faces.size();
  std::vector<glm::dvec3> lo(m), hi(m), centre(m);
  for (std::size_t k = 0; k < m; ++k)
  {
    const FaceRef f = faces[k];
    glm::dvec3 a = mesh.Point(mesh.FacePoint(f.cell, f.face, 0));
    glm::dvec3 b = mesh.Point(mesh.FacePoint(f.cell, f.face, 1));
    glm::dvec3 c = mesh.Point(mesh.FacePoint(f.cell, f.face, 2));
    lo[k] = glm::min(a, glm::min(b, c));
    hi[k] = glm::max(a, glm::max(b, c));
    centre[k] = 0.5 * (lo[k] + hi[k]);
  }
  std::vector<std::int32_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  struct Task
  {
    std::int32_t begin, end, node;
  };
  if (m > 0)
  {
    nodes.reserve(2 * (m / LeafSize + 1));
    std::vector<Task> stack;
    nodes.push_back({});
    stack.push_back({ 0, std::int32_t(m), 0 });
    while (!stack.empty())
    {
      const Task task = stack.back();
      stack.pop_back();
      NodeT node;
      node.lo = glm::dvec3(std::numeric_limits<double>::max());
      node.hi = glm::dvec3(-std::numeric_limits<double>::max());
      glm::dvec3 clo = node.lo, chi = node.hi;
      for (std::int32_t k = task.begin; k < task.end; ++k)
      {
        node.lo = glm::min(node.lo, lo[order[k]]);
        node.hi = glm::max(node.hi, hi[order[k]]);
        clo = glm::min(clo, centre[order[k]]);
        chi = glm::max(chi, centre[order[k]]);
      }
      if (task.end - task.begin <= LeafSize)
      {
        node.first = task.begin;
        node.count = task.end - task.begin;
        nodes[task.node] = node;
        continue;
      }
      const glm::dvec3 extent = chi - clo;
      const int axis =
        extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
      const std::int32_t mid = task.begin + (task.end - task.begin) / 2;
      std::nth_element(order.begin() + task.begin, order.begin() + mid, order.begin() + task.end,
        [&](std::int32_t x, std::int32_t y) { return centre[x][axis] < centre[y][axis]; });
      // the two children are stored next to each other: left = first, right = first + 1
      const std::int32_t left = std::int32_t(nodes.size());
      const std::int32_t right = left + 1;
      nodes.push_back({});
      nodes.push_back({});
      node.first = left;
      node.count = 0;
      nodes[task.node] = node;
      stack.push_back({ mid, task.end, right });
      stack.push_back({ task.begin, mid, left });
    }
  }
  return order;
}

} // namespace

/// Sides of the six local edges j -> k (j < k) of one cell, computed on demand; 2 = not yet.
struct RayWalker::CellSides
{
  Index ids[4];
  std::int8_t side[6];
};

/// Per-ray line data: the line through A and B = A + k d (B outside the mesh bounds).
struct RayWalker::RayContext
{
  glm::dvec3 a;
  glm::dvec3 b;
  glm::dvec3 d;
  double dd;
  double pad;
  /// Orient3D(A, B, p, q) = k d . ((p - A) x (q - p)) + e . ((p - A) x (q - p)) with
  /// B - A = k d + e (e: the rounding of B). Computing d . ((p - A) x (q - p)) in double
  /// errs by less than about 10 u |d|_1 |p - A|_1 |q - p|_1 (u = 2^-53), the rounding of B by
  /// |e|_1 / k <= 3 u |B|_inf / k times the same product: sideError (about 45 u) bounds both.
  double sideError;
};

RayWalker::RayWalker(const TetMesh& mesh) : Input(mesh), Walked(&mesh) {}

/*
 * Simulation of simplicity for the side of a line. With D(p, q, r, s) the 4x4 determinant of
 * rows (p, 1), (q, 1), (r, 1), (s, 1), Orient3D(p, q, r, s) = -D(p, q, r, s). D is linear in each
 * row, so for A' = A + dA, B' = B + dB
 *   D(A', B', p, q) = D(A, B, p, q) + D((dA, 0), B, p, q) + D(A, (dB, 0), p, q)
 *                   + D((dA, 0), (dB, 0), p, q).
 * With dA = (e, e^2, e^4), dB = (e^8, e^16, e^32) every coefficient belongs to a distinct power
 * of e. D((e_i, 0), B, p, q) is a cofactor: +-Orient2D of (B, p, q) projected along axis i;
 * D(A, (e_j, 0), p, q) likewise with A; D((e_i, 0), (e_j, 0), p, q) = sgn(i, j, k) (p_k - q_k).
 * The terms in increasing powers of e:
 *   e^1  A_x: +O2_yz(B)   e^2  A_y: -O2_xz(B)   e^4  A_z: +O2_xy(B)   e^8  B_x: -O2_yz(A)
 *   e^10 A_y B_x: -(p_z - q_z)   e^12 A_z B_x: +(p_y - q_y)   e^16 B_y: +O2_xz(A)
 *   e^17 A_x B_y: +(p_z - q_z)   e^20 A_z B_y: -(p_x - q_x)   e^32 B_z: -O2_xy(A)
 *   e^33 A_x B_z: -(p_y - q_y)   e^34 A_y B_z: +(p_x - q_x)
 * (O2 of X means Orient2D(X, p, q) in the named coordinates.) The cross terms cover every
 * coordinate difference, so the result is 0 only when p == q.
 */
int RayWalker::PerturbedSide(
  const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& p, const glm::dvec3& q)
{
  const int exact = Orient3D(a, b, p, q);
  if (exact != 0)
  {
    return exact;
  }
  int d = Orient2D(b.y, b.z, p.y, p.z, q.y, q.z);
  if (d == 0)
  {
    d = -Orient2D(b.x, b.z, p.x, p.z, q.x, q.z);
  }
  if (d == 0)
  {
    d = Orient2D(b.x, b.y, p.x, p.y, q.x, q.y);
  }
  if (d == 0)
  {
    d = -Orient2D(a.y, a.z, p.y, p.z, q.y, q.z);
  }
  if (d == 0)
  {
    d = -SignOf(p.z - q.z);
  }
  if (d == 0)
  {
    d = SignOf(p.y - q.y);
  }
  if (d == 0)
  {
    d = Orient2D(a.x, a.z, p.x, p.z, q.x, q.z);
  }
  if (d == 0)
  {
    d = SignOf(p.z - q.z);
  }
  if (d == 0)
  {
    d = -SignOf(p.x - q.x);
  }
  if (d == 0)
  {
    d = -Orient2D(a.x, a.y, p.x, p.y, q.x, q.y);
  }
  if (d == 0)
  {
    d = -SignOf(p.y - q.y);
  }
  if (d == 0)
  {
    d = SignOf(p.x - q.x);
  }
  return -d; // Orient3D = -D
}

int RayWalker::EdgeSide(const RayContext& ray, Index p, Index q) const
{
  if (p == q)
  {
    return 0;
  }
  const Index lo = std::min(p, q);
  const Index hi = std::max(p, q);
  const glm::dvec3 pl = this->Walked->Point(lo);
  const glm::dvec3 ph = this->Walked->Point(hi);
  // floating-point filter: v has the sign of Orient3D(A, B, pl, ph) whenever |v| exceeds the
  // bound on its rounding error and on the rounding of B (see RayContext::sideError)
  const glm::dvec3 pa = pl - ray.a;
  const glm::dvec3 qp = ph - pl;
  const double v = glm::dot(ray.d, glm::cross(pa, qp));
  const double bound = ray.sideError * (std::abs(pa.x) + std::abs(pa.y) + std::abs(pa.z)) *
    (std::abs(qp.x) + std::abs(qp.y) + std::abs(qp.z));
  int s;
  if (v > bound)
  {
    s = 1;
  }
  else if (v < -bound)
  {
    s = -1;
  }
  else
  {
    s = PerturbedSide(ray.a, ray.b, pl, ph);
  }
  return p < q ? s : -s;
}

int RayWalker::OutwardSign(Index cell, int face) const
{
  // In a positive cell the listed vertex order of faces 1 and 3 turns outwards, of faces 0 and
  // 2 inwards (the orientation of (i, i+1, i+2, i+3) mod 4 is odd for odd i).
  const int parity = (face & 1) ? 1 : -1;
  return this->Orientation[cell] < 0 ? -parity : parity;
}

int RayWalker::FaceCrossing(const RayContext& ray, Index cell, int face) const
{
  const Index v0 = this->Walked->FacePoint(cell, face, 0);
  const Index v1 = this->Walked->FacePoint(cell, face, 1);
  const Index v2 = this->Walked->FacePoint(cell, face, 2);
  const int s0 = this->EdgeSide(ray, v0, v1);
  if (s0 == 0 || this->EdgeSide(ray, v1, v2) != s0 || this->EdgeSide(ray, v2, v0) != s0)
  {
    return 0;
  }
  return s0 * this->OutwardSign(cell, face);
}

int RayWalker::LocalSide(
  const RayContext& ray, CellSides& cell, const CellSides* previous, int j, int k) const
{
  const bool flip = j > k;
  if (flip)
  {
    std::swap(j, k);
  }
  const int slot = EdgeSlot[j][k];
  if (cell.side[slot] == 2)
  {
    int side = 2;
    const Index gj = cell.ids[j], gk = cell.ids[k];
    for (int pj = 0; previous && pj < 4 && side == 2; ++pj)
    {
      for (int pk = pj + 1; pk < 4; ++pk)
      {
        const int known = previous->side[EdgeSlot[pj][pk]];
        if (known == 2)
        {
          continue;
        }
        if (previous->ids[pj] == gj && previous->ids[pk] == gk)
        {
          side = known;
          break;
        }
        if (previous->ids[pj] == gk && previous->ids[pk] == gj)
        {
          side = -known;
          break;
        }
      }
    }
    if (side == 2)
    {
      side = this->EdgeSide(ray, gj, gk);
    }
    cell.side[slot] = std::int8_t(side);
  }
  return flip ? -cell.side[slot] : cell.side[slot];
}

int RayWalker::ExitFace(
  const RayContext& ray, Index t, int in, CellSides& cell, const CellSides* previous) const
{
  for (int k = 0; k < 4; ++k)
  {
    cell.ids[k] = this->Walked->Tets().Vertex(t, k);
  }
  std::fill(cell.side, cell.side + 6, std::int8_t(2));
  for (int i = 0; i < 4; ++i)
  {
    if (i == in)
    {
      continue;
    }
    const int* f = TetMesh::FaceVertex[i];
    const int s0 = this->LocalSide(ray, cell, previous, f[0], f[1]);
    if (s0 == 0 || s0 != this->OutwardSign(t, i))
    {
      continue;
    }
    if (this->LocalSide(ray, cell, previous, f[1], f[2]) == s0 &&
      this->LocalSide(ray, cell, previous, f[2], f[0]) == s0)
    {
      return i;
    }
  }
  return -1;
}

/*
 * The point where the line crosses triangle (v0, v1, v2) has barycentric coordinates
 * proportional to the sides of the opposite edges: w0 = side(v1 -> v2), w1 = side(v2 -> v0),
 * w2 = side(v0 -> v1) (all of the same sign when the line crosses). Its ray parameter is the
 * same convex combination of the vertices' parameters, so it stays within the face's depth
 * range whatever rounding does to the weights.
 */
double RayWalker::CrossingParameter(const RayContext& ray, Index cell, int face) const
{
  glm::dvec3 v[3];
  double t[3];
  for (int j = 0; j < 3; ++j)
  {
    v[j] = this->Walked->Point(this->Walked->FacePoint(cell, face, j));
    t[j] = glm::dot(v[j] - ray.a, ray.d) / ray.dd;
  }
  double w[3];
  double sum = 0.0;
  for (int j = 0; j < 3; ++j)
  {
    const glm::dvec3& p = v[(j + 1) % 3];
    const glm::dvec3& q = v[(j + 2) % 3];
    w[j] = glm::dot(ray.d, glm::cross(p - ray.a, q - p));
  }
  // make the weights positive (the common sign), drop those rounding made negative
  const double common = (w[0] + w[1] + w[2]) < 0.0 ? -1.0 : 1.0;
  for (int j = 0; j < 3; ++j)
  {
    w[j] = std::max(0.0, common * w[j]);
    sum += w[j];
  }
  if (!(sum > 0.0) || !std::isfinite(sum))
  {
    return (t[0] + t[1] + t[2]) / 3.0;
  }
  const double tc = (w[0] * t[0] + w[1] * t[1] + w[2] * t[2]) / sum;
  return std::min(std::max(tc, std::min({ t[0], t[1], t[2] })), std::max({ t[0], t[1], t[2] }));
}

Status RayWalker::Prepare(ProgressVisitor* progress)
{
  this->Prepared = false;
  this->Orientation.clear();
  this->Faces.clear();
  this->Nodes.clear();
  const TetMesh& in = this->Input;
  Status status = in.Validate();
  if (!status.HasResult())
  {
    return status;
  }
  for (Index p = 0; p < in.NumberOfPoints(); ++p)
  {
    if (!IsFinite(in.Point(p)))
    {
      return Status::Error("point " + std::to_string(p) + " has a non-finite coordinate");
    }
  }
  ProgressReporter reporter(progress, 1, 0.0, 1.0, 1);
  if (!reporter.Tick(0))
  {
    return Status::Aborted();
  }
  this->Walked = &in;
  if (!in.HasAdjacency())
  {
    this->Own = TetMesh(in.Points(), in.Tets());
    this->Own.SetFaceMatching(in.GetFaceMatching());
    const Status adjacency = this->Own.BuildAdjacency(progress);
    if (!adjacency.HasResult())
    {
      return adjacency;
    }
    this->Walked = &this->Own;
  }
  const TetMesh& mesh = *this->Walked;
  if (mesh.NumberOfNonManifoldFaces() > 0)
  {
    status.AddWarning(std::to_string(mesh.NumberOfNonManifoldFaces()) +
      " non-manifold faces are walked as boundary faces");
  }

  this->Orientation = mesh.ComputeOrientations();
  WarnAboutOrientations(this->Orientation, status);

  // every face without a neighbour: boundary faces and the copies of non-manifold faces
  CollectOpenFaces(mesh, this->Faces);

  // bounds of the whole mesh (the far point B must lie outside them)
  MeshBounds(mesh, this->BoundsLo, this->BoundsHi);
  this->Diagonal = glm::length(this->BoundsHi - this->BoundsLo);

  const std::size_t m = this->Faces.size();
  const std::vector<std::int32_t> order = BuildFaceBvh(mesh, this->Faces, this->Nodes);
  // reorder the faces into leaf order
  std::vector<FaceRef> sorted(m);
  for (std::size_t k = 0; k < m; ++k)
  {
    sorted[k] = this->Faces[order[k]];
  }
  this->Faces.swap(sorted);
  if (!reporter.Tick(0))
  {
    return Status::Aborted();
  }
  if (progress && !progress->Progress(1.0))
  {
    return Status::Aborted();
  }
  this->Prepared = true;
  return status;
}

void RayWalker::CollectEntries(
  const RayContext& ray, double tMax, std::vector<Crossing>& entries) const
{
  entries.clear();
  if (this->Nodes.empty())
  {
    return;
  }
  const glm::dvec3 invD(1.0 / ray.d.x, 1.0 / ray.d.y, 1.0 / ray.d.z);
  // depth-first; the median split bounds the depth by log2(faces) + 1
  std::int32_t stack[256];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    // slab test of the line against the padded box, for t <= tMax
    double tNear = -std::numeric_limits<double>::infinity();
    double tFar = std::numeric_limits<double>::infinity();
    bool miss = false;
    for (int k = 0; k < 3 && !miss; ++k)
    {
      const double blo = node.lo[k] - ray.pad;
      const double bhi = node.hi[k] + ray.pad;
      if (ray.d[k] == 0.0)
      {
        miss = ray.a[k] < blo || ray.a[k] > bhi;
        continue;
      }
      double t1 = (blo - ray.a[k]) * invD[k];
      double t2 = (bhi - ray.a[k]) * invD[k];
      if (t1 > t2)
      {
        std::swap(t1, t2);
      }
      tNear = std::max(tNear, t1);
      tFar = std::min(tFar, t2);
      miss = tNear > tFar;
    }
    if (miss || tNear > tMax)
    {
      continue;
    }
    if (node.count > 0)
    {
      for (std::int32_t k = node.first; k < node.first + node.count; ++k)
      {
        const FaceRef f = this->Faces[k];
        if (this->FaceCrossing(ray, f.cell, f.face) < 0)
        {
          const double t = this->CrossingParameter(ray, f.cell, f.face);
          if (t <= tMax)
          {
            entries.push_back({ t, f.cell, f.face });
          }
        }
      }
      continue;
    }
    stack[top++] = node.first + 1;
    stack[top++] = node.first;
  }
}

void RayWalker::Walk(const glm::dvec3& origin, const glm::dvec3& direction, double tMin,
  double tMax, std::vector<RaySegment>& segments, WalkStatistics* statistics) const
{
  segments.clear();
  const double dd = glm::dot(direction, direction);
  if (!this->Prepared || this->Faces.empty() || !IsFinite(origin) || !IsFinite(direction) ||
    !(dd > 0.0) || std::isnan(tMin) || std::isnan(tMax) || !(tMax > tMin))
  {
    return;
  }
  RayContext ray;
  ray.a = origin;
  ray.d = direction;
  ray.dd = dd;
  // far point: beyond the farthest corner of the mesh bounds, seen from the origin
  const glm::dvec3 centre = 0.5 * (this->BoundsLo + this->BoundsHi);
  const double reach = 2.0 * (glm::length(origin - centre) + this->Diagonal) + 1.0;
  const double k = reach / std::sqrt(dd);
  ray.b = origin + k * direction;
  const double bInf = std::max({ std::abs(ray.b.x), std::abs(ray.b.y), std::abs(ray.b.z) });
  ray.sideError =
    5e-15 * (std::abs(direction.x) + std::abs(direction.y) + std::abs(direction.z) + bInf / k);
  const double scale = std::max({ std::abs(origin.x), std::abs(origin.y), std::abs(origin.z),
    std::abs(this->BoundsLo.x), std::abs(this->BoundsLo.y), std::abs(this->BoundsLo.z),
    std::abs(this->BoundsHi.x), std::abs(this->BoundsHi.y), std::abs(this->BoundsHi.z) });
  ray.pad = 1e-9 * this->Diagonal + 1e-12 * scale;

  thread_local std::vector<Crossing> entries;
  this->CollectEntries(ray, tMax, entries);
  std::sort(
    entries.begin(), entries.end(), [](const Crossing& x, const Crossing& y) { return x.t < y.t; });

  const TetMesh& mesh = *this->Walked;
  const Index bound = mesh.NumberOfCells() + 1;
  WalkStatistics counts;
  counts.entries = Index(entries.size());
  bool sorted = true;
  double lastOut = -std::numeric_limits<double>::infinity();
  CellSides sides[2];
  for (const Crossing& entry : entries)
  {
    if (entry.t >= tMax)
    {
      break;
    }
    Index cell = entry.cell;
    int in = entry.face;
    double tIn = entry.t;
    const std::size_t firstSegment = segments.size();
    int current = 0;
    for (Index step = 0;; ++step)
    {
      if (step >= bound)
      {
        ++counts.truncated;
        break;
      }
      ++counts.steps;
      const int out =
        this->ExitFace(ray, cell, in, sides[current], step > 0 ? &sides[1 - current] : nullptr);
      current = 1 - current;
      if (out < 0)
      {
        ++counts.stuck;
        break;
      }
      const double tOut = std::max(tIn, this->CrossingParameter(ray, cell, out));
      const double a = std::max(tIn, tMin);
      const double b = std::min(tOut, tMax);
      if (b > a)
      {
        segments.push_back({ cell, a, b });
      }
      if (tOut >= tMax)
      {
        break;
      }
      const Index next = mesh.Neighbor(cell, out);
      if (next == TetMesh::NoNeighbor)
      {
        break;
      }
      in = mesh.NeighborFace(cell, out);
      cell = next;
      tIn = tOut;
    }
    if (segments.size() > firstSegment)
    {
      sorted = sorted && segments[firstSegment].tIn >= lastOut;
      lastOut = std::max(lastOut, segments.back().tOut);
    }
  }
  if (!sorted)
  {
    std::stable_sort(segments.begin(), segments.end(),
      [](const RaySegment& x, const RaySegment& y) { return x.tIn < y.tIn; });
  }
  if (statistics)
  {
    statistics->Add(counts);
  }
}

std::size_t RayWalker::MemoryInBytes() const
{
  return this->Orientation.capacity() + this->Faces.capacity() * sizeof(FaceRef) +
    this->Nodes.capacity() * sizeof(Node) +
    (this->Walked == &this->Own ? this->Own.MemoryInBytes() : 0);
}

} // namespace gum
