// SPDX-License-Identifier: BSD-3-Clause
// The pre-integration table's axes placed where the transfer function changes
// (ScalarAxis::TransferFunction, LengthAxis::OpticalDepth): every breakpoint a node, entries
// integrated in s as before, narrow tents (1/200, 1/1000 of the range) and opaque cells within a
// stated bound with the new axes and outside it with the uniform ones, the error estimate, local
// updates, bad options.
#include "gum/LinearPieceIntegral.h"
#include "gum/PreIntegrationTable.h"
#include "gum/SegmentIntegrator.h"

#include "TransferFunctionTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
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
  o.relativeTolerance = 1e-12;
  o.panelDepth = 0.5;
  SegmentIntegrationResult r;
  EXPECT_TRUE(IntegrateSegment(tf, sf, sb, l, o, r).IsOk());
  return r.rgba;
}

/// The closed form across the control points in double (relative error < 1e-9; cheaper than
/// the adaptive reference, which it is checked against in TestLinearPieceIntegral).
SegmentRGBA Exact(const TransferFunction& tf, double sf, double sb, double l)
{
  linear::SegmentColor<double> c;
  EXPECT_TRUE(IntegrateSegmentClosedForm<double>(tf, sf, sb, l, c).IsOk());
  SegmentRGBA out;
  out.color = c.color;
  out.alpha = c.alpha;
  return out;
}

PreIntegrationTableOptions Options(bool adapted, PreIntegrationMethod method, double length)
{
  PreIntegrationTableOptions o;
  o.method = method;
  o.length = length;
  o.scalarAxis = adapted ? ScalarAxis::TransferFunction : ScalarAxis::Uniform;
  const bool lengths =
    method == PreIntegrationMethod::Exact3D || method == PreIntegrationMethod::LinearLength2D;
  o.lengthAxis = adapted && lengths ? LengthAxis::OpticalDepth : LengthAxis::Uniform;
  return o;
}

/**
 * Largest lookup error against the adaptive reference over segments that matter for a tent at
 * 0.5 of width w: random ones over the whole range, ones that start or end inside the tent or
 * just beside it, and ones that cross it, lengths up to lMax.
 */
double WorstError(const PreIntegrationTable& table, const TransferFunction& tf, double w,
  double lMax, int samples, unsigned seed, double* rms = nullptr)
{
  double sum = 0.0;
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < samples; ++i)
  {
    const auto scalar = [&]() {
      switch (i % 3)
      {
        case 0:
          return unit(random);
        case 1:
          return 0.5 + 1.5 * w * (unit(random) - 0.5); // in or beside the tent
        default:
          return unit(random) < 0.5 ? 0.5 * unit(random) : 1.0 - 0.5 * unit(random);
      }
    };
    const double sf = scalar(), sb = i % 2 ? scalar() : unit(random);
    const double l =
      table.GetMethod() == PreIntegrationMethod::Exact2D ? lMax : lMax * unit(random);
    const double e =
      AbsoluteError(table.Lookup(sf, sb, l, TableInterpolation::Linear), Exact(tf, sf, sb, l));
    worst = std::max(worst, e);
    sum += e * e;
  }
  if (rms)
  {
    *rms = std::sqrt(sum / samples);
  }
  return worst;
}
} // namespace

