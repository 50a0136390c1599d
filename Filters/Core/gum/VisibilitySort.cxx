// SPDX-License-Identifier: BSD-3-Clause
#include "gum/VisibilitySort.h"

#include "gum/MeshProperties.h"
#include "gum/CompilerHints.h"
#include "gum/OcclusionConstraints.h"
#include "gum/Parallel.h"
#include "gum/VisibilityPredicates.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define GUM_VISIBILITY_AVX2 1
#include <immintrin.h>
#else
#define GUM_VISIBILITY_AVX2 0
#endif
#if defined(__SSE2__)
#include <emmintrin.h>
#endif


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
inline std::uint32_t SpreadBits(unsigned m)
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

/// Side codes of an interior cell as one word, indexed by plus | minus << 4 (bit i of plus:
/// NeighborBehind on face i, of minus: NeighborInFront; neither: NoConstraint).
struct InteriorCodes
{
  std::uint32_t word[256];
  InteriorCodes()
  {
    for (unsigned k = 0; k < 256; ++k)
    {
      this->word[k] = SpreadBits(k & 0xfu) + SpreadBits(k >> 4) * 0xffu;
    }
  }
};
const InteriorCodes InteriorCodeTable;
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
  /// PlainCell | boundary-face bits for a cell whose own and neighbours' orientations are
  /// nonzero and whose faces are all manifold (phase II classifies its faces without any
  /// special case); 0 otherwise
  std::vector<std::uint8_t> plain;
  Index sharedFaces = 0; ///< faces shared by two cells
  Status preparedStatus;
  Index degenerateCells = 0;
  Index nonFiniteCells = 0;
  Index components = 0; ///< face-connected components
  int convex = -1; ///< -1 unknown, 0 / 1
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
  // cache
  SortKey key;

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
  return d.orientation.capacity() + d.plain.capacity() + d.side.capacity() +
    d.state.capacity() + d.occlusion.capacity() * sizeof(OcclusionEdge) +
    (d.behind.capacity() + d.numbers.capacity() + d.behindOffsets.capacity() +
      d.behindCells.capacity() + d.frontOffsets.capacity() + d.frontCells.capacity() +
      d.stack.capacity() + d.roots.capacity()) *
    sizeof(std::uint32_t) +
    d.path.capacity() * sizeof(DfsFrame) + d.frames.capacity() * sizeof(Frame) +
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
  std::vector<DfsFrame>().swap(d.path);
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
/**
 * The eye's side of the four face planes of one cell, perspective (Orient3D sign convention:
 * +1 when the eye is on the side the right-handed normal of face i points to). Each face's
 * determinant is Shewchuk's det(a - e, b - e, c - e) with his static error bound, exactly as
 * visibility::Orient3DFiltered evaluates it, but the four faces share the translated vertices
 * and the six 2x2 minors (fl(x - y) = -fl(y - x), so a shared minor is bit-identical to the one
 * the single test computes). Undecided faces go to the exact predicate; `fallback` marks them.
 */
