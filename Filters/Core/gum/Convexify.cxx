// SPDX-License-Identifier: BSD-3-Clause
#include "gum/Convexify.h"

#include "gum/BoundarySurface.h"
#include "gum/ConvexHull.h"
#include "gum/MeshProperties.h"
#include "gum/Predicates.h"
#include "gum/TetGenRunner.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <tuple>

namespace gum
{
namespace
{
using Clock = std::chrono::steady_clock;

/// Maps a sub-range [begin, end] of the overall progress onto a child computation.
class ScaledProgress : public ProgressVisitor
{
public:
  ScaledProgress(ProgressVisitor* parent, double begin, double end)
    : Parent(parent), Begin(begin), End(end)
  {
  }
  bool Progress(double fraction) override
  {
    return !this->Parent ||
      this->Parent->Progress(this->Begin + (this->End - this->Begin) * fraction);
  }

private:
  ProgressVisitor* Parent;
  double Begin;
  double End;
};

bool Report(ProgressVisitor* progress, double fraction)
{
  return !progress || progress->Progress(fraction);
}

// ---- TetGen ------------------------------------------------------------------------------------

std::string TetGenSwitches(const ConvexifyOptions& options)
{
  // p: PLC; Y: keep the input surface mesh (no Steiner point on a boundary triangle); c: keep
  // the convex hull; M: no merging of coplanar facets or close vertices; J: keep every input
  // point (output point i = input point i); z: zero-based; Q: quiet
  // (TetGen's -S bounds only the points of quality refinement, not those that recovering the
  // constraints needs, so ConvexifyOptions::maxSteinerPoints is checked on the result instead)
  (void)options;
  return "pYcMJzQ";
}

/// The switches of TetGen's self-intersection check (-d): reports intersecting facets.
const char* const DiagnosisSwitches = "pdzQ";

/// The TetGen job of the options (their limits); `diagnose`: TetGen's self-intersection check
/// instead of the tetrahedralization.
TetGenJob MakeJob(const ConvexifyOptions& options, bool diagnose = false)
{
  TetGenJob job;
  job.switches = diagnose ? DiagnosisSwitches : TetGenSwitches(options);
  job.returnFaces = diagnose;
  job.timeLimitSeconds = options.timeLimitSeconds;
  job.memoryLimitMiB = options.memoryLimitMiB;
  job.isolate = options.isolate;
  return job;
}

/// One bounded TetGen run (gum::RunTetGen): returns its TetGenCode and adds its wall-clock time
/// to `seconds`.
int RunBounded(const TetGenPlc& plc, const ConvexifyOptions& options, TetGenOutput& out,
  ProgressVisitor* progress, double begin, double end, double& seconds, bool diagnose = false)
{
  RunTetGen(plc, MakeJob(options, diagnose), out, progress, begin, end);
  seconds += out.seconds;
  return out.code;
}

/// Error naming the first pair of boundary triangles of `plc` that intersect other than in the
/// vertices or the edge they share (exact; gum::CountIntersectingTrianglePairs).
Status CheckBoundaryDoesNotCross(const TetGenPlc& plc, const std::vector<Index>& localToGlobal)
{
  std::vector<std::array<Index, 3>> triangles(std::size_t(plc.NumberOfTriangles()));
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (std::size_t k = 0; k < 3; ++k)
    {
      triangles[t][k] = plc.triangles[3 * t + k];
    }
  }
  const PointView points(plc.points.data(), plc.NumberOfPoints());
  std::array<Index, 2> first{ -1, -1 };
  const Index pairs = CountIntersectingTrianglePairs(points, triangles, &first);
  if (pairs == 0)
  {
    return Status::Ok();
  }
  std::ostringstream s;
  s << pairs << " pairs of boundary triangles intersect, the first (points";
  for (const Index t : first)
  {
    for (const Index p : triangles[std::size_t(t)])
    {
      s << ' ' << localToGlobal[std::size_t(p)];
    }
    s << (t == first[0] ? " and" : "");
  }
  const glm::dvec3 c =
    (points[triangles[std::size_t(first[0])][0]] + points[triangles[std::size_t(first[0])][1]] +
      points[triangles[std::size_t(first[0])][2]]) /
    3.0;
  s << ") near (" << c.x << ", " << c.y << ", " << c.z
    << "): TetGen run in this process (isolate off) corrupts its memory on a self-intersecting "
       "boundary, so it is not run; run it in its child process (the default), or remove the "
       "overlap";
  return Status::Error(s.str());
}

// ---- boundary --------------------------------------------------------------------------------

struct BoundaryModel
{
  std::vector<Index> points;               ///< global ids of boundary points (local -> global)
  std::vector<std::array<Index, 3>> faces; ///< global point ids per boundary face
  std::vector<Index> opposite;             ///< global id of the real cell's vertex off the face
  std::vector<Index> surface;              ///< edge-connected component of each face
  Index numberOfSurfaces = 0;
};

Index FindRoot(std::vector<Index>& parent, Index x)
{
  while (parent[std::size_t(x)] != x)
  {
    parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
    x = parent[std::size_t(x)];
  }
  return x;
}

void BuildBoundaryModel(const TetMesh& mesh, BoundaryModel& model)
{
  const auto& boundary = mesh.BoundaryFaces();
  const Index nb = Index(boundary.size());
  model.faces.resize(std::size_t(nb));
  model.opposite.resize(std::size_t(nb));
  std::vector<Index> used;
  used.reserve(std::size_t(3 * nb));
  for (Index f = 0; f < nb; ++f)
  {
    const FaceRef& ref = boundary[std::size_t(f)];
    for (int k = 0; k < 3; ++k)
    {
      model.faces[std::size_t(f)][std::size_t(k)] = mesh.FacePoint(ref.cell, ref.face, k);
      used.push_back(model.faces[std::size_t(f)][std::size_t(k)]);
    }
    model.opposite[std::size_t(f)] =
      mesh.Tets().Vertex(ref.cell, TetMesh::OppositeVertex[ref.face]);
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  model.points = used;

  // surfaces: faces sharing an edge
  struct Edge
  {
    Index a, b, face;
  };
  std::vector<Edge> edges;
  edges.reserve(std::size_t(3 * nb));
  for (Index f = 0; f < nb; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      Index a = model.faces[std::size_t(f)][std::size_t(k)];
      Index b = model.faces[std::size_t(f)][std::size_t((k + 1) % 3)];
      edges.push_back({ std::min(a, b), std::max(a, b), f });
    }
  }
  std::sort(edges.begin(), edges.end(),
    [](const Edge& x, const Edge& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  std::vector<Index> parent(static_cast<std::size_t>(nb));
  std::iota(parent.begin(), parent.end(), Index(0));
  for (std::size_t k = 1; k < edges.size(); ++k)
  {
    if (edges[k].a == edges[k - 1].a && edges[k].b == edges[k - 1].b)
    {
      const Index r1 = FindRoot(parent, edges[k].face);
      const Index r2 = FindRoot(parent, edges[k - 1].face);
      parent[std::size_t(std::max(r1, r2))] = std::min(r1, r2);
    }
  }
  model.surface.assign(std::size_t(nb), -1);
  std::vector<Index> label(std::size_t(nb), -1);
  model.numberOfSurfaces = 0;
  for (Index f = 0; f < nb; ++f)
  {
    const Index r = FindRoot(parent, f);
    if (label[std::size_t(r)] < 0)
    {
      label[std::size_t(r)] = model.numberOfSurfaces++;
    }
    model.surface[std::size_t(f)] = label[std::size_t(r)];
  }
}

/// The PLC of the faces on the surfaces `surfaces` (all faces when it is empty).
void MakePlc(const TetMesh& mesh, const BoundaryModel& model, const std::vector<Index>& surfaces,
  TetGenPlc& plc, std::vector<Index>& localToGlobal)
{
  plc = TetGenPlc();
  localToGlobal.clear();
  auto selected = [&](std::size_t f) {
    return surfaces.empty() ||
      std::find(surfaces.begin(), surfaces.end(), model.surface[f]) != surfaces.end();
  };
  if (surfaces.empty())
  {
    localToGlobal = model.points;
  }
  else
  {
    for (std::size_t f = 0; f < model.faces.size(); ++f)
    {
      if (selected(f))
      {
        localToGlobal.insert(localToGlobal.end(), model.faces[f].begin(), model.faces[f].end());
      }
    }
    std::sort(localToGlobal.begin(), localToGlobal.end());
    localToGlobal.erase(
      std::unique(localToGlobal.begin(), localToGlobal.end()), localToGlobal.end());
  }
  plc.points.reserve(3 * localToGlobal.size());
  for (Index g : localToGlobal)
  {
    const glm::dvec3 p = mesh.Point(g);
    plc.points.insert(plc.points.end(), { p.x, p.y, p.z });
  }
  for (std::size_t f = 0; f < model.faces.size(); ++f)
  {
    if (!selected(f))
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const auto it = std::lower_bound(
        localToGlobal.begin(), localToGlobal.end(), model.faces[f][std::size_t(k)]);
      plc.triangles.push_back(int(it - localToGlobal.begin()));
    }
  }
}

struct Box
{
  glm::dvec3 lo{ HUGE_VAL };
  glm::dvec3 hi{ -HUGE_VAL };
  Index faces = 0;
  bool Touches(const Box& other) const
  {
    return this->lo.x <= other.hi.x && other.lo.x <= this->hi.x && this->lo.y <= other.hi.y &&
      other.lo.y <= this->hi.y && this->lo.z <= other.hi.z && other.lo.z <= this->hi.z;
  }
};

std::vector<Box> SurfaceBoxes(const TetMesh& mesh, const BoundaryModel& model)
{
  std::vector<Box> boxes(std::size_t(model.numberOfSurfaces));
  for (std::size_t f = 0; f < model.faces.size(); ++f)
  {
    Box& box = boxes[std::size_t(model.surface[f])];
    ++box.faces;
    for (Index v : model.faces[f])
    {
      const glm::dvec3 p = mesh.Point(v);
      box.lo =
        glm::dvec3(std::min(box.lo.x, p.x), std::min(box.lo.y, p.y), std::min(box.lo.z, p.z));
      box.hi =
        glm::dvec3(std::max(box.hi.x, p.x), std::max(box.hi.y, p.y), std::max(box.hi.z, p.z));
    }
  }
  return boxes;
}

std::string DescribeBox(const Box& box)
{
  std::ostringstream s;
  s << box.faces << " triangles, bounding box [" << box.lo.x << ", " << box.hi.x << "] x ["
    << box.lo.y << ", " << box.hi.y << "] x [" << box.lo.z << ", " << box.hi.z << "]";
  return s.str();
}

std::string DescribeSurface(const BoundaryModel& model, const std::vector<Box>& boxes, Index s)
{
  return "boundary surface " + std::to_string(s + 1) + " of " +
    std::to_string(model.numberOfSurfaces) + " (" + DescribeBox(boxes[std::size_t(s)]) + ")";
}

// ---- classification of TetGen's cells -----------------------------------------------------------

/// Builds the error for a failed whole-hull run: tries the surfaces one by one, then the pairs
/// of surfaces whose bounding boxes touch, to name the region that fails.
Status DescribeFailure(const TetMesh& mesh, const BoundaryModel& model,
  const ConvexifyOptions& options, int code, ProgressVisitor* progress, double& seconds)
{
  const std::vector<Box> boxes = SurfaceBoxes(mesh, model);
  const std::string message = DescribeTetGenCode(code, MakeJob(options)) +
    " while tetrahedralizing the gaps between the convex hull and the " +
    std::to_string(model.faces.size()) + " boundary triangles";
  // at most one more time budget in total, and at most 64 more runs
  ConvexifyOptions trial = options;
  const Clock::time_point start = Clock::now();
  int runs = 0;
  const bool resources = code == 1 || code == TetGenBadAlloc || code == TetGenTimeout;
  // TetGen's own self-intersection check of a failing region, as a sentence ("" if none found)
  auto diagnose = [&](const std::vector<Index>& surfaces) -> std::string {
    const double used = std::chrono::duration<double>(Clock::now() - start).count();
    trial.timeLimitSeconds = options.timeLimitSeconds - used;
    if (trial.timeLimitSeconds <= 0.05)
    {
      return "";
    }
    TetGenPlc plc;
    std::vector<Index> localToGlobal;
    MakePlc(mesh, model, surfaces, plc, localToGlobal);
    TetGenOutput found;
    if (RunBounded(plc, trial, found, nullptr, 0.0, 0.0, seconds, true) != TetGenOk ||
      found.faces.empty())
    {
      return "";
    }
    glm::dvec3 at(0.0);
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t v = found.faces[std::size_t(k)];
      if (v >= 0 && v < plc.NumberOfPoints())
      {
        at += glm::dvec3(plc.points[std::size_t(3 * v)], plc.points[std::size_t(3 * v + 1)],
                plc.points[std::size_t(3 * v + 2)]) /
          3.0;
      }
    }
    std::ostringstream s;
    s << "; TetGen's self-intersection check finds " << found.faces.size() / 3
      << " boundary triangles that intersect others (the first near (" << at.x << ", " << at.y
      << ", " << at.z << "))";
    return s.str();
  };
  auto attempt = [&](const std::vector<Index>& surfaces, int& result) {
    const double used = std::chrono::duration<double>(Clock::now() - start).count();
    trial.timeLimitSeconds = options.timeLimitSeconds - used;
    if (trial.timeLimitSeconds <= 0.05 || runs >= 64)
    {
      return false;
    }
    ++runs;
    TetGenPlc plc;
    std::vector<Index> localToGlobal;
    MakePlc(mesh, model, surfaces, plc, localToGlobal);
    TetGenOutput ignored;
    result = RunBounded(plc, trial, ignored, nullptr, 0.0, 0.0, seconds);
    return true;
  };
  if (model.numberOfSurfaces <= 1)
  {
    return Status::Error(message + "; the failing region is the gap around " +
      DescribeSurface(model, boxes, 0) + (resources ? "" : diagnose({})));
  }
  if (!options.localizeFailures)
  {
    return Status::Error(message + " (" + std::to_string(model.numberOfSurfaces) +
      " boundary surfaces)" + (resources ? "" : diagnose({})));
  }
  const std::string ranOut = message +
    "; the time or run budget ran out while locating the "
    "failing one of " +
    std::to_string(model.numberOfSurfaces) + " boundary surfaces";
  for (Index s = 0; s < model.numberOfSurfaces; ++s)
  {
    int alone = TetGenOk;
    if (!attempt({ s }, alone))
    {
      return Status::Error(ranOut);
    }
    if (!Report(progress, 0.72))
    {
      return Status::Aborted();
    }
    if (alone != TetGenOk)
    {
      return Status::Error(message + "; the failing region is the gap around " +
        DescribeSurface(model, boxes, s) + ", which fails on its own: " +
        DescribeTetGenCode(alone, MakeJob(trial)) + (resources ? "" : diagnose({ s })));
    }
  }
  for (Index a = 0; a < model.numberOfSurfaces; ++a)
  {
    for (Index b = a + 1; b < model.numberOfSurfaces; ++b)
    {
      if (!boxes[std::size_t(a)].Touches(boxes[std::size_t(b)]))
      {
        continue;
      }
      int together = TetGenOk;
      if (!attempt({ a, b }, together))
      {
        return Status::Error(ranOut);
      }
      if (!Report(progress, 0.72))
      {
        return Status::Aborted();
      }
      if (together != TetGenOk)
      {
        return Status::Error(message + "; the failing region lies between boundary surfaces " +
          std::to_string(a + 1) + " and " + std::to_string(b + 1) + " of " +
          std::to_string(model.numberOfSurfaces) + " (" + DescribeBox(boxes[std::size_t(a)]) +
          "; " + DescribeBox(boxes[std::size_t(b)]) + "), which fail together: " +
          DescribeTetGenCode(together, MakeJob(trial)) + (resources ? "" : diagnose({ a, b })));
      }
    }
  }
  return Status::Error(message + "; each of the " + std::to_string(model.numberOfSurfaces) +
    " boundary surfaces, and each pair of them, succeeds on its own");
}

// ---- 1. checks ---------------------------------------------------------------------------------

/// Every cell's points have finite coordinates.
Status CheckCoordinates(const TetMesh& mesh)
{
  for (Index t = 0; t < mesh.NumberOfCells(); ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      const glm::dvec3 p = mesh.CellPoint(t, k);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      {
        return Status::Error("point " + std::to_string(mesh.Tets().Vertex(t, k)) + " (of cell " +
          std::to_string(t) + ") has a non-finite coordinate");
      }
    }
  }
  return Status::Ok();
}

