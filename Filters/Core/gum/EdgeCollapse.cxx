// SPDX-License-Identifier: BSD-3-Clause
#include "gum/EdgeCollapse.h"

#include "gum/BoundarySurface.h"
#include "gum/MeshProperties.h"
#include "gum/Predicates.h"
#include "gum/CompilerHints.h"
#include "gum/SplitMix64.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <ctime>
#include <new>
#include <string>
#include <tuple>
#include <utility>

// (the candidate loop is hot in both the re-queueing and the multiple-choice draws: inlined
// into each, as it was into the one caller it once had)

namespace gum
{
namespace
{
bool Report(ProgressVisitor* progress, double fraction)
{
  return !progress || progress->Progress(fraction);
}

/// Wall clock and processor time of the calling thread since construction (or Restart).
class PhaseClock
{
public:
  PhaseClock() { this->Restart(); }
  void Restart()
  {
    this->Wall = std::chrono::steady_clock::now();
    this->Cpu = CpuNow();
  }
  double WallSeconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Wall).count();
  }
  double CpuSeconds() const { return CpuNow() - this->Cpu; }

private:
  static double CpuNow()
  {
#if defined(CLOCK_THREAD_CPUTIME_ID)
    timespec t;
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) == 0)
    {
      return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
    }
#endif
    return double(std::clock()) / CLOCKS_PER_SEC;
  }
  std::chrono::steady_clock::time_point Wall;
  double Cpu = 0.0;
};

/// Sign of det(b - a, c - a, d - a) (and, in `value`, its floating-point value). The
/// floating-point value decides when it exceeds Shewchuk's a-priori error bound for this
/// evaluation (orient3d stage A, errbound (7 + 56 eps) eps times the permanent; Shewchuk 1997,
/// "Adaptive precision floating-point arithmetic and fast robust geometric predicates");
/// otherwise, and whenever the bound is so small that underflow could spoil it, the exact
/// gum::Orient3D decides.
inline int FastOrient3D(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
  const glm::dvec3& d, double* value = nullptr)
{
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  const double wx = d.x - a.x, wy = d.y - a.y, wz = d.z - a.z;
  const double m1 = vy * wz, m2 = vz * wy, m3 = vz * wx, m4 = vx * wz, m5 = vx * wy, m6 = vy * wx;
  const double det = ux * (m1 - m2) + uy * (m3 - m4) + uz * (m5 - m6);
  if (value)
  {
    *value = det; // (the floating-point determinant, for callers that need its size)
  }
  const double permanent = std::abs(ux) * (std::abs(m1) + std::abs(m2)) +
    std::abs(uy) * (std::abs(m3) + std::abs(m4)) + std::abs(uz) * (std::abs(m5) + std::abs(m6));
  const double bound = 7.7715611723761027e-16 * permanent;
  if (bound > 1e-280)
  {
    if (det > bound)
    {
      return 1;
    }
    if (-det > bound)
    {
      return -1;
    }
  }
  return Orient3D(a, b, c, d);
}

/// Per-vertex lists of incident cells in one array, edited in place: list v occupies
/// [Start[v], Start[v] + Size[v]) with room for Room[v] entries; a full list moves to the end of
/// the array with twice the room (the space it leaves is not reused; lists grow only by the
/// cells a collapse adds to its kept vertex, so the array stays within a small multiple).
class IncidenceLists
{
public:
  struct Range
  {
    const Index* first;
    const Index* last;
    const Index* begin() const { return this->first; }
    const Index* end() const { return this->last; }
    std::size_t size() const { return std::size_t(this->last - this->first); }
  };
  /// counts[v]: the number of cells of vertex v (each list gets some spare room)
  void Init(const std::vector<Index>& counts)
  {
    const std::size_t n = counts.size();
    this->Lists.assign(n, List());
    std::size_t total = 0;
    for (std::size_t v = 0; v < n; ++v)
    {
      this->Lists[v].start = total;
      this->Lists[v].room = std::uint32_t(counts[v] + counts[v] / 2 + 4);
      total += this->Lists[v].room;
    }
    this->Data.assign(total, -1);
  }
  Range operator[](std::size_t v) const
  {
    const List& list = this->Lists[v];
    const Index* p = this->Data.data() + list.start;
    return { p, p + list.size };
  }
  void Push(std::size_t v, Index c)
  {
    List& list = this->Lists[v];
    if (list.size == list.room)
    {
      const std::size_t from = list.start;
      list.start = this->Data.size();
      list.room *= 2;
      this->Data.resize(this->Data.size() + list.room, -1);
      std::copy(this->Data.begin() + std::ptrdiff_t(from),
        this->Data.begin() + std::ptrdiff_t(from + list.size),
        this->Data.begin() + std::ptrdiff_t(list.start));
    }
    this->Data[list.start + list.size++] = c;
  }
  /// Removes c from list v (the last entry takes its place).
  void Erase(std::size_t v, Index c)
  {
    List& list = this->Lists[v];
    Index* p = this->Data.data() + list.start;
    const std::uint32_t n = list.size;
    for (std::uint32_t k = 0; k < n; ++k)
    {
      if (p[k] == c)
      {
        p[k] = p[n - 1];
        list.size = n - 1;
        return;
      }
    }
  }
  void Clear(std::size_t v) { this->Lists[v].size = 0; }

private:
  /// where list v lies (one 16-byte record: a lookup touches one cache line)
  struct List
  {
    std::size_t start = 0;
    std::uint32_t size = 0, room = 0;
  };
  std::vector<Index> Data;
  std::vector<List> Lists;
};

/// Garland-Heckbert quadric of hyperplanes n . x + d = 0 in D dimensions (symmetric, upper
/// triangle of the (D + 1) x (D + 1) matrix): the sum of squared distances to them.
template <int D>
struct QuadricN
{
  static constexpr int Size = (D + 1) * (D + 2) / 2;
  double q[Size] = {};
  void AddPlane(const double* n, double d)
  {
    double v[D + 1];
    for (int i = 0; i < D; ++i)
    {
      v[i] = n[i];
    }
    v[D] = d;
    int k = 0;
#pragma GCC unroll 8
    for (int i = 0; i <= D; ++i)
    {
#pragma GCC unroll 8
      for (int j = i; j <= D; ++j)
      {
        this->q[k++] += v[i] * v[j];
      }
    }
  }
  void Add(const QuadricN& other)
  {
#pragma GCC unroll 16
    for (int k = 0; k < Size; ++k)
    {
      this->q[k] += other.q[k];
    }
  }
  /// Entry (i, j) of the symmetric (D + 1) x (D + 1) matrix.
  double At(int i, int j) const
  {
    if (i > j)
    {
      std::swap(i, j);
    }
    // row i starts after the rows 0..i-1 of lengths D + 1, D, ..., D + 2 - i
    return this->q[i * (D + 1) - i * (i - 1) / 2 + (j - i)];
  }
  double Evaluate(const double* x) const
  {
    double v[D + 1];
    for (int i = 0; i < D; ++i)
    {
      v[i] = x[i];
    }
    v[D] = 1.0;
    double s = 0.0;
    int k = 0;
#pragma GCC unroll 8
    for (int i = 0; i <= D; ++i)
    {
#pragma GCC unroll 8
      for (int j = i; j <= D; ++j)
      {
        s += (i == j ? 1.0 : 2.0) * this->q[k++] * v[i] * v[j];
      }
    }
    return std::max(0.0, s);
  }
};
/// Planes of the real boundary faces, in (x, y, z).
using Quadric = QuadricN<3>;
/// Hyperplanes of the cells' linear scalar functions, in (x / diagonal, y, z, s / range).
using FieldQuadric = QuadricN<4>;

/// A face as its sorted point ids plus the parity of its outward orientation.
struct OrientedFace
{
  std::array<Index, 3> ids;
  int parity;
  bool operator<(const OrientedFace& o) const
  {
    return std::tie(this->ids, this->parity) < std::tie(o.ids, o.parity);
  }
  bool operator==(const OrientedFace& o) const
  {
    return this->ids == o.ids && this->parity == o.parity;
  }
};

/// Outward faces of a positive tet (v0, v1, v2, v3): opposite v0, v1, v2, v3.
constexpr int OutwardFace[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };

OrientedFace MakeFace(Index a, Index b, Index c)
{
  OrientedFace f{ { a, b, c }, 0 };
  // bubble sort of three, counting swaps
  if (f.ids[0] > f.ids[1])
  {
    std::swap(f.ids[0], f.ids[1]);
    f.parity ^= 1;
  }
  if (f.ids[1] > f.ids[2])
  {
    std::swap(f.ids[1], f.ids[2]);
    f.parity ^= 1;
  }
  if (f.ids[0] > f.ids[1])
  {
    std::swap(f.ids[0], f.ids[1]);
    f.parity ^= 1;
  }
  return f;
}

using Cell = std::array<Index, 4>;
using Stencil = std::vector<std::pair<Index, double>>;

/// out = wa a + wb b; stencils are sorted by point id (each id once), so this is a merge.
void Blend(const Stencil& a, double wa, const Stencil& b, double wb, Stencil& out)
{
  out.clear();
  out.reserve(a.size() + b.size());
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size())
  {
    if (j == b.size() || (i < a.size() && a[i].first < b[j].first))
    {
      out.emplace_back(a[i].first, wa * a[i].second);
      ++i;
    }
    else if (i == a.size() || b[j].first < a[i].first)
    {
      out.emplace_back(b[j].first, wb * b[j].second);
      ++j;
    }
    else
    {
      out.emplace_back(a[i].first, wa * a[i].second + wb * b[j].second);
      ++i;
      ++j;
    }
  }
}

struct QueueEntry
{
  double cost;
  Index a, b;
  std::uint32_t stampA, stampB;
};

/// Storage on 64-byte boundaries (cache lines).
template <class T>
struct CacheLineAllocator
{
  using value_type = T;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&)
  {
  }
  T* allocate(std::size_t n)
  {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64)));
  }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(64)); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const
  {
    return true;
  }
  template <class U>
  bool operator!=(const CacheLineAllocator<U>&) const
  {
    return false;
  }
};