void EyeSides4(const glm::dvec3 p[4], const glm::dvec3& e, int sides[4], bool fallback[4])
{
  double x[4], y[4], z[4];
  for (int k = 0; k < 4; ++k)
  {
    x[k] = p[k].x - e.x;
    y[k] = p[k].y - e.y;
    z[k] = p[k].z - e.z;
  }
  // M(u, v) = x_u y_v - x_v y_u and its permanent |x_u y_v| + |x_v y_u|
  auto minor = [&](int u, int v, double& m, double& a) {
    const double l = x[u] * y[v], r = x[v] * y[u];
    m = l - r;
    a = std::fabs(l) + std::fabs(r);
  };
  double m01, m12, m23, m30, m02, m13, a01, a12, a23, a30, a02, a13;
  minor(0, 1, m01, a01);
  minor(1, 2, m12, a12);
  minor(2, 3, m23, a23);
  minor(3, 0, m30, a30);
  minor(0, 2, m02, a02);
  minor(1, 3, m13, a13);
  // det(a, b, c) = a_z M(b, c) + b_z M(c, a) + c_z M(a, b); faces (0,1,2) (1,2,3) (2,3,0) (3,0,1)
  const double det[4] = { z[0] * m12 + z[1] * -m02 + z[2] * m01,
    z[1] * m23 + z[2] * -m13 + z[3] * m12, z[2] * m30 + z[3] * m02 + z[0] * m23,
    z[3] * m01 + z[0] * m13 + z[1] * m30 };
  const double zx[4] = { std::fabs(z[0]), std::fabs(z[1]), std::fabs(z[2]), std::fabs(z[3]) };
  const double permanent[4] = { a12 * zx[0] + a02 * zx[1] + a01 * zx[2],
    a23 * zx[1] + a13 * zx[2] + a12 * zx[3], a30 * zx[2] + a02 * zx[3] + a23 * zx[0],
    a01 * zx[3] + a13 * zx[0] + a30 * zx[1] };
  for (int i = 0; i < 4; ++i)
  {
    const double bound = visibility::OrientErrorBound * permanent[i];
    sides[i] = det[i] > bound ? -1 : (-det[i] > bound ? 1 : 0);
    fallback[i] = false;
    if (sides[i] == 0 && std::isfinite(permanent[i]))
    {
      fallback[i] = true;
      sides[i] = Orient3D(p[TetMesh::FaceVertex[i][0]], p[TetMesh::FaceVertex[i][1]],
        p[TetMesh::FaceVertex[i][2]], e);
    }
  }
}

/// The eye's side of a cell's four face planes as bit masks (bit i: face i): `pos` / `neg`
/// where the Orient3D sign of the eye (perspective) or of the eye at infinity (orthographic)
/// is +1 / -1, neither where it is 0; `exact` marks the faces the floating-point filter left
/// to exact arithmetic.
struct FaceSigns
{
  unsigned pos;
  unsigned neg;
  unsigned exact;
};

/// Scalar kernel: EyeSides4 (perspective) or four direction tests (orthographic).
struct ScalarKernel
{
  static FaceSigns Classify(const glm::dvec3 p[4], const Viewpoint& view)
  {
    int eye[4];
    bool fallback[4];
    if (view.parallel)
    {
      for (int i = 0; i < 4; ++i)
      {
        std::int64_t f = 0;
        eye[i] = -visibility::OrientDirectionFiltered(p[TetMesh::FaceVertex[i][0]],
          p[TetMesh::FaceVertex[i][1]], p[TetMesh::FaceVertex[i][2]], view.direction, f);
        fallback[i] = f != 0;
      }
    }
    else
    {
      EyeSides4(p, view.eye, eye, fallback);
    }
    FaceSigns r{ 0u, 0u, 0u };
    for (int i = 0; i < 4; ++i)
    {
      r.pos |= unsigned(eye[i] > 0) << i;
      r.neg |= unsigned(eye[i] < 0) << i;
      r.exact |= unsigned(fallback[i]) << i;
    }
    return r;
  }
  /// out[i] = neighbour i where bit i of `mask` is set, else Done.
  static void StoreBehind(std::uint32_t* out, const Index* neighbors, unsigned mask)
  {
    for (int i = 0; i < 4; ++i)
    {
      out[i] = ((mask >> i) & 1u) ? std::uint32_t(neighbors[i]) : Done;
    }
  }
};

#if GUM_VISIBILITY_AVX2
/**
 * AVX2 kernel: the four faces of a cell in the four lanes of a 256-bit vector (face i has the
 * vertices i, i+1, i+2 mod 4, so b and c are lane rotations of a). Every lane performs exactly
 * the operations of the scalar kernel in the same order (no fused multiply-add: the target is
 * AVX2 without FMA), so determinants, permanents, bounds and hence every decision and every
 * exact fallback are bit-for-bit the scalar kernel's.
 */
