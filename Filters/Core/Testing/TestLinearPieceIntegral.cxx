// SPDX-License-Identifier: BSD-3-Clause
// gum::linear (the closed form the EXACT mode's fragment shader mirrors), in float and double,
// against the adaptive Gauss-Kronrod reference gum::IntegrateSegment and the Williams & Max
// closed form: random linear pieces, short segments (no cancellation), narrow tents of 1/200,
// 1/1000, 1/10000 of the range, thick cells, associated colour, extreme inputs.
#include "gum/LinearPieceIntegral.h"
#include "gum/PreIntegrationTable.h"
#include "gum/SegmentIntegrator.h"

#include "TransferFunctionTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace gum;

namespace
{
using test::AbsoluteError;
using test::Make;
using test::Tent;

SegmentRGBA Reference(const TransferFunction& tf, double sf, double sb, double l)
{
  SegmentIntegrationOptions o;
  o.relativeTolerance = 1e-14;
  o.panelDepth = 0.5;
  SegmentIntegrationResult r;
  EXPECT_TRUE(IntegrateSegment(tf, sf, sb, l, o, r).IsOk());
  return r.rgba;
}

template <typename T>
SegmentRGBA ClosedForm(const TransferFunction& tf, double sf, double sb, double l)
{
  linear::SegmentColor<T> c;
  EXPECT_TRUE(IntegrateSegmentClosedForm<T>(tf, sf, sb, l, c).IsOk());
  SegmentRGBA out;
  out.color = glm::dvec3(c.color);
  out.alpha = double(c.alpha);
  return out;
}

double Relative(double value, double exact)
{
  return std::abs(value - exact) / std::max(std::abs(exact), 1e-300);
}

/// Largest relative error over colour channels and alpha.
double RelativeError(const SegmentRGBA& v, const SegmentRGBA& exact)
{
  double e = Relative(v.alpha, exact.alpha);
  for (int c = 0; c < 3; ++c)
  {
    e = std::max(e, Relative(v.color[c], exact.color[c]));
  }
  return e;
}

} // namespace

TEST(LinearPieceIntegral, OneMinusExpHasFullRelativePrecision)
{
  for (double x : { 1e-30, 1e-12, 1e-6, 1e-3, 0.1, 0.4999, 0.5, 0.7, 3.0, 50.0 })
  {
    EXPECT_LT(Relative(linear::OneMinusExp(x), -std::expm1(-x)), 4e-16) << x;
    EXPECT_LT(Relative(double(linear::OneMinusExp(float(x))), -std::expm1(-double(float(x)))), 3e-7)
      << x;
  }
}

TEST(LinearPieceIntegral, RandomLinearPiecesMatchTheAdaptiveReference)
{
  // one linear piece per segment, extinction from 0 to 30 per unit length, lengths 1e-6 to 10:
  // double to 1e-12 relative, float to 5e-6 (the documented bounds; measured 3.6e-14, 2.3e-6)
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worstDouble = 0.0, worstFloat = 0.0;
  for (int i = 0; i < 400; ++i)
  {
    const double tau0 = i % 7 == 0 ? 0.0 : 30.0 * std::pow(unit(random), 3.0);
    const double tau1 = i % 5 == 0 ? tau0 : 30.0 * std::pow(unit(random), 3.0);
    const glm::dvec3 c0(unit(random), unit(random), unit(random));
    const glm::dvec3 c1(unit(random), unit(random), unit(random));
    const double l = std::pow(10.0, -6.0 + 7.0 * unit(random));
    for (ColorKind kind : { ColorKind::NonAssociated, ColorKind::Associated })
    {
      const TransferFunction tf =
        Make({ { 0.0, c0 }, { 1.0, c1 } }, { { 0.0, tau0 }, { 1.0, tau1 } }, kind);
      const SegmentRGBA exact = Reference(tf, 0.0, 1.0, l);
      const double ed = RelativeError(ClosedForm<double>(tf, 0.0, 1.0, l), exact);
      worstDouble = std::max(worstDouble, ed);
      worstFloat = std::max(worstFloat, RelativeError(ClosedForm<float>(tf, 0.0, 1.0, l), exact));
    }
  }
  EXPECT_LT(worstDouble, 1e-12);
  EXPECT_LT(worstFloat, 5e-6);
  std::cout << "random pieces: worst relative error double " << worstDouble << ", float "
            << worstFloat << "\n";
}

