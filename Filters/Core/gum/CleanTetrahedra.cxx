// SPDX-License-Identifier: BSD-3-Clause
#include "gum/CleanTetrahedra.h"

#include "gum/Predicates.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>
#include <unordered_map>

namespace gum
{

double NormalisedVolume(
  const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d)
{
  const glm::dvec3 e[6] = { b - a, c - a, d - a, c - b, d - b, d - c };
  double l2 = 0.0;
  for (const glm::dvec3& v : e)
  {
    l2 = std::max(l2, glm::dot(v, v));
  }
  if (l2 == 0.0)
  {
    return 0.0;
  }
  const double lmax = std::sqrt(l2);
  return std::sqrt(2.0) * std::abs(glm::dot(glm::cross(e[0], e[1]), e[2])) / (lmax * lmax * lmax);
}

namespace
{
/// Maps every point to the representative (smallest id) of its cluster.
Status MergePoints(const PointView& pts, double relTol, std::vector<Index>& rep, Index& merged,
  ProgressReporter& reporter)
{
  const Index np = pts.Size();
  rep.resize(np);
  merged = 0;
  glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
  for (Index p = 0; p < np; ++p)
  {
    const glm::dvec3 x = pts[p];
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
    {
      return Status::Error("point " + std::to_string(p) + " has a NaN or infinite coordinate");
    }
    lo = glm::min(lo, x);
    hi = glm::max(hi, x);
  }
  const double tol = np > 0 ? relTol * glm::length(hi - lo) : 0.0;
  if (tol <= 0.0)
  {
    // exact: sort ids by coordinates, equal runs merge into their smallest id
    std::vector<Index> order(np);
    std::iota(order.begin(), order.end(), Index(0));
    auto less = [&](Index a, Index b) {
      const glm::dvec3 pa = pts[a], pb = pts[b];
      if (pa.x != pb.x)
        return pa.x < pb.x;
      if (pa.y != pb.y)
        return pa.y < pb.y;
      if (pa.z != pb.z)
        return pa.z < pb.z;
      return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    for (Index k = 0; k < np;)
    {
      Index e = k + 1;
      while (e < np && pts[order[e]] == pts[order[k]])
      {
        ++e;
      }
      for (Index q = k; q < e; ++q)
      {
        rep[order[q]] = order[k]; // order[k] is the smallest id of the run (ties sorted by id)
      }
      merged += e - k - 1;
      k = e;
    }
    return Status::Ok();
  }
  // tolerance: uniform hash grid of cell size tol; a point joins the first earlier
  // representative within tol among the 27 neighbouring grid cells
  struct KeyHash
  {
    std::size_t operator()(const std::array<std::int64_t, 3>& k) const
    {
      return std::size_t(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<Index>, KeyHash> grid;
  grid.reserve(std::size_t(np));
  const double tol2 = tol * tol;
  for (Index p = 0; p < np; ++p)
  {
    if (!reporter.Tick(std::size_t(p)))
    {
      return Status::Aborted();
    }
    const glm::dvec3 x = pts[p];
    const std::array<std::int64_t, 3> key = { std::int64_t(std::floor((x.x - lo.x) / tol)),
      std::int64_t(std::floor((x.y - lo.y) / tol)), std::int64_t(std::floor((x.z - lo.z) / tol)) };
    Index found = -1;
    for (int dz = -1; dz <= 1 && found < 0; ++dz)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dx = -1; dx <= 1 && found < 0; ++dx)
        {
          auto it = grid.find({ key[0] + dx, key[1] + dy, key[2] + dz });
          if (it == grid.end())
            continue;
          for (Index r : it->second)
          {
            const glm::dvec3 d = pts[r] - x;
            if (glm::dot(d, d) <= tol2)
            {
              found = r;
              break;
            }
          }
        }
    if (found >= 0)
    {
      rep[p] = found;
      ++merged;
    }
    else
    {
      rep[p] = p;
      grid[key].push_back(p);
    }
  }
  return Status::Ok();
}
/// Marks in `drop` every cell on the same four points as an earlier cell (any order) and
/// counts them in `duplicates`. Buckets the cells by their smallest point id (counting sort,
/// O(n + np)), then sorts each small bucket by the other three.
void MarkDuplicateCells(const std::vector<std::array<Index, 4>>& kept, Index np,
  std::vector<char>& drop, Index& duplicates)
{
  struct Key
  {
    std::array<Index, 3> rest;
    Index cell;
    bool operator<(const Key& o) const
    {
      return rest < o.rest || (rest == o.rest && cell < o.cell);
    }
  };
  std::vector<Index> start(np + 1, 0);
  std::vector<std::array<Index, 4>> sorted(kept.size());
  for (std::size_t c = 0; c < kept.size(); ++c)
  {
    sorted[c] = kept[c];
    std::sort(sorted[c].begin(), sorted[c].end());
    ++start[sorted[c][0] + 1];
  }
  for (Index p = 0; p < np; ++p)
  {
    start[p + 1] += start[p];
  }
  std::vector<Key> keys(kept.size());
  {
    std::vector<Index> cursor(start.begin(), start.end() - 1);
    for (std::size_t c = 0; c < kept.size(); ++c)
    {
      keys[cursor[sorted[c][0]]++] = { { sorted[c][1], sorted[c][2], sorted[c][3] }, Index(c) };
    }
  }
  for (Index p = 0; p < np; ++p)
  {
    Key* b = keys.data() + start[p];
    Key* e = keys.data() + start[p + 1];
    if (e - b < 2)
    {
      continue;
    }
    std::sort(b, e);
    for (Key* k = b + 1; k < e; ++k)
    {
      if (k->rest == (k - 1)->rest)
      {
        drop[std::size_t(k->cell)] = 1; // the later cell of an equal run
        ++duplicates;
      }
    }
  }
}
} // namespace

Status CleanTetrahedra(
  const TetMesh& mesh, const CleanOptions& options, CleanResult& out, ProgressVisitor* progress)
{
  out = CleanResult();
  Status valid = mesh.Validate();
  if (!valid.HasResult())
  {
    return valid;
  }
  const Index n = mesh.NumberOfCells();
  const Index np = mesh.NumberOfPoints();
  const PointView& pts = mesh.Points();
  if (!(options.mergeTolerance >= 0.0) || !(options.degenerateTolerance >= 0.0))
  {
    return Status::Error("tolerances must be finite and >= 0");
  }

  ProgressReporter mergeReporter(progress, std::size_t(np), 0.0, 0.3);
  std::vector<Index> rep;
  Status st = MergePoints(pts, options.mergeTolerance, rep, out.mergedPoints, mergeReporter);
  if (!st.HasResult())
  {
    out = CleanResult();
    return st;
  }

  // cells: collapsed -> exact orientation -> near-degenerate
  ProgressReporter cellReporter(progress, std::size_t(n), 0.3, 0.8);
  std::vector<std::array<Index, 4>> kept;
  std::vector<Index> keptFrom;
  kept.reserve(std::size_t(n));
  keptFrom.reserve(std::size_t(n));
  for (Index t = 0; t < n; ++t)
  {
    if (!cellReporter.Tick(std::size_t(t)))
    {
      out = CleanResult();
      return Status::Aborted();
    }
    std::array<Index, 4> v = { rep[mesh.Tets().Vertex(t, 0)], rep[mesh.Tets().Vertex(t, 1)],
      rep[mesh.Tets().Vertex(t, 2)], rep[mesh.Tets().Vertex(t, 3)] };
    if (v[0] == v[1] || v[0] == v[2] || v[0] == v[3] || v[1] == v[2] || v[1] == v[3] ||
      v[2] == v[3])
    {
      ++out.collapsedCells;
      continue;
    }
    const glm::dvec3 p[4] = { pts[v[0]], pts[v[1]], pts[v[2]], pts[v[3]] };
    const int o = Orient3D(p[0], p[1], p[2], p[3]);
    if (o == 0 || NormalisedVolume(p[0], p[1], p[2], p[3]) <= options.degenerateTolerance)
    {
      ++out.degenerateCells;
      continue;
    }
    if (o < 0)
    {
      ++out.invertedCells;
      if (options.inverted == InvertedPolicy::Remove)
      {
        continue;
      }
      if (options.inverted == InvertedPolicy::Flip)
      {
        std::swap(v[1], v[2]);
      }
    }
    kept.push_back(v);
    keptFrom.push_back(t);
  }

  // duplicate cells: same sorted point set as an earlier cell
  std::vector<char> drop(kept.size(), 0);
  if (options.removeDuplicateCells && kept.size() > 1)
  {
    MarkDuplicateCells(kept, np, drop, out.duplicateCells);
  }
  if (progress && !progress->Progress(0.9))
  {
    out = CleanResult();
    return Status::Aborted();
  }

  // renumber points: keep used ones (or all representatives), in input order
  std::vector<Index> newId(np, -1);
  std::vector<char> used(np, 0);
  for (std::size_t c = 0; c < kept.size(); ++c)
  {
    if (!drop[c])
    {
      for (Index v : kept[c])
      {
        used[v] = 1;
      }
    }
  }
  for (Index p = 0; p < np; ++p)
  {
    const bool isRep = rep[p] == p;
    if (isRep && (used[p] || !options.removeUnusedPoints))
    {
      newId[p] = Index(out.pointMap.size());
      out.pointMap.push_back(p);
    }
    else if (isRep)
    {
      ++out.unusedPoints;
    }
  }
  out.tets.reserve(kept.size() * 4);
  out.cellMap.reserve(kept.size());
  for (std::size_t c = 0; c < kept.size(); ++c)
  {
    if (drop[c])
    {
      continue;
    }
    for (Index v : kept[c])
    {
      out.tets.push_back(newId[v]);
    }
    out.cellMap.push_back(keptFrom[c]);
  }

  Status result;
  if (out.invertedCells > 0 && 2 * out.invertedCells > n - out.collapsedCells - out.degenerateCells)
  {
    result.AddWarning(std::to_string(out.invertedCells) + " of " + std::to_string(n) +
      " cells are inverted: the input probably uses the opposite vertex order; consider the "
      "Flip policy for inverted cells");
  }
  return result;
}

} // namespace gum
