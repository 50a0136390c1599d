// SPDX-License-Identifier: BSD-3-Clause
// Tests of gum::ReferenceRenderer with shaders whose ray integral is known in closed form:
// constant extinction (alpha = 1 - exp(-tau L) per pixel, L the ray's length in the mesh) and
// pure emission of the scalar (colour = integral of s along the ray).
#include "RayTestSupport.h"
#include "TestMeshes.h"

#include "gum/Camera.h"
#include "gum/Generators.h"
#include "gum/ReferenceRenderer.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace gum;

namespace
{
constexpr double Inf = std::numeric_limits<double>::infinity();

/// Constant extinction tau and colour c: C = c (1 - exp(-tau l)), alpha = 1 - exp(-tau l).
class ConstantExtinctionShader : public SegmentShader
{
public:
  ConstantExtinctionShader(double tau, glm::dvec3 color) : Tau(tau), Color(color) {}
  SegmentRGBA Shade(double, double, double length) const override
  {
    SegmentRGBA r;
    r.alpha = -std::expm1(-this->Tau * length);
    r.color = this->Color * r.alpha;
    return r;
  }
  double Tau;
  glm::dvec3 Color;
};

/// No absorption; red = integral of s along the segment, green = length.
class EmitScalarShader : public SegmentShader
{
public:
  SegmentRGBA Shade(double sf, double sb, double length) const override
  {
    SegmentRGBA r;
    r.color = glm::dvec3(0.5 * (sf + sb) * length, length, 0.0);
    return r;
  }
};

class StopAfter : public ProgressVisitor
{
public:
  explicit StopAfter(int calls) : Calls(calls) {}
  bool Progress(double) override { return --this->Calls > 0; }
  int Calls;
};

Camera HeatSinkCamera(bool parallel)
{
  Camera c;
  c.position = { 9.0, -6.0, 7.5 };
  c.focalPoint = { 2.0, 2.0, 1.4 };
  c.viewUp = { 0.0, 0.0, 1.0 };
  c.parallel = parallel;
  c.viewAngle = 30.0;
  c.parallelScale = 3.0;
  c.width = 48;
  c.height = 40;
  return c;
}
} // namespace

TEST(ReferenceRenderer, ConstantExtinctionIsExactPerPixelOnHeatSink)
{
  GeneratorOptions o;
  o.targetCells = 15000;
  TetMeshData d;
  ASSERT_TRUE(GenerateHeatSink(o, d).HasResult());
  TetMesh m = d.View();
  ASSERT_TRUE(m.BuildAdjacency().IsOk());
  ReferenceRenderer r(m, ScalarView(d.scalars.data(), d.NumberOfPoints()));
  ASSERT_TRUE(r.Prepare().IsOk());
  const ConstantExtinctionShader shader(0.8, { 0.2, 0.5, 1.0 });
  for (bool parallel : { true, false })
  {
    const Camera camera = HeatSinkCamera(parallel);
    ReferenceImage image;
    ASSERT_TRUE(r.Render(camera, shader, image).IsOk());
    ASSERT_EQ(image.rgba.size(), std::size_t(48 * 40 * 4));
    EXPECT_EQ(image.statistics.rays, 48 * 40);
    int hit = 0, reentered = 0;
    double worst = 0.0;
    for (int j = 0; j < camera.height; ++j)
    {
      for (int i = 0; i < camera.width; ++i)
      {
        glm::dvec3 origin, direction;
        camera.Ray(i, j, origin, direction);
        const double length =
          test::LengthFromCrossings(test::BoundaryCrossings(m, origin, direction), 0.0, Inf);
        const double alpha = -std::expm1(-0.8 * length);
        const float* px = &image.rgba[4 * (i + camera.width * j)];
        worst = std::max(worst, std::abs(px[3] - alpha));
        EXPECT_NEAR(px[3], alpha, 2e-7) << "pixel " << i << " " << j;
        EXPECT_NEAR(px[0], 0.2 * alpha, 2e-7);
        EXPECT_NEAR(px[1], 0.5 * alpha, 2e-7);
        EXPECT_NEAR(px[2], 1.0 * alpha, 2e-7);
        hit += length > 0.0;
        std::vector<RaySegment> seg;
        WalkStatistics stats;
        r.Walker().Walk(origin, direction, 0.0, Inf, seg, &stats);
        reentered += stats.entries > 1;
      }
    }
    EXPECT_GT(hit, 600) << (parallel ? "ortho" : "perspective");
    EXPECT_GT(reentered, 100) << "rays through the fins leave and re-enter the mesh";
    std::printf("heat sink %s: %d hit pixels, %d re-entering, worst alpha error %.2e\n",
      parallel ? "ortho" : "perspective", hit, reentered, worst);
  }
}