/// A binary min-heap of queue entries by cost (std::priority_queue's algorithm, with its order
/// among equal costs). Entries go stale instead of being removed (their stamps no longer match
/// the vertices'). The heap holds 16-byte nodes (the cost and the slot of the edge's ends and
/// stamps in a side table, slots reused through a free list), four per cache line; it starts at
/// slot 1 of line-aligned storage, so the two children of a node (heap positions 2i + 1 and
/// 2i + 2, slots 2i + 2 and 2i + 3) share one line, and so do its four grandchildren: a pop reads
/// one line per level and moves half the bytes of a 32-byte entry.
class EdgeQueue
{
public:
  EdgeQueue() : Heap(1) {}
  bool Empty() const { return this->Heap.size() <= 1; }
  void Clear()
  {
    this->Heap.resize(1);
    this->Side.clear();
    this->Free.clear();
  }
  void Push(const QueueEntry& e)
  {
    std::uint32_t slot;
    if (this->Free.empty())
    {
      slot = std::uint32_t(this->Side.size());
      this->Side.push_back({ e.a, e.b, e.stampA, e.stampB });
    }
    else
    {
      slot = this->Free.back();
      this->Free.pop_back();
      this->Side[slot] = { e.a, e.b, e.stampA, e.stampB };
    }
    this->Heap.push_back({ e.cost, slot });
    std::push_heap(this->Heap.begin() + 1, this->Heap.end(), After());
  }
  /// Takes the top out: std::pop_heap's algorithm step for step (libstdc++'s: the hole goes
  /// down the cheaper children to the bottom, then the last entry rises from there), so the order
  /// among equal costs is the same; only fetch hints are added (the grandchildren's line of the
  /// hole, so that a level's line is on its way while the level above is compared, and the new
  /// top's side-table record).
  QueueEntry PopTop()
  {
    const Node top = this->Heap[1];
    const SideRecord& r = this->Side[top.slot];
    const QueueEntry out{ top.cost, r.a, r.b, r.stampA, r.stampB };
    this->Free.push_back(top.slot);
    const Node value = this->Heap.back();
    this->Heap.pop_back();
    Node* first = this->Heap.data() + 1;
    const std::ptrdiff_t len = std::ptrdiff_t(this->Heap.size()) - 1;
    if (len <= 0)
    {
      return out;
    }
    std::ptrdiff_t hole = 0, child = 0;
    while (child < (len - 1) / 2)
    {
      child = 2 * (child + 1);
      if (first[child].cost > first[child - 1].cost)
      {
        --child;
      }
      first[hole] = first[child];
      hole = child;
      if (8 * hole + 14 < len)
      {
        Prefetch(first + 8 * hole + 7);
        Prefetch(first + 8 * hole + 11);
      }
    }
    if ((len & 1) == 0 && child == (len - 2) / 2)
    {
      child = 2 * (child + 1);
      first[hole] = first[child - 1];
      hole = child - 1;
    }
    for (std::ptrdiff_t parent = (hole - 1) / 2; hole > 0 && first[parent].cost > value.cost;
         parent = (hole - 1) / 2)
    {
      first[hole] = first[parent];
      hole = parent;
    }
    first[hole] = value;
    Prefetch(&this->Side[first[0].slot]);
    return out;
  }

private:
  struct Node
  {
    double cost;
    std::uint32_t slot;
  };
  static_assert(sizeof(Node) == 16, "four heap nodes per cache line");
  struct SideRecord
  {
    Index a, b;
    std::uint32_t stampA, stampB;
  };
  /// std heaps put the largest first: "less" is "costs more" here (a functor: inlined)
  struct After
  {
    bool operator()(const Node& x, const Node& y) const { return x.cost > y.cost; }
  };
  std::vector<Node, CacheLineAllocator<Node>> Heap;
  std::vector<SideRecord> Side;
  std::vector<std::uint32_t> Free;
};

/// One way to collapse an edge: which vertex is kept, where it goes, and whether the hull vertex
/// stays behind with new imaginary cells (hull preservation).
struct Candidate
{
  Index kept;
  Index removed; ///< the vertex that disappears (hull preservation: the hull vertex, which stays)
  glm::dvec3 position;
  bool coneHull;  ///< hull preservation: `removed` is a hull vertex that keeps its hull faces
  bool hullSlide; ///< both on the hull: `removed` slides onto `kept` within the hull's planes
  double weight;  ///< share of `removed` in the new vertex's scalar and stencil, in [0, 1]
  double cost;
  double geometric;
};

class Simplifier
{
public:
  Simplifier(const EdgeCollapseOptions& options, EdgeCollapseResult& out)
    : Options(options), Out(out)
  {
  }

  Status Run(TetMesh& mesh, const std::uint8_t* imaginary, const ScalarView& scalars,
    bool keepImaginary, ProgressVisitor* progress);

private:
  // ---- the steps of Run -------------------------------------------------------------------------
  Status CheckOptions() const;
  /// Valid ids, no cells or scalars missing, options in range, finite coordinates, convex.
  Status CheckInput(TetMesh& mesh, const ScalarView& scalars) const;
  /// Points, cells, incidence lists, flags, the bounding-box diagonal and the scalar range.
  Status LoadMesh(const TetMesh& mesh, const std::uint8_t* imaginary, const ScalarView& scalars);
  /// Marks the hull vertices, adds the real boundary faces' planes to their vertices' quadrics
  /// and lists those faces (outward) in `realBoundary`.
  void BuildBoundaryQuadrics(const TetMesh& mesh, std::vector<std::array<Index, 3>>& realBoundary);
  /// The real boundary as a half-edge mesh (gum::AnalyzeBoundarySurface): feature lines and
  /// non-manifold places for the boundary-side tests.
  Status LoadFeatures(const TetMesh& mesh, const std::vector<std::array<Index, 3>>& realBoundary);
  /// Adds each real cell's linear scalar function, as a hyperplane, to its vertices' quadrics.
  void BuildFieldQuadrics(const TetMesh& mesh);
  /// One-point stencils; with a scalar error bound, the original points and their cells.
  void InitStencilsAndTracking(Index n, Index np);
  /// Greedy: up to four passes of filling the queue with every edge and popping it; false when
  /// the progress visitor asked to stop.
  bool RunGreedy(
    Index target, Index toRemove, Index maxCollapses, bool& looping, ProgressVisitor* progress);
  /// The alive cells (and their points, renumbered in order of first use) into Out.
  void WriteOutput(bool keepImaginary);
  /// The largest scalar change at the tracked original points, in their final cells.
  double TrackedScalarError() const;

  // ---- queries --------------------------------------------------------------------------------
  bool Contains(const Cell& c, Index v) const
  {
    return c[0] == v || c[1] == v || c[2] == v || c[3] == v;
  }
  /// The alive cell other than `self` that has the face (x, y, z), or -1.
  Index FaceNeighbor(Index self, Index x, Index y, Index z) const
  {
    for (Index c : this->VertexCells[std::size_t(x)])
    {
      if (c != self && this->Contains(this->Cells[std::size_t(c)], y) &&
        this->Contains(this->Cells[std::size_t(c)], z))
      {
        return c;
      }
    }
    return -1;
  }
  /// Whether all three vertices are on the hull (a hull face needs this).
  bool OnHullFace(Index x, Index y, Index z) const
  {
    return this->Vertices[std::size_t(x)].onHull && this->Vertices[std::size_t(y)].onHull &&
      this->Vertices[std::size_t(z)].onHull;
  }
  /// Whether the (positive) cell is flatter than Options.minRelativeVolume allows: its volume
  /// (det / 6, det from FastOrient3D) below that times the cube of its longest edge (compared
  /// as squares, no roots).
  bool IsSliver(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
    const glm::dvec3& p3, double det) const
  {
    const double bound = this->Options.minRelativeVolume;
    if (!(bound > 0.0))
    {
      return false;
    }
    const double volume = det / 6.0;
    const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0, e3 = p3 - p0;
    // the longest edge is at most twice the longest one at p0 (|e2 - e1| <= |e1| + |e2|): a
    // cell that passes with that bound passes (most do, and skip the other three edges)
    const double atP0 = std::max(std::max(glm::dot(e1, e1), glm::dot(e2, e2)), glm::dot(e3, e3));
    const double bound2 = bound * bound;
    if (volume * volume >= bound2 * 64.0 * atP0 * atP0 * atP0)
    {
      return false;
    }
    const glm::dvec3 e4 = p2 - p1, e5 = p3 - p1, e6 = p3 - p2;
    const double longest =
      std::max(std::max(atP0, glm::dot(e4, e4)), std::max(glm::dot(e5, e5), glm::dot(e6, e6)));
    // volume < bound * longest^(3/2), both sides squared (the exact test found the cell
    // positive; a rounded volume <= 0 means a sliver as well)
    return !(volume > 0.0) || volume * volume < bound2 * longest * longest * longest;
  }
  glm::dvec3 Position(Index v, const Candidate& cand) const
  {
    return v == cand.kept ? cand.position : this->Points[std::size_t(v)].position;
  }
  double ScalarAfter(const Candidate& cand) const;
  /// Calls sink(candidate) for each way to collapse (a, b) that the placement allows.
  template <class Sink>
  GUM_ALWAYS_INLINE inline void ForEachCandidate(Index a, Index b, Sink&& sink) const;
  /// The candidates of (a, b), cheapest first.
  void Candidates(Index a, Index b, std::vector<Candidate>& list) const;
  /// The cost of the cheapest candidate of (a, b); false when there is none.
  GUM_ALWAYS_INLINE inline bool CheapestCost(Index a, Index b, double& cost) const;
  /// The minimum of the edge's combined quadric (kept vertex `k`, other vertex `r`), or false
  /// when it is not well defined or lies farther than the edge's length from its midpoint.
  bool OptimalPosition(Index k, Index r, const Quadric& q, const FieldQuadric& field, glm::dvec3& x,
    double& weight) const;
  bool FeatureAllows(const Candidate& cand) const;
  bool FoldOverAllows(const Candidate& cand);
  bool TopologyAllows(Index a, Index b, const std::vector<Index>& edgeCells);
  /// Tries the candidates of edge (a, b) no dearer than `queuedCost`; a dearer valid one is
  /// queued again at its own cost instead of being taken out of order.
  bool Try(Index a, Index b, double queuedCost);
  /// Tests candidate `cand` of edge (a, b) (hull, inversion) and fills NewCells.
  bool Build(const Candidate& cand, Index a);
  /// Build, both ends on the hull: the hull faces around the removed vertex stay in their planes.
  GUM_ALWAYS_INLINE inline bool HullSlideAllows(const Candidate& cand);
  /// Build, the inversion test and the sliver bound on the ring cells at the new position
  /// (sets RenamedFirst, RenamedLast).
  GUM_ALWAYS_INLINE inline bool RingStaysPositive(const Candidate& cand, Index a);
  /// Build: NewCells = the ring cells with the removed vertex renamed to the kept one.
  GUM_ALWAYS_INLINE inline void RenameRing(const Candidate& cand);
  /// Build, hull preservation: the cones from the kept vertex to the hull faces around the hull
  /// vertex, tested.
  GUM_ALWAYS_INLINE inline bool AddHullCones(const Candidate& cand);
  /// Build, verifyConformity: the new cells have the old cells' oriented boundary.
  bool LocallyConforming();
  bool ScalarErrorAllows(const Candidate& cand);
  void Commit(const Candidate& cand);
  /// Queues the edges of v (only those to higher ids when `higherOnly`).
  void PushEdges(Index v, bool higherOnly = false);
  /// MultipleChoice: random steps until the target, a stall or the collapse bound; false when
  /// the progress visitor asked to stop.
  bool RunMultipleChoice(
    Index target, Index toRemove, Index maxCollapses, bool& looping, ProgressVisitor* progress);
  /// MultipleChoice: an edge drawn and costed
  struct Pick
  {
    double cost;
    Index a, b;
  };
  /// MultipleChoice: where the draws are (the window's first entry in AliveCells, the steps
  /// in a row without a collapse) and the cost threshold of this circuit
  struct MultipleChoiceState
  {
    double threshold = 0.0;
    double dearest = HUGE_VAL; ///< the cheapest edge drawn above the threshold
    std::size_t at = 0;
    Index circuitCollapses = 0;
    int failed = 0;
  };
  /// MultipleChoice: draws candidatesPerStep edges of live cells in the window at `at`, costs
  /// them, and lists the valid ones cheapest first (each edge once).
  GUM_ALWAYS_INLINE inline void DrawPicks(std::size_t at, std::vector<Pick>& picks);
  /// MultipleChoice: collapses the cheapest valid pick no dearer than the threshold.
  GUM_ALWAYS_INLINE inline bool CollapseCheapestPick(
    const std::vector<Pick>& picks, MultipleChoiceState& s);
  /// MultipleChoice, after the last window: raises the threshold when this level is nearly used
  /// up and compacts AliveCells; false when the random phase stalls.
  bool EndCircuit(MultipleChoiceState& s);

