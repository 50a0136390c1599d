// SPDX-License-Identifier: BSD-3-Clause
// gum pre-integration tables against the exact integrator: the 128^3 table within 1/255 for a
// smooth transfer function and its stated error for a delta-like peak, every method's defining
// formula (Eqs. 2.10-2.12, 3.1, 3.2 corrected), isosurface ordering and two-sided colours,
// iso-stopped integration, local update == rebuild, sizes 1 and 2, bad input, abort.
#include "gum/PreIntegrationTable.h"

#include "TestMeshes.h"
#include "TransferFunctionTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

using namespace gum;

namespace
{
using test::Inf;
using test::Make;
using test::NaN;

/// A smooth transfer function on [0, 1]: 33 extinction nodes of 2 + 2 sin(3 pi s)^2 (max 4),
/// colour through five hues.
TransferFunction Smooth()
{
  std::vector<ExtinctionNode> e;
  for (int i = 0; i <= 32; ++i)
  {
    const double s = i / 32.0;
    const double w = std::sin(3.0 * 3.14159265358979 * s);
    e.push_back({ s, 2.0 + 2.0 * w * w });
  }
  return Make({ { 0.0, { 0.1, 0.1, 0.9 } }, { 0.25, { 0.1, 0.8, 0.8 } }, { 0.5, { 0.2, 0.9, 0.2 } },
                { 0.75, { 0.9, 0.8, 0.1 } }, { 1.0, { 0.9, 0.1, 0.1 } } },
    e);
}

/// A delta-like peak: extinction 0 except a triangle of half-width 1/1024 (width 1/512 of the
/// range) around 0.5 reaching 200 per unit length; white.
TransferFunction Peak()
{
  return Make({ { 0.0, { 1, 1, 1 } } },
    { { 0.0, 0.0 }, { 0.5 - 1.0 / 1024, 0.0 }, { 0.5, 200.0 }, { 0.5 + 1.0 / 1024, 0.0 } });
}

SegmentRGBA Exact(const TransferFunction& tf, double sf, double sb, double l)
{
  SegmentIntegrationResult r;
  EXPECT_TRUE(IntegrateSegment(tf, sf, sb, l, SegmentIntegrationOptions(), r).IsOk());
  return r.rgba;
}

double MaxDifference(const SegmentRGBA& a, const SegmentRGBA& b)
{
  return std::max({ std::abs(a.color.x - b.color.x), std::abs(a.color.y - b.color.y),
    std::abs(a.color.z - b.color.z), std::abs(a.alpha - b.alpha) });
}

/// Largest |table - exact| (any channel) over `count` random segments, l in [minLength,
/// maxLength].
double MaxTableError(const PreIntegrationTable& table, const TransferFunction& tf, double minLength,
  double maxLength, int count, TableInterpolation interpolation = TableInterpolation::Linear,
  unsigned seed = 7)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> s(
    table.GetOptions().scalarMin, table.GetOptions().scalarMax);
  std::uniform_real_distribution<double> l(minLength, maxLength);
  double worst = 0.0;
  for (int i = 0; i < count; ++i)
  {
    const double sf = s(rng), sb = s(rng), length = l(rng);
    worst = std::max(
      worst, MaxDifference(table.Lookup(sf, sb, length, interpolation), Exact(tf, sf, sb, length)));
  }
  return worst;
}

PreIntegrationTableOptions Options(PreIntegrationMethod method, int n, int nl, double length)
{
  PreIntegrationTableOptions o;
  o.method = method;
  o.scalarResolution = n;
  o.lengthResolution = nl;
  o.length = length;
  return o;
}

PreIntegrationTable Build(const TransferFunction& tf, const PreIntegrationTableOptions& o)
{
  PreIntegrationTable t;
  const Status s = BuildPreIntegrationTable(tf, o, t);
  EXPECT_TRUE(s.IsOk()) << s.message;
  return t;
}

/// Every stored value finite; for colour/opacity tables alpha in [0, 1] and colour >= 0.
void ExpectSane(const PreIntegrationTable& t)
{
  const std::vector<float>& d = t.GetData();
  const bool averages = t.GetMethod() == PreIntegrationMethod::IntegralFunctions ||
    t.GetMethod() == PreIntegrationMethod::IntegralFunctionsAttenuated;
  for (std::size_t i = 0; i < d.size(); ++i)
  {
    ASSERT_TRUE(std::isfinite(d[i])) << i;
    ASSERT_GE(d[i], 0.0f) << i;
    if (i % 4 == 3 && !averages)
    {
      ASSERT_LE(d[i], 1.0f) << i;
    }
  }
}

class CountingVisitor : public ProgressVisitor
{
public:
  explicit CountingVisitor(int stopAfter) : StopAfter(stopAfter) {}
  bool Progress(double fraction) override
  {
    EXPECT_GE(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    return ++this->Calls < this->StopAfter;
  }
  int Calls = 0;
  int StopAfter;
};
} // namespace

