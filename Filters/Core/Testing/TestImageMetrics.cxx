// SPDX-License-Identifier: BSD-3-Clause
// Tests of gum's image metrics on images whose errors are known by construction.
#include "gum/ImageMetrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

using namespace gum;

namespace
{
/// RGB 8-bit ramp: value 10 i + j in every channel, plus a channel offset.
std::vector<std::uint8_t> Ramp(int w, int h)
{
  std::vector<std::uint8_t> v(std::size_t(w) * h * 3);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        v[3 * (i + w * j) + c] = std::uint8_t(10 * i + j + 5 * c);
      }
    }
  }
  return v;
}

/// The SSIM of two constant images (mean mx, my; no variance): the luminance term only.
double ConstantSSIM(double mx, double my)
{
  const double c1 = (0.01 * 255.0) * (0.01 * 255.0);
  return (2.0 * mx * my + c1) / (mx * mx + my * my + c1);
}
} // namespace

TEST(ImageMetrics, IdenticalImages)
{
  const std::vector<std::uint8_t> a = Ramp(20, 16);
  const ImageView va(a.data(), 20, 16, 3);
  ImageErrors e;
  ASSERT_TRUE(CompareImages(va, va, e).IsOk());
  EXPECT_EQ(e.maxError, 0.0);
  EXPECT_EQ(e.rmsError, 0.0);
  EXPECT_EQ(e.differingPixels, 0);
  double q = -1.0;
  ASSERT_TRUE(PercentilePixelError(va, va, 99.9, q).IsOk());
  EXPECT_EQ(q, 0.0);
  EXPECT_EQ(SSIM(va, va), 1.0);
}

TEST(ImageMetrics, ShiftedImage)
{
  // b is a shifted left by one column (the last column repeated): every pixel but the last
  // column differs by exactly 10 in every channel
  const int w = 20, h = 16;
  const std::vector<std::uint8_t> a = Ramp(w, h);
  std::vector<std::uint8_t> b = a;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        b[3 * (i + w * j) + c] = a[3 * (std::min(i + 1, w - 1) + w * j) + c];
      }
    }
  }
  const ImageView va(a.data(), w, h, 3), vb(b.data(), w, h, 3);
  ImageErrors e;
  ASSERT_TRUE(CompareImages(va, vb, e).IsOk());
  EXPECT_DOUBLE_EQ(e.maxError, 10.0);
  EXPECT_DOUBLE_EQ(e.rmsError, 10.0 * std::sqrt(double(w - 1) / w));
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_DOUBLE_EQ(e.channelMax[c], 10.0);
    EXPECT_DOUBLE_EQ(e.channelRMS[c], 10.0 * std::sqrt(double(w - 1) / w));
  }
  EXPECT_EQ(e.differingPixels, (w - 1) * h);
  // per-pixel errors: 16 zeros, 304 tens; numpy's linear percentile at rank q / 100 * 319
  double q = 0.0;
  ASSERT_TRUE(PercentilePixelError(va, vb, 50.0, q).IsOk());
  EXPECT_DOUBLE_EQ(q, 10.0);
  ASSERT_TRUE(PercentilePixelError(va, vb, 0.0, q).IsOk());
  EXPECT_DOUBLE_EQ(q, 0.0);
  // rank 319 * 5 / 100 = 15.95: between the 16th (0) and 17th (10) order statistic
  ASSERT_TRUE(PercentilePixelError(va, vb, 5.0, q).IsOk());
  EXPECT_NEAR(q, 9.5, 1e-12);
  const double s = SSIM(va, vb);
  EXPECT_LT(s, 1.0);
  EXPECT_GT(s, 0.9) << "a one-pixel shift of a smooth ramp is structurally similar";
}

