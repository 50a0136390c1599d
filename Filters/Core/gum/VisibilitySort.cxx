// SPDX-License-Identifier: BSD-3-Clause
#include "gum/VisibilitySort.h"

#include "gum/MeshProperties.h"
#include "gum/OcclusionConstraints.h"
#include "gum/Parallel.h"
#include "gum/VisibilityPredicates.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

namespace gum
{

const char* SortMethodName(SortMethod method)
{
  switch (method)
  {
    case SortMethod::MpvoBfs:
      return "MPVO-BFS";
    case SortMethod::MpvoDfs:
      return "MPVO-DFS";
    case SortMethod::Mpvoc:
      return "MPVOC";
    case SortMethod::Mpvonc:
      return "MPVONC";
    case SortMethod::Mpvoncc:
      return "MPVONCC";
    case SortMethod::Centroid:
      return "Centroid";
  }
  return "unknown";
}

namespace
{
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

/// Face-side codes of phase II, per (cell, local face).
enum : std::int8_t
{
  NeighborInFront = -1, ///< the cell across this face is in front of this cell
  NoConstraint = 0,     ///< edge-on, degenerate, non-manifold: no relation
  NeighborBehind = 1,   ///< the cell across this face is behind this cell
  BackFacing = -2,      ///< boundary face facing away from the viewer
  FrontFacing = 2       ///< boundary face facing the viewer
};

/// Sign of Orient3D(face i, opposite vertex) relative to the cell's orientation (see TetMesh).
constexpr int FaceParity[4] = { 1, -1, 1, -1 };

constexpr std::uint32_t Done = std::numeric_limits<std::uint32_t>::max();

/// The view as the sorter needs it: an eye point or a direction.
struct Viewpoint
{
  bool parallel = false;
  glm::dvec3 eye{ 0.0 };       ///< perspective
  glm::dvec3 direction{ 0.0 }; ///< unit, towards the scene
};

bool Finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Per cell, what the searches read: the cells behind it across its faces, its search number.
struct CellRecord
{
  std::uint32_t behind[4]; ///< neighbour across face i when it is behind the cell, else Done
  std::uint32_t number;    ///< search number (DFS / Tarjan) or pending count (BFS)
};

struct Frame
{
  std::uint32_t cell;
  std::uint32_t next;  ///< 0-3: faces; 4 + k: k-th extra successor
  std::uint32_t front; ///< Tarjan: smallest search number reachable
};
} // namespace

/// The cache key: what the order depends on.
struct SortKey
{
  const TetMesh* mesh = nullptr;
  std::uint64_t meshVersion = 0;
  const std::uint8_t* imaginary = nullptr;
  const std::uint8_t* visible = nullptr;
  std::uint64_t cellsVersion = 0;
  SortMethod method = SortMethod::Mpvoc;
  OcclusionConstraints occlusion = OcclusionConstraints::Auto;
  double tolerance = 0.0;
  bool frontToBack = false;
  bool parallel = false;
  glm::dvec3 viewpoint{ 0.0 };
  bool operator==(const SortKey& o) const
  {
    return this->mesh == o.mesh && this->meshVersion == o.meshVersion &&
      this->imaginary == o.imaginary && this->visible == o.visible &&
      this->cellsVersion == o.cellsVersion && this->method == o.method &&
      this->occlusion == o.occlusion && this->tolerance == o.tolerance &&
      this->frontToBack == o.frontToBack && this->parallel == o.parallel &&
      this->viewpoint == o.viewpoint;
  }
};

struct VisibilitySorter::Internal
{
  // phase I
  std::vector<std::int8_t> orientation; ///< exact sign per cell; 0 for flat or non-finite cells
  Status preparedStatus;
  Index degenerateCells = 0;
  Index nonFiniteCells = 0;
  Index components = 0; ///< face-connected components
  int convex = -1; ///< -1 unknown, 0 / 1
  double phase1Seconds = 0.0;
  // phase II
  std::vector<std::int8_t> side; ///< 4 per cell, the codes above
  /// per cell: the neighbours behind it and the search number, together (20 B per cell) so
  /// that the searches touch one record per visited cell
  std::vector<CellRecord> records;
  // occlusion constraints, as CSR lists of extra successors (behind) and predecessors (front)
  std::vector<OcclusionEdge> occlusion;
  std::vector<std::uint32_t> behindOffsets, behindCells, frontOffsets, frontCells;
  bool extras = false;
  // phase III
  std::vector<Frame> frames;
  std::vector<std::uint32_t> stack;
  std::vector<std::uint32_t> roots;
  std::vector<std::pair<double, std::uint32_t>> keyed;
  // cache
  SortKey key;