  const EdgeCollapseOptions& Options;
  EdgeCollapseResult& Out;

  // Per-vertex state, laid out by use: the position and scalar (read for every vertex of a
  // star by the inversion test, and for both ends of every edge that is costed) in one 32-byte
  // record, two to a cache line; the rest of what costing an edge or popping it reads (both
  // quadrics, the stamps and flags) in one 256-byte record of four aligned lines. As separate
  // arrays, costing an edge touched about seven lines per vertex.
  struct alignas(32) PointRecord
  {
    glm::dvec3 position{ 0.0 };
    double scalar = 0.0;
  };
  struct alignas(64) VertexRecord
  {
    Quadric quadric;
    FieldQuadric field;
    std::uint32_t stamp = 0;
    std::uint32_t mark = 0; ///< MarkStamp when already listed (PushEdges)
    char onHull = 0;
    char alive = 0;
  };
  std::vector<PointRecord> Points;
  /// Fetch hint for what costing an edge reads of vertex v (its two records, five lines).
  void PrefetchVertex(Index v) const
  {
    const char* record = reinterpret_cast<const char*>(&this->Vertices[std::size_t(v)]);
    for (std::size_t line = 0; line < sizeof(VertexRecord); line += 64)
    {
      Prefetch(record + line);
    }
    Prefetch(&this->Points[std::size_t(v)]);
  }
  bool HasScalars = false;
  /// (line-aligned: with 32-byte cells, a cell never straddles two cache lines)
  std::vector<Cell, CacheLineAllocator<Cell>> Cells;
  std::vector<char> CellAlive;
  std::vector<std::uint8_t> CellImaginary;
  IncidenceLists VertexCells;
  std::vector<VertexRecord> Vertices;
  std::vector<Stencil> Stencils;
  // original points (tracked only with a scalar error bound)
  bool TrackScalarError = false;
  std::vector<glm::dvec3> OriginalPositions;
  std::vector<double> OriginalScalars;
  std::vector<std::vector<Index>> Contained;      ///< per cell: original points inside it
  std::vector<std::pair<Index, Index>> Placement; ///< scratch: original point -> new cell slot

  // boundary-side tests (feature lines of the real boundary)
  bool UseFeatures = false;
  std::vector<std::vector<Index>> FeatureNeighbours; ///< per vertex: ends of its feature edges
  std::vector<char> Irregular; ///< non-manifold places of the real boundary: never move
  double FoldCosine = -1.0;
  /// a face (kept, x, y), x < y, of new cell k opposite its local vertex j
  struct FoldFace
  {
    Index x, y;
    std::size_t k;
    int j;
  };
  std::vector<FoldFace> FoldFaces;

  EdgeQueue Queue;
  /// false in the random phase of MultipleChoice: no queue, nothing re-queued, and AliveCells
  /// kept up to date
  bool Greedy = true;
  /// MultipleChoice: the cells to draw from, in cell order (new cells at the end; entries of
  /// cells that died since the last compaction are skipped), and how many of them are dead
  std::vector<Index> AliveCells;
  std::size_t DeadListed = 0;
  SplitMix64 Random; ///< MultipleChoice: the seeded draws
  Index RealCells = 0;
  double Diagonal = 1.0;
  double ScalarRange = 1.0;

  // scratch of the candidate being built
  std::vector<Index> Star;      ///< old cells around a or b
  std::vector<Index> EdgeCells; ///< old cells with both a and b
  std::vector<Index> Ring;      ///< old cells around a or b without the other one
  std::size_t RingOfA = 0;      ///< Ring[0, RingOfA) contain a, the rest b
  /// NewCells[RenamedFirst, RenamedLast): the ring cells of the removed vertex (set by Build)
  std::size_t RenamedFirst = 0, RenamedLast = 0;
  /// the star's cells are all of one type and neither end is on the hull: the topology tests
  /// and the fold-over test pass without looking (see Try)
  bool PlainStar = false;
  std::vector<Cell> NewCells;    ///< replacements of the kept cells, then the cones
  std::vector<Index> NewCellIds; ///< id of each replacement (-1: a new cone cell)
  std::vector<OrientedFace> FacesOld, FacesNew;
  std::vector<Cell> OldCells;
  std::vector<Candidate> CandidateList;
  std::vector<double> RingDets; ///< Build: the determinant of each ring cell's sign test
  // scratch of Commit and PushEdges (reused: no allocation per collapse)
  std::vector<Index> NewIds, Neighbours;
  Stencil BlendScratch;
  std::uint32_t MarkStamp = 0;
};

double Simplifier::ScalarAfter(const Candidate& cand) const
{
  if (!this->HasScalars)
  {
    return 0.0;
  }
  const double sk = this->Points[std::size_t(cand.kept)].scalar;
  const double sr = this->Points[std::size_t(cand.removed)].scalar;
  return cand.weight == 0.0 ? sk
    : cand.weight == 1.0    ? sr
                            : (1.0 - cand.weight) * sk + cand.weight * sr;
}

bool Simplifier::OptimalPosition(Index k, Index r, const Quadric& q, const FieldQuadric& field,
  glm::dvec3& x, double& weight) const
{
  const glm::dvec3 pk = this->Points[std::size_t(k)].position;
  const glm::dvec3 pr = this->Points[std::size_t(r)].position;
  const glm::dvec3 e = pr - pk, mid = 0.5 * (pk + pr);
  const double e2 = glm::dot(e, e);
  if (!(e2 > 0.0))
  {
    return false;
  }
  // H: the 4 x 4 matrix of the objective over (x, 1): Q_geometric / D^2 + w^2 Q_field(B (x, 1)),
  // where B maps (x, 1) to (x / D, s(x) / R, 1) and s(x) interpolates the scalars along the edge
  double H[4][4];
  const double d2 = this->Diagonal * this->Diagonal;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      H[i][j] = q.At(i, j) / d2;
    }
  }
  if (this->HasScalars && this->Options.scalarWeight > 0.0)
  {
    const double sk = this->Points[std::size_t(k)].scalar, sr = this->Points[std::size_t(r)].scalar;
    const glm::dvec3 g = (sr - sk) / (e2 * this->ScalarRange) * e;
    double B[5][4] = {};
    for (int i = 0; i < 3; ++i)
    {
      B[i][i] = 1.0 / this->Diagonal;
    }
    B[3][0] = g.x;
    B[3][1] = g.y;
    B[3][2] = g.z;
    B[3][3] = (sk - (sr - sk) * glm::dot(pk, e) / e2) / this->ScalarRange;
    B[4][3] = 1.0;
    const double w2 = this->Options.scalarWeight * this->Options.scalarWeight;
    // B^T F B with B's zeros skipped (column j < 3 of B holds B[j][j] and B[3][j], column 3
    // holds B[3][3] and B[4][3]); the non-zero terms add up in the same order as in the full
    // product, so the values are the same
    double MB[5][4];
    for (int i = 0; i < 5; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        MB[i][j] = field.At(i, j) * B[j][j] + field.At(i, 3) * B[3][j];
      }
      MB[i][3] = field.At(i, 3) * B[3][3] + field.At(i, 4) * B[4][3];
    }
    for (int i = 0; i < 4; ++i)
    {
      const int l0 = i < 3 ? i : 3, l1 = i < 3 ? 3 : 4;
      for (int j = 0; j < 4; ++j)
      {
        H[i][j] += w2 * (B[l0][i] * MB[l0][j] + B[l1][i] * MB[l1][j]);
      }
    }
  }
  // a tiny pull towards the midpoint keeps flat and empty quadrics well posed
  const double trace = H[0][0] + H[1][1] + H[2][2];
  const double mu = 1e-6 * trace / 3.0 + 1e-12 / d2;
  glm::dmat3 A;
  glm::dvec3 rhs;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      A[j][i] = H[i][j] + (i == j ? mu : 0.0); // glm is column-major
    }
    rhs[i] = -H[i][3] + mu * mid[i];
  }
  const double det = glm::determinant(A);
  if (!(std::abs(det) > 0.0) || !std::isfinite(det))
  {
    return false;
  }
  x = glm::inverse(A) * rhs;
  if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z) ||
    glm::dot(x - mid, x - mid) > e2)
  {
    return false;
  }
  weight = std::min(1.0, std::max(0.0, glm::dot(x - pk, e) / e2));
  return true;
}

template <class Sink>
GUM_ALWAYS_INLINE inline void Simplifier::ForEachCandidate(Index a, Index b, Sink&& sink) const
{
  const VertexRecord& va = this->Vertices[std::size_t(a)];
  const VertexRecord& vb = this->Vertices[std::size_t(b)];
  const bool ha = va.onHull != 0, hb = vb.onHull != 0;
  const glm::dvec3 pa = this->Points[std::size_t(a)].position;
  const glm::dvec3 pb = this->Points[std::size_t(b)].position;
  const glm::dvec3 mid = 0.5 * (pa + pb);
  Quadric q = va.quadric;
  q.Add(vb.quadric);
  FieldQuadric field = va.field;
  field.Add(vb.field);
  auto add = [&](Index kept, Index removed, const glm::dvec3& p, bool cone, bool slide = false,
               double weight = -1.0) {
    const glm::dvec3 pk = this->Points[std::size_t(kept)].position;
    if (weight < 0.0)
    {
      weight = p == pk ? 0.0 : p == this->Points[std::size_t(removed)].position ? 1.0 : 0.5;
    }
    Candidate c{ kept, removed, p, cone, slide, weight, 0.0, 0.0 };
    const double x[3] = { p.x, p.y, p.z };
    c.geometric = std::sqrt(q.Evaluate(x)) / this->Diagonal;
    double scalar = 0.0;
    if (this->HasScalars)
    {
      // distance of (p, s) to the original cells' linear functions around both vertices
      const double y[4] = { p.x / this->Diagonal, p.y / this->Diagonal, p.z / this->Diagonal,
        this->ScalarAfter(c) / this->ScalarRange };
      scalar = std::sqrt(field.Evaluate(y));
    }
    c.cost = c.geometric + this->Options.scalarWeight * scalar;
    sink(c);
  };
  const VertexPlacement placement = this->Options.placement;
  const bool wantMid = placement != VertexPlacement::Endpoint;
  const bool wantEnd = placement != VertexPlacement::Midpoint;
  const bool wantOptimal = placement == VertexPlacement::Optimal;
  glm::dvec3 optimum;
  double weight = 0.5;
  if (ha && hb)
  {
    // a hull edge: only onto an endpoint, and only where the hull stays flat (checked in Build)
    add(a, b, pa, false, true);
    add(b, a, pb, false, true);
  }
  else if (!ha && !hb)
  {
    if (wantOptimal && this->OptimalPosition(a, b, q, field, optimum, weight))
    {
      add(a, b, optimum, false, false, weight);
    }
    if (wantMid)
    {
      add(a, b, mid, false);
    }
    if (wantEnd)
    {
      add(a, b, pa, false);
      add(b, a, pb, false);
    }
  }
  else
  {
    // one hull vertex h (never moves) and one other vertex o
    const Index h = ha ? a : b, o = ha ? b : a;
    const glm::dvec3 ph = ha ? pa : pb, po = ha ? pb : pa;
    if (wantEnd || !this->Options.insertHullCells)
    {
      add(h, o, ph, false); // o merges into h: the hull is untouched
    }
    if (this->Options.insertHullCells)
    {
      // hull preservation: the real cells move to o at the new position, h keeps its hull faces
      if (wantOptimal && this->OptimalPosition(o, h, q, field, optimum, weight))
      {
        add(o, h, optimum, true, false, weight);
      }
      if (wantMid)
      {
        add(o, h, mid, true);
      }
      if (wantEnd)
      {
        add(o, h, po, true);
      }
    }
  }
}

