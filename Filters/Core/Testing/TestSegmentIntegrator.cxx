// SPDX-License-Identifier: BSD-3-Clause
// gum::IntegrateSegment against closed forms (constant tau; linear tau and linear colour after
// Williams & Max 1992, both signs of the slope), and the stress and property list of issue 3:
// s_f = s_b, |s_f - s_b| ~ 1e-7, l -> 0, huge l, tau up to 1e6, zero-width steps, denormals,
// NaN/Inf inputs, alpha in [0, 1], colour >= 0, alpha monotone in l, two halves == the whole.
#include "gum/SegmentIntegrator.h"

#include "TransferFunctionTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace gum;

namespace
{
using test::Inf;
using test::Make;
using test::NaN;
const long double Pi = 3.141592653589793238462643383279502884L;

SegmentIntegrationResult Integrate(const TransferFunction& tf, double sf, double sb, double l,
  const SegmentIntegrationOptions& o = {})
{
  SegmentIntegrationResult r;
  EXPECT_TRUE(IntegrateSegment(tf, sf, sb, l, o, r).IsOk());
  return r;
}

double RelativeError(double value, long double exact)
{
  return double(std::abs((long double)value - exact) / std::max(std::abs(exact), 1e-300L));
}

/// erfi(x) = 2/sqrt(pi) sum x^(2n+1) / (n! (2n+1)), fine for |x| <= 4 in long double
long double Erfi(long double x)
{
  long double term = x; // x^(2n+1) / n!
  long double sum = 0.0L;
  for (int n = 0; n < 200; ++n)
  {
    sum += term / (2 * n + 1);
    term *= x * x / (n + 1);
  }
  return 2.0L / std::sqrt(Pi) * sum;
}

/**
 * Closed form of a segment of length l with tau linear from tau0 to tau1 and colour linear from
 * c0 to c1 (one channel), after Williams & Max 1992: with u(t) = tau0 t + k t^2 / 2,
 * E_n = int_0^l t^n exp(-u) dt; E0 by erf (k > 0) or erfi (k < 0), E1 and E2 by parts.
 */
void LinearClosedForm(long double tau0, long double tau1, long double c0, long double c1,
  long double l, bool associated, long double& color, long double& alpha)
{
  const long double k = (tau1 - tau0) / l;
  const long double ul = 0.5L * (tau0 + tau1) * l;
  long double e0;
  if (k > 0)
  {
    const long double r = std::sqrt(2.0L * k);
    e0 = std::sqrt(Pi / (2.0L * k)) * std::exp(tau0 * tau0 / (2.0L * k)) *
      (std::erf(tau1 / r) - std::erf(tau0 / r));
  }
  else
  {
    const long double kappa = -k;
    const long double r = std::sqrt(2.0L * kappa);
    e0 = std::exp(-tau0 * tau0 / (2.0L * kappa)) * std::sqrt(Pi / (2.0L * kappa)) *
      (Erfi(tau0 / r) - Erfi(tau1 / r));
  }
  const long double e1 = ((1.0L - std::exp(-ul)) - tau0 * e0) / k;
  const long double e2 = (-l * std::exp(-ul) + e0 - tau0 * e1) / k;
  const long double g = (c1 - c0) / l;
  if (associated)
  {
    color = c0 * e0 + g * e1;
  }
  else
  {
    color = tau0 * c0 * e0 + (tau0 * g + k * c0) * e1 + k * g * e2;
  }
  alpha = 1.0L - std::exp(-ul);
}
} // namespace