TEST(ReferenceRenderer, EmissionOfLinearScalarOnBlock)
{
  // s = x + 2y + 3z on the block [0,4] x [0,3] x [0,2]: the ray integral of s is the length
  // inside times s at the chord's midpoint
  TetMeshData d = test::Block(5, 4, 3);
  TetMesh m = d.View();
  ReferenceRenderer r(m, ScalarView(d.scalars.data(), d.NumberOfPoints()));
  ASSERT_TRUE(r.Prepare().IsOk());
  const EmitScalarShader shader;
  for (bool parallel : { true, false })
  {
    Camera c;
    c.position = { -3.0, -4.0, 6.0 };
    c.focalPoint = { 2.0, 1.5, 1.0 };
    c.viewUp = { 0.0, 0.0, 1.0 };
    c.parallel = parallel;
    c.parallelScale = 3.5;
    c.viewAngle = 40.0;
    c.width = 32;
    c.height = 24;
    ReferenceImage image;
    ASSERT_TRUE(r.Render(c, shader, image).IsOk());
    int hit = 0;
    for (int j = 0; j < c.height; ++j)
    {
      for (int i = 0; i < c.width; ++i)
      {
        glm::dvec3 origin, direction;
        c.Ray(i, j, origin, direction);
        double t0 = 0.0, t1 = Inf;
        const double l = test::BoxClip(origin, direction, { 0, 0, 0 }, { 4, 3, 2 }, t0, t1);
        const glm::dvec3 mid = origin + 0.5 * (t0 + t1) * direction;
        const double integral = l > 0.0 ? l * (mid.x + 2.0 * mid.y + 3.0 * mid.z) : 0.0;
        const SegmentRGBA exact = r.IntegrateRay(origin, direction, 0.0, Inf, shader);
        EXPECT_NEAR(exact.color.r, integral, 1e-11 * std::max(1.0, integral));
        EXPECT_NEAR(exact.color.g, l, 1e-12);
        const float* px = &image.rgba[4 * (i + c.width * j)];
        EXPECT_NEAR(px[0], integral, 1e-6 * std::max(1.0, integral));
        EXPECT_EQ(px[3], 0.0f);
        hit += l > 0.0;
      }
    }
    EXPECT_GT(hit, 150);
  }
}

