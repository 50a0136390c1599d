// SPDX-License-Identifier: BSD-3-Clause
// Topology-guided downsampling (thesis §5.2.2): the six rules on constructed groups, geometry
// of odd and 2D grids, exact global extrema on every level, bad input, abort, and an
// independent topology measurement (components of superlevel sets by flood fill, not the
// classification under test) on the synthetic vessel tree.
#include "gum/ImageGenerators.h"
#include "gum/TopologyGuidedDownsampling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace
{

using gum::CriticalType;
constexpr CriticalType R = CriticalType::Regular, S = CriticalType::Saddle,
                       Mx = CriticalType::Maximum, Mn = CriticalType::Minimum;

template <typename T>
gum::ImageGrid<T> View(const std::vector<T>& v, std::int64_t nx, std::int64_t ny, std::int64_t nz)
{
  gum::ImageGrid<T> g;
  g.geometry.dimensions = { { nx, ny, nz } };
  g.data = v.data();
  g.numberOfTuples = std::int64_t(v.size());
  return g;
}

template <typename T>
std::vector<gum::ImageBuffer<T>> Levels(const gum::ImageGrid<T>& g, gum::DownsamplingMethod m,
  int levels, gum::Status* status = nullptr, bool keepGlobal = true)
{
  gum::DownsamplingOptions o;
  o.keepGlobalExtrema = keepGlobal;
  o.method = m;
  o.numberOfLevels = levels;
  std::vector<gum::ImageBuffer<T>> out;
  const gum::Status st = gum::Downsample(g, o, out);
  if (status)
  {
    *status = st;
  }
  else
  {
    EXPECT_TRUE(st.IsOk()) << st.message;
  }
  return out;
}

/// Independent topology measure: number of 6-connected components of {v >= iso} (flood fill).
template <typename T>
int SuperlevelComponents(const gum::ImageBuffer<T>& img, double iso)
{
  const auto& d = img.geometry.dimensions;
  const std::int64_t n = d[0] * d[1] * d[2];
  std::vector<std::uint8_t> seen(std::size_t(n), 0);
  std::vector<std::int64_t> stack;
  int components = 0;
  for (std::int64_t s = 0; s < n; ++s)
  {
    if (seen[std::size_t(s)] || !(double(img.values[std::size_t(s)]) >= iso))
    {
      continue;
    }
    ++components;
    seen[std::size_t(s)] = 1;
    stack.assign(1, s);
    while (!stack.empty())
    {
      const std::int64_t p = stack.back();
      stack.pop_back();
      const std::int64_t i = p % d[0], j = (p / d[0]) % d[1], k = p / (d[0] * d[1]);
      const std::int64_t nb[6][3] = { { i - 1, j, k }, { i + 1, j, k }, { i, j - 1, k },
        { i, j + 1, k }, { i, j, k - 1 }, { i, j, k + 1 } };
      for (const auto& q : nb)
      {
        if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= d[0] || q[1] >= d[1] || q[2] >= d[2])
        {
          continue;
        }
        const std::int64_t id = q[0] + d[0] * (q[1] + d[1] * q[2]);
        if (!seen[std::size_t(id)] && double(img.values[std::size_t(id)]) >= iso)
        {
          seen[std::size_t(id)] = 1;
          stack.push_back(id);
        }
      }
    }
  }
  return components;
}

class CountingVisitor : public gum::ProgressVisitor
{
public:
  explicit CountingVisitor(int stopAfter) : StopAfter(stopAfter) {}
  bool Progress(double f) override
  {
    EXPECT_GE(f, this->Last - 1e-12) << "progress must not go backwards";
    this->Last = f;
    return ++this->Calls < this->StopAfter;
  }
  int Calls = 0;
  double Last = 0.0;
  int StopAfter;
};

} // namespace

