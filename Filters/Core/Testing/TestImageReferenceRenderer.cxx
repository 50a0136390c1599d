// SPDX-License-Identifier: BSD-3-Clause
// Tests of gum::ImageReferenceRenderer (the image-data reference, thesis §2.4, §5.1): a field
// linear in space against the closed form of gum::linear, a narrow tent against brute-force
// fine-step quadrature, rays along voxel faces and through voxel corners, both projections
// against the analytic chord of a homogeneous box, both opacity conventions, bad input.
#include "TransferFunctionTestSupport.h"

#include "gum/Camera.h"
#include "gum/ImageReferenceRenderer.h"
#include "gum/LinearPieceIntegral.h"
#include "gum/ReferenceRenderer.h"
#include "gum/SegmentIntegrator.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <vector>

using namespace gum;

namespace
{
constexpr double Inf = std::numeric_limits<double>::infinity();

/// An owning float64 grid filled by f(x, y, z) at the points.
template <typename F>
ImageBuffer<double> Grid(std::array<std::int64_t, 3> dims, std::array<double, 3> origin,
  std::array<double, 3> spacing, F&& f)
{
  ImageBuffer<double> b;
  b.geometry.dimensions = dims;
  b.geometry.origin = origin;
  b.geometry.spacing = spacing;
  b.values.resize(std::size_t(dims[0] * dims[1] * dims[2]));
  for (std::int64_t k = 0; k < dims[2]; ++k)
  {
    for (std::int64_t j = 0; j < dims[1]; ++j)
    {
      for (std::int64_t i = 0; i < dims[0]; ++i)
      {
        b.values[std::size_t(b.geometry.Index(i, j, k))] =
          f(origin[0] + i * spacing[0], origin[1] + j * spacing[1], origin[2] + k * spacing[2]);
      }
    }
  }
  return b;
}

/// The ray's interval inside the box [lo, hi] (slab test), false when it misses.
bool Chord(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo, const glm::dvec3& hi,
  double& t0, double& t1)
{
  t0 = 0.0;
  t1 = Inf;
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] == 0.0)
    {
      if (o[a] < lo[a] || o[a] > hi[a])
      {
        return false;
      }
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 > t0;
}

/**
 * Brute force: the ray integral by `steps` midpoint steps of the field sampled with ScalarAt
 * (post-classification with each step integrated as homogeneous): converges as 1/steps^2.
 */
SegmentRGBA BruteForce(const ImageReferenceRenderer& r, const TransferFunction& tf,
  const glm::dvec3& o, const glm::dvec3& d, double t0, double t1, int steps)
{
  SegmentRGBA out;
  const double h = (t1 - t0) / steps;
  const double speed = glm::length(d);
  double depth = 0.0;
  for (int n = 0; n < steps; ++n)
  {
    const double s = r.ScalarAt(o + (t0 + (n + 0.5) * h) * d);
    const double tau = tf.Extinction(s);
    const double a = -std::expm1(-tau * h * speed);
    const glm::dvec3 c = tf.GetColorKind() == ColorKind::Associated
      ? tf.Color(s) * (tau > 0.0 ? a / tau : h * speed)
      : tf.Color(s) * a;
    out.color += std::exp(-depth) * c;
    depth += tau * h * speed;
  }
  out.alpha = -std::expm1(-depth);
  return out;
}

double MaxDifference(const SegmentRGBA& a, const SegmentRGBA& b)
{
  const glm::dvec3 d = glm::abs(a.color - b.color);
  return std::max({ d.x, d.y, d.z, std::abs(a.alpha - b.alpha) });
}

/// A ramp over [lo, hi] with a tent of relative width `tent` (of hi - lo) at 0.6.
TransferFunction RampWithTent(double lo, double hi, double tent, double peak, ColorKind kind)
{
  const double w = (hi - lo) * tent;
  const double m = lo + 0.6 * (hi - lo);
  return test::Make(
    { { lo, { 0.1, 0.3, 0.9 } }, { m, { 0.9, 0.8, 0.1 } }, { hi, { 0.9, 0.2, 0.1 } } },
    { { lo, 0.0 }, { m - w / 2, 0.3 }, { m, peak }, { m + w / 2, 0.3 }, { hi, 0.6 } }, kind);
}

