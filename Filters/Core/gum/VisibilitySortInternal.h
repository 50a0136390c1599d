// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file VisibilitySortInternal.h
 * @brief Internals of gum::VisibilitySorter shared by its source files (not a public header):
 * the side codes and tables of the three phases of MPVO (thesis §4.3.1-§4.3.3), small bit
 * helpers, and the entry points of phase II (VisibilitySortPhaseTwo.cxx) and phase III
 * (VisibilitySortPhaseThree.cxx).
 *
 * @sa gum::VisibilitySorter (VisibilitySort.h)
 */
#ifndef gum_VisibilitySortInternal_h
#define gum_VisibilitySortInternal_h

#include "gum/OcclusionConstraints.h"
#include "gum/Status.h"
#include "gum/TetMesh.h"
#include "gum/VisibilitySort.h"

#include <glm/vec3.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace gum
{
namespace sorting
{
using Clock = std::chrono::steady_clock;

inline double Seconds(Clock::time_point since)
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

/// Phase I's "plain cell" byte: set for a cell whose own and neighbours' orientations are
/// nonzero and whose faces are all manifold; its low four bits mark the boundary faces.
constexpr std::uint8_t PlainCell = 0x10;

/// A frame of the depth-first search: the cell, its behind faces not yet followed, and the
/// position in its list of extra successors (occlusion constraints).
struct DfsFrame
{
  std::uint32_t cell;
  std::uint32_t faces;
  std::uint32_t extra;
};

/// A frame of Tarjan's search.
struct Frame
{
  std::uint32_t cell;
  std::uint32_t next;  ///< 0-3: faces; 4 + k: k-th extra successor
  std::uint32_t front; ///< Tarjan: smallest search number reachable
};

/// Bit i set where entry i of the four at `cells` is not Done.
inline unsigned LiveMask(const std::uint32_t* cells)
{
#if defined(__SSE2__)
  const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(cells));
  const __m128i none = _mm_cmpeq_epi32(v, _mm_set1_epi32(-1));
  return unsigned(_mm_movemask_ps(_mm_castsi128_ps(none))) ^ 0xfu;
#else
  return unsigned(cells[0] != Done) | unsigned(cells[1] != Done) << 1 |
    unsigned(cells[2] != Done) << 2 | unsigned(cells[3] != Done) << 3;
#endif
}

/// Byte i of the result is 1 where bit i of the 4-bit mask m is set.
constexpr std::uint32_t SpreadBits(unsigned m)
{
  return (std::uint32_t(m) * 0x00204081u) & 0x01010101u;
}

/// Stores four side codes given as one little-endian word (byte i = face i).
inline void StoreCodes(std::int8_t* codes, std::uint32_t word)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  std::memcpy(codes, &word, 4);
#else
  for (int i = 0; i < 4; ++i)
  {
    codes[i] = std::int8_t(std::uint8_t(word >> (8 * i)));
  }
#endif
}

inline unsigned LowestBit(unsigned mask)
{
#if defined(__GNUC__) || defined(__clang__)
  return unsigned(__builtin_ctz(mask));
#else
  unsigned i = 0;
  while (!(mask & (1u << i)))
  {
    ++i;
  }
  return i;
#endif
}

/// Number of bits set in a 4-bit mask (nibble m of the constant is the count for m).
inline int PopCount4(unsigned mask)
{
  return int((0x4332322132212110ull >> (4 * (mask & 0xfu))) & 0xfu);
}

inline glm::dvec3 Centroid(const TetMesh& mesh, Index t)
{
  return 0.25 *
    (mesh.CellPoint(t, 0) + mesh.CellPoint(t, 1) + mesh.CellPoint(t, 2) + mesh.CellPoint(t, 3));
}

/// The sorter's tables: phase I (per mesh), phase II and the occlusion lists (per view), and
/// the work memory of phase III (kept across sorts).
struct Tables
{
  // phase I
  std::vector<std::int8_t> orientation; ///< exact sign per cell; 0 for flat or non-finite cells
  /// PlainCell | boundary-face bits for a cell whose own and neighbours' orientations are
  /// nonzero and whose faces are all manifold (phase II classifies its faces without any
  /// special case); 0 otherwise
  std::vector<std::uint8_t> plain;
  Index sharedFaces = 0; ///< faces shared by two cells
  Status preparedStatus;
  Index degenerateCells = 0;
  Index nonFiniteCells = 0;
  Index components = 0; ///< face-connected components
  int convex = -1;      ///< -1 unknown, 0 / 1
  /// an adjacency build of ours was stopped: the mesh's tables are allocated but incomplete, so
  /// HasAdjacency() lies until the next build finishes (issue 14)
  bool adjacencyIncomplete = false;
  double phase1Seconds = 0.0;
  // phase II
  std::vector<std::int8_t> side; ///< 4 per cell, the codes above
  /// 4 per cell: the neighbour across face i when it is behind the cell, else Done - what the
  /// searches read per visited cell (16 B; their per-cell state is a separate byte array, so
  /// that the lookups of a cell's neighbours touch 1 B each)
  std::vector<std::uint32_t> behind;
  // occlusion constraints, as CSR lists of extra successors (behind) and predecessors (front)
  std::vector<OcclusionEdge> occlusion;
  std::vector<std::uint32_t> behindOffsets, behindCells, frontOffsets, frontCells;
  bool extras = false;
  // phase III
  std::vector<std::uint8_t> state;    ///< depth-first search: 0 new, 1 on the path, 2 done
  std::vector<std::uint32_t> numbers; ///< Tarjan's search numbers, BFS pending counts
  std::vector<DfsFrame> path;         ///< the depth-first search's path
  std::vector<Frame> frames;          ///< Tarjan's path
  std::vector<std::uint32_t> stack;   ///< Tarjan's component stack, the BFS queue
  std::vector<std::uint32_t> roots;
  std::vector<std::pair<double, std::uint32_t>> keyed;

  /// Drops the occlusion lists; the per-cell tables stay allocated (phase II overwrites them).
  void ClearView()
  {
    this->occlusion.clear();
    this->behindOffsets.clear();
    this->behindCells.clear();
    this->frontOffsets.clear();
    this->frontCells.clear();
    this->extras = false;
  }
};

/**
 * Phase II (VisibilitySortPhaseTwo.cxx): the side codes and behind records of every cell for
 * `view`, in parallel when asked; fills the face counts of `stats` (shared, edge-on,
 * degenerate, exact fallbacks, front-facing boundary faces).
 */
void ComputeBehindRelations(Tables& d, const TetMesh& mesh, const Viewpoint& view, double tolerance,
  bool parallel, VisibilitySortStatistics& stats);

/**
 * Phase III (VisibilitySortPhaseThree.cxx): the method's root list, then the topological sort
 * of the behind graph (and of the occlusion lists when d.extras) into `out.order` (back to
 * front, only the cells that `imaginary` / `visible` let through), `out.clusters` and the
 * search counts of `out.statistics`. Returns false when the progress visitor aborted.
 */
bool SortBehindGraph(Tables& d, const TetMesh& mesh, SortMethod method, const Viewpoint& view,
  const std::uint8_t* imaginary, const std::uint8_t* visible, ProgressReporter& reporter,
  VisibilitySortResult& out);

} // namespace sorting
} // namespace gum

#endif
