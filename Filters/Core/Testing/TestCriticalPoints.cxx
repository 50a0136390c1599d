// SPDX-License-Identifier: BSD-3-Clause
// Critical-point classification of uniform grids (thesis §5.2.1): the link graphs against the
// actual simplicial decompositions, every table entry against a brute-force component count on
// the links derived from those decompositions, and hand-made fields.
#include "gum/CriticalPoints.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace
{

using P3 = std::array<int, 3>;
using Tri = std::array<P3, 3>;

int Parity(const P3& p)
{
  return ((p[0] + p[1] + p[2]) % 2 + 2) % 2;
}

/// The link triangles of the origin in the alternating five-tetrahedra decomposition: the
/// central tetrahedron of every cell joins the corners with global parity `central`, the four
/// corner tetrahedra join each other corner with its three axis neighbours in the cell.
std::vector<Tri> FiveTetLink(int central)
{
  std::vector<Tri> link;
  for (int lx = -1; lx <= 0; ++lx)
    for (int ly = -1; ly <= 0; ++ly)
      for (int lz = -1; lz <= 0; ++lz)
      {
        std::vector<std::array<P3, 4>> tets;
        std::vector<P3> centralCorners;
        for (int c = 0; c < 8; ++c)
        {
          const P3 p{ { lx + (c & 1), ly + ((c >> 1) & 1), lz + ((c >> 2) & 1) } };
          if (Parity(p) == central)
          {
            centralCorners.push_back(p);
          }
          else
          {
            std::array<P3, 4> t{ { p, p, p, p } };
            for (int a = 0; a < 3; ++a)
            {
              // the axis neighbour of p inside the cell
              t[a + 1][a] = p[a] == (a == 0 ? lx : a == 1 ? ly : lz) ? p[a] + 1 : p[a] - 1;
            }
            tets.push_back(t);
          }
        }
        EXPECT_EQ(centralCorners.size(), 4u);
        tets.push_back(
          { { centralCorners[0], centralCorners[1], centralCorners[2], centralCorners[3] } });
        for (const auto& t : tets)
        {
          int at = -1;
          for (int v = 0; v < 4; ++v)
          {
            if (t[v] == P3{ { 0, 0, 0 } })
            {
              at = v;
            }
          }
          if (at < 0)
          {
            continue;
          }
          Tri tri;
          int n = 0;
          for (int v = 0; v < 4; ++v)
          {
            if (v != at)
            {
              tri[n++] = t[v];
            }
          }
          link.push_back(tri);
        }
      }
  return link;
}

/// The link triangles... in 2D: edges of the origin's ring in the alternating-diagonal
/// triangulation (cell with lower corner L has the diagonal through its corners of parity
/// `through`).
std::vector<std::array<P3, 2>> AlternatingTriangleLink(int through)
{
  std::vector<std::array<P3, 2>> edges;
  for (int lx = -1; lx <= 0; ++lx)
    for (int ly = -1; ly <= 0; ++ly)
    {
      const P3 c[4] = { { { lx, ly, 0 } }, { { lx + 1, ly, 0 } }, { { lx + 1, ly + 1, 0 } },
        { { lx, ly + 1, 0 } } };
      std::vector<std::array<P3, 3>> tris;
      if (Parity(c[0]) == through)
      {
        tris.push_back({ { c[0], c[1], c[2] } });
        tris.push_back({ { c[0], c[2], c[3] } });
      }
      else
      {
        tris.push_back({ { c[1], c[2], c[3] } });
        tris.push_back({ { c[1], c[3], c[0] } });
      }
      for (const auto& t : tris)
      {
        for (int v = 0; v < 3; ++v)
        {
          if (t[v] == P3{ { 0, 0, 0 } })
          {
            edges.push_back({ { t[(v + 1) % 3], t[(v + 2) % 3] } });
          }
        }
      }
    }
  return edges;
}

/// Brute force: components of the marked link by depth-first search over an edge list.
int BruteComponents(int nodes, const std::vector<std::pair<int, int>>& edges, std::uint32_t pattern)
{
  std::vector<std::vector<int>> adj{ std::size_t(nodes) };
  for (const auto& e : edges)
  {
    if (((pattern >> e.first) & 1u) == ((pattern >> e.second) & 1u))
    {
      adj[std::size_t(e.first)].push_back(e.second);
      adj[std::size_t(e.second)].push_back(e.first);
    }
  }
  std::vector<bool> seen(std::size_t(nodes), false);
  int count = 0;
  for (int s = 0; s < nodes; ++s)
  {
    if (seen[std::size_t(s)])
    {
      continue;
    }
    ++count;
    std::vector<int> stack{ s };
    seen[std::size_t(s)] = true;
    while (!stack.empty())
    {
      const int v = stack.back();
      stack.pop_back();
      for (int w : adj[std::size_t(v)])
      {
        if (!seen[std::size_t(w)])
        {
          seen[std::size_t(w)] = true;
          stack.push_back(w);
        }
      }
    }
  }
  return count;
}

gum::CriticalType BruteType(
  int nodes, const std::vector<std::pair<int, int>>& edges, std::uint32_t pattern)
{
  if (pattern == 0)
  {
    return gum::CriticalType::Maximum;
  }
  if (pattern == (1u << nodes) - 1u)
  {
    return gum::CriticalType::Minimum;
  }
  return BruteComponents(nodes, edges, pattern) >= 3 ? gum::CriticalType::Saddle
                                                     : gum::CriticalType::Regular;
}

/// Checks that `kind`'s nodes and edges are exactly those of the decomposition's link (given as
/// edges between offsets), then every table entry against the brute-force count on those edges.
void CheckKind(gum::LinkKind kind, const std::vector<std::array<P3, 2>>& linkEdges, int nodes)
{
  const gum::LinkGraph& g = gum::GetLinkGraph(kind);
  ASSERT_EQ(g.numberOfNodes, nodes);
  std::map<P3, int> id;
  for (int n = 0; n < g.numberOfNodes; ++n)
  {
    id[g.offsets[std::size_t(n)]] = n;
  }
  ASSERT_EQ(int(id.size()), nodes) << "link nodes must be distinct";
  std::set<std::pair<int, int>> fromDecomposition;
  for (const auto& e : linkEdges)
  {
    ASSERT_TRUE(id.count(e[0]) && id.count(e[1]))
      << "a link vertex of the decomposition is not a node";
    fromDecomposition.insert({ std::min(id[e[0]], id[e[1]]), std::max(id[e[0]], id[e[1]]) });
  }
  std::set<std::pair<int, int>> ours;
  for (const auto& e : g.edges)
  {
    ours.insert({ std::min(e[0], e[1]), std::max(e[0], e[1]) });
  }
  EXPECT_EQ(ours, fromDecomposition) << "the link's edges must be those of the decomposition";
  const std::vector<std::pair<int, int>> edges(fromDecomposition.begin(), fromDecomposition.end());
  const gum::CriticalPointTable& table = gum::GetCriticalPointTable(kind);
  ASSERT_EQ(table.NumberOfPatterns(), 1u << nodes);
  std::int64_t mismatches = 0, saddles = 0;
  for (std::uint32_t p = 0; p < (1u << nodes); ++p)
  {
    const gum::CriticalType expected = BruteType(nodes, edges, p);
    mismatches += table.Classify(p) != expected;
    saddles += expected == gum::CriticalType::Saddle;
  }
  EXPECT_EQ(mismatches, 0) << "table entries differing from the brute-force component count";
  EXPECT_GT(saddles, 0);
}

template <typename T>
gum::ImageGrid<T> View(const std::vector<T>& v, std::int64_t nx, std::int64_t ny, std::int64_t nz)
{
  gum::ImageGrid<T> g;
  g.geometry.dimensions = { { nx, ny, nz } };
  g.data = v.data();
  g.numberOfTuples = std::int64_t(v.size());
  return g;
}

template <typename T>
std::vector<gum::CriticalType> Classify(const gum::ImageGrid<T>& g,
  gum::CriticalPointCounts* counts = nullptr, gum::Neighbourhood nb = gum::Neighbourhood::Uniform)
{
  std::vector<gum::CriticalType> types;
  gum::CriticalPointOptions o;
  o.neighbourhood = nb;
  const gum::Status st = gum::ClassifyCriticalPoints(g, o, types, counts);
  EXPECT_TRUE(st.IsOk()) << st.message;
  return types;
}

/// A field sampled on [-h, h]^3 around the centre (centre index h).
std::vector<double> Sample(
  int h, bool threeD, const std::function<double(double, double, double)>& f)
{
  const int n = 2 * h + 1;
  std::vector<double> v;
  for (int k = 0; k < (threeD ? n : 1); ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        v.push_back(f(i - h, j - h, threeD ? k - h : 0));
  return v;
}

} // namespace

TEST(CriticalPoints, CuboctahedronAndOctahedronAreTheFiveTetLinks)
{
  for (int central : { 0, 1 })
  {
    std::vector<std::array<P3, 2>> edges;
    const std::vector<Tri> tris = FiveTetLink(central);
    // the cuboctahedron has 32 triangles, the octahedron 8 (thesis Fig. 5.5)
    EXPECT_EQ(tris.size(), central == 0 ? 32u : 8u);
    for (const Tri& t : tris)
    {
      for (int v = 0; v < 3; ++v)
      {
        edges.push_back({ { t[v], t[(v + 1) % 3] } });
      }
    }
    if (central == 0)
    {
      CheckKind(gum::LinkKind::Cuboctahedron18, edges, 18);
    }
    else
    {
      CheckKind(gum::LinkKind::Octahedron6, edges, 6);
    }
  }
  EXPECT_EQ(gum::GetCriticalPointTable(gum::LinkKind::Cuboctahedron18).SizeInBytes(), 32768u);
  EXPECT_EQ(gum::GetCriticalPointTable(gum::LinkKind::Octahedron6).SizeInBytes(), 8u);
}

TEST(CriticalPoints, RingAndSquareAreTheAlternatingTriangleLinks)
{
  CheckKind(gum::LinkKind::Ring8, AlternatingTriangleLink(0), 8);
  CheckKind(gum::LinkKind::Square4, AlternatingTriangleLink(1), 4);
  EXPECT_EQ(gum::GetCriticalPointTable(gum::LinkKind::Ring8).SizeInBytes(), 32u);
  EXPECT_EQ(gum::GetCriticalPointTable(gum::LinkKind::Square4).SizeInBytes(), 2u);
}

TEST(CriticalPoints, SaddlesMonkeySaddleAndExtremaAtTheCentre)
{
  const int h = 2, c2 = h + (2 * h + 1) * h, c3 = c2 + (2 * h + 1) * (2 * h + 1) * h;
  struct Case
  {
    const char* name;
    bool threeD;
    std::function<double(double, double, double)> f;
    gum::CriticalType expected;
  };
  const Case cases[] = {
    { "2D saddle x^2-y^2", false, [](double x, double y, double) { return x * x - y * y; },
      gum::CriticalType::Saddle },
    { "2D monkey saddle", false,
      [](double x, double y, double) { return x * x * x - 3 * x * y * y; },
      gum::CriticalType::Saddle },
    { "2D maximum", false, [](double x, double y, double) { return -(x * x + 2 * y * y); },
      gum::CriticalType::Maximum },
    { "2D minimum", false, [](double x, double y, double) { return x * x + y * y; },
      gum::CriticalType::Minimum },
    { "2D regular", false, [](double x, double y, double) { return 2 * x + y; },
      gum::CriticalType::Regular },
    { "3D saddle x^2+y^2-z^2", true,
      [](double x, double y, double z) { return x * x + y * y - z * z; },
      gum::CriticalType::Saddle },
    { "3D saddle x^2-y^2-z^2", true,
      [](double x, double y, double z) { return x * x - y * y - z * z; },
      gum::CriticalType::Saddle },
    { "3D monkey saddle", true,
      [](double x, double y, double z) { return x * x * x - 3 * x * y * y + z * z; },
      gum::CriticalType::Saddle },
    { "3D maximum", true, [](double x, double y, double z) { return -(x * x + y * y + 3 * z * z); },
      gum::CriticalType::Maximum },
    { "3D minimum", true, [](double x, double y, double z) { return x * x + 2 * y * y + z * z; },
      gum::CriticalType::Minimum },
    { "3D regular", true, [](double x, double y, double z) { return x + 2 * y + 3 * z; },
      gum::CriticalType::Regular },
  };
  for (const Case& c : cases)
  {
    for (auto nb : { gum::Neighbourhood::Uniform, gum::Neighbourhood::Decomposition })
    {
      const std::vector<double> v = Sample(h, c.threeD, c.f);
      const int n = 2 * h + 1;
      const auto types = Classify(View(v, n, n, c.threeD ? n : 1), nullptr, nb);
      // the centre (2,2) / (2,2,2) has even parity: the 8-ring / cuboctahedron in both modes
      EXPECT_EQ(int(types[std::size_t(c.threeD ? c3 : c2)]), int(c.expected))
        << c.name << (nb == gum::Neighbourhood::Uniform ? " (uniform)" : " (decomposition)");
    }
  }
}

TEST(CriticalPoints, PlateauHasOneMaximumAndOneMinimumByIndex)
{
  // a constant 8-bit field: the symbolic tie-break by index makes it the linear ramp
  // i + nx (j + ny k), mirrored at the boundary: one minimum (index 0), one maximum (the last
  // index), and the mirror folds make the other box corners saddles (2 in 2D, 6 in 3D), exactly
  // like a strictly increasing ramp (BoundaryExtremaByMirroring); nothing else is critical
  for (int threeD = 0; threeD < 2; ++threeD)
  {
    const std::int64_t n = 6, nz = threeD ? 5 : 1;
    std::vector<std::uint8_t> v(std::size_t(n * n * nz), 7);
    gum::CriticalPointCounts counts;
    const auto types = Classify(View(v, n, n, nz), &counts);
    EXPECT_EQ(counts.maxima, 1);
    EXPECT_EQ(counts.minima, 1);
    EXPECT_EQ(counts.saddles, threeD ? 6 : 2);
    for (std::int64_t k = 0; k < nz; ++k)
      for (std::int64_t j = 0; j < n; ++j)
        for (std::int64_t i = 0; i < n; ++i)
        {
          const bool corner =
            (i == 0 || i == n - 1) && (j == 0 || j == n - 1) && (k == 0 || k == nz - 1);
          if (!corner)
          {
            EXPECT_EQ(types[std::size_t(i + n * (j + n * k))], gum::CriticalType::Regular);
          }
        }
    EXPECT_EQ(types.front(), gum::CriticalType::Minimum)
      << "the lowest index is the plateau's minimum";
    EXPECT_EQ(types.back(), gum::CriticalType::Maximum) << "the highest index is its maximum";
  }
}

TEST(CriticalPoints, BoundaryExtremaByMirroring)
{
  // a linear ramp: maximum at the corner (0,0,0), minimum at the opposite corner; mirroring
  // folds the ramp at the faces, so the 6 other corners are saddles; nothing else is critical
  const int n = 5;
  std::vector<float> v;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        v.push_back(-(1.0f * i + 1.1f * j + 1.3f * k));
  gum::CriticalPointCounts counts;
  auto types = Classify(View(v, n, n, n), &counts);
  EXPECT_EQ(types.front(), gum::CriticalType::Maximum);
  EXPECT_EQ(types.back(), gum::CriticalType::Minimum);
  EXPECT_EQ(counts.maxima, 1);
  EXPECT_EQ(counts.minima, 1);
  EXPECT_EQ(counts.saddles, 6);
  // a maximum in the middle of the face z = n-1 (a cap), one of a face x = 0 (a ridge's end)
  std::vector<double> w;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        w.push_back(-((i - 2.0) * (i - 2.0) + (j - 2.0) * (j - 2.0)) + 0.5 * k);
  types = Classify(View(w, n, n, n), &counts);
  EXPECT_EQ(types[std::size_t(2 + n * (2 + n * (n - 1)))], gum::CriticalType::Maximum);
  EXPECT_EQ(counts.maxima, 1);
  // bottom face centre: a maximum in x, y but mirrored in z (both z neighbours higher): a saddle
  EXPECT_EQ(types[std::size_t(2 + n * 2)], gum::CriticalType::Saddle) << "bottom face centre";
}

TEST(CriticalPoints, TwoDimensionalImagesOnEveryPlaneAndLines)
{
  // the same 2D saddle on the xy, xz and yz planes
  const int n = 5;
  for (int plane = 0; plane < 3; ++plane)
  {
    std::array<std::int64_t, 3> d{ { n, n, n } };
    d[std::size_t(2 - plane)] = 1;
    std::vector<double> v(std::size_t(n * n));
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a)
        v[std::size_t(a + n * b)] = (a - 2.0) * (a - 2.0) - (b - 2.0) * (b - 2.0);
    const auto types = Classify(View(v, d[0], d[1], d[2]));
    EXPECT_EQ(types[std::size_t(2 + 2 * n)], gum::CriticalType::Saddle) << "plane " << plane;
  }
  // a line: interior extrema, regular slopes
  std::vector<int> line{ 0, 3, 1, 1, 5, 2 };
  gum::CriticalPointCounts counts;
  const auto types = Classify(View(line, 1, 1, 6), &counts);
  EXPECT_EQ(types[1], gum::CriticalType::Maximum);
  EXPECT_EQ(types[4], gum::CriticalType::Maximum);
  EXPECT_EQ(types[0], gum::CriticalType::Minimum);
  EXPECT_EQ(types[2], gum::CriticalType::Minimum) << "1 then 1: the earlier index is lower";
  EXPECT_EQ(types[3], gum::CriticalType::Regular);
}