/// A smooth field plus a voxel-scale pseudo-random part (so every trilinear term, xyz included,
/// is present in the cells).
double Smooth(double x, double y, double z)
{
  return std::sin(1.3 * x + 0.4) * std::cos(0.9 * y - 0.2) + 0.5 * std::sin(1.7 * z + 0.3 * x) +
    0.3 * std::sin(12.9898 * x + 78.233 * y + 37.719 * z);
}

} // namespace

// The field a x + b y + c z + d is reproduced exactly by trilinear interpolation, so along any
// ray s(t) is linear over the whole chord: the image must equal the closed form of gum::linear
// over the chord (one segment cut at the control points), whether the cells take the linear
// shortcut (gum::IntegrateSegment) or the cubic path.
TEST(ImageReferenceRenderer, LinearFieldMatchesClosedForm)
{
  auto field = [](double x, double y, double z) { return 2.0 * x - 1.0 * y + 3.0 * z + 1.0; };
  const ImageBuffer<double> b = Grid({ 5, 4, 6 }, { -1.0, 0.2, 0.5 }, { 0.5, 0.7, 0.3 }, field);
  const ImageReferenceRenderer r(b.View());
  const glm::dvec3 lo(-1.0, 0.2, 0.5), hi(1.0, 2.3, 2.0);
  for (ColorKind kind : { ColorKind::NonAssociated, ColorKind::Associated })
  {
    const TransferFunction tf = RampWithTent(-3.0, 8.0, 0.01, 4.0, kind);
    const auto points = MakeControlPoints<double>(tf);
    for (bool shortcut : { true, false })
    {
      ImageReferenceOptions options;
      options.linearShortcut = shortcut;
      double worst = 0.0;
      for (int n = 0; n < 40; ++n)
      {
        const glm::dvec3 o(-3.0 + 0.11 * n, -2.0 + 0.07 * n, 4.0 - 0.05 * n);
        const glm::dvec3 target(0.3 * std::sin(n), 1.2 + 0.5 * std::cos(0.7 * n), 1.2);
        const glm::dvec3 d = glm::normalize(target - o);
        double t0, t1;
        ASSERT_TRUE(Chord(o, d, lo, hi, t0, t1));
        const glm::dvec3 xa = o + t0 * d, xb = o + t1 * d;
        const auto expected = linear::IntegrateAcrossControlPoints<double>(points.data(),
          int(points.size()), field(xa.x, xa.y, xa.z), field(xb.x, xb.y, xb.z), t1 - t0,
          kind == ColorKind::Associated, 1000);
        ImageRayStatistics stats;
        const SegmentRGBA got = r.IntegrateRay(tf, o, d, 0.0, Inf, options, &stats);
        SegmentRGBA want;
        want.color = expected.color;
        want.alpha = expected.alpha;
        worst = std::max(worst, MaxDifference(got, want));
        EXPECT_GT(stats.cellSegments, 3);
        EXPECT_EQ(stats.linearSegments > 0, shortcut);
        EXPECT_LT(stats.residual, 1e-8);
      }
      // the closed form's own error in double is < 1e-12 (LinearPieceIntegral.h)
      std::printf("linear: shortcut %d worst %.3g\n", int(shortcut), worst);
      EXPECT_LT(worst, 1e-12) << "shortcut " << shortcut;
    }
  }
}

