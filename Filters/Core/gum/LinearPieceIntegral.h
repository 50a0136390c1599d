// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LinearPieceIntegral.h
 * @brief Fixed-cost, cancellation-free integration of the volume rendering integral over a ray
 * segment on which colour and extinction are linear (thesis §3.2, Eq. 3.1; §2.4.1, Eq. 2.7-2.9),
 * written once as a float/double template so that the GLSL fragment shader of the EXACT mode
 * (Rendering/VolumeOpenGL2/shaders/gumLinearPieceIntegralFS.glsl) can mirror it line by line.
 *
 * One piece: length L, extinction linear from tau0 (front) to tau1 (back), colour linear from
 * c0 to c1. In the piece's own coordinate w = t / L in [0, 1], with the dimensionless depths
 * A = tau0 L and B = tau1 L,
 *
 *   u(w)  = w (A (1 - w / 2) + B w / 2)            optical depth from the front (>= 0, exact)
 *   D     = u(1) = (A + B) / 2                     the piece's optical depth
 *   D - u = (1 - w) (tau(w) + B) / 2,  tau(w) = A (1 - w) + B w   (no subtraction)
 *
 * and, non-associated colour (emission tau c, VTK's convention), integrating by parts
 * (d/dw e^-u = -L tau e^-u):
 *
 *   C = c0 P + c1 Q,   P = int_0^1 (1 - e^-u) dw,   Q = int_0^1 (e^-u - e^-D) dw,
 *
 * the closed form in the colour (Moreland & Angel 2004 reduce the same integral to one function
 * of two variables; here it is evaluated directly). P and Q have positive integrands that are
 * computed without cancellation (1 - e^-x by a series below 1/2, e^-u (1 - e^-(D - u)) with
 * D - u formed as above), so a short or nearly homogeneous piece loses nothing: a piece of
 * L = 1e-8 in float is as accurate (relative) as one of L = 1. Associated colour (colour density
 * given directly): C = L (c0 M0 + c1 M1) with M0 = int (1 - w) e^-u, M1 = int w e^-u.
 *
 * The w-integrals are taken by Gauss-Legendre quadrature on panels of equal optical depth (the
 * panel ends invert the quadratic u in closed form): 5 points on panels of depth <= 2 in float,
 * 8 points on panels of depth <= 1 in double. On such a panel the integrands are entire
 * functions of the panel coordinate whose Taylor coefficients are bounded by those of
 * exp(2 depth x), so the rule's remainder is bounded independently of the piece: relative error
 * below 5e-6 in float (measured 2.3e-6, i.e. < 6e-4 / 255 on an image; float rounding alone is
 * 1e-7) and below 1e-12 in double (measured 3.6e-14), against adaptive Gauss-Kronrod
 * (TestLinearPieceIntegral). Panels stop at the truncation depth (20 in float, 40 in double):
 * what lies behind contributes less than e^-20 = 2e-9 (resp. 4e-18) of the light. A piece
 * therefore costs at most 10 panels of 5 evaluations in float, one panel when its depth is
 * below 2 (the usual case).
 *
 * A segment is a front-to-back list of pieces (the segment cut at the transfer function's
 * breakpoints, gum::SplitSegment): C += e^-(depth in front) C_piece, alpha = 1 - e^-(total
 * depth). Composited within the cell, so a tent narrower than anything (1e-4 of the scalar range
 * or less) is integrated exactly whatever the size of the cell.
 *
 * Inputs are not checked (callers: gum::ClosedFormSegmentShader, the fragment shader): lengths
 * and extinctions >= 0, not NaN; depths above 1e30 (float) / 1e300 (double) are clamped there.
 *
 * @sa gum::IntegrateSegment (adaptive reference), gum::SplitSegment
 */
#ifndef gum_LinearPieceIntegral_h
#define gum_LinearPieceIntegral_h

#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace gum
{
namespace linear
{

/// Optical depth after which a segment is treated as opaque (float 20, double 40).
template <typename T>
constexpr T TruncationDepth()
{
  return sizeof(T) <= 4 ? T(20) : T(40);
}

/// Largest optical depth of one quadrature panel.
template <typename T>
constexpr T PanelDepth()
{
  return sizeof(T) <= 4 ? T(2) : T(1);
}

/// 1 - e^-x for x >= 0 with full relative precision (series below 1/2: no cancellation).
template <typename T>
T OneMinusExp(T x)
{
  if (x < T(0.5))
  {
    // x (1 - x/2 (1 - x/3 (1 - ... (1 - x/N)))), truncation below 1e-16 (double), 1e-9 (float)
    const int terms = sizeof(T) <= 4 ? 9 : 16;
    T sum = T(1);
    for (int n = terms; n >= 2; --n)
    {
      sum = T(1) - x / T(n) * sum;
    }
    return x * sum;
  }
  return T(1) - std::exp(-x);
}

/// The integrals of one piece in its coordinate w (see the file comment).
template <typename T>
struct PieceIntegrals
{
  T depth = T(0);   ///< D = (A + B) / 2
  T p = T(0);       ///< int (1 - e^-u) dw
  T q = T(0);       ///< int (e^-u - e^-D) dw
  T moment0 = T(0); ///< int (1 - w) e^-u dw
  T moment1 = T(0); ///< int w e^-u dw
};

/// Depth u(w) from the front for the depths A (front) and B (back) per unit w.
template <typename T>
T DepthAt(T a, T b, T w)
{
  return w * (a * (T(1) - T(0.5) * w) + b * (T(0.5) * w));
}

/// Depth D - u(w) from w to the back.
template <typename T>
T DepthBehind(T a, T b, T w)
{
  const T tau = a * (T(1) - w) + b * w;
  return (T(1) - w) * T(0.5) * (tau + b);
}

/// The w at which u(w) = d (0 <= d <= D): 2d / (A + sqrt(A^2 + 2 (B - A) d)), clamped to [0, 1].
template <typename T>
T InvertDepth(T a, T b, T d)
{
  const T root = std::sqrt(std::max(T(0), a * a + T(2) * (b - a) * d));
  const T denominator = a + root;
  if (!(denominator > T(0)))
  {
    return T(1);
  }
  return std::min(T(1), std::max(T(0), T(2) * d / denominator));
}

/**
 * P, Q, M0, M1 of one piece with the depths a = tau0 L and b = tau1 L (>= 0).
 * @param moments also compute M0 and M1 (associated colour)
 */
template <typename T>
PieceIntegrals<T> IntegratePiece(T a, T b, bool moments)
{
  // Gauss-Legendre on [0, 1], nodes (1 +- x_i) / 2, weights w_i / 2: 5 points (float), 8 (double)
  const bool single = sizeof(T) <= 4;
  const int count = single ? 5 : 8;
  const T node5[5] = { T(0.0469100770306680036), T(0.230765344947158454), T(0.5),
    T(0.769234655052841546), T(0.953089922969331996) };
  const T weight5[5] = { T(0.118463442528094544), T(0.239314335249683234), T(0.284444444444444444),
    T(0.239314335249683234), T(0.118463442528094544) };
  const T node8[8] = { T(0.0198550717512318842), T(0.101666761293186630), T(0.237233795041835507),
    T(0.408282678752175098), T(0.591717321247824902), T(0.762766204958164493),
    T(0.898333238706813370), T(0.980144928248768116) };
  const T weight8[8] = { T(0.0506142681451881296), T(0.111190517226687235), T(0.156853322938943644),
    T(0.181341891689180991), T(0.181341891689180991), T(0.156853322938943644),
    T(0.111190517226687235), T(0.0506142681451881296) };
  const T* node = single ? node5 : node8;
  const T* weight = single ? weight5 : weight8;
  // beyond these the piece is opaque at once; keeps a * a and b - a finite
  const T big = sizeof(T) <= 4 ? T(1e30) : T(1e300);
  a = std::min(a, big);
  b = std::min(b, big);
  PieceIntegrals<T> r;
  r.depth = T(0.5) * a + T(0.5) * b;
  const T cut = TruncationDepth<T>();
  const bool truncated = r.depth > cut;
  const T covered = truncated ? cut : r.depth;
  const int panels = std::max(1, int(std::ceil(covered / PanelDepth<T>())));
  T w0 = T(0);
  for (int k = 1; k <= panels; ++k)
  {
    const T w1 = (k == panels && !truncated)
      ? T(1)
      : std::max(w0, InvertDepth(a, b, covered * T(k) / T(panels)));
    const T h = w1 - w0;
    for (int i = 0; i < count; ++i)
    {
      const T w = w0 + h * node[i];
      const T u = DepthAt(a, b, w);
      const T e = std::exp(-u);
      const T hw = h * weight[i];
      r.p += hw * OneMinusExp(u);
      r.q += hw * e * OneMinusExp(DepthBehind(a, b, w));
      if (moments)
      {
        r.moment0 += hw * (T(1) - w) * e;
        r.moment1 += hw * w * e;
      }
    }
    w0 = w1;
  }
  if (truncated)
  {
    r.p += T(1) - w0; // behind the truncation 1 - e^-u = 1 to e^-cut
  }
  return r;
}

/// One piece of a segment: its length, extinction and colour (as given) at its two ends.
template <typename T>
struct Piece
{
  T length = T(0);
  T tau0 = T(0);
  T tau1 = T(0);
  glm::vec<3, T> color0{ T(0) };
  glm::vec<3, T> color1{ T(0) };
};

/// Associated colour and opacity of a segment.
template <typename T>
struct SegmentColor
{
  glm::vec<3, T> color{ T(0) };
  T alpha = T(0);
  T depth = T(0); ///< total optical depth (up to the truncation)
};

/**
 * Front-to-back composite of `count` pieces (colour non-associated, emission tau c, unless
 * `associated`).
 */
template <typename T>
SegmentColor<T> IntegratePieces(const Piece<T>* pieces, int count, bool associated)
{
  SegmentColor<T> out;
  for (int i = 0; i < count && out.depth <= TruncationDepth<T>(); ++i)
  {
    const Piece<T>& piece = pieces[i];
    if (!(piece.length > T(0)))
    {
      continue;
    }
    const PieceIntegrals<T> s =
      IntegratePiece(piece.tau0 * piece.length, piece.tau1 * piece.length, associated);
    const T front = std::exp(-out.depth);
    if (associated)
    {
      out.color += front * piece.length * (piece.color0 * s.moment0 + piece.color1 * s.moment1);
    }
    else
    {
      out.color += front * (piece.color0 * s.p + piece.color1 * s.q);
    }
    out.depth += s.depth;
  }
  out.alpha = OneMinusExp(out.depth);
  return out;
}

/**
 * One breakpoint of a piecewise-linear transfer function as a fragment shader would read it from
 * a buffer: its scalar and the values just below and just above it (equal unless the function
 * steps there). Between two consecutive points both functions are linear; below the first and
 * above the last they are constant.
 */
template <typename T>
struct ControlPoint
{
  T scalar = T(0);
  T tauBelow = T(0);
  T tauAbove = T(0);
  glm::vec<3, T> colorBelow{ T(0) };
  glm::vec<3, T> colorAbove{ T(0) };
};

/// Index of the first control point whose scalar is > s (upward) or >= s (downward).
template <typename T>
int FirstAbove(const ControlPoint<T>* points, int count, T s, bool strictly)
{
  int low = 0, high = count; // binary search, as the shader does on its buffer
  while (low < high)
  {
    const int mid = (low + high) / 2;
    const bool below = strictly ? !(points[mid].scalar > s) : points[mid].scalar < s;
    low = below ? mid + 1 : low;
    high = below ? high : mid;
  }
  return low;
}

/// Extinction and colour at s inside the interval (points[k - 1], points[k]) (k in [0, count]).
template <typename T>
void ValueInInterval(
  const ControlPoint<T>* points, int count, int k, T s, T& tau, glm::vec<3, T>& color)
{
  if (k <= 0)
  {
    tau = points[0].tauBelow;
    color = points[0].colorBelow;
    return;
  }
  if (k >= count)
  {
    tau = points[count - 1].tauAbove;
    color = points[count - 1].colorAbove;
    return;
  }
  const ControlPoint<T>& a = points[k - 1];
  const ControlPoint<T>& b = points[k];
  const T width = b.scalar - a.scalar;
  const T r = width > T(0) ? std::min(T(1), std::max(T(0), (s - a.scalar) / width)) : T(0);
  tau = a.tauAbove * (T(1) - r) + b.tauBelow * r;
  color = a.colorAbove * (T(1) - r) + b.colorBelow * r;
}

/**
 * The segment (sf -> sb, length l) cut at every control point strictly between sf and sb and
 * integrated piece by piece (IntegratePiece), front to back: what the EXACT mode's fragment
 * shader does with the control points in a buffer, in the same order of operations. At most
 * `maxPieces` pieces are integrated (the shader's loop bound); `truncated` tells whether more
 * were crossed. count >= 1.
 */
template <typename T>
SegmentColor<T> IntegrateAcrossControlPoints(const ControlPoint<T>* points, int count, T sf, T sb,
  T l, bool associated, int maxPieces, bool* truncated = nullptr)
{
  SegmentColor<T> out;
  if (truncated)
  {
    *truncated = false;
  }
  const bool up = sb > sf;
  const T span = sb - sf;
  // the interval that contains sf on the side the ray runs to
  int k = FirstAbove(points, count, sf, up);
  T x0 = sf;
  T tau0;
  glm::vec<3, T> color0;
  ValueInInterval(points, count, k, sf, tau0, color0);
  for (int piece = 0; piece < maxPieces && out.depth <= TruncationDepth<T>(); ++piece)
  {
    // the next control point in the ray's direction, or sb
    const bool inside =
      up ? (k < count && points[k].scalar < sb) : (k > 0 && points[k - 1].scalar > sb);
    const T x1 = inside ? (up ? points[k].scalar : points[k - 1].scalar) : sb;
    T tau1;
    glm::vec<3, T> color1;
    if (inside)
    {
      tau1 = up ? points[k].tauBelow : points[k - 1].tauAbove;
      color1 = up ? points[k].colorBelow : points[k - 1].colorAbove;
    }
    else
    {
      ValueInInterval(points, count, k, sb, tau1, color1);
    }
    const T pieceLength = span != T(0) ? l * ((x1 - x0) / span) : l;
    if (pieceLength > T(0))
    {
      const PieceIntegrals<T> s =
        IntegratePiece(tau0 * pieceLength, tau1 * pieceLength, associated);
      const T front = std::exp(-out.depth);
      out.color += associated ? front * pieceLength * (color0 * s.moment0 + color1 * s.moment1)
                              : front * (color0 * s.p + color1 * s.q);
      out.depth += s.depth;
    }
    if (!inside)
    {
      out.alpha = OneMinusExp(out.depth);
      return out;
    }
    // step across the control point: its value on the far side starts the next piece
    tau0 = up ? points[k].tauAbove : points[k - 1].tauBelow;
    color0 = up ? points[k].colorAbove : points[k - 1].colorBelow;
    x0 = x1;
    k = up ? k + 1 : k - 1;
  }
  if (truncated && out.depth <= TruncationDepth<T>())
  {
    *truncated = true;
  }
  out.alpha = OneMinusExp(out.depth);
  return out;
}

} // namespace linear
} // namespace gum

#endif
