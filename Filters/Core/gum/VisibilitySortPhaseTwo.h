// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file VisibilitySortPhaseTwo.h
 * @brief Phase II of gum::VisibilitySorter (thesis §4.3.1: the behind relation of every shared
 * face, and front / back facing of the boundary faces) as one loop over cells, parametrised by
 * the kernel that classifies a cell's four faces: the scalar kernel (VisibilitySortPhaseTwo.cxx)
 * or the AVX2 kernel (VisibilitySortAvx2.cxx, chosen at run time where the CPU has AVX2). Not a
 * public header.
 *
 * @sa gum::VisibilitySorter (VisibilitySort.h), VisibilitySortInternal.h
 */
#ifndef gum_VisibilitySortPhaseTwo_h
#define gum_VisibilitySortPhaseTwo_h

#include "gum/CompilerHints.h"
#include "gum/VisibilitySortInternal.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdint>

// the AVX2 kernel: GCC / Clang on x86-64 (function-level target attributes, run-time dispatch)
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define GUM_VISIBILITY_AVX2 1
#else
#define GUM_VISIBILITY_AVX2 0
#endif

namespace gum
{
namespace sorting
{

/// Side codes of an interior cell as one word, indexed by plus | minus << 4 (bit i of plus:
/// NeighborBehind on face i, of minus: NeighborInFront; neither: NoConstraint).
struct InteriorCodes
{
  std::uint32_t word[256] = {};
  constexpr InteriorCodes()
  {
    for (unsigned k = 0; k < 256; ++k)
    {
      this->word[k] = SpreadBits(k & 0xfu) + SpreadBits(k >> 4) * 0xffu;
    }
  }
};
inline constexpr InteriorCodes InteriorCodeTable{};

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

/**
 * Phase II over cells [begin, end). Every cell classifies its own four faces and writes only
 * its own four side codes: no scattered writes, no clearing pass, no races between threads. A
 * shared face is tested from both cells; the tests are exact, so both agree. Statistics count
 * a shared face once (at its lower id).
 */
template <class Kernel>
GUM_ALWAYS_INLINE inline void BehindRelationsLoop(const TetMesh& mesh, const std::int8_t* orient,
  const std::uint8_t* plainCells, const Viewpoint& view, double tolerance, Index begin, Index end,
  std::int8_t* side, std::uint32_t* behind, Index counts[5])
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

/// One phase-II loop over cells [begin, end) with a given kernel (BehindRelationsLoop).
using BehindRelationsFunction = void (*)(const TetMesh&, const std::int8_t*, const std::uint8_t*,
  const Viewpoint&, double, Index, Index, std::int8_t*, std::uint32_t*, Index*);

#if GUM_VISIBILITY_AVX2
/// BehindRelationsLoop with the AVX2 kernel (VisibilitySortAvx2.cxx); call only where
/// CpuHasAvx2() is true.
void BehindRelationsAvx2(const TetMesh& mesh, const std::int8_t* orient,
  const std::uint8_t* plainCells, const Viewpoint& view, double tolerance, Index begin, Index end,
  std::int8_t* side, std::uint32_t* behind, Index* counts);
/// Whether the CPU running this has AVX2.
bool CpuHasAvx2();
#endif

} // namespace sorting
} // namespace gum

#endif