/// The first cell with the orientation sign `sign` (-1 or 0), or -1.
Index FirstCellOfSign(const TetMesh& mesh, int sign)
{
  const std::vector<std::int8_t> orientation = mesh.ComputeOrientations();
  for (Index t = 0; t < mesh.NumberOfCells(); ++t)
  {
    if ((sign < 0 && orientation[std::size_t(t)] < 0) ||
      (sign == 0 && orientation[std::size_t(t)] == 0))
    {
      return t;
    }
  }
  return Index(-1);
}

/// The cells' properties (gum::ComputeMeshProperties, progress 0 to 0.12): no inverted,
/// degenerate, non-manifold or folded cells; boundary edges where parts touch add a warning to
/// `result`.
Status CheckCells(TetMesh& mesh, const MeshPropertiesOptions& propertyOptions,
  MeshPropertiesResult& properties, ProgressVisitor* progress, Status& result)
{
  const Index n = mesh.NumberOfCells();
  {
    ScaledProgress sub(progress, 0.0, 0.12);
    const Status st = ComputeMeshProperties(mesh, ScalarView(), propertyOptions, properties, &sub);
    if (st.code == Status::Code::Aborted)
    {
      return st;
    }
    if (!st.HasResult())
    {
      return st;
    }
  }
  if (properties.numberOfInvertedCells > 0)
  {
    return Status::Error(std::to_string(properties.numberOfInvertedCells) + " of " +
      std::to_string(n) + " cells are inverted (negative volume; first: cell " +
      std::to_string(FirstCellOfSign(mesh, -1)) +
      "); flip or remove them first (gumCleanTetrahedra, InvertedCells = Flip or Remove)");
  }
  if (properties.numberOfDegenerateCells > 0)
  {
    return Status::Error(std::to_string(properties.numberOfDegenerateCells) + " of " +
      std::to_string(n) + " cells are degenerate (zero volume; first: cell " +
      std::to_string(FirstCellOfSign(mesh, 0)) + "); remove them first (gumCleanTetrahedra)");
  }
  if (properties.numberOfNonManifoldFaces > 0)
  {
    return Status::Error(std::to_string(properties.numberOfNonManifoldFaces) +
      " faces are shared by more than two cells (non-manifold mesh); the boundary between the "
      "mesh and the gaps is not defined");
  }
  if (properties.numberOfFoldedFaces > 0)
  {
    return Status::Error(std::to_string(properties.numberOfFoldedFaces) +
      " interior faces are folded (both cells on the same side): the mesh overlaps itself");
  }
  if (properties.numberOfNonManifoldBoundaryEdges > 0)
  {
    result.AddWarning("the boundary is not a 2-manifold: " +
      std::to_string(properties.numberOfNonManifoldBoundaryEdges) +
      " boundary edges are shared by more than two boundary faces (parts of the mesh touch "
      "along an edge); convexified anyway");
  }
  return Status::Ok();
}