// A tent of 1/1000 of the scalar range on a smooth (non-linear) field: the cubic path with its
// breakpoint crossings against 600000 midpoint steps (their error ~1e-8); the reference's
// residual is reported and tiny. A sampling at 0.01 (a GPU ray caster's step) misses the tent
// and is rejected by the same bound.
TEST(ImageReferenceRenderer, NarrowTentAgainstBruteForce)
{
  const ImageBuffer<double> b = Grid({ 4, 5, 4 }, { 0.0, 0.0, 0.0 }, { 1.0, 0.8, 1.1 }, Smooth);
  const ImageReferenceRenderer r(b.View());
  const TransferFunction tf = RampWithTent(-1.5, 1.5, 0.001, 20.0, ColorKind::NonAssociated);
  const glm::dvec3 lo(0.0), hi(3.0, 3.2, 3.3);
  ImageReferenceOptions options;
  options.linearShortcut = false;
  double worstCoarse = 0.0;
  for (int n = 0; n < 3; ++n)
  {
    const glm::dvec3 o(-1.0, 0.3 + 0.9 * n, -0.5);
    const glm::dvec3 d = glm::normalize(glm::dvec3(3.0, 1.0 - 0.4 * n, 4.0));
    double t0, t1;
    ASSERT_TRUE(Chord(o, d, lo, hi, t0, t1));
    ImageRayStatistics stats;
    const SegmentRGBA got = r.IntegrateRay(tf, o, d, 0.0, Inf, options, &stats);
    const SegmentRGBA brute = BruteForce(r, tf, o, d, t0, t1, 600000);
    std::printf("tent ray %d: |ref - brute| %.3g residual %.3g alpha %.3f\n", n,
      MaxDifference(got, brute), stats.residual, got.alpha);
    EXPECT_LT(MaxDifference(got, brute), 1e-7) << "ray " << n;
    EXPECT_GT(got.alpha, 0.05);
    EXPECT_LT(stats.residual, 1e-9);
    EXPECT_GT(stats.pieces, stats.cellSegments); // the tent's breakpoints cut the cells
    const SegmentRGBA coarse = BruteForce(r, tf, o, d, t0, t1, int((t1 - t0) / 0.01));
    worstCoarse = std::max(worstCoarse, MaxDifference(coarse, got));
  }
  std::printf("step 0.01: %.3g\n", worstCoarse);
  EXPECT_GT(worstCoarse, 1e-7);
}

// A ray exactly on an interior voxel face (and one on a row of grid edges), and a ray through
// voxel corners (the cube diagonal): the cell chosen on a face must not matter, corners must
// not lose or double a part; against brute force and against rays moved by 1e-12.
TEST(ImageReferenceRenderer, RaysAlongFacesAndThroughCorners)
{
  const ImageBuffer<double> b = Grid({ 4, 4, 4 }, { 0.0, 0.0, 0.0 }, { 1.0, 1.0, 1.0 }, Smooth);
  const ImageReferenceRenderer r(b.View());
  const TransferFunction tf = RampWithTent(-1.5, 1.5, 0.05, 3.0, ColorKind::NonAssociated);
  struct Case
  {
    glm::dvec3 o, d, nudge;
    int cells;
  };
  const Case cases[] = {
    { { -1.0, 1.0, 1.5 }, { 1.0, 0.0, 0.0 }, { 0.0, 1e-12, 0.0 }, 3 },      // on the face y = 1
    { { -1.0, 2.0, 1.0 }, { 1.0, 0.0, 0.0 }, { 0.0, -1e-12, 1e-12 }, 3 },   // on an edge row
    { { -1.0, 1.0, 1.0 }, { 1.0, 0.0, 1.0 }, { 0.0, 1e-12, 0.0 }, 1 },      // on y = 1, diagonal
    { { -1.0, -1.0, -1.0 }, { 1.0, 1.0, 1.0 }, { 1e-12, 0.0, -1e-12 }, 3 }, // through corners
  };
  for (const Case& c : cases)
  {
    const glm::dvec3 d = glm::normalize(c.d);
    double t0, t1;
    ASSERT_TRUE(Chord(c.o, d, glm::dvec3(0.0), glm::dvec3(3.0), t0, t1));
    ImageRayStatistics stats;
    const SegmentRGBA got = r.IntegrateRay(tf, c.o, d, 0.0, Inf, {}, &stats);
    const SegmentRGBA moved = r.IntegrateRay(tf, c.o + c.nudge, d, 0.0, Inf, {});
    const SegmentRGBA brute = BruteForce(r, tf, c.o, d, t0, t1, 200000);
    EXPECT_GT(got.alpha, 0.05);
    std::printf(
      "face/corner: moved %.3g brute %.3g\n", MaxDifference(got, moved), MaxDifference(got, brute));
    EXPECT_LT(MaxDifference(got, moved), 1e-9);
    EXPECT_LT(MaxDifference(got, brute), 1e-8);
    EXPECT_EQ(stats.cellSegments, c.cells); // corners and edges add no empty parts
  }
}

