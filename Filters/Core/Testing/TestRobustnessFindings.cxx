// SPDX-License-Identifier: BSD-3-Clause
// Regression tests of issue 14's findings in the core (the outside trial of malformed and
// extreme input): each reproduces one finding and failed before its fix.
#include "TestMeshes.h"

#include "gum/Camera.h"
#include "gum/ConvexHull.h"
#include "gum/Convexify.h"
#include "gum/ReferenceRenderer.h"
#include "gum/MeshProperties.h"
#include "gum/PreIntegrationTable.h"
#include "gum/Predicates.h"
#include "gum/SegmentIntegrator.h"
#include "gum/TetGenRunner.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

using namespace gum;

namespace
{
double MaxChannel(const glm::dvec3& v)
{
  return std::max(std::abs(v.x), std::max(std::abs(v.y), std::abs(v.z)));
}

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

// issue 14: gumConvexify said "all points are coplanar" for a convex mesh scaled by 1e-150 or
// two tets at 1e150 (the hull's volume under- or overflowed), and TetGen crashed on the heat
// sink scaled by 1e-100 or 1e100 (tolerances not relative to the mesh): the hull's volume is
// now taken at a power-of-two scale, and TetGen runs on the mesh scaled to about unit size
TEST(RobustnessFindings, ConvexifyAtExtremeScales)
{
  const TetMeshData unit = test::Generated(GenerateHeatSink, 800);
  ConvexifyOptions options;
  options.timeLimitSeconds = 20.0;
  options.memoryLimitMiB = 2048.0;
  ConvexifyResult reference;
  {
    TetMeshData copy = unit;
    TetMesh m = copy.View();
    ASSERT_TRUE(Convexify(m, options, reference).HasResult());
  }
  ASSERT_GT(reference.NumberOfImaginaryCells(), 0);
  for (double scale : { 1e-150, 1e-100, 1e100, 1e150 })
  {
    TetMeshData d = unit;
    for (double& x : d.points)
    {
      x *= scale;
    }
    TetMesh m = d.View();
    ConvexifyResult r;
    const Status st = Convexify(m, options, r);
    EXPECT_TRUE(st.HasResult()) << "scale " << scale << ": " << st.message;
    EXPECT_EQ(r.NumberOfImaginaryCells(), reference.NumberOfImaginaryCells()) << scale;
    EXPECT_EQ(r.NumberOfNewPoints(), reference.NumberOfNewPoints()) << scale;

    // two tets: convex, so the hull alone decides
    TetMeshData two = test::TwoTets();
    for (double& x : two.points)
    {
      x *= scale;
    }
    ConvexHullResult hull;
    const Status h = ComputeConvexHull(two.View().Points(), {}, hull);
    EXPECT_TRUE(h.IsOk()) << "scale " << scale << ": " << h.message;
    EXPECT_EQ(hull.vertices.size(), 5u);
    TetMesh twoMesh = two.View();
    ConvexifyResult tr;
    const Status ts = Convexify(twoMesh, options, tr);
    EXPECT_TRUE(ts.HasResult()) << "scale " << scale << ": " << ts.message;
    EXPECT_TRUE(tr.alreadyConvex) << scale;
  }
  // the scale TetGen sees: exact powers of two, none near unit size
  TetGenPlc plc;
  plc.points = { 0.0, 1e-100, 3.0 };
  EXPECT_EQ(TetGenScaleExponent(plc), 0) << "about unit size: left alone";
  plc.points = { 0.0, 1e-100, 3e-100 };
  EXPECT_EQ(TetGenScaleExponent(plc), std::ilogb(3e-100));
  plc.points = { 0.0, -5e120 };
  EXPECT_EQ(TetGenScaleExponent(plc), std::ilogb(5e120));
}

// issue 14: gumConvexify with TetGen in this process (child process off) on interpenetrating
// tets: TetGen corrupted its heap ("free(): invalid pointer" in its memory pool's destructor)
// and took the process down. In this process nothing can bound or contain it, so crossing
// boundary triangles are an error before it runs; in the child process TetGen's own error.
TEST(RobustnessFindings, InProcessTetGenIsNotRunOnACrossingBoundary)
{
  TetMeshData d;
  d.points = { 0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0, 2, 0.2, 0.2, 0.2, 2.2, 0.2, 0.2, 0.2, 2.2, 0.2, 0.2,
    0.2, 2.2 };
  d.tets = { 0, 1, 2, 3, 4, 5, 6, 7 };
  ConvexifyOptions options;
  options.timeLimitSeconds = 20.0;
  options.memoryLimitMiB = 2048.0;
  for (bool isolate : { false, true })
  {
    options.isolate = isolate;
    TetMesh m = d.View();
    ConvexifyResult r;
    const Status st = Convexify(m, options, r);
    EXPECT_EQ(st.code, Status::Code::Error) << isolate;
    EXPECT_EQ(r.NumberOfImaginaryCells(), 0);
    EXPECT_EQ(
      st.message.find("pairs of boundary triangles intersect") != std::string::npos, !isolate)
      << st.message;
  }
  // a valid non-convex boundary (the heat sink: triangles sharing edges and vertices, coplanar
  // neighbours) passes the check and is convexified in this process
  TetMeshData sink = test::Generated(GenerateHeatSink, 800);
  TetMesh m = sink.View();
  ConvexifyResult r;
  options.isolate = false;
  const Status st = Convexify(m, options, r);
  EXPECT_TRUE(st.HasResult()) << st.message;
  EXPECT_GT(r.NumberOfImaginaryCells(), 0);
}

// issue 14: gumReferenceRenderer gave a blank image without a message for point scalars
// x 1e307 (transfer function left on the unit range): each cell's gradient g (and g . x) went
// beyond DBL_MAX, the scalar at the ray's entry and exit came out NaN and every segment
// transparent. Where the gradient form overflows the scalar now comes from the barycentric
// coordinates, so it is the linear interpolant, finite and within the cell's vertex values.
TEST(RobustnessFindings, ScalarsNearTheLargestDoubleStayFinite)
{
  const double big = 8e307; // the largest vertex scalar is 2 big = 1.6e308 < DBL_MAX
  TetMeshData unit = test::TwoTets();
  for (double& x : unit.points)
  {
    x *= 0.01; // cells of size 0.01: gradients 100 times the scalars
  }
  TetMeshData large = unit;
  for (double& s : large.scalars)
  {
    s *= big;
  }
  TetMesh mUnit = unit.View();
  TetMesh mLarge = large.View();
  // the gradient form does overflow here (the test exercises the fallback)
  TetMesh functions = large.View();
  ASSERT_TRUE(
    functions.BuildLinearFunctions(ScalarView(large.scalars.data(), large.NumberOfPoints()))
      .HasResult());
  const glm::dvec3 inside(0.003, 0.002, 0.004);
  EXPECT_FALSE(
    std::isfinite(glm::dot(functions.CellGradient(0), inside) + functions.CellOffset(0)));

  ReferenceRenderer rUnit(mUnit, ScalarView(unit.scalars.data(), unit.NumberOfPoints()));
  ReferenceRenderer rLarge(mLarge, ScalarView(large.scalars.data(), large.NumberOfPoints()));
  ASSERT_TRUE(rUnit.Prepare().IsOk());
  ASSERT_TRUE(rLarge.Prepare().IsOk());
  const glm::dvec3 points[] = { inside, { 0.001, 0.001, 0.001 }, { 0.0, 0.0, 0.0 },
    { 0.002, 0.002, 0.0049 } };
  for (const glm::dvec3& x : points)
  {
    const double u = rUnit.ScalarAt(0, x);
    const double l = rLarge.ScalarAt(0, x);
    EXPECT_TRUE(std::isfinite(l)) << x.x << " " << x.y << " " << x.z;
    EXPECT_NEAR(l / big, u, 1e-12) << x.x << " " << x.y << " " << x.z;
  }
  const glm::dvec3 far(0.007, 0.008, 0.009); // in cell 1 (beyond the plane x + y + z = 0.01)
  EXPECT_NEAR(rLarge.ScalarAt(1, far) / big, rUnit.ScalarAt(1, far), 1e-12);

  // a ray through both cells: every segment's scalars finite and the unit ones times `big`
  struct Recorder : SegmentShader
  {
    mutable std::vector<double> values;
    SegmentRGBA Shade(double sf, double sb, double) const override
    {
      this->values.push_back(sf);
      this->values.push_back(sb);
      return SegmentRGBA();
    }
  } recUnit, recLarge;
  const glm::dvec3 origin(0.0041, 0.0043, -1.0), direction(0.0, 0.0, 1.0);
  rUnit.IntegrateRay(origin, direction, 0.0, 10.0, recUnit);
  rLarge.IntegrateRay(origin, direction, 0.0, 10.0, recLarge);
  ASSERT_EQ(recUnit.values.size(), 4u) << "two cells crossed";
  ASSERT_EQ(recLarge.values.size(), recUnit.values.size());
  for (std::size_t k = 0; k < recUnit.values.size(); ++k)
  {
    EXPECT_TRUE(std::isfinite(recLarge.values[k])) << k;
    EXPECT_NEAR(recLarge.values[k] / big, recUnit.values[k], 1e-12) << k;
  }
}

// the same finding, second cause: SplitSegment refused segment scalars beyond 1e300 ("segment
// scalar beyond 1e300"), which the renderer's shader turns into a transparent segment. Any
// finite scalars are split now; a span beyond DBL_MAX is taken at half scale.
TEST(RobustnessFindings, SegmentsOfAnyFiniteScalarAreSplit)
{
  TransferFunction tf;
  ASSERT_TRUE(tf.Set({ { -1.0, glm::dvec3(1.0, 0.0, 0.0) }, { 1.0, glm::dvec3(0.0, 0.0, 1.0) } },
                  { { -1.0, 0.5 }, { 1.0, 2.0 } }, ColorKind::NonAssociated)
                .IsOk());
  std::vector<SegmentPiece> pieces;
  const double huge = 1.5e308; // sb - sf = 3e308 overflows
  ASSERT_TRUE(SplitSegment(tf, -huge, huge, pieces).IsOk());
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_EQ(pieces[0].omega0, 0.0);
  EXPECT_NEAR(pieces[0].omega1, 0.5, 1e-15) << "the nodes at +-1 sit in the middle";
  EXPECT_NEAR(pieces[1].omega1, 0.5, 1e-15);
  EXPECT_EQ(pieces[2].omega1, 1.0);
  EXPECT_EQ(pieces[0].extinction0, 0.5);
  EXPECT_EQ(pieces[2].extinction1, 2.0);
  // a segment wholly beyond the last node integrates the constant end value
  SegmentIntegrationResult r;
  ASSERT_TRUE(IntegrateSegment(tf, 1e307, 1.7e308, 0.5, SegmentIntegrationOptions(), r).IsOk());
  EXPECT_NEAR(r.rgba.alpha, -std::expm1(-2.0 * 0.5), 1e-12);
  EXPECT_FALSE(SplitSegment(tf, 0.0, std::nan(""), pieces).IsOk());
  EXPECT_FALSE(SplitSegment(tf, 0.0, HUGE_VAL, pieces).IsOk());
}

// issue 14: gumPreIntegrationTable with 4096 nodes (2D) and a huge length did not finish in
// 120 s: every entry was integrated on panels of depth 1 up to the truncation depth 64. The
// tables' panels are graded beyond depth 4 (SegmentIntegrationOptions::gradedPanels): a deep
// segment costs about 17 Gauss panels instead of 64, at an error below 1e-11 of the largest
// colour (not a timed test: the integrand evaluations are counted)
TEST(RobustnessFindings, DeepTableSegmentsTakeGradedPanels)
{
  TransferFunction tf;
  ASSERT_TRUE(
    tf.Set({ { 0.0, glm::dvec3(0.2, 0.3, 0.8) }, { 0.5, glm::dvec3(0.9, 0.9, 0.9) },
             { 1.0, glm::dvec3(0.7, 0.0, 0.1) } },
        { { 0.0, 0.0 }, { 0.3, 0.5 }, { 0.6, 0.1 }, { 1.0, 0.9 } }, ColorKind::NonAssociated)
      .IsOk());
  const SegmentIntegrationOptions table = TableIntegrationOptions();
  SegmentIntegrationOptions even = table;
  even.gradedPanels = false;
  for (double length : { 1.0, 8.0, 30.0, 300.0, 1e6, 1e12 })
  {
    for (const auto& [sf, sb] : { std::pair(0.0, 1.0), std::pair(1.0, 0.0), std::pair(0.45, 0.4) })
    {
      SegmentIntegrationResult exact, graded, uniform;
      ASSERT_TRUE(IntegrateSegment(tf, sf, sb, length, SegmentIntegrationOptions(), exact).IsOk());
      ASSERT_TRUE(IntegrateSegment(tf, sf, sb, length, table, graded).IsOk());
      ASSERT_TRUE(IntegrateSegment(tf, sf, sb, length, even, uniform).IsOk());
      const double error = MaxChannel(graded.rgba.color - exact.rgba.color);
      EXPECT_LT(error, 1e-11) << length << " " << sf << " " << sb;
      EXPECT_EQ(graded.rgba.alpha, exact.rgba.alpha);
      if (exact.opticalDepth <= 4.0)
      {
        // shallow segments: the same panels, bit for bit
        EXPECT_EQ(graded.rgba.color, uniform.rgba.color) << length << " " << sf << " " << sb;
      }
      if (exact.opticalDepth > 64.0)
      {
        // as deep as the truncation: 64 panels of 7 evaluations without grading
        EXPECT_GE(uniform.evaluations, 7 * 64) << length;
        EXPECT_LE(graded.evaluations, 7 * 20) << length << " " << sf << " " << sb;
      }
    }
  }
}

TEST(RobustnessFindings, NonFiniteCoordinatesHaveNoOrientation)
{
  // gumMeshProperties on a mesh with a NaN point ended the process: CGAL's exact fallback of
  // the orientation predicate asserts on NaN and Inf ("Creating an Mpzf from infinity or NaN",
  // an exception through gum's no-throw core; found by the sanitizer driver of the VTK filters)
  const glm::dvec3 o(0.0), x(1.0, 0.0, 0.0), y(0.0, 1.0, 0.0), z(0.0, 0.0, 1.0);
  EXPECT_EQ(Orient3D(o, x, y, z), 1) << "the predicate itself still works";
  for (const double bad : { std::nan(""), HUGE_VAL, -HUGE_VAL })
  {
    EXPECT_EQ(Orient3D(o, x, y, glm::dvec3(bad, 1.0, 1.0)), 0);
    EXPECT_EQ(Orient3D(glm::dvec3(0.0, bad, 0.0), x, y, z), 0);
    EXPECT_EQ(Orient2D(0.0, 0.0, 1.0, 0.0, 0.0, bad), 0);
    TetMeshData d = test::TwoTets();
    d.points[3 * 4] = bad;
    TetMesh m = d.View();
    MeshPropertiesResult r;
    const Status st = ComputeMeshProperties(m, ScalarView(), {}, r);
    EXPECT_TRUE(st.HasResult()) << st.message;
    EXPECT_EQ(r.numberOfDegenerateCells, 1) << "the cell with the bad point counts as flat";
  }
}