TEST(ReferenceRenderer, RowZeroIsAtTheBottomAndCameraCanBeInside)
{
  TetMeshData d = test::Block(3, 3, 3); // [0, 2]^3
  TetMesh m = d.View();
  ReferenceRenderer r(m, ScalarView(d.scalars.data(), d.NumberOfPoints()));
  ASSERT_TRUE(r.Prepare().IsOk());
  const ConstantExtinctionShader shader(1.0, { 1.0, 1.0, 1.0 });
  // looking down -z at (1, 0, 0) with y up, 8 x 16 pixels of world [0, 2] x [-2, 2]: the
  // block fills the upper half of the image only
  Camera c;
  c.position = { 1.0, 0.0, 5.0 };
  c.focalPoint = { 1.0, 0.0, 0.0 };
  c.viewUp = { 0.0, 1.0, 0.0 };
  c.parallel = true;
  c.parallelScale = 2.0;
  c.width = 8;
  c.height = 16;
  ReferenceImage image;
  ASSERT_TRUE(r.Render(c, shader, image).IsOk());
  for (int j = 0; j < 16; ++j)
  {
    for (int i = 0; i < 8; ++i)
    {
      const float a = image.rgba[4 * (i + 8 * j) + 3];
      if (j < 8)
      {
        EXPECT_EQ(a, 0.0f) << "bottom half (world y < 0) is empty";
      }
      else
      {
        EXPECT_NEAR(a, -std::expm1(-2.0), 1e-7) << "top half: 2 units of material";
      }
    }
  }
  // perspective from inside the block: every ray sees the distance to the exit
  Camera inside;
  inside.position = { 0.7, 0.8, 0.9 };
  inside.focalPoint = { 1.7, 1.3, 1.1 };
  inside.viewUp = { 0.0, 0.0, 1.0 };
  inside.viewAngle = 60.0;
  inside.width = 12;
  inside.height = 10;
  ASSERT_TRUE(r.Render(inside, shader, image).IsOk());
  for (int j = 0; j < inside.height; ++j)
  {
    for (int i = 0; i < inside.width; ++i)
    {
      glm::dvec3 origin, direction;
      inside.Ray(i, j, origin, direction);
      double t0 = 0.0, t1 = Inf;
      const double l = test::BoxClip(origin, direction, { 0, 0, 0 }, { 2, 2, 2 }, t0, t1);
      EXPECT_NEAR(image.rgba[4 * (i + inside.width * j) + 3], -std::expm1(-l), 2e-7);
    }
  }
}

TEST(ReferenceRenderer, RecordedCellsArePixelSegments)
{
  GeneratorOptions o;
  o.targetCells = 3000;
  TetMeshData d;
  ASSERT_TRUE(GenerateTrefoilTube(o, d).HasResult());
  TetMesh m = d.View();
  ReferenceRenderer r(m, ScalarView(d.scalars.data(), d.NumberOfPoints()));
  ASSERT_TRUE(r.Prepare().IsOk());
  Camera c;
  c.position = { 0.5, -9.0, 4.0 };
  c.focalPoint = { 0.0, 0.0, 0.0 };
  c.viewUp = { 0.0, 0.0, 1.0 };
  c.width = 20;
  c.height = 18;
  ReferenceRenderOptions options;
  options.recordCells = true;
  ReferenceImage image;
  ASSERT_TRUE(r.Render(c, ConstantExtinctionShader(1.0, { 1, 1, 1 }), image, options).IsOk());
  ASSERT_EQ(image.cellOffsets.size(), std::size_t(20 * 18 + 1));
  EXPECT_EQ(std::int64_t(image.cells.size()), image.statistics.segments);
  std::vector<RaySegment> seg;
  for (int j = 0; j < c.height; ++j)
  {
    for (int i = 0; i < c.width; ++i)
    {
      r.PixelSegments(c, i, j, seg);
      const std::size_t p = std::size_t(i + c.width * j);
      ASSERT_EQ(std::size_t(image.cellOffsets[p + 1] - image.cellOffsets[p]), seg.size());
      for (std::size_t k = 0; k < seg.size(); ++k)
      {
        EXPECT_EQ(image.cells[image.cellOffsets[p] + k], seg[k].cell);
      }
    }
  }
  EXPECT_GT(image.statistics.hitRays, 50);
  // rendering again gives the same image, bit for bit (parallel rows are independent)
  ReferenceImage again;
  ASSERT_TRUE(r.Render(c, ConstantExtinctionShader(1.0, { 1, 1, 1 }), again).IsOk());
  EXPECT_EQ(again.rgba, image.rgba);
  EXPECT_TRUE(again.cells.empty());
}

