// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file GaussKronrod.h
 * @brief The Gauss-Kronrod 7/15 rule on [-1, 1] (the classical QUADPACK rule), shared by the
 * adaptive integrators of the reference renderers (gum::IntegrateSegment for linear segments,
 * gum::ImageReferenceRenderer for the cubic field of a voxel cell along a ray).
 *
 * Kronrod abscissae x_k (k = 0 is the outermost, k = 7 the centre; the odd ones are the
 * Gauss-Legendre 7 abscissae), their weights, and the Gauss 7 weights of the odd abscissae and
 * the centre. |K15 - G7| is the usual error estimate of a panel.
 */
#ifndef gum_GaussKronrod_h
#define gum_GaussKronrod_h

namespace gum
{
namespace gk15
{
constexpr double KronrodNode[8] = { 0.991455371120812639206854697526329,
  0.949107912342758524526189684047851, 0.864864423359769072789712788640926,
  0.741531185599394439863864773280788, 0.586087235467691130294144845693013,
  0.405845151377397166906606412076961, 0.207784955007898467600689403773245, 0.0 };
constexpr double KronrodWeight[8] = { 0.022935322010529224963732008058970,
  0.063092092629978553290700663189204, 0.104790010322250183839876322541518,
  0.140653259715525918745189590510238, 0.169004726639267902826583426598550,
  0.190350578064785409913256402421014, 0.204432940075298892414161999234649,
  0.209482141084727828012999174891714 };
constexpr double GaussWeight[4] = { 0.129484966168869693270611432679082,
  0.279705391489276667901467771423780, 0.381830050505118944950369775488975,
  0.417959183673469387755102040816327 };
} // namespace gk15
} // namespace gum

#endif