// A homogeneous box (constant field, constant extinction): alpha = 1 - exp(-tau L) with L the
// analytic chord of the ray through each pixel centre, orthographic and perspective; Render
// and IntegrateRay agree pixel by pixel.
TEST(ImageReferenceRenderer, OrthographicAndPerspectiveChords)
{
  const ImageBuffer<double> b = Grid({ 6, 5, 7 }, { -1.0, -0.8, -1.2 }, { 0.4, 0.4, 0.4 },
    [](double, double, double) { return 0.5; });
  const ImageReferenceRenderer r(b.View());
  const double tau = 0.7;
  const TransferFunction tf = test::Make({ { 0.0, { 1.0, 0.5, 0.25 } } }, { { 0.0, tau } });
  const glm::dvec3 lo(-1.0, -0.8, -1.2), hi(1.0, 0.8, 1.2);
  for (bool parallel : { true, false })
  {
    Camera cam;
    cam.position = { 2.5, 1.5, 4.0 };
    cam.focalPoint = { 0.0, 0.0, 0.0 };
    cam.viewUp = { 0.0, 1.0, 0.0 };
    cam.parallel = parallel;
    cam.parallelScale = 1.6;
    cam.viewAngle = 40.0;
    cam.width = 24;
    cam.height = 20;
    ImageReferenceImage image;
    ASSERT_TRUE(r.Render(cam, tf, image).IsOk());
    int covered = 0;
    double worst = 0.0;
    for (int j = 0; j < cam.height; ++j)
    {
      for (int i = 0; i < cam.width; ++i)
      {
        glm::dvec3 o, d;
        cam.Ray(i, j, o, d);
        double t0, t1;
        const double chord = Chord(o, d, lo, hi, t0, t1) ? t1 - t0 : 0.0;
        const float* px = image.rgba.data() + 4 * (i + cam.width * j);
        const double alpha = -std::expm1(-tau * chord);
        worst = std::max(worst, std::abs(px[3] - alpha));
        worst = std::max(worst, std::abs(px[0] - alpha)); // colour 1 * alpha
        covered += chord > 0.0 ? 1 : 0;
      }
    }
    std::printf("chord: %d worst %.3g covered %d\n", int(parallel), worst, covered);
    EXPECT_LT(worst, 2e-7) << (parallel ? "parallel" : "perspective"); // float output
    EXPECT_GT(covered, 100);
    EXPECT_EQ(image.statistics.hitRays, covered);
    EXPECT_LT(image.statistics.maxResidual, 1e-9);
  }
}

// The two opacity conventions of the wrappers (gumTransferFunctionAdapter): a slab of the unit
// distance u with opacity o has alpha = o under TRANSMITTANCE (tau = -ln(1 - o) / u) and
// 1 - e^-o under LINEAR_ATTENUATION (tau = o / u). A ray along z through a box of depth u.
TEST(ImageReferenceRenderer, BothOpacityConventions)
{
  const double u = 1.5, o = 0.6;
  const ImageBuffer<double> b = Grid(
    { 3, 3, 4 }, { 0.0, 0.0, 0.0 }, { 1.0, 1.0, 0.5 }, [](double x, double, double) { return x; });
  const ImageReferenceRenderer r(b.View());
  const double taus[2] = { -std::log1p(-o) / u, o / u };
  const double expected[2] = { o, -std::expm1(-o) };
  for (int m = 0; m < 2; ++m)
  {
    const TransferFunction tf = test::Make({ { 0.0, { 1.0, 1.0, 1.0 } } }, { { 0.0, taus[m] } });
    const SegmentRGBA c = r.IntegrateRay(tf, { 0.7, 1.3, -1.0 }, { 0.0, 0.0, 1.0 }, 0.0, Inf, {});
    EXPECT_NEAR(c.alpha, expected[m], 1e-14) << m;
  }
  EXPECT_GT(std::abs(expected[0] - expected[1]), 0.1); // the conventions differ
}