struct Avx2Kernel
{
  __attribute__((target("avx2"))) static inline FaceSigns Classify(
    const glm::dvec3 p[4], const Viewpoint& view)
  {
    const __m256d signBit = _mm256_set1_pd(-0.0);
#define GUM_ROT1(v) _mm256_permute4x64_pd(v, 0x39) /* lane i: v[i+1] */
#define GUM_ROT2(v) _mm256_permute4x64_pd(v, 0x4e) /* lane i: v[i+2] */
#define GUM_ABS(v) _mm256_andnot_pd(signBit, v)
    __m256d x = _mm256_set_pd(p[3].x, p[2].x, p[1].x, p[0].x);
    __m256d y = _mm256_set_pd(p[3].y, p[2].y, p[1].y, p[0].y);
    __m256d z = _mm256_set_pd(p[3].z, p[2].z, p[1].z, p[0].z);
    __m256d det, bound, permanent;
    if (!view.parallel)
    {
      // EyeSides4: det(a - e, b - e, c - e) = a_z M(b, c) + b_z M(c, a) + c_z M(a, b)
      x = _mm256_sub_pd(x, _mm256_set1_pd(view.eye.x));
      y = _mm256_sub_pd(y, _mm256_set1_pd(view.eye.y));
      z = _mm256_sub_pd(z, _mm256_set1_pd(view.eye.z));
      const __m256d xb = GUM_ROT1(x), yb = GUM_ROT1(y), xc = GUM_ROT2(x), yc = GUM_ROT2(y);
      const __m256d l = _mm256_mul_pd(x, yb), r = _mm256_mul_pd(xb, y);
      const __m256d mab = _mm256_sub_pd(l, r), aab = _mm256_add_pd(GUM_ABS(l), GUM_ABS(r));
      const __m256d l2 = _mm256_mul_pd(xc, y), r2 = _mm256_mul_pd(x, yc);
      const __m256d mca = _mm256_sub_pd(l2, r2), aca = _mm256_add_pd(GUM_ABS(l2), GUM_ABS(r2));
      const __m256d mbc = GUM_ROT1(mab), abc = GUM_ROT1(aab);
      det = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(z, mbc), _mm256_mul_pd(GUM_ROT1(z), mca)),
        _mm256_mul_pd(GUM_ROT2(z), mab));
      const __m256d za = GUM_ABS(z);
      permanent = _mm256_add_pd(
        _mm256_add_pd(_mm256_mul_pd(abc, za), _mm256_mul_pd(aca, GUM_ROT1(za))),
        _mm256_mul_pd(aab, GUM_ROT2(za)));
      bound = _mm256_mul_pd(_mm256_set1_pd(visibility::OrientErrorBound), permanent);
    }
    else
    {
      // OrientDirectionFiltered: det(b - a, c - a, d); its +1 is the eye's -1
      const __m256d ux = _mm256_sub_pd(GUM_ROT1(x), x), uy = _mm256_sub_pd(GUM_ROT1(y), y),
                    uz = _mm256_sub_pd(GUM_ROT1(z), z);
      const __m256d vx = _mm256_sub_pd(GUM_ROT2(x), x), vy = _mm256_sub_pd(GUM_ROT2(y), y),
                    vz = _mm256_sub_pd(GUM_ROT2(z), z);
      const __m256d uxvy = _mm256_mul_pd(ux, vy), vxuy = _mm256_mul_pd(vx, uy);
      const __m256d vxuz = _mm256_mul_pd(vx, uz), uxvz = _mm256_mul_pd(ux, vz);
      const __m256d uyvz = _mm256_mul_pd(uy, vz), vyuz = _mm256_mul_pd(vy, uz);
      const __m256d dx = _mm256_set1_pd(view.direction.x), dy = _mm256_set1_pd(view.direction.y),
                    dz = _mm256_set1_pd(view.direction.z);
      det = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dz, _mm256_sub_pd(uxvy, vxuy)),
                            _mm256_mul_pd(dy, _mm256_sub_pd(vxuz, uxvz))),
        _mm256_mul_pd(dx, _mm256_sub_pd(uyvz, vyuz)));
      permanent = _mm256_add_pd(
        _mm256_add_pd(_mm256_mul_pd(_mm256_add_pd(GUM_ABS(uxvy), GUM_ABS(vxuy)), GUM_ABS(dz)),
          _mm256_mul_pd(_mm256_add_pd(GUM_ABS(vxuz), GUM_ABS(uxvz)), GUM_ABS(dy))),
        _mm256_mul_pd(_mm256_add_pd(GUM_ABS(uyvz), GUM_ABS(vyuz)), GUM_ABS(dx)));
      bound = _mm256_mul_pd(_mm256_set1_pd(2.0 * visibility::OrientErrorBound), permanent);
    }