TEST(PreIntegrationTable, Exact128CubedWithin1Over255ForSmoothFunction)
{
  const TransferFunction tf = Smooth();
  const PreIntegrationTable t = Build(tf, Options(PreIntegrationMethod::Exact3D, 128, 128, 1.0));
  EXPECT_EQ(t.NumberOfEntries(), 128 * 128 * 128);
  EXPECT_EQ(t.MemoryInBytes(), std::size_t(128) * 128 * 128 * 16);
  ExpectSane(t);
  // the nodes hold the exact integral (to float precision)
  for (int i : { 0, 17, 64, 127 })
  {
    for (int j : { 0, 5, 99, 127 })
    {
      for (int k : { 0, 1, 63, 127 })
      {
        const SegmentRGBA e = Exact(tf, t.ScalarAt(i), t.ScalarAt(j), t.LengthAt(k));
        const float* v = t.Entry(i, j, k);
        ASSERT_NEAR(v[0], e.color.x, 1e-6);
        ASSERT_NEAR(v[3], e.alpha, 1e-6);
      }
    }
  }
  // between the nodes: trilinear interpolation; measured 0.51 / 255 (20 000 random segments)
  const double error = MaxTableError(t, tf, 0.0, 1.0, 20000);
  EXPECT_LT(error, 1.0 / 255.0);
  EXPECT_LT(error, 0.6 / 255.0) << "measured 0.51 / 255";
  // nearest-node lookup (what VTK's lookup does) is not within 1/255: measured 3.4 / 255
  EXPECT_GT(MaxTableError(t, tf, 0.0, 1.0, 5000, TableInterpolation::Nearest), 2.5 / 255.0);
}

TEST(PreIntegrationTable, LinearLookupIsTrilinearInterpolationOfTheEntries)
{
  // The accuracy tests cannot see a small error in the interpolation weights (a 3 % error in one
  // weight moves a 128^3 lookup by < 0.1 / 255), so the lookup is checked against trilinear
  // interpolation of the stored entries computed here independently: equal to rounding (1e-12;
  // the entries are floats, both sums are in double). Also at the nodes (the entry itself) and
  // for a 2D table (bilinear, l ignored), with s and l clamped to the table.
  const TransferFunction tf = Smooth();
  const PreIntegrationTable t = Build(tf, Options(PreIntegrationMethod::Exact3D, 17, 9, 2.0));
  const auto expected = [&](double sf, double sb, double l, int c) {
    const double x = std::clamp(sf, 0.0, 1.0) * 16.0, y = std::clamp(sb, 0.0, 1.0) * 16.0;
    const double z = std::clamp(l / 2.0, 0.0, 1.0) * 8.0;
    const int i = std::min(int(x), 15), j = std::min(int(y), 15), k = std::min(int(z), 7);
    const double u = x - i, v = y - j, w = z - k;
    double sum = 0.0;
    for (int dk = 0; dk < 2; ++dk)
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di)
          sum += (di ? u : 1 - u) * (dj ? v : 1 - v) * (dk ? w : 1 - w) *
            t.Entry(i + di, j + dj, k + dk)[c];
    return sum;
  };
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> s(-0.1, 1.1), l(-0.1, 2.3);
  for (int n = 0; n < 2000; ++n)
  {
    const double sf = s(rng), sb = s(rng), length = std::max(0.0, l(rng));
    const SegmentRGBA v = t.Lookup(sf, sb, length, TableInterpolation::Linear);
    ASSERT_NEAR(v.color.x, expected(sf, sb, length, 0), 1e-12) << sf << ", " << sb;
    ASSERT_NEAR(v.color.y, expected(sf, sb, length, 1), 1e-12);
    ASSERT_NEAR(v.color.z, expected(sf, sb, length, 2), 1e-12);
    ASSERT_NEAR(v.alpha, expected(sf, sb, length, 3), 1e-12);
  }
  const SegmentRGBA node =
    t.Lookup(t.ScalarAt(5), t.ScalarAt(11), t.LengthAt(3), TableInterpolation::Linear);
  EXPECT_EQ(node.alpha, double(t.Entry(5, 11, 3)[3]));
  EXPECT_EQ(node.color.y, double(t.Entry(5, 11, 3)[1]));
  // 2D: bilinear in (s_f, s_b), the same for every l
  const PreIntegrationTable f = Build(tf, Options(PreIntegrationMethod::Exact2D, 9, 1, 0.5));
  const double sf = 0.3, sb = 0.71; // x = 2.4, y = 5.68
  const double want = 0.6 * 0.32 * f.Entry(2, 5, 0)[3] + 0.4 * 0.32 * f.Entry(3, 5, 0)[3] +
    0.6 * 0.68 * f.Entry(2, 6, 0)[3] + 0.4 * 0.68 * f.Entry(3, 6, 0)[3];
  for (double length : { 0.0, 0.5, 7.0 })
  {
    EXPECT_NEAR(f.Lookup(sf, sb, length, TableInterpolation::Linear).alpha, want, 1e-12);
  }
}

TEST(PreIntegrationTable, NodesMatchTheAdaptiveIntegrator)
{
  // every node of a table of a hard function (tau from 0 to 60, steps, kinks) equals the
  // adaptive Gauss-Kronrod reference to float precision; both the all-lengths path and the
  // per-length path (segments deeper than the truncation depth) are covered
  const TransferFunction tf = Make({ { 0.0, { 1, 0.2, 0 } }, { 0.4, { 0, 1, 0.5 } },
                                     { 0.4, { 0.3, 0.3, 1 } }, { 1.0, { 1, 1, 1 } } },
    { { 0.0, 0.0 }, { 0.3, 60.0 }, { 0.35, 2.0 }, { 0.6, 2.0 }, { 0.6, 30.0 }, { 1.0, 0.5 } });
  const PreIntegrationTable t = Build(tf, Options(PreIntegrationMethod::Exact3D, 24, 12, 3.0));
  double worst = 0.0;
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 24; ++j)
      for (int i = 0; i < 24; ++i)
      {
        const SegmentRGBA e = Exact(tf, t.ScalarAt(i), t.ScalarAt(j), t.LengthAt(k));
        const float* v = t.Entry(i, j, k);
        worst = std::max({ worst, std::abs(v[0] - e.color.x), std::abs(v[1] - e.color.y),
          std::abs(v[2] - e.color.z), std::abs(v[3] - e.alpha) });
      }
  EXPECT_LT(worst, 1.2e-7) << "float rounding of values <= 1 is 6e-8";
}

