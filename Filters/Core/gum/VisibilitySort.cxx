// SPDX-License-Identifier: BSD-3-Clause
// gum::VisibilitySorter: the sorter's API, phase I, the per-view driver (Sort), the centroid
// baseline, the occlusion-constraint lists and the warnings. Phase II is in
// VisibilitySortPhaseTwo.cxx (its AVX2 kernel in VisibilitySortAvx2.cxx), phase III in
// VisibilitySortPhaseThree.cxx.
#include "gum/VisibilitySort.h"

#include "gum/MeshProperties.h"
#include "gum/OcclusionConstraints.h"
#include "gum/Parallel.h"
#include "gum/Predicates.h"
#include "gum/ProgressRange.h"
#include "gum/VisibilityPredicates.h"
#include "gum/VisibilitySortInternal.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

namespace gum
{
const char* SortMethodName(SortMethod method)
{
  // in the order of the enumeration's values (0 to 5)
  static const char* const names[] = { "MPVO-BFS", "MPVO-DFS", "MPVOC", "MPVONC", "MPVONCC",
    "Centroid" };
  const int i = int(method);
  return i >= 0 && i < int(sizeof(names) / sizeof(names[0])) ? names[i] : "unknown";
}

namespace
{
using sorting::Clock;
using sorting::Done;
using sorting::PlainCell;
using sorting::Seconds;

bool Finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// The largest eye coordinate of a perspective sort (see CheckSortInput).
constexpr double MaximumPerspectiveEye = 1e100;

/// Sort's input errors: a camera whose position and focal point are not finite and distinct,
/// a perspective eye beyond 1e100, a tolerance outside [0, 0.01].
Status CheckSortInput(const Camera& camera, double edgeOnTolerance)
{
  // not glm::length(offset): it squares the offset, so an eye at 1e300 overflowed (issue 14)
  if (!Finite(camera.position) || !Finite(camera.focalPoint) ||
    visibility::UnitDirection(camera.position, camera.focalPoint) == glm::dvec3(0.0))
  {
    return Status::Error("the camera's position and focal point must be finite and distinct");
  }
  const double far = std::fmax(std::fabs(camera.position.x),
    std::fmax(std::fabs(camera.position.y), std::fabs(camera.position.z)));
  if (!camera.parallel && far > MaximumPerspectiveEye)
  {
    // phase II's filtered signs multiply three eye-relative coordinates: beyond this they
    // overflow and the order would be wrong (a parallel view has no eye point: any distance)
    return Status::Error("a perspective camera's position must be within 1e100 of the origin "
                         "(the exact face signs would overflow); use a parallel projection for "
                         "a viewer this far away");
  }
  if (!(edgeOnTolerance >= 0.0) || !(edgeOnTolerance <= 0.01))
  {
    return Status::Error("edgeOnTolerance must be in [0, 0.01]");
  }
  return Status::Ok();
}

/// Face-connected components: shared faces relate cells of one component only; separate
/// pieces are ordered against each other by occlusion constraints (or by a heuristic).
Index CountComponents(const TetMesh& mesh)
{
  const Index n = mesh.NumberOfCells();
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
  return components;
}

/// Whether cell t goes into the output (neither imaginary nor invisible).
inline bool Emits(const std::uint8_t* imaginary, const std::uint8_t* visible, Index t)
{
  return !(imaginary && imaginary[t]) && !(visible && !visible[t]);
}

/// The baseline: centroid depth along the view direction (vtkCellCenterDepthSort).
void SortByCentroid(sorting::Tables& d, const TetMesh& mesh, const Camera& camera,
  const std::uint8_t* imaginary, const std::uint8_t* visible, VisibilitySortResult& out)
{
  const Index n = mesh.NumberOfCells();
  d.ClearView();
  out.order.clear();
  out.order.reserve(std::size_t(n));
  const auto t3 = Clock::now();
  const glm::dvec3 towardsEye = camera.position - camera.focalPoint;
  d.keyed.resize(std::size_t(n));
  ParallelFor(n, [&](Index begin, Index end) {
    for (Index t = begin; t < end; ++t)
    {
      d.keyed[t] = { glm::dot(sorting::Centroid(mesh, t), towardsEye), std::uint32_t(t) };
    }
  });
  std::sort(d.keyed.begin(), d.keyed.end()); // ascending: far (small) first
  for (const auto& k : d.keyed)
  {
    if (Emits(imaginary, visible, k.second))
    {
      out.order.push_back(Index(k.second));
    }
  }
  out.statistics.phase3Seconds = Seconds(t3);
}

/// The occlusion constraints (ComputeOcclusionConstraints) as CSR lists both ways: extra
/// successors (cells behind) and predecessors (cells in front) of every cell.
Status AddOcclusionConstraints(sorting::Tables& d, const TetMesh& mesh, const Camera& camera,
  bool parallel, VisibilitySortStatistics& stats)
{
  const auto to = Clock::now();
  const Index n = mesh.NumberOfCells();
  OcclusionStatistics os;
  Status oc = ComputeOcclusionConstraints(mesh, camera, d.side, parallel, d.occlusion, os);
  if (!oc.HasResult())
  {
    return oc;
  }
  stats.occlusionUsed = true;
  stats.occlusionPairs = os.pairs;
  stats.occlusionEdges = os.edges;
  stats.occlusionTies = os.ties;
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
  return oc;
}

/// The warnings of a graph sort (valid order, but see the message). With `all` false only those
/// that mean the picture may be wrong (VisibilitySorter::PictureWarnings).
void AddSortWarnings(const VisibilitySortResult& out, SortMethod method, double tolerance,
  Status& status, bool all = true, bool clustersComposited = false)
{
  const VisibilitySortStatistics& stats = out.statistics;
  if (stats.edgeOnFaces > 0 && (all || tolerance > 0.0))
  {
    status.AddWarning(std::to_string(stats.edgeOnFaces) + " shared faces are seen edge-on" +
      (tolerance > 0.0 ? " (within the tolerance)" : "") + ": they give no constraint");
  }
  if (stats.cycles > 0 && (all || !clustersComposited))
  {
    status.AddWarning(std::to_string(stats.cycles) +
      (stats.cycles == 1 ? " visibility cycle" : " visibility cycles") +
      " (largest: " + std::to_string(stats.largestCycle) + " cells) emitted as clusters; " +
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
  if (stats.components > 1 && (all || !stats.occlusionUsed))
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
  /// The key of a sort: the eye for perspective, the direction for parallel (and for the
  /// centroid sort, which like vtkCellCenterDepthSort projects on the view direction in both
  /// cases).
  static SortKey Of(const TetMesh* mesh, std::uint64_t meshVersion,
    const VisibilitySortCells& cells, const VisibilitySortOptions& options,
    const sorting::Viewpoint& view)
  {
    SortKey key;
    key.mesh = mesh;
    key.meshVersion = meshVersion;
    key.imaginary = cells.imaginary;
    key.visible = cells.visible;
    key.cellsVersion = cells.version;
    key.method = options.method;
    key.occlusion = options.occlusion;
    key.tolerance = options.edgeOnTolerance;
    key.frontToBack = options.frontToBack;
    key.parallel = view.parallel || options.method == SortMethod::Centroid;
    key.viewpoint = key.parallel ? view.direction : view.eye;
    return key;
  }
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

struct VisibilitySorter::Internal : sorting::Tables
{
  SortKey key; ///< of the cached order
};

VisibilitySorter::VisibilitySorter() : Impl(new Internal) {}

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
  return d.orientation.capacity() + d.plain.capacity() + d.side.capacity() + d.state.capacity() +
    d.occlusion.capacity() * sizeof(OcclusionEdge) +
    (d.behind.capacity() + d.numbers.capacity() + d.behindOffsets.capacity() +
      d.behindCells.capacity() + d.frontOffsets.capacity() + d.frontCells.capacity() +
      d.stack.capacity() + d.roots.capacity()) *
    sizeof(std::uint32_t) +
    d.path.capacity() * sizeof(sorting::DfsFrame) + d.frames.capacity() * sizeof(sorting::Frame) +
    d.keyed.capacity() * sizeof(std::pair<double, std::uint32_t>) +
    this->LastResult.order.capacity() * sizeof(Index) +
    this->LastResult.clusters.capacity() * sizeof(SortCluster);
}

void VisibilitySorter::ReleaseWorkMemory()
{
  Internal& d = *this->Impl;
  d.ClearView();
  for (auto* v : { &d.behind, &d.numbers, &d.behindOffsets, &d.behindCells, &d.frontOffsets,
         &d.frontCells, &d.stack, &d.roots })
  {
    std::vector<std::uint32_t>().swap(*v);
  }
  std::vector<std::int8_t>().swap(d.side);
  std::vector<std::uint8_t>().swap(d.state);
  std::vector<OcclusionEdge>().swap(d.occlusion);
  std::vector<sorting::DfsFrame>().swap(d.path);
  std::vector<sorting::Frame>().swap(d.frames);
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
  if (!mesh.HasAdjacency() || Index(mesh.NeighborTableData().size()) != 4 * n ||
    d.adjacencyIncomplete)
  {
    // an aborted build leaves the tables sized but unfilled: never take them for built
    d.adjacencyIncomplete = true;
    Status adjacency = mesh.BuildAdjacency(progress);
    if (!adjacency.HasResult())
    {
      return adjacency;
    }
    d.adjacencyIncomplete = false;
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
  d.plain.assign(std::size_t(n), 0);
  std::atomic<Index> sharedFaces{ 0 };
  ParallelFor(n, [&](Index begin, Index end) {
    Index localShared = 0;
    for (Index t = begin; t < end; ++t)
    {
      bool plain = d.orientation[t] != 0;
      unsigned boundary = 0;
      for (int i = 0; i < 4; ++i)
      {
        const Index u = mesh.Neighbor(t, i);
        localShared += u > t;
        boundary |= unsigned(u == TetMesh::NoNeighbor) << i;
        plain = plain &&
          (u == TetMesh::NoNeighbor ? mesh.NeighborFace(t, i) == -1 : d.orientation[u] != 0);
      }
      d.plain[t] = plain ? std::uint8_t(PlainCell | boundary) : 0;
    }
    sharedFaces += localShared;
  });
  d.sharedFaces = sharedFaces.load();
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
  d.components = CountComponents(mesh);
  d.phase1Seconds = Seconds(start);
  d.preparedStatus = result;
  this->Prepared = true;
  this->OrderValid = false;
  return result;
}

Status VisibilitySorter::PictureWarnings(bool clustersComposited) const
{
  Status status;
  if (!this->OrderValid || !this->LastSortStatus.HasResult())
  {
    return status;
  }
  if (this->Impl->preparedStatus.code == Status::Code::Warning)
  {
    status.AddWarning(this->Impl->preparedStatus.message);
  }
  if (this->LastResult.statistics.method != SortMethod::Centroid)
  {
    AddSortWarnings(this->LastResult, this->LastResult.statistics.method,
      this->Options.edgeOnTolerance, status, false, clustersComposited);
  }
  return status;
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

Status VisibilitySorter::Sort(const Camera& camera, ProgressVisitor* progress)
{
  const auto start = Clock::now();
  Internal& d = *this->Impl;
  if (!this->Mesh)
  {
    return this->LastSortStatus = Status::Error("no mesh to sort");
  }
  const Status input = CheckSortInput(camera, this->Options.edgeOnTolerance);
  if (!input.IsOk())
  {
    return this->LastSortStatus = input;
  }
  const SortMethod method = this->Options.method;
  sorting::Viewpoint view;
  view.parallel = camera.parallel;
  view.eye = camera.position;
  view.direction = visibility::UnitDirection(camera.position, camera.focalPoint);
  const SortKey key = SortKey::Of(this->Mesh, this->MeshVersion, this->Cells, this->Options, view);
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
  // phase I (the adjacency build reports up to 0.9 of its own range) in the first quarter, so
  // that the fraction rises through the whole sort
  ProgressRange phaseOne(progress, 0.0, 0.25);
  Status status = this->Prepare(phaseOne.Get());
  if (!status.HasResult())
  {
    return this->LastSortStatus = status;
  }
  const TetMesh& mesh = *this->Mesh;
  const Index n = mesh.NumberOfCells();
  VisibilitySortResult& out = this->LastResult;
  out.clusters.clear(); // out.order keeps its buffer: the graph sorts write it in place
  out.statistics = VisibilitySortStatistics();
  VisibilitySortStatistics& stats = out.statistics;
  stats.method = method;
  stats.cells = n;
  stats.phase1Seconds = wasPrepared ? 0.0 : d.phase1Seconds;
  stats.components = d.components;
  const std::uint8_t* imaginary = this->Cells.imaginary;
  const std::uint8_t* visible = this->Cells.visible;
  ProgressReporter reporter(progress, std::size_t(n), 0.5, 1.0, 65536);

  if (method == SortMethod::Centroid)
  {
    // ---- baseline: centroid depth along the view direction (vtkCellCenterDepthSort) ----------
    SortByCentroid(d, mesh, camera, imaginary, visible, out);
  }
  else
  {
    // ---- phase II -------------------------------------------------------------------------
    const auto t2 = Clock::now();
    sorting::ComputeBehindRelations(
      d, mesh, view, this->Options.edgeOnTolerance, this->Options.parallel, stats);
    stats.phase2Seconds = Seconds(t2);
    if (progress && !progress->Progress(0.3))
    {
      out.order.clear();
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
      const Status oc = AddOcclusionConstraints(d, mesh, camera, this->Options.parallel, stats);
      if (!oc.HasResult())
      {
        out.order.clear();
        return this->LastSortStatus = oc;
      }
    }

    // ---- phase III ------------------------------------------------------------------------
    const auto t3 = Clock::now();
    if (!sorting::SortBehindGraph(d, mesh, method, view, imaginary, visible, reporter, out))
    {
      out.order.clear();
      out.clusters.clear();
      return this->LastSortStatus = Status::Aborted();
    }
    stats.phase3Seconds = Seconds(t3);

    // ---- warnings -------------------------------------------------------------------------
    AddSortWarnings(out, method, this->Options.edgeOnTolerance, status);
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
