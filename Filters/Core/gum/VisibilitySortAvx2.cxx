// SPDX-License-Identifier: BSD-3-Clause
// Phase II's AVX2 kernel (gum::VisibilitySorter, thesis §4.3.1): a cell's four faces in the four
// lanes of one vector. Compiled with function-level target("avx2") attributes (no compile flag
// for the file) and called only where sorting::CpuHasAvx2() says the CPU has AVX2
// (VisibilitySortPhaseTwo.cxx chooses at run time).
#include "gum/VisibilitySortPhaseTwo.h"

#include "gum/Predicates.h"
#include "gum/VisibilityPredicates.h"

#include <cmath>

#if GUM_VISIBILITY_AVX2
#include <immintrin.h>

namespace gum
{
namespace sorting
{
namespace
{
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
      permanent =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(abc, za), _mm256_mul_pd(aca, GUM_ROT1(za))),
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
    r.pos =
      unsigned(_mm256_movemask_pd(_mm256_cmp_pd(_mm256_xor_pd(det, signBit), bound, _CMP_GT_OQ))) &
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
} // namespace

__attribute__((target("avx2"), flatten)) void BehindRelationsAvx2(const TetMesh& mesh,
  const std::int8_t* orient, const std::uint8_t* plainCells, const Viewpoint& view,
  double tolerance, Index begin, Index end, std::int8_t* side, std::uint32_t* behind, Index* counts)
{
  BehindRelationsLoop<Avx2Kernel>(
    mesh, orient, plainCells, view, tolerance, begin, end, side, behind, counts);
}

bool CpuHasAvx2()
{
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") != 0;
}

} // namespace sorting
} // namespace gum

#endif