/// The mapper benchmark's "sharp" function (Benchmarks/gumBenchMapper.py) as the VTK adapter
/// hands it over, on [0, 1] with unit distance 1: opacity 0.02 with a peak of `peak` over 2 %
/// of the range, tau = -ln(1 - o) sampled at 64 nodes per side, colour ramps.
TransferFunction Sharp(double peak)
{
  const double c = 0.55, w = 0.01;
  const auto opacity = [&](double s) {
    if (s < c - w)
    {
      return 0.02 * s / (c - w);
    }
    return s < c + w ? 0.02 + (peak - 0.02) * (1.0 - std::abs(s - c) / w) : 0.02;
  };
  std::vector<ExtinctionNode> e = { { 0.0, 0.0 } };
  for (int i = 0; i <= 128; ++i)
  {
    const double s = c - w + 2.0 * w * i / 128.0;
    e.push_back({ s, -std::log(1.0 - opacity(s)) });
  }
  e.push_back({ 1.0, -std::log(0.98) });
  return Make({ { 0.0, { 0.2, 0.4, 1.0 } }, { c - w, { 0.2, 0.4, 1.0 } }, { c, { 1, 0.85, 0.3 } },
                { c + w, { 1, 0.3, 0.1 } }, { 1.0, { 1, 0.3, 0.1 } } },
    e);
}

/// Largest |entry - per-length integration| / max(1, |reference|) over the whole table (float
/// rounding is relative: associated colours reach l = 5 here), the reference integrated
/// length by length with `options` (TableIntegrationOptions: what the builder did for every
/// length before the all-lengths sums; default: the adaptive Gauss-Kronrod reference).
double MaxEntryDifference(const PreIntegrationTable& t, const TransferFunction& reference,
  const SegmentIntegrationOptions& options)
{
  double worst = 0.0;
  for (int k = 0; k < t.LengthResolution(); ++k)
    for (int j = 0; j < t.ScalarResolution(); ++j)
      for (int i = 0; i < t.ScalarResolution(); ++i)
      {
        SegmentIntegrationResult r;
        EXPECT_TRUE(
          IntegrateSegment(reference, t.ScalarAt(i), t.ScalarAt(j), t.LengthAt(k), options, r)
            .IsOk());
        const float* v = t.Entry(i, j, k);
        const double want[4] = { r.rgba.color.x, r.rgba.color.y, r.rgba.color.z, r.rgba.alpha };
        for (int c = 0; c < 4; ++c)
        {
          worst = std::max(worst, std::abs(v[c] - want[c]) / std::max(1.0, want[c]));
        }
      }
  return worst;
}

TEST(PreIntegrationTable, SharpPeakAllLengthsEqualsPerLengthIntegration)
{
  // The all-lengths sums (one Taylor-grouped sum over the quadrature nodes for every length)
  // against integrating every length on its own, for a sharp, nearly opaque peak made of 128
  // pieces (segments through it from far away: many thin pieces in one group; segments inside
  // it: depth up to 5 * 3.0 = 15 at l = 5), both non-associated and associated colour. The
  // bound is the one of NodesMatchTheAdaptiveIntegrator, relative above 1: float rounding
  // (6e-8 relative) plus the quadrature's 1e-10.
  const double bound = 1.2e-7;
  for (ColorKind kind : { ColorKind::NonAssociated, ColorKind::Associated })
  {
    const TransferFunction sharp = Sharp(0.95);
    const TransferFunction tf = Make(sharp.GetColorNodes(), sharp.GetExtinctionNodes(), kind);
    const PreIntegrationTable t = Build(tf, Options(PreIntegrationMethod::Exact3D, 40, 12, 5.0));
    ExpectSane(t);
    EXPECT_LT(MaxEntryDifference(t, tf, TableIntegrationOptions()), bound);
    EXPECT_LT(MaxEntryDifference(t, tf, SegmentIntegrationOptions()), bound);
    // the comparison sees a peak opacity wrong by 1e-6 (0.950001): the same check fails
    const TransferFunction off = Sharp(0.950001);
    const TransferFunction wrong = Make(off.GetColorNodes(), off.GetExtinctionNodes(), kind);
    EXPECT_GT(MaxEntryDifference(t, wrong, TableIntegrationOptions()), 2.0 * bound);
  }
  // deeper than the truncation depth 64: peak opacity 0.9999 (tau 9.2) over l up to 20 reaches
  // depth 184, so the longer lengths stop at their own truncation depth
  const TransferFunction deep = Sharp(0.9999);
  const PreIntegrationTable t = Build(deep, Options(PreIntegrationMethod::Exact3D, 40, 12, 20.0));
  ExpectSane(t);
  EXPECT_LT(MaxEntryDifference(t, deep, TableIntegrationOptions()), bound);
  EXPECT_LT(MaxEntryDifference(t, deep, SegmentIntegrationOptions()), bound);
  EXPECT_GT(MaxEntryDifference(t, Sharp(0.99991), TableIntegrationOptions()), 2.0 * bound);
  // 80 lengths up to 1000: nodes to depth 64 * 79 would take more than 4096 panels, so segments
  // through the peak (depth up to 9200) are integrated length by length: checked the same way
  const PreIntegrationTable f = Build(deep, Options(PreIntegrationMethod::Exact3D, 12, 80, 1e3));
  ExpectSane(f);
  EXPECT_LT(MaxEntryDifference(f, deep, SegmentIntegrationOptions()), bound);
}