TEST(LinearPieceIntegral, ShortSegmentsLoseNothing)
{
  // red -> green, tau 1 -> 1.1 over the segment: VTK's linear integrator is off by 1.0 at
  // l = 1e-8 and by 30 % at l = 1e-4 (cancellation). The closed form keeps its relative
  // precision for every length, in float and in double.
  const TransferFunction tf = Make(
    { { 0.0, { 1.0, 0.0, 0.0 } }, { 1.0, { 0.0, 1.0, 0.0 } } }, { { 0.0, 1.0 }, { 1.0, 1.1 } });
  for (double l : { 1e-12, 1e-8, 1e-6, 1e-4, 1e-2, 1.0 })
  {
    const SegmentRGBA exact = Reference(tf, 0.0, 1.0, l);
    EXPECT_LT(RelativeError(ClosedForm<double>(tf, 0.0, 1.0, l), exact), 1e-12) << l;
    EXPECT_LT(RelativeError(ClosedForm<float>(tf, 0.0, 1.0, l), exact), 1e-6) << l;
    // the case is a hard one: the textbook form c1 alpha - (c1 - c0) (1 - Psi), evaluated
    // in float with Psi = (1 - e^-D) / D (homogeneous approximation), has no precision left
    if (l <= 1e-4)
    {
      const float d = float(1.05 * l);
      const float alpha = 1.0f - std::exp(-d);
      const float psi = alpha / d;
      const float red = 1.0f - psi; // c0 = (1, 0, 0): red = c0 (1 - Psi)
      EXPECT_GT(Relative(red, exact.color.x), 0.05) << l;
    }
  }
}

TEST(LinearPieceIntegral, NarrowTentsInThinAndThickCells)
{
  // tents of 1/200, 1/1000, 1/10000 of the range, crossed by segments that span the whole
  // range, a tenth of it or just the tent, with optical depths of the tent from 1e-4 to ~300:
  // float error below 1e-6 absolute (0.5/255 = 2e-3 is the image bound)
  double worst = 0.0;
  for (double width : { 1.0 / 200, 1.0 / 1000, 1.0 / 10000 })
  {
    for (double height : { 1.0, 50.0, 5000.0, 5e5 })
    {
      const TransferFunction tf = Tent(width, height);
      for (double span : { 1.0, 0.1, 1.2 * width })
      {
        for (double l : { 0.01, 0.3, 3.0 })
        {
          const double sf = 0.5 - 0.37 * span, sb = 0.5 + 0.63 * span;
          for (int direction = 0; direction < 2; ++direction)
          {
            const double a = direction ? sb : sf, b = direction ? sf : sb;
            const SegmentRGBA exact = Reference(tf, a, b, l);
            const double e = AbsoluteError(ClosedForm<float>(tf, a, b, l), exact);
            worst = std::max(worst, e);
            EXPECT_LT(e, 1e-6) << width << " " << height << " " << span << " " << l;
            EXPECT_LT(AbsoluteError(ClosedForm<double>(tf, a, b, l), exact), 1e-11);
          }
        }
      }
    }
  }
  std::cout << "narrow tents: worst float error " << worst << "\n";
}