  void ClearView()
  {
    this->side.clear();
    this->records.clear();
    this->occlusion.clear();
    this->behindOffsets.clear();
    this->behindCells.clear();
    this->frontOffsets.clear();
    this->frontCells.clear();
    this->extras = false;
  }
};

VisibilitySorter::VisibilitySorter()
  : Impl(new Internal)
{
}

VisibilitySorter::~VisibilitySorter()
{
  delete this->Impl;
}

void VisibilitySorter::SetMesh(TetMesh* mesh, std::uint64_t version)
{
  if (mesh != this->Mesh || version != this->MeshVersion)
  {
    this->Mesh = mesh;
    this->MeshVersion = version;
    this->Prepared = false;
    this->OrderValid = false;
    this->Impl->convex = -1;
  }
}

void VisibilitySorter::SetOptions(const VisibilitySortOptions& options)
{
  this->Options = options;
}

void VisibilitySorter::SetCells(const VisibilitySortCells& cells)
{
  this->Cells = cells;
}

std::size_t VisibilitySorter::MemoryInBytes() const
{
  const Internal& d = *this->Impl;
  return d.orientation.capacity() + d.side.capacity() +
    d.records.capacity() * sizeof(CellRecord) +
    d.occlusion.capacity() * sizeof(OcclusionEdge) +
    (d.behindOffsets.capacity() + d.behindCells.capacity() + d.frontOffsets.capacity() +
      d.frontCells.capacity() + d.stack.capacity() + d.roots.capacity()) *
    sizeof(std::uint32_t) +
    d.frames.capacity() * sizeof(Frame) +
    d.keyed.capacity() * sizeof(std::pair<double, std::uint32_t>) +
    this->LastResult.order.capacity() * sizeof(Index) +
    this->LastResult.clusters.capacity() * sizeof(SortCluster);
}

void VisibilitySorter::ReleaseWorkMemory()
{
  Internal& d = *this->Impl;
  d.ClearView();
  for (auto* v : { &d.behindOffsets, &d.behindCells, &d.frontOffsets, &d.frontCells, &d.stack,
         &d.roots })
  {
    std::vector<std::uint32_t>().swap(*v);
  }
  std::vector<std::int8_t>().swap(d.side);
  std::vector<CellRecord>().swap(d.records);
  std::vector<OcclusionEdge>().swap(d.occlusion);
  std::vector<Frame>().swap(d.frames);
  std::vector<std::pair<double, std::uint32_t>>().swap(d.keyed);
}

Status VisibilitySorter::Prepare(ProgressVisitor* progress)
{
  if (this->Prepared)
  {
    return this->Impl->preparedStatus;
  }
  const auto start = Clock::now();
  Internal& d = *this->Impl;
  if (!this->Mesh)
  {
    return Status::Error("no mesh to sort");
  }
  TetMesh& mesh = *this->Mesh;
  const Index n = mesh.NumberOfCells();
  if (n >= Index(Done) - 1)
  {
    return Status::Error("meshes of 2^32 cells or more are not supported by the sorter");
  }
  Status st = mesh.Validate();
  if (!st.HasResult())
  {
    return st;
  }
  Status result;
  if (!mesh.HasAdjacency() || Index(mesh.NeighborTableData().size()) != 4 * n)
  {
    Status adjacency = mesh.BuildAdjacency(progress);
    if (!adjacency.HasResult())
    {
      return adjacency;
    }
    if (!adjacency.IsOk())
    {
      result.AddWarning(adjacency.message);
    }
  }
  else if (mesh.NumberOfNonManifoldFaces() > 0)
  {
    result.AddWarning(std::to_string(mesh.NumberOfNonManifoldFaces()) +
      " non-manifold faces (shared by more than two cells) give no constraint");
  }
  // exact orientation; cells with a non-finite vertex are treated as flat (no constraint)
  d.orientation.assign(std::size_t(n), 0);
  std::atomic<Index> flat{ 0 }, nonFinite{ 0 };
  ParallelFor(n, [&](Index begin, Index end) {
    Index localFlat = 0, localNonFinite = 0;
    for (Index t = begin; t < end; ++t)
    {
      glm::dvec3 p[4];
      bool finite = true;
      for (int k = 0; k < 4; ++k)
      {
        p[k] = mesh.CellPoint(t, k);
        finite = finite && Finite(p[k]);
      }
      if (!finite)
      {
        ++localNonFinite;
        continue;
      }
      const int o = Orient3D(p[0], p[1], p[2], p[3]);
      d.orientation[t] = std::int8_t(o);
      localFlat += o == 0;
    }
    flat += localFlat;
    nonFinite += localNonFinite;
  });
  d.degenerateCells = flat.load();
  d.nonFiniteCells = nonFinite.load();
  if (d.degenerateCells > 0)
  {
    result.AddWarning(std::to_string(d.degenerateCells) +
      " flat (zero-volume) cells: their faces give no constraint");
  }
  if (d.nonFiniteCells > 0)
  {
    result.AddWarning(std::to_string(d.nonFiniteCells) +
      " cells with a NaN or infinite coordinate: their faces give no constraint");
  }
  // face-connected components: shared faces relate cells of one component only; separate
  // pieces are ordered against each other by occlusion constraints (or by a heuristic)
  {
    std::vector<std::uint8_t> seen(std::size_t(n), 0);
    std::vector<std::uint32_t> queue;
    Index components = 0;
    for (Index s = 0; s < n; ++s)
    {
      if (seen[s])
      {
        continue;
      }
      ++components;
      seen[s] = 1;
      queue.assign(1, std::uint32_t(s));
      while (!queue.empty())
      {
        const Index t = queue.back();
        queue.pop_back();
        for (int i = 0; i < 4; ++i)
        {
          const Index u = mesh.Neighbor(t, i);
          if (u >= 0 && !seen[u])
          {
            seen[u] = 1;
            queue.push_back(std::uint32_t(u));
          }
        }
      }
    }
    d.components = components;
  }
  d.phase1Seconds = Seconds(start);
  d.preparedStatus = result;
  this->Prepared = true;
  this->OrderValid = false;
  return result;
}

bool VisibilitySorter::MeshIsConvex()
{
  Internal& d = *this->Impl;
  if (d.convex < 0 && this->Mesh && this->Prepare().HasResult())
  {
    if (d.nonFiniteCells > 0 || d.degenerateCells > 0)
    {
      d.convex = 0; // not a valid convex tetrahedralization; no exact predicates on NaN
      return false;
    }
    MeshPropertiesOptions options;
    options.gradients = false;
    options.components = true;
    options.convexity = true;
    MeshPropertiesResult properties;
    const Status st = ComputeMeshProperties(*this->Mesh, ScalarView(), options, properties);
    d.convex = st.HasResult() && properties.isConvex ? 1 : 0;
  }
  return d.convex == 1;
}

namespace
{
/// Phase II over cells [begin, end): both slots of each shared face, the boundary faces' sides.
void BehindRelations(const TetMesh& mesh, const std::vector<std::int8_t>& orientation,
  const Viewpoint& view, double tolerance, Index begin, Index end, std::int8_t* side,
  CellRecord* records, Index counts[5])
{
  Index shared = 0, edgeOn = 0, degenerate = 0, front = 0;
  std::int64_t fallbacks = 0;
  const double tolerance2 = tolerance * tolerance;
  for (Index t = begin; t < end; ++t)
  {
    const int o = orientation[t];
    glm::dvec3 p[4];
    bool loaded = false;
    for (int i = 0; i < 4; ++i)
    {
      const Index nb = mesh.Neighbor(t, i);
      const bool boundary = nb == TetMesh::NoNeighbor;
      if (boundary && mesh.NeighborFace(t, i) != -1)
      {
        side[4 * t + i] = NoConstraint; // non-manifold: unpaired, not boundary
        continue;
      }
      if (!boundary && nb < t)
      {
        continue; // written by the neighbour (the lower id owns the face)
      }
      const int j = boundary ? -1 : mesh.NeighborFace(t, i);
      if (o == 0 || (!boundary && orientation[nb] == 0))
      {
        side[4 * t + i] = NoConstraint;
        if (!boundary)
        {
          side[4 * nb + j] = NoConstraint;
          ++degenerate;
          ++shared;
        }
        continue;
      }
      if (!loaded)
      {
        for (int k = 0; k < 4; ++k)
        {
          p[k] = mesh.CellPoint(t, k);
        }
        loaded = true;
      }
      const glm::dvec3& a = p[TetMesh::FaceVertex[i][0]];
      const glm::dvec3& b = p[TetMesh::FaceVertex[i][1]];
      const glm::dvec3& c = p[TetMesh::FaceVertex[i][2]];
      // sigma: sign of Orient3D(a, b, c, opposite vertex), i.e. the cell's own side
      const int sigma = o * FaceParity[i];
      int eyeSide; // Orient3D sign of the eye (perspective) / of the eye at infinity (parallel)
      if (view.parallel)
      {
        eyeSide = -visibility::OrientDirectionFiltered(a, b, c, view.direction, fallbacks);
      }
      else
      {
        eyeSide = visibility::Orient3DFiltered(a, b, c, view.eye, fallbacks);
      }
      if (eyeSide != 0 && tolerance2 > 0.0)
      {
        const glm::dvec3 normal = glm::cross(b - a, c - a);
        const glm::dvec3 ray = view.parallel ? view.direction : view.eye - a;
        const double dot = glm::dot(normal, ray);
        if (dot * dot <= tolerance2 * glm::dot(normal, normal) * glm::dot(ray, ray))
        {
          eyeSide = 0;
        }
      }
      if (boundary)
      {
        side[4 * t + i] =
          eyeSide == 0 ? NoConstraint : (eyeSide == -sigma ? FrontFacing : BackFacing);
        front += eyeSide == -sigma;
        continue;
      }
      ++shared;
      if (eyeSide == 0)
      {
        side[4 * t + i] = NoConstraint;
        side[4 * nb + j] = NoConstraint;
        ++edgeOn;
      }
      else if (eyeSide == -sigma)
      {
        // the eye is outside t across face i, on nb's side: t is behind nb
        side[4 * t + i] = NeighborInFront;
        side[4 * nb + j] = NeighborBehind;
        records[nb].behind[j] = std::uint32_t(t);
      }
      else
      {
        side[4 * t + i] = NeighborBehind;
        side[4 * nb + j] = NeighborInFront;
        records[t].behind[i] = std::uint32_t(nb);
      }
    }
  }
  counts[0] = shared;
  counts[1] = edgeOn;
  counts[2] = degenerate;
  counts[3] = Index(fallbacks);
  counts[4] = front;
}

glm::dvec3 Centroid(const TetMesh& mesh, Index t)
{
  return 0.25 *
    (mesh.CellPoint(t, 0) + mesh.CellPoint(t, 1) + mesh.CellPoint(t, 2) + mesh.CellPoint(t, 3));
}
} // namespace

Status VisibilitySorter::Sort(const Camera& camera, ProgressVisitor* progress)
{
  const auto start = Clock::now();
  Internal& d = *this->Impl;
  if (!this->Mesh)
  {
    return this->LastSortStatus = Status::Error("no mesh to sort");
  }
  const glm::dvec3 offset = camera.focalPoint - camera.position;
  if (!Finite(camera.position) || !Finite(camera.focalPoint) || !(glm::length(offset) > 0.0) ||
    !std::isfinite(glm::length(offset)))
  {
    return this->LastSortStatus =
             Status::Error("the camera's position and focal point must be finite and distinct");
  }
  if (!(this->Options.edgeOnTolerance >= 0.0) || !(this->Options.edgeOnTolerance <= 0.01))
  {
    return this->LastSortStatus = Status::Error("edgeOnTolerance must be in [0, 0.01]");
  }
  const SortMethod method = this->Options.method;
  Viewpoint view;
  view.parallel = camera.parallel;
  view.eye = camera.position;
  view.direction = glm::normalize(offset);

  // the cache key: the eye for perspective, the direction for parallel (and for the centroid
  // sort, which like vtkCellCenterDepthSort projects on the view direction in both cases)
  SortKey key;
  key.mesh = this->Mesh;
  key.meshVersion = this->MeshVersion;
  key.imaginary = this->Cells.imaginary;
  key.visible = this->Cells.visible;
  key.cellsVersion = this->Cells.version;
  key.method = method;
  key.occlusion = this->Options.occlusion;
  key.tolerance = this->Options.edgeOnTolerance;
  key.frontToBack = this->Options.frontToBack;
  key.parallel = view.parallel || method == SortMethod::Centroid;
  key.viewpoint = key.parallel ? view.direction : view.eye;
  if (this->OrderValid && this->Prepared && key == d.key)
  {
    VisibilitySortStatistics& s = this->LastResult.statistics;
    s.reused = true;
    s.phase1Seconds = s.phase2Seconds = s.phase3Seconds = s.occlusionSeconds = 0.0;
    s.totalSeconds = Seconds(start);
    return this->LastSortStatus;
  }
  this->OrderValid = false;

  const bool wasPrepared = this->Prepared;
  Status status = this->Prepare(progress);
  if (!status.HasResult())
  {
    return this->LastSortStatus = status;
  }
  const TetMesh& mesh = *this->Mesh;
  const Index n = mesh.NumberOfCells();
  VisibilitySortResult& out = this->LastResult;
  out.order.clear();
  out.clusters.clear();
  out.statistics = VisibilitySortStatistics();
  VisibilitySortStatistics& stats = out.statistics;
  stats.method = method;
  stats.cells = n;
  stats.phase1Seconds = wasPrepared ? 0.0 : d.phase1Seconds;
  stats.components = d.components;
  const std::uint8_t* imaginary = this->Cells.imaginary;
  const std::uint8_t* visible = this->Cells.visible;
  auto emits = [&](Index t) {
    return !(imaginary && imaginary[t]) && !(visible && !visible[t]);
  };
  out.order.reserve(std::size_t(n));
  ProgressReporter reporter(progress, std::size_t(n), 0.5, 1.0, 65536);

  if (method == SortMethod::Centroid)
  {
    // ---- baseline: centroid depth along the view direction (vtkCellCenterDepthSort) ----------
    d.ClearView();
    const auto t3 = Clock::now();
    const glm::dvec3 towardsEye = camera.position - camera.focalPoint;
    d.keyed.resize(std::size_t(n));
    ParallelFor(n, [&](Index begin, Index end) {
      for (Index t = begin; t < end; ++t)
      {
        d.keyed[t] = { glm::dot(Centroid(mesh, t), towardsEye), std::uint32_t(t) };
      }
    });
    std::sort(d.keyed.begin(), d.keyed.end()); // ascending: far (small) first
    for (const auto& k : d.keyed)
    {
      if (emits(k.second))
      {
        out.order.push_back(Index(k.second));
      }
    }
    stats.phase3Seconds = Seconds(t3);
  }
  else
  {
    // ---- phase II -------------------------------------------------------------------------
    const auto t2 = Clock::now();
    d.ClearView();
    d.side.assign(std::size_t(4 * n), NoConstraint);
    d.records.assign(std::size_t(n), CellRecord{ { Done, Done, Done, Done }, 0 });
    std::atomic<Index> shared{ 0 }, edgeOn{ 0 }, degenerate{ 0 }, fallbacks{ 0 }, front{ 0 };
    auto body = [&](Index begin, Index end) {
      Index counts[5];
      BehindRelations(mesh, d.orientation, view, this->Options.edgeOnTolerance, begin, end,
        d.side.data(), d.records.data(), counts);
      shared += counts[0];
      edgeOn += counts[1];
      degenerate += counts[2];
      fallbacks += counts[3];
      front += counts[4];
    };
    if (this->Options.parallel)
    {
      ParallelFor(n, body, 16384);
    }
    else if (n > 0)
    {
      body(0, n);
    }
    stats.sharedFaces = shared.load();
    stats.edgeOnFaces = edgeOn.load();
    stats.degenerateFaces = degenerate.load();
    stats.exactFallbacks = fallbacks.load();
    stats.frontBoundaryFaces = front.load();
    stats.phase2Seconds = Seconds(t2);
    if (progress && !progress->Progress(0.3))
    {
      return this->LastSortStatus = Status::Aborted();
    }

    // ---- occlusion constraints ------------------------------------------------------------
    bool useOcclusion = this->Options.occlusion == OcclusionConstraints::On;
    if (this->Options.occlusion == OcclusionConstraints::Auto &&
      (method == SortMethod::MpvoBfs || method == SortMethod::MpvoDfs ||
        method == SortMethod::Mpvoc))
    {
      const auto tc = Clock::now();
      const bool known = d.convex >= 0;
      useOcclusion = !this->MeshIsConvex();
      stats.phase1Seconds += known ? 0.0 : Seconds(tc);
    }
    if (useOcclusion)
    {
      const auto to = Clock::now();
      OcclusionStatistics os;
      Status oc = ComputeOcclusionConstraints(
        mesh, camera, d.side, this->Options.parallel, d.occlusion, os);
      if (!oc.HasResult())
      {
        return this->LastSortStatus = oc;
      }
      stats.occlusionUsed = true;
      stats.occlusionPairs = os.pairs;
      stats.occlusionEdges = os.edges;
      stats.occlusionTies = os.ties;
      // CSR lists both ways
      d.behindOffsets.assign(std::size_t(n + 1), 0);
      d.frontOffsets.assign(std::size_t(n + 1), 0);
      for (const OcclusionEdge& e : d.occlusion)
      {
        ++d.behindOffsets[e.front + 1];
        ++d.frontOffsets[e.behind + 1];
      }
      for (Index t = 0; t < n; ++t)
      {
        d.behindOffsets[t + 1] += d.behindOffsets[t];
        d.frontOffsets[t + 1] += d.frontOffsets[t];
      }
      d.behindCells.resize(d.occlusion.size());
      d.frontCells.resize(d.occlusion.size());
      std::vector<std::uint32_t> cursorB(d.behindOffsets.begin(), d.behindOffsets.end() - 1);
      std::vector<std::uint32_t> cursorF(d.frontOffsets.begin(), d.frontOffsets.end() - 1);
      for (const OcclusionEdge& e : d.occlusion)
      {
        d.behindCells[cursorB[e.front]++] = e.behind;
        d.frontCells[cursorF[e.behind]++] = e.front;
      }
      d.extras = !d.occlusion.empty();
      stats.occlusionSeconds = Seconds(to);
    }

    // ---- phase III ------------------------------------------------------------------------
    const auto t3 = Clock::now();
    const std::int8_t* side = d.side.data();
    const bool extras = d.extras;
    // successor k of cell t in the reversed graph (cells behind t); false when exhausted
    CellRecord* records = d.records.data();
    auto successor = [&](std::uint32_t t, std::uint32_t& next, std::uint32_t& p) {
      while (next < 4)
      {
        p = records[t].behind[next++];
        if (p != Done)
        {
          return true;
        }
      }
      if (extras)
      {
        const std::uint32_t k = d.behindOffsets[t] + (next - 4);
        if (k < d.behindOffsets[t + 1])
        {
          ++next;
          p = d.behindCells[k];
          return true;
        }
      }
      return false;
    };
    auto frontCount = [&](Index t) {
      Index c = 0;
      for (int i = 0; i < 4; ++i)
      {
        c += side[4 * t + i] == NeighborInFront;
      }
      if (extras)
      {
        c += d.frontOffsets[t + 1] - d.frontOffsets[t];
      }
      return c;
    };

    // root list
    d.roots.clear();
    if (method == SortMethod::Mpvonc || method == SortMethod::Mpvoncc)
    {
      d.keyed.clear();
      for (Index t = 0; t < n; ++t)
      {
        bool frontFacing = false;
        for (int i = 0; i < 4; ++i)
        {
          frontFacing = frontFacing || side[4 * t + i] == FrontFacing;
        }
        if (frontFacing)
        {
          const glm::dvec3 c = Centroid(mesh, t);
          const double distance = view.parallel ? glm::dot(c - view.eye, view.direction)
                                                : glm::dot(c - view.eye, c - view.eye);
          d.keyed.push_back({ -distance, std::uint32_t(t) }); // farthest first
        }
      }
      std::sort(d.keyed.begin(), d.keyed.end());
      d.roots.reserve(d.keyed.size());
      for (const auto& k : d.keyed)
      {
        d.roots.push_back(k.second);
      }
    }
    else if (method != SortMethod::MpvoBfs)
    {
      // unobstructed cells: nothing in front of them
      for (Index t = 0; t < n; ++t)
      {
        if (frontCount(t) == 0)
        {
          d.roots.push_back(std::uint32_t(t));
        }
      }
    }
    stats.roots = Index(d.roots.size());

    bool aborted = false;
    auto emit = [&](std::uint32_t t) {
      if (emits(t))
      {
        out.order.push_back(Index(t));
      }
    };
    auto number = [records](std::uint32_t t) -> std::uint32_t& { return records[t].number; };
    Index visited = 0;

    if (method == SortMethod::MpvoBfs)
    {
      // Kahn's algorithm on the behind graph: a cell leaves when nothing behind it is left
      for (Index t = 0; t < n; ++t)
      {
        Index behind = 0;
        for (int i = 0; i < 4; ++i)
        {
          behind += side[4 * t + i] == NeighborBehind;
        }
        if (extras)
        {
          behind += d.behindOffsets[t + 1] - d.behindOffsets[t];
        }
        number(t) = std::uint32_t(behind);
      }
      std::vector<std::uint32_t>& queue = d.stack; // used as a FIFO
      queue.clear();
      for (Index t = 0; t < n; ++t)
      {
        if (number(t) == 0)
        {
          queue.push_back(std::uint32_t(t));
        }
      }
      stats.roots = Index(queue.size());
      std::size_t head = 0;
      Index cursor = 0;
      while (visited < n)
      {
        if (head == queue.size())
        {
          // stalled: a cycle (or cells in front of one); emit the next waiting cell anyway
          while (cursor < n && number(cursor) == Done)
          {
            ++cursor;
          }
          queue.push_back(std::uint32_t(cursor));
          ++stats.forcedCells;
        }
        const std::uint32_t t = queue[head++];
        if (number(t) == Done)
        {
          continue;
        }
        number(t) = Done;
        ++visited;
        emit(t);
        auto release = [&](std::uint32_t f) {
          if (number(f) != Done && number(f) > 0 && --number(f) == 0)
          {
            queue.push_back(f);
          }
        };
        for (int i = 0; i < 4; ++i)
        {
          if (side[4 * std::size_t(t) + i] == NeighborInFront)
          {
            release(std::uint32_t(mesh.Neighbor(t, i)));
          }
        }
        if (extras)
        {
          for (std::uint32_t k = d.frontOffsets[t]; k < d.frontOffsets[t + 1]; ++k)
          {
            release(d.frontCells[k]);
          }
        }
        if (!reporter.Tick(std::size_t(visited)))
        {
          aborted = true;
          break;
        }
      }
    }
    else if (method == SortMethod::MpvoDfs || method == SortMethod::Mpvonc)
    {
      // depth-first post-order of the reversed graph; 0 white, 1 on the path, Done finished
      d.frames.clear();
      auto search = [&](std::uint32_t root) {
        if (number(root) != 0)
        {
          return Index(0);
        }
        Index reached = 0;
        number(root) = 1;
        d.frames.push_back({ root, 0, 0 });
        while (!d.frames.empty())
        {
          Frame& f = d.frames.back();
          std::uint32_t p;
          bool descended = false;
          while (successor(f.cell, f.next, p))
          {
            if (number(p) == 0)
            {
              number(p) = 1;
              d.frames.push_back({ p, 0, 0 });
              descended = true;
              break;
            }
            stats.backEdges += number(p) == 1;
          }
          if (descended)
          {
            continue;
          }
          const std::uint32_t t = f.cell;
          d.frames.pop_back();
          number(t) = Done;
          ++reached;
          emit(t);
        }
        return reached;
      };
      for (std::uint32_t r : d.roots)
      {
        visited += search(r);
      }
      for (Index t = 0; t < n && visited < n; ++t)
      {
        const Index reached = search(std::uint32_t(t));
        visited += reached;
        stats.unreachedCells += reached;
      }
    }
    else
    {
      // MPVOC / MPVONCC: Tarjan's strongly connected components (Sedgewick's variant), iterative
      d.frames.clear();
      d.stack.clear();
      std::uint32_t counter = 0;
      auto search = [&](std::uint32_t root) {
        if (number(root) != 0)
        {
          return Index(0);
        }
        Index reached = 0;
        number(root) = ++counter;
        d.stack.push_back(root);
        d.frames.push_back({ root, 0, counter });
        while (!d.frames.empty())
        {
          Frame& f = d.frames.back();
          std::uint32_t p;
          bool descended = false;
          while (successor(f.cell, f.next, p))
          {
            if (number(p) == 0)
            {
              number(p) = ++counter;
              d.stack.push_back(p);
              d.frames.push_back({ p, 0, counter });
              descended = true;
              break;
            }
            f.front = std::min(f.front, number(p)); // Done (finished) never lowers it
          }
          if (descended)
          {
            continue;
          }
          const std::uint32_t t = f.cell;
          const std::uint32_t front = f.front;
          d.frames.pop_back();
          if (!d.frames.empty())
          {
            d.frames.back().front = std::min(d.frames.back().front, front);
          }
          if (number(t) == front)
          {
            // t is the root of a strongly connected component: pop it and emit it
            const Index begin = Index(out.order.size());
            Index size = 0;
            std::uint32_t c;
            do
            {
              c = d.stack.back();
              d.stack.pop_back();
              number(c) = Done;
              emit(c);
              ++size;
            } while (c != t);
            reached += size;
            if (size > 1)
            {
              ++stats.cycles;
              stats.cellsInCycles += size;
              stats.largestCycle = std::max(stats.largestCycle, size);
              stats.cycleSizes.push_back(size);
              const Index emitted = Index(out.order.size()) - begin;
              if (emitted > 1)
              {
                out.clusters.push_back({ begin, emitted });
              }
            }
          }
        }
        return reached;
      };
      for (std::uint32_t r : d.roots)
      {
        visited += search(r);
        if (!reporter.Tick(std::size_t(visited)))
        {
          aborted = true;
          break;
        }
      }
      for (Index t = 0; t < n && visited < n && !aborted; ++t)
      {
        const Index reached = search(std::uint32_t(t));
        visited += reached;
        stats.unreachedCells += reached;
      }
    }
    if (aborted)
    {
      out.order.clear();
      out.clusters.clear();
      return this->LastSortStatus = Status::Aborted();
    }
    stats.phase3Seconds = Seconds(t3);

    // ---- warnings -------------------------------------------------------------------------
    if (stats.edgeOnFaces > 0)
    {
      status.AddWarning(std::to_string(stats.edgeOnFaces) + " shared faces are seen edge-on" +
        (this->Options.edgeOnTolerance > 0.0 ? " (within the tolerance)" : "") +
        ": they give no constraint");
    }
    if (stats.cycles > 0)
    {
      status.AddWarning(std::to_string(stats.cycles) +
        (stats.cycles == 1 ? " visibility cycle" : " visibility cycles") + " (largest: " +
        std::to_string(stats.largestCycle) + " cells) emitted as clusters; " +
        std::to_string(out.clusters.size()) + " of the emitted clusters " +
        (out.clusters.size() == 1 ? "needs" : "need") + " cyclic compositing (thesis §4.4)");
    }
    if (stats.backEdges > 0)
    {
      status.AddWarning("the behind graph has cycles (" + std::to_string(stats.backEdges) +
        " back edges): the order is inexact there; MPVOC finds them as clusters");
    }
    if (stats.forcedCells > 0)
    {
      status.AddWarning(std::to_string(stats.forcedCells) +
        " cells were emitted to break stalls of the breadth-first sort (visibility cycles)");
    }
    if (stats.components > 1)
    {
      status.AddWarning("the mesh has " + std::to_string(stats.components) +
        " face-connected components: " +
        (stats.occlusionUsed
            ? std::string("they are ordered against each other by occlusion constraints")
            : std::string("without occlusion constraints their relative order is ") +
              (method == SortMethod::Mpvonc || method == SortMethod::Mpvoncc
                  ? "the MPVONC heuristic (may be wrong)"
                  : "arbitrary (may be wrong)")));
    }
    if (stats.occlusionTies > 0)
    {
      status.AddWarning(std::to_string(stats.occlusionTies) +
        " overlapping boundary-face pairs lie at equal depth (touching or coplanar faces)");
    }
  }

  stats.emittedCells = Index(out.order.size());
  if (this->Options.frontToBack)
  {
    std::reverse(out.order.begin(), out.order.end());
    const Index m = Index(out.order.size());
    for (SortCluster& c : out.clusters)
    {
      c.begin = m - (c.begin + c.size);
    }
    std::reverse(out.clusters.begin(), out.clusters.end());
  }
  d.key = key;
  this->OrderValid = true;
  stats.memoryBytes = this->MemoryInBytes();
  stats.totalSeconds = Seconds(start);
  if (progress)
  {
    progress->Progress(1.0);
  }
  return this->LastSortStatus = status;
}

Status SortCells(TetMesh& mesh, const Camera& camera, const VisibilitySortOptions& options,
  VisibilitySortResult& out, const VisibilitySortCells& cells, ProgressVisitor* progress)
{
  VisibilitySorter sorter;
  sorter.SetMesh(&mesh);
  sorter.SetOptions(options);
  sorter.SetCells(cells);
  const Status st = sorter.Sort(camera, progress);
  out = sorter.Result();
  if (!st.HasResult())
  {
    out = VisibilitySortResult();
  }
  return st;
}

Status ComputeVisibleCells(const TetMesh& mesh, const ScalarView& scalars,
  const std::vector<double>& opacityNodes, std::vector<std::uint8_t>& visible,
  Index* invisibleCount)
{
  const Index n = mesh.NumberOfCells();
  visible.assign(std::size_t(n), 1);
  if (invisibleCount)
  {
    *invisibleCount = 0;
  }
  if (scalars.Size() != mesh.NumberOfPoints())
  {
    return Status::Error("the scalar array has " + std::to_string(scalars.Size()) +
      " values but the mesh has " + std::to_string(mesh.NumberOfPoints()) + " points");
  }
  if (opacityNodes.size() % 2 != 0)
  {
    return Status::Error("opacity nodes come in (scalar, opacity) pairs");
  }
  const std::size_t m = opacityNodes.size() / 2;
  if (m == 0)
  {
    return Status::Ok(); // no transfer function: everything visible
  }
  std::vector<double> x(m), a(m);
  for (std::size_t k = 0; k < m; ++k)
  {
    x[k] = opacityNodes[2 * k];
    a[k] = opacityNodes[2 * k + 1];
    if (!std::isfinite(x[k]) || !std::isfinite(a[k]) || (k > 0 && x[k] < x[k - 1]))
    {
      return Status::Error("opacity nodes must be finite and sorted by scalar");
    }
  }
  // nonzero[k]: number of nodes with nonzero opacity among the first k
  std::vector<std::size_t> nonzero(m + 1, 0);
  for (std::size_t k = 0; k < m; ++k)
  {
    nonzero[k + 1] = nonzero[k] + (a[k] != 0.0);
  }
  auto opacity = [&](double s) {
    if (s <= x.front())
    {
      return a.front();
    }
    if (s >= x.back())
    {
      return a.back();
    }
    const std::size_t k = std::size_t(std::upper_bound(x.begin(), x.end(), s) - x.begin());
    const double w = x[k] == x[k - 1] ? 1.0 : (s - x[k - 1]) / (x[k] - x[k - 1]);
    return a[k - 1] + w * (a[k] - a[k - 1]);
  };
  std::atomic<Index> hidden{ 0 };
  ParallelFor(n, [&](Index begin, Index end) {
    Index local = 0;
    for (Index t = begin; t < end; ++t)
    {
      double lo = scalars[mesh.Tets().Vertex(t, 0)], hi = lo;
      bool finite = std::isfinite(lo);
      for (int k = 1; k < 4; ++k)
      {
        const double s = scalars[mesh.Tets().Vertex(t, k)];
        finite = finite && std::isfinite(s);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
      if (!finite || opacity(lo) != 0.0 || opacity(hi) != 0.0)
      {
        continue;
      }
      // nodes strictly inside (lo, hi) must all be transparent
      const std::size_t first = std::size_t(std::upper_bound(x.begin(), x.end(), lo) - x.begin());
      const std::size_t last = std::size_t(std::lower_bound(x.begin(), x.end(), hi) - x.begin());
      if (last > first && nonzero[last] - nonzero[first] > 0)
      {
        continue;
      }
      visible[t] = 0;
      ++local;
    }
    hidden += local;
  });
  if (invisibleCount)
  {
    *invisibleCount = hidden.load();
  }
  return Status::Ok();
}

} // namespace gum