TEST(SegmentIntegrator, ConstantExtinctionClosedForm)
{
  const glm::dvec3 c(0.9, 0.5, 0.1);
  for (double tau : { 1e-9, 0.3, 2.0, 17.0 })
  {
    for (double l : { 1e-6, 0.01, 1.0, 3.0 })
    {
      const TransferFunction na = Make({ { 0.0, c } }, { { 0.0, tau } });
      const TransferFunction as = Make({ { 0.0, c } }, { { 0.0, tau } }, ColorKind::Associated);
      const long double a = -std::expm1(-(long double)tau * l);
      // non-associated: C~ = c alpha; associated: C~ = c~ (1 - e^{-tau l}) / tau
      const SegmentIntegrationResult rn = Integrate(na, 0.2, 0.7, l);
      const SegmentIntegrationResult ra = Integrate(as, 0.7, 0.2, l);
      EXPECT_LT(RelativeError(rn.rgba.alpha, a), 1e-13) << tau << " " << l;
      EXPECT_LT(RelativeError(rn.rgba.color.x, c.x * a), 1e-12) << tau << " " << l;
      EXPECT_LT(RelativeError(ra.rgba.color.y, c.y * a / tau), 1e-12) << tau << " " << l;
      EXPECT_LT(rn.colorError, 1e-14);
    }
  }
}

TEST(SegmentIntegrator, ConstantExtinctionLinearColorClosedForm)
{
  // associated colour density linear from a to a + b along the segment, tau constant:
  // C = a (1 - e^{-tau l}) / tau + (b / l) (1 - e^{-tau l} (1 + tau l)) / tau^2
  const double tau = 1.7, l = 1.3, a = 0.2, b = 0.6;
  const TransferFunction tf = Make({ { 0.0, { a, a, a } }, { 1.0, { a + b, a + b, a + b } } },
    { { 0.0, tau } }, ColorKind::Associated);
  const long double x = (long double)tau * l;
  const long double exact = a * (1 - std::exp(-x)) / tau +
    (b / (long double)l) * (1 - std::exp(-x) * (1 + x)) / ((long double)tau * tau);
  EXPECT_LT(RelativeError(Integrate(tf, 0.0, 1.0, l).rgba.color.x, exact), 1e-13);
  // the same segment run backwards sees the colour decreasing
  const long double backwards = (a + b) * (1 - std::exp(-x)) / tau -
    (b / (long double)l) * (1 - std::exp(-x) * (1 + x)) / ((long double)tau * tau);
  EXPECT_LT(RelativeError(Integrate(tf, 1.0, 0.0, l).rgba.color.x, backwards), 1e-13);
}

TEST(SegmentIntegrator, LinearExtinctionLinearColorWilliamsMax)
{
  struct Case
  {
    double tau0, tau1, c0, c1, l;
  };
  // rising and falling extinction, thin and thick segments
  const Case cases[] = { { 0.5, 3.0, 0.2, 0.9, 1.3 }, { 3.0, 0.5, 0.9, 0.1, 1.3 },
    { 0.0, 6.0, 1.0, 0.0, 0.7 }, { 6.0, 0.0, 0.0, 1.0, 0.7 }, { 0.1, 0.4, 0.3, 0.6, 0.05 },
    { 2.0, 9.0, 0.5, 0.5, 2.0 } };
  for (const Case& k : cases)
  {
    for (ColorKind kind : { ColorKind::NonAssociated, ColorKind::Associated })
    {
      const TransferFunction tf =
        Make({ { 0.0, { k.c0, k.c0, k.c0 } }, { 1.0, { k.c1, k.c1, k.c1 } } },
          { { 0.0, k.tau0 }, { 1.0, k.tau1 } }, kind);
      long double color, alpha;
      LinearClosedForm(
        k.tau0, k.tau1, k.c0, k.c1, k.l, kind == ColorKind::Associated, color, alpha);
      const SegmentIntegrationResult r = Integrate(tf, 0.0, 1.0, k.l);
      EXPECT_LT(RelativeError(r.rgba.color.x, color), 1e-10)
        << k.tau0 << " " << k.tau1 << " assoc " << (kind == ColorKind::Associated);
      EXPECT_LT(RelativeError(r.rgba.alpha, alpha), 1e-13);
      EXPECT_LE(r.colorError, 1e-12 * double(color) + 1e-300);
    }
  }
}

