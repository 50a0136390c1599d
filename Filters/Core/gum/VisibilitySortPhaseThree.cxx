// SPDX-License-Identifier: BSD-3-Clause
// Phase III of gum::VisibilitySorter: the topological sort of the behind graph (thesis §4.3.1:
// MPVO-BFS, MPVO-DFS; §4.3.2: MPVOC, Tarjan's strongly connected components; §4.3.3: MPVONC and
// MPVONCC's root list). All searches are iterative (explicit stacks, kept across sorts).
#include "gum/CompilerHints.h"
#include "gum/VisibilitySortInternal.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstring>
#include <type_traits>

namespace gum
{
namespace sorting
{
namespace
{

/// The root list of the searches: MPVONC / MPVONCC the cells with a front-facing boundary
/// face, farthest centroid first; MPVO-DFS / MPVOC the unobstructed cells (nothing in front of
/// them); MPVO-BFS none (Kahn's algorithm finds its own).
void CollectRoots(Tables& d, const TetMesh& mesh, SortMethod method, const Viewpoint& view)
{
  const Index n = mesh.NumberOfCells();
  const std::int8_t* side = d.side.data();
  const bool extras = d.extras;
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
    // unobstructed cells: nothing in front of them. Without extra constraints a cell is one
    // when none of its four side bytes is NeighborInFront (0xff): a word-wide zero-byte test
    // of the complement instead of four compares
    static_assert(NeighborInFront == -1, "the word test looks for 0xff bytes");
    for (Index t = 0; t < n; ++t)
    {
      std::uint32_t word;
      std::memcpy(&word, side + 4 * t, 4);
      const std::uint32_t v = ~word;
      const bool inFront = ((v - 0x01010101u) & ~v & 0x80808080u) != 0;
      if (!inFront && (!extras || d.frontOffsets[t + 1] == d.frontOffsets[t]))
      {
        d.roots.push_back(std::uint32_t(t));
      }
    }
  }
}

/// What the searches share: the graph, the output (written in place), progress, statistics.
struct Search
{
  Tables& d;
  const TetMesh& mesh;
  Index n;
  const std::int8_t* side;
  const std::uint32_t* behind;
  bool extras;
  const std::uint32_t* behindOffsets; ///< the occlusion lists' successors (null without extras)
  const std::uint32_t* behindCells;
  const std::uint8_t* imaginary;
  const std::uint8_t* visible;
  bool emitAll; ///< no imaginary and no visible flags
  Index* orderData;
  ProgressReporter& reporter;
  VisibilitySortStatistics& stats;
  std::vector<SortCluster>& clusters;
  /// the search stacks grow by doubling up to n entries (no path or stack is longer) and are
  /// kept across sorts
  std::size_t initialDepth;
  std::size_t maxDepth;
  Index emitted = 0;
  Index visited = 0;