TEST(ImageMetrics, FloatAndByteImagesAgree)
{
  const int w = 13, h = 12;
  const std::vector<std::uint8_t> a = Ramp(w, h);
  std::vector<std::uint8_t> b = a;
  b[7] = std::uint8_t(b[7] + 37);
  std::vector<float> fa(a.size()), fb(b.size());
  std::vector<double> da(a.size());
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    fa[k] = float(a[k]) / 255.0f;
    fb[k] = float(b[k]) / 255.0f;
    da[k] = double(a[k]); // already in 1/255: scale 1
  }
  const ImageView ua(a.data(), w, h, 3), ub(b.data(), w, h, 3);
  const ImageView va(fa.data(), w, h, 3), vb(fb.data(), w, h, 3);
  const ImageView wa(da.data(), w, h, 3, 1.0);
  EXPECT_NEAR(MaxError(ua, ub), 37.0, 0.0);
  EXPECT_NEAR(MaxError(va, vb), 37.0, 1e-4);
  EXPECT_NEAR(RMSError(va, vb), RMSError(ua, ub), 1e-4);
  EXPECT_NEAR(RMSError(ua, ub), 37.0 / std::sqrt(double(w * h * 3)), 1e-12);
  EXPECT_NEAR(SSIM(va, vb), SSIM(ua, ub), 1e-6);
  EXPECT_EQ(MaxError(wa, ua), 0.0);
}

TEST(ImageMetrics, SSIMKnownValues)
{
  // constant images: only the luminance term, exactly
  const int w = 24, h = 20;
  std::vector<std::uint8_t> a(std::size_t(w) * h, 100), b(std::size_t(w) * h, 110);
  const ImageView va(a.data(), w, h, 1), vb(b.data(), w, h, 1);
  EXPECT_NEAR(SSIM(va, vb), ConstantSSIM(100.0, 110.0), 1e-12);
  // RGB: the luminance of grey (v, v, v) is v
  std::vector<std::uint8_t> ra(std::size_t(w) * h * 4, 100), rb(std::size_t(w) * h * 4, 110);
  for (std::size_t p = 0; p < std::size_t(w) * h; ++p)
  {
    ra[4 * p + 3] = 7; // alpha is ignored
    rb[4 * p + 3] = 250;
  }
  EXPECT_NEAR(SSIM(ImageView(ra.data(), w, h, 4), ImageView(rb.data(), w, h, 4)),
    ConstantSSIM(100.0, 110.0), 1e-12);
  // a checkerboard against its inverse: means equal (127.5), covariance = -variance: for every
  // window position the structure term is (C2 - 2 var) / (2 var + C2) and the luminance term 1
  std::vector<std::uint8_t> c(std::size_t(w) * h), ci(std::size_t(w) * h);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      c[i + w * j] = (i + j) % 2 ? 255 : 0;
      ci[i + w * j] = std::uint8_t(255 - c[i + w * j]);
    }
  }
  const double s = SSIM(ImageView(c.data(), w, h, 1), ImageView(ci.data(), w, h, 1));
  EXPECT_LT(s, -0.9) << "anti-correlated";
  EXPECT_GE(s, -1.0);
  // a window smaller than 11 pixels still works (the window shrinks), identical -> 1
  std::vector<std::uint8_t> tiny = { 1, 2, 3, 4, 5, 6 };
  EXPECT_EQ(SSIM(ImageView(tiny.data(), 3, 2, 1), ImageView(tiny.data(), 3, 2, 1)), 1.0);
}

TEST(ImageMetrics, BadInput)
{
  std::vector<float> a(4 * 4 * 4, 0.5f), b(4 * 5 * 4, 0.5f);
  ImageErrors e;
  EXPECT_EQ(CompareImages(ImageView(a.data(), 4, 4, 4), ImageView(b.data(), 4, 5, 4), e).code,
    Status::Code::Error);
  EXPECT_EQ(CompareImages(ImageView(a.data(), 4, 4, 4), ImageView(a.data(), 4, 4, 3), e).code,
    Status::Code::Error);
  EXPECT_EQ(MaxError(ImageView(a.data(), 4, 4, 4), ImageView(b.data(), 4, 5, 4)), -1.0);
  std::vector<float> n = a;
  n[9] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(CompareImages(ImageView(a.data(), 4, 4, 4), ImageView(n.data(), 4, 4, 4), e).code,
    Status::Code::Error)
    << "a NaN must not pass as a small error";
  double q = 0.0;
  EXPECT_EQ(
    PercentilePixelError(ImageView(a.data(), 4, 4, 4), ImageView(a.data(), 4, 4, 4), 101.0, q).code,
    Status::Code::Error);
  EXPECT_EQ(SSIM(ImageView(), ImageView()), -1.0);
}