TEST(SegmentIntegrator, PiecesCompositeLikeClosedForms)
{
  // three linear pieces in one segment: the integrator splits at the breakpoints 0.3 and 0.6;
  // the result is the front-to-back composite of the closed form of each piece
  const TransferFunction tf =
    Make({ { 0.0, { 0.1, 0, 0 } }, { 0.6, { 1.0, 0, 0 } }, { 1.0, { 0.2, 0, 0 } } },
      { { 0.0, 0.5 }, { 0.3, 5.0 }, { 1.0, 1.0 } });
  const double l = 2.0;
  SegmentRGBA expected;
  const double cuts[] = { 0.0, 0.3, 0.6, 1.0 };
  for (int i = 0; i < 3; ++i)
  {
    long double color, alpha;
    LinearClosedForm(tf.Extinction(cuts[i]), tf.Extinction(cuts[i + 1]), tf.Color(cuts[i]).x,
      tf.Color(cuts[i + 1]).x, l * (cuts[i + 1] - cuts[i]), false, color, alpha);
    SegmentRGBA piece;
    piece.color = glm::dvec3(double(color), 0, 0);
    piece.alpha = double(alpha);
    expected.Under(piece);
  }
  const SegmentIntegrationResult r = Integrate(tf, 0.0, 1.0, l);
  EXPECT_LT(RelativeError(r.rgba.color.x, expected.color.x), 1e-10);
  EXPECT_LT(RelativeError(r.rgba.alpha, expected.alpha), 1e-13);
}

TEST(SegmentIntegrator, ErrorEstimateBoundsTheError)
{
  // coarse panels and a loose tolerance: the |K15 - G7| estimate must cover the true error
  SegmentIntegrationOptions coarse;
  coarse.panelDepth = 16.0;
  coarse.relativeTolerance = 1e-3;
  coarse.maxBisections = 0;
  const TransferFunction tf =
    Make({ { 0.0, { 1, 1, 1 } }, { 1.0, { 0, 0, 0 } } }, { { 0.0, 20.0 }, { 1.0, 40.0 } });
  long double color, alpha;
  LinearClosedForm(20.0, 40.0, 1.0, 0.0, 0.5, false, color, alpha);
  const SegmentIntegrationResult r = Integrate(tf, 0.0, 1.0, 0.5, coarse);
  const double error = std::abs(double(r.rgba.color.x - color));
  EXPECT_GT(r.colorError, 0.0);
  EXPECT_LE(error, r.colorError);
  // the default options reach full precision on the same segment
  const SegmentIntegrationResult fine = Integrate(tf, 0.0, 1.0, 0.5);
  EXPECT_LT(RelativeError(fine.rgba.color.x, color), 1e-12);
  EXPECT_TRUE(fine.converged);
  // an unreachable tolerance stops at the evaluation budget instead of bisecting 2^30 times
  SegmentIntegrationOptions impossible;
  impossible.relativeTolerance = 1e-300;
  impossible.maxEvaluations = 1000;
  const SegmentIntegrationResult b = Integrate(tf, 0.0, 1.0, 0.5, impossible);
  EXPECT_FALSE(b.converged);
  EXPECT_GE(b.evaluations, 1000);
  EXPECT_LT(b.evaluations, 1000 + 15 * 40);
  EXPECT_LT(RelativeError(b.rgba.color.x, color), 1e-12);
}