void Simplifier::Candidates(Index a, Index b, std::vector<Candidate>& list) const
{
  list.clear();
  this->ForEachCandidate(a, b, [&](const Candidate& c) { list.push_back(c); });
  // (at most four: an insertion sort, stable)
  for (std::size_t i = 1; i < list.size(); ++i)
  {
    for (std::size_t j = i; j > 0 && list[j].cost < list[j - 1].cost; --j)
    {
      std::swap(list[j], list[j - 1]);
    }
  }
}

GUM_ALWAYS_INLINE inline bool Simplifier::CheapestCost(Index a, Index b, double& cost) const
{
  bool any = false;
  cost = HUGE_VAL;
  this->ForEachCandidate(a, b, [&](const Candidate& c) {
    cost = any ? std::min(cost, c.cost) : c.cost;
    any = true;
  });
  return any;
}

bool Simplifier::TopologyAllows(Index a, Index b, const std::vector<Index>& edgeCells)
{
  const auto type = [&](Index c) { return this->CellImaginary[std::size_t(c)]; };
  // loop guard: all edge neighbours imaginary, a hull vertex whose neighbours are all imaginary
  if (this->Options.loopGuard)
  {
    bool allImaginary = true;
    for (Index c : edgeCells)
    {
      allImaginary = allImaginary && type(c) != 0;
    }
    if (allImaginary)
    {
      for (Index v : { a, b })
      {
        if (!this->Vertices[std::size_t(v)].onHull)
        {
          continue;
        }
        bool vertexAllImaginary = true;
        for (Index c : this->VertexCells[std::size_t(v)])
        {
          vertexAllImaginary = vertexAllImaginary && type(c) != 0;
        }
        if (vertexAllImaginary)
        {
          ++this->Out.rejectedLoopGuard;
          return false;
        }
      }
    }
  }
  const unsigned tests = this->Options.topologyTests;
  if (tests & NoNewConnections)
  {
    // no new connections: all edge neighbours of one type t, and both vertices have a neighbour
    // of another type
    const std::uint8_t t = type(edgeCells.front());
    bool same = true;
    for (Index c : edgeCells)
    {
      same = same && type(c) == t;
    }
    if (same)
    {
      auto hasOther = [&](Index v) {
        for (Index c : this->VertexCells[std::size_t(v)])
        {
          if (type(c) != t)
          {
            return true;
          }
        }
        return false;
      };
      if (hasOther(a) && hasOther(b))
      {
        ++this->Out.rejectedTopology;
        return false;
      }
    }
  }
  if (tests & (NoDisconnections | NoNewFaceConnections))
  {
    for (Index c : edgeCells)
    {
      const Cell& cell = this->Cells[std::size_t(c)];
      const std::uint8_t t = type(c);
      int sameType = 0, otherType = 0;
      for (int k = 0; k < 4; ++k)
      {
        // the faces not containing the edge are the ones opposite a or b
        if (cell[std::size_t(k)] != a && cell[std::size_t(k)] != b)
        {
          continue;
        }
        const Index x = cell[std::size_t((k + 1) % 4)], y = cell[std::size_t((k + 2) % 4)],
                    z = cell[std::size_t((k + 3) % 4)];
        const Index n = this->FaceNeighbor(c, x, y, z);
        if (n >= 0)
        {
          (type(n) == t ? sameType : otherType)++;
        }
      }
      // no disconnections: isolated (no face neighbour of its type across its two other faces)
      // no new face connections: actively isolated (both other faces shared with cells of the
      // other type)
      if (((tests & NoDisconnections) && sameType == 0) ||
        ((tests & NoNewFaceConnections) && otherType == 2))
      {
        ++this->Out.rejectedTopology;
        return false;
      }
    }
  }
  return true;
}

bool Simplifier::FeatureAllows(const Candidate& cand) const
{
  if (!this->UseFeatures)
  {
    return true;
  }
  const Index k = cand.kept, r = cand.removed;
  const auto& fk = this->FeatureNeighbours[std::size_t(k)];
  const auto& fr = this->FeatureNeighbours[std::size_t(r)];
  const bool kMoves = cand.position != this->Points[std::size_t(k)].position;
  // a vertex on a feature line or at an irregular place never moves off it
  if (kMoves && (!fk.empty() || this->Irregular[std::size_t(k)]))
  {
    return false;
  }
  const bool rPlain = fr.empty() && !this->Irregular[std::size_t(r)];
  if (cand.coneHull)
  {
    // hull preservation takes the real cells away from the hull vertex r: only where r is no
    // feature vertex
    return rPlain;
  }
  if (rPlain)
  {
    return true;
  }
  // r lies inside a feature line (exactly two feature edges): it may slide along one onto k
  return !this->Irregular[std::size_t(r)] && fr.size() == 2 && !kMoves &&
    std::find(fr.begin(), fr.end(), k) != fr.end();
}

bool Simplifier::FoldOverAllows(const Candidate& cand)
{
  if (this->FoldCosine <= -1.0)
  {
    return true;
  }
  // the real cells' faces at the merged vertex not shared with another real cell are the real
  // boundary there (every cell across such a face contains the vertex, so is in NewCells)
  auto& faces = this->FoldFaces;
  faces.clear();
  for (std::size_t k = 0; k < this->NewCells.size(); ++k)
  {
    const Index id = this->NewCellIds[k];
    if (id < 0 || this->CellImaginary[std::size_t(id)])
    {
      continue;
    }
    const Cell& cell = this->NewCells[k];
    for (int j = 0; j < 4; ++j)
    {
      if (cell[std::size_t(j)] == cand.kept)
      {
        continue;
      }
      // every new cell contains `kept`, so do its faces here: the other two ids name the face
      Index x = -1, y = -1;
      for (int m = 0; m < 3; ++m)
      {
        const Index v = cell[std::size_t(OutwardFace[j][m])];
        if (v != cand.kept)
        {
          (x < 0 ? x : y) = v;
        }
      }
      faces.push_back({ std::min(x, y), std::max(x, y), k, j });
    }
  }
  std::sort(faces.begin(), faces.end(),
    [](const FoldFace& f, const FoldFace& g) { return f.x < g.x || (f.x == g.x && f.y < g.y); });
  for (std::size_t r = 0; r < faces.size();)
  {
    std::size_t e = r + 1;
    while (e < faces.size() && faces[e].x == faces[r].x && faces[e].y == faces[r].y)
    {
      ++e;
    }
    if (e - r == 1)
    {
      const std::size_t k = faces[r].k;
      const int j = faces[r].j;
      const Cell& now = this->NewCells[k];
      const Cell& before = this->Cells[std::size_t(this->NewCellIds[k])];
      glm::dvec3 pn[3], pb[3];
      for (int m = 0; m < 3; ++m)
      {
        pn[m] = this->Position(now[std::size_t(OutwardFace[j][m])], cand);
        pb[m] = this->Points[std::size_t(before[std::size_t(OutwardFace[j][m])])].position;
      }
      const glm::dvec3 nn = glm::cross(pn[1] - pn[0], pn[2] - pn[0]);
      const glm::dvec3 nb = glm::cross(pb[1] - pb[0], pb[2] - pb[0]);
      if (glm::dot(nn, nb) < this->FoldCosine * glm::length(nn) * glm::length(nb))
      {
        ++this->Out.rejectedFoldOver;
        return false;
      }
    }
    r = e;
  }
  return true;
}

GUM_ALWAYS_INLINE inline bool Simplifier::HullSlideAllows(const Candidate& cand)
{
  // both vertices on the hull: every hull face around the removed vertex must stay in its
  // plane when the vertex moves onto the kept one (the hull is then unchanged)
  const Index r = cand.removed;
  const glm::dvec3 to = this->Points[std::size_t(cand.kept)].position;
  for (Index c : this->VertexCells[std::size_t(r)])
  {
    const Cell& cell = this->Cells[std::size_t(c)];
    for (int k = 0; k < 4; ++k)
    {
      if (cell[std::size_t(k)] == r)
      {
        continue;
      }
      const Index x = cell[std::size_t(OutwardFace[k][0])];
      const Index y = cell[std::size_t(OutwardFace[k][1])];
      const Index z = cell[std::size_t(OutwardFace[k][2])];
      // (a hull face has three hull vertices: the cheap test first)
      if (x == cand.kept || y == cand.kept || z == cand.kept || !this->OnHullFace(x, y, z) ||
        this->FaceNeighbor(c, x, y, z) >= 0)
      {
        continue;
      }
      if (FastOrient3D(this->Points[std::size_t(x)].position, this->Points[std::size_t(y)].position,
            this->Points[std::size_t(z)].position, to) != 0)
      {
        ++this->Out.rejectedHull;
        return false;
      }
    }
  }
  return true;
}

GUM_ALWAYS_INLINE inline bool Simplifier::RingStaysPositive(const Candidate& cand, Index a)
{
  // inversion test: every new cell positive (exact). First the ring, straight from the old
  // cells with the two vertices at the new position (no copies for the many candidates that
  // fail here): the removed vertex's cells first (they change most), a cell of the kept vertex
  // only when that vertex moves (else it is the old, positive cell); then the hull cones
  // (AddHullCones)
  const Index kept = cand.kept, removed = cand.removed;
  const bool keptMoves = cand.position != this->Points[std::size_t(kept)].position;
  const std::size_t ring = this->Ring.size();
  const bool keptIsA = kept == a;
  const std::size_t removedFirst = keptIsA ? this->RingOfA : 0;
  const std::size_t removedLast = keptIsA ? ring : this->RingOfA;
  const std::size_t keptFirst = keptIsA ? 0 : this->RingOfA;
  const std::size_t keptLast = keptIsA ? this->RingOfA : ring;
  this->RenamedFirst = removedFirst;
  this->RenamedLast = removedLast;
  const PointRecord* points = this->Points.data();
  auto at = [&](Index v) {
    return v == removed || v == kept ? cand.position : points[std::size_t(v)].position;
  };
  // (the signs first, keeping the determinants: most candidates fail on a sign, and the
  // sliver test then runs only for those that pass)
  std::vector<double>& dets = this->RingDets;
  if (dets.size() < ring)
  {
    dets.resize(ring);
  }
  auto corners = [&](std::size_t k, glm::dvec3* p) {
    const Cell& cell = this->Cells[std::size_t(this->Ring[k])];
    for (int j = 0; j < 4; ++j)
    {
      p[j] = at(cell[std::size_t(j)]);
    }
  };
  auto positiveOld = [&](std::size_t k) {
    glm::dvec3 p[4];
    corners(k, p);
    return FastOrient3D(p[0], p[1], p[2], p[3], &dets[k]) > 0;
  };
  bool valid = true;
  for (std::size_t k = removedFirst; valid && k < removedLast; ++k)
  {
    valid = positiveOld(k);
  }
  for (std::size_t k = keptFirst; valid && keptMoves && k < keptLast; ++k)
  {
    valid = positiveOld(k);
  }
  if (!valid)
  {
    ++this->Out.rejectedInversion;
    return false;
  }
  if (this->Options.minRelativeVolume > 0.0)
  {
    auto sliverOld = [&](std::size_t k) {
      glm::dvec3 p[4];
      corners(k, p);
      return this->IsSliver(p[0], p[1], p[2], p[3], dets[k]);
    };
    bool sliver = false;
    for (std::size_t k = removedFirst; !sliver && k < removedLast; ++k)
    {
      sliver = sliverOld(k);
    }
    for (std::size_t k = keptFirst; !sliver && keptMoves && k < keptLast; ++k)
    {
      sliver = sliverOld(k);
    }
    if (sliver)
    {
      ++this->Out.rejectedSliver;
      return false;
    }
  }
  return true;
}

