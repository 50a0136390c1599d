// SPDX-License-Identifier: BSD-3-Clause
// gum::TransferFunction: validation, evaluation (steps, clamping beyond the nodes), breakpoints,
// exact integral functions T, K, K^tau (Eqs. 2.10-2.12) and the changed range of an edit.
#include "gum/TransferFunction.h"

#include "TransferFunctionTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace gum;

namespace
{
using test::Inf;
using test::Make;
using test::NaN;

/// colour ramp black -> (1, 0.5, 0.25) on [0, 1]; extinction 0 at 0, 4 at 0.5, 1 at 1
TransferFunction Ramp(ColorKind kind = ColorKind::NonAssociated)
{
  return Make({ { 0.0, { 0, 0, 0 } }, { 1.0, { 1, 0.5, 0.25 } } },
    { { 0.0, 0.0 }, { 0.5, 4.0 }, { 1.0, 1.0 } }, kind);
}

void ExpectError(
  const std::vector<ColorNode>& c, const std::vector<ExtinctionNode>& e, const char* what)
{
  TransferFunction tf;
  const Status s = tf.Set(c, e, ColorKind::NonAssociated);
  EXPECT_EQ(s.code, Status::Code::Error) << what;
  EXPECT_FALSE(s.message.empty()) << what;
  EXPECT_FALSE(tf.IsValid()) << what;
  // an invalid function evaluates to 0, never NaN
  EXPECT_EQ(tf.Extinction(0.5), 0.0) << what;
  EXPECT_EQ(tf.Color(0.5).x, 0.0) << what;
  EXPECT_EQ(tf.AverageExtinction(0.0, 1.0), 0.0) << what;
}
} // namespace

TEST(TransferFunction, RejectsBadNodes)
{
  const std::vector<ColorNode> c = { { 0.0, { 1, 1, 1 } } };
  const std::vector<ExtinctionNode> e = { { 0.0, 1.0 } };
  ExpectError({}, e, "no colour node");
  ExpectError(c, {}, "no extinction node");
  ExpectError({ { NaN, { 1, 1, 1 } } }, e, "NaN scalar");
  ExpectError({ { 0.0, { 1, NaN, 1 } } }, e, "NaN colour");
  ExpectError({ { 0.0, { Inf, 1, 1 } } }, e, "Inf colour");
  ExpectError(c, { { Inf, 1.0 } }, "Inf scalar");
  ExpectError(c, { { 0.0, NaN } }, "NaN extinction");
  ExpectError(c, { { 0.0, Inf } }, "Inf extinction");
  ExpectError(c, { { 0.0, -1e-300 } }, "negative extinction");
  ExpectError({ { 0.0, { -0.1, 1, 1 } } }, e, "negative colour");
  ExpectError(c, { { 0.0, 1e101 } }, "huge extinction");
  ExpectError({ { 2e300, { 1, 1, 1 } } }, e, "huge scalar");
  ExpectError({ { 0.5, { 1, 1, 1 } }, { 0.2, { 1, 1, 1 } } }, e, "unsorted colour nodes");
  ExpectError(c, { { 0.0, 1.0 }, { 1.0, 1.0 }, { 0.9, 1.0 } }, "unsorted extinction nodes");
  // a valid function made invalid by a failed Set
  TransferFunction tf = Ramp();
  EXPECT_FALSE(tf.Set(c, { { NaN, 1.0 } }, ColorKind::NonAssociated).IsOk());
  EXPECT_FALSE(tf.IsValid());
}

TEST(TransferFunction, EvaluatesPiecewiseLinearAndClampsBeyondNodes)
{
  const TransferFunction tf = Ramp();
  EXPECT_DOUBLE_EQ(tf.Extinction(0.25), 2.0);
  EXPECT_DOUBLE_EQ(tf.Extinction(0.5), 4.0);
  EXPECT_DOUBLE_EQ(tf.Extinction(0.75), 2.5);
  EXPECT_DOUBLE_EQ(tf.Extinction(-3.0), 0.0);
  EXPECT_DOUBLE_EQ(tf.Extinction(7.0), 1.0);
  EXPECT_DOUBLE_EQ(tf.Color(0.5).x, 0.5);
  EXPECT_DOUBLE_EQ(tf.Color(0.5).y, 0.25);
  EXPECT_DOUBLE_EQ(tf.Color(2.0).z, 0.25);
  // non-associated: emission = tau c; associated: the colour itself
  EXPECT_DOUBLE_EQ(tf.Emission(0.5).x, 2.0);
  const TransferFunction a = Ramp(ColorKind::Associated);
  EXPECT_DOUBLE_EQ(a.Emission(0.5).x, 0.5);
  EXPECT_EQ(tf.Breakpoints(), (std::vector<double>{ 0.0, 0.5, 1.0 }));
  EXPECT_EQ(tf.NumberOfPieces(), 4u);
  EXPECT_DOUBLE_EQ(tf.MaximumExtinction(), 4.0);
  EXPECT_DOUBLE_EQ(tf.MaximumColor().y, 0.5);
  EXPECT_EQ(tf.Extinction(NaN), 0.0);
}