/// The boundary as a half-edge mesh (OpenMesh): a closed, consistently oriented surface except
/// where parts of the mesh touch along an edge or at a point (a warning in `result`).
Status CheckBoundarySurface(
  const TetMesh& mesh, const BoundaryModel& model, ConvexifyResult& out, Status& result)
{
  std::vector<std::array<Index, 3>> oriented = model.faces;
  for (std::size_t f = 0; f < oriented.size(); ++f)
  {
    auto& t = oriented[f];
    if (Orient3D(
          mesh.Point(t[0]), mesh.Point(t[1]), mesh.Point(t[2]), mesh.Point(model.opposite[f])) > 0)
    {
      std::swap(t[1], t[2]); // outward: the cell lies behind the face
    }
  }
  BoundarySurfaceResult surface;
  const Status st =
    AnalyzeBoundarySurface(mesh.Points(), oriented, BoundarySurfaceOptions(), surface);
  if (!st.HasResult())
  {
    return st;
  }
  out.numberOfNonManifoldBoundaryEdges = surface.numberOfNonManifoldEdges;
  out.numberOfNonManifoldBoundaryVertices = surface.numberOfNonManifoldVertices;
  if (surface.numberOfMisorientedEdges > 0 || surface.numberOfOpenEdges > 0 ||
    surface.numberOfRejectedTriangles > 0 || surface.numberOfDegenerateTriangles > 0)
  {
    return Status::Error("the boundary surface is not closed and consistently oriented (" +
      surface.Describe() + "): the mesh is not a valid tetrahedral mesh");
  }
  if (surface.numberOfNonManifoldVertices > 0 && surface.numberOfNonManifoldEdges == 0)
  {
    const Index k = surface.numberOfNonManifoldVertices;
    result.AddWarning("the boundary is not a 2-manifold: parts of the mesh touch at " +
      std::to_string(k) + (k == 1 ? " point" : " points") + "; convexified anyway");
  }
  return Status::Ok();
}