  /// Appends t to the output unless it is imaginary or invisible.
  GUM_ALWAYS_INLINE void Emit(std::uint32_t t)
  {
    if (this->emitAll ||
      (!(this->imaginary && this->imaginary[t]) && !(this->visible && !this->visible[t])))
    {
      this->orderData[this->emitted++] = Index(t);
    }
  }
};

/// MPVO-BFS: Kahn's algorithm on the behind graph, a cell leaves when nothing behind it is
/// left; a stall (a cycle, or cells in front of one) emits the next waiting cell anyway.
/// Returns false when aborted.
bool BreadthFirst(Search& s)
{
  Tables& d = s.d;
  const Index n = s.n;
  const std::int8_t* side = s.side;
  const std::uint32_t* behind = s.behind;
  const bool extras = s.extras;
  VisibilitySortStatistics& stats = s.stats;
  d.numbers.resize(std::size_t(n));
  std::uint32_t* number = d.numbers.data();
  for (Index t = 0; t < n; ++t)
  {
    std::uint32_t count = std::uint32_t(PopCount4(LiveMask(behind + 4 * t)));
    if (extras)
    {
      count += d.behindOffsets[t + 1] - d.behindOffsets[t];
    }
    number[t] = count;
  }
  std::vector<std::uint32_t>& queue = d.stack; // used as a FIFO
  queue.clear();
  for (Index t = 0; t < n; ++t)
  {
    if (number[t] == 0)
    {
      queue.push_back(std::uint32_t(t));
    }
  }
  stats.roots = Index(queue.size());
  std::size_t head = 0;
  Index cursor = 0;
  Index visited = 0;
  while (visited < n)
  {
    if (head == queue.size())
    {
      // stalled: a cycle (or cells in front of one); emit the next waiting cell anyway
      while (cursor < n && number[cursor] == Done)
      {
        ++cursor;
      }
      queue.push_back(std::uint32_t(cursor));
      ++stats.forcedCells;
    }
    const std::uint32_t t = queue[head++];
    if (number[t] == Done)
    {
      continue;
    }
    number[t] = Done;
    ++visited;
    s.Emit(t);
    auto release = [&](std::uint32_t f) {
      if (number[f] != Done && number[f] > 0 && --number[f] == 0)
      {
        queue.push_back(f);
      }
    };
    for (int i = 0; i < 4; ++i)
    {
      if (side[4 * std::size_t(t) + i] == NeighborInFront)
      {
        release(std::uint32_t(s.mesh.Neighbor(t, i)));
      }
    }
    if (extras)
    {
      for (std::uint32_t k = d.frontOffsets[t]; k < d.frontOffsets[t + 1]; ++k)
      {
        release(d.frontCells[k]);
      }
    }
    if (!s.reporter.Tick(std::size_t(visited)))
    {
      return false;
    }
  }
  return true;
}

/**
 * One depth-first search of the reversed graph from `root` (nothing when it was reached
 * before), emitting its post-order; returns the number of cells it reached. States: 0 new,
 * 1 on the path, 2 done (one byte per cell); a cell's successors are the faces whose code is
 * NeighborBehind (a 4-bit mask), then, with `Extras`, its extra successors (occlusion
 * constraints). A successor on the path is a back edge: counted in `backEdges`, or with
 * `tarjan` a cycle (`cyclic` set, the search stops).
 */
template <bool Extras>
Index DepthFirstFrom(Search& s, std::uint32_t root, bool tarjan, bool& cyclic, Index& backEdges)
{
  std::uint8_t* state = s.d.state.data();
  if (state[root] != 0)
  {
    return 0;
  }
  Tables& d = s.d;
  const std::uint32_t* behind = s.behind;
  const std::uint32_t* behindOffsets = s.behindOffsets;
  const std::uint32_t* behindCells = s.behindCells;
  DfsFrame* path = d.path.data();
  std::size_t capacity = d.path.size(), top = 0;
  Index reached = 0;
  std::uint32_t t = root;
  unsigned faces = LiveMask(behind + 4 * std::size_t(t));
  std::uint32_t extra = Extras ? behindOffsets[t] : 0;
  state[t] = 1;
  auto backEdge = [&]() -> bool {
    if (tarjan)
    {
      cyclic = true;
      return true;
    }
    ++backEdges;
    return false;
  };
  for (;;)
  {
    std::uint32_t next = Done;
    // successor q: +1 new (next = q), -1 a cycle that stops the search, 0 go on
    auto follow = [&](std::uint32_t q) -> int {
      const std::uint8_t st = state[q];
      if (st == 0)
      {
        next = q;
        return 1;
      }
      return st == 1 && backEdge() ? -1 : 0;
    };
    int found = 0;
    while (faces != 0 && found == 0)
    {
      const std::uint32_t q = behind[4 * std::size_t(t) + LowestBit(faces)];
      faces &= faces - 1;
      found = follow(q);
    }
    while (Extras && found == 0 && extra < behindOffsets[t + 1])
    {
      found = follow(behindCells[extra++]);
    }
    if (found < 0)
    {
      return reached;
    }
    if (next != Done)
    {
      if (top == capacity)
      {
        d.path.resize(std::min(2 * capacity, s.maxDepth));
        path = d.path.data();
        capacity = d.path.size();
      }
      path[top++] = { t, faces, extra };
      t = next;
      faces = LiveMask(behind + 4 * std::size_t(t));
      // the search reads the records of t's successors next (the first at once, the
      // others when it comes back): ask for them now
      for (unsigned m = faces; m != 0; m &= m - 1)
      {
        Prefetch(behind + 4 * std::size_t(behind[4 * std::size_t(t) + LowestBit(m)]));
      }
      extra = Extras ? behindOffsets[t] : 0;
      state[t] = 1;
      continue;
    }
    state[t] = 2;
    s.Emit(t);
    ++reached;
    if (top == 0)
    {
      return reached;
    }
    const DfsFrame& f = path[--top];
    t = f.cell;
    faces = f.faces;
    extra = f.extra;
  }
}

/**
 * Depth-first post-order of the reversed graph (MPVO-DFS / MPVONC), from the roots, then from
 * every cell not reached yet. MPVOC / MPVONCC (`tarjan`) run the same search first: as long as
 * it meets no cell on its own path the graph is acyclic, every strongly connected component is
 * one cell, and Tarjan's search (same roots, same successor order) would emit exactly this
 * post-order. The first cycle stops it (`cyclic`), and TarjanSort sorts from scratch. Returns
 * false when aborted.
 */
bool DepthFirst(Search& s, bool tarjan, bool& cyclic)
{
  Tables& d = s.d;
  const Index n = s.n;
  d.state.assign(std::size_t(n), 0);
  if (d.path.size() < s.initialDepth)
  {
    d.path.resize(s.initialDepth);
  }
  Index backEdges = 0;
  // the successor lists of the occlusion constraints are a compile-time option
  auto search = [&](std::uint32_t root) -> Index {
    return s.extras ? DepthFirstFrom<true>(s, root, tarjan, cyclic, backEdges)
                    : DepthFirstFrom<false>(s, root, tarjan, cyclic, backEdges);
  };
  bool aborted = false;
  for (std::uint32_t root : d.roots)
  {
    s.visited += search(root);
    if (cyclic)
    {
      break;
    }
    if (!s.reporter.Tick(std::size_t(s.visited)))
    {
      aborted = true;
      break;
    }
  }
  for (Index t = 0; t < n && s.visited < n && !aborted && !cyclic; ++t)
  {
    const Index reached = search(std::uint32_t(t));
    s.visited += reached;
    s.stats.unreachedCells += reached;
  }
  s.stats.backEdges = backEdges;
  return !aborted;
}

/**
 * One search of Tarjan's strongly connected components (Sedgewick's variant, as in the thesis)
 * from `root` (nothing when it was reached before): search numbers from 1 (`counter`); Done
 * marks emitted cells (it never lowers a front). Every component of more than one cell is a
 * visibility cycle, emitted as one cluster. Returns the number of cells reached.
 */
Index TarjanFrom(Search& s, std::uint32_t root, std::uint32_t& counter)
{
  Tables& d = s.d;
  std::uint32_t* number = d.numbers.data();
  if (number[root] != 0)
  {
    return 0;
  }
  const std::uint32_t* behind = s.behind;
  const std::uint32_t* behindOffsets = s.behindOffsets;
  const std::uint32_t* behindCells = s.behindCells;
  const bool extras = s.extras;
  VisibilitySortStatistics& stats = s.stats;
  Frame* frames = d.frames.data();
  std::size_t frameCapacity = d.frames.size(), top = 0;
  std::uint32_t* stack = d.stack.data();
  std::size_t stackCapacity = d.stack.size(), sp = 0;
  Index reached = 0;
  auto open = [&](std::uint32_t c) {
    if (top == frameCapacity)
    {
      d.frames.resize(std::min(2 * frameCapacity, s.maxDepth));
      frames = d.frames.data();
      frameCapacity = d.frames.size();
    }
    const std::uint32_t k = ++counter;
    number[c] = k;
    frames[top++] = { c, 0, k };
    if (sp == stackCapacity)
    {
      d.stack.resize(std::min(2 * stackCapacity, s.maxDepth));
      stack = d.stack.data();
      stackCapacity = d.stack.size();
    }
    stack[sp++] = c;
  };
  open(root);
  while (top > 0)
  {
    Frame& f = frames[top - 1];
    const std::uint32_t t = f.cell;
    std::uint32_t next = f.next, front = f.front, p = Done;
    while (next < 4)
    {
      const std::uint32_t q = behind[4 * std::size_t(t) + next++];
      if (q == Done)
      {
        continue;
      }
      const std::uint32_t k = number[q];
      if (k == 0)
      {
        p = q;
        break;
      }
      front = std::min(front, k);
    }
    if (p == Done && extras)
    {
      for (std::uint32_t e = behindOffsets[t] + (next - 4); e < behindOffsets[t + 1];)
      {
        const std::uint32_t q = behindCells[e++];
        ++next;
        const std::uint32_t k = number[q];
        if (k == 0)
        {
          p = q;
          break;
        }
        front = std::min(front, k);
      }
    }
    if (p != Done)
    {
      f.next = next;
      f.front = front;
      open(p); // may move the frames: f is not used after this
      continue;
    }
    --top;
    if (top > 0)
    {
      frames[top - 1].front = std::min(frames[top - 1].front, front);
    }
    if (number[t] == front)
    {
      // t is the root of a strongly connected component: pop it and emit it
      const Index begin = s.emitted;
      Index size = 0;
      std::uint32_t c;
      do
      {
        c = stack[--sp];
        number[c] = Done;
        s.Emit(c);
        ++size;
      } while (c != t);
      reached += size;
      if (size > 1)
      {
        ++stats.cycles;
        stats.cellsInCycles += size;
        stats.largestCycle = std::max(stats.largestCycle, size);
        stats.cycleSizes.push_back(size);
        const Index emittedInCycle = s.emitted - begin;
        if (emittedInCycle > 1)
        {
          s.clusters.push_back({ begin, emittedInCycle });
        }
      }
    }
  }
  return reached;
}

/// MPVOC / MPVONCC after a cycle: Tarjan's search from scratch, from the roots, then from
/// every cell not reached yet. Returns false when aborted.
bool TarjanSort(Search& s)
{
  Tables& d = s.d;
  const Index n = s.n;
  s.emitted = 0;
  s.visited = 0;
  s.stats.unreachedCells = 0;
  d.numbers.assign(std::size_t(n), 0);
  if (d.frames.size() < s.initialDepth)
  {
    d.frames.resize(s.initialDepth);
  }
  if (d.stack.size() < s.initialDepth)
  {
    d.stack.resize(s.initialDepth);
  }
  std::uint32_t counter = 0;
  for (std::uint32_t root : d.roots)
  {
    s.visited += TarjanFrom(s, root, counter);
    if (!s.reporter.Tick(std::size_t(s.visited)))
    {
      return false;
    }
  }
  for (Index t = 0; t < n && s.visited < n; ++t)
  {
    const Index reached = TarjanFrom(s, std::uint32_t(t), counter);
    s.visited += reached;
    s.stats.unreachedCells += reached;
  }
  return true;
}
} // namespace

bool SortBehindGraph(Tables& d, const TetMesh& mesh, SortMethod method, const Viewpoint& view,
  const std::uint8_t* imaginary, const std::uint8_t* visible, ProgressReporter& reporter,
  VisibilitySortResult& out)
{
  const Index n = mesh.NumberOfCells();
  CollectRoots(d, mesh, method, view);
  out.statistics.roots = Index(d.roots.size());
  // the output is written in place: sized once (kept across sorts), trimmed at the end
  if (out.order.size() != std::size_t(n))
  {
    out.order.resize(std::size_t(n));
  }
  const bool extras = d.extras;
  Search s{ d, mesh, n, d.side.data(), d.behind.data(), extras,
    extras ? d.behindOffsets.data() : nullptr, extras ? d.behindCells.data() : nullptr, imaginary,
    visible, !imaginary && !visible, out.order.data(), reporter, out.statistics, out.clusters,
    std::size_t(std::min<Index>(1024, std::max<Index>(n, 1))),
    std::max<std::size_t>(std::size_t(n), 1) };
  bool completed;
  if (method == SortMethod::MpvoBfs)
  {
    completed = BreadthFirst(s);
  }
  else
  {
    const bool tarjan = method == SortMethod::Mpvoc || method == SortMethod::Mpvoncc;
    bool cyclic = false;
    completed = DepthFirst(s, tarjan, cyclic);
    if (completed && cyclic)
    {
      completed = TarjanSort(s);
    }
  }
  if (!completed)
  {
    return false;
  }
  out.order.resize(std::size_t(s.emitted));
  return true;
}

} // namespace sorting
} // namespace gum