TEST(PreIntegrationTable, DeltaPeakErrorIsStated)
{
  // A peak of width 1/512 of the range (extinction up to 200) is narrower than the node spacing
  // 1/127 of a 128^3 table: bilinear interpolation in (s_f, s_b) smears it, and lookups next
  // to it are wrong by up to 0.44 (113 / 255, measured over 20 000 random segments). This is
  // the stated error; the test checks it from both sides so a change is noticed.
  const TransferFunction tf = Peak();
  const PreIntegrationTable t = Build(tf, Options(PreIntegrationMethod::Exact3D, 128, 128, 1.0));
  ExpectSane(t);
  const double error = MaxTableError(t, tf, 0.0, 1.0, 20000);
  EXPECT_LT(error, 0.47) << "measured 0.442";
  EXPECT_GT(error, 0.40) << "measured 0.442";
  // resolving the peak takes node spacing well below its width: 2048^2 at l = 1, measured 0.045
  const PreIntegrationTable f = Build(tf, Options(PreIntegrationMethod::Exact2D, 2048, 1, 1.0));
  EXPECT_LT(MaxTableError(f, tf, 1.0, 1.0, 20000), 0.06) << "measured 0.045";
}

TEST(PreIntegrationTable, Exact2DIsTheConstantLengthSlice)
{
  const TransferFunction tf = Smooth();
  const PreIntegrationTable t = Build(tf, Options(PreIntegrationMethod::Exact2D, 64, 99, 0.3));
  EXPECT_EQ(t.LengthResolution(), 1);
  EXPECT_EQ(t.NumberOfEntries(), 64 * 64);
  const double s0 = t.ScalarAt(10), s1 = t.ScalarAt(50);
  const SegmentRGBA e = Exact(tf, s0, s1, 0.3);
  for (double l : { 0.0, 0.3, 5.0 })
  {
    const SegmentRGBA v = t.Lookup(s0, s1, l, TableInterpolation::Nearest);
    EXPECT_NEAR(v.alpha, e.alpha, 1e-7) << "the 2D table ignores l";
    EXPECT_NEAR(v.color.y, e.color.y, 1e-7);
  }
  ExpectSane(t);
}

TEST(PreIntegrationTable, LinearLength2DFollowsEquation32WithClamping)
{
  const TransferFunction tf = Smooth();
  const double lbar = 0.25;
  const PreIntegrationTable t =
    Build(tf, Options(PreIntegrationMethod::LinearLength2D, 64, 1, lbar));
  const double sf = t.ScalarAt(20), sb = t.ScalarAt(40);
  const SegmentRGBA at = Exact(tf, sf, sb, lbar);
  const auto lookup = [&](double l) { return t.Lookup(sf, sb, l, TableInterpolation::Nearest); };
  // l = l_bar: exact; l = 0: identity; l = l_bar / 2: half of both (Eq. 3.2, linear)
  EXPECT_NEAR(lookup(lbar).alpha, at.alpha, 1e-7);
  EXPECT_EQ(lookup(0.0).alpha, 0.0);
  EXPECT_EQ(lookup(0.0).color.x, 0.0);
  EXPECT_NEAR(lookup(0.5 * lbar).alpha, 0.5 * at.alpha, 1e-7);
  EXPECT_NEAR(lookup(0.5 * lbar).color.z, 0.5 * at.color.z, 1e-7);
  // far beyond l_bar the linear term is clamped: alpha = 1, colour scaled by the same factor
  const SegmentRGBA thick = lookup(100.0 * lbar);
  EXPECT_NEAR(thick.alpha, 1.0, 1e-12);
  EXPECT_NEAR(thick.color.x / thick.alpha, at.color.x / at.alpha, 1e-6);
  // the approximation error for l in [0, 4 l_bar] is large, as the thesis notes (Fig. 3.4):
  // measured 0.28; at l = l_bar only the interpolation error is left
  EXPECT_GT(MaxTableError(t, tf, 0.0, 4.0 * lbar, 4000), 0.2);
  EXPECT_LT(MaxTableError(t, tf, lbar, lbar, 4000), 2.0 / 255.0);
}