/// No two boundary points at one position (a crack: unmerged duplicate points).
Status CheckCoincidentBoundaryPoints(const TetMesh& mesh, const BoundaryModel& model)
{
  std::vector<Index> order = model.points;
  auto less = [&](Index a, Index b) {
    const glm::dvec3 p = mesh.Point(a), q = mesh.Point(b);
    return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
  };
  std::sort(order.begin(), order.end(), less);
  Index duplicates = 0, firstA = -1, firstB = -1;
  for (std::size_t k = 1; k < order.size(); ++k)
  {
    if (!less(order[k - 1], order[k]))
    {
      if (duplicates++ == 0)
      {
        firstA = std::min(order[k - 1], order[k]);
        firstB = std::max(order[k - 1], order[k]);
      }
    }
  }
  if (duplicates > 0)
  {
    return Status::Error(std::to_string(duplicates) +
      " boundary points lie at the same position as another boundary point (first: points " +
      std::to_string(firstA) + " and " + std::to_string(firstB) +
      "): the mesh has cracks or duplicate points; merge them first (gumCleanTetrahedra)");
  }
  return Status::Ok();
}

/// Step 1: the checks (coordinates, cells, boundary surface, coincident boundary points) and
/// the boundary model; fills the input's counts and volume into `out`, warnings into `result`.
Status CheckMesh(TetMesh& mesh, const MeshPropertiesOptions& propertyOptions,
  ProgressVisitor* progress, MeshPropertiesResult& properties, BoundaryModel& model,
  ConvexifyResult& out, Status& result)
{
  Status st = CheckCoordinates(mesh);
  if (!st.HasResult())
  {
    return st;
  }
  st = CheckCells(mesh, propertyOptions, properties, progress, result);
  if (!st.HasResult())
  {
    return st;
  }
  out.numberOfBoundaryFaces = properties.numberOfBoundaryFaces;
  out.numberOfBoundarySurfaces = properties.numberOfBoundarySurfaces;
  for (Index t = 0; t < mesh.NumberOfCells(); ++t)
  {
    out.realVolume += mesh.SignedVolume(t);
  }
  BuildBoundaryModel(mesh, model);
  out.numberOfBoundaryPoints = Index(model.points.size());
  st = CheckBoundarySurface(mesh, model, out, result);
  if (!st.HasResult())
  {
    return st;
  }
  return CheckCoincidentBoundaryPoints(mesh, model);
}

// ---- 3. TetGen's result ------------------------------------------------------------------------