#undef GUM_ROT1
#undef GUM_ROT2
#undef GUM_ABS
    FaceSigns r;
    r.neg = unsigned(_mm256_movemask_pd(_mm256_cmp_pd(det, bound, _CMP_GT_OQ)));
    r.pos = unsigned(_mm256_movemask_pd(
              _mm256_cmp_pd(_mm256_xor_pd(det, signBit), bound, _CMP_GT_OQ))) &
      ~r.neg;
    r.exact = 0;
    unsigned undecided = ~(r.pos | r.neg) & 0xfu;
    if (undecided)
    {
      alignas(32) double perm[4];
      _mm256_store_pd(perm, permanent);
      for (; undecided; undecided &= undecided - 1)
      {
        const unsigned i = LowestBit(undecided);
        if (!std::isfinite(perm[i]))
        {
          continue;
        }
        const glm::dvec3& a = p[TetMesh::FaceVertex[i][0]];
        const glm::dvec3& b = p[TetMesh::FaceVertex[i][1]];
        const glm::dvec3& c = p[TetMesh::FaceVertex[i][2]];
        const int eye = view.parallel ? -OrientDirection3DExact(a, b, c, view.direction)
                                      : Orient3D(a, b, c, view.eye);
        r.exact |= 1u << i;
        r.pos |= unsigned(eye > 0) << i;
        r.neg |= unsigned(eye < 0) << i;
      }
    }
    return r;
  }
  /// ScalarKernel::StoreBehind: the low halves of the four 64-bit ids, blended with Done.
  __attribute__((target("avx2"))) static inline void StoreBehind(
    std::uint32_t* out, const Index* neighbors, unsigned mask)
  {
    const __m256i ids = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(neighbors));
    const __m128i low = _mm256_castsi256_si128(
      _mm256_permutevar8x32_epi32(ids, _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6)));
    const __m128i bit = _mm_setr_epi32(1, 2, 4, 8);
    const __m128i take = _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(int(mask)), bit), bit);
    _mm_storeu_si128(
      reinterpret_cast<__m128i*>(out), _mm_blendv_epi8(_mm_set1_epi32(-1), low, take));
  }
};
#endif

/**
 * Phase II over cells [begin, end). Every cell classifies its own four faces and writes only
 * its own four side codes: no scattered writes, no clearing pass, no races between threads. A
 * shared face is tested from both cells; the tests are exact, so both agree. Statistics count
 * a shared face once (at its lower id).
 */