GUM_ALWAYS_INLINE inline void Simplifier::RenameRing(const Candidate& cand)
{
  // replacements: every ring cell with `removed` renamed to `kept`
  const Index kept = cand.kept, removed = cand.removed;
  this->NewCells.clear();
  this->NewCellIds.clear();
  for (Index c : this->Ring)
  {
    Cell cell = this->Cells[std::size_t(c)];
    for (Index& v : cell)
    {
      v = v == removed ? kept : v;
    }
    this->NewCells.push_back(cell);
    this->NewCellIds.push_back(c);
  }
}

GUM_ALWAYS_INLINE inline bool Simplifier::AddHullCones(const Candidate& cand)
{
  // hull preservation: the hull faces around the hull vertex, coned to the kept vertex
  const Index kept = cand.kept;
  const Index h = cand.removed;
  const std::size_t ring = this->Ring.size();
  for (Index c : this->VertexCells[std::size_t(h)])
  {
    const Cell& cell = this->Cells[std::size_t(c)];
    for (int k = 0; k < 4; ++k)
    {
      if (cell[std::size_t(k)] == h)
      {
        continue; // the face opposite h does not contain it
      }
      const Index x = cell[std::size_t(OutwardFace[k][0])];
      const Index y = cell[std::size_t(OutwardFace[k][1])];
      const Index z = cell[std::size_t(OutwardFace[k][2])];
      if (!this->OnHullFace(x, y, z) || this->FaceNeighbor(c, x, y, z) >= 0)
      {
        continue;
      }
      // outward hull face (x, y, z): the kept vertex must lie strictly inside its plane
      this->NewCells.push_back({ x, z, y, kept });
      this->NewCellIds.push_back(-1);
    }
  }
  bool valid = true;
  bool sliver = false;
  for (std::size_t k = ring; valid && k < this->NewCells.size(); ++k)
  {
    const Cell& cell = this->NewCells[k];
    const glm::dvec3 p0 = this->Position(cell[0], cand), p1 = this->Position(cell[1], cand),
                     p2 = this->Position(cell[2], cand), p3 = this->Position(cell[3], cand);
    double det;
    valid = FastOrient3D(p0, p1, p2, p3, &det) > 0;
    sliver = valid && this->IsSliver(p0, p1, p2, p3, det);
    valid = valid && !sliver;
  }
  if (!valid)
  {
    ++(sliver ? this->Out.rejectedSliver : this->Out.rejectedInversion);
    return false;
  }
  return true;
}

/// The boundary faces of `cells` (faces used once), sorted; false when a face is shared by more
/// than two cells, or by two on the same side.
bool BoundaryFacesOf(const std::vector<Cell>& cells, std::vector<OrientedFace>& faces)
{
  faces.clear();
  for (const Cell& cell : cells)
  {
    for (int k = 0; k < 4; ++k)
    {
      faces.push_back(MakeFace(cell[std::size_t(OutwardFace[k][0])],
        cell[std::size_t(OutwardFace[k][1])], cell[std::size_t(OutwardFace[k][2])]));
    }
  }
  std::sort(faces.begin(), faces.end());
  std::size_t w = 0;
  for (std::size_t r = 0; r < faces.size();)
  {
    std::size_t e = r + 1;
    while (e < faces.size() && faces[e].ids == faces[r].ids)
    {
      ++e;
    }
    if (e - r == 1)
    {
      faces[w++] = faces[r];
    }
    else if (e - r != 2 || faces[r].parity == faces[r + 1].parity)
    {
      return false; // shared by more than two cells, or by two on the same side
    }
    r = e;
  }
  faces.resize(w);
  return true;
}

bool Simplifier::LocallyConforming()
{
  // local conformity: the same oriented boundary, inner faces shared by exactly two cells
  std::vector<Cell>& oldCells = this->OldCells;
  oldCells.clear();
  for (Index c : this->Star)
  {
    oldCells.push_back(this->Cells[std::size_t(c)]);
  }
  // (with hull cones the hull faces around h are boundary faces of both: the cones keep them)
  if (!BoundaryFacesOf(oldCells, this->FacesOld) ||
    !BoundaryFacesOf(this->NewCells, this->FacesNew) || this->FacesOld != this->FacesNew)
  {
    ++this->Out.rejectedConformity;
    return false;
  }
  return true;
}

bool Simplifier::Build(const Candidate& cand, Index a)
{
  // (the hull slide first: it needs no new cells, and it rejects most hull edges)
  if (cand.hullSlide && !this->HullSlideAllows(cand))
  {
    return false;
  }
  if (!this->RingStaysPositive(cand, a))
  {
    return false;
  }
  this->RenameRing(cand);
  if (cand.coneHull && !this->AddHullCones(cand))
  {
    return false;
  }
  return !this->Options.verifyConformity || this->LocallyConforming();
}

bool Simplifier::ScalarErrorAllows(const Candidate& cand)
{
  if (!this->TrackScalarError)
  {
    return true;
  }
  const double sNew = this->ScalarAfter(cand);
  auto scalarOf = [&](Index v) {
    return v == cand.kept ? sNew : this->Points[std::size_t(v)].scalar;
  };
  this->Placement.clear();
  for (Index c : this->Star)
  {
    for (Index p : this->Contained[std::size_t(c)])
    {
      const glm::dvec3 x = this->OriginalPositions[std::size_t(p)];
      // the new cell with the largest smallest barycentric coordinate contains x
      Index best = -1;
      double bestMin = -HUGE_VAL, bestValue = 0.0;
      for (std::size_t k = 0; k < this->NewCells.size(); ++k)
      {
        const Cell& cell = this->NewCells[k];
        glm::dvec3 q[4];
        for (int j = 0; j < 4; ++j)
        {
          q[j] = this->Position(cell[std::size_t(j)], cand);
        }
        const double v = SignedVolume(q[0], q[1], q[2], q[3]);
        if (!(v > 0.0))
        {
          continue;
        }
        const double l[4] = { SignedVolume(x, q[1], q[2], q[3]) / v,
          SignedVolume(q[0], x, q[2], q[3]) / v, SignedVolume(q[0], q[1], x, q[3]) / v,
          SignedVolume(q[0], q[1], q[2], x) / v };
        const double lowest = std::min(std::min(l[0], l[1]), std::min(l[2], l[3]));
        if (lowest > bestMin)
        {
          bestMin = lowest;
          best = Index(k);
          bestValue = 0.0;
          for (int j = 0; j < 4; ++j)
          {
            bestValue += l[j] * scalarOf(cell[std::size_t(j)]);
          }
        }
      }
      if (best < 0)
      {
        ++this->Out.rejectedError;
        return false;
      }
      const double error = std::abs(bestValue - this->OriginalScalars[std::size_t(p)]);
      if (error > this->Options.maxScalarError)
      {
        ++this->Out.rejectedError;
        return false;
      }
      this->Placement.emplace_back(p, best);
    }
  }
  return true;
}

bool Simplifier::Try(Index a, Index b, double queuedCost)
{
  // the star: cells around a or b; the ring: those without the other vertex
  this->Star.clear();
  this->EdgeCells.clear();
  this->Ring.clear();
  const std::uint8_t* imaginary = this->CellImaginary.data();
  for (Index v : { a, b })
  {
    for (Index c : this->VertexCells[std::size_t(v)])
    {
      Prefetch(&this->Cells[std::size_t(c)]); // (the misses of the loops below overlap)
      Prefetch(imaginary + c);
    }
  }
  unsigned types = 0; // bit 0: a real cell, bit 1: an imaginary one
  for (Index c : this->VertexCells[std::size_t(a)])
  {
    this->Star.push_back(c);
    types |= imaginary[c] ? 2u : 1u;
    if (this->Contains(this->Cells[std::size_t(c)], b))
    {
      this->EdgeCells.push_back(c);
    }
    else
    {
      this->Ring.push_back(c);
    }
  }
  if (this->EdgeCells.empty())
  {
    return false; // no longer an edge
  }
  this->RingOfA = this->Ring.size();
  for (Index c : this->VertexCells[std::size_t(b)])
  {
    if (!this->Contains(this->Cells[std::size_t(c)], a))
    {
      this->Star.push_back(c);
      this->Ring.push_back(c);
      types |= imaginary[c] ? 2u : 1u;
    }
  }
  // One type and no hull vertex: no face at a or b lies on the hull, so every face at a, b or
  // the merged vertex is shared by two cells of that type. Then the loop guard (needs a hull
  // vertex), no new connections (no vertex has a neighbour of another type), no (face)
  // disconnections (every edge cell's faces at a or b have a neighbour of its own type) pass,
  // and no real boundary face touches the merged vertex, so the fold-over test has nothing to
  // check.
  this->PlainStar =
    types != 3u && !this->Vertices[std::size_t(a)].onHull && !this->Vertices[std::size_t(b)].onHull;
  std::vector<Candidate>& candidates = this->CandidateList;
  this->Candidates(a, b, candidates);
  if (candidates.empty())
  {
    ++this->Out.rejectedHull;
    return false;
  }
  // the geometric tests reject most edges, so they come first; the topology tests once per edge
  bool topologyChecked = false;
  const double tolerance = 1e-12 + 1e-9 * std::abs(queuedCost);
  for (std::size_t k = 0; k < candidates.size(); ++k)
  {
    const Candidate cand = candidates[k];
    if (cand.geometric > this->Options.maxBoundaryError)
    {
      ++this->Out.rejectedError;
      continue;
    }
    if (!this->FeatureAllows(cand))
    {
      ++this->Out.rejectedFeature;
      continue;
    }
    if (!this->Build(cand, a) || (!this->PlainStar && !this->FoldOverAllows(cand)))
    {
      continue;
    }
    if (cand.cost > queuedCost + tolerance)
    {
      // valid, but dearer than its queue position: let it wait for its turn (multiple
      // choice: the next candidate drawn is cheaper, it goes first)
      ++this->Out.requeued;
      if (this->Greedy)
      {
        this->Queue.Push({ cand.cost, std::min(a, b), std::max(a, b),
          this->Vertices[std::size_t(std::min(a, b))].stamp,
          this->Vertices[std::size_t(std::max(a, b))].stamp });
      }
      return false;
    }
    if (!topologyChecked && !this->PlainStar)
    {
      if (!this->TopologyAllows(a, b, this->EdgeCells))
      {
        return false;
      }
      topologyChecked = true;
    }
    if (!this->ScalarErrorAllows(cand))
    {
      continue;
    }
    this->Commit(cand);
    return true;
  }
  return false;
}