/// TetGen kept the input points and returned ids in range; orients every TetGen cell positively
/// (exactly) in `tg` (which `tgMesh` views).
Status CheckTetGenOutput(const TetGenPlc& plc, const std::vector<Index>& localToGlobal,
  TetGenOutput& tg, const TetMesh& tgMesh)
{
  const Index ntg = tgMesh.NumberOfCells();
  const Index ntgPoints = tgMesh.NumberOfPoints();
  for (int k = 0; k < 3 * plc.NumberOfPoints(); ++k)
  {
    if (tg.points[std::size_t(k)] != plc.points[std::size_t(k)])
    {
      return Status::Error("TetGen moved input point " +
        std::to_string(localToGlobal[std::size_t(k / 3)]) + " (internal error)");
    }
  }
  for (std::int64_t v : tg.tets)
  {
    if (v < 0 || v >= ntgPoints)
    {
      return Status::Error("TetGen returned a point id out of range (internal error)");
    }
  }
  for (Index t = 0; t < ntg; ++t)
  {
    const int o = Orient3D(tgMesh.CellPoint(t, 0), tgMesh.CellPoint(t, 1), tgMesh.CellPoint(t, 2),
      tgMesh.CellPoint(t, 3));
    if (o == 0)
    {
      return Status::Error("TetGen produced a flat cell (internal error)");
    }
    if (o < 0)
    {
      std::swap(tg.tets[std::size_t(4 * t + 2)], tg.tets[std::size_t(4 * t + 3)]);
    }
  }
  return Status::Ok();
}

// ---- 4. classification -----------------------------------------------------------------------

/// Labels the TetGen cells on the boundary faces: `label` 1 inside the real mesh (on the real
/// cell's side of the face, exact orientation), 2 outside, 0 not on a boundary face;
/// `constraint[4 t + i]` the boundary face on face i of TetGen cell t, or -1. Every boundary
/// face must separate exactly one inside cell from at most one outside cell.
Status VoteAtBoundaryFaces(const TetMesh& mesh, const BoundaryModel& model, const TetGenPlc& plc,
  const TetGenOutput& tg, const TetMesh& tgMesh, std::vector<Index>& constraint,
  std::vector<std::int8_t>& label)
{
  const Index ntg = tgMesh.NumberOfCells();
  constraint.assign(std::size_t(4 * ntg), -1);
  label.assign(std::size_t(ntg), 0);
  const Index nb = Index(model.faces.size());
  std::vector<std::int8_t> insideMatches(std::size_t(nb), 0), outsideMatches(std::size_t(nb), 0);
  for (Index f = 0; f < nb; ++f)
  {
    std::array<Index, 3> local;
    for (int k = 0; k < 3; ++k)
    {
      local[std::size_t(k)] = plc.triangles[std::size_t(3 * f + k)];
    }
    const glm::dvec3 a = mesh.Point(model.faces[std::size_t(f)][0]);
    const glm::dvec3 b = mesh.Point(model.faces[std::size_t(f)][1]);
    const glm::dvec3 c = mesh.Point(model.faces[std::size_t(f)][2]);
    const int realSide = Orient3D(a, b, c, mesh.Point(model.opposite[std::size_t(f)]));
    for (const Index* it = tgMesh.VertexCellsBegin(local[0]); it != tgMesh.VertexCellsEnd(local[0]);
         ++it)
    {
      const Index t = *it;
      int found = 0, other = -1;
      for (int k = 0; k < 4; ++k)
      {
        const Index v = tg.tets[std::size_t(4 * t + k)];
        if (v == local[0] || v == local[1] || v == local[2])
        {
          ++found;
        }
        else
        {
          other = k;
        }
      }
      if (found != 3)
      {
        continue;
      }
      const int face = TetMesh::FaceOppositeVertex[other];
      constraint[std::size_t(4 * t + face)] = f;
      const int side = Orient3D(a, b, c, tgMesh.CellPoint(t, other));
      const std::int8_t vote = side == realSide ? 1 : 2;
      if (label[std::size_t(t)] != 0 && label[std::size_t(t)] != vote)
      {
        return Status::Error("a TetGen cell lies both inside and outside the mesh (boundary "
                             "face " +
          std::to_string(f) + "): the boundary intersects itself");
      }
      label[std::size_t(t)] = vote;
      (vote == 1 ? insideMatches : outsideMatches)[std::size_t(f)]++;
    }
  }
  for (Index f = 0; f < nb; ++f)
  {
    if (insideMatches[std::size_t(f)] != 1 || outsideMatches[std::size_t(f)] > 1)
    {
      const FaceRef& ref = mesh.BoundaryFaces()[std::size_t(f)];
      return Status::Error("TetGen did not keep boundary face " + std::to_string(ref.face) +
        " of cell " + std::to_string(ref.cell) +
        " as one face between the mesh and a gap (the "
        "boundary probably intersects itself there)");
    }
  }
  return Status::Ok();
}

/// Spreads the labels across faces that are not boundary faces (each region between boundary
/// faces must get one label) and counts the gap regions (label 2) in `gapRegions`.
Status SpreadLabels(const TetMesh& tgMesh, const std::vector<Index>& constraint,
  std::vector<std::int8_t>& label, Index& gapRegions)
{
  const Index ntg = tgMesh.NumberOfCells();
  std::vector<Index> region(std::size_t(ntg), -1);
  std::vector<Index> stack;
  Index regions = 0;
  for (Index seed = 0; seed < ntg; ++seed)
  {
    if (region[std::size_t(seed)] >= 0)
    {
      continue;
    }
    // collect the region, then check that its votes agree
    std::vector<Index> members;
    stack.push_back(seed);
    region[std::size_t(seed)] = regions;
    std::int8_t regionLabel = 0;
    while (!stack.empty())
    {
      const Index t = stack.back();
      stack.pop_back();
      members.push_back(t);
      if (label[std::size_t(t)] != 0)
      {
        if (regionLabel != 0 && regionLabel != label[std::size_t(t)])
        {
          return Status::Error("a region between boundary faces is both inside and outside the "
                               "mesh: the boundary intersects itself or is not closed");
        }
        regionLabel = label[std::size_t(t)];
      }
      for (int i = 0; i < 4; ++i)
      {
        const Index u = tgMesh.Neighbor(t, i);
        if (u >= 0 && constraint[std::size_t(4 * t + i)] < 0 && region[std::size_t(u)] < 0)
        {
          region[std::size_t(u)] = regions;
          stack.push_back(u);
        }
      }
    }
    if (regionLabel == 0)
    {
      return Status::Error("a region of TetGen cells touches no boundary face (internal error)");
    }
    for (Index t : members)
    {
      label[std::size_t(t)] = regionLabel;
    }
    gapRegions += regionLabel == 2;
    ++regions;
  }
  return Status::Ok();
}