template <class Kernel>
GUM_ALWAYS_INLINE inline void BehindRelationsLoop(const TetMesh& mesh,
  const std::int8_t* orient, const std::uint8_t* plainCells, const Viewpoint& view,
  double tolerance, Index begin, Index end, std::int8_t* side, std::uint32_t* behind,
  Index counts[5])
{
  Index edgeOn = 0, degenerate = 0, front = 0, fallbacks = 0;
  const double tolerance2 = tolerance * tolerance;
  const Index* neighbors = mesh.NeighborTableData().data();
  const std::int8_t* neighborFaces = mesh.NeighborFaceTableData().data();
  // local copies: the side stores (char) may alias anything, a local view they cannot
  const TetView tets = mesh.Tets();
  const PointView points = mesh.Points();
  for (Index t = begin; t < end; ++t)
  {
    const int o = orient[t];
    const Index* nb = neighbors + 4 * t;
    if (o == 0)
    {
      for (int i = 0; i < 4; ++i)
      {
        side[4 * t + i] = NoConstraint;
        behind[4 * t + i] = Done;
        degenerate += nb[i] > t;
      }
      continue;
    }
    glm::dvec3 p[4];
    for (int k = 0; k < 4; ++k)
    {
      p[k] = points[tets.Vertex(t, k)];
    }
    const FaceSigns eye = Kernel::Classify(p, view);
    const unsigned plain = plainCells[t];
    if (plain != 0 && tolerance2 == 0.0)
    {
      // the common case without special cases: with s = (eye's sign) * o * FaceParity[i],
      // s = +1 when the eye is on the cell's own side of face i (the neighbour is behind / the
      // boundary face is back-facing), -1 on the other side, 0 edge-on. `flip`: the faces
      // where o * FaceParity[i] = -1. The rare edge-on faces and exact fallbacks are counted
      // afterwards.
      const unsigned flip = o > 0 ? 0xau : 0x5u;
      const unsigned plus = (eye.pos & ~flip) | (eye.neg & flip);
      const unsigned minus = (eye.neg & ~flip) | (eye.pos & flip);
      const unsigned boundary = plain & 0xfu;
      // interior: +1 NeighborBehind, -1 NeighborInFront; boundary: -2 s (Back/FrontFacing)
      Kernel::StoreBehind(behind + 4 * t, nb, plus & ~boundary);
      if (boundary == 0)
      {
        StoreCodes(side + 4 * t, InteriorCodeTable.word[plus | (minus << 4)]);
      }
      else
      {
        StoreCodes(side + 4 * t,
          SpreadBits(plus & ~boundary) * 0x01u + SpreadBits(minus & ~boundary) * 0xffu +
            SpreadBits(plus & boundary) * 0xfeu + SpreadBits(minus & boundary) * 0x02u);
        front += PopCount4(minus & boundary);
      }
      if ((plus | minus) != 0xfu || eye.exact != 0)
      {
        for (int i = 0; i < 4; ++i)
        {
          const bool onBoundary = (boundary >> i) & 1u;
          fallbacks += (onBoundary || nb[i] > t) && ((eye.exact >> i) & 1u);
          edgeOn += nb[i] > t && !(((plus | minus) >> i) & 1u);
        }
      }
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      const Index u = nb[i];
      const bool boundary = u == TetMesh::NoNeighbor;
      const bool owned = boundary || u > t;
      std::int8_t code;
      behind[4 * t + i] = Done;
      if (boundary && neighborFaces[4 * t + i] != -1)
      {
        side[4 * t + i] = NoConstraint; // non-manifold: unpaired, not boundary
        continue;
      }
      if (!boundary && orient[u] == 0)
      {
        side[4 * t + i] = NoConstraint;
        degenerate += owned;
        continue;
      }
      fallbacks += owned && ((eye.exact >> i) & 1u);
      int eyeSide = ((eye.pos >> i) & 1u) ? 1 : (((eye.neg >> i) & 1u) ? -1 : 0);
      if (eyeSide != 0 && tolerance2 > 0.0)
      {
        // canonical vertex order (by point id): both cells of a face get the same answer
        Index ids[3] = { mesh.Tets().Vertex(t, TetMesh::FaceVertex[i][0]),
          mesh.Tets().Vertex(t, TetMesh::FaceVertex[i][1]),
          mesh.Tets().Vertex(t, TetMesh::FaceVertex[i][2]) };
        std::sort(ids, ids + 3);
        const glm::dvec3 a = mesh.Points()[ids[0]], b = mesh.Points()[ids[1]],
                         c = mesh.Points()[ids[2]];
        const glm::dvec3 normal = glm::cross(b - a, c - a);
        const glm::dvec3 ray = view.parallel ? view.direction : view.eye - a;
        const double dot = glm::dot(normal, ray);
        if (dot * dot <= tolerance2 * glm::dot(normal, normal) * glm::dot(ray, ray))
        {
          eyeSide = 0;
        }
      }
      // sigma: sign of Orient3D(face i, opposite vertex), i.e. the cell's own side
      const int sigma = o * FaceParity[i];
      if (boundary)
      {
        code = eyeSide == 0 ? NoConstraint : (eyeSide == -sigma ? FrontFacing : BackFacing);
        front += eyeSide == -sigma;
      }
      else if (eyeSide == 0)
      {
        code = NoConstraint;
        edgeOn += owned;
      }
      else
      {
        // the eye on u's side of the face: t is behind u (u in front); else u is behind t
        code = eyeSide == -sigma ? NeighborInFront : NeighborBehind;
        behind[4 * t + i] = code == NeighborBehind ? std::uint32_t(u) : Done;
      }
      side[4 * t + i] = code;
    }
  }
  counts[0] = 0; // shared faces: counted once in phase I
  counts[1] = edgeOn;
  counts[2] = degenerate;
  counts[3] = fallbacks;
  counts[4] = front;
}

