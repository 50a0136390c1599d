// SPDX-License-Identifier: BSD-3-Clause
// Phase II of gum::VisibilitySorter (thesis §4.3.1): the scalar kernel, the choice between it
// and the AVX2 kernel (VisibilitySortAvx2.cxx), and the parallel loop over the cells.
#include "gum/VisibilitySortPhaseTwo.h"

#include "gum/Parallel.h"
#include "gum/VisibilityPredicates.h"

#include <atomic>
#include <cmath>

namespace gum
{
namespace sorting
{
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

void BehindRelationsScalar(const TetMesh& mesh, const std::int8_t* orient,
  const std::uint8_t* plainCells, const Viewpoint& view, double tolerance, Index begin, Index end,
  std::int8_t* side, std::uint32_t* behind, Index* counts)
{
  BehindRelationsLoop<ScalarKernel>(
    mesh, orient, plainCells, view, tolerance, begin, end, side, behind, counts);
}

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
} // namespace

void ComputeBehindRelations(Tables& d, const TetMesh& mesh, const Viewpoint& view, double tolerance,
  bool parallel, VisibilitySortStatistics& stats)
{
  const Index n = mesh.NumberOfCells();
  d.ClearView();
  // phase II writes every slot: resizing keeps the tables of the last sort (no clearing)
  d.side.resize(std::size_t(4 * n));
  d.behind.resize(std::size_t(4 * n));
  std::atomic<Index> shared{ 0 }, edgeOn{ 0 }, degenerate{ 0 }, fallbacks{ 0 }, front{ 0 };
  const BehindRelationsFunction behindRelations = SelectBehindRelations();
  auto body = [&](Index begin, Index end) {
    Index counts[5];
    behindRelations(mesh, d.orientation.data(), d.plain.data(), view, tolerance, begin, end,
      d.side.data(), d.behind.data(), counts);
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
  if (parallel && chunks > 1)
  {
    ParallelDynamic(
      chunks, std::int64_t(NumberOfThreads()), nullptr, [&](std::int64_t item, std::int64_t) {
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
}
} // namespace sorting

namespace detail
{
bool SetVectorPhaseTwo(bool allowed)
{
  return sorting::VectorPhaseTwoAllowed.exchange(allowed);
}

bool VectorPhaseTwoActive()
{
  return sorting::SelectBehindRelations() != &sorting::BehindRelationsScalar;
}
} // namespace detail

} // namespace gum
