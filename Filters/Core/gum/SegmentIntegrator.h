// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SegmentIntegrator.h
 * @brief High-accuracy integration of the volume rendering integral along one ray segment with a
 * linearly varying scalar (thesis §2.4, §2.5.1, Eqs. 2.7-2.9, 3.1): the ground truth that every
 * pre-integration table and renderer of gum is measured against.
 *
 * A segment of length l (world units) has scalar s(t) = s_f + (t / l)(s_b - s_f), t in [0, l].
 * With u(t) = int_0^t tau(s(t')) dt' (the optical depth):
 *
 *   alpha = 1 - exp(-u(l))                                     (Eq. 2.7)
 *   C~    = int_0^l c~(s(t)) exp(-u(t)) dt                     (Eq. 2.8 / 2.9, RGB_3D of Eq. 3.1)
 *
 * with c~ = c tau for a non-associated transfer function.
 *
 * Method (exact up to rounding, not an approximation of the transfer function):
 *  1. the segment is cut where s(t) crosses a breakpoint of the transfer function; on each piece
 *     tau and the colour are linear in t, so u(t) is an exact quadratic and the integrand is a
 *     polynomial of degree <= 2 times exp(-quadratic), an entire function;
 *  2. each piece is cut into panels of equal optical depth (at most `panelDepth`) by inverting
 *     the quadratic u(t) in closed form, so exp(-u) varies by at most a factor e^panelDepth
 *     inside a panel;
 *  3. each panel is integrated by 7/15-point Gauss-Kronrod; |K15 - G7| is the panel's error
 *     estimate and a panel whose estimate exceeds the tolerance is bisected (adaptive);
 *  4. alpha comes from the exact total optical depth as -expm1(-u(l)) (full precision for thin
 *     segments, exactly 1 only when the depth is beyond double precision);
 *  5. colour integration stops once the optical depth exceeds `truncationDepth` (default 64:
 *     what is left is below e^-64 = 1.6e-28 times the emission bound); that bound is part of the
 *     error estimate.
 * The parametrisation works with the relative position inside each piece, so huge lengths (1e300),
 * huge extinction (1e100), denormal lengths and extinctions produce neither overflow nor NaN.
 *
 * Closed forms used to verify this (tests): constant tau and colour; constant tau and linear
 * colour; linear tau and linear colour (Williams & Max 1992, via erf / erfi).
 *
 * Inputs: NaN/Inf scalars or length, a negative length or an invalid transfer function are an
 * Error and give a zero (transparent) result; l = 0 gives exactly zero.
 *
 * @sa gum::TransferFunction, gum::BuildPreIntegrationTable
 */
#ifndef gum_SegmentIntegrator_h
#define gum_SegmentIntegrator_h

#include "gum/LinearPieceIntegral.h"
#include "gum/Segment.h"
#include "gum/Status.h"
#include "gum/TransferFunction.h"

#include <glm/vec3.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gum
{

struct SegmentIntegrationOptions
{
  /// Panel error target, relative to the panel's integral; (0, 1e-3], default 1e-12.
  double relativeTolerance = 1e-12;
  /// Largest optical depth (dimensionless) of one panel; (0, 16], default 2.
  double panelDepth = 2.0;
  /// Optical depth after which colour integration stops; [30, 700], default 64.
  double truncationDepth = 64.0;
  /// true: Gauss-Kronrod 15 with error estimate and bisection (default); false: Gauss 7 only,
  /// no estimate and no bisection (what the tables use, with panelDepth 1: relative error
  /// < 1e-10; panelDepth 2: 2e-8; 4: 3e-6, measured on random linear pieces).
  bool adaptive = true;
  /**
   * false (default): panels of equal depth panelDepth. true (the tables, with adaptive false):
   * beyond optical depth 4 from the segment's front a panel starting at depth x is
   * panelDepth x / 4 deep (what lies there is attenuated by e^-x, so the larger relative error
   * of a deeper Gauss panel stays below 1e-11 of the largest colour); a segment as deep as the
   * truncation costs about 17 panels instead of 64 (issue 14: 2D tables of 4096^2 entries with
   * a huge length took minutes). Segments of depth <= 4 are integrated exactly as without.
   */
  bool gradedPanels = false;
  /// Deepest bisection of one panel; [0, 60], default 30.
  int maxBisections = 30;
  /// Integrand evaluations after which no panel is bisected any more (bounds the work when the
  /// tolerance cannot be met, e.g. below rounding); [15, 1e8], default 100000.
  std::int64_t maxEvaluations = 100000;
};

struct SegmentIntegrationResult
{
  SegmentRGBA rgba;             ///< associated colour C~ (>= 0) and alpha in [0, 1]
  double opticalDepth = 0.0;    ///< u(l) = int_0^l tau dt (dimensionless, >= 0)
  double colorError = 0.0;      ///< estimated absolute error of rgba.color (largest channel)
  std::int64_t evaluations = 0; ///< integrand evaluations
  /// false when a panel was accepted above the tolerance (bisection or evaluation limit hit);
  /// colorError still bounds the error then
  bool converged = true;
};

/// The part of a segment between two breakpoints: tau and colour linear in omega = t / l.
struct SegmentPiece
{
  double omega0 = 0.0; ///< start, as a fraction of the segment length
  double omega1 = 0.0; ///< end, as a fraction of the segment length
  double extinction0 = 0.0;
  double extinction1 = 0.0;
  glm::dvec3 color0{ 0.0 }; ///< the colour as given (c or c~) at omega0
  glm::dvec3 color1{ 0.0 }; ///< the colour as given at omega1
};

/**
 * Cuts the segment from sf to sb at the breakpoints of `tf` (front to back; independent of the
 * length). sf == sb gives one constant piece with the values at sf (right-continuous).
 * Any finite sf, sb (up to DBL_MAX; beyond the outermost node the function is constant).
 * @return Error for NaN/Inf, or an invalid `tf`; `pieces` is then empty.
 */
Status SplitSegment(
  const TransferFunction& tf, double sf, double sb, std::vector<SegmentPiece>& pieces);

/**
 * Integrates pieces from SplitSegment over a segment of `length` (finite, >= 0; not checked).
 * Low-level entry for table builders that reuse one split for many lengths. `colorBound` is the
 * largest colour of the transfer function (TransferFunction::MaximumColor), used only for the
 * truncation term of the error estimate.
 */
void IntegratePieces(const SegmentPiece* pieces, std::size_t count, ColorKind kind, double length,
  const glm::dvec3& colorBound, const SegmentIntegrationOptions& options,
  SegmentIntegrationResult& result);

/// Error when an option is outside its documented range.
Status ValidateIntegrationOptions(const SegmentIntegrationOptions& options);

/**
 * Colour and opacity of the segment (sf -> sb, length) for `tf`, with an error estimate.
 * @param sf front scalar, @param sb back scalar (any finite values; the transfer function is
 * constant beyond its nodes), @param length segment length >= 0 in the unit of tau.
 */
Status IntegrateSegment(const TransferFunction& tf, double sf, double sb, double length,
  const SegmentIntegrationOptions& options, SegmentIntegrationResult& result);

/// A SegmentShader that integrates every segment with IntegrateSegment (the reference).
class ExactSegmentShader : public SegmentShader
{
public:
  explicit ExactSegmentShader(
    const TransferFunction& tf, const SegmentIntegrationOptions& options = {})
    : Function(tf), Options(options)
  {
  }
  /// Transparent black for invalid input (NaN/Inf, negative length); never NaN.
  SegmentRGBA Shade(double sf, double sb, double length) const override;
  const TransferFunction& GetTransferFunction() const { return this->Function; }

private:
  TransferFunction Function;
  SegmentIntegrationOptions Options;
};

/**
 * The pieces from SplitSegment integrated by the fixed-cost closed form of gum::linear (the
 * arithmetic of the EXACT mode's fragment shader), in precision T (float: what the shader
 * computes; double: relative error < 1e-9). `length` finite and >= 0 (not checked).
 */
template <typename T>
linear::SegmentColor<T> IntegratePiecesClosedForm(
  const SegmentPiece* pieces, std::size_t count, ColorKind kind, double length)
{
  thread_local std::vector<linear::Piece<T>> converted;
  converted.resize(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    const SegmentPiece& p = pieces[i];
    linear::Piece<T>& q = converted[i];
    q.length = T(length * (p.omega1 - p.omega0));
    q.tau0 = T(p.extinction0);
    q.tau1 = T(p.extinction1);
    q.color0 = glm::vec<3, T>(p.color0);
    q.color1 = glm::vec<3, T>(p.color1);
  }
  return linear::IntegratePieces<T>(converted.data(), int(count), kind == ColorKind::Associated);
}

/**
 * The segment (sf -> sb, length) integrated by the closed form (IntegratePiecesClosedForm) in
 * precision T. Errors as IntegrateSegment (the result is then zero).
 */
template <typename T>
Status IntegrateSegmentClosedForm(
  const TransferFunction& tf, double sf, double sb, double length, linear::SegmentColor<T>& result)
{
  result = linear::SegmentColor<T>();
  if (!std::isfinite(length) || length < 0.0)
  {
    return Status::Error("segment length is NaN, Inf or negative");
  }
  thread_local std::vector<SegmentPiece> pieces;
  const Status status = SplitSegment(tf, sf, sb, pieces);
  if (status.IsOk())
  {
    result = IntegratePiecesClosedForm<T>(pieces.data(), pieces.size(), tf.GetColorKind(), length);
  }
  return status;
}

/**
 * The breakpoints of `tf` as control points (value below and above each) in precision T: the
 * buffer a fragment shader integrates with linear::IntegrateAcrossControlPoints. Empty for an
 * invalid function.
 */
template <typename T>
std::vector<linear::ControlPoint<T>> MakeControlPoints(const TransferFunction& tf)
{
  std::vector<linear::ControlPoint<T>> points;
  if (!tf.IsValid())
  {
    return points;
  }
  const std::vector<double>& breakpoints = tf.Breakpoints();
  points.resize(breakpoints.size());
  for (std::size_t j = 0; j < breakpoints.size(); ++j)
  {
    const TransferFunction::Piece& below = tf.GetPiece(j);
    const TransferFunction::Piece& above = tf.GetPiece(j + 1);
    linear::ControlPoint<T>& c = points[j];
    c.scalar = T(breakpoints[j]);
    c.tauBelow = T(below.extinctionHigh);
    c.tauAbove = T(above.extinctionLow);
    c.colorBelow = glm::vec<3, T>(below.colorHigh);
    c.colorAbove = glm::vec<3, T>(above.colorLow);
  }
  return points;
}

/**
 * A SegmentShader that integrates every segment by the closed form in double (same pieces as
 * ExactSegmentShader, fixed cost, relative error < 1e-9).
 */
class ClosedFormSegmentShader : public SegmentShader
{
public:
  explicit ClosedFormSegmentShader(const TransferFunction& tf) : Function(tf) {}
  /// Transparent black for invalid input (NaN/Inf, negative length); never NaN.
  SegmentRGBA Shade(double sf, double sb, double length) const override;
  const TransferFunction& GetTransferFunction() const { return this->Function; }

private:
  TransferFunction Function;
};

} // namespace gum

#endif