TEST(SegmentIntegrator, EqualAndNearlyEqualScalars)
{
  const TransferFunction tf = Make(
    { { 0.0, { 0, 0, 1 } }, { 1.0, { 1, 0, 0 } } }, { { 0.0, 0.0 }, { 0.5, 8.0 }, { 1.0, 0.0 } });
  // s_f = s_b: constant segment, closed form
  const double s = 0.3, l = 0.4;
  const double tau = tf.Extinction(s);
  const SegmentIntegrationResult r = Integrate(tf, s, s, l);
  EXPECT_LT(RelativeError(r.rgba.alpha, -std::expm1(-(long double)tau * l)), 1e-14);
  EXPECT_LT(RelativeError(r.rgba.color.x, tf.Color(s).x * r.rgba.alpha), 1e-13);
  // |s_f - s_b| ~ 1e-7: continuous, no blow-up of 1 / (s_b - s_f)
  for (double d : { 1e-7, -1e-7, 1e-12 })
  {
    const SegmentIntegrationResult q = Integrate(tf, s, s + d, l);
    EXPECT_NEAR(q.rgba.alpha, r.rgba.alpha, 1e-6);
    EXPECT_NEAR(q.rgba.color.x, r.rgba.color.x, 1e-6);
  }
  // straddling a breakpoint by 1e-7
  const SegmentIntegrationResult at = Integrate(tf, 0.5, 0.5, l);
  const SegmentIntegrationResult across = Integrate(tf, 0.5 - 5e-8, 0.5 + 5e-8, l);
  EXPECT_NEAR(across.rgba.alpha, at.rgba.alpha, 1e-6);
  EXPECT_NEAR(across.rgba.color.x, at.rgba.color.x, 1e-6);
}

TEST(SegmentIntegrator, ExtremeLengths)
{
  const TransferFunction tf = Make({ { 0.0, { 1, 0.5, 0 } } }, { { 0.0, 2.0 }, { 1.0, 3.0 } });
  // l = 0: exactly nothing; l -> 0: alpha = tau l to first order, full relative precision
  SegmentIntegrationResult r = Integrate(tf, 0.0, 1.0, 0.0);
  EXPECT_EQ(r.rgba.alpha, 0.0);
  EXPECT_EQ(r.rgba.color.x, 0.0);
  for (double l : { 1e-12, 1e-200, 4e-310 })
  {
    r = Integrate(tf, 0.0, 1.0, l);
    EXPECT_LT(RelativeError(r.rgba.alpha, 2.5L * l), 1e-9) << l;
    EXPECT_LT(RelativeError(r.rgba.color.x, 2.5L * l), 1e-9) << l;
    EXPECT_TRUE(std::isfinite(r.rgba.color.y));
  }
  // huge lengths: alpha -> 1, colour -> c (non-associated), nothing NaN
  for (double l : { 1e3, 1e30, 1e300 })
  {
    r = Integrate(tf, 0.0, 1.0, l);
    EXPECT_EQ(r.rgba.alpha, 1.0) << l;
    EXPECT_NEAR(r.rgba.color.x, 1.0, 1e-12) << l;
    EXPECT_NEAR(r.rgba.color.y, 0.5, 1e-12) << l;
    EXPECT_TRUE(std::isfinite(r.colorError)) << l;
  }
  // associated emission without extinction grows with l but stays finite
  const TransferFunction glow =
    Make({ { 0.0, { 1e100, 1, 1 } } }, { { 0.0, 0.0 } }, ColorKind::Associated);
  r = Integrate(glow, 0.0, 1.0, 1e300);
  EXPECT_TRUE(std::isfinite(r.rgba.color.x));
  EXPECT_EQ(r.rgba.alpha, 0.0);
  EXPECT_DOUBLE_EQ(r.rgba.color.y, 1e300);
}