TEST(TopologyGuidedDownsampling, TheSixRulesOnConstructedGroups)
{
  int rule = 0;
  {
    // rule 2: no critical point -> the average (uint8: rounded, 1+2+... = 36 / 8 = 4.5 -> 5)
    const std::uint8_t v[8] = { 1, 2, 3, 4, 5, 6, 7, 8 };
    const CriticalType t[8] = { R, R, R, R, R, R, R, R };
    EXPECT_EQ(gum::SelectGroupValue(v, t, 8, &rule), 5);
    EXPECT_EQ(rule, 2);
  }
  {
    // rule 3: one critical point (a maximum, then a saddle) -> its value, even if not extreme
    const float v[8] = { 1, 2, 3, 4, 5, 6, 7, 8 };
    const CriticalType t[8] = { R, R, Mx, R, R, R, R, R };
    EXPECT_EQ(gum::SelectGroupValue(v, t, 8, &rule), 3.0f);
    EXPECT_EQ(rule, 3);
    const CriticalType t2[8] = { R, R, R, R, R, S, R, R };
    EXPECT_EQ(gum::SelectGroupValue(v, t2, 8, &rule), 6.0f);
    EXPECT_EQ(rule, 3);
  }
  {
    // rule 4: saddles only -> the one farthest from the average (4.5): 1 (3.5) over 7 (2.5)
    const double v[8] = { 1, 2, 3, 4, 5, 6, 7, 8 };
    const CriticalType t[8] = { S, R, R, R, R, R, S, R };
    EXPECT_EQ(gum::SelectGroupValue(v, t, 8, &rule), 1.0);
    EXPECT_EQ(rule, 4);
  }
  {
    // rule 5: saddles and one extremum -> the extremum, although a saddle is farther
    const double v[8] = { 1, 2, 3, 4, 5, 6, 7, 8 };
    const CriticalType t[8] = { S, R, R, Mn, R, R, R, S };
    EXPECT_EQ(gum::SelectGroupValue(v, t, 8, &rule), 4.0);
    EXPECT_EQ(rule, 5);
  }
  {
    // rule 6: two or more extrema -> the extremum farthest from the average (here the
    // minimum 0: average 150, distances 150 and 90); saddles do not count
    const std::int16_t v[8] = { 0, 240, 200, 200, 200, 100, 130, 130 };
    const CriticalType t[8] = { Mn, Mx, R, R, R, S, R, R };
    EXPECT_EQ(gum::SelectGroupValue(v, t, 8, &rule), 0);
    EXPECT_EQ(rule, 6);
    // equally far extrema: the first in group order wins
    const std::int16_t w[4] = { 10, 0, 20, 10 };
    const CriticalType tw[4] = { R, Mn, Mx, R };
    EXPECT_EQ(gum::SelectGroupValue(w, tw, 4, &rule), 0);
  }
  {
    // NaN: skipped by the average
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float v[4] = { nan, 2, 4, nan };
    const CriticalType t[4] = { R, R, R, R };
    EXPECT_EQ(gum::SelectGroupValue(v, t, 4, &rule), 3.0f);
    const float all[2] = { nan, nan };
    EXPECT_TRUE(std::isnan(gum::SelectGroupValue(all, t, 2, &rule)));
  }
}