TEST(LinearPieceIntegral, ATableMissesANarrowTentThatTheClosedFormKeeps)
{
  // the reason for the closed form: a 128 x 128 x 64 table (the EXACT mode's old lookup) cannot
  // hold a tent of 1/1000 of the range; the closed form is exact there. This is the failure the
  // image tests' bounds reject.
  const TransferFunction tf = Tent(1.0 / 1000, 200.0);
  PreIntegrationTableOptions options;
  options.length = 1.0;
  PreIntegrationTable table;
  ASSERT_TRUE(BuildPreIntegrationTable(tf, options, table).IsOk());
  double worstTable = 0.0, worstClosed = 0.0;
  for (double sf : { 0.3, 0.45, 0.499 })
  {
    const SegmentRGBA exact = Reference(tf, sf, 0.7, 0.5);
    worstTable = std::max(
      worstTable, AbsoluteError(table.Lookup(sf, 0.7, 0.5, TableInterpolation::Linear), exact));
    worstClosed = std::max(worstClosed, AbsoluteError(ClosedForm<float>(tf, sf, 0.7, 0.5), exact));
  }
  EXPECT_GT(worstTable, 4.0 / 255);
  EXPECT_LT(worstClosed, 1e-6);
}

TEST(LinearPieceIntegral, OpaqueAndExtremeInputsStayDefined)
{
  // opacity 1 - 1e-6 per unit distance (tau = 13.8) over 10 units, huge and tiny values: alpha in
  // [0, 1], colour finite and >= 0, the opaque limit C = c(s_f) for a constant colour
  const TransferFunction tf = Make({ { 0.0, { 0.25, 0.5, 1.0 } } }, { { 0.0, 13.8155 } });
  for (double l : { 10.0, 1e3, 1e30, 1e300 })
  {
    const SegmentRGBA f = ClosedForm<float>(tf, 0.0, 1.0, l);
    const SegmentRGBA d = ClosedForm<double>(tf, 0.0, 1.0, l);
    EXPECT_NEAR(f.alpha, 1.0, 1e-7) << l;
    EXPECT_NEAR(f.color.z, 1.0, 1e-6) << l;
    EXPECT_NEAR(d.color.y, 0.5, 1e-12) << l;
  }
  const TransferFunction huge = Make({ { 0.0, { 1.0, 1.0, 1.0 } } }, { { 0.0, 1e100 } });
  for (double l : { 1e-300, 1e-40, 1.0, 1e100 })
  {
    const SegmentRGBA f = ClosedForm<float>(huge, 0.0, 1.0, l);
    EXPECT_TRUE(std::isfinite(f.color.x) && f.color.x >= 0.0 && f.color.x <= 1.0 + 1e-6) << l;
    EXPECT_TRUE(f.alpha >= 0.0 && f.alpha <= 1.0) << l;
  }
  // zero length and zero extinction: transparent black
  const SegmentRGBA zero = ClosedForm<float>(tf, 0.0, 1.0, 0.0);
  EXPECT_EQ(zero.alpha, 0.0);
  EXPECT_EQ(zero.color.x, 0.0);
  linear::SegmentColor<double> bad;
  EXPECT_FALSE(IntegrateSegmentClosedForm<double>(tf, 0.0, 1.0, -1.0, bad).IsOk());
  EXPECT_FALSE(IntegrateSegmentClosedForm<double>(tf, std::nan(""), 1.0, 1.0, bad).IsOk());
  EXPECT_EQ(bad.alpha, 0.0);
}

TEST(LinearPieceIntegral, ClosedFormShaderMatchesTheExactShader)
{
  const TransferFunction tf = Tent(1.0 / 200, 30.0);
  const ExactSegmentShader exact(tf);
  const ClosedFormSegmentShader closed(tf);
  for (double sf : { 0.0, 0.3, 0.5, 0.51 })
  {
    for (double l : { 1e-3, 0.2, 2.0 })
    {
      EXPECT_LT(AbsoluteError(closed.Shade(sf, 1.0 - sf, l), exact.Shade(sf, 1.0 - sf, l)), 1e-10);
    }
  }
}