TEST(PreIntegrationTable, IntegralFunctionTables)
{
  const TransferFunction tf = Smooth();
  const PreIntegrationTable t =
    Build(tf, Options(PreIntegrationMethod::IntegralFunctions, 256, 1, 0.0));
  ExpectSane(t);
  EXPECT_EQ(t.NumberOfEntries(), 256 * 256);
  // the diagonal holds the exact s_f = s_b limit tau(s), tau(s) c(s)
  for (int i : { 0, 100, 255 })
  {
    const float* v = t.Entry(i, i, 0);
    EXPECT_NEAR(v[3], tf.Extinction(t.ScalarAt(i)), 2e-6);
    EXPECT_NEAR(v[1], tf.Emission(t.ScalarAt(i)).y, 2e-6);
  }
  // off the diagonal: the mean over [s_f, s_b] (Eq. 2.10)
  const double sf = t.ScalarAt(30), sb = t.ScalarAt(200);
  EXPECT_NEAR(t.Entry(30, 200, 0)[3], tf.AverageExtinction(sf, sb), 2e-6);
  EXPECT_NEAR(t.Entry(200, 30, 0)[3], tf.AverageExtinction(sf, sb), 2e-6);
  // alpha is exact for every length (Eq. 2.10 is exact for opacity); colour only for thin ones
  for (double l : { 0.001, 0.3, 3.0 })
  {
    const SegmentRGBA e = Exact(tf, sf, sb, l);
    const SegmentRGBA v = t.Lookup(sf, sb, l, TableInterpolation::Nearest);
    EXPECT_NEAR(v.alpha, e.alpha, 1e-6) << l;
  }
  const SegmentRGBA thin = t.Lookup(sf, sb, 0.001, TableInterpolation::Nearest);
  EXPECT_NEAR(thin.color.x, Exact(tf, sf, sb, 0.001).color.x, 1e-5);
  // thick: no self-attenuation overestimates colour, the clamp keeps C~ <= alpha max(c)
  const SegmentRGBA thick = t.Lookup(sf, sb, 3.0, TableInterpolation::Nearest);
  EXPECT_LE(thick.color.x, thick.alpha * 0.9 + 1e-12);
  // for a constant colour the attenuated variant is exact by construction, and the thesis form
  // is made exact by its clamp (C~ = l c tau_mean > alpha c is clamped to alpha c)
  const TransferFunction grey = Make({ { 0.0, { 0.6, 0.6, 0.6 } } }, tf.GetExtinctionNodes());
  const PreIntegrationTable a =
    Build(grey, Options(PreIntegrationMethod::IntegralFunctionsAttenuated, 64, 1, 0.0));
  const PreIntegrationTable p =
    Build(grey, Options(PreIntegrationMethod::IntegralFunctions, 64, 1, 0.0));
  const double gf = a.ScalarAt(5), gb = a.ScalarAt(60);
  const SegmentRGBA e = Exact(grey, gf, gb, 0.7);
  EXPECT_NEAR(a.Lookup(gf, gb, 0.7, TableInterpolation::Nearest).color.x, e.color.x, 1e-6);
  EXPECT_NEAR(p.Lookup(gf, gb, 0.7, TableInterpolation::Nearest).color.x, e.color.x, 1e-6);
  // with varying colour neither is exact; measured maximum errors over random segments:
  // l in [0, 1] (optical depth up to 4): 0.70 (thesis) and 0.25 (attenuated);
  // l in [0, 0.1]: 0.041 and 0.0074 -- the thesis form needs small tau l
  const PreIntegrationTable ta =
    Build(tf, Options(PreIntegrationMethod::IntegralFunctionsAttenuated, 256, 1, 0.0));
  EXPECT_NEAR(MaxTableError(t, tf, 0.0, 1.0, 5000), 0.70, 0.05);
  EXPECT_NEAR(MaxTableError(ta, tf, 0.0, 1.0, 5000), 0.25, 0.03);
  EXPECT_NEAR(MaxTableError(t, tf, 0.0, 0.1, 5000), 0.041, 0.006);
  EXPECT_NEAR(MaxTableError(ta, tf, 0.0, 0.1, 5000), 0.0074, 0.0015);
}

TEST(PreIntegrationTable, LocalUpdateEqualsRebuild)
{
  const TransferFunction before = Smooth();
  std::vector<ExtinctionNode> e = before.GetExtinctionNodes();
  e[20].extinction = 30.0; // node at s = 0.625: the change is confined to [0.59375, 0.65625]
  std::vector<ColorNode> c = before.GetColorNodes();
  const TransferFunction after = Make(c, e);
  for (PreIntegrationMethod method : { PreIntegrationMethod::Exact3D,
         PreIntegrationMethod::LinearLength2D, PreIntegrationMethod::IsoStoppedVolume })
  {
    PreIntegrationTableOptions o = Options(method, 48, 8, 0.8);
    o.isosurfaces = { { 0.3, { 1, 0, 0 }, { 0, 1, 0 }, 1.0 } };
    PreIntegrationTable updated = Build(before, o);
    TableUpdateReport report;
    ASSERT_TRUE(UpdatePreIntegrationTable(after, updated, nullptr, &report).IsOk());
    const PreIntegrationTable rebuilt = Build(after, o);
    ASSERT_EQ(updated.GetData().size(), rebuilt.GetData().size());
    EXPECT_EQ(
      std::memcmp(updated.GetData().data(), rebuilt.GetData().data(), updated.MemoryInBytes()), 0)
      << "a local update must equal a full rebuild bit for bit";
    EXPECT_TRUE(report.changed);
    EXPECT_FALSE(report.full);
    EXPECT_DOUBLE_EQ(report.changedLow, 0.59375);
    EXPECT_DOUBLE_EQ(report.changedHigh, 0.65625);
    // entries whose [min, max] meets the range: all pairs but those entirely below or above
    const int n = 48;
    std::int64_t expected = 0;
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        const double lo = std::min(updated.ScalarAt(i), updated.ScalarAt(j));
        const double hi = std::max(updated.ScalarAt(i), updated.ScalarAt(j));
        expected += !(hi < 0.59375 || lo > 0.65625);
      }
    }
    EXPECT_EQ(report.updatedEntries, expected * updated.LengthResolution());
    EXPECT_LT(report.updatedEntries, report.totalEntries * 6 / 10);
    // the old table really differed: the update was needed
    const PreIntegrationTable old = Build(before, o);
    EXPECT_NE(std::memcmp(old.GetData().data(), rebuilt.GetData().data(), old.MemoryInBytes()), 0);
    // an unchanged function updates nothing
    ASSERT_TRUE(UpdatePreIntegrationTable(after, updated, nullptr, &report).IsOk());
    EXPECT_FALSE(report.changed);
    EXPECT_EQ(report.updatedEntries, 0);
  }
  // integral-function tables are rebuilt (O(N^2)) and still equal a rebuild
  PreIntegrationTable integral =
    Build(before, Options(PreIntegrationMethod::IntegralFunctions, 64, 1, 0.0));
  TableUpdateReport report;
  ASSERT_TRUE(UpdatePreIntegrationTable(after, integral, nullptr, &report).IsOk());
  EXPECT_TRUE(report.full);
  const PreIntegrationTable rebuilt =
    Build(after, Options(PreIntegrationMethod::IntegralFunctions, 64, 1, 0.0));
  EXPECT_EQ(
    std::memcmp(integral.GetData().data(), rebuilt.GetData().data(), integral.MemoryInBytes()), 0);
}