TEST(CriticalPoints, NaNVerticesAreRegularAndLowerThanNumbers)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int n = 5;
  std::vector<double> v(std::size_t(n * n * n), 1.0);
  for (std::size_t p = 0; p < v.size(); ++p)
  {
    v[p] = double(p % 7); // some structure
  }
  v[std::size_t(2 + n * (2 + n * 2))] = nan;
  v[0] = nan;
  gum::CriticalPointCounts counts;
  const auto types = Classify(View(v, n, n, n), &counts);
  EXPECT_EQ(types[std::size_t(2 + n * (2 + n * 2))], gum::CriticalType::Regular);
  EXPECT_EQ(types[0], gum::CriticalType::Regular);
  // a finite vertex surrounded by NaNs is a maximum of the finite data
  std::vector<float> w(27, std::numeric_limits<float>::quiet_NaN());
  w[13] = 3.0f;
  const auto t2 = Classify(View(w, 3, 3, 3));
  EXPECT_EQ(t2[13], gum::CriticalType::Maximum);
}

TEST(CriticalPoints, BadViewsAreErrors)
{
  std::vector<float> v(8, 1.0f);
  std::vector<gum::CriticalType> types;
  gum::CriticalPointOptions o;
  EXPECT_EQ(gum::ClassifyCriticalPoints(View(v, 0, 2, 2), o, types).code, gum::Status::Code::Error);
  EXPECT_EQ(gum::ClassifyCriticalPoints(View(v, 3, 3, 3), o, types).code, gum::Status::Code::Error)
    << "27 points need 27 values";
  EXPECT_EQ(gum::ClassifyCriticalPoints(View(v, 1 << 22, 1 << 22, 1 << 22), o, types).code,
    gum::Status::Code::Error);
  EXPECT_EQ(gum::ClassifyCriticalPoints(
              View(v, std::int64_t(1) << 40, std::int64_t(1) << 40, 1 << 20), o, types)
              .code,
    gum::Status::Code::Error)
    << "overflowing product";
  auto g = View(v, 2, 2, 2);
  g.component = 1;
  EXPECT_EQ(gum::ClassifyCriticalPoints(g, o, types).code, gum::Status::Code::Error);
  EXPECT_TRUE(types.empty());
}