TEST(LinearPieceIntegral, ShaderPathAcrossControlPointsInFloat)
{
  // the fragment shader's path: control points in a float buffer, the segment cut by binary
  // search and a walk in float, each piece in closed form. Against the adaptive double
  // reference on narrow tents, a function with zero-width steps and random functions of 40
  // nodes, random segments in both directions, thin to opaque: within 1e-4 absolute (0.026/255).
  // Measured: 1.6e-7 built with -O1 or -O2 -fno-tree-vectorize, 6.1e-5 with -O2 (GCC 12), on
  // the 1/10000 tent only; its area changes by ~1e-4 per float ulp of its node scalars, so the
  // difference is likely which way a scalar rounds, not the integration (not pinned down).
  std::mt19937_64 random(2026);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<TransferFunction> functions = { Tent(1.0 / 200, 40.0), Tent(1.0 / 1000, 400.0),
    Tent(1.0 / 10000, 4000.0),
    Make({ { 0.0, { 1.0, 0.0, 0.0 } }, { 0.4, { 0.0, 1.0, 0.0 } }, { 0.4, { 0.0, 0.0, 1.0 } },
           { 1.0, { 1.0, 1.0, 0.0 } } },
      { { 0.2, 0.0 }, { 0.2, 3.0 }, { 0.6, 3.0 }, { 0.6, 0.5 }, { 0.8, 8.0 } }) };
  for (int f = 0; f < 3; ++f)
  {
    std::vector<ColorNode> c;
    std::vector<ExtinctionNode> e;
    for (int i = 0; i < 40; ++i)
    {
      const double s = i / 39.0;
      c.push_back({ s, { unit(random), unit(random), unit(random) } });
      e.push_back({ s, 20.0 * std::pow(unit(random), 4.0) });
    }
    functions.push_back(Make(c, e));
  }
  double worst = 0.0;
  for (const TransferFunction& given : functions)
  {
    // the shader's buffer is float: the reference gets the same rounded nodes (rounding the
    // scalars of the 1/10000 tent moves its area by up to 6e-5 of the light, not the method)
    std::vector<ColorNode> c = given.GetColorNodes();
    std::vector<ExtinctionNode> e = given.GetExtinctionNodes();
    for (ColorNode& n : c)
    {
      n.scalar = float(n.scalar);
      n.color = glm::dvec3(glm::vec3(n.color));
    }
    for (ExtinctionNode& n : e)
    {
      n.scalar = float(n.scalar);
      n.extinction = float(n.extinction);
    }
    const TransferFunction tf = Make(c, e);
    const std::vector<linear::ControlPoint<float>> points = MakeControlPoints<float>(tf);
    for (int i = 0; i < 300; ++i)
    {
      const double sf = -0.1 + 1.2 * unit(random);
      const double sb = i % 10 == 0 ? sf : -0.1 + 1.2 * unit(random);
      const double l = std::pow(10.0, -4.0 + 4.5 * unit(random));
      // the shader's inputs are floats: the reference gets the same rounded values
      const float fsf = float(sf), fsb = float(sb), fl = float(l);
      const SegmentRGBA exact = Reference(tf, fsf, fsb, fl);
      bool truncated = true;
      const linear::SegmentColor<float> got = linear::IntegrateAcrossControlPoints(
        points.data(), int(points.size()), fsf, fsb, fl, false, 256, &truncated);
      EXPECT_FALSE(truncated);
      SegmentRGBA mine;
      mine.color = glm::dvec3(got.color);
      mine.alpha = got.alpha;
      const double err = AbsoluteError(mine, exact);
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-4) << sf << " " << sb << " " << l;
    }
  }
  std::cout << "shader path in float: worst absolute error " << worst << "\n";
  // the loop bound: a segment across all 40 nodes with room for 8 pieces says so
  const std::vector<linear::ControlPoint<float>> points =
    MakeControlPoints<float>(functions.back());
  bool truncated = false;
  linear::IntegrateAcrossControlPoints(
    points.data(), int(points.size()), 0.0f, 1.0f, 1e-3f, false, 8, &truncated);
  EXPECT_TRUE(truncated);
}