TEST(SegmentIntegrator, HugeExtinction)
{
  // tau = 1e6 per unit length on a peak: opaque within 1e-5 units, and exact for short segments
  const TransferFunction tf = Make(
    { { 0.0, { 0.2, 0.4, 0.8 } } }, { { 0.0, 0.0 }, { 0.49, 0.0 }, { 0.5, 1e6 }, { 0.51, 0.0 } });
  SegmentIntegrationResult r = Integrate(tf, 0.0, 1.0, 1.0);
  EXPECT_EQ(r.rgba.alpha, 1.0);
  EXPECT_NEAR(r.rgba.color.z, 0.8, 1e-12);
  const TransferFunction flat = Make({ { 0.0, { 0.2, 0.4, 0.8 } } }, { { 0.0, 1e6 } });
  r = Integrate(flat, 0.1, 0.9, 1e-6);
  EXPECT_LT(RelativeError(r.rgba.alpha, -std::expm1(-1.0L)), 1e-13);
  EXPECT_LT(RelativeError(r.rgba.color.y, 0.4L * -std::expm1(-1.0L)), 1e-12);
  r = Integrate(flat, 0.1, 0.9, 1e3);
  EXPECT_EQ(r.rgba.alpha, 1.0);
  EXPECT_NEAR(r.rgba.color.y, 0.4, 1e-12);
  EXPECT_LT(r.evaluations, 2000) << "integration stops at optical depth 64";
}

TEST(SegmentIntegrator, ZeroWidthStepAndDenormals)
{
  // extinction steps from 1 to 3 at s = 0.5: a segment across the step is the composite of the
  // constant parts on each side
  const TransferFunction tf = Make({ { 0.0, { 1, 1, 1 } } }, { { 0.5, 1.0 }, { 0.5, 3.0 } });
  const SegmentIntegrationResult r = Integrate(tf, 0.25, 0.75, 2.0);
  SegmentRGBA expected;
  expected.color = glm::dvec3(-std::expm1(-1.0));
  expected.alpha = -std::expm1(-1.0);
  SegmentRGBA back;
  back.color = glm::dvec3(-std::expm1(-3.0));
  back.alpha = -std::expm1(-3.0);
  expected.Under(back);
  EXPECT_LT(RelativeError(r.rgba.color.x, expected.color.x), 1e-14);
  EXPECT_LT(RelativeError(r.rgba.alpha, expected.alpha), 1e-14);
  // on the step: right-continuous value
  EXPECT_LT(RelativeError(Integrate(tf, 0.5, 0.5, 1.0).rgba.alpha, -std::expm1(-3.0L)), 1e-14);

  const double tiny = 4e-310;
  const TransferFunction denormal =
    Make({ { 0.0, { tiny, tiny, 1 } }, { tiny, { 1, 1, 1 } } }, { { 0.0, tiny }, { tiny, 1.0 } });
  for (double sf : { 0.0, 0.5 * tiny, tiny, 1.0 })
  {
    const SegmentIntegrationResult d = Integrate(denormal, sf, 0.0, tiny);
    EXPECT_TRUE(std::isfinite(d.rgba.color.x) && std::isfinite(d.rgba.alpha));
    EXPECT_GE(d.rgba.alpha, 0.0);
    const SegmentIntegrationResult e = Integrate(denormal, 0.0, sf, 1.0);
    EXPECT_TRUE(std::isfinite(e.rgba.color.z) && std::isfinite(e.rgba.alpha));
  }
}

