// SPDX-License-Identifier: BSD-3-Clause
// Regression tests of issue 14's findings in the core (the outside trial of malformed and
// extreme input): each reproduces one finding and failed before its fix.
#include "TestMeshes.h"

#include "gum/Camera.h"
#include "gum/ReferenceRenderer.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

using namespace gum;

namespace
{
bool IsUnit(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) &&
    std::abs(glm::length(v) - 1.0) < 1e-12;
}

/// Constant extinction 1, white: alpha = 1 - exp(-l).
class Fog : public SegmentShader
{
public:
  SegmentRGBA Shade(double, double, double length) const override
  {
    SegmentRGBA r;
    r.alpha = -std::expm1(-length);
    r.color = glm::dvec3(r.alpha);
    return r;
  }
};

Camera TopCamera(int width, int height)
{
  Camera c;
  c.position = { 0.4, 0.4, 6.0 };
  c.focalPoint = { 0.4, 0.4, 0.0 };
  c.parallel = true;
  c.parallelScale = 1.0;
  c.width = width;
  c.height = height;
  return c;
}
} // namespace

// issue 14: Camera::Direction and Ray normalised with glm::normalize, whose length overflows
// above 1e154 (direction 0: every ray missed) and underflows below 1e-154 (NaN)
TEST(RobustnessFindings, CameraDirectionAndRaysAtHugeAndTinyScales)
{
  for (double scale : { 1e-300, 1e-170, 1.0, 1e160, 1e300 })
  {
    Camera c;
    c.position = { 0.0, 0.0, 4.0 * scale };
    c.focalPoint = { 0.0, 0.0, 0.0 };
    c.viewUp = { 0.0, scale, 0.0 };
    c.width = 8;
    c.height = 8;
    const glm::dvec3 d = c.Direction();
    EXPECT_TRUE(IsUnit(d)) << "scale " << scale << ": " << d.x << " " << d.y << " " << d.z;
    EXPECT_EQ(d.z, -1.0) << scale;
    for (bool parallel : { false, true })
    {
      c.parallel = parallel;
      c.parallelScale = scale;
      glm::dvec3 o, r;
      c.Ray(1, 6, o, r);
      EXPECT_TRUE(IsUnit(r)) << "scale " << scale << " parallel " << parallel;
      PixelRay(c, 1.5, 6.5, o, r);
      EXPECT_TRUE(IsUnit(r)) << "PixelRay, scale " << scale << " parallel " << parallel;
    }
  }
}

// issue 14: gumReferenceRenderer with 30000^2 or 65536^2 pixels aborted (bad_alloc) while
// allocating its images; the size is now checked before anything is allocated
TEST(RobustnessFindings, ReferenceImageSizeIsBoundedBeforeAllocating)
{
  TetMeshData d = test::TwoTets();
  TetMesh m = d.View();
  ReferenceRenderer r(m, ScalarView(d.scalars.data(), d.NumberOfPoints()));
  ASSERT_TRUE(r.Prepare().IsOk());
  for (int side : { 30000, 65536 })
  {
    ReferenceImage image;
    const Status st = r.Render(TopCamera(side, side), Fog(), image);
    EXPECT_EQ(st.code, Status::Code::Error) << side;
    EXPECT_NE(st.message.find("limit of 268435456 pixels"), std::string::npos) << st.message;
    EXPECT_TRUE(image.rgba.empty());
  }
  EXPECT_FALSE(CheckReferenceImageSize(16385, 16384).HasResult());
  EXPECT_TRUE(CheckReferenceImageSize(16384, 16384).HasResult());
  // a long thin image under the limit renders
  ReferenceImage thin;
  EXPECT_TRUE(r.Render(TopCamera(30000, 2), Fog(), thin).IsOk());
  EXPECT_EQ(thin.rgba.size(), std::size_t(30000) * 2 * 4);
}

// issue 14: the reference renderer drew the imaginary cells of a convexified mesh; skipped
// cells are walked through but not integrated, so the image is that of the other cells alone
TEST(RobustnessFindings, SkippedCellsAreWalkedThroughNotIntegrated)
{
  TetMeshData both = test::TwoTets();
  TetMeshData first = both;
  first.tets.resize(4); // cell 0 alone
  TetMesh mBoth = both.View();
  TetMesh mFirst = first.View();
  ReferenceRenderer rBoth(mBoth, ScalarView(both.scalars.data(), both.NumberOfPoints()));
  ReferenceRenderer rFirst(mFirst, ScalarView(first.scalars.data(), first.NumberOfPoints()));
  ASSERT_TRUE(rBoth.Prepare().IsOk());
  ASSERT_TRUE(rFirst.Prepare().IsOk());
  const std::vector<std::uint8_t> skip{ 0, 1 };
  rBoth.SetSkippedCells(skip.data());
  const Camera c = TopCamera(24, 24);
  ReferenceImage a, b, all;
  ASSERT_TRUE(rBoth.Render(c, Fog(), a).IsOk());
  ASSERT_TRUE(rFirst.Render(c, Fog(), b).IsOk());
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  double maxDifference = 0.0;
  for (std::size_t k = 0; k < a.rgba.size(); ++k)
  {
    maxDifference = std::max(maxDifference, double(std::abs(a.rgba[k] - b.rgba[k])));
  }
  EXPECT_LT(maxDifference, 1e-6);
  // and without the flags cell 1 shows: the comparison can fail
  rBoth.SetSkippedCells(nullptr);
  ASSERT_TRUE(rBoth.Render(c, Fog(), all).IsOk());
  double shown = 0.0;
  for (std::size_t k = 3; k < all.rgba.size(); k += 4)
  {
    shown = std::max(shown, double(all.rgba[k] - b.rgba[k]));
  }
  EXPECT_GT(shown, 0.05);
}
