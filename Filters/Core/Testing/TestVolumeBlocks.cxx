// SPDX-License-Identifier: BSD-3-Clause
// The block grid of the pre-integrated volume mapper (gum/VolumeBlocks.h): ranges against a
// brute-force scan, shared face points, NaN left out, classification against zero intervals.
#include "gum/VolumeBlocks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace
{
std::vector<float> Field(const std::array<std::int64_t, 3>& d)
{
  std::vector<float> v(std::size_t(d[0] * d[1] * d[2]));
  for (std::int64_t k = 0; k < d[2]; ++k)
    for (std::int64_t j = 0; j < d[1]; ++j)
      for (std::int64_t i = 0; i < d[0]; ++i)
        v[std::size_t((k * d[1] + j) * d[0] + i)] =
          float(std::sin(0.7 * double(i)) + 0.3 * double(j) - 0.2 * double(k * k));
  return v;
}
} // namespace

TEST(VolumeBlocks, RangesMatchABruteForceScan)
{
  const std::array<std::int64_t, 3> d = { 13, 9, 6 };
  const std::vector<float> v = Field(d);
  gum::VolumeBlockGrid g;
  ASSERT_TRUE(gum::BuildVolumeBlocks(v.data(), d, 4, g).HasResult());
  EXPECT_EQ(
    g.blocks, (std::array<std::int64_t, 3>{ { 3, 2, 2 } })); // ceil(12/4), ceil(8/4), ceil(5/4)
  for (std::int64_t c = 0; c < g.blocks[2]; ++c)
    for (std::int64_t b = 0; b < g.blocks[1]; ++b)
      for (std::int64_t a = 0; a < g.blocks[0]; ++a)
      {
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        // the points of the block's cells, faces shared with the neighbours
        for (std::int64_t k = 4 * c; k <= std::min<std::int64_t>(4 * c + 4, d[2] - 1); ++k)
          for (std::int64_t j = 4 * b; j <= std::min<std::int64_t>(4 * b + 4, d[1] - 1); ++j)
            for (std::int64_t i = 4 * a; i <= std::min<std::int64_t>(4 * a + 4, d[0] - 1); ++i)
            {
              const float x = v[std::size_t((k * d[1] + j) * d[0] + i)];
              lo = std::min(lo, x);
              hi = std::max(hi, x);
            }
        const std::size_t index = std::size_t((c * g.blocks[1] + b) * g.blocks[0] + a);
        EXPECT_EQ(g.minimum[index], lo);
        EXPECT_EQ(g.maximum[index], hi);
      }
}

TEST(VolumeBlocks, NonFiniteValuesAreLeftOut)
{
  const std::array<std::int64_t, 3> d = { 3, 3, 3 };
  std::vector<float> v(27, 1.0f);
  v[5] = std::numeric_limits<float>::quiet_NaN();
  v[7] = std::numeric_limits<float>::infinity();
  gum::VolumeBlockGrid g;
  ASSERT_TRUE(gum::BuildVolumeBlocks(v.data(), d, 8, g).HasResult());
  ASSERT_EQ(g.NumberOfBlocks(), 1);
  EXPECT_EQ(g.minimum[0], 1.0f);
  EXPECT_EQ(g.maximum[0], 1.0f);
  std::vector<float> nan(27, std::numeric_limits<float>::quiet_NaN());
  ASSERT_TRUE(gum::BuildVolumeBlocks(nan.data(), d, 8, g).HasResult());
  EXPECT_GT(g.minimum[0], g.maximum[0]); // no finite value
  std::vector<std::uint8_t> visible;
  ASSERT_TRUE(gum::ClassifyVolumeBlocks(g, {}, 0.0, visible).HasResult());
  EXPECT_EQ(visible[0], 0);
}

TEST(VolumeBlocks, ClassificationAgainstZeroIntervals)
{
  gum::VolumeBlockGrid g;
  g.blocks = { { 4, 1, 1 } };
  g.minimum = { 0.0f, 0.375f, 0.5f, 0.875f }; // exact in float and double
  g.maximum = { 0.25f, 0.625f, 0.5625f, 1.0f };
  const std::vector<std::array<double, 2>> zero = { { { -1.0, 0.25 } }, { { 0.4375, 0.625 } } };
  std::vector<std::uint8_t> visible;
  std::int64_t transparent = -1;
  ASSERT_TRUE(gum::ClassifyVolumeBlocks(g, zero, 0.0, visible, &transparent).HasResult());
  EXPECT_EQ(visible, (std::vector<std::uint8_t>{ 0, 1, 0, 1 }));
  EXPECT_EQ(transparent, 2);
  // closed intervals: widened by 1/16 the third block touches both ends and stays transparent
  ASSERT_TRUE(gum::ClassifyVolumeBlocks(g, zero, 0.0625, visible, &transparent).HasResult());
  EXPECT_EQ(visible, (std::vector<std::uint8_t>{ 1, 1, 0, 1 }));
  // widened by 1/8 it reaches 0.375 < 0.4375: visible
  ASSERT_TRUE(gum::ClassifyVolumeBlocks(g, zero, 0.125, visible, &transparent).HasResult());
  EXPECT_EQ(visible, (std::vector<std::uint8_t>{ 1, 1, 1, 1 }));
  EXPECT_FALSE(gum::ClassifyVolumeBlocks(g, zero, -1.0, visible).HasResult());
}

TEST(VolumeBlocks, BadArguments)
{
  gum::VolumeBlockGrid g;
  const float one = 1.0f;
  EXPECT_FALSE(gum::BuildVolumeBlocks(&one, { { 1, 1, 0 } }, 4, g).HasResult());
  EXPECT_FALSE(gum::BuildVolumeBlocks(&one, { { 1, 1, 1 } }, 0, g).HasResult());
  EXPECT_FALSE(gum::BuildVolumeBlocks(nullptr, { { 1, 1, 1 } }, 4, g).HasResult());
  ASSERT_TRUE(gum::BuildVolumeBlocks(&one, { { 1, 1, 1 } }, 4, g).HasResult());
  EXPECT_EQ(g.NumberOfBlocks(), 1);
}

TEST(VolumeBlocks, ConvertImageToFloatCountsNonFinite)
{
  gum::ImageBuffer<double> image;
  image.geometry.dimensions = { { 2, 2, 1 } };
  image.values = { 1.0, std::nan(""), 1e300, -2.0 };
  std::vector<float> out;
  std::int64_t bad = 0;
  ASSERT_TRUE(gum::ConvertImageToFloat(image.View(), out, bad).HasResult());
  EXPECT_EQ(bad, 2); // NaN, and 1e300 beyond float
  EXPECT_EQ(out[0], 1.0f);
  EXPECT_EQ(out[3], -2.0f);
}