// A voxel with NaN: the cells around it are transparent, the others unchanged (Warning); a
// ray through the NaN cell and a finite one equals the ray started behind the NaN cell.
TEST(ImageReferenceRenderer, NaNVoxelsAreTransparentCells)
{
  ImageBuffer<double> b = Grid({ 3, 3, 3 }, { 0.0, 0.0, 0.0 }, { 1.0, 1.0, 1.0 }, Smooth);
  const ImageBuffer<double> clean = b;
  b.values[0] = std::numeric_limits<double>::quiet_NaN(); // point (0, 0, 0): cell (0, 0, 0)
  const ImageReferenceRenderer r(b.View()), rc(clean.View());
  const TransferFunction tf = RampWithTent(-1.5, 1.5, 0.05, 3.0, ColorKind::NonAssociated);
  const glm::dvec3 d(0.0, 0.0, 1.0);
  ImageRayStatistics stats;
  const SegmentRGBA through = r.IntegrateRay(tf, { 0.4, 0.6, -1.0 }, d, 0.0, Inf, {}, &stats);
  const SegmentRGBA behind = rc.IntegrateRay(tf, { 0.4, 0.6, -1.0 }, d, 2.0, Inf, {});
  EXPECT_EQ(stats.nanSegments, 1);
  EXPECT_LT(MaxDifference(through, behind), 1e-15);
  EXPECT_GT(behind.alpha, 0.01);
  const SegmentRGBA other = r.IntegrateRay(tf, { 1.4, 1.6, -1.0 }, d, 0.0, Inf, {});
  const SegmentRGBA otherClean = rc.IntegrateRay(tf, { 1.4, 1.6, -1.0 }, d, 0.0, Inf, {});
  EXPECT_EQ(MaxDifference(other, otherClean), 0.0);

  Camera cam;
  cam.position = { 1.0, 1.0, 5.0 };
  cam.focalPoint = { 1.0, 1.0, 1.0 };
  cam.parallel = true;
  cam.parallelScale = 1.2;
  cam.width = cam.height = 8;
  ImageReferenceImage image;
  const Status st = r.Render(cam, tf, image);
  EXPECT_EQ(st.code, Status::Code::Warning);
  EXPECT_NE(st.message.find("NaN"), std::string::npos);
  for (float v : image.rgba)
  {
    EXPECT_TRUE(std::isfinite(v));
  }
}