TEST(TransferFunction, ZeroWidthStepIsRightContinuous)
{
  // extinction jumps from 1 to 5 at s = 0.4; colour jumps from red to blue at 0.4
  const TransferFunction tf = Make({ { 0.4, { 1, 0, 0 } }, { 0.4, { 0, 0, 1 } } },
    { { 0.0, 1.0 }, { 0.4, 1.0 }, { 0.4, 5.0 }, { 1.0, 5.0 } });
  EXPECT_DOUBLE_EQ(tf.Extinction(0.4 - 1e-12), 1.0);
  EXPECT_DOUBLE_EQ(tf.Extinction(0.4), 5.0);
  EXPECT_DOUBLE_EQ(tf.Extinction(0.4 + 1e-12), 5.0);
  EXPECT_DOUBLE_EQ(tf.Color(0.3).x, 1.0);
  EXPECT_DOUBLE_EQ(tf.Color(0.4).z, 1.0);
  EXPECT_EQ(tf.Breakpoints(), (std::vector<double>{ 0.0, 0.4, 1.0 }));
  // the integral does not see the step point: T(1) = 0.4 * 1 + 0.6 * 5
  EXPECT_NEAR(tf.ExtinctionIntegral(1.0), 3.4, 1e-15);
  EXPECT_NEAR(tf.AverageExtinction(0.3, 0.5), 3.0, 1e-14);
  EXPECT_EQ(tf.PieceIndex(0.4), tf.PieceIndexFromAbove(0.4) + 1);
}

TEST(TransferFunction, IntegralFunctionsAreExact)
{
  const TransferFunction tf = Ramp();
  // T(s): tau = 8 s on [0, 0.5], 4 - 6 (s - 0.5) on [0.5, 1]
  EXPECT_NEAR(tf.ExtinctionIntegral(0.25), 4.0 * 0.0625, 1e-15);
  EXPECT_NEAR(tf.ExtinctionIntegral(0.5), 1.0, 1e-15);
  EXPECT_NEAR(tf.ExtinctionIntegral(1.0), 1.0 + 0.5 * (4.0 + 1.0) * 0.5, 1e-15);
  EXPECT_NEAR(tf.ExtinctionIntegral(2.0), 2.25 + 1.0, 1e-15) << "constant 1 beyond the last node";
  EXPECT_NEAR(tf.ExtinctionIntegral(-1.0), 0.0, 0.0) << "tau = 0 below the first node";
  // K^tau(0.5) = int_0^0.5 8 s * s ds (red channel: c = s) = 8 / 3 * 0.125
  EXPECT_NEAR(tf.EmissionIntegral(0.5).x, 8.0 / 3.0 * 0.125, 1e-15);
  // [0.5, 1]: int (4 - 6 x)(0.5 + x) dx over x in [0, 0.5]
  const double upper = 4 * 0.5 * 0.5 + (4 - 3) * 0.125 - 2 * 0.125;
  EXPECT_NEAR(tf.EmissionIntegral(1.0).x - tf.EmissionIntegral(0.5).x, upper, 1e-15);
  // associated: K = int c~ ds
  const TransferFunction a = Ramp(ColorKind::Associated);
  EXPECT_NEAR(a.EmissionIntegral(1.0).x, 0.5, 1e-15);
  EXPECT_NEAR(a.EmissionIntegral(1.0).z, 0.125, 1e-15);
}

