// SPDX-License-Identifier: BSD-3-Clause
#include "gum/OcclusionConstraints.h"

#include "gum/CompilerHints.h"
#include "gum/Parallel.h"
#include "gum/VisibilityPredicates.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace gum
{
namespace
{
struct Vec2
{
  double x, y;
};

/// One boundary face projected onto the screen (camera coordinates: x right, y up, z forward).
/// A boundary face on the screen: 128 bytes (was 288 with its world and camera-space triangle
/// and plane, which are recomputed from the mesh where needed: issue 14, ~220 B per occlusion
/// constraint for 10^6 separate particle tets).
struct ScreenFace
{
  std::uint32_t cell = 0;
  std::int8_t face = 0;    ///< the cell's local face: its points are mesh.FacePoint(cell, face, k)
  std::int8_t eyeSide = 0; ///< exact side of the eye: gum::Orient3D(w0, w1, w2, eye) sign
  bool front = false;
  std::int8_t count = 0; ///< vertices of the projected (clipped) polygon, 3 or 4; 0 = not on screen
  Vec2 p[4];
  double minX = 0, minY = 0, maxX = 0, maxY = 0;
  double area = 0;
  double zMin = 0, zMax = 0; ///< the range of the triangle's camera-space depths
};

/// The face's triangle in world coordinates.
inline void WorldTriangle(const TetMesh& mesh, const ScreenFace& f, glm::dvec3 w[3])
{
  for (int k = 0; k < 3; ++k)
  {
    w[k] = mesh.Point(mesh.FacePoint(f.cell, f.face, k));
  }
}

/**
 * Exact depth order of faces p and q whose projections overlap, from the sides of one face's
 * vertices against the other's plane: +1 when all of q's vertices lie on p's eye side (or on
 * its plane), so q is in front of p inside the overlap; -1 when they all lie on the far side;
 * 0 when q straddles p's plane or lies in it.
 */
int SideOrder(const glm::dvec3 pw[3], int pEyeSide, const glm::dvec3 qw[3], std::int64_t& fallbacks)
{
  bool eyeSide = false, farSide = false;
  for (int k = 0; k < 3; ++k)
  {
    const int s = visibility::Orient3DFiltered(pw[0], pw[1], pw[2], qw[k], fallbacks);
    eyeSide = eyeSide || s == pEyeSide;
    farSide = farSide || s == -pEyeSide;
  }
  return eyeSide == farSide ? 0 : (eyeSide ? 1 : -1);
}

inline double Cross(const Vec2& o, const Vec2& a, const Vec2& b)
{
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double SignedArea(const Vec2* p, int n)
{
  double s = 0.0;
  for (int i = 0; i < n; ++i)
  {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % n];
    s += a.x * b.y - a.y * b.x;
  }
  return 0.5 * s;
}

/// Sutherland-Hodgman: the part of convex polygon `subject` inside convex CCW polygon `clip`.
int ClipConvex(const Vec2* subject, int ns, const Vec2* clip, int nc, Vec2* out)
{
  Vec2 bufferA[16], bufferB[16];
  Vec2* input = bufferA;
  Vec2* output = bufferB;
  int n = ns;
  std::copy(subject, subject + ns, input);
  for (int e = 0; e < nc && n > 0; ++e)
  {
    const Vec2& c0 = clip[e];
    const Vec2& c1 = clip[(e + 1) % nc];
    int m = 0;
    for (int i = 0; i < n; ++i)
    {
      const Vec2& p = input[i];
      const Vec2& q = input[(i + 1) % n];
      const double sp = Cross(c0, c1, p);
      const double sq = Cross(c0, c1, q);
      if (sp >= 0.0)
      {
        output[m++] = p;
      }
      if ((sp >= 0.0) != (sq >= 0.0) && m < 15)
      {
        const double t = sp / (sp - sq);
        output[m++] = { p.x + t * (q.x - p.x), p.y + t * (q.y - p.y) };
      }
      if (m >= 15)
      {
        break;
      }
    }
    std::swap(input, output);
    n = m;
  }
  std::copy(input, input + n, out);
  return n;
}

Vec2 Centroid(const Vec2* p, int n, double area)
{
  double cx = 0.0, cy = 0.0;
  for (int i = 0; i < n; ++i)
  {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % n];
    const double w = a.x * b.y - b.x * a.y;
    cx += (a.x + b.x) * w;
    cy += (a.y + b.y) * w;
  }
  return { cx / (6.0 * area), cy / (6.0 * area) };
}

/// Depth of the plane through q0 with normal n (camera coordinates) on the ray through screen
/// point s; false when the ray is parallel.
bool Depth(const glm::dvec3& q0, const glm::dvec3& n, const Vec2& s, bool parallel, double& z)
{
  const double d = glm::dot(n, q0);
  if (parallel)
  {
    if (n.z == 0.0)
    {
      return false;
    }
    z = (d - n.x * s.x - n.y * s.y) / n.z;
    return std::isfinite(z);
  }
  const double denominator = n.x * s.x + n.y * s.y + n.z;
  if (denominator == 0.0)
  {
    return false;
  }
  z = d / denominator;
  return std::isfinite(z);
}

struct Grid
{
  double x0 = 0, y0 = 0, cellX = 1, cellY = 1;
  int nx = 1, ny = 1;
  int BinX(double x) const
  {
    const double v = std::floor((x - this->x0) / this->cellX);
    return v < 0 ? 0 : (v >= this->nx ? this->nx - 1 : int(v));
  }
  int BinY(double y) const
  {
    const double v = std::floor((y - this->y0) / this->cellY);
    return v < 0 ? 0 : (v >= this->ny ? this->ny - 1 : int(v));
  }
};

constexpr int MaximumGrid = 1024;
constexpr Index MaximumBinsPerFace = 1024;
/// overlaps below this fraction of the smaller face's projected area count as touching
constexpr double RelativeAreaTolerance = 1e-10;
/// depths closer than this fraction of their magnitude count as equal (touching faces)
constexpr double RelativeDepthTolerance = 1e-12;
/// The camera frame of the screen projection: x right, y up, z forward (camera coordinates).
struct CameraFrame
{
  glm::dvec3 forward{ 0.0 };
  glm::dvec3 right{ 0.0 };
  glm::dvec3 up{ 0.0 };
  glm::dvec3 origin{ 0.0 };
  bool ortho = false;

  explicit CameraFrame(const Camera& camera)
  {
    this->forward = visibility::UnitDirection(camera.position, camera.focalPoint);
    glm::dvec3 r = glm::cross(this->forward, camera.viewUp);
    if (!(glm::length(r) > 1e-12))
    {
      const glm::dvec3 axis =
        std::fabs(this->forward.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
      r = glm::cross(this->forward, axis);
    }
    this->right = glm::normalize(r);
    this->up = glm::cross(this->right, this->forward);
    this->origin = camera.position;
    this->ortho = camera.parallel;
  }
  glm::dvec3 ToCamera(const glm::dvec3& p) const
  {
    const glm::dvec3 d = p - this->origin;
    return glm::dvec3(glm::dot(d, this->right), glm::dot(d, this->up), glm::dot(d, this->forward));
  }
};

/// Step 1a: the largest camera depth of the vertices of the boundary faces that face the
/// viewer or away from it (faceSides +2 / -2): the scale of the near plane and depth margins.
double BoundaryDepthScale(
  const TetMesh& mesh, const std::vector<std::int8_t>& faceSides, const CameraFrame& frame)
{
  double depthScale = 0.0;
  for (const FaceRef& b : mesh.BoundaryFaces())
  {
    const std::int8_t side = faceSides[4 * b.cell + b.face];
    if (side == 2 || side == -2)
    {
      for (int k = 0; k < 3; ++k)
      {
        const glm::dvec3 q = frame.ToCamera(mesh.Point(mesh.FacePoint(b.cell, b.face, k)));
        depthScale = std::max(depthScale, std::fabs(q.z));
      }
    }
  }
  return depthScale;
}

void ProjectFace(ScreenFace& f, const double z[3], bool ortho, double zNear);

/**
 * Step 1b: those faces with their exact eye side, projected (ProjectFace); faces seen exactly
 * edge-on or projecting to less than a triangle are dropped (no ray crosses them).
 */
void CollectBoundaryFaces(const TetMesh& mesh, const std::vector<std::int8_t>& faceSides,
  const CameraFrame& frame, double zNear, std::vector<ScreenFace>& faces,
  OcclusionStatistics& statistics)
{
  for (const FaceRef& b : mesh.BoundaryFaces())
  {
    const std::int8_t side = faceSides[4 * b.cell + b.face];
    if (side != 2 && side != -2)
    {
      continue;
    }
    ScreenFace f;
    f.cell = std::uint32_t(b.cell);
    f.face = std::int8_t(b.face);
    f.front = side == 2;
    glm::dvec3 w[3], q[3];
    WorldTriangle(mesh, f, w);
    for (int k = 0; k < 3; ++k)
    {
      q[k] = frame.ToCamera(w[k]);
    }
    std::int64_t unused = 0;
    f.eyeSide = std::int8_t(frame.ortho
        ? -visibility::OrientDirectionFiltered(w[0], w[1], w[2], frame.forward, unused)
        : visibility::Orient3DFiltered(w[0], w[1], w[2], frame.origin, unused));
    if (f.eyeSide == 0)
    {
      continue; // seen exactly edge-on: no ray crosses it
    }
    // the camera-space triangle: (x, y) in p, depths in z, projected here
    const double z[3] = { q[0].z, q[1].z, q[2].z };
    for (int k = 0; k < 3; ++k)
    {
      f.p[k] = { q[k].x, q[k].y };
    }
    f.zMin = std::min({ z[0], z[1], z[2] });
    f.zMax = std::max({ z[0], z[1], z[2] });
    statistics.frontFaces += f.front;
    statistics.backFaces += !f.front;
    ProjectFace(f, z, frame.ortho, zNear);
    if (f.count > 0)
    {
      faces.push_back(f);
    }
  }
}

/**
 * Step 1c: projects one face onto the screen (perspective: clipped to z >= zNear, then divided
 * by depth), counter-clockwise, with its area and bounding box; f.count = 0 when it projects
 * to less than a triangle or to a segment (no ray crosses it).
 */
void ProjectFace(ScreenFace& f, const double z[3], bool ortho, double zNear)
{
  Vec2 polygon[4];
  int count = 0;
  if (ortho)
  {
    for (int k = 0; k < 3; ++k)
    {
      polygon[count++] = f.p[k];
    }
  }
  else
  {
    // clip the triangle to z >= zNear, then divide by depth
    for (int k = 0; k < 3; ++k)
    {
      const int l = (k + 1) % 3;
      const bool inK = z[k] >= zNear;
      const bool inL = z[l] >= zNear;
      if (inK)
      {
        polygon[count++] = { f.p[k].x / z[k], f.p[k].y / z[k] };
      }
      if (inK != inL)
      {
        const double t = (zNear - z[k]) / (z[l] - z[k]);
        const double x = f.p[k].x + t * (f.p[l].x - f.p[k].x);
        const double y = f.p[k].y + t * (f.p[l].y - f.p[k].y);
        polygon[count++] = { x / zNear, y / zNear };
      }
    }
  }
  f.count = 0;
  if (count < 3)
  {
    return;
  }
  double area = SignedArea(polygon, count);
  if (!(std::fabs(area) > 0.0) || !std::isfinite(area))
  {
    return; // projects to a segment: no ray crosses it
  }
  if (area < 0.0)
  {
    std::reverse(polygon, polygon + count);
    area = -area;
  }
  f.count = std::int8_t(count);
  f.area = area;
  std::copy(polygon, polygon + count, f.p);
  f.minX = f.maxX = polygon[0].x;
  f.minY = f.maxY = polygon[0].y;
  for (int k = 1; k < count; ++k)
  {
    f.minX = std::min(f.minX, polygon[k].x);
    f.maxX = std::max(f.maxX, polygon[k].x);
    f.minY = std::min(f.minY, polygon[k].y);
    f.maxY = std::max(f.maxY, polygon[k].y);
  }
}

/// perspective: screen coordinates beyond ~89.94 degrees are clamped
constexpr double ScreenLimit = 1e3;

/// Step 2a: a screen grid over the faces' bounding boxes (at least two faces).
Grid MakeGrid(const std::vector<ScreenFace>& faces, bool ortho)
{
  const Index nf = Index(faces.size());
  Grid grid;
  double x0 = faces[0].minX, x1 = faces[0].maxX, y0 = faces[0].minY, y1 = faces[0].maxY;
  for (const ScreenFace& f : faces)
  {
    x0 = std::min(x0, f.minX);
    x1 = std::max(x1, f.maxX);
    y0 = std::min(y0, f.minY);
    y1 = std::max(y1, f.maxY);
  }
  if (!ortho)
  {
    x0 = std::max(x0, -ScreenLimit);
    y0 = std::max(y0, -ScreenLimit);
    x1 = std::min(x1, ScreenLimit);
    y1 = std::min(y1, ScreenLimit);
  }
  const double width = std::max(x1 - x0, 1e-300);
  const double height = std::max(y1 - y0, 1e-300);
  // bins about the size of a typical face (the median of the boxes' larger sides), so that a
  // face covers a few bins and a bin holds about as many faces as the boundary's depth
  // complexity
  std::vector<double> extent(static_cast<std::size_t>(nf));
  for (Index i = 0; i < nf; ++i)
  {
    extent[i] = std::max(faces[i].maxX - faces[i].minX, faces[i].maxY - faces[i].minY);
  }
  std::nth_element(extent.begin(), extent.begin() + nf / 2, extent.end());
  const double side = std::max(extent[nf / 2], std::sqrt(width * height) / MaximumGrid);
  grid.nx = int(std::clamp(std::ceil(width / side), 1.0, double(MaximumGrid)));
  grid.ny = int(std::clamp(std::ceil(height / side), 1.0, double(MaximumGrid)));
  grid.x0 = x0;
  grid.y0 = y0;
  grid.cellX = width / grid.nx;
  grid.cellY = height / grid.ny;
  return grid;
}

/// The faces in the bins of the grid: per bin its back-facing faces, then its front-facing
/// ones (backCount of them are back); faces covering more than MaximumBinsPerFace bins are
/// "big" and tested against every other face instead.
struct ScreenBins
{
  Grid grid;
  Index bins = 0;
  std::vector<Index> offsets;
  std::vector<Index> backCount;
  std::vector<std::uint32_t> binFaces;
  std::vector<std::uint8_t> big;
  std::vector<std::uint32_t> bigFaces;
};

/// Step 2b: sorts the faces into the grid's bins.
void BinFaces(const std::vector<ScreenFace>& faces, ScreenBins& s)
{
  const Index nf = Index(faces.size());
  const Grid& grid = s.grid;
  const Index bins = s.bins = Index(grid.nx) * grid.ny;
  s.big.assign(std::size_t(nf), 0);
  s.offsets.assign(std::size_t(bins + 1), 0);
  s.backCount.assign(std::size_t(bins), 0);
  for (Index i = 0; i < nf; ++i)
  {
    const ScreenFace& f = faces[i];
    const int bx0 = grid.BinX(f.minX), bx1 = grid.BinX(f.maxX);
    const int by0 = grid.BinY(f.minY), by1 = grid.BinY(f.maxY);
    if (Index(bx1 - bx0 + 1) * (by1 - by0 + 1) > MaximumBinsPerFace)
    {
      s.big[i] = 1;
      continue;
    }
    for (int by = by0; by <= by1; ++by)
    {
      for (int bx = bx0; bx <= bx1; ++bx)
      {
        const Index b = Index(by) * grid.nx + bx;
        ++s.offsets[b + 1];
        s.backCount[b] += !f.front;
      }
    }
  }
  for (Index b = 0; b < bins; ++b)
  {
    s.offsets[b + 1] += s.offsets[b];
  }
  s.binFaces.assign(std::size_t(s.offsets[bins]), 0);
  std::vector<Index> backCursor(s.offsets.begin(), s.offsets.end() - 1);
  std::vector<Index> frontCursor(static_cast<std::size_t>(bins));
  for (Index b = 0; b < bins; ++b)
  {
    frontCursor[b] = s.offsets[b] + s.backCount[b];
  }
  for (Index i = 0; i < nf; ++i)
  {
    if (s.big[i])
    {
      continue;
    }
    const ScreenFace& f = faces[i];
    const int bx0 = grid.BinX(f.minX), bx1 = grid.BinX(f.maxX);
    const int by0 = grid.BinY(f.minY), by1 = grid.BinY(f.maxY);
    for (int by = by0; by <= by1; ++by)
    {
      for (int bx = bx0; bx <= bx1; ++bx)
      {
        const Index b = Index(by) * grid.nx + bx;
        s.binFaces[f.front ? frontCursor[b]++ : backCursor[b]++] = std::uint32_t(i);
      }
    }
  }
  s.bigFaces.clear();
  for (Index i = 0; i < nf; ++i)
  {
    if (s.big[i])
    {
      s.bigFaces.push_back(std::uint32_t(i));
    }
  }
}

inline bool OverlapBoxes(const ScreenFace& f, const ScreenFace& g)
{
  return f.minX <= g.maxX && g.minX <= f.maxX && f.minY <= g.maxY && g.minY <= f.maxY;
}

/**
 * Step 3, one candidate pair: tests faces i and j; appends an edge when they overlap at
 * different depths and the back-facing face is nearer; counts the clipped pairs and the ties.
 */
GUM_ALWAYS_INLINE inline void TestPair(const TetMesh& mesh, const CameraFrame& frame,
  const std::vector<ScreenFace>& faces, double depthMargin, std::uint32_t i, std::uint32_t j,
  std::vector<OcclusionEdge>& out, Index& pairs, Index& ties)
{
  const bool ortho = frame.ortho;
  const ScreenFace& f = faces[i];
  const ScreenFace& g = faces[j];
  if (f.front == g.front || f.cell == g.cell)
  {
    return;
  }
  // exact order first (cheap): one face entirely on one side of the other's plane decides.
  // Only "the back-facing face is nearer" is kept: that is a ray leaving one cell through a
  // gap and entering the other; the opposite relation follows along the ray from the
  // consecutive ones, so it is not needed (and not tested further)
  const ScreenFace& back = f.front ? g : f;
  const ScreenFace& front = f.front ? f : g;
  if (back.zMin > front.zMax + depthMargin)
  {
    return; // the front-facing face is nearer everywhere (camera depth along the view axis)
  }
  std::int64_t fallbacks = 0;
  glm::dvec3 wBack[3], wFront[3];
  WorldTriangle(mesh, back, wBack);
  WorldTriangle(mesh, front, wFront);
  // +1: the front-facing face is nearer
  int order = SideOrder(wBack, back.eyeSide, wFront, fallbacks);
  if (order == 0)
  {
    order = -SideOrder(wFront, front.eyeSide, wBack, fallbacks);
  }
  if (order > 0)
  {
    return;
  }
  ++pairs;
  Vec2 overlap[16];
  const int m = ClipConvex(f.p, f.count, g.p, g.count, overlap);
  if (m < 3)
  {
    return;
  }
  const double area = SignedArea(overlap, m);
  if (!(area > RelativeAreaTolerance * std::min(f.area, g.area)))
  {
    return;
  }
  if (order == 0)
  {
    // the faces straddle each other's planes (or are coplanar): compare the depths of both
    // planes on the ray through the overlap's centroid
    const Vec2 c = Centroid(overlap, m, area);
    // the planes in camera coordinates (recomputed: not stored per face)
    glm::dvec3 qBack[3], qFront[3];
    for (int k = 0; k < 3; ++k)
    {
      qBack[k] = frame.ToCamera(wBack[k]);
      qFront[k] = frame.ToCamera(wFront[k]);
    }
    const glm::dvec3 nBack = glm::cross(qBack[1] - qBack[0], qBack[2] - qBack[0]);
    const glm::dvec3 nFront = glm::cross(qFront[1] - qFront[0], qFront[2] - qFront[0]);
    double zBack, zFront;
    if (!Depth(qBack[0], nBack, c, ortho, zBack) || !Depth(qFront[0], nFront, c, ortho, zFront) ||
      std::fabs(zBack - zFront) <= RelativeDepthTolerance * (std::fabs(zBack) + std::fabs(zFront)))
    {
      ++ties;
      return;
    }
    if (zFront < zBack)
    {
      return;
    }
  }
  out.push_back({ back.cell, front.cell });
}

/**
 * Step 3: tests the candidate pairs, each once: in the bins (in the bin of the lower-left
 * corner of the two boxes' intersection; in parallel when asked), then the big faces against
 * every other face. Appends the edges unsorted; returns the pair and tie counts.
 */
void TestCandidatePairs(const TetMesh& mesh, const CameraFrame& frame,
  const std::vector<ScreenFace>& faces, const ScreenBins& s, double depthMargin, bool parallel,
  std::vector<OcclusionEdge>& edges, Index& totalPairs, Index& totalTies)
{
  const Index nf = Index(faces.size());
  const Grid& grid = s.grid;
  std::mutex merge;
  ParallelFor(
    s.bins,
    [&](Index begin, Index end) {
      std::vector<OcclusionEdge> local;
      Index pairs = 0, ties = 0;
      for (Index b = begin; b < end; ++b)
      {
        const int bx = int(b % grid.nx), by = int(b / grid.nx);
        const Index split = s.offsets[b] + s.backCount[b];
        for (Index u = s.offsets[b]; u < split; ++u)
        {
          const ScreenFace& f = faces[s.binFaces[u]];
          for (Index v = split; v < s.offsets[b + 1]; ++v)
          {
            const ScreenFace& g = faces[s.binFaces[v]];
            if (f.cell == g.cell || !OverlapBoxes(f, g))
            {
              continue;
            }
            // each pair once: in the bin of the lower-left corner of the boxes' intersection
            if (grid.BinX(std::max(f.minX, g.minX)) != bx ||
              grid.BinY(std::max(f.minY, g.minY)) != by)
            {
              continue;
            }
            TestPair(
              mesh, frame, faces, depthMargin, s.binFaces[u], s.binFaces[v], local, pairs, ties);
          }
        }
      }
      std::lock_guard<std::mutex> lock(merge);
      edges.insert(edges.end(), local.begin(), local.end());
      totalPairs += pairs;
      totalTies += ties;
    },
    parallel ? 64 : s.bins + 1);
  // big faces against everything else
  std::vector<OcclusionEdge> local;
  Index pairs = 0, ties = 0;
  for (std::uint32_t i : s.bigFaces)
  {
    for (Index j = 0; j < nf; ++j)
    {
      if (s.big[j] && std::uint32_t(j) <= i)
      {
        continue; // big-big pairs once
      }
      if (OverlapBoxes(faces[i], faces[j]))
      {
        TestPair(mesh, frame, faces, depthMargin, i, std::uint32_t(j), local, pairs, ties);
      }
    }
  }
  edges.insert(edges.end(), local.begin(), local.end());
  totalPairs += pairs;
  totalTies += ties;
}
} // namespace

Status ComputeOcclusionConstraints(const TetMesh& mesh, const Camera& camera,
  const std::vector<std::int8_t>& faceSides, bool parallel, std::vector<OcclusionEdge>& edges,
  OcclusionStatistics& statistics)
{
  edges.clear();
  statistics = OcclusionStatistics();
  const Index n = mesh.NumberOfCells();
  if (Index(faceSides.size()) != 4 * n)
  {
    return Status::Error("occlusion constraints need one side per cell face");
  }
  if (!mesh.HasAdjacency())
  {
    return Status::Error("occlusion constraints need the mesh's adjacency");
  }
  const CameraFrame frame(camera);

  // 1. project the boundary faces that face the viewer or away from it
  const double depthScale = BoundaryDepthScale(mesh, faceSides, frame);
  const double zNear = 1e-7 * depthScale;
  const double depthMargin = 1e-9 * depthScale; // far above the rounding of the depths
  std::vector<ScreenFace> faces;
  CollectBoundaryFaces(mesh, faceSides, frame, zNear, faces, statistics);
  if (Index(faces.size()) < 2)
  {
    return Status::Ok();
  }

  // 2. a screen grid over the faces' bounding boxes
  ScreenBins bins;
  bins.grid = MakeGrid(faces, frame.ortho);
  BinFaces(faces, bins);

  // 3. test the candidate pairs
  Index totalPairs = 0, totalTies = 0;
  TestCandidatePairs(mesh, frame, faces, bins, depthMargin, parallel, edges, totalPairs, totalTies);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  statistics.pairs = totalPairs;
  statistics.ties = totalTies;
  statistics.edges = Index(edges.size());
  return Status::Ok();
}

} // namespace gum