// Empty grid, a volume one voxel thick along an axis, absurd sizes, invalid camera, transfer
// function and options, abort.
TEST(ImageReferenceRenderer, BadInput)
{
  const TransferFunction tf = RampWithTent(0.0, 1.0, 0.05, 3.0, ColorKind::NonAssociated);
  Camera cam;
  cam.position = { 0.5, 0.5, 5.0 };
  cam.focalPoint = { 0.5, 0.5, 0.0 };
  cam.width = cam.height = 8;
  ImageReferenceImage image;

  ImageBuffer<double> empty;
  EXPECT_EQ(ImageReferenceRenderer(empty.View()).Render(cam, tf, image).code, Status::Code::Error);
  EXPECT_TRUE(image.rgba.empty());

  const ImageBuffer<double> flat = Grid({ 5, 5, 1 }, { 0.0, 0.0, 0.0 }, { 0.25, 0.25, 1.0 },
    [](double x, double, double) { return x; });
  const Status st = ImageReferenceRenderer(flat.View()).Render(cam, tf, image);
  EXPECT_EQ(st.code, Status::Code::Warning);
  EXPECT_NE(st.message.find("not a volume"), std::string::npos);
  ASSERT_EQ(image.rgba.size(), 8u * 8u * 4u);
  EXPECT_EQ(*std::max_element(image.rgba.begin(), image.rgba.end()), 0.0f);

  const ImageBuffer<double> cube = Grid(
    { 3, 3, 3 }, { 0.0, 0.0, 0.0 }, { 0.5, 0.5, 0.5 }, [](double x, double, double) { return x; });
  const ImageReferenceRenderer r(cube.View());
  Camera huge = cam;
  huge.width = huge.height = 100000;
  Status big = r.Render(huge, tf, image);
  EXPECT_EQ(big.code, Status::Code::Error);
  EXPECT_NE(big.message.find("larger"), std::string::npos);
  EXPECT_TRUE(image.rgba.empty());

  // a view of a (claimed) 3000^3 volume at 4096^2: 3.7e11 potential cell visits, refused
  // before anything is read
  ImageGrid<double> claimed = cube.View();
  claimed.geometry.dimensions = { 3000, 3000, 3000 };
  claimed.numberOfTuples = std::int64_t(3000) * 3000 * 3000;
  Camera wide = cam;
  wide.width = wide.height = 4096;
  big = ImageReferenceRenderer(claimed).Render(wide, tf, image);
  EXPECT_EQ(big.code, Status::Code::Error);
  EXPECT_NE(big.message.find("bound"), std::string::npos);

  Camera broken = cam;
  broken.focalPoint = broken.position;
  EXPECT_EQ(r.Render(broken, tf, image).code, Status::Code::Error);
  EXPECT_EQ(r.Render(cam, TransferFunction(), image).code, Status::Code::Error);
  ImageReferenceOptions options;
  options.relativeTolerance = 0.0;
  EXPECT_EQ(r.Render(cam, tf, image, options).code, Status::Code::Error);

  class Stop : public ProgressVisitor
  {
  public:
    bool Progress(double) override { return false; }
  } stop;
  EXPECT_EQ(r.Render(cam, tf, image, {}, &stop).code, Status::Code::Aborted);
  EXPECT_TRUE(image.rgba.empty());
}

// Flat isosurfaces on s = x (the isovalue 2 lies on the voxel face x = 2): two-sided colours,
// counted once at the face, semi-transparent and mixed with a homogeneous volume in closed form.
TEST(ImageReferenceRenderer, IsosurfacesOnALinearField)
{
  const ImageBuffer<double> b = Grid(
    { 5, 4, 4 }, { 0.0, 0.0, 0.0 }, { 1.0, 1.0, 1.0 }, [](double x, double, double) { return x; });
  const ImageReferenceRenderer r(b.View());
  const double tau = 0.3;
  const glm::dvec3 cv(0.2, 0.6, 0.4);
  const TransferFunction tf = test::Make({ { 0.0, cv } }, { { 0.0, tau } });
  Isosurface iso;
  iso.value = 2.0;
  iso.colorIncreasing = { 1.0, 0.0, 0.0 };
  iso.colorDecreasing = { 0.0, 0.0, 1.0 };
  ImageReferenceOptions only;
  only.isosurfaces = { iso };
  only.isosurfacesOnly = true;
  for (bool shortcut : { true, false })
  {
    only.linearShortcut = shortcut;
    ImageRayStatistics stats;
    const SegmentRGBA up =
      r.IntegrateRay(tf, { -1.0, 1.5, 1.5 }, { 1.0, 0.0, 0.0 }, 0.0, Inf, only, &stats);
    EXPECT_EQ(stats.isoCrossings, 1);
    EXPECT_EQ(up.alpha, 1.0);
    EXPECT_EQ(up.color, iso.colorIncreasing);
    const SegmentRGBA down =
      r.IntegrateRay(tf, { 6.0, 1.5, 1.5 }, { -1.0, 0.0, 0.0 }, 0.0, Inf, only);
    EXPECT_EQ(down.color, iso.colorDecreasing);
    // oblique, crossing inside a cell
    const SegmentRGBA oblique = r.IntegrateRay(
      tf, { -1.0, 0.2, 0.1 }, glm::normalize(glm::dvec3(1.0, 0.3, 0.2)), 0.0, Inf, only);
    EXPECT_EQ(oblique.color, iso.colorIncreasing);
  }
  // semi-transparent, with the volume: x in [0, 2] volume, the surface, x in [2, 4] volume
  ImageReferenceOptions mixed;
  iso.opacity = 0.5;
  mixed.isosurfaces = { iso };
  const SegmentRGBA c = r.IntegrateRay(tf, { -1.0, 1.5, 1.5 }, { 1.0, 0.0, 0.0 }, 0.0, Inf, mixed);
  const double e = std::exp(-2.0 * tau);
  const glm::dvec3 expected =
    cv * (1.0 - e) + e * 0.5 * iso.colorIncreasing + e * 0.5 * cv * (1.0 - e);
  EXPECT_LT(glm::length(c.color - expected), 1e-12);
  EXPECT_NEAR(c.alpha, 1.0 - 0.5 * e * e, 1e-12);
  // unsorted or invalid isosurfaces are an Error
  Camera cam;
  cam.position = { 2.0, 1.5, 9.0 };
  cam.focalPoint = { 2.0, 1.5, 1.5 };
  cam.width = cam.height = 4;
  ImageReferenceImage image;
  Isosurface other = iso;
  other.value = 1.0;
  mixed.isosurfaces = { iso, other };
  EXPECT_EQ(r.Render(cam, tf, image, mixed).code, Status::Code::Error);
  other.opacity = 2.0;
  mixed.isosurfaces = { other };
  EXPECT_EQ(r.Render(cam, tf, image, mixed).code, Status::Code::Error);
}