void Simplifier::Commit(const Candidate& cand)
{
  const Index kept = cand.kept, removed = cand.removed;
  // scalars, stencils, quadrics of the kept vertex
  if (this->HasScalars)
  {
    this->Points[std::size_t(kept)].scalar = this->ScalarAfter(cand);
  }
  if (cand.weight == 1.0)
  {
    this->Stencils[std::size_t(kept)] = this->Stencils[std::size_t(removed)];
  }
  else if (cand.weight > 0.0)
  {
    Blend(this->Stencils[std::size_t(kept)], 1.0 - cand.weight,
      this->Stencils[std::size_t(removed)], cand.weight, this->BlendScratch);
    this->Stencils[std::size_t(kept)].swap(this->BlendScratch);
  }
  if (this->UseFeatures && !this->FeatureNeighbours[std::size_t(removed)].empty())
  {
    // `removed` slid along its feature line onto `kept`: its feature edges now end at `kept`
    auto& fk = this->FeatureNeighbours[std::size_t(kept)];
    for (Index x : this->FeatureNeighbours[std::size_t(removed)])
    {
      auto& fx = this->FeatureNeighbours[std::size_t(x)];
      fx.erase(std::remove(fx.begin(), fx.end(), removed), fx.end());
      if (x != kept && std::find(fx.begin(), fx.end(), kept) == fx.end())
      {
        fx.push_back(kept);
        fk.push_back(x);
      }
    }
    this->FeatureNeighbours[std::size_t(removed)].clear();
  }
  this->Vertices[std::size_t(kept)].quadric.Add(this->Vertices[std::size_t(removed)].quadric);
  this->Vertices[std::size_t(kept)].field.Add(this->Vertices[std::size_t(removed)].field);
  this->Points[std::size_t(kept)].position = cand.position;
  this->Out.maxBoundaryError = std::max(this->Out.maxBoundaryError, cand.geometric);

  // cells: edge neighbours die, the others are renamed in place, cones are appended.
  // Incidence lists: a dying cell leaves its vertices' lists; every cell of `removed` dies or
  // is renamed, so its list empties, and the renamed ones join `kept`'s (their other vertices
  // already list them); a cone joins all four lists.
  for (Index c : this->EdgeCells)
  {
    for (Index v : this->Cells[std::size_t(c)])
    {
      if (v != removed)
      {
        this->VertexCells.Erase(std::size_t(v), c);
      }
    }
  }
  this->VertexCells.Clear(std::size_t(removed));
  for (Index c : this->EdgeCells)
  {
    this->CellAlive[std::size_t(c)] = 0;
    this->DeadListed += this->Greedy ? 0 : 1;
    if (!this->CellImaginary[std::size_t(c)])
    {
      --this->RealCells;
    }
    if (this->TrackScalarError)
    {
      this->Contained[std::size_t(c)].clear();
    }
  }
  std::vector<Index>& newIds = this->NewIds;
  newIds.assign(this->NewCells.size(), -1);
  for (std::size_t k = 0; k < this->NewCells.size(); ++k)
  {
    Index id = this->NewCellIds[k];
    if (id < 0)
    {
      id = Index(this->Cells.size());
      this->Cells.push_back(this->NewCells[k]);
      this->CellAlive.push_back(1);
      this->CellImaginary.push_back(1);
      if (this->TrackScalarError)
      {
        this->Contained.emplace_back();
      }
      if (!this->Greedy)
      {
        this->AliveCells.push_back(id);
      }
      ++this->Out.hullCellsInserted;
    }
    else
    {
      this->Cells[std::size_t(id)] = this->NewCells[k];
      if (this->TrackScalarError)
      {
        this->Contained[std::size_t(id)].clear();
      }
    }
    newIds[k] = id;
  }
  if (this->TrackScalarError)
  {
    for (const auto& placed : this->Placement)
    {
      this->Contained[std::size_t(newIds[std::size_t(placed.second)])].push_back(placed.first);
    }
  }
  for (std::size_t k = this->RenamedFirst; k < this->RenamedLast; ++k)
  {
    this->VertexCells.Push(std::size_t(kept), newIds[k]);
  }
  for (std::size_t k = this->Ring.size(); k < this->NewCells.size(); ++k)
  {
    for (Index v : this->NewCells[k])
    {
      this->VertexCells.Push(std::size_t(v), newIds[k]);
    }
  }
  if (!cand.coneHull)
  {
    this->Vertices[std::size_t(removed)].alive = 0;
  }
  ++this->Vertices[std::size_t(kept)].stamp;
  ++this->Vertices[std::size_t(removed)].stamp;
  ++this->Out.collapses;
  this->Out.steps.push_back({ this->RealCells, cand.cost, cand.geometric, kept, removed });
  if (!this->Greedy)
  {
    return; // no queue to update
  }
  this->PushEdges(kept);
  if (cand.coneHull)
  {
    this->PushEdges(removed);
  }
}

// MultipleChoice: draws come from a window of kWindow consecutive live cells (in cell order,
// which keeps neighbours near each other in memory), so that successive collapses find their
// stars in the cache; a window is left after kWindowSteps steps in a row without a collapse. A
// circuit passes every window once. Only edges no dearer than the threshold are taken; it
// starts at 0 and rises (to the cheapest edge drawn above it, by kGrowth at least) after a
// circuit that made few collapses: the collapses follow the greedy order in cost bands over
// the whole mesh. (Measured on the 100 k heat sink and trefoil and the 1 M trefoil, optimal
// placement, 90 %: windows of 16 k cells or a rise after every circuit cost 2-5 x the
// boundary quadric error; drawing from the whole mesh at once, without windows, 2-5 x too,
// and at 1 M it was no faster.)
constexpr std::size_t kWindow = 4096;
constexpr int kWindowSteps = 8;
constexpr double kGrowth = 1.25;
constexpr double kLevelDone = 8.0;

GUM_ALWAYS_INLINE inline void Simplifier::DrawPicks(std::size_t at, std::vector<Pick>& picks)
{
  // the six edges of a cell, as local vertex pairs
  static constexpr int EdgeEnds[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 },
    { 2, 3 } };
  const int k = this->Options.candidatesPerStep;
  std::uint64_t drawRandom[64];
  Index drawCell[64];
  Index drawEdge[64][2];
  picks.clear();
  const std::uint64_t span = std::min(kWindow, this->AliveCells.size() - at);
  // Three passes over the k draws, each fetching ahead what the next one reads (the cells,
  // then both ends' records), so that the draws' cache misses overlap instead of coming one
  // after another; the same random numbers in the same order, so the same picks.
  for (int d = 0; d < k; ++d)
  {
    drawRandom[d] = this->Random.Next();
    drawCell[d] = this->AliveCells[at + std::size_t(drawRandom[d] % span)];
    Prefetch(&this->Cells[std::size_t(drawCell[d])]);
    Prefetch(&this->CellAlive[std::size_t(drawCell[d])]);
  }
  for (int d = 0; d < k; ++d)
  {
    const Index c = drawCell[d];
    drawEdge[d][0] = -1;
    if (!this->CellAlive[std::size_t(c)])
    {
      continue;
    }
    const Cell& cell = this->Cells[std::size_t(c)];
    const int* ends = EdgeEnds[(drawRandom[d] >> 40) % 6];
    const Index u = cell[std::size_t(ends[0])], v = cell[std::size_t(ends[1])];
    drawEdge[d][0] = std::min(u, v);
    drawEdge[d][1] = std::max(u, v);
    this->PrefetchVertex(u);
    this->PrefetchVertex(v);
  }
  for (int d = 0; d < k; ++d)
  {
    if (drawEdge[d][0] < 0)
    {
      continue;
    }
    const Index a = drawEdge[d][0], b = drawEdge[d][1];
    bool seen = false;
    for (const Pick& p : picks)
    {
      seen = seen || (p.a == a && p.b == b);
    }
    double cost;
    if (seen || !this->CheapestCost(a, b, cost))
    {
      continue;
    }
    // (an insertion into the sorted list: stable, k is small)
    std::size_t slot = picks.size();
    picks.push_back({ cost, a, b });
    for (; slot > 0 && picks[slot - 1].cost > cost; --slot)
    {
      picks[slot] = picks[slot - 1];
    }
    picks[slot] = { cost, a, b };
  }
}

GUM_ALWAYS_INLINE inline bool Simplifier::CollapseCheapestPick(
  const std::vector<Pick>& picks, MultipleChoiceState& s)
{
  // the cheapest valid below the threshold: each edge is taken at a placement no dearer than
  // the next edge drawn
  bool collapsed = false;
  for (std::size_t i = 0; i < picks.size() && !collapsed; ++i)
  {
    if (picks[i].cost > s.threshold)
    {
      s.dearest = std::min(s.dearest, picks[i].cost);
      break;
    }
    const double limit = std::min(s.threshold, i + 1 < picks.size() ? picks[i + 1].cost : HUGE_VAL);
    collapsed = this->Try(picks[i].a, picks[i].b, limit);
  }
  return collapsed;
}

bool Simplifier::EndCircuit(MultipleChoiceState& s)
{
  // the end of a circuit: nothing collapsed and nothing dearer drawn means the tests
  // refuse what is left below the threshold, and no higher threshold would help: stall
  if (s.circuitCollapses == 0 && !(s.dearest < HUGE_VAL))
  {
    return false;
  }
  // the threshold rises once this level is nearly used up: at most kLevelDone collapses
  // per window in the whole circuit (otherwise another circuit at the same level)
  const double windows = double(this->AliveCells.size()) / double(kWindow) + 1.0;
  if (s.dearest < HUGE_VAL && double(s.circuitCollapses) <= kLevelDone * windows)
  {
    s.threshold = std::max(kGrowth * s.threshold, s.dearest);
    s.dearest = HUGE_VAL;
    ++this->Out.thresholdRaises;
  }
  s.circuitCollapses = 0;
  s.at = 0;
  if (2 * this->DeadListed > this->AliveCells.size())
  {
    // drop the dead entries, keeping the order
    std::size_t w = 0;
    for (Index c : this->AliveCells)
    {
      if (this->CellAlive[std::size_t(c)])
      {
        this->AliveCells[w++] = c;
      }
    }
    this->AliveCells.resize(w);
    this->DeadListed = 0;
  }
  return true;
}

bool Simplifier::RunMultipleChoice(
  Index target, Index toRemove, Index maxCollapses, bool& looping, ProgressVisitor* progress)
{
  std::vector<Pick> picks;
  picks.reserve(std::size_t(this->Options.candidatesPerStep));
  this->Greedy = false;
  this->Random = SplitMix64(this->Options.seed);
  this->AliveCells.clear();
  for (std::size_t c = 0; c < this->Cells.size(); ++c)
  {
    if (this->CellAlive[c])
    {
      this->AliveCells.push_back(Index(c));
    }
  }
  this->DeadListed = 0;
  MultipleChoiceState s;
  bool go = true;
  while (this->RealCells > target)
  {
    if (this->Out.collapses >= maxCollapses)
    {
      looping = true;
      break;
    }
    if (s.failed >= kWindowSteps || s.at >= this->AliveCells.size())
    {
      s.failed = 0;
      s.at += kWindow;
      if (s.at < this->AliveCells.size())
      {
        continue;
      }
      if (!this->EndCircuit(s))
      {
        break; // stalled
      }
      continue;
    }
    ++this->Out.multipleChoiceSteps;
    // draw k edges of live cells in the window, cost them, cheapest first
    this->DrawPicks(s.at, picks);
    if (!this->CollapseCheapestPick(picks, s))
    {
      ++s.failed;
      continue;
    }
    s.failed = 0;
    ++s.circuitCollapses;
    ++this->Out.multipleChoiceCollapses;
    if ((this->Out.collapses % 1024) == 0)
    {
      const double done = double(this->Out.inputRealCells - this->RealCells) / double(toRemove);
      if (!Report(progress, 0.1 + 0.8 * std::min(1.0, done)))
      {
        go = false;
        break;
      }
    }
  }
  this->Greedy = true;
  return go;
}