TEST(PreIntegrationTable, IsosurfaceOrderingAndTwoSidedColours)
{
  const TransferFunction tf = Smooth(); // unused by isosurface tables
  PreIntegrationTableOptions o = Options(PreIntegrationMethod::Isosurfaces, 101, 1, 0.0);
  // given out of order on purpose: 0.7 green/magenta opaque, 0.3 red/cyan opaque, 0.5 half
  o.isosurfaces = { { 0.7, { 0, 1, 0 }, { 1, 0, 1 }, 1.0 }, { 0.3, { 1, 0, 0 }, { 0, 1, 1 }, 1.0 },
    { 0.5, { 0, 0, 1 }, { 1, 1, 0 }, 0.5 } };
  const PreIntegrationTable t = Build(tf, o);
  ExpectSane(t);
  const auto at = [&](double sf, double sb) {
    return t.Lookup(sf, sb, 1.0, TableInterpolation::Nearest);
  };
  // rays running up meet the smallest isovalue first: red, opaque
  SegmentRGBA v = at(0.1, 0.9);
  EXPECT_DOUBLE_EQ(v.alpha, 1.0);
  EXPECT_DOUBLE_EQ(v.color.x, 1.0);
  EXPECT_DOUBLE_EQ(v.color.y, 0.0);
  // rays running down meet the largest first: magenta (the decreasing colour of 0.7)
  v = at(0.9, 0.1);
  EXPECT_DOUBLE_EQ(v.color.x, 1.0);
  EXPECT_DOUBLE_EQ(v.color.z, 1.0);
  EXPECT_DOUBLE_EQ(v.color.y, 0.0);
  // only the half-transparent 0.5 and then 0.7 (up): 0.5 blue over green
  v = at(0.4, 0.8);
  EXPECT_DOUBLE_EQ(v.alpha, 1.0);
  EXPECT_DOUBLE_EQ(v.color.z, 0.5);
  EXPECT_DOUBLE_EQ(v.color.y, 0.5);
  // only 0.5, both directions: opacity 0.5, two-sided colours
  EXPECT_DOUBLE_EQ(at(0.45, 0.55).alpha, 0.5);
  EXPECT_DOUBLE_EQ(at(0.45, 0.55).color.z, 0.5);
  EXPECT_DOUBLE_EQ(at(0.55, 0.45).color.x, 0.5);
  EXPECT_DOUBLE_EQ(at(0.55, 0.45).color.z, 0.0);
  // the checkerboard: alpha is 0 unless an isovalue lies between s_f and s_b; independent of l
  EXPECT_EQ(at(0.35, 0.45).alpha, 0.0);
  EXPECT_EQ(at(0.2, 0.2).alpha, 0.0);
  EXPECT_EQ(t.Lookup(0.1, 0.9, 0.0, TableInterpolation::Nearest).alpha, 1.0);
  // half-open rule: a ray ending exactly on an isovalue counts it, the next segment does not
  EXPECT_EQ(t.Entry(20, 30, 0)[3], 1.0f); // s 0.2 -> 0.3
  EXPECT_EQ(t.Entry(30, 40, 0)[3], 0.0f); // s 0.3 -> 0.4
  EXPECT_EQ(t.Entry(40, 30, 0)[3], 1.0f); // s 0.4 -> 0.3 (down)
  EXPECT_EQ(t.Entry(30, 20, 0)[3], 0.0f);
}