TEST(SegmentIntegrator, InvalidInputsAreErrorsWithZeroOutput)
{
  const TransferFunction tf = Make({ { 0.0, { 1, 1, 1 } } }, { { 0.0, 1.0 } });
  const SegmentIntegrationOptions o;
  SegmentIntegrationResult r;
  const double bad[] = { NaN, Inf, -Inf };
  for (double b : bad)
  {
    EXPECT_EQ(IntegrateSegment(tf, b, 0.5, 1.0, o, r).code, Status::Code::Error);
    EXPECT_EQ(r.rgba.alpha, 0.0);
    EXPECT_EQ(IntegrateSegment(tf, 0.5, b, 1.0, o, r).code, Status::Code::Error);
    EXPECT_EQ(IntegrateSegment(tf, 0.5, 0.5, b, o, r).code, Status::Code::Error);
    EXPECT_EQ(r.rgba.color.x, 0.0);
  }
  EXPECT_EQ(IntegrateSegment(tf, 0.0, 1.0, -1.0, o, r).code, Status::Code::Error);
  EXPECT_EQ(IntegrateSegment(TransferFunction(), 0.0, 1.0, 1.0, o, r).code, Status::Code::Error);
  // any finite scalar is a segment (issue 14: scalars x 1e307 rendered blank); beyond the last
  // node the function is constant
  EXPECT_TRUE(IntegrateSegment(tf, 0.0, 2e300, 1.0, o, r).IsOk());
  EXPECT_GT(r.rgba.alpha, 0.0);
  SegmentIntegrationOptions badOptions;
  badOptions.panelDepth = 0.0;
  EXPECT_EQ(IntegrateSegment(tf, 0.0, 1.0, 1.0, badOptions, r).code, Status::Code::Error);
  // the shader never returns NaN
  const ExactSegmentShader shader(tf);
  const SegmentRGBA s = shader.Shade(NaN, 0.0, 1.0);
  EXPECT_EQ(s.alpha, 0.0);
  EXPECT_EQ(s.color.x, 0.0);
  const SegmentRGBA ok = shader.Shade(0.0, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(ok.alpha, -std::expm1(-1.0));
}

TEST(SegmentIntegrator, PropertiesOnRandomSegments)
{
  // a spiky transfer function with a step, in both colour conventions
  const std::vector<ColorNode> c = { { 0.0, { 1, 0, 0 } }, { 0.3, { 0, 1, 0 } },
    { 0.3, { 0, 0, 1 } }, { 1.0, { 1, 1, 1 } } };
  const std::vector<ExtinctionNode> e = { { 0.0, 0.5 }, { 0.2, 0.5 }, { 0.25, 40.0 }, { 0.3, 0.0 },
    { 0.7, 3.0 }, { 0.7, 0.1 }, { 1.0, 2.0 } };
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> scalar(-0.1, 1.1), length(0.0, 2.0);
  for (ColorKind kind : { ColorKind::NonAssociated, ColorKind::Associated })
  {
    const TransferFunction tf = Make(c, e, kind);
    for (int i = 0; i < 400; ++i)
    {
      const double sf = scalar(rng), sb = scalar(rng), l = length(rng);
      const SegmentRGBA whole = Integrate(tf, sf, sb, l).rgba;
      ASSERT_GE(whole.alpha, 0.0);
      ASSERT_LE(whole.alpha, 1.0);
      ASSERT_GE(std::min(whole.color.x, std::min(whole.color.y, whole.color.z)), 0.0);
      if (kind == ColorKind::NonAssociated)
      {
        // C~ = int tau c e^{-u} <= max(c) alpha
        ASSERT_LE(whole.color.z, whole.alpha * (1.0 + 1e-12));
      }
      // two halves composited front to back equal the whole
      const double sm = 0.5 * (sf + sb);
      SegmentRGBA halves = Integrate(tf, sf, sm, 0.5 * l).rgba;
      halves.Under(Integrate(tf, sm, sb, 0.5 * l).rgba);
      ASSERT_NEAR(halves.alpha, whole.alpha, 1e-12);
      ASSERT_NEAR(halves.color.x, whole.color.x, 1e-12 * std::max(1.0, whole.color.x));
      ASSERT_NEAR(halves.color.z, whole.color.z, 1e-12 * std::max(1.0, whole.color.z));
      // alpha is monotone in l; so is the colour of a constant-colour function (C = c alpha)
      const SegmentRGBA longer = Integrate(tf, sf, sb, 1.5 * l + 1e-3).rgba;
      ASSERT_GE(longer.alpha, whole.alpha);
    }
  }
  const TransferFunction grey = Make({ { 0.0, { 0.5, 0.5, 0.5 } } }, e);
  double previous = 0.0;
  for (double l = 0.0; l < 10.0; l += 0.25)
  {
    const double color = Integrate(grey, 0.1, 0.9, l).rgba.color.x;
    EXPECT_GE(color, previous);
    previous = color;
  }
}