void Simplifier::PushEdges(Index v, bool higherOnly)
{
  // the distinct vertex neighbours (marked with a fresh stamp), in ascending order
  std::vector<Index>& neighbours = this->Neighbours;
  neighbours.clear();
  if (++this->MarkStamp == 0)
  {
    for (VertexRecord& record : this->Vertices)
    {
      record.mark = 0u;
    }
    this->MarkStamp = 1;
  }
  // (the marks' lines fetched first, all at once, instead of one miss after another in the
  // scan; each new neighbour's records fetched as soon as it is found, so that they arrive
  // while the scan goes on and the costs below find them in the cache)
  for (Index c : this->VertexCells[std::size_t(v)])
  {
    for (Index w : this->Cells[std::size_t(c)])
    {
      Prefetch(&this->Vertices[std::size_t(w)].mark);
    }
  }
  for (Index c : this->VertexCells[std::size_t(v)])
  {
    for (Index w : this->Cells[std::size_t(c)])
    {
      if (w != v && this->Vertices[std::size_t(w)].mark != this->MarkStamp)
      {
        this->Vertices[std::size_t(w)].mark = this->MarkStamp;
        neighbours.push_back(w);
        this->PrefetchVertex(w);
      }
    }
  }
  std::sort(neighbours.begin(), neighbours.end());
  for (Index w : neighbours)
  {
    if (higherOnly && w < v)
    {
      continue;
    }
    double cost;
    if (!this->CheapestCost(v, w, cost))
    {
      this->Out.rejectedHull += higherOnly ? 1 : 0; // counted once, in the first pass
      continue;
    }
    const Index a = std::min(v, w), b = std::max(v, w);
    this->Queue.Push(
      { cost, a, b, this->Vertices[std::size_t(a)].stamp, this->Vertices[std::size_t(b)].stamp });
  }
}

Status Simplifier::CheckOptions() const
{
  if (!(this->Options.targetFraction > 0.0 && this->Options.targetFraction <= 1.0))
  {
    return Status::Error("the target fraction must lie in (0, 1]");
  }
  if (!(this->Options.maxScalarError >= 0.0) || !(this->Options.maxBoundaryError >= 0.0) ||
    !(this->Options.scalarWeight >= 0.0))
  {
    return Status::Error("error bounds and weights must be >= 0");
  }
  if (!(this->Options.minRelativeVolume >= 0.0 && this->Options.minRelativeVolume < 0.1))
  {
    return Status::Error("the smallest relative cell volume must lie in [0, 0.1) (a regular "
                         "tetrahedron has 0.118)");
  }
  if (this->Options.candidatesPerStep < 1 || this->Options.candidatesPerStep > 64)
  {
    return Status::Error("the candidates per step must lie in [1, 64]");
  }
  if (this->Options.targetCells < -1)
  {
    return Status::Error("the target number of cells must be >= 0 (or -1: use the fraction)");
  }
  if (!(this->Options.featureAngleDegrees >= 0.0 && this->Options.featureAngleDegrees <= 180.0) ||
    !(this->Options.foldOverAngleDegrees > 0.0 && this->Options.foldOverAngleDegrees <= 180.0))
  {
    return Status::Error("the feature angle must lie in [0, 180] and the fold-over angle in "
                         "(0, 180] degrees");
  }
  return Status::Ok();
}

Status Simplifier::CheckInput(TetMesh& mesh, const ScalarView& scalars) const
{
  Status st = mesh.Validate();
  if (!st.HasResult())
  {
    return st;
  }
  const Index n = mesh.NumberOfCells();
  const Index np = mesh.NumberOfPoints();
  if (n == 0)
  {
    return Status::Error("the mesh has no cells");
  }
  if (!scalars.Empty() && scalars.Size() != np)
  {
    return Status::Error("the scalar array has " + std::to_string(scalars.Size()) +
      " values but the mesh has " + std::to_string(np) + " points");
  }
  st = this->CheckOptions();
  if (!st.HasResult())
  {
    return st;
  }
  for (Index t = 0; t < n; ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      const glm::dvec3 p = mesh.CellPoint(t, k);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      {
        return Status::Error(
          "point " + std::to_string(mesh.Tets().Vertex(t, k)) + " has a non-finite coordinate");
      }
    }
  }
  MeshPropertiesOptions po;
  po.gradients = false;
  MeshPropertiesResult props;
  st = ComputeMeshProperties(mesh, ScalarView(), po, props);
  if (!st.HasResult())
  {
    return st;
  }
  if (!props.isConvex)
  {
    return Status::Error("the mesh is not convex (" + std::to_string(props.numberOfComponents) +
      " components, " + std::to_string(props.NumberOfNonConvexEdges()) +
      " non-convex boundary edges, " + std::to_string(props.numberOfInvertedCells) +
      " inverted and " + std::to_string(props.numberOfDegenerateCells) +
      " degenerate cells): edge collapses need a convexified mesh; run gumConvexify first");
  }
  return Status::Ok();
}

Status Simplifier::LoadMesh(
  const TetMesh& mesh, const std::uint8_t* imaginary, const ScalarView& scalars)
{
  const Index n = mesh.NumberOfCells();
  const Index np = mesh.NumberOfPoints();
  this->HasScalars = !scalars.Empty();
  this->TrackScalarError = this->HasScalars && std::isfinite(this->Options.maxScalarError);
  this->Points.assign(std::size_t(np), PointRecord());
  this->Vertices.assign(std::size_t(np), VertexRecord());
  glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
  double smin = HUGE_VAL, smax = -HUGE_VAL;
  for (Index p = 0; p < np; ++p)
  {
    this->Points[std::size_t(p)].position = mesh.Point(p);
    if (this->HasScalars)
    {
      this->Points[std::size_t(p)].scalar = scalars[p];
    }
  }
  this->Cells.resize(std::size_t(n));
  this->CellAlive.assign(std::size_t(n), 1);
  this->CellImaginary.assign(std::size_t(n), 0);
  {
    std::vector<Index> counts(std::size_t(np), 0);
    for (Index t = 0; t < n; ++t)
    {
      this->Cells[std::size_t(t)] = mesh.Tets()[t];
      this->CellImaginary[std::size_t(t)] = imaginary && imaginary[t] ? 1 : 0;
      this->RealCells += this->CellImaginary[std::size_t(t)] == 0;
      for (Index v : this->Cells[std::size_t(t)])
      {
        ++counts[std::size_t(v)];
        this->Vertices[std::size_t(v)].alive = 1;
      }
    }
    this->VertexCells.Init(counts);
    for (Index t = 0; t < n; ++t)
    {
      for (Index v : this->Cells[std::size_t(t)])
      {
        this->VertexCells.Push(std::size_t(v), t);
      }
    }
  }
  for (Index p = 0; p < np; ++p)
  {
    if (!this->Vertices[std::size_t(p)].alive)
    {
      continue;
    }
    const glm::dvec3 x = this->Points[std::size_t(p)].position;
    lo = glm::min(lo, x);
    hi = glm::max(hi, x);
    if (this->HasScalars)
    {
      smin = std::min(smin, this->Points[std::size_t(p)].scalar);
      smax = std::max(smax, this->Points[std::size_t(p)].scalar);
      if (!std::isfinite(this->Points[std::size_t(p)].scalar))
      {
        return Status::Error("the scalar of point " + std::to_string(p) + " is not finite");
      }
    }
  }
  this->Diagonal = glm::length(hi - lo) > 0.0 ? glm::length(hi - lo) : 1.0;
  this->ScalarRange = this->HasScalars && smax > smin ? smax - smin : 1.0;
  this->Out.inputRealCells = this->RealCells;
  return Status::Ok();
}

void Simplifier::BuildBoundaryQuadrics(
  const TetMesh& mesh, std::vector<std::array<Index, 3>>& realBoundary)
{
  for (const FaceRef& f : mesh.BoundaryFaces())
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Vertices[std::size_t(mesh.FacePoint(f.cell, f.face, k))].onHull = 1;
    }
  }
  for (Index t = 0; t < mesh.NumberOfCells(); ++t)
  {
    if (this->CellImaginary[std::size_t(t)])
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      const Index u = mesh.Neighbor(t, i);
      if (u >= 0 && !this->CellImaginary[std::size_t(u)])
      {
        continue;
      }
      const glm::dvec3 p0 = mesh.Point(mesh.FacePoint(t, i, 0));
      const glm::dvec3 p1 = mesh.Point(mesh.FacePoint(t, i, 1));
      const glm::dvec3 p2 = mesh.Point(mesh.FacePoint(t, i, 2));
      const glm::dvec3 normal = glm::cross(p1 - p0, p2 - p0);
      const double length = glm::length(normal);
      if (!(length > 0.0))
      {
        continue;
      }
      const glm::dvec3 unit = normal / length;
      for (int k = 0; k < 3; ++k)
      {
        const double n3[3] = { unit.x, unit.y, unit.z };
        this->Vertices[std::size_t(mesh.FacePoint(t, i, k))].quadric.AddPlane(
          n3, -glm::dot(unit, p0));
      }
      // outward: face i lies opposite local vertex (i + 3) mod 4 of the (positive) cell
      const int* f = OutwardFace[(i + 3) % 4];
      realBoundary.push_back(
        { mesh.Tets().Vertex(t, f[0]), mesh.Tets().Vertex(t, f[1]), mesh.Tets().Vertex(t, f[2]) });
    }
  }
}

Status Simplifier::LoadFeatures(
  const TetMesh& mesh, const std::vector<std::array<Index, 3>>& realBoundary)
{
  const Index np = mesh.NumberOfPoints();
  BoundarySurfaceOptions bo;
  bo.featureAngleDegrees = this->Options.featureAngleDegrees;
  BoundarySurfaceResult surface;
  const Status st = AnalyzeBoundarySurface(mesh.Points(), realBoundary, bo, surface);
  if (!st.HasResult())
  {
    return st;
  }
  this->Out.boundaryFaces = surface.numberOfTriangles;
  this->Out.boundaryDefects = surface.Describe();
  this->UseFeatures = this->Options.featureAngleDegrees < 180.0;
  this->FeatureNeighbours.assign(std::size_t(np), {});
  this->Irregular.assign(std::size_t(np), 0);
  if (this->UseFeatures)
  {
    this->Out.featureEdges = Index(surface.featureEdges.size());
    for (const auto& e : surface.featureEdges)
    {
      this->FeatureNeighbours[std::size_t(e[0])].push_back(e[1]);
      this->FeatureNeighbours[std::size_t(e[1])].push_back(e[0]);
    }
    for (Index p : surface.irregularPoints)
    {
      this->Irregular[std::size_t(p)] = 1;
    }
  }
  this->FoldCosine = this->Options.foldOverAngleDegrees >= 180.0
    ? -1.0
    : std::cos(this->Options.foldOverAngleDegrees * M_PI / 180.0);
  return Status::Ok();
}