// Shaded isosurfaces (thesis §5.1, gum::ShadeIsosurface) on s = x y (bilinear: the trilinear
// interpolant is exact), spacing (0.5, 1, 1): the crossing of s = 2.4 on the ray y = 1.5 along
// +x lies at x = 1.6 with gradient (1.5, 1.6, 0); the colour against Blinn-Phong written out
// here, two lights; a zero gradient faces the light; bad coefficients are an Error.
TEST(ImageReferenceRenderer, ShadedIsosurfaceAtTheExactCrossing)
{
  const ImageBuffer<double> b = Grid({ 9, 4, 3 }, { 0.0, 0.0, 0.0 }, { 0.5, 1.0, 1.0 },
    [](double x, double y, double) { return x * y; });
  const ImageReferenceRenderer r(b.View());
  const TransferFunction tf = test::Make({ { 0.0, glm::dvec3(1.0) } }, { { 0.0, 0.0 } });
  Isosurface iso;
  iso.value = 2.4;
  iso.colorIncreasing = { 0.9, 0.5, 0.2 };
  ImageReferenceOptions o;
  o.isosurfaces = { iso };
  o.isosurfacesOnly = true;
  o.lighting.enabled = true;
  o.lighting.ambient = 0.2;
  o.lighting.diffuse = 0.7;
  o.lighting.specular = 0.4;
  o.lighting.specularPower = 12.0;
  ShadingLight a, c;
  a.direction = glm::normalize(glm::dvec3(-1.0, 0.5, 2.0));
  a.diffuse = { 1.0, 0.9, 0.8 };
  a.specular = { 0.5, 0.5, 0.5 };
  c.direction = glm::normalize(glm::dvec3(0.3, -1.0, 0.2));
  o.lighting.lights = { a, c };
  const glm::dvec3 dir(1.0, 0.0, 0.0);
  const SegmentRGBA lit = r.IntegrateRay(tf, { -1.0, 1.5, 0.5 }, dir, 0.0, Inf, o);
  const glm::dvec3 n = glm::normalize(glm::dvec3(1.5, 1.6, 0.0));
  const glm::dvec3 v = -dir;
  glm::dvec3 expected = 0.2 * iso.colorIncreasing;
  for (const ShadingLight& l : { a, c })
  {
    const glm::dvec3 h = glm::normalize(l.direction + v);
    expected += 0.7 * std::abs(glm::dot(n, l.direction)) * iso.colorIncreasing * l.diffuse +
      0.4 * std::pow(std::abs(glm::dot(n, h)), 12.0) * l.specular;
  }
  EXPECT_LT(glm::length(lit.color - expected), 1e-9);
  EXPECT_EQ(lit.alpha, 1.0);
  // lighting off: the flat colour
  ImageReferenceOptions flat = o;
  flat.lighting.enabled = false;
  EXPECT_EQ(r.IntegrateRay(tf, { -1.0, 1.5, 0.5 }, dir, 0.0, Inf, flat).color, iso.colorIncreasing);
  // a zero gradient counts as facing the light and the eye
  EXPECT_EQ(ShadeIsosurface(o.lighting, iso.colorIncreasing, glm::dvec3(0.0), v),
    0.2 * iso.colorIncreasing + 0.7 * iso.colorIncreasing * a.diffuse + 0.4 * a.specular +
      0.7 * iso.colorIncreasing * c.diffuse + 0.4 * c.specular);
  // invalid lighting is an Error
  Camera cam;
  cam.position = { 2.0, 1.5, 9.0 };
  cam.focalPoint = { 2.0, 1.5, 1.0 };
  cam.width = cam.height = 4;
  ImageReferenceImage image;
  EXPECT_TRUE(r.Render(cam, tf, image, o).HasResult());
  ImageReferenceOptions bad = o;
  bad.lighting.specularPower = -1.0;
  EXPECT_EQ(r.Render(cam, tf, image, bad).code, Status::Code::Error);
  bad = o;
  bad.lighting.lights[0].direction = { 0.0, 0.0, 2.0 };
  EXPECT_EQ(r.Render(cam, tf, image, bad).code, Status::Code::Error);
}