TEST(CriticalPoints, MultiComponentViewReadsItsComponent)
{
  // two interleaved components: component 1 is a 3D maximum at the centre, component 0 constant
  const int n = 5;
  std::vector<float> v;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        v.push_back(1.0f);
        v.push_back(-float((i - 2) * (i - 2) + (j - 2) * (j - 2) + (k - 2) * (k - 2)));
      }
  auto g = View(v, n, n, n);
  g.numberOfTuples = n * n * n;
  g.numberOfComponents = 2;
  g.component = 1;
  gum::CriticalPointCounts counts;
  const auto types = Classify(g, &counts);
  EXPECT_EQ(types[std::size_t(2 + n * (2 + n * 2))], gum::CriticalType::Maximum);
  EXPECT_EQ(counts.maxima, 1);
}

namespace
{
/// The whole-grid classification (rows: VertexClassifier::ClassifyRow) against operator() per
/// vertex; returns the number of vertices that differ.
template <typename T>
std::int64_t RowsAgainstVertices(const std::vector<T>& v, const std::array<std::int64_t, 3>& d,
  gum::Neighbourhood nb, const std::vector<T>* other = nullptr)
{
  gum::ImageGrid<T> g;
  g.geometry.dimensions = d;
  g.data = v.data();
  g.numberOfTuples = std::int64_t(v.size());
  gum::CriticalPointOptions o;
  o.neighbourhood = nb;
  std::vector<gum::CriticalType> rows;
  EXPECT_TRUE(gum::ClassifyCriticalPoints(g, o, rows).IsOk());
  gum::ImageGrid<T> h = g;
  h.data = other ? other->data() : v.data();
  const gum::VertexClassifier<T> vertex(h, nb);
  std::int64_t differ = 0;
  for (std::int64_t k = 0; k < d[2]; ++k)
  {
    for (std::int64_t j = 0; j < d[1]; ++j)
    {
      for (std::int64_t i = 0; i < d[0]; ++i)
      {
        differ += rows[std::size_t(g.geometry.Index(i, j, k))] != vertex(i, j, k);
      }
    }
  }
  return differ;
}
} // namespace