TEST(PreIntegrationTable, IsoStoppedVolumeHaltsAtFirstIsovalue)
{
  const TransferFunction tf = Smooth();
  PreIntegrationTableOptions o = Options(PreIntegrationMethod::IsoStoppedVolume, 41, 5, 1.0);
  o.isosurfaces = { { 0.6, { 1, 1, 1 }, { 1, 1, 1 }, 1.0 },
    { 0.25, { 1, 1, 1 }, { 1, 1, 1 }, 1.0 } };
  const PreIntegrationTable t = Build(tf, o);
  const PreIntegrationTable plain = Build(tf, Options(PreIntegrationMethod::Exact3D, 41, 5, 1.0));
  ExpectSane(t);
  // up from 0.1 to 0.9 over length 1: stops at 0.25, after 0.15 / 0.8 of the length
  const SegmentRGBA up = Exact(tf, 0.1, 0.25, 1.0 * 0.15 / 0.8);
  EXPECT_NEAR(t.Entry(4, 36, 4)[3], up.alpha, 1e-6);
  EXPECT_NEAR(t.Entry(4, 36, 4)[0], up.color.x, 1e-6);
  // down from 0.9 to 0.1: stops at 0.6
  const SegmentRGBA down = Exact(tf, 0.9, 0.6, 1.0 * 0.3 / 0.8);
  EXPECT_NEAR(t.Entry(36, 4, 4)[3], down.alpha, 1e-6);
  // no isovalue crossed: the ordinary table
  EXPECT_EQ(t.Entry(12, 20, 3)[3], plain.Entry(12, 20, 3)[3]);
  EXPECT_LT(t.Entry(4, 36, 4)[3], plain.Entry(4, 36, 4)[3]);
}

TEST(PreIntegrationTable, TablesOfSizeOneAndTwo)
{
  const TransferFunction tf = Smooth();
  // one node per axis: the middle of the range, any lookup returns it
  PreIntegrationTable t = Build(tf, Options(PreIntegrationMethod::Exact3D, 1, 1, 0.5));
  EXPECT_EQ(t.NumberOfEntries(), 1);
  EXPECT_DOUBLE_EQ(t.ScalarAt(0), 0.5);
  const SegmentRGBA e = Exact(tf, 0.5, 0.5, 0.5);
  for (auto mode : { TableInterpolation::Nearest, TableInterpolation::Linear })
  {
    EXPECT_NEAR(t.Lookup(0.0, 1.0, 0.1, mode).alpha, e.alpha, 1e-7);
    EXPECT_NEAR(t.Lookup(-5.0, 7.0, 3.0, mode).color.y, e.color.y, 1e-7);
  }
  // two nodes per axis: the range ends and the lengths 0 and `length`
  t = Build(tf, Options(PreIntegrationMethod::Exact3D, 2, 2, 0.5));
  EXPECT_EQ(t.NumberOfEntries(), 8);
  EXPECT_EQ(t.Entry(0, 1, 0)[3], 0.0f);
  EXPECT_NEAR(t.Entry(0, 1, 1)[3], Exact(tf, 0.0, 1.0, 0.5).alpha, 1e-7);
  const SegmentRGBA mid = t.Lookup(0.5, 0.5, 0.25, TableInterpolation::Linear);
  double expected = 0.0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      expected += 0.125 * t.Entry(i, j, 1)[3]; // half of the l = 0.5 slice, bilinear centre
  EXPECT_NEAR(mid.alpha, expected, 1e-7);
  t = Build(tf, Options(PreIntegrationMethod::IntegralFunctions, 2, 1, 0.0));
  EXPECT_NEAR(t.Entry(0, 1, 0)[3], tf.AverageExtinction(0.0, 1.0), 1e-6);
  t = Build(tf, Options(PreIntegrationMethod::LinearLength2D, 1, 1, 0.2));
  EXPECT_NEAR(t.Lookup(0.3, 0.3, 0.2, TableInterpolation::Linear).alpha,
    Exact(tf, 0.5, 0.5, 0.2).alpha, 1e-7);
}

TEST(PreIntegrationTable, StressTransferFunctions)
{
  // tau up to 1e6, zero-width steps, denormal values: every entry finite, alpha in [0, 1]
  const double tiny = 4e-310;
  const TransferFunction wild = Make({ { 0.0, { 1, 0, 0 } }, { 0.5, { 1, 0, 0 } },
                                       { 0.5, { 0, 0, tiny } }, { 1.0, { tiny, 1, 1 } } },
    { { 0.0, tiny }, { 0.2, 1e6 }, { 0.2, 0.0 }, { 0.7, 0.0 }, { 0.7, 1e6 }, { 0.71, tiny } });
  for (PreIntegrationMethod method :
    { PreIntegrationMethod::Exact3D, PreIntegrationMethod::IntegralFunctions,
      PreIntegrationMethod::LinearLength2D, PreIntegrationMethod::IntegralFunctionsAttenuated })
  {
    const PreIntegrationTable t = Build(wild, Options(method, 33, 9, 2.0));
    ExpectSane(t);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> s(-0.2, 1.2), l(0.0, 1e3);
    for (int i = 0; i < 2000; ++i)
    {
      const SegmentRGBA v = t.Lookup(s(rng), s(rng), l(rng), TableInterpolation::Linear);
      ASSERT_TRUE(std::isfinite(v.alpha) && std::isfinite(v.color.x) && std::isfinite(v.color.z));
      ASSERT_GE(v.alpha, 0.0);
      ASSERT_LE(v.alpha, 1.0);
      ASSERT_GE(std::min({ v.color.x, v.color.y, v.color.z }), 0.0);
    }
    // NaN / Inf lookups: transparent black, never NaN
    for (double bad : { NaN, Inf, -Inf })
    {
      const SegmentRGBA v = t.Lookup(bad, 0.5, 1.0, TableInterpolation::Linear);
      EXPECT_EQ(v.alpha, 0.0);
      EXPECT_EQ(t.Lookup(0.5, 0.5, bad, TableInterpolation::Linear).color.x, 0.0);
    }
    EXPECT_EQ(t.Lookup(0.5, 0.5, -1.0, TableInterpolation::Linear).alpha, 0.0);
  }
  // the 3D table is monotone in l along every node pair (alpha)
  const PreIntegrationTable t = Build(wild, Options(PreIntegrationMethod::Exact3D, 17, 17, 1.0));
  for (int i = 0; i < 17; ++i)
    for (int j = 0; j < 17; ++j)
      for (int k = 1; k < 17; ++k)
        ASSERT_GE(t.Entry(i, j, k)[3], t.Entry(i, j, k - 1)[3]);
}