/// The TetGen cells inside must fill exactly the real mesh (within `volumeTolerance`).
Status CheckInsideVolume(const TetMesh& tgMesh, const std::vector<std::int8_t>& label,
  double realVolume, double volumeTolerance)
{
  double insideVolume = 0.0;
  for (Index t = 0; t < tgMesh.NumberOfCells(); ++t)
  {
    if (label[std::size_t(t)] == 1)
    {
      insideVolume += tgMesh.SignedVolume(t);
    }
  }
  if (std::abs(insideVolume - realVolume) > volumeTolerance)
  {
    std::ostringstream s;
    s << "the TetGen cells inside the mesh have volume " << insideVolume
      << " but the mesh has volume " << realVolume
      << ": the boundary is not closed or intersects itself";
    return Status::Error(s.str());
  }
  return Status::Ok();
}

/// Step 4: labels every TetGen cell inside (1) or outside (2) the real mesh (`tgMesh` gets its
/// adjacency), counts the gap regions in `out` and checks the inside volume; Aborted when the
/// visitor stops it (at 0.8).
Status ClassifyTetGenCells(const TetMesh& mesh, const BoundaryModel& model, const TetGenPlc& plc,
  const TetGenOutput& tg, double volumeTolerance, ProgressVisitor* progress, TetMesh& tgMesh,
  std::vector<std::int8_t>& label, ConvexifyResult& out)
{
  Status st = tgMesh.BuildAdjacency();
  if (!st.HasResult() || tgMesh.NumberOfNonManifoldFaces() > 0)
  {
    return Status::Error("TetGen's tetrahedralization is not conforming (internal error)");
  }
  tgMesh.BuildVertexCells();
  std::vector<Index> constraint;
  st = VoteAtBoundaryFaces(mesh, model, plc, tg, tgMesh, constraint, label);
  if (st.HasResult())
  {
    st = SpreadLabels(tgMesh, constraint, label, out.numberOfGapRegions);
  }
  if (!st.HasResult())
  {
    return st;
  }
  if (!Report(progress, 0.8))
  {
    return Status::Aborted();
  }
  return CheckInsideVolume(tgMesh, label, out.realVolume, volumeTolerance);
}

// ---- imaginary cells and new points ------------------------------------------------------------

/// The outside TetGen cells become the imaginary cells (input point ids, new points after the
/// np input points, in order of first use); adds their volume.
void CollectImaginaryCells(const TetGenOutput& tg, const TetMesh& tgMesh,
  const std::vector<std::int8_t>& label, const std::vector<Index>& localToGlobal, Index nLocal,
  Index np, ConvexifyResult& out)
{
  const Index ntg = tgMesh.NumberOfCells();
  std::vector<Index> newId(std::size_t(tgMesh.NumberOfPoints() - nLocal), -1);
  for (Index t = 0; t < ntg; ++t)
  {
    if (label[std::size_t(t)] != 2)
    {
      continue;
    }
    std::array<Index, 4> ids;
    for (int k = 0; k < 4; ++k)
    {
      const Index v = tg.tets[std::size_t(4 * t + k)];
      if (v < nLocal)
      {
        ids[std::size_t(k)] = localToGlobal[std::size_t(v)];
      }
      else
      {
        Index& id = newId[std::size_t(v - nLocal)];
        if (id < 0)
        {
          id = np + out.NumberOfNewPoints();
          const glm::dvec3 p = tgMesh.Point(v);
          out.newPoints.insert(out.newPoints.end(), { p.x, p.y, p.z });
        }
        ids[std::size_t(k)] = id;
      }
    }
    out.imaginaryTets.insert(out.imaginaryTets.end(), ids.begin(), ids.end());
    out.imaginaryVolume += tgMesh.SignedVolume(t);
  }
}

/// No more Steiner points than ConvexifyOptions::maxSteinerPoints allows.
Status CheckSteinerPoints(const ConvexifyOptions& options, const ConvexifyResult& out)
{
  const Index nNew = out.NumberOfNewPoints();
  if (options.maxSteinerPoints >= 0 && nNew > options.maxSteinerPoints)
  {
    std::ostringstream s;
    s << "the gaps need " << nNew
      << " Steiner points inside them (allowed: " << options.maxSteinerPoints
      << "); the first is at (" << out.newPoints[0] << ", " << out.newPoints[1] << ", "
      << out.newPoints[2]
      << "), in a gap that cannot be tetrahedralized without one (e.g. a Schoenhardt polyhedron)";
    return Status::Error(s.str());
  }
  return Status::Ok();
}

using Weights = std::vector<std::pair<Index, double>>;

/// Per new point: the points joined to it by an edge of an imaginary cell (with repeats).
std::vector<std::vector<Index>> NewPointNeighbours(const ConvexifyResult& out, Index np)
{
  std::vector<std::vector<Index>> neighbours(static_cast<std::size_t>(out.NumberOfNewPoints()));
  const Index ni = out.NumberOfImaginaryCells();
  for (Index t = 0; t < ni; ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      const Index v = out.imaginaryTets[std::size_t(4 * t + k)];
      if (v < np)
      {
        continue;
      }
      for (int j = 0; j < 4; ++j)
      {
        if (j != k)
        {
          neighbours[std::size_t(v - np)].push_back(out.imaginaryTets[std::size_t(4 * t + j)]);
        }
      }
    }
  }
  return neighbours;
}