void Simplifier::BuildFieldQuadrics(const TetMesh& mesh)
{
  for (Index t = 0; t < mesh.NumberOfCells(); ++t)
  {
    if (this->CellImaginary[std::size_t(t)])
    {
      continue;
    }
    glm::dvec3 p[4];
    double v[4];
    for (int k = 0; k < 4; ++k)
    {
      p[k] = mesh.CellPoint(t, k) / this->Diagonal;
      v[k] = this->Points[std::size_t(mesh.Tets().Vertex(t, k))].scalar / this->ScalarRange;
    }
    glm::dvec3 g;
    if (!LinearGradient(p, v, g))
    {
      continue;
    }
    const double c = v[0] - glm::dot(g, p[0]);
    // g . x - s + c = 0, normalised
    const double length = std::sqrt(glm::dot(g, g) + 1.0);
    const double n4[4] = { g.x / length, g.y / length, g.z / length, -1.0 / length };
    for (int k = 0; k < 4; ++k)
    {
      this->Vertices[std::size_t(mesh.Tets().Vertex(t, k))].field.AddPlane(n4, c / length);
    }
  }
}

void Simplifier::InitStencilsAndTracking(Index n, Index np)
{
  this->Stencils.resize(std::size_t(np));
  for (Index p = 0; p < np; ++p)
  {
    this->Stencils[std::size_t(p)] = { { p, 1.0 } };
  }
  if (!this->TrackScalarError)
  {
    return;
  }
  // every point of a real cell is tracked, placed in one of its cells
  this->OriginalPositions.resize(std::size_t(np));
  this->OriginalScalars.resize(std::size_t(np));
  for (std::size_t p = 0; p < std::size_t(np); ++p)
  {
    this->OriginalPositions[p] = this->Points[p].position;
    this->OriginalScalars[p] = this->Points[p].scalar;
  }
  this->Contained.assign(std::size_t(n), {});
  for (Index p = 0; p < np; ++p)
  {
    for (Index c : this->VertexCells[std::size_t(p)])
    {
      if (!this->CellImaginary[std::size_t(c)])
      {
        this->Contained[std::size_t(c)].push_back(p);
        break;
      }
    }
  }
}

bool Simplifier::RunGreedy(
  Index target, Index toRemove, Index maxCollapses, bool& looping, ProgressVisitor* progress)
{
  const Index np = Index(this->Points.size());
  // (multiple choice: greedy passes finish what the random steps left)
  for (int pass = 0; pass < 4 && this->RealCells > target && !looping; ++pass)
  {
    const Index before = this->Out.collapses;
    const PhaseClock fill;
    this->Queue.Clear();
    for (Index p = 0; p < np; ++p)
    {
      if (this->Vertices[std::size_t(p)].alive)
      {
        this->PushEdges(p, true);
      }
    }
    this->Out.queueSeconds += fill.WallSeconds();
    this->Out.queueCpuSeconds += fill.CpuSeconds();
    while (!this->Queue.Empty() && this->RealCells > target)
    {
      if (this->Out.collapses >= maxCollapses)
      {
        looping = true;
        break;
      }
      const QueueEntry e = this->Queue.PopTop();
      if (!this->Vertices[std::size_t(e.a)].alive || !this->Vertices[std::size_t(e.b)].alive ||
        this->Vertices[std::size_t(e.a)].stamp != e.stampA ||
        this->Vertices[std::size_t(e.b)].stamp != e.stampB)
      {
        continue;
      }
      if (this->Try(e.a, e.b, e.cost) && (this->Out.collapses % 1024) == 0)
      {
        const double done = double(this->Out.inputRealCells - this->RealCells) / double(toRemove);
        if (!Report(progress, 0.1 + 0.8 * std::min(1.0, done)))
        {
          return false;
        }
      }
    }
    if (this->Out.collapses == before)
    {
      break;
    }
  }
  return true;
}

void Simplifier::WriteOutput(bool keepImaginary)
{
  const Index np = Index(this->Points.size());
  std::vector<Index> id(std::size_t(np), -1);
  Index next = 0;
  for (std::size_t c = 0; c < this->Cells.size(); ++c)
  {
    if (!this->CellAlive[c] || (!keepImaginary && this->CellImaginary[c]))
    {
      continue;
    }
    for (Index v : this->Cells[c])
    {
      if (id[std::size_t(v)] < 0)
      {
        id[std::size_t(v)] = next++;
      }
      this->Out.tets.push_back(id[std::size_t(v)]);
    }
    this->Out.imaginary.push_back(this->CellImaginary[c]);
  }
  this->Out.points.resize(std::size_t(3 * next));
  if (this->HasScalars)
  {
    this->Out.scalars.resize(std::size_t(next));
  }
  std::vector<Index> order(static_cast<std::size_t>(next));
  for (Index p = 0; p < np; ++p)
  {
    if (id[std::size_t(p)] >= 0)
    {
      order[std::size_t(id[std::size_t(p)])] = p;
    }
  }
  this->Out.stencilOffsets.assign(1, 0);
  for (Index k = 0; k < next; ++k)
  {
    const Index p = order[std::size_t(k)];
    const glm::dvec3 x = this->Points[std::size_t(p)].position;
    this->Out.points[std::size_t(3 * k)] = x.x;
    this->Out.points[std::size_t(3 * k + 1)] = x.y;
    this->Out.points[std::size_t(3 * k + 2)] = x.z;
    if (this->HasScalars)
    {
      this->Out.scalars[std::size_t(k)] = this->Points[std::size_t(p)].scalar;
    }
    for (const auto& e : this->Stencils[std::size_t(p)])
    {
      this->Out.stencilIds.push_back(e.first);
      this->Out.stencilWeights.push_back(e.second);
    }
    this->Out.stencilOffsets.push_back(Index(this->Out.stencilIds.size()));
  }
}

double Simplifier::TrackedScalarError() const
{
  // the largest error at the tracked original points, in their final cells
  double worst = 0.0;
  for (std::size_t c = 0; c < this->Cells.size(); ++c)
  {
    if (!this->CellAlive[c])
    {
      continue;
    }
    const Cell& cell = this->Cells[c];
    glm::dvec3 q[4];
    for (int j = 0; j < 4; ++j)
    {
      q[j] = this->Points[std::size_t(cell[std::size_t(j)])].position;
    }
    const double v = SignedVolume(q[0], q[1], q[2], q[3]);
    for (Index p : this->Contained[c])
    {
      const glm::dvec3 x = this->OriginalPositions[std::size_t(p)];
      const double l[4] = { SignedVolume(x, q[1], q[2], q[3]) / v,
        SignedVolume(q[0], x, q[2], q[3]) / v, SignedVolume(q[0], q[1], x, q[3]) / v,
        SignedVolume(q[0], q[1], q[2], x) / v };
      double s = 0.0;
      for (int j = 0; j < 4; ++j)
      {
        s += l[j] * this->Points[std::size_t(cell[std::size_t(j)])].scalar;
      }
      worst = std::max(worst, std::abs(s - this->OriginalScalars[std::size_t(p)]));
    }
  }
  return worst;
}

Status Simplifier::Run(TetMesh& mesh, const std::uint8_t* imaginary, const ScalarView& scalars,
  bool keepImaginary, ProgressVisitor* progress)
{
  PhaseClock clock;
  Status st = this->CheckInput(mesh, scalars);
  if (!st.HasResult())
  {
    return st;
  }
  if (!Report(progress, 0.05))
  {
    return Status::Aborted();
  }
  const Index n = mesh.NumberOfCells();
  const Index np = mesh.NumberOfPoints();

  // ---- state ---------------------------------------------------------------------------------
  st = this->LoadMesh(mesh, imaginary, scalars);
  if (!st.HasResult())
  {
    return st;
  }
  // hull vertices (boundary of the convex mesh) and quadrics of the real boundary
  std::vector<std::array<Index, 3>> realBoundary;
  this->BuildBoundaryQuadrics(mesh, realBoundary);
  // the real boundary as a half-edge mesh (OpenMesh): feature lines and non-manifold places
  st = this->LoadFeatures(mesh, realBoundary);
  if (!st.HasResult())
  {
    return st;
  }
  // field quadrics: each real cell's linear function s = g . x + c as a hyperplane of
  // (x, s), in the normalised coordinates x / diagonal, s / range
  if (this->HasScalars)
  {
    this->BuildFieldQuadrics(mesh);
  }
  this->InitStencilsAndTracking(n, np);
  if (!Report(progress, 0.1))
  {
    return Status::Aborted();
  }

  // ---- collapses -------------------------------------------------------------------------------
  this->Out.setupSeconds = clock.WallSeconds();
  this->Out.setupCpuSeconds = clock.CpuSeconds();
  clock.Restart();
  const Index target = this->Options.targetCells >= 0
    ? this->Options.targetCells
    : std::max<Index>(
        0, Index(std::ceil(this->Options.targetFraction * double(this->Out.inputRealCells))));
  const Index toRemove = std::max<Index>(1, this->Out.inputRealCells - target);
  // hull-preserving collapses keep the hull vertex: without the loop guard they can repeat
  // forever; this bound (far above what a run with the guard needs) ends such a loop
  const Index maxCollapses = 4 * (np + n);
  bool looping = false;
  if (this->Options.selection == EdgeSelection::MultipleChoice &&
    !this->RunMultipleChoice(target, toRemove, maxCollapses, looping, progress))
  {
    return Status::Aborted();
  }
  if (!this->RunGreedy(target, toRemove, maxCollapses, looping, progress))
  {
    return Status::Aborted();
  }
  this->Out.loopSeconds = clock.WallSeconds();
  this->Out.loopCpuSeconds = clock.CpuSeconds();
  clock.Restart();
  if (!Report(progress, 0.9))
  {
    return Status::Aborted();
  }

  // ---- output ----------------------------------------------------------------------------------
  this->WriteOutput(keepImaginary);
  this->Out.maxScalarError = this->TrackScalarError ? this->TrackedScalarError() : -1.0;
  this->Out.outputSeconds = clock.WallSeconds();
  this->Out.outputCpuSeconds = clock.CpuSeconds();
  Report(progress, 1.0);
  Status result;
  if (looping)
  {
    result.AddWarning("stopped after " + std::to_string(this->Out.collapses) +
      " collapses: collapses next to the hull keep re-creating edges (enable the loop guard, "
      "LoopGuard)");
  }
  else if (this->RealCells > target)
  {
    result.AddWarning("stopped at " + std::to_string(this->RealCells) +
      " real cells, above the "
      "target of " +
      std::to_string(target) + ": no further collapse passes the tests");
  }
  return result;
}

} // namespace

Index EdgeCollapseResult::NumberOfRealCells() const
{
  Index real = 0;
  for (std::uint8_t f : this->imaginary)
  {
    real += f == 0;
  }
  return real;
}

Status SimplifyByEdgeCollapse(TetMesh& mesh, const std::uint8_t* imaginary,
  const ScalarView& scalars, const EdgeCollapseOptions& options, bool keepImaginary,
  EdgeCollapseResult& out, ProgressVisitor* progress)
{
  out = EdgeCollapseResult();
  Simplifier simplifier(options, out);
  Status st = simplifier.Run(mesh, imaginary, scalars, keepImaginary, progress);
  if (!st.HasResult())
  {
    out = EdgeCollapseResult();
  }
  return st;
}

} // namespace gum