TEST(ReferenceRenderer, AbortAndBadInput)
{
  TetMeshData d = test::Block(4, 4, 4);
  TetMesh m = d.View();
  ReferenceRenderer r(m, ScalarView(d.scalars.data(), d.NumberOfPoints()));
  ReferenceImage image;
  const ConstantExtinctionShader shader(1.0, { 1, 1, 1 });
  Camera c;
  c.position = { 1.5, 1.5, 9.0 };
  c.focalPoint = { 1.5, 1.5, 0.0 };
  c.width = 16;
  c.height = 64;
  EXPECT_EQ(r.Render(c, shader, image).code, Status::Code::Error) << "not prepared";
  ASSERT_TRUE(r.Prepare().IsOk());
  StopAfter stop(2); // the renderer reports at least at the start and at the end
  EXPECT_EQ(r.Render(c, shader, image, {}, &stop).code, Status::Code::Aborted);
  EXPECT_TRUE(image.rgba.empty());
  Camera bad = c;
  bad.focalPoint = bad.position;
  EXPECT_EQ(r.Render(bad, shader, image).code, Status::Code::Error);
  bad = c;
  bad.width = 0;
  EXPECT_EQ(r.Render(bad, shader, image).code, Status::Code::Error);
  bad = c;
  bad.viewUp = glm::dvec3(0.0, 0.0, 1.0); // parallel to the view direction
  EXPECT_EQ(r.Render(bad, shader, image).code, Status::Code::Error);

  std::vector<double> s = d.scalars;
  s[5] = std::nan("");
  ReferenceRenderer nan(m, ScalarView(s.data(), Index(s.size())));
  const Status st = nan.Prepare();
  EXPECT_EQ(st.code, Status::Code::Error);
  EXPECT_NE(st.message.find("point 5"), std::string::npos) << st.message;
  ReferenceRenderer shortArray(m, ScalarView(s.data(), Index(s.size()) - 1));
  EXPECT_EQ(shortArray.Prepare().code, Status::Code::Error);
}

TEST(ReferenceRenderer, PixelRayGeneralisesCameraRay)
{
  for (bool parallel : { true, false })
  {
    Camera c = HeatSinkCamera(parallel);
    for (int j : { 0, 7, 39 })
    {
      for (int i : { 0, 13, 47 })
      {
        glm::dvec3 o1, d1, o2, d2;
        c.Ray(i, j, o1, d1);
        PixelRay(c, i + 0.5, j + 0.5, o2, d2);
        EXPECT_EQ(o1, o2);
        EXPECT_EQ(d1, d2);
      }
    }
    // pixel (1, 1) of the same view at twice the resolution has its centre at 1.5 / (2 w):
    // the point (0.75, 0.75) of this image
    glm::dvec3 o1, d1, o2, d2;
    Camera twice = c;
    twice.width = 2 * c.width;
    twice.height = 2 * c.height;
    twice.Ray(1, 1, o2, d2);
    PixelRay(c, 0.75, 0.75, o1, d1);
    EXPECT_NEAR(glm::length(o1 - o2), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(d1 - d2), 0.0, 1e-12);
  }
  // a render with the corner offset sees the rays of the corners
  TetMeshData d = test::Block(3, 3, 3);
  TetMesh m = d.View();
  ReferenceRenderer r(m, ScalarView(d.scalars.data(), d.NumberOfPoints()));
  ASSERT_TRUE(r.Prepare().IsOk());
  Camera c;
  c.position = { 1.3, 0.9, 6.0 };
  c.focalPoint = { 0.9, 1.1, 0.0 };
  c.viewUp = { 0.0, 1.0, 0.0 };
  c.width = 9;
  c.height = 7;
  ReferenceRenderOptions corner;
  corner.pixelOffset[0] = corner.pixelOffset[1] = 0.0;
  const EmitScalarShader shader;
  ReferenceImage image;
  ASSERT_TRUE(r.Render(c, shader, image, corner).IsOk());
  for (int j = 0; j < c.height; ++j)
  {
    for (int i = 0; i < c.width; ++i)
    {
      glm::dvec3 o, dir;
      PixelRay(c, i, j, o, dir);
      EXPECT_NEAR(image.rgba[4 * (i + c.width * j)],
        float(r.IntegrateRay(o, dir, 0.0, Inf, shader).color.r), 1e-5);
    }
  }
}