TEST(PreIntegrationTableAxes, EveryBreakpointIsANode)
{
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<TransferFunction> functions = { Tent(1.0 / 200, 30.0), Tent(1.0 / 1000, 300.0) };
  for (int f = 0; f < 3; ++f)
  {
    // 40 random nodes, some outside the table's range, a zero-width step
    std::vector<ColorNode> c;
    std::vector<ExtinctionNode> e;
    for (int i = 0; i < 40; ++i)
    {
      e.push_back({ -0.2 + 1.4 * unit(random), 10.0 * unit(random) });
      c.push_back({ -0.2 + 1.4 * unit(random), { unit(random), unit(random), unit(random) } });
    }
    e.push_back({ e[3].scalar, 0.0 });
    std::sort(e.begin(), e.end(), [](auto& a, auto& b) { return a.scalar < b.scalar; });
    std::sort(c.begin(), c.end(), [](auto& a, auto& b) { return a.scalar < b.scalar; });
    functions.push_back(Make(c, e));
  }
  for (const TransferFunction& tf : functions)
  {
    for (int n : { 64, 128, 257 })
    {
      PreIntegrationTableOptions o = Options(true, PreIntegrationMethod::Exact2D, 1.0);
      o.scalarResolution = n;
      PreIntegrationTable table;
      ASSERT_TRUE(BuildPreIntegrationTable(tf, o, table).IsOk());
      const std::vector<double>& nodes = table.ScalarNodes();
      ASSERT_EQ(int(nodes.size()), n);
      EXPECT_EQ(nodes.front(), 0.0);
      EXPECT_EQ(nodes.back(), 1.0);
      EXPECT_TRUE(table.HoldsAllBreakpoints());
      for (int i = 1; i < n; ++i)
      {
        EXPECT_LT(nodes[i - 1], nodes[i]);
      }
      for (double p : tf.Breakpoints())
      {
        if (p > 0.0 && p < 1.0)
        {
          EXPECT_TRUE(std::binary_search(nodes.begin(), nodes.end(), p)) << p;
          // the remapping puts a breakpoint exactly on its node
          const double u = table.ScalarCoordinate(p);
          EXPECT_EQ(u, std::round(u));
        }
      }
      // the knots describe m completely: linear between consecutive knots
      const std::vector<int> knots = table.ScalarAxisKnots();
      for (std::size_t k = 0; k + 1 < knots.size(); ++k)
      {
        const double s0 = nodes[knots[k]], s1 = nodes[knots[k + 1]];
        for (double r : { 0.13, 0.5, 0.91 })
        {
          const double s = s0 + r * (s1 - s0);
          EXPECT_NEAR(table.ScalarCoordinate(s), knots[k] + r * (knots[k + 1] - knots[k]), 1e-9);
        }
      }
    }
  }
  // the narrow tent gets a large share of the nodes (variation), the flat stretches their
  // share by width
  PreIntegrationTable table;
  ASSERT_TRUE(BuildPreIntegrationTable(
    Tent(1.0 / 1000, 300.0), Options(true, PreIntegrationMethod::Exact2D, 1.0), table)
                .IsOk());
  const std::vector<double>& nodes = table.ScalarNodes();
  const auto inside =
    std::count_if(nodes.begin(), nodes.end(), [](double s) { return std::abs(s - 0.5) <= 0.0005; });
  EXPECT_GE(inside, 12);
  EXPECT_LE(inside, 60);
  std::cout << "1/1000 tent: " << inside << " of 128 nodes on the tent\n";
  // more breakpoints than cells: no longer every breakpoint, still increasing nodes
  PreIntegrationTableOptions o = Options(true, PreIntegrationMethod::Exact2D, 1.0);
  o.scalarResolution = 16;
  ASSERT_TRUE(BuildPreIntegrationTable(functions[2], o, table).IsOk());
  EXPECT_FALSE(table.HoldsAllBreakpoints());
  for (int i = 1; i < 16; ++i)
  {
    EXPECT_LT(table.ScalarNodes()[i - 1], table.ScalarNodes()[i]);
  }
}

TEST(PreIntegrationTableAxes, EntriesAreIntegratedInTheScalarAsBefore)
{
  // the remapping changes where the nodes are, not what an entry is: entry (i, j, k) is the
  // segment ScalarAt(i) -> ScalarAt(j) of length LengthAt(i, j, k), and its alpha channel (optical
  // axis) the mean extinction
  const TransferFunction tf = Tent(1.0 / 200, 40.0);
  PreIntegrationTableOptions o = Options(true, PreIntegrationMethod::Exact3D, 0.8);
  o.scalarResolution = 32;
  o.lengthResolution = 9;
  PreIntegrationTable table;
  ASSERT_TRUE(BuildPreIntegrationTable(tf, o, table).IsOk());
  double worst = 0.0, worstTau = 0.0;
  for (int i = 0; i < 32; i += 3)
  {
    for (int j = 0; j < 32; j += 2)
    {
      for (int k = 0; k < 9; ++k)
      {
        const double l = table.LengthAt(i, j, k);
        EXPECT_GE(l, k ? table.LengthAt(i, j, k - 1) : 0.0);
        const SegmentRGBA exact = Reference(tf, table.ScalarAt(i), table.ScalarAt(j), l);
        const float* e = table.Entry(i, j, k);
        for (int c = 0; c < 3; ++c)
        {
          worst = std::max(worst, std::abs(double(e[c]) - exact.color[c]));
        }
        const double tau = tf.AverageExtinction(table.ScalarAt(i), table.ScalarAt(j));
        worstTau = std::max(worstTau, std::abs(double(e[3]) - tau) / std::max(tau, 1e-30));
        // at the node the lookup is the entry, alpha the exact 1 - exp(-tau_bar l)
        const SegmentRGBA got =
          table.Lookup(table.ScalarAt(i), table.ScalarAt(j), l, TableInterpolation::Linear);
        EXPECT_LT(AbsoluteError(got, exact), 2e-6) << i << " " << j << " " << k;
      }
    }
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worstTau, 1e-6);
  EXPECT_EQ(table.LengthAt(3, 20, 8), 0.8);
}