TEST(TransferFunction, AveragesAreStableForTinyIntervals)
{
  const TransferFunction tf = Ramp();
  // a == b: the value itself (the s_f = s_b limit of Eq. 2.10)
  EXPECT_DOUBLE_EQ(tf.AverageExtinction(0.3, 0.3), tf.Extinction(0.3));
  EXPECT_DOUBLE_EQ(tf.AverageEmission(0.3, 0.3).y, tf.Emission(0.3).y);
  // |a - b| = 1e-7: the mean of a linear function is its midpoint value, order does not matter
  const double a = 0.3, b = 0.3 + 1e-7;
  EXPECT_NEAR(tf.AverageExtinction(a, b), tf.Extinction(0.5 * (a + b)), 1e-13);
  EXPECT_DOUBLE_EQ(tf.AverageExtinction(a, b), tf.AverageExtinction(b, a));
  // across a breakpoint
  EXPECT_NEAR(
    tf.AverageExtinction(0.4, 0.6), 0.5 * (3.2 + 4.0) * 0.5 + 0.5 * (4.0 + 3.4) * 0.5, 1e-14);
  // the difference quotient of T agrees where it is well conditioned
  EXPECT_NEAR(tf.AverageExtinction(0.1, 0.9),
    (tf.ExtinctionIntegral(0.9) - tf.ExtinctionIntegral(0.1)) / 0.8, 1e-14);
}

TEST(TransferFunction, DenormalAndSingleNodeInputs)
{
  const double tiny = 4e-310; // denormal
  const TransferFunction tf =
    Make({ { 0.0, { tiny, 0, 1 } }, { tiny, { 1, 1, 1 } } }, { { tiny, tiny } });
  EXPECT_TRUE(std::isfinite(tf.Color(0.5 * tiny).x));
  EXPECT_EQ(tf.Extinction(0.0), tiny);
  EXPECT_TRUE(std::isfinite(tf.AverageExtinction(0.0, tiny)));
  EXPECT_TRUE(std::isfinite(tf.ExtinctionIntegral(1.0)));
  EXPECT_NEAR(tf.Color(0.5 * tiny).x, 0.5, 1e-3);
  const TransferFunction one = Make({ { 0.2, { 0.1, 0.2, 0.3 } } }, { { 0.7, 2.0 } });
  EXPECT_DOUBLE_EQ(one.Extinction(-5.0), 2.0);
  EXPECT_DOUBLE_EQ(one.Color(5.0).z, 0.3);
}

TEST(TransferFunction, ChangedScalarRange)
{
  const std::vector<ColorNode> c = { { 0.0, { 0, 0, 0 } }, { 1.0, { 1, 1, 1 } } };
  const std::vector<ExtinctionNode> e = { { 0.0, 0.0 }, { 0.25, 1.0 }, { 0.5, 2.0 }, { 0.75, 1.0 },
    { 1.0, 0.0 } };
  const TransferFunction a = Make(c, e);
  bool differ = true;
  double low = 0.0, high = 0.0;
  ChangedScalarRange(a, a, differ, low, high);
  EXPECT_FALSE(differ);

  std::vector<ExtinctionNode> e2 = e;
  e2[2].extinction = 3.0; // node at 0.5 changed: its neighbours 0.25 and 0.75 bound the change
  ChangedScalarRange(a, Make(c, e2), differ, low, high);
  EXPECT_TRUE(differ);
  EXPECT_EQ(low, 0.25);
  EXPECT_EQ(high, 0.75);

  std::vector<ExtinctionNode> e3 = e;
  e3.insert(e3.begin() + 3, { 0.6, 2.0 }); // a node added between 0.5 and 0.75
  ChangedScalarRange(a, Make(c, e3), differ, low, high);
  EXPECT_EQ(low, 0.5);
  EXPECT_EQ(high, 0.75);

  std::vector<ExtinctionNode> e4 = e;
  e4[0].extinction = 0.5; // the first node: everything below it changes too
  ChangedScalarRange(a, Make(c, e4), differ, low, high);
  EXPECT_EQ(low, -Inf);
  EXPECT_EQ(high, 0.25);

  // colour and extinction changes combine into their hull
  std::vector<ColorNode> c5 = c;
  c5.push_back({ 1.0, { 0, 1, 0 } });
  ChangedScalarRange(a, Make(c5, e2), differ, low, high);
  EXPECT_EQ(low, 0.25);
  EXPECT_EQ(high, Inf);

  ChangedScalarRange(a, Make(c, e, ColorKind::Associated), differ, low, high);
  EXPECT_TRUE(differ);
  EXPECT_EQ(low, -Inf);
}
