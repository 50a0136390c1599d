// SPDX-License-Identifier: BSD-3-Clause
#include "SortOracle.h"

#include "gum/Parallel.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

namespace gum
{

SortOracle::SortOracle(const TetMesh& mesh) : Mesh(mesh), TheWalker(new RayWalker(mesh)) {}

SortOracle::~SortOracle() = default;

Status SortOracle::Prepare(ProgressVisitor* progress)
{
  Status st = this->TheWalker->Prepare(progress);
  if (!st.HasResult())
  {
    return st;
  }
  const Index np = this->Mesh.NumberOfPoints();
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (Index p = 0; p < np; ++p)
  {
    const glm::dvec3 x = this->Mesh.Point(p);
    lo = glm::min(lo, x);
    hi = glm::max(hi, x);
  }
  this->Diagonal = np > 0 ? glm::length(hi - lo) : 0.0;
  this->Center = np > 0 ? 0.5 * (lo + hi) : glm::dvec3(0.0);
  this->Prepared = true;
  return st;
}

Status SortOracle::Trace(const Camera& camera, const SortOracleOptions& options,
  RayCellSequences& out, ProgressVisitor* progress) const
{
  out = RayCellSequences();
  if (!this->Prepared)
  {
    return Status::Error("the oracle is not prepared");
  }
  if (options.pixelStride < 1 || camera.width < 1 || camera.height < 1)
  {
    return Status::Error("the pixel stride and the image size must be at least 1");
  }
  const int stride = options.pixelStride;
  out.stride = stride;
  out.width = (camera.width + stride - 1) / stride;
  out.height = (camera.height + stride - 1) / stride;
  const double minimum = options.minimumSegment * this->Diagonal;
  const double back = glm::length(camera.position - this->Center) + this->Diagonal + 1.0;
  std::vector<std::vector<Index>> rowCells(std::size_t(out.height));
  std::vector<std::vector<Index>> rowCounts(std::size_t(out.height));
  std::atomic<Index> stuck{ 0 };
  std::atomic<bool> stop{ false };
  auto body = [&](Index begin, Index end) {
    std::vector<RaySegment> segments;
    WalkStatistics walk;
    for (Index row = begin; row < end && !stop.load(); ++row)
    {
      std::vector<Index>& cells = rowCells[row];
      std::vector<Index>& counts = rowCounts[row];
      counts.assign(std::size_t(out.width), 0);
      const int j = int(row) * stride;
      for (int column = 0; column < out.width; ++column)
      {
        glm::dvec3 origin, direction;
        camera.Ray(column * stride, j, origin, direction);
        double tMin = 0.0;
        if (camera.parallel)
        {
          // the whole line: start well behind the mesh's bounding sphere
          origin -= back * direction;
        }
        this->TheWalker->Walk(
          origin, direction, tMin, std::numeric_limits<double>::infinity(), segments, &walk);
        Index k = 0;
        for (const RaySegment& s : segments)
        {
          if (s.tOut - s.tIn > minimum)
          {
            cells.push_back(s.cell);
            ++k;
          }
        }
        counts[column] = k;
      }
    }
    stuck += walk.stuck + walk.truncated;
  };
  if (options.parallel)
  {
    ParallelFor(out.height, body, 4);
  }
  else
  {
    body(0, out.height);
  }
  if (progress && !progress->Progress(1.0))
  {
    out = RayCellSequences();
    return Status::Aborted();
  }
  out.offsets.reserve(std::size_t(out.NumberOfRays() + 1));
  out.offsets.push_back(0);
  for (int row = 0; row < out.height; ++row)
  {
    out.cells.insert(out.cells.end(), rowCells[row].begin(), rowCells[row].end());
    for (Index c : rowCounts[row])
    {
      out.offsets.push_back(out.offsets.back() + c);
    }
  }
  out.stuckWalks = stuck.load();
  if (out.stuckWalks > 0)
  {
    return Status::Warn(std::to_string(out.stuckWalks) +
      " ray walks could not be finished (inconsistent mesh): those sequences may be incomplete");
  }
  return Status::Ok();
}

Status SortOracle::Count(const RayCellSequences& sequences, Index numberOfCells,
  const std::vector<Index>& order, bool frontToBack, const std::vector<SortCluster>& clusters,
  SortOracleReport& report, std::vector<std::uint8_t>* violated)
{
  report = SortOracleReport();
  // key[c]: back-to-front position of c (cluster members share their cluster's), -1 if absent
  std::vector<Index> key(std::size_t(numberOfCells), -1);
  const Index m = Index(order.size());
  for (Index r = 0; r < m; ++r)
  {
    const Index c = order[r];
    if (c < 0 || c >= numberOfCells)
    {
      return Status::Error(
        "the order names cell " + std::to_string(c) + " of " + std::to_string(numberOfCells));
    }
    key[c] = frontToBack ? m - 1 - r : r;
  }
  for (const SortCluster& cluster : clusters)
  {
    if (cluster.begin < 0 || cluster.size < 0 || cluster.begin + cluster.size > m)
    {
      return Status::Error("a cluster lies outside the order");
    }
    const Index shared = frontToBack ? m - cluster.begin - cluster.size : cluster.begin;
    for (Index r = cluster.begin; r < cluster.begin + cluster.size; ++r)
    {
      key[order[r]] = shared;
    }
  }
  const Index rays = sequences.NumberOfRays();
  if (violated)
  {
    violated->assign(std::size_t(rays), 0);
  }
  report.pixels = rays;
  report.stuckWalks = sequences.stuckWalks;
  for (Index ray = 0; ray < rays; ++ray)
  {
    Index previous = -1; // key of the nearer kept cell
    Index kept = 0;
    bool bad = false;
    for (Index k = sequences.offsets[ray]; k < sequences.offsets[ray + 1]; ++k)
    {
      const Index c = sequences.cells[k];
      const Index position = c >= 0 && c < numberOfCells ? key[c] : -1;
      if (position < 0)
      {
        ++report.skippedSegments;
        continue;
      }
      if (kept > 0)
      {
        // front to back along the ray, back-to-front positions must not increase
        if (position > previous)
        {
          ++report.violatedPairs;
          bad = true;
        }
        else if (position == previous)
        {
          ++report.exemptPairs;
        }
      }
      previous = position;
      ++kept;
    }
    report.pixelsHit += kept > 0;
    report.pixelsOrdered += kept > 1;
    report.violatedPixels += bad;
    if (violated && bad)
    {
      (*violated)[ray] = 1;
    }
  }
  return Status::Ok();
}

Status SortOracle::Check(const Camera& camera, const VisibilitySortResult& result, bool frontToBack,
  const SortOracleOptions& options, SortOracleReport& report) const
{
  report = SortOracleReport();
  RayCellSequences sequences;
  Status st = this->Trace(camera, options, sequences);
  if (!st.HasResult())
  {
    return st;
  }
  Status counted = Count(
    sequences, this->Mesh.NumberOfCells(), result.order, frontToBack, result.clusters, report);
  if (!counted.HasResult())
  {
    return counted;
  }
  return st;
}

} // namespace gum