TEST(TopologyGuidedDownsampling, ThesisTwoDimensionalExampleKeepsBothMaxima)
{
  // thesis Figs. 5.6-5.8 in spirit: two sharp peaks on a flat field; averaging lowers both,
  // the rules keep their heights
  const int n = 8;
  std::vector<double> v(std::size_t(n * n), 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      v[std::size_t(i + n * j)] = 0.01 * (i + 0.7 * j);
  v[std::size_t(2 + n * 2)] = 10.0;
  v[std::size_t(5 + n * 5)] = 8.0;
  const auto topo = Levels(View(v, n, n, 1), gum::DownsamplingMethod::Topology, 1);
  const auto avg = Levels(View(v, n, n, 1), gum::DownsamplingMethod::Average, 1);
  ASSERT_EQ(topo.size(), 1u);
  EXPECT_EQ(topo[0].geometry.dimensions[0], 4);
  EXPECT_EQ(topo[0].geometry.dimensions[2], 1);
  EXPECT_EQ(topo[0].values[std::size_t(1 + 4 * 1)], 10.0);
  EXPECT_EQ(topo[0].values[std::size_t(2 + 4 * 2)], 8.0);
  EXPECT_LT(*std::max_element(avg[0].values.begin(), avg[0].values.end()), 3.0)
    << "averaging lowers the peaks (the thesis's baseline)";
  // an isoline at 5: two components in the original and topology-guided, none after averaging
  gum::ImageBuffer<double> orig;
  orig.geometry.dimensions = { { n, n, 1 } };
  orig.values = v;
  EXPECT_EQ(SuperlevelComponents(orig, 5.0), 2);
  EXPECT_EQ(SuperlevelComponents(topo[0], 5.0), 2);
  EXPECT_EQ(SuperlevelComponents(avg[0], 5.0), 0);
}

TEST(TopologyGuidedDownsampling, GeometryOddDimensionsAndLevels)
{
  // 128x128x60 -> 64x64x30 -> 32x32x15 (thesis's CTA example); 110 -> 55 -> 28
  std::vector<std::uint8_t> v(std::size_t(9 * 7 * 1), 3);
  gum::ImageGrid<std::uint8_t> g = View(v, 9, 7, 1);
  g.geometry.origin = { { 1.0, 2.0, 3.0 } };
  g.geometry.spacing = { { 0.5, 1.0, 2.0 } };
  const auto levels = Levels(g, gum::DownsamplingMethod::Topology, 3);
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_EQ(levels[0].geometry.dimensions, (std::array<std::int64_t, 3>{ { 5, 4, 1 } }));
  EXPECT_EQ(levels[1].geometry.dimensions, (std::array<std::int64_t, 3>{ { 3, 2, 1 } }));
  EXPECT_EQ(levels[2].geometry.dimensions, (std::array<std::int64_t, 3>{ { 2, 1, 1 } }));
  EXPECT_DOUBLE_EQ(levels[0].geometry.origin[0], 1.25);
  EXPECT_DOUBLE_EQ(levels[0].geometry.spacing[0], 1.0);
  EXPECT_DOUBLE_EQ(levels[0].geometry.origin[2], 3.0) << "an axis of one point is not moved";
  EXPECT_DOUBLE_EQ(levels[0].geometry.spacing[2], 2.0);
  EXPECT_DOUBLE_EQ(levels[1].geometry.origin[1], 2.0 + 0.5 + 1.0);
  for (const auto& l : levels)
  {
    for (auto x : l.values)
    {
      EXPECT_EQ(x, 3) << "a constant image stays constant";
    }
  }
  gum::ImageGeometry big;
  big.dimensions = { { 256, 256, 110 } };
  EXPECT_EQ(gum::CoarserGeometry(gum::CoarserGeometry(big)).dimensions[2], 28);
  gum::DownsamplingOptions o;
  o.targetSize = 64;
  EXPECT_EQ(gum::NumberOfLevelsFor(big, o), 2);
  o.targetSize = 1;
  EXPECT_EQ(gum::NumberOfLevelsFor(big, o), 8);
}

TEST(TopologyGuidedDownsampling, GlobalExtremaKeptExactlyOnEveryLevel)
{
  int lostByRulesAlone = 0;
  for (auto kind :
    { gum::ImageKind::NoisyBlobs, gum::ImageKind::VesselTree, gum::ImageKind::ThreeMaterial })
  {
    gum::ImageBuffer<float> f;
    ASSERT_TRUE(gum::GenerateImage(kind, { { 40, 36, 30 } }, 3, f).IsOk());
    gum::ImageBuffer<std::uint8_t> u;
    gum::QuantizeImage(f, u);
    const auto fl = Levels(f.View(), gum::DownsamplingMethod::Topology, 4);
    const auto ul = Levels(u.View(), gum::DownsamplingMethod::Topology, 4);
    const auto al = Levels(f.View(), gum::DownsamplingMethod::Average, 4);
    const auto fmax = *std::max_element(f.values.begin(), f.values.end());
    const auto fmin = *std::min_element(f.values.begin(), f.values.end());
    const auto umax = *std::max_element(u.values.begin(), u.values.end());
    const auto umin = *std::min_element(u.values.begin(), u.values.end());
    for (int l = 0; l < 4; ++l)
    {
      const auto& a = fl[std::size_t(l)].values;
      const auto& b = ul[std::size_t(l)].values;
      EXPECT_EQ(*std::max_element(a.begin(), a.end()), fmax)
        << gum::ImageKindName(kind) << " level " << l + 1;
      EXPECT_EQ(*std::min_element(a.begin(), a.end()), fmin)
        << gum::ImageKindName(kind) << " level " << l + 1;
      EXPECT_EQ(*std::max_element(b.begin(), b.end()), umax)
        << gum::ImageKindName(kind) << " level " << l + 1;
      EXPECT_EQ(*std::min_element(b.begin(), b.end()), umin)
        << gum::ImageKindName(kind) << " level " << l + 1;
    }
    // the check can fail: averaging loses the maximum by the second level
    const auto& a2 = al[1].values;
    EXPECT_LT(*std::max_element(a2.begin(), a2.end()), fmax) << gum::ImageKindName(kind);
    // the thesis's rules alone (no global-extrema option) can lose them too (rule 6)
    const auto pl = Levels(f.View(), gum::DownsamplingMethod::Topology, 4, nullptr, false);
    const auto& p4 = pl[3].values;
    lostByRulesAlone += *std::max_element(p4.begin(), p4.end()) != fmax ||
      *std::min_element(p4.begin(), p4.end()) != fmin;
  }
  EXPECT_GE(lostByRulesAlone, 1) << "measured: rule 6 drops a global extremum on some volume";
}

TEST(TopologyGuidedDownsampling, VesselTreeComponentsCloserThanAveraging)
{
  // thesis §5.2.2 (CTA vessels): two levels down, the number of superlevel-set components at
  // 16 isovalues is closer to the original's with the rules than with averaging for most
  // isovalues. The measure (6-connected flood fill) is independent of the classification.
  gum::ImageBuffer<float> f;
  ASSERT_TRUE(gum::GenerateImage(gum::ImageKind::VesselTree, { { 64, 64, 64 } }, 1, f).IsOk());
  gum::ImageBuffer<std::uint8_t> u;
  gum::QuantizeImage(f, u);
  const auto topo = Levels(u.View(), gum::DownsamplingMethod::Topology, 2);
  const auto avg = Levels(u.View(), gum::DownsamplingMethod::Average, 2);
  int closer = 0, fartherOrEqual = 0;
  for (int s = 0; s < 16; ++s)
  {
    const double iso = 40.0 + 12.0 * s; // 40 .. 220: background noise to vessel cores
    const int o = SuperlevelComponents(u, iso);
    const int t = SuperlevelComponents(topo[1], iso);
    const int a = SuperlevelComponents(avg[1], iso);
    if (std::abs(t - o) < std::abs(a - o))
    {
      ++closer;
    }
    else
    {
      ++fartherOrEqual;
    }
    RecordProperty("iso" + std::to_string(int(iso)),
      std::to_string(o) + "/" + std::to_string(t) + "/" + std::to_string(a));
  }
  EXPECT_GE(closer, 14) << "measured 16 of 16; topology-guided closer at " << closer
                        << " of 16 isovalues";
}

TEST(TopologyGuidedDownsampling, SubsampleAndAverageAreOptionsOfTheSamePath)
{
  std::vector<float> v(4 * 4 * 2);
  std::iota(v.begin(), v.end(), 0.0f);
  const auto sub = Levels(View(v, 4, 4, 2), gum::DownsamplingMethod::Subsample, 1);
  const auto avg = Levels(View(v, 4, 4, 2), gum::DownsamplingMethod::Average, 1);
  ASSERT_EQ(sub[0].values.size(), 4u);
  EXPECT_EQ(sub[0].values[0], 0.0f);
  EXPECT_EQ(sub[0].values[1], 2.0f);
  EXPECT_EQ(sub[0].values[3], 10.0f);
  // average of {0,1,4,5,16,17,20,21} = 10.5
  EXPECT_FLOAT_EQ(avg[0].values[0], 10.5f);
}

TEST(TopologyGuidedDownsampling, ThreadsGiveTheSameResult)
{
  gum::ImageBuffer<float> f;
  ASSERT_TRUE(gum::GenerateImage(gum::ImageKind::NoisyBlobs, { { 33, 30, 27 } }, 5, f).IsOk());
  gum::ImageBuffer<float> f1;
  ASSERT_TRUE(gum::GenerateImage(gum::ImageKind::NoisyBlobs, { { 33, 30, 27 } }, 5, f1, 1).IsOk());
  EXPECT_EQ(f.values, f1.values) << "generator independent of threads";
  std::vector<gum::ImageBuffer<float>> a, b;
  gum::DownsamplingOptions o;
  o.numberOfLevels = 2;
  o.numberOfThreads = 1;
  ASSERT_TRUE(gum::Downsample(f.View(), o, a).IsOk());
  o.numberOfThreads = 3;
  ASSERT_TRUE(gum::Downsample(f.View(), o, b).IsOk());
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1].values, b[1].values);
}

