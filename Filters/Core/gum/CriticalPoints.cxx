// SPDX-License-Identifier: BSD-3-Clause
// Critical points of uniform grids (thesis §5.2.1); see CriticalPoints.h.
#include "gum/CriticalPoints.h"

#include "gum/Parallel.h"

#include <algorithm>
#include <numeric>

namespace gum
{

namespace
{

LinkGraph MakeLink(LinkKind kind)
{
  LinkGraph g;
  auto cycle = [&g]() {
    const int n = int(g.offsets.size());
    for (int a = 0; a < n; ++a)
    {
      g.edges.push_back({ { a, (a + 1) % n } });
    }
  };
  switch (kind)
  {
    case LinkKind::Line2:
      g.offsets = { { { 1, 0, 0 } }, { { -1, 0, 0 } } };
      break;
    case LinkKind::Square4:
      // E, N, W, S: the boundary of the 4 triangles of a vertex that no diagonal touches
      g.offsets = { { { 1, 0, 0 } }, { { 0, 1, 0 } }, { { -1, 0, 0 } }, { { 0, -1, 0 } } };
      cycle();
      break;
    case LinkKind::Ring8:
      // the ring E, NE, N, NW, W, SW, S, SE: boundary of the 8 triangles of a vertex on diagonals
      g.offsets = { { { 1, 0, 0 } }, { { 1, 1, 0 } }, { { 0, 1, 0 } }, { { -1, 1, 0 } },
        { { -1, 0, 0 } }, { { -1, -1, 0 } }, { { 0, -1, 0 } }, { { 1, -1, 0 } } };
      cycle();
      break;
    case LinkKind::Octahedron6:
    case LinkKind::Cuboctahedron18:
    {
      // nodes 0-5: axis neighbours +x, -x, +y, -y, +z, -z
      for (int a = 0; a < 3; ++a)
      {
        for (int s : { 1, -1 })
        {
          std::array<int, 3> o{ { 0, 0, 0 } };
          o[a] = s;
          g.offsets.push_back(o);
        }
      }
      if (kind == LinkKind::Cuboctahedron18)
      {
        // nodes 6-17: the 12 face-diagonal neighbours
        for (int a = 0; a < 3; ++a)
        {
          for (int b = a + 1; b < 3; ++b)
          {
            for (int sa : { 1, -1 })
            {
              for (int sb : { 1, -1 })
              {
                std::array<int, 3> o{ { 0, 0, 0 } };
                o[a] = sa;
                o[b] = sb;
                g.offsets.push_back(o);
              }
            }
          }
        }
      }
      const int n = int(g.offsets.size());
      for (int p = 0; p < n; ++p)
      {
        for (int q = p + 1; q < n; ++q)
        {
          const auto& x = g.offsets[p];
          const auto& y = g.offsets[q];
          const int dot = x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
          const int d2 = (x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
            (x[2] - y[2]) * (x[2] - y[2]);
          const bool axisP = p < 6;
          const bool axisQ = q < 6;
          bool edge = false;
          if (axisP && axisQ)
          {
            // octahedron: every pair of axis neighbours that are not opposite; in the
            // cuboctahedron the axis neighbours are square centres and never adjacent
            edge = kind == LinkKind::Octahedron6 && dot == 0;
          }
          else if (axisP != axisQ)
          {
            edge = dot == 1; // spoke: the diagonal shares the axis neighbour's coordinate
          }
          else
          {
            edge = d2 == 2; // cuboctahedron edge
          }
          if (edge)
          {
            g.edges.push_back({ { p, q } });
          }
        }
      }
      break;
    }
  }
  g.numberOfNodes = int(g.offsets.size());
  return g;
}

int Find(int* parent, int x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

/// Index of the lowest set bit of x (x != 0).
int LowestBit(std::uint32_t x)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_ctz(x);
#else
  int n = 0;
  while (!(x & 1u))
  {
    x >>= 1;
    ++n;
  }
  return n;
#endif
}

template <typename T>
Status ClassifyTyped(const ImageGrid<T>& grid, const CriticalPointOptions& options,
  std::vector<CriticalType>& types, CriticalPointCounts* counts, ProgressVisitor* progress)
{
  types.clear();
  Status st = grid.Validate();
  if (!st.HasResult())
  {
    return st;
  }
  const auto& d = grid.geometry.dimensions;
  const std::int64_t n = grid.geometry.NumberOfPoints();
  types.resize(std::size_t(n));
  const VertexClassifier<T> classify(grid, options.neighbourhood);
  const std::int64_t rows = d[1] * d[2];
  const std::int64_t rowsPerItem =
    std::max<std::int64_t>(1, 65536 / std::max<std::int64_t>(d[0], 1));
  const std::int64_t items = (rows + rowsPerItem - 1) / rowsPerItem;
  const std::int64_t threads =
    options.numberOfThreads > 0 ? options.numberOfThreads : NumberOfThreads();
  std::vector<CriticalPointCounts> perThread(std::size_t(std::max<std::int64_t>(threads, 1)));
  const bool done =
    ParallelDynamic(items, threads, progress, [&](std::int64_t item, std::int64_t slot) {
      CriticalPointCounts local;
      const std::int64_t r1 = std::min(rows, (item + 1) * rowsPerItem);
      for (std::int64_t r = item * rowsPerItem; r < r1; ++r)
      {
        const std::int64_t j = r % d[1];
        const std::int64_t k = r / d[1];
        CriticalType* out = types.data() + r * d[0];
        classify.ClassifyRow(j, k, out);
        for (std::int64_t i = 0; i < d[0]; ++i)
        {
          local.Add(out[i]);
        }
      }
      perThread[std::size_t(slot)].Add(local);
    });
  if (!done)
  {
    types.clear();
    return Status::Aborted();
  }
  if (counts)
  {
    *counts = CriticalPointCounts();
    for (const auto& c : perThread)
    {
      counts->Add(c);
    }
  }
  return st;
}

} // namespace

const LinkGraph& GetLinkGraph(LinkKind kind)
{
  static const LinkGraph graphs[5] = { MakeLink(LinkKind::Line2), MakeLink(LinkKind::Square4),
    MakeLink(LinkKind::Ring8), MakeLink(LinkKind::Octahedron6),
    MakeLink(LinkKind::Cuboctahedron18) };
  return graphs[int(kind)];
}

int CountMarkedLinkComponents(const LinkGraph& link, std::uint32_t pattern)
{
  int parent[32];
  for (int v = 0; v < link.numberOfNodes; ++v)
  {
    parent[v] = v;
  }
  int components = link.numberOfNodes;
  for (const auto& e : link.edges)
  {
    const bool a = (pattern >> e[0]) & 1u;
    const bool b = (pattern >> e[1]) & 1u;
    if (a != b)
    {
      continue; // edges joining a 1 and a 0 are deleted
    }
    const int ra = Find(parent, e[0]);
    const int rb = Find(parent, e[1]);
    if (ra != rb)
    {
      parent[ra] = rb;
      --components;
    }
  }
  return components;
}

CriticalPointTable::CriticalPointTable(LinkKind kind)
{
  const LinkGraph& link = GetLinkGraph(kind);
  this->AllOnes = (1u << link.numberOfNodes) - 1u;
  const std::uint32_t patterns = this->AllOnes + 1u;
  this->Bits.assign((patterns + 63) / 64, 0u);
  // components by bit-parallel flood fill on adjacency masks (the same count as
  // CountMarkedLinkComponents, about 8x fewer instructions: the 2^18 cuboctahedron patterns are
  // built in a few tens of milliseconds on first use); stops at 3 components
  std::uint32_t adjacency[32] = {};
  for (const auto& e : link.edges)
  {
    adjacency[e[0]] |= 1u << e[1];
    adjacency[e[1]] |= 1u << e[0];
  }
  for (std::uint32_t p = 1; p < this->AllOnes; ++p)
  {
    std::uint32_t left = this->AllOnes;
    int components = 0;
    while (left && components < 3)
    {
      const std::uint32_t seed = left & (~left + 1u);
      const std::uint32_t side = (p & seed) ? p : (~p & this->AllOnes);
      std::uint32_t component = seed;
      std::uint32_t front = seed;
      while (front)
      {
        const int n = LowestBit(front);
        front &= front - 1u;
        const std::uint32_t grow = adjacency[n] & side & ~component;
        component |= grow;
        front |= grow;
      }
      left &= ~component;
      ++components;
    }
    if (components >= 3)
    {
      this->Bits[p >> 6] |= std::uint64_t(1) << (p & 63);
    }
  }
}

const CriticalPointTable& GetCriticalPointTable(LinkKind kind)
{
  // one function-local static per kind: built on first use, thread-safe (C++11)
  switch (kind)
  {
    case LinkKind::Line2:
    {
      static const CriticalPointTable t(LinkKind::Line2);
      return t;
    }
    case LinkKind::Square4:
    {
      static const CriticalPointTable t(LinkKind::Square4);
      return t;
    }
    case LinkKind::Ring8:
    {
      static const CriticalPointTable t(LinkKind::Ring8);
      return t;
    }
    case LinkKind::Octahedron6:
    {
      static const CriticalPointTable t(LinkKind::Octahedron6);
      return t;
    }
    case LinkKind::Cuboctahedron18:
      break;
  }
  static const CriticalPointTable t(LinkKind::Cuboctahedron18);
  return t;
}

std::array<LinkKind, 2> LinkKindsFor(const ImageGeometry& geometry, Neighbourhood neighbourhood)
{
  const int dim = geometry.Dimensionality();
  const bool uniform = neighbourhood == Neighbourhood::Uniform;
  if (dim <= 1)
  {
    return { { LinkKind::Line2, LinkKind::Line2 } };
  }
  if (dim == 2)
  {
    return { { LinkKind::Ring8, uniform ? LinkKind::Ring8 : LinkKind::Square4 } };
  }
  return { { LinkKind::Cuboctahedron18,
    uniform ? LinkKind::Cuboctahedron18 : LinkKind::Octahedron6 } };
}

template <typename T>
Status ClassifyCriticalPoints(const ImageGrid<T>& grid, const CriticalPointOptions& options,
  std::vector<CriticalType>& types, CriticalPointCounts* counts, ProgressVisitor* progress)
{
  return ClassifyTyped(grid, options, types, counts, progress);
}

#define GUM_INSTANTIATE(T)                                                                         \
  template Status ClassifyCriticalPoints<T>(const ImageGrid<T>&, const CriticalPointOptions&,      \
    std::vector<CriticalType>&, CriticalPointCounts*, ProgressVisitor*);
GUM_INSTANTIATE(std::int8_t)
GUM_INSTANTIATE(std::uint8_t)
GUM_INSTANTIATE(std::int16_t)
GUM_INSTANTIATE(std::uint16_t)
GUM_INSTANTIATE(std::int32_t)
GUM_INSTANTIATE(std::uint32_t)
GUM_INSTANTIATE(std::int64_t)
GUM_INSTANTIATE(std::uint64_t)
GUM_INSTANTIATE(float)
GUM_INSTANTIATE(double)
#undef GUM_INSTANTIATE

} // namespace gum