using BehindRelationsFunction = void (*)(const TetMesh&, const std::int8_t*,
  const std::uint8_t*, const Viewpoint&, double, Index, Index, std::int8_t*, std::uint32_t*,
  Index*);

void BehindRelationsScalar(const TetMesh& mesh, const std::int8_t* orient,
  const std::uint8_t* plainCells, const Viewpoint& view, double tolerance, Index begin,
  Index end, std::int8_t* side, std::uint32_t* behind, Index* counts)
{
  BehindRelationsLoop<ScalarKernel>(
    mesh, orient, plainCells, view, tolerance, begin, end, side, behind, counts);
}

#if GUM_VISIBILITY_AVX2
__attribute__((target("avx2"), flatten)) void BehindRelationsAvx2(const TetMesh& mesh,
  const std::int8_t* orient, const std::uint8_t* plainCells, const Viewpoint& view,
  double tolerance, Index begin, Index end, std::int8_t* side, std::uint32_t* behind,
  Index* counts)
{
  BehindRelationsLoop<Avx2Kernel>(
    mesh, orient, plainCells, view, tolerance, begin, end, side, behind, counts);
}

bool CpuHasAvx2()
{
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") != 0;
}
#endif

/// Whether phase II may use a vector kernel (detail::SetVectorPhaseTwo, for tests).
std::atomic<bool> VectorPhaseTwoAllowed{ true };