TEST(PreIntegrationTable, BadInputIsAnError)
{
  const TransferFunction tf = Smooth();
  PreIntegrationTable t;
  const auto fails = [&](const PreIntegrationTableOptions& o, const TransferFunction& f) {
    const Status s = BuildPreIntegrationTable(f, o, t);
    EXPECT_EQ(s.code, Status::Code::Error);
    EXPECT_FALSE(s.message.empty());
    EXPECT_TRUE(t.IsEmpty());
  };
  PreIntegrationTableOptions o = Options(PreIntegrationMethod::Exact3D, 8, 8, 1.0);
  fails(o, TransferFunction());
  o.scalarResolution = 0;
  fails(o, tf);
  o.scalarResolution = 5000;
  fails(o, tf);
  o = Options(PreIntegrationMethod::Exact3D, 8, 0, 1.0);
  fails(o, tf);
  o = Options(PreIntegrationMethod::Exact3D, 8, 8, 0.0);
  fails(o, tf);
  o.length = NaN;
  fails(o, tf);
  o = Options(PreIntegrationMethod::Exact3D, 8, 8, 1.0);
  o.scalarMin = 1.0;
  fails(o, tf);
  o.scalarMin = NaN;
  fails(o, tf);
  o = Options(PreIntegrationMethod::Isosurfaces, 8, 1, 1.0);
  o.isosurfaces = { { NaN, { 1, 1, 1 }, { 1, 1, 1 }, 1.0 } };
  fails(o, tf);
  o.isosurfaces = { { 0.5, { 1, 1, 1 }, { 1, 1, 1 }, 1.5 } };
  fails(o, tf);
  o = Options(PreIntegrationMethod::Exact3D, 4096, 4096, 1.0);
  fails(o, tf); // 1 TiB
  EXPECT_EQ(UpdatePreIntegrationTable(tf, t).code, Status::Code::Error) << "empty table";
  EXPECT_EQ(t.Lookup(0.5, 0.5, 1.0, TableInterpolation::Linear).alpha, 0.0);
}

TEST(PreIntegrationTable, ProgressAndAbort)
{
  const TransferFunction tf = Smooth();
  PreIntegrationTable t;
  CountingVisitor all(1 << 30);
  ASSERT_TRUE(
    BuildPreIntegrationTable(tf, Options(PreIntegrationMethod::Exact3D, 32, 4, 1.0), t, &all)
      .IsOk());
  EXPECT_GT(all.Calls, 0);
  CountingVisitor stop(2);
  EXPECT_EQ(
    BuildPreIntegrationTable(tf, Options(PreIntegrationMethod::Exact3D, 64, 4, 1.0), t, &stop).code,
    Status::Code::Aborted);
  EXPECT_TRUE(t.IsEmpty());
}

TEST(PreIntegrationTable, ShadersAgree)
{
  const TransferFunction tf = Smooth();
  const PreIntegrationTable t = Build(tf, Options(PreIntegrationMethod::Exact3D, 64, 32, 1.0));
  const TableSegmentShader table(t);
  const ExactSegmentShader exact(tf);
  const SegmentRGBA a = table.Shade(0.2, 0.7, 0.6);
  const SegmentRGBA b = exact.Shade(0.2, 0.7, 0.6);
  EXPECT_NEAR(a.alpha, b.alpha, 2e-3);
  EXPECT_NEAR(a.color.y, b.color.y, 2e-3);
  const SegmentRGBA c = t.Lookup(0.2, 0.7, 0.6, TableInterpolation::Linear);
  EXPECT_EQ(a.alpha, c.alpha);
}

TEST(PreIntegrationTable, AverageCellThickness)
{
  // one right-corner tetrahedron: V = 1/6, S = 3/2 + sqrt(3)/2; l_bar = 4 V / S
  TetMeshData d = test::UnitTet();
  double l = 0.0;
  ASSERT_TRUE(AverageCellThickness(d.View(), l).IsOk());
  EXPECT_NEAR(l, (4.0 / 6.0) / (1.5 + std::sqrt(3.0) / 2.0), 1e-15);
  // a block of tetrahedra: 4 sum V / sum S, scale-covariant
  TetMeshData b = test::Block(3, 3, 3);
  double lb = 0.0;
  ASSERT_TRUE(AverageCellThickness(b.View(), lb).IsOk());
  for (double& x : b.points)
    x *= 2.0;
  double lb2 = 0.0;
  ASSERT_TRUE(AverageCellThickness(b.View(), lb2).IsOk());
  EXPECT_NEAR(lb2, 2.0 * lb, 1e-12);
  TetMeshData empty;
  EXPECT_EQ(AverageCellThickness(empty.View(), l).code, Status::Code::Error);
}