/// The inverse-squared-distance weights of new point np + k over its neighbours `list`
/// (sorted, distinct): over its original neighbours when it has any, else over its resolved new
/// neighbours, their weights composed. Empty when no neighbour is usable yet.
template <class Position>
Weights InverseDistanceWeights(Index k, Index np, const std::vector<Index>& list,
  const std::vector<Weights>& stencil, const Position& position)
{
  bool anyOriginal = false;
  for (Index v : list)
  {
    anyOriginal = anyOriginal || v < np;
  }
  Weights combined;
  double total = 0.0;
  const glm::dvec3 p = position(np + k);
  for (Index v : list)
  {
    if (anyOriginal ? v >= np : (v >= np && stencil[std::size_t(v - np)].empty()))
    {
      continue;
    }
    const glm::dvec3 d = position(v) - p;
    const double w = 1.0 / std::max(d.x * d.x + d.y * d.y + d.z * d.z, 1e-300);
    total += w;
    if (v < np)
    {
      combined.emplace_back(v, w);
    }
    else
    {
      for (const auto& entry : stencil[std::size_t(v - np)])
      {
        combined.emplace_back(entry.first, w * entry.second);
      }
    }
  }
  std::sort(combined.begin(), combined.end());
  Weights merged;
  for (const auto& entry : combined)
  {
    if (!merged.empty() && merged.back().first == entry.first)
    {
      merged.back().second += entry.second / total;
    }
    else
    {
      merged.emplace_back(entry.first, entry.second / total);
    }
  }
  return merged;
}

/// The stencils of the new points (inverse squared distance over edge neighbours; new points
/// whose neighbours are all new take their neighbours' weights, composed), into `out`.
Status BuildNewPointStencils(const TetMesh& mesh, ConvexifyResult& out)
{
  const Index np = mesh.NumberOfPoints();
  const Index nNew = out.NumberOfNewPoints();
  std::vector<std::vector<Index>> neighbours = NewPointNeighbours(out, np);
  auto position = [&](Index id) {
    return id < np ? mesh.Point(id)
                   : glm::dvec3(out.newPoints[std::size_t(3 * (id - np))],
                       out.newPoints[std::size_t(3 * (id - np) + 1)],
                       out.newPoints[std::size_t(3 * (id - np) + 2)]);
  };
  std::vector<Weights> stencil(static_cast<std::size_t>(nNew));
  bool progressMade = true;
  Index resolved = 0;
  while (resolved < nNew && progressMade)
  {
    progressMade = false;
    for (Index k = 0; k < nNew; ++k)
    {
      auto& list = neighbours[std::size_t(k)];
      if (!stencil[std::size_t(k)].empty())
      {
        continue;
      }
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
      Weights merged = InverseDistanceWeights(k, np, list, stencil, position);
      if (merged.empty())
      {
        continue;
      }
      stencil[std::size_t(k)] = merged;
      ++resolved;
      progressMade = true;
    }
  }
  if (resolved < nNew)
  {
    return Status::Error(
      "a group of new points is not connected to any original point (internal error)");
  }
  out.newPointOffsets.assign(1, 0);
  for (Index k = 0; k < nNew; ++k)
  {
    for (const auto& entry : stencil[std::size_t(k)])
    {
      out.newPointIds.push_back(entry.first);
      out.newPointWeights.push_back(entry.second);
    }
    out.newPointOffsets.push_back(Index(out.newPointIds.size()));
  }
  return Status::Ok();
}

// ---- 5. validation ---------------------------------------------------------------------------

/// The new points lie inside the hull; the mesh with the imaginary cells is convex (progress
/// 0.85 to 0.99) and fills the hull's volume. Aborted when the visitor stops it.
Status ValidateConvexified(const TetMesh& mesh, const ConvexHullResult& hull,
  const MeshPropertiesOptions& propertyOptions, double volumeTolerance, ProgressVisitor* progress,
  const ConvexifyResult& out)
{
  for (Index k = 0; k < out.NumberOfNewPoints(); ++k)
  {
    const glm::dvec3 p(out.newPoints[std::size_t(3 * k)], out.newPoints[std::size_t(3 * k + 1)],
      out.newPoints[std::size_t(3 * k + 2)]);
    if (ClassifyAgainstHull(mesh.Points(), hull, p) > 0)
    {
      return Status::Error("TetGen added a point outside the convex hull (internal error)");
    }
  }
  ConvexifiedMesh combined;
  AssembleConvexified(mesh, ScalarView(), out, combined);
  TetMesh check = combined.View();
  MeshPropertiesResult checked;
  ScaledProgress sub(progress, 0.85, 0.99);
  const Status st = ComputeMeshProperties(check, ScalarView(), propertyOptions, checked, &sub);
  if (st.code == Status::Code::Aborted)
  {
    return Status::Aborted();
  }
  if (!st.HasResult())
  {
    return Status::Error("validation failed: " + st.message);
  }
  if (!checked.isConvex)
  {
    std::ostringstream s;
    s << "validation failed: the convexified mesh is not convex (" << checked.numberOfComponents
      << " components, " << checked.numberOfBoundarySurfaces << " boundary surfaces, "
      << checked.NumberOfNonConvexEdges() << " non-convex edges, "
      << checked.numberOfNonManifoldFaces << " non-manifold faces, " << checked.numberOfFoldedFaces
      << " folded faces, " << checked.numberOfInvertedCells << " inverted and "
      << checked.numberOfDegenerateCells << " degenerate cells)";
    return Status::Error(s.str());
  }
  const double total = out.realVolume + out.imaginaryVolume;
  if (std::abs(total - out.hullVolume) > volumeTolerance)
  {
    std::ostringstream s;
    s << "validation failed: the convexified mesh has volume " << total
      << " but the convex hull has volume " << out.hullVolume;
    return Status::Error(s.str());
  }
  return Status::Ok();
}

} // namespace