TEST(PreIntegrationTableAxes, NarrowTentsHoldTheBoundOnlyWithTheNewAxes)
{
  // the mapper's default size (128 x 128 x 64, 2D: 128 x 128) on tents of 1/200 and 1/1000 of the range, from
  // thin (optical depth of the tent ~0.02 at the longest length) to opaque (~50), lengths up to
  // 1, a third of the scalars in or beside the tent: the RMS error bound of 12/255 holds with
  // the axes placed on the function and fails with uniform axes (measured, project build, RMS
  // new / uniform: 0.5-10.5 / 42-72); the largest error is the fan at a breakpoint on the
  // diagonal (see PreIntegrationTable.h) and is only reported
  const double bound = 12.0 / 255;
  for (double width : { 1.0 / 200, 1.0 / 1000 })
  {
    for (double depth : { 0.02, 2.0, 50.0 })
    {
      // the tent's optical depth across its width at l = 1 for a segment spanning the range
      const TransferFunction tf = Tent(width, 2.0 * depth / width);
      for (PreIntegrationMethod method :
        { PreIntegrationMethod::Exact3D, PreIntegrationMethod::Exact2D })
      {
        PreIntegrationTable adapted, uniform;
        ASSERT_TRUE(BuildPreIntegrationTable(tf, Options(true, method, 1.0), adapted).IsOk());
        ASSERT_TRUE(BuildPreIntegrationTable(tf, Options(false, method, 1.0), uniform).IsOk());
        double rNew = 0.0, rOld = 0.0;
        const double eNew = WorstError(adapted, tf, width, 1.0, 600, 3, &rNew);
        const double eOld = WorstError(uniform, tf, width, 1.0, 600, 3, &rOld);
        std::cout << "tent 1/" << std::lround(1.0 / width) << " depth " << depth
                  << (method == PreIntegrationMethod::Exact3D ? " 3D" : " 2D") << ": RMS new "
                  << rNew * 255 << "/255, uniform " << rOld * 255 << "/255; max new " << eNew * 255
                  << ", uniform " << eOld * 255 << "\n";
        EXPECT_LT(rNew, bound) << width << " " << depth;
        EXPECT_GT(rOld, bound) << width << " " << depth;
      }
    }
  }
}

TEST(PreIntegrationTableAxes, OpaqueCellsHoldTheBoundOnlyWithTheOpticalLengthAxis)
{
  // a smooth function, extinction 0 -> 300 per unit length across the range, colour varying:
  // cells of length up to 1 are optically thick except near s = 0. Trilinear interpolation of
  // alpha along uniform lengths cannot follow 1 - exp(-tau l) inside the first slice; the
  // optical axis is exact in alpha and even in colour.
  const TransferFunction tf = Make(
    { { 0.0, { 1.0, 0.0, 0.0 } }, { 1.0, { 0.0, 1.0, 0.5 } } }, { { 0.0, 0.0 }, { 1.0, 300.0 } });
  // 64 x 64 x 32 keeps the test fast (the opaque entries are integrated slice by slice)
  PreIntegrationTable adapted, uniform, scalarOnly;
  PreIntegrationTableOptions o = Options(true, PreIntegrationMethod::Exact3D, 1.0);
  o.scalarResolution = 64;
  o.lengthResolution = 32;
  ASSERT_TRUE(BuildPreIntegrationTable(tf, o, adapted).IsOk());
  PreIntegrationTableOptions u = Options(false, PreIntegrationMethod::Exact3D, 1.0);
  u.scalarResolution = 64;
  u.lengthResolution = 32;
  ASSERT_TRUE(BuildPreIntegrationTable(tf, u, uniform).IsOk());
  o.lengthAxis = LengthAxis::Uniform;
  ASSERT_TRUE(BuildPreIntegrationTable(tf, o, scalarOnly).IsOk());
  const double eNew = WorstError(adapted, tf, 0.5, 1.0, 600, 7);
  const double eOld = WorstError(uniform, tf, 0.5, 1.0, 600, 7);
  const double eScalar = WorstError(scalarOnly, tf, 0.5, 1.0, 600, 7);
  std::cout << "opaque ramp: worst error optical axis " << eNew * 255 << "/255, uniform "
            << eOld * 255 << "/255, non-uniform scalars with uniform lengths " << eScalar * 255
            << "/255\n";
  // measured (largest error over the samples): optical axis 2.2/255, uniform 131/255, node
  // placement alone 131/255
  EXPECT_LT(eNew, 4.0 / 255);
  EXPECT_GT(eOld, 4.0 / 255);
  EXPECT_GT(eScalar, 4.0 / 255);
  // alpha is 1 - exp(-tau_bar l) whatever the length, beyond the table's too
  for (double l : { 1e-6, 0.01, 0.5, 1.0, 3.0 })
  {
    const SegmentRGBA got = adapted.Lookup(0.25, 0.75, l, TableInterpolation::Linear);
    EXPECT_NEAR(got.alpha, -std::expm1(-tf.AverageExtinction(0.25, 0.75) * l), 1e-6) << l;
  }
}