BehindRelationsFunction SelectBehindRelations()
{
#if GUM_VISIBILITY_AVX2
  static const bool avx2 = CpuHasAvx2();
  if (avx2 && VectorPhaseTwoAllowed.load(std::memory_order_relaxed))
  {
    return &BehindRelationsAvx2;
  }
#endif
  return &BehindRelationsScalar;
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
  out.clusters.clear(); // out.order keeps its buffer: the graph sorts write it in place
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
  ProgressReporter reporter(progress, std::size_t(n), 0.5, 1.0, 65536);

  if (method == SortMethod::Centroid)
  {
    // ---- baseline: centroid depth along the view direction (vtkCellCenterDepthSort) ----------
    d.ClearView();
    out.order.clear();
    out.order.reserve(std::size_t(n));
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
    // phase II writes every slot: resizing keeps the tables of the last sort (no clearing)
    d.side.resize(std::size_t(4 * n));
    d.behind.resize(std::size_t(4 * n));
    std::atomic<Index> shared{ 0 }, edgeOn{ 0 }, degenerate{ 0 }, fallbacks{ 0 }, front{ 0 };
    const BehindRelationsFunction behindRelations = SelectBehindRelations();
    auto body = [&](Index begin, Index end) {
      Index counts[5];
      behindRelations(mesh, d.orientation.data(), d.plain.data(), view,
        this->Options.edgeOnTolerance, begin, end, d.side.data(), d.behind.data(), counts);
      shared += counts[0];
      edgeOn += counts[1];
      degenerate += counts[2];
      fallbacks += counts[3];
      front += counts[4];
    };
    // chunks handed out one at a time: on a loaded machine a thread that gets no core for a
    // while leaves its share to the others instead of holding up the whole phase
    const Index chunk = 16384;
    const Index chunks = (n + chunk - 1) / chunk;
    if (this->Options.parallel && chunks > 1)
    {
      ParallelDynamic(chunks, std::int64_t(NumberOfThreads()), nullptr,
        [&](std::int64_t item, std::int64_t) {
          body(item * chunk, std::min(n, (item + 1) * chunk));
        });
    }
    else if (n > 0)
    {
      body(0, n);
    }
    stats.sharedFaces = d.sharedFaces;
    stats.edgeOnFaces = edgeOn.load();
    stats.degenerateFaces = degenerate.load();
    stats.exactFallbacks = fallbacks.load();
    stats.frontBoundaryFaces = front.load();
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
      const auto to = Clock::now();
      OcclusionStatistics os;
      Status oc = ComputeOcclusionConstraints(
        mesh, camera, d.side, this->Options.parallel, d.occlusion, os);
      if (!oc.HasResult())
      {
        out.order.clear();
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
    const std::uint32_t* behind = d.behind.data();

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
    stats.roots = Index(d.roots.size());

    bool aborted = false;
    // the output is written in place: sized once (kept across sorts), trimmed at the end
    if (out.order.size() != std::size_t(n))
    {
      out.order.resize(std::size_t(n));
    }
    Index* orderData = out.order.data();
    Index emitted = 0;
    const bool emitAll = !imaginary && !visible;
    auto emit = [&](std::uint32_t t) {
      if (emitAll || emits(t))
      {
        orderData[emitted++] = Index(t);
      }
    };
    // the search stacks grow by doubling up to n entries (no path or stack is longer) and are
    // kept across sorts
    const std::size_t initialDepth = std::size_t(std::min<Index>(1024, std::max<Index>(n, 1)));
    const std::size_t maxDepth = std::max<std::size_t>(std::size_t(n), 1);
    Index visited = 0;

    if (method == SortMethod::MpvoBfs)
    {
      // Kahn's algorithm on the behind graph: a cell leaves when nothing behind it is left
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
        emit(t);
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
    else
    {
      const bool tarjan = method == SortMethod::Mpvoc || method == SortMethod::Mpvoncc;
      const std::uint32_t* behindOffsets = extras ? d.behindOffsets.data() : nullptr;
      const std::uint32_t* behindCells = extras ? d.behindCells.data() : nullptr;
      Index backEdges = 0;
      // Depth-first post-order of the reversed graph (MPVO-DFS / MPVONC). MPVOC / MPVONCC run
      // the same search first: as long as it meets no cell on its own path the graph is
      // acyclic, every strongly connected component is one cell, and Tarjan's search (same
      // roots, same successor order) would emit exactly this post-order. The first cycle
      // stops it, and Tarjan's search below sorts from scratch. States: 0 new, 1 on the
      // path, 2 done (one byte per cell); a cell's successors are the faces whose code is
      // NeighborBehind (a 4-bit mask), then its extra successors.
      d.state.assign(std::size_t(n), 0);
      std::uint8_t* state = d.state.data();
      if (d.path.size() < initialDepth)
      {
        d.path.resize(initialDepth);
      }
      bool cyclic = false;
      // one search from `root` (nothing when it was reached before); the successor lists of
      // the occlusion constraints are a compile-time option
      auto depthFirst = [&](std::uint32_t root, auto withExtras) -> Index {
        constexpr bool Extras = decltype(withExtras)::value;
        if (state[root] != 0)
        {
          return 0;
        }
        DfsFrame* path = d.path.data();
        std::size_t capacity = d.path.size(), top = 0;
        Index reached = 0;
        std::uint32_t t = root;
        unsigned faces = LiveMask(behind + 4 * std::size_t(t));
        std::uint32_t extra = Extras ? behindOffsets[t] : 0;
        state[t] = 1;
        // a successor on the path: a back edge, counted, or for Tarjan's methods a cycle
        // (`cyclic`, true: the search stops)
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
          while (faces != 0)
          {
            const std::uint32_t q = behind[4 * std::size_t(t) + LowestBit(faces)];
            faces &= faces - 1;
            const std::uint8_t s = state[q];
            if (s == 0)
            {
              next = q;
              break;
            }
            if (s == 1 && backEdge())
            {
              return reached;
            }
          }
          if (Extras && next == Done)
          {
            while (extra < behindOffsets[t + 1])
            {
              const std::uint32_t q = behindCells[extra++];
              const std::uint8_t s = state[q];
              if (s == 0)
              {
                next = q;
                break;
              }
              if (s == 1 && backEdge())
              {
                return reached;
              }
            }
          }
          if (next != Done)
          {
            if (top == capacity)
            {
              d.path.resize(std::min(2 * capacity, maxDepth));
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
          emit(t);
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
      };
      auto search = [&](std::uint32_t root) -> Index {
        return extras ? depthFirst(root, std::true_type())
                      : depthFirst(root, std::false_type());
      };
      for (std::uint32_t root : d.roots)
      {
        visited += search(root);
        if (cyclic)
        {
          break;
        }
        if (!reporter.Tick(std::size_t(visited)))
        {
          aborted = true;
          break;
        }
      }
      for (Index t = 0; t < n && visited < n && !aborted && !cyclic; ++t)
      {
        const Index reached = search(std::uint32_t(t));
        visited += reached;
        stats.unreachedCells += reached;
      }

      if (cyclic && !aborted)
      {
        // Tarjan's strongly connected components (Sedgewick's variant), iterative, search
        // numbers from 1; Done marks emitted cells (it never lowers a front)
        emitted = 0;
        visited = 0;
        stats.unreachedCells = 0;
        d.numbers.assign(std::size_t(n), 0);
        std::uint32_t* number = d.numbers.data();
        if (d.frames.size() < initialDepth)
        {
          d.frames.resize(initialDepth);
        }
        if (d.stack.size() < initialDepth)
        {
          d.stack.resize(initialDepth);
        }
        std::uint32_t counter = 0;
        auto tarjanSearch = [&](std::uint32_t root) -> Index {
          if (number[root] != 0)
          {
            return 0;
          }
          Frame* frames = d.frames.data();
          std::size_t frameCapacity = d.frames.size(), top = 0;
          std::uint32_t* stack = d.stack.data();
          std::size_t stackCapacity = d.stack.size(), sp = 0;
          Index reached = 0;
          auto open = [&](std::uint32_t c) {
            if (top == frameCapacity)
            {
              d.frames.resize(std::min(2 * frameCapacity, maxDepth));
              frames = d.frames.data();
              frameCapacity = d.frames.size();
            }
            const std::uint32_t k = ++counter;
            number[c] = k;
            frames[top++] = { c, 0, k };
            if (sp == stackCapacity)
            {
              d.stack.resize(std::min(2 * stackCapacity, maxDepth));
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
              const Index begin = emitted;
              Index size = 0;
              std::uint32_t c;
              do
              {
                c = stack[--sp];
                number[c] = Done;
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
                const Index emittedInCycle = emitted - begin;
                if (emittedInCycle > 1)
                {
                  out.clusters.push_back({ begin, emittedInCycle });
                }
              }
            }
          }
          return reached;
        };
        for (std::uint32_t root : d.roots)
        {
          visited += tarjanSearch(root);
          if (!reporter.Tick(std::size_t(visited)))
          {
            aborted = true;
            break;
          }
        }
        for (Index t = 0; t < n && visited < n && !aborted; ++t)
        {
          const Index reached = tarjanSearch(std::uint32_t(t));
          visited += reached;
          stats.unreachedCells += reached;
        }
      }
      stats.backEdges = backEdges;
    }
    if (aborted)
    {
      out.order.clear();
      out.clusters.clear();
      return this->LastSortStatus = Status::Aborted();
    }
    out.order.resize(std::size_t(emitted));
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

namespace detail
{
bool SetVectorPhaseTwo(bool allowed)
{
  return VectorPhaseTwoAllowed.exchange(allowed);
}

bool VectorPhaseTwoActive()
{
  return SelectBehindRelations() != &BehindRelationsScalar;
}
} // namespace detail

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