TEST(TopologyGuidedDownsampling, BadInputAndAbort)
{
  std::vector<float> v(8, 1.0f);
  gum::Status st;
  auto l = Levels(View(v, 0, 0, 0), gum::DownsamplingMethod::Topology, 1, &st);
  EXPECT_EQ(st.code, gum::Status::Code::Error) << "empty image";
  EXPECT_TRUE(l.empty());
  l = Levels(View(v, 1, 1, 1), gum::DownsamplingMethod::Topology, 1, &st);
  EXPECT_EQ(st.code, gum::Status::Code::Warning) << "1x1x1: nothing to downsample";
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0].values.size(), 1u);
  l = Levels(View(v, 100000, 100000, 100000), gum::DownsamplingMethod::Topology, 1, &st);
  EXPECT_EQ(st.code, gum::Status::Code::Error) << "dimensions larger than the array";
  EXPECT_NE(st.message.find("values"), std::string::npos) << st.message;
  l = Levels(View(v, 2, 2, 2), gum::DownsamplingMethod::Topology, 0, &st);
  EXPECT_EQ(st.code, gum::Status::Code::Error) << "zero levels";
  // memory limit: refused before allocating
  std::vector<float> big(64 * 64 * 64, 0.0f);
  gum::DownsamplingOptions o;
  o.memoryLimitBytes = 1000;
  std::vector<gum::ImageBuffer<float>> out;
  st = gum::Downsample(View(big, 64, 64, 64), o, out);
  EXPECT_EQ(st.code, gum::Status::Code::Error);
  EXPECT_TRUE(out.empty());
  // NaN voxels: defined result, the NaN never selected, averages skip it
  std::vector<float> nanv(8 * 8 * 8, 2.0f);
  for (std::size_t p = 0; p < nanv.size(); p += 3)
  {
    nanv[p] = std::numeric_limits<float>::quiet_NaN();
  }
  l = Levels(View(nanv, 8, 8, 8), gum::DownsamplingMethod::Topology, 2, &st);
  EXPECT_TRUE(st.IsOk());
  for (float x : l[1].values)
  {
    EXPECT_EQ(x, 2.0f) << "NaNs are skipped, never selected";
  }
  // abort after a few progress calls
  CountingVisitor stop(3);
  gum::ImageBuffer<float> f;
  ASSERT_TRUE(gum::GenerateImage(gum::ImageKind::NoisyBlobs, { { 64, 64, 64 } }, 1, f).IsOk());
  o = gum::DownsamplingOptions();
  o.numberOfLevels = 3;
  st = gum::Downsample(f.View(), o, out, nullptr, &stop);
  EXPECT_EQ(st.code, gum::Status::Code::Aborted);
  EXPECT_TRUE(out.empty());
  CountingVisitor all(1 << 30);
  st = gum::Downsample(f.View(), o, out, nullptr, &all);
  EXPECT_TRUE(st.IsOk());
  EXPECT_DOUBLE_EQ(all.Last, 1.0);
}