Status Convexify(
  TetMesh& mesh, const ConvexifyOptions& options, ConvexifyResult& out, ProgressVisitor* progress)
{
  out = ConvexifyResult();
  if (!(options.timeLimitSeconds > 0.0))
  {
    return Status::Error("the time limit must be positive");
  }
  Status st = mesh.Validate();
  if (!st.HasResult())
  {
    return st;
  }
  const Index n = mesh.NumberOfCells();
  const Index np = mesh.NumberOfPoints();
  out.numberOfInputPoints = np;
  out.numberOfRealCells = n;
  if (n == 0)
  {
    return Status::Error("the mesh has no cells");
  }

  // ---- 1. checks -----------------------------------------------------------------------------
  MeshPropertiesOptions propertyOptions;
  propertyOptions.gradients = false;
  MeshPropertiesResult properties;
  BoundaryModel model;
  Status result;
  st = CheckMesh(mesh, propertyOptions, progress, properties, model, out, result);
  if (!st.HasResult())
  {
    return st;
  }
  if (!Report(progress, 0.14))
  {
    return Status::Aborted();
  }

  // ---- 2. convex hull --------------------------------------------------------------------------
  ConvexHullResult hull;
  st = ComputeConvexHull(mesh.Points(), model.points, hull);
  if (!st.HasResult())
  {
    return st;
  }
  out.numberOfHullVertices = Index(hull.vertices.size());
  out.numberOfHullTriangles = Index(hull.triangles.size());
  out.hullVolume = hull.volume;
  if (properties.isConvex)
  {
    out.alreadyConvex = true;
    out.imaginaryVolume = 0.0;
    out.validated = options.validate;
    Report(progress, 1.0);
    return result;
  }
  if (!Report(progress, 0.2))
  {
    return Status::Aborted();
  }

  // ---- 3. TetGen -------------------------------------------------------------------------------
  TetGenPlc plc;
  std::vector<Index> localToGlobal;
  MakePlc(mesh, model, {}, plc, localToGlobal);
  const int nLocal = plc.NumberOfPoints();
  if (!options.isolate)
  {
    // TetGen in this process has no bounds and corrupted its heap (free(): invalid pointer in
    // its memory pool, then SIGSEGV/SIGABRT) on interpenetrating tets (issue 14): intersecting
    // boundary triangles are an error before it runs; in its child process they are its own
    const Status crossing = CheckBoundaryDoesNotCross(plc, localToGlobal);
    if (!crossing.HasResult())
    {
      return crossing;
    }
  }
  TetGenOutput tg;
  const int code = RunBounded(plc, options, tg, progress, 0.2, 0.7, out.tetgenSeconds);
  if (code == TetGenAborted)
  {
    return Status::Aborted();
  }
  // (on an error `out` keeps only the input's size and the time TetGen took)
  auto fail = [&](const Status& failure) {
    const double seconds = out.tetgenSeconds;
    out = ConvexifyResult();
    out.numberOfInputPoints = np;
    out.numberOfRealCells = n;
    out.tetgenSeconds = seconds;
    return failure;
  };
  if (code != TetGenOk)
  {
    return fail(DescribeFailure(mesh, model, options, code, progress, out.tetgenSeconds));
  }
  const Index ntg = Index(tg.tets.size() / 4);
  const Index ntgPoints = Index(tg.points.size() / 3);
  out.numberOfTetGenCells = ntg;
  TetMesh tgMesh(PointView(tg.points.data(), ntgPoints), TetView(tg.tets.data(), ntg));
  st = CheckTetGenOutput(plc, localToGlobal, tg, tgMesh);
  if (!st.HasResult())
  {
    return fail(st);
  }
  if (!Report(progress, 0.72))
  {
    return Status::Aborted();
  }

  // ---- 4. classification -----------------------------------------------------------------------
  std::vector<std::int8_t> label; // per TetGen cell: 0 unknown, 1 inside, 2 outside (imaginary)
  const double volumeTolerance = 1e-9 * out.hullVolume;
  st = ClassifyTetGenCells(mesh, model, plc, tg, volumeTolerance, progress, tgMesh, label, out);
  if (st.code == Status::Code::Aborted)
  {
    return st;
  }
  if (!st.HasResult())
  {
    return fail(st);
  }

  // ---- imaginary cells and new points --------------------------------------------------------
  CollectImaginaryCells(tg, tgMesh, label, localToGlobal, nLocal, np, out);
  st = CheckSteinerPoints(options, out);
  if (st.HasResult() && out.NumberOfNewPoints() > 0)
  {
    st = BuildNewPointStencils(mesh, out);
  }
  if (!st.HasResult())
  {
    return fail(st);
  }
  if (!Report(progress, 0.85))
  {
    return Status::Aborted();
  }

  // ---- 5. validation ---------------------------------------------------------------------------
  if (options.validate)
  {
    st = ValidateConvexified(mesh, hull, propertyOptions, volumeTolerance, progress, out);
    if (st.code == Status::Code::Aborted)
    {
      return st;
    }
    if (!st.HasResult())
    {
      return fail(st);
    }
    out.validated = true;
  }
  Report(progress, 1.0);
  return result;
}

void AssembleConvexified(const TetMesh& mesh, const ScalarView& scalars,
  const ConvexifyResult& result, ConvexifiedMesh& out)
{
  out = ConvexifiedMesh();
  const Index np = mesh.NumberOfPoints();
  const Index n = mesh.NumberOfCells();
  out.points.reserve(std::size_t(3 * np) + result.newPoints.size());
  for (Index p = 0; p < np; ++p)
  {
    const glm::dvec3 x = mesh.Point(p);
    out.points.insert(out.points.end(), { x.x, x.y, x.z });
  }
  out.points.insert(out.points.end(), result.newPoints.begin(), result.newPoints.end());
  out.tets.reserve(std::size_t(4 * n) + result.imaginaryTets.size());
  for (Index t = 0; t < n; ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      out.tets.push_back(mesh.Tets().Vertex(t, k));
    }
  }
  out.tets.insert(out.tets.end(), result.imaginaryTets.begin(), result.imaginaryTets.end());
  out.imaginary.assign(std::size_t(n), 0);
  out.imaginary.resize(std::size_t(n + result.NumberOfImaginaryCells()), 1);
  if (!scalars.Empty() && scalars.Size() == np)
  {
    out.scalars.resize(std::size_t(np + result.NumberOfNewPoints()));
    for (Index p = 0; p < np; ++p)
    {
      out.scalars[std::size_t(p)] = scalars[p];
    }
    for (Index k = 0; k < result.NumberOfNewPoints(); ++k)
    {
      double s = 0.0;
      for (Index e = result.newPointOffsets[std::size_t(k)];
           e < result.newPointOffsets[std::size_t(k + 1)]; ++e)
      {
        s += result.newPointWeights[std::size_t(e)] * scalars[result.newPointIds[std::size_t(e)]];
      }
      out.scalars[std::size_t(np + k)] = s;
    }
  }
}

} // namespace gum