TEST(PreIntegrationTableAxes, LinearLength2DOnTheOpticalAxis)
{
  // Eq. 3.2 scales the l_bar entry linearly in l and clamps, which is wrong for a cell much
  // thicker than l_bar when the cell is not opaque at l_bar already; the optical form scales by
  // alpha(l) / alpha(l_bar): the same for thin cells, exact in alpha, exact at l_bar
  const TransferFunction tf = Make(
    { { 0.0, { 1.0, 1.0, 1.0 } }, { 1.0, { 1.0, 1.0, 1.0 } } }, { { 0.0, 0.0 }, { 1.0, 6.0 } });
  PreIntegrationTableOptions o = Options(true, PreIntegrationMethod::LinearLength2D, 0.1);
  PreIntegrationTable table, eq32;
  ASSERT_TRUE(BuildPreIntegrationTable(tf, o, table).IsOk());
  ASSERT_TRUE(
    BuildPreIntegrationTable(tf, Options(false, PreIntegrationMethod::LinearLength2D, 0.1), eq32)
      .IsOk());
  double worstNew = 0.0, worstOld = 0.0;
  for (double l : { 0.001, 0.05, 0.1, 0.4, 1.5 })
  {
    for (double sf : { 0.1, 0.5, 0.9 })
    {
      const SegmentRGBA exact = Reference(tf, sf, 1.0 - sf, l);
      // white: C~ = alpha, the colour of a constant colour is exact too
      worstNew = std::max(
        worstNew, AbsoluteError(table.Lookup(sf, 1.0 - sf, l, TableInterpolation::Linear), exact));
      worstOld = std::max(
        worstOld, AbsoluteError(eq32.Lookup(sf, 1.0 - sf, l, TableInterpolation::Linear), exact));
    }
  }
  std::cout << "2D table, white: worst error optical " << worstNew * 255 << "/255, Eq. 3.2 "
            << worstOld * 255 << "/255\n";
  EXPECT_LT(worstNew, 0.05 / 255);
  EXPECT_GT(worstOld, 1.0 / 255);
}

TEST(PreIntegrationTableAxes, ErrorEstimateIsReported)
{
  const TransferFunction tf = Tent(1.0 / 200, 400.0);
  PreIntegrationTableOptions o = Options(true, PreIntegrationMethod::Exact3D, 1.0);
  o.errorSamples = 3000;
  PreIntegrationTable adapted, uniform;
  ASSERT_TRUE(BuildPreIntegrationTable(tf, o, adapted).IsOk());
  PreIntegrationTableOptions u = Options(false, PreIntegrationMethod::Exact3D, 1.0);
  u.errorSamples = 3000;
  ASSERT_TRUE(BuildPreIntegrationTable(tf, u, uniform).IsOk());
  const TableErrorEstimate& a = adapted.GetErrorEstimate();
  const TableErrorEstimate& b = uniform.GetErrorEstimate();
  std::cout << "estimate, 1/200 tent: new max " << a.maximum * 255 << "/255 rms " << a.rms * 255
            << "/255; uniform max " << b.maximum * 255 << "/255 rms " << b.rms * 255 << "/255\n";
  EXPECT_EQ(a.samples, 3000);
  EXPECT_GT(a.maximum, 0.0);
  EXPECT_LE(a.rms, a.maximum);
  // measured: RMS 0.72/255 (uniform 47/255), largest 31/255 (uniform 175/255)
  EXPECT_LT(a.rms, 2.0 / 255);
  EXPECT_GT(b.rms, 20.0 / 255);
  EXPECT_LT(a.maximum, b.maximum);
  // the worst sample is what it says: recomputing it gives the reported error
  const SegmentRGBA got =
    uniform.Lookup(b.worstFront, b.worstBack, b.worstLength, TableInterpolation::Linear);
  EXPECT_NEAR(
    AbsoluteError(got, Reference(tf, b.worstFront, b.worstBack, b.worstLength)), b.maximum, 1e-6);
  // no samples requested: no estimate
  PreIntegrationTable none;
  ASSERT_TRUE(
    BuildPreIntegrationTable(tf, Options(true, PreIntegrationMethod::Exact3D, 1.0), none).IsOk());
  EXPECT_EQ(none.GetErrorEstimate().samples, 0);
  TableErrorEstimate e;
  EXPECT_FALSE(EstimateTableError(none, tf, -1, 1.0, 1, e).IsOk());
  EXPECT_FALSE(EstimateTableError(PreIntegrationTable(), tf, 10, 1.0, 1, e).IsOk());
}

