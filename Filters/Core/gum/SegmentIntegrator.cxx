// SPDX-License-Identifier: BSD-3-Clause
#include "gum/SegmentIntegrator.h"

#include "gum/GaussKronrod.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gum
{

namespace
{
using gk15::GaussWeight;
using gk15::KronrodNode;
using gk15::KronrodWeight;

/// Graded panels (SegmentIntegrationOptions::gradedPanels) widen beyond this optical depth.
constexpr double GradedPanelsFrom = 4.0;

double MaxChannel(const glm::dvec3& v)
{
  return std::max(std::abs(v.x), std::max(std::abs(v.y), std::abs(v.z)));
}

/// One piece in its own parametrisation r in [0, 1]: length L, tau and colour linear in r.
struct PieceIntegrand
{
  double length;
  double tau0;
  double tauDelta;
  glm::dvec3 color0;
  glm::dvec3 colorDelta;
  bool associated;

  glm::dvec3 Emission(double r) const
  {
    const glm::dvec3 c = this->color0 + r * this->colorDelta;
    return this->associated ? c : c * (this->tau0 + r * this->tauDelta);
  }
  /// Optical depth from r = a to r = b inside the piece (b >= a), without cancellation.
  double Depth(double a, double b) const
  {
    return this->length * (b - a) * (this->tau0 + 0.5 * this->tauDelta * (a + b));
  }
  /// The r at which the optical depth from r = 0 reaches `depth` (0 < depth <= piece depth).
  double Invert(double depth) const
  {
    const double tau1 = this->tau0 + this->tauDelta;
    const double m = std::max(this->tau0, tau1);
    if (!(m > 0.0))
    {
      return 1.0;
    }
    // L (tau0 r + tauDelta r^2 / 2) = depth, solved in the cancellation-free form, scaled by m
    const double q = depth / this->length;
    const double a = this->tau0 / m;
    const double root = std::sqrt(std::max(0.0, a * a + 2.0 * (this->tauDelta / m) * (q / m)));
    const double r = (2.0 * (q / m)) / (a + root);
    return std::isfinite(r) ? std::clamp(r, 0.0, 1.0) : 1.0;
  }
};

struct Accumulator
{
  glm::dvec3 color{ 0.0 };
  double error = 0.0;
  std::int64_t evaluations = 0;
  bool converged = true;
};

/**
 * L * int_a^b e(r) exp(-depth(a, r)) dr, times the attenuation `attenuation` in front of a:
 * Gauss-Kronrod (adaptive) or Gauss 7 (fixed).
 */
void IntegratePanel(const PieceIntegrand& f, double a, double b, double attenuation,
  const SegmentIntegrationOptions& options, int depth, Accumulator& acc)
{
  if (!(b > a) || attenuation == 0.0)
  {
    return;
  }
  const double half = 0.5 * (b - a);
  const double mid = a + half;
  const auto value = [&](double r) { return f.Emission(r) * std::exp(-f.Depth(a, r)); };
  const glm::dvec3 centre = value(mid);
  glm::dvec3 gauss = GaussWeight[3] * centre;
  glm::dvec3 kronrod = KronrodWeight[7] * centre;
  for (int k = 0; k < 7; ++k)
  {
    const bool gaussNode = (k % 2) == 1;
    if (!options.adaptive && !gaussNode)
    {
      continue;
    }
    const double x = half * KronrodNode[k];
    const glm::dvec3 pair = value(mid - x) + value(mid + x);
    if (gaussNode)
    {
      gauss += GaussWeight[k / 2] * pair;
    }
    if (options.adaptive)
    {
      kronrod += KronrodWeight[k] * pair;
    }
  }
  const double scale = attenuation * f.length * half;
  if (!options.adaptive)
  {
    acc.evaluations += 7;
    acc.color += scale * gauss;
    return;
  }
  acc.evaluations += 15;
  const double estimate = scale * MaxChannel(kronrod - gauss);
  const double magnitude = scale * MaxChannel(kronrod);
  const bool tooLarge = estimate > options.relativeTolerance * magnitude;
  if (tooLarge && depth < options.maxBisections && acc.evaluations < options.maxEvaluations &&
    std::isfinite(estimate))
  {
    IntegratePanel(f, a, mid, attenuation, options, depth + 1, acc);
    IntegratePanel(f, mid, b, attenuation * std::exp(-f.Depth(a, mid)), options, depth + 1, acc);
    return;
  }
  acc.color += scale * kronrod;
  acc.error += std::isfinite(estimate) ? estimate : std::numeric_limits<double>::max();
  acc.converged = acc.converged && !tooLarge;
}
} // namespace

Status ValidateIntegrationOptions(const SegmentIntegrationOptions& o)
{
  if (!(o.relativeTolerance > 0.0 && o.relativeTolerance <= 1e-3))
  {
    return Status::Error("relativeTolerance must be in (0, 1e-3]");
  }
  if (!(o.panelDepth > 0.0 && o.panelDepth <= 16.0))
  {
    return Status::Error("panelDepth must be in (0, 16]");
  }
  if (!(o.truncationDepth >= 30.0 && o.truncationDepth <= 700.0))
  {
    return Status::Error("truncationDepth must be in [30, 700]");
  }
  if (o.maxBisections < 0 || o.maxBisections > 60)
  {
    return Status::Error("maxBisections must be in [0, 60]");
  }
  if (o.maxEvaluations < 15 || o.maxEvaluations > 100000000)
  {
    return Status::Error("maxEvaluations must be in [15, 1e8]");
  }
  return Status::Ok();
}

Status SplitSegment(
  const TransferFunction& tf, double sf, double sb, std::vector<SegmentPiece>& pieces)
{
  pieces.clear();
  if (!tf.IsValid())
  {
    return Status::Error("the transfer function is not valid");
  }
  if (!std::isfinite(sf) || !std::isfinite(sb))
  {
    return Status::Error("segment scalar is NaN or Inf");
  }
  // any finite sf, sb: the nodes lie within 1e300 (TransferFunction::Set), the end pieces are
  // constant, and a span beyond DBL_MAX is taken at half scale (scalars x 1e307 gave an error
  // here, which the reference renderer drew as a transparent segment: a blank image)
  using Piece = TransferFunction::Piece;
  if (sf == sb)
  {
    const Piece& p = tf.GetPiece(tf.PieceIndex(sf));
    SegmentPiece q;
    q.omega0 = 0.0;
    q.omega1 = 1.0;
    q.extinction0 = q.extinction1 = TransferFunction::PieceExtinction(p, sf);
    q.color0 = q.color1 = TransferFunction::PieceColor(p, sf);
    pieces.push_back(q);
    return Status::Ok();
  }
  const bool wide = !std::isfinite(sb - sf);
  const double scale = wide ? 0.5 : 1.0; // exact
  const double span = scale * sb - scale * sf;
  const bool up = sb > sf;
  std::size_t k = up ? tf.PieceIndex(sf) : tf.PieceIndexFromAbove(sf);
  double x0 = sf;
  double omega0 = 0.0;
  for (;;)
  {
    const Piece& p = tf.GetPiece(k);
    const double x1 = up ? std::min(sb, p.high) : std::max(sb, p.low);
    const bool last = x1 == sb;
    const double omega1 = last ? 1.0 : std::clamp((scale * x1 - scale * sf) / span, omega0, 1.0);
    SegmentPiece q;
    q.omega0 = omega0;
    q.omega1 = omega1;
    q.extinction0 = TransferFunction::PieceExtinction(p, x0);
    q.extinction1 = TransferFunction::PieceExtinction(p, x1);
    q.color0 = TransferFunction::PieceColor(p, x0);
    q.color1 = TransferFunction::PieceColor(p, x1);
    pieces.push_back(q);
    if (last)
    {
      break;
    }
    x0 = x1;
    omega0 = omega1;
    k = up ? k + 1 : k - 1;
  }
  return Status::Ok();
}

void IntegratePieces(const SegmentPiece* pieces, std::size_t count, ColorKind kind, double length,
  const glm::dvec3& colorBound, const SegmentIntegrationOptions& options,
  SegmentIntegrationResult& result)
{
  result = SegmentIntegrationResult();
  if (!(length > 0.0) || count == 0)
  {
    return;
  }
  Accumulator acc;
  double opticalDepth = 0.0; // at the start of the current piece
  bool truncated = false;
  for (std::size_t i = 0; i < count; ++i)
  {
    const SegmentPiece& piece = pieces[i];
    const double pieceLength = length * (piece.omega1 - piece.omega0);
    if (!(pieceLength > 0.0))
    {
      continue;
    }
    PieceIntegrand f;
    f.length = pieceLength;
    f.tau0 = piece.extinction0;
    f.tauDelta = piece.extinction1 - piece.extinction0;
    f.color0 = piece.color0;
    f.colorDelta = piece.color1 - piece.color0;
    f.associated = kind == ColorKind::Associated;
    const double pieceDepth = f.Depth(0.0, 1.0);
    if (!truncated)
    {
      const double budget = options.truncationDepth - opticalDepth;
      const bool cut = pieceDepth > budget;
      const double depth = cut ? budget : pieceDepth;
      double r0 = 0.0;
      double attenuation = std::exp(-opticalDepth);
      if (options.gradedPanels && opticalDepth + depth > GradedPanelsFrom)
      {
        // panels of depth panelDepth max(1, x / 4) at depth x from the segment's front: behind
        // x the light is attenuated by e^-x, so a panel's larger relative error (Gauss 7 at
        // depth 2: 2e-8, at 4: 3e-6) costs at most 7e-12 of the largest colour; a piece as deep
        // as the truncation takes about 17 panels instead of 64
        double x = 0.0; // depth reached inside the piece
        for (int k = 1;; ++k)
        {
          const double next =
            x + options.panelDepth * std::max(1.0, (opticalDepth + x) / GradedPanelsFrom);
          const bool last = next >= depth || k >= 4096;
          const double r1 = last ? (cut ? f.Invert(depth) : 1.0) : std::max(r0, f.Invert(next));
          IntegratePanel(f, r0, r1, attenuation, options, 0, acc);
          attenuation = std::exp(-(opticalDepth + f.Depth(0.0, r1)));
          r0 = r1;
          x = next;
          if (last)
          {
            break;
          }
        }
      }
      else
      {
        const double panels = std::ceil(depth / options.panelDepth);
        const int n = int(std::clamp(panels, 1.0, 4096.0));
        for (int k = 1; k <= n; ++k)
        {
          const double r1 = (k == n && !cut) ? 1.0 : std::max(r0, f.Invert(depth * k / n));
          IntegratePanel(f, r0, r1, attenuation, options, 0, acc);
          attenuation = std::exp(-(opticalDepth + f.Depth(0.0, r1)));
          r0 = r1;
        }
      }
      truncated = cut;
      if (cut)
      {
        const double bound = MaxChannel(colorBound) * (f.associated ? length : 1.0);
        acc.error += std::exp(-options.truncationDepth) * bound;
      }
    }
    opticalDepth += pieceDepth;
  }
  const double big = std::numeric_limits<double>::max();
  result.rgba.color = glm::clamp(acc.color, glm::dvec3(0.0), glm::dvec3(big));
  result.rgba.alpha = std::clamp(-std::expm1(-opticalDepth), 0.0, 1.0);
  result.opticalDepth = opticalDepth;
  result.colorError = std::min(acc.error, big);
  result.evaluations = acc.evaluations;
  result.converged = acc.converged;
}

Status IntegrateSegment(const TransferFunction& tf, double sf, double sb, double length,
  const SegmentIntegrationOptions& options, SegmentIntegrationResult& result)
{
  result = SegmentIntegrationResult();
  if (!std::isfinite(length))
  {
    return Status::Error("segment length is NaN or Inf");
  }
  if (length < 0.0)
  {
    return Status::Error("segment length is negative");
  }
  Status status = ValidateIntegrationOptions(options);
  if (!status.IsOk())
  {
    return status;
  }
  thread_local std::vector<SegmentPiece> pieces;
  status = SplitSegment(tf, sf, sb, pieces);
  if (!status.IsOk())
  {
    return status;
  }
  IntegratePieces(
    pieces.data(), pieces.size(), tf.GetColorKind(), length, tf.MaximumColor(), options, result);
  return Status::Ok();
}

SegmentRGBA ExactSegmentShader::Shade(double sf, double sb, double length) const
{
  SegmentIntegrationResult result;
  if (!IntegrateSegment(this->Function, sf, sb, length, this->Options, result).IsOk())
  {
    return SegmentRGBA();
  }
  return result.rgba;
}

SegmentRGBA ClosedFormSegmentShader::Shade(double sf, double sb, double length) const
{
  linear::SegmentColor<double> result;
  if (!IntegrateSegmentClosedForm(this->Function, sf, sb, length, result).IsOk())
  {
    return SegmentRGBA();
  }
  SegmentRGBA rgba;
  rgba.color = result.color;
  rgba.alpha = result.alpha;
  return rgba;
}

} // namespace gum