// An opaque isosurface of the smooth (cubic) field: a ray hits it exactly when 30000 samples
// along it cross the isovalue, in the colour of the direction of the first crossing.
TEST(ImageReferenceRenderer, IsosurfaceOfANonLinearFieldAgainstSampling)
{
  const ImageBuffer<double> b = Grid({ 5, 5, 5 }, { 0.0, 0.0, 0.0 }, { 1.0, 1.0, 1.0 }, Smooth);
  const ImageReferenceRenderer r(b.View());
  const TransferFunction tf = test::Make({ { 0.0, { 1.0, 1.0, 1.0 } } }, { { 0.0, 0.0 } });
  Isosurface iso;
  iso.value = 0.35;
  iso.colorIncreasing = { 1.0, 0.0, 0.0 };
  iso.colorDecreasing = { 0.0, 1.0, 0.0 };
  ImageReferenceOptions options;
  options.isosurfaces = { iso };
  int hits = 0;
  for (int n = 0; n < 60; ++n)
  {
    const glm::dvec3 o(-1.0, 0.1 + 0.065 * n, 0.2 + 0.06 * n);
    const glm::dvec3 d = glm::normalize(glm::dvec3(1.0, 0.2 * std::sin(n), -0.3 * std::cos(n)));
    double t0, t1;
    if (!Chord(o, d, glm::dvec3(0.0), glm::dvec3(4.0), t0, t1))
    {
      continue;
    }
    const SegmentRGBA got = r.IntegrateRay(tf, o, d, 0.0, Inf, options);
    int first = 0; // +1 up, -1 down
    double previous = r.ScalarAt(o + t0 * d);
    for (int k = 1; k <= 30000 && first == 0; ++k)
    {
      const double v = r.ScalarAt(o + (t0 + (t1 - t0) * k / 30000.0) * d);
      first = previous < iso.value && v >= iso.value
        ? 1
        : (previous > iso.value && v <= iso.value ? -1 : 0);
      previous = v;
    }
    hits += first != 0 ? 1 : 0;
    EXPECT_EQ(got.alpha, first != 0 ? 1.0 : 0.0) << n;
    EXPECT_EQ(got.color,
      first > 0     ? iso.colorIncreasing
        : first < 0 ? iso.colorDecreasing
                    : glm::dvec3(0.0))
      << n;
  }
  EXPECT_GT(hits, 10);
  EXPECT_LT(hits, 55);
}