TEST(PreIntegrationTableAxes, LocalUpdateEqualsRebuild)
{
  // an edit that keeps the nodes updates locally, one that moves them rebuilds; both equal a
  // rebuild bit for bit
  const TransferFunction before = Tent(1.0 / 200, 40.0);
  for (double share : { 1.0, 0.5 })
  {
    PreIntegrationTableOptions o = Options(true, PreIntegrationMethod::Exact3D, 1.0);
    o.scalarResolution = 48;
    o.lengthResolution = 8;
    o.uniformShare = share;
    for (int edit = 0; edit < 2; ++edit)
    {
      const TransferFunction after = edit == 0
        ? Make({ { 0.0, { 0.0, 0.2, 1.0 } }, { 1.0, { 1.0, 0.3, 0.0 } } },
            { { 0.0, 0.0 }, { 0.4975, 0.0 }, { 0.5, 80.0 }, { 0.5025, 0.0 }, { 1.0, 0.0 } })
        : Tent(1.0 / 100, 40.0);
      PreIntegrationTable table, rebuilt;
      ASSERT_TRUE(BuildPreIntegrationTable(before, o, table).IsOk());
      TableUpdateReport report;
      ASSERT_TRUE(UpdatePreIntegrationTable(after, table, nullptr, &report).IsOk());
      ASSERT_TRUE(BuildPreIntegrationTable(after, o, rebuilt).IsOk());
      EXPECT_EQ(table.GetData(), rebuilt.GetData()) << share << " " << edit;
      EXPECT_EQ(table.ScalarNodes(), rebuilt.ScalarNodes());
      // a value edit that keeps the normalised variation (the tent twice as high) keeps the
      // nodes and is local; moving the breakpoints rebuilds
      EXPECT_EQ(report.full, edit == 1) << share << " " << edit;
    }
  }
}

TEST(PreIntegrationTableAxes, BadOptionsAreErrors)
{
  const TransferFunction tf = Tent(1.0 / 200, 40.0);
  PreIntegrationTable table;
  PreIntegrationTableOptions o = Options(true, PreIntegrationMethod::IntegralFunctions, 1.0);
  o.lengthAxis = LengthAxis::OpticalDepth;
  EXPECT_FALSE(BuildPreIntegrationTable(tf, o, table).IsOk()); // optical axis: 3D / 2D only
  EXPECT_TRUE(table.IsEmpty());
  o = Options(true, PreIntegrationMethod::Exact3D, 1.0);
  o.uniformShare = 1.5;
  EXPECT_FALSE(BuildPreIntegrationTable(tf, o, table).IsOk());
  o.uniformShare = std::nan("");
  EXPECT_FALSE(BuildPreIntegrationTable(tf, o, table).IsOk());
  o.uniformShare = 0.0; // allowed: nodes by variation alone (flat stretches keep one cell)
  EXPECT_TRUE(BuildPreIntegrationTable(tf, o, table).IsOk());
  o.errorSamples = -3;
  EXPECT_FALSE(BuildPreIntegrationTable(tf, o, table).IsOk());
  o.errorSamples = 10;
  o.errorLength = -1.0;
  EXPECT_FALSE(BuildPreIntegrationTable(tf, o, table).IsOk());
  // a scalar axis on the function with every method, sizes 1 and 2 included
  for (int n : { 1, 2, 3 })
  {
    PreIntegrationTableOptions s;
    s.scalarAxis = ScalarAxis::TransferFunction;
    s.scalarResolution = n;
    s.lengthResolution = 2;
    EXPECT_TRUE(BuildPreIntegrationTable(tf, s, table).IsOk()) << n;
    EXPECT_EQ(int(table.ScalarNodes().size()), n);
    const SegmentRGBA v = table.Lookup(0.2, 0.8, 0.5, TableInterpolation::Linear);
    EXPECT_TRUE(std::isfinite(v.alpha) && v.alpha >= 0.0 && v.alpha <= 1.0);
  }
}