TEST(CriticalPoints, RowPathEqualsTheVertexPath)
{
  // rows shorter and longer than one run (256), not multiples of the 16-point blocks, ending at
  // the array's end (the blocks past a run are only read inside the array); plateaus, NaN
  std::uint32_t state = 12345u;
  auto next = [&state]() {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  for (const std::array<std::int64_t, 3> d : { std::array<std::int64_t, 3>{ { 3, 4, 5 } },
         { { 19, 7, 6 } }, { { 300, 5, 4 } }, { { 257, 3, 3 } }, { { 40, 33, 1 } } })
  {
    const std::size_t n = std::size_t(d[0] * d[1] * d[2]);
    std::vector<std::uint8_t> u8(n);
    std::vector<float> f(n);
    std::vector<std::int16_t> i16(n);
    for (std::size_t p = 0; p < n; ++p)
    {
      u8[p] = std::uint8_t(next() % 5); // plateaus: ties everywhere
      f[p] = (next() % 13 == 0) ? std::numeric_limits<float>::quiet_NaN() : float(next() % 1000);
      i16[p] = std::int16_t(int(next() % 2000) - 1000);
    }
    for (auto nb : { gum::Neighbourhood::Uniform, gum::Neighbourhood::Decomposition })
    {
      EXPECT_EQ(RowsAgainstVertices(u8, d, nb), 0) << d[0] << "x" << d[1] << "x" << d[2];
      EXPECT_EQ(RowsAgainstVertices(f, d, nb), 0) << d[0] << "x" << d[1] << "x" << d[2];
      EXPECT_EQ(RowsAgainstVertices(i16, d, nb), 0) << d[0] << "x" << d[1] << "x" << d[2];
    }
    // the comparison can fail: against the vertex path of other data
    std::vector<std::int16_t> changed = i16;
    for (auto& x : changed)
    {
      x = std::int16_t(-x);
    }
    EXPECT_GT(RowsAgainstVertices(i16, d, gum::Neighbourhood::Uniform, &changed), 0);
  }
}