TEST(TopologyGuidedDownsampling, RuleStatisticsCountEveryGroup)
{
  gum::ImageBuffer<float> f;
  ASSERT_TRUE(gum::GenerateImage(gum::ImageKind::ThreeMaterial, { { 32, 32, 32 } }, 2, f).IsOk());
  std::vector<gum::ImageBuffer<float>> out;
  std::vector<gum::DownsamplingLevelStatistics> stats;
  gum::DownsamplingOptions o;
  ASSERT_TRUE(gum::Downsample(f.View(), o, out, &stats).IsOk());
  ASSERT_EQ(stats.size(), 1u);
  std::int64_t groups = 0;
  for (int r = 2; r <= 6; ++r)
  {
    groups += stats[0].groupsByRule[std::size_t(r)];
    EXPECT_GT(stats[0].groupsByRule[std::size_t(r)], 0) << "noisy data exercise rule " << r;
  }
  EXPECT_EQ(groups, 16 * 16 * 16);
  const auto& c = stats[0].fineCounts;
  EXPECT_EQ(c.regular + c.minima + c.maxima + c.saddles, 32 * 32 * 32);
}

TEST(TopologyGuidedDownsampling, OtherPointArraysFollowTheSelection)
{
  // odd dimensions (one-layer boundary groups) and noise: every rule and group size occurs
  gum::ImageBuffer<float> f;
  ASSERT_TRUE(gum::GenerateImage(gum::ImageKind::NoisyBlobs, { { 17, 14, 11 } }, 3, f).IsOk());
  const auto& d = f.geometry.dimensions;
  // a carried array: the (i, j, k) of every fine point, three int32 components
  std::vector<std::int32_t> ijk;
  for (std::int64_t k = 0; k < d[2]; ++k)
  {
    for (std::int64_t j = 0; j < d[1]; ++j)
    {
      for (std::int64_t i = 0; i < d[0]; ++i)
      {
        ijk.insert(ijk.end(), { std::int32_t(i), std::int32_t(j), std::int32_t(k) });
      }
    }
  }
  for (auto method : { gum::DownsamplingMethod::Topology, gum::DownsamplingMethod::Subsample,
         gum::DownsamplingMethod::Average })
  {
    gum::DownsamplingOptions o;
    o.method = method;
    o.numberOfLevels = 2;
    std::vector<gum::ImageBuffer<float>> levels;
    std::vector<std::vector<std::uint8_t>> selections;
    ASSERT_TRUE(gum::Downsample(f.View(), o, levels, nullptr, nullptr, &selections).IsOk());
    ASSERT_EQ(selections.size(), 2u);
    // carrying the scalars themselves reproduces every level exactly
    const gum::ImageBuffer<float>* fine = &f;
    for (std::size_t l = 0; l < 2; ++l)
    {
      ASSERT_EQ(selections[l].size(), levels[l].values.size());
      std::vector<float> carried(levels[l].values.size());
      gum::CarryPointArray(
        fine->geometry, fine->values.data(), 1, selections[l].data(), carried.data());
      EXPECT_EQ(carried, levels[l].values) << "method " << int(method) << " level " << l;
      // negative control: another choice of vertex (the group's first) differs somewhere
      if (method == gum::DownsamplingMethod::Topology)
      {
        std::vector<std::uint8_t> first(selections[l].size(), 0);
        gum::CarryPointArray(fine->geometry, fine->values.data(), 1, first.data(), carried.data());
        EXPECT_NE(carried, levels[l].values) << "the check can fail";
      }
      fine = &levels[l];
    }
    // the first level: the carried (i, j, k) names a point of the group that holds the value
    const auto& cd = levels[0].geometry.dimensions;
    std::vector<std::int32_t> coarse(3 * levels[0].values.size());
    gum::CarryPointArray(f.geometry, ijk.data(), 3, selections[0].data(), coarse.data());
    std::int64_t picked = 0, averaged = 0;
    for (std::int64_t c = 0; c < std::int64_t(levels[0].values.size()); ++c)
    {
      const std::int64_t ci = c % cd[0], cj = (c / cd[0]) % cd[1], ck = c / (cd[0] * cd[1]);
      const std::int32_t* q = &coarse[std::size_t(3 * c)];
      if (selections[0][std::size_t(c)] == gum::SelectedAverage)
      {
        ++averaged;
        // the average of the group's indices, rounded: 2c + 0.5 -> 2c + 1 (halves away from
        // zero), or 2c for a one-layer group
        EXPECT_EQ(q[0], std::min<std::int64_t>(2 * ci + 1, d[0] - 1));
        EXPECT_EQ(q[2], std::min<std::int64_t>(2 * ck + 1, d[2] - 1));
        continue;
      }
      ++picked;
      ASSERT_TRUE(q[0] / 2 == ci && q[1] / 2 == cj && q[2] / 2 == ck) << "inside the group";
      EXPECT_EQ(
        f.values[std::size_t(f.geometry.Index(q[0], q[1], q[2]))], levels[0].values[std::size_t(c)])
        << "the carried point holds the selected value";
    }
    if (method == gum::DownsamplingMethod::Topology)
    {
      EXPECT_GT(picked, 0);
      EXPECT_GT(averaged, 0);
    }
    else
    {
      EXPECT_EQ(method == gum::DownsamplingMethod::Average ? picked : averaged, 0);
    }
  }
  // the memory check counts the carried bytes
  gum::DownsamplingOptions o;
  o.memoryLimitBytes = 9 * 7 * 6 * 4 + 100; // the first level's floats fit, with 12 more bytes not
  std::vector<gum::ImageBuffer<float>> levels;
  EXPECT_TRUE(gum::Downsample(f.View(), o, levels).IsOk());
  o.carriedBytesPerPoint = 12;
  EXPECT_EQ(gum::Downsample(f.View(), o, levels).code, gum::Status::Code::Error);
}
