// SPDX-License-Identifier: BSD-3-Clause
// Convexification (thesis §4.1, F4): numbers, not pictures. Every check below is independent of
// the validation inside gum::Convexify: the result is reassembled and re-analysed here.
#include "TestMeshes.h"

#include "gum/ConvexHull.h"
#include "gum/Convexify.h"
#include "gum/MeshProperties.h"
#include "gum/Predicates.h"

#include <glm/common.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <set>

#include <sys/resource.h>

using namespace gum;

namespace
{
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

/// Processor seconds (user + system) used so far by this process and its reaped children (the
/// TetGen child processes): unlike wall time, barely changed by the load of a shared machine.
double ProcessorSeconds()
{
  double seconds = 0.0;
  for (const int who : { RUSAGE_SELF, RUSAGE_CHILDREN })
  {
    struct rusage usage;
    getrusage(who, &usage);
    seconds += double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
      1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  }
  return seconds;
}

/// Options for the tests: generous limits that still stop a hang long before ctest's timeout.
ConvexifyOptions TestOptions()
{
  ConvexifyOptions o;
  o.timeLimitSeconds = 20.0;
  o.memoryLimitMiB = 2048.0;
  return o;
}

struct ConvexifyRun
{
  Status status;
  ConvexifyResult result;
  double seconds = 0.0;
};

ConvexifyRun RunConvexify(const TetMeshData& d, const ConvexifyOptions& options = TestOptions(),
  ProgressVisitor* progress = nullptr)
{
  TetMesh mesh = d.View();
  ConvexifyRun run;
  const Clock::time_point start = Clock::now();
  run.status = gum::Convexify(mesh, options, run.result, progress);
  run.seconds = Seconds(start);
  return run;
}

/// Appends `b` translated by `offset`; points of b at the same position as a point of a are
/// merged when `merge` is true (so the two meshes share them).
TetMeshData Append(TetMeshData a, const TetMeshData& b, glm::dvec3 offset, bool merge)
{
  const Index na = a.NumberOfPoints();
  std::vector<Index> id(std::size_t(b.NumberOfPoints()), -1);
  for (Index p = 0; p < b.NumberOfPoints(); ++p)
  {
    const glm::dvec3 x(
      b.points[3 * p] + offset.x, b.points[3 * p + 1] + offset.y, b.points[3 * p + 2] + offset.z);
    if (merge)
    {
      for (Index q = 0; q < na; ++q)
      {
        if (a.points[3 * q] == x.x && a.points[3 * q + 1] == x.y && a.points[3 * q + 2] == x.z)
        {
          id[p] = q;
        }
      }
    }
    if (id[p] < 0)
    {
      id[p] = a.NumberOfPoints();
      a.points.insert(a.points.end(), { x.x, x.y, x.z });
      a.scalars.push_back(b.scalars.empty() ? 0.0 : b.scalars[p]);
    }
  }
  for (std::int64_t v : b.tets)
  {
    a.tets.push_back(id[v]);
  }
  return a;
}

TetMeshData Scaled(TetMeshData d, double s)
{
  for (double& x : d.points)
  {
    x *= s;
  }
  return d;
}

double TotalVolumeOf(const TetMeshData& d)
{
  return test::TotalVolume(d.View());
}

/// Independent checks of a convexification of `input`.
void CheckConvexified(const TetMeshData& input, const ConvexifyResult& r)
{
  SCOPED_TRACE("independent checks of the convexified mesh");
  const TetMesh in = input.View();
  ConvexifiedMesh c;
  AssembleConvexified(in, ScalarView(input.scalars.data(), Index(input.scalars.size())), r, c);
  const Index n = input.NumberOfCells();
  const Index np = input.NumberOfPoints();
  ASSERT_EQ(c.NumberOfCells(), n + r.NumberOfImaginaryCells());
  ASSERT_EQ(c.NumberOfPoints(), np + r.NumberOfNewPoints());

  // the real cells and points are the input's, unchanged
  for (Index k = 0; k < 4 * n; ++k)
  {
    ASSERT_EQ(c.tets[k], input.tets[k]);
  }
  for (Index k = 0; k < 3 * np; ++k)
  {
    ASSERT_EQ(c.points[k], input.points[k]);
  }
  for (Index t = 0; t < c.NumberOfCells(); ++t)
  {
    ASSERT_EQ(c.imaginary[t], t >= n ? 1 : 0);
  }

  TetMesh out = c.View();
  // every cell positively oriented (exact)
  const std::vector<std::int8_t> orientation = out.ComputeOrientations();
  for (Index t = 0; t < out.NumberOfCells(); ++t)
  {
    ASSERT_GT(orientation[t], 0) << "cell " << t;
  }
  // conformity: every face is either on the boundary or shared by exactly two cells
  ASSERT_TRUE(out.BuildAdjacency().IsOk());
  EXPECT_EQ(out.NumberOfNonManifoldFaces(), 0);
  Index interiorSides = 0;
  for (Index t = 0; t < out.NumberOfCells(); ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Index u = out.Neighbor(t, i);
      if (u >= 0)
      {
        ++interiorSides;
        ASSERT_EQ(out.Neighbor(u, out.NeighborFace(t, i)), t);
      }
    }
  }
  EXPECT_EQ(interiorSides + Index(out.BoundaryFaces().size()), 4 * out.NumberOfCells());

  // convex: one component, one closed locally convex boundary surface, no folds
  MeshPropertiesOptions po;
  po.gradients = false;
  MeshPropertiesResult props;
  ASSERT_TRUE(ComputeMeshProperties(out, ScalarView(), po, props).HasResult());
  EXPECT_TRUE(props.isConvex);
  EXPECT_EQ(props.numberOfComponents, 1);
  EXPECT_EQ(props.numberOfBoundarySurfaces, 1);
  EXPECT_EQ(props.NumberOfNonConvexEdges(), 0);
  EXPECT_EQ(props.numberOfFoldedFaces, 0);

  // the real volume is the input's, exactly (the same cells on the same points)
  double inputVolume = 0.0, realVolume = 0.0, imaginaryVolume = 0.0;
  for (Index t = 0; t < n; ++t)
  {
    inputVolume += in.SignedVolume(t);
    realVolume += out.SignedVolume(t);
  }
  for (Index t = n; t < out.NumberOfCells(); ++t)
  {
    imaginaryVolume += out.SignedVolume(t);
  }
  EXPECT_EQ(realVolume, inputVolume);
  EXPECT_EQ(realVolume, r.realVolume);

  // the hull: the boundary lies on the exact convex hull of the input, every hull vertex is a
  // boundary vertex, and the volumes agree
  ConvexHullResult hull;
  ASSERT_TRUE(ComputeConvexHull(in.Points(), {}, hull).IsOk());
  std::set<Index> boundaryVertices;
  for (const FaceRef& f : out.BoundaryFaces())
  {
    for (int k = 0; k < 3; ++k)
    {
      boundaryVertices.insert(out.FacePoint(f.cell, f.face, k));
    }
  }
  for (Index v : boundaryVertices)
  {
    ASSERT_EQ(ClassifyAgainstHull(in.Points(), hull, out.Point(v)), 0) << "boundary point " << v;
  }
  for (Index v : hull.vertices)
  {
    EXPECT_TRUE(boundaryVertices.count(v)) << "hull vertex " << v;
  }
  EXPECT_NEAR(realVolume + imaginaryVolume, hull.volume, 1e-9 * hull.volume);
  EXPECT_NEAR(r.hullVolume, hull.volume, 1e-12 * hull.volume);

  // new points lie strictly inside the hull, and their scalars are convex combinations
  for (Index k = 0; k < r.NumberOfNewPoints(); ++k)
  {
    EXPECT_LE(ClassifyAgainstHull(in.Points(), hull, out.Point(np + k)), 0);
    double sum = 0.0;
    for (Index e = r.newPointOffsets[k]; e < r.newPointOffsets[k + 1]; ++e)
    {
      EXPECT_LT(r.newPointIds[e], np);
      EXPECT_GT(r.newPointWeights[e], 0.0);
      sum += r.newPointWeights[e];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

/// A progress visitor that counts calls and can ask to stop.
class Visitor : public ProgressVisitor
{
public:
  explicit Visitor(double stopAt = 2.0) : StopAt(stopAt) {}
  bool Progress(double f) override
  {
    ++this->Calls;
    EXPECT_GE(f, this->Last - 1e-12) << "progress must not go backwards";
    this->Last = f;
    return f < this->StopAt;
  }
  int Calls = 0;
  double Last = 0.0;
  double StopAt;
};
} // namespace

namespace
{
void ExpectError(const ConvexifyRun& run, const std::string& phrase, double maxSeconds = 10.0)
{
  EXPECT_EQ(run.status.code, Status::Code::Error) << run.status.message;
  EXPECT_NE(run.status.message.find(phrase), std::string::npos) << run.status.message;
  EXPECT_EQ(run.result.NumberOfImaginaryCells(), 0) << "on failure nothing is added";
  EXPECT_EQ(run.result.NumberOfNewPoints(), 0);
  EXPECT_LT(run.seconds, maxSeconds);
}
} // namespace

// ---- meshes that must be convexified --------------------------------------------------------

TEST(Convexify, TrefoilTube)
{
  const TetMeshData d = test::Generated(GenerateTrefoilTube, 3000);
  Visitor progress;
  const ConvexifyRun run = RunConvexify(d, TestOptions(), &progress);
  ASSERT_TRUE(run.status.IsOk()) << run.status.message;
  EXPECT_FALSE(run.result.alreadyConvex);
  EXPECT_TRUE(run.result.validated);
  EXPECT_GT(run.result.NumberOfImaginaryCells(), 0);
  EXPECT_GT(run.result.imaginaryVolume, 0.0);
  EXPECT_GT(progress.Calls, 3);
  EXPECT_DOUBLE_EQ(progress.Last, 1.0);
  EXPECT_LT(run.seconds, 20.0);
  CheckConvexified(d, run.result);
}

TEST(Convexify, HeatSinkWithCavity)
{
  const TetMeshData d = test::Generated(GenerateHeatSink, 3000);
  const ConvexifyRun run = RunConvexify(d);
  ASSERT_TRUE(run.status.IsOk()) << run.status.message;
  EXPECT_EQ(run.result.numberOfBoundarySurfaces, 2) << "outer boundary and the cavity";
  // the cavity is a gap region of its own, and so is each slot between two fins
  EXPECT_GE(run.result.numberOfGapRegions, 5);
  CheckConvexified(d, run.result);
  // the cavity [1.5, 2.5]^2 x [0.25, 0.75] is filled with imaginary cells: volume 0.5 there
  ConvexifiedMesh c;
  AssembleConvexified(d.View(), ScalarView(), run.result, c);
  TetMesh out = c.View();
  double cavity = 0.0;
  for (Index t = d.NumberOfCells(); t < out.NumberOfCells(); ++t)
  {
    glm::dvec3 centre(0.0);
    for (int k = 0; k < 4; ++k)
    {
      centre += 0.25 * out.CellPoint(t, k);
    }
    if (centre.z < 0.9 && centre.z > 0.1)
    {
      cavity += out.SignedVolume(t);
    }
  }
  EXPECT_NEAR(cavity, 0.5, 1e-9);
}

TEST(Convexify, CurvilinearQuarterAnnulus)
{
  const TetMeshData d = test::QuarterAnnulus(4, 10, 3);
  const ConvexifyRun run = RunConvexify(d);
  ASSERT_TRUE(run.status.IsOk()) << run.status.message;
  EXPECT_GT(run.result.NumberOfImaginaryCells(), 0);
  // the gap at the inner face; cos(pi/2) is not 0 in floating point, so the side at 90 degrees
  // is bent by about 1e-16 and may add sliver-thin gaps of its own
  EXPECT_GE(run.result.numberOfGapRegions, 1);
  CheckConvexified(d, run.result);
}

TEST(Convexify, SeveralComponents)
{
  // two unit-cube blocks one unit apart and a third one above: three components
  TetMeshData d = test::Block(3, 3, 3);
  d = Append(d, test::Block(2, 3, 2), { 3.0, 0.0, 0.0 }, false);
  d = Append(d, test::Block(2, 2, 2), { 1.5, 1.0, 3.5 }, false);
  const ConvexifyRun run = RunConvexify(d);
  ASSERT_TRUE(run.status.IsOk()) << run.status.message;
  EXPECT_EQ(run.result.numberOfBoundarySurfaces, 3);
  CheckConvexified(d, run.result);
}

TEST(Convexify, InternalVoid)
{
  // a 4x4x4 block of cubes with its 2x2x2 centre removed: a closed cubic void
  TetMeshData full = test::Block(5, 5, 5);
  TetMeshData d = full;
  d.tets.clear();
  for (std::size_t t = 0; t < full.tets.size(); t += 4)
  {
    glm::dvec3 centre(0.0);
    for (int k = 0; k < 4; ++k)
    {
      const std::int64_t v = full.tets[t + k];
      centre +=
        0.25 * glm::dvec3(full.points[3 * v], full.points[3 * v + 1], full.points[3 * v + 2]);
    }
    const bool inVoid =
      centre.x > 1 && centre.x < 3 && centre.y > 1 && centre.y < 3 && centre.z > 1 && centre.z < 3;
    if (!inVoid)
    {
      d.tets.insert(d.tets.end(), full.tets.begin() + t, full.tets.begin() + t + 4);
    }
  }
  const ConvexifyRun run = RunConvexify(d);
  ASSERT_TRUE(run.status.IsOk()) << run.status.message;
  EXPECT_EQ(run.result.numberOfGapRegions, 1);
  EXPECT_NEAR(run.result.imaginaryVolume, 8.0, 1e-12);
  CheckConvexified(d, run.result);
}

TEST(Convexify, NearlyCoplanarBoundaryFaces)
{
  // a flat slab whose top face has one vertex pushed down (a dent) and one pulled up (a bump)
  // by 1e-9 of the size: the boundary faces around them are nearly coplanar
  for (double shift : { -1e-9, 1e-9, -1e-14 })
  {
    SCOPED_TRACE(shift);
    TetMeshData d = test::Block(5, 5, 2);
    for (Index p = 0; p < d.NumberOfPoints(); ++p)
    {
      if (d.points[3 * p] == 1.0 && d.points[3 * p + 1] == 1.0 && d.points[3 * p + 2] == 1.0)
      {
        d.points[3 * p + 2] += shift;
      }
      if (d.points[3 * p] == 3.0 && d.points[3 * p + 1] == 2.0 && d.points[3 * p + 2] == 1.0)
      {
        d.points[3 * p + 2] -= shift;
      }
    }
    const ConvexifyRun run = RunConvexify(d);
    ASSERT_TRUE(run.status.IsOk()) << run.status.message;
    EXPECT_GT(run.result.NumberOfImaginaryCells(), 0);
    CheckConvexified(d, run.result);
  }
}

TEST(Convexify, AlreadyConvexGetsNoImaginaryCells)
{
  GeneratorOptions g;
  g.targetCells = 2000;
  g.jitter = 0.2;
  TetMeshData d;
  ASSERT_TRUE(GenerateSphereDistance(g, d).HasResult());
  const ConvexifyRun run = RunConvexify(d);
  ASSERT_TRUE(run.status.IsOk()) << run.status.message;
  EXPECT_TRUE(run.result.alreadyConvex);
  EXPECT_EQ(run.result.NumberOfImaginaryCells(), 0);
  EXPECT_EQ(run.result.NumberOfNewPoints(), 0);
  EXPECT_EQ(run.result.tetgenSeconds, 0.0) << "TetGen is not needed";
  CheckConvexified(d, run.result);
}

TEST(Convexify, InProcessGivesTheSameResult)
{
  const TetMeshData d = test::QuarterAnnulus(3, 6, 2);
  ConvexifyOptions o = TestOptions();
  const ConvexifyRun forked = RunConvexify(d, o);
  o.isolate = false;
  const ConvexifyRun inProcess = RunConvexify(d, o);
  ASSERT_TRUE(forked.status.IsOk()) << forked.status.message;
  ASSERT_TRUE(inProcess.status.IsOk()) << inProcess.status.message;
  EXPECT_EQ(forked.result.imaginaryTets, inProcess.result.imaginaryTets);
  EXPECT_EQ(forked.result.newPoints, inProcess.result.newPoints);
}

TEST(Convexify, TouchingAtAnEdgeWarnsButWorks)
{
  // two unit cubes sharing only the edge x = 1, y = 1: a boundary that is not a 2-manifold
  TetMeshData d = Append(test::Block(2, 2, 2), test::Block(2, 2, 2), { 1.0, 1.0, 0.0 }, true);
  ASSERT_EQ(d.NumberOfPoints(), 14);
  const ConvexifyRun run = RunConvexify(d);
  ASSERT_EQ(run.status.code, Status::Code::Warning) << run.status.message;
  EXPECT_NE(run.status.message.find("2-manifold"), std::string::npos) << run.status.message;
  CheckConvexified(d, run.result);
}

TEST(Convexify, TouchingAtAPointWarnsButWorks)
{
  // two unit cubes sharing only the corner (1, 1, 1): the half-edge boundary (OpenMesh) has one
  // point with two fans of faces, which the edge-based check cannot see
  TetMeshData d = Append(test::Block(2, 2, 2), test::Block(2, 2, 2), { 1.0, 1.0, 1.0 }, true);
  ASSERT_EQ(d.NumberOfPoints(), 15);
  const ConvexifyRun run = RunConvexify(d);
  ASSERT_EQ(run.status.code, Status::Code::Warning) << run.status.message;
  EXPECT_NE(run.status.message.find("touch at 1 point;"), std::string::npos) << run.status.message;
  EXPECT_EQ(run.result.numberOfNonManifoldBoundaryVertices, 1);
  EXPECT_EQ(run.result.numberOfNonManifoldBoundaryEdges, 0);
  CheckConvexified(d, run.result);
  // the edge case above counts its edge and its two end points
  const TetMeshData e = Append(test::Block(2, 2, 2), test::Block(2, 2, 2), { 1.0, 1.0, 0.0 }, true);
  const ConvexifyRun edge = RunConvexify(e);
  EXPECT_EQ(edge.result.numberOfNonManifoldBoundaryEdges, 1);
  EXPECT_EQ(edge.result.numberOfNonManifoldBoundaryVertices, 2);
}

namespace
{
/// Schönhardt's twisted prism (bottom triangle at z = 0, top at z = 1 turned by 30 degrees, each
/// side quad split along its reflex diagonal): a polyhedron that cannot be tetrahedralized
/// without an extra point. Returned as the 8 tets joining its centre (point 6) to its faces.
TetMeshData SchoenhardtStar()
{
  TetMeshData d;
  for (int level = 0; level < 2; ++level)
  {
    for (int i = 0; i < 3; ++i)
    {
      const double a = 2.0 * M_PI * i / 3.0 + (level ? M_PI / 6.0 : 0.0);
      d.points.insert(d.points.end(), { std::cos(a), std::sin(a), double(level) });
    }
  }
  d.points.insert(d.points.end(), { 0.0, 0.0, 0.5 });
  // faces: bottom, top, and per side (A_i, A_i+1, B_i+1, B_i) split by the diagonal A_i B_i+1,
  // the one that bends inwards for this twist
  std::vector<std::array<std::int64_t, 3>> faces = { { 0, 2, 1 }, { 3, 4, 5 } };
  for (int i = 0; i < 3; ++i)
  {
    const std::int64_t a0 = i, a1 = (i + 1) % 3, b0 = 3 + i, b1 = 3 + (i + 1) % 3;
    faces.push_back({ a0, a1, b1 });
    faces.push_back({ a0, b1, b0 });
  }
  for (const auto& f : faces)
  {
    d.tets.insert(d.tets.end(), { f[0], f[2], f[1], 6 }); // outward face, centre behind it
  }
  d.scalars.assign(7, 0.0);
  return d;
}
} // namespace

TEST(Convexify, SchoenhardtVoidNeedsASteinerPoint)
{
  // the star around Schönhardt's prism is a valid mesh whose hull gap TetGen can fill
  TetMeshData star = SchoenhardtStar();
  {
    MeshPropertiesResult props;
    TetMesh m = star.View();
    MeshPropertiesOptions po;
    po.gradients = false;
    ASSERT_TRUE(ComputeMeshProperties(m, ScalarView(), po, props).HasResult());
    ASSERT_EQ(props.numberOfInvertedCells + props.numberOfDegenerateCells, 0);
    ASSERT_EQ(props.NumberOfNonConvexEdges(), 3) << "the three reflex diagonals";
  }
  // the star plus tiny tets at the corners of a box around it, convexified: the imaginary cells
  // and the corner tets form a mesh of the box with the prism as a void
  TetMeshData withCorners = star;
  for (int c = 0; c < 8; ++c)
  {
    const glm::dvec3 corner(c & 1 ? 3.0 : -3.0, c & 2 ? 3.0 : -3.0, c & 4 ? 3.5 : -2.5);
    const glm::dvec3 inward = -0.1 * glm::sign(corner - glm::dvec3(0.0, 0.0, 0.5));
    TetMeshData tiny = test::UnitTet();
    for (Index p = 0; p < 4; ++p)
    {
      for (int k = 0; k < 3; ++k)
      {
        tiny.points[3 * p + k] = corner[k] + (p == k + 1 ? inward[k] : 0.0);
      }
    }
    if (Orient3D(tiny.View().CellPoint(0, 0), tiny.View().CellPoint(0, 1),
          tiny.View().CellPoint(0, 2), tiny.View().CellPoint(0, 3)) < 0)
    {
      std::swap(tiny.tets[1], tiny.tets[2]);
    }
    withCorners = Append(withCorners, tiny, glm::dvec3(0.0), false);
  }
  const ConvexifyRun filled = RunConvexify(withCorners);
  ASSERT_TRUE(filled.status.IsOk()) << filled.status.message;
  ConvexifiedMesh box;
  AssembleConvexified(withCorners.View(), ScalarView(), filled.result, box);
  TetMeshData holed;
  holed.points = box.points;
  holed.tets.assign(box.tets.begin() + 4 * star.NumberOfCells(), box.tets.end());
  holed.scalars.resize(std::size_t(holed.NumberOfPoints()));
  for (Index p = 0; p < holed.NumberOfPoints(); ++p)
  {
    holed.scalars[p] = holed.points[3 * p] + 2.0 * holed.points[3 * p + 2]; // s = x + 2 z
  }

  // the void is Schönhardt's prism: TetGen must add a point inside it
  const ConvexifyRun run = RunConvexify(holed);
  ASSERT_TRUE(run.status.IsOk()) << run.status.message;
  EXPECT_GE(run.result.NumberOfNewPoints(), 1);
  EXPECT_EQ(run.result.numberOfGapRegions, 1);
  EXPECT_NEAR(run.result.imaginaryVolume, TotalVolumeOf(star), 1e-12);
  CheckConvexified(holed, run.result);
  // the new point's scalar is a convex combination of the prism's six corners
  ConvexifiedMesh c;
  AssembleConvexified(
    holed.View(), ScalarView(holed.scalars.data(), holed.NumberOfPoints()), run.result, c);
  for (Index k = 0; k < run.result.NumberOfNewPoints(); ++k)
  {
    const Index id = holed.NumberOfPoints() + k;
    for (Index e = run.result.newPointOffsets[k]; e < run.result.newPointOffsets[k + 1]; ++e)
    {
      const glm::dvec3 p = c.View().Point(run.result.newPointIds[e]);
      EXPECT_NEAR(std::hypot(p.x, p.y), 1.0, 1e-12) << "a corner of the prism";
    }
    EXPECT_GE(c.scalars[id], -1.0);
    EXPECT_LE(c.scalars[id], 3.0);
  }

  // forbidding Steiner points makes the void fail, and the message says where
  ConvexifyOptions none = TestOptions();
  none.maxSteinerPoints = 0;
  ExpectError(RunConvexify(holed, none), "the gaps need 1 Steiner points inside them (allowed: 0)");
}

// ---- bad input: clear messages, no crash, no hang -------------------------------------------

TEST(ConvexifyBadInput, InvertedCells)
{
  TetMeshData d = test::Block(3, 3, 2);
  std::swap(d.tets[4 * 3 + 1], d.tets[4 * 3 + 2]);
  ExpectError(RunConvexify(d), "inverted (negative volume; first: cell 3)");
}

TEST(ConvexifyBadInput, DegenerateCells)
{
  TetMeshData d = test::Block(3, 3, 2);
  const Index p = d.NumberOfPoints();
  d.points.insert(d.points.end(), { 5, 5, 5, 6, 5, 5, 5, 6, 5, 6, 6, 5 }); // a flat quad
  d.tets.insert(d.tets.end(), { p, p + 1, p + 2, p + 3 });
  ExpectError(RunConvexify(d), "degenerate (zero volume");
}

TEST(ConvexifyBadInput, DuplicatePoints)
{
  // two blocks touching face to face, points not merged: a crack along the shared face
  TetMeshData d = Append(test::Block(2, 2, 2), test::Block(2, 2, 2), { 1.0, 0.0, 0.0 }, false);
  ExpectError(RunConvexify(d), "same position");
}

TEST(ConvexifyBadInput, NonManifoldFace)
{
  // a third tet on the face shared by the two tets of TwoTets
  TetMeshData d = test::TwoTets();
  d.points.insert(d.points.end(), { 2, 2, 2 });
  d.tets.insert(d.tets.end(), { 5, 1, 3, 2 });
  ExpectError(RunConvexify(d), "shared by more than two cells");
}

TEST(ConvexifyBadInput, OpenNonConformingContact)
{
  // a big cube against a block of 2x2x2 small ones: corners merged, but the big face is not
  // split like the small ones (hanging points): the boundary is open along that face
  TetMeshData d =
    Append(Scaled(test::Block(2, 2, 2), 2.0), test::Block(3, 3, 3), { 2.0, 0.0, 0.0 }, true);
  const ConvexifyRun run = RunConvexify(d);
  ExpectError(run, "between boundary surfaces 1 and 2 of 2");
  EXPECT_NE(run.status.message.find("triangles that intersect others"), std::string::npos)
    << run.status.message;
}

TEST(ConvexifyBadInput, FailingRegionIsNamed)
{
  // a good block far away plus the bad contact of OpenNonConformingContact: its two surfaces
  // (big cube, small block) each succeed alone and fail together; both are named with their
  // bounding boxes
  TetMeshData bad =
    Append(Scaled(test::Block(2, 2, 2), 2.0), test::Block(3, 3, 3), { 2.0, 0.0, 0.0 }, true);
  TetMeshData d = Append(test::Block(2, 2, 2), bad, { 10.0, 0.0, 0.0 }, false);
  const ConvexifyRun run = RunConvexify(d);
  ExpectError(run, "between boundary surfaces 2 and 3 of 3");
  EXPECT_NE(run.status.message.find("bounding box [10, 12] x [0, 2] x [0, 2]"), std::string::npos)
    << run.status.message;
  EXPECT_NE(run.status.message.find("bounding box [12, 14] x [0, 2] x [0, 2]"), std::string::npos)
    << run.status.message;
}

TEST(ConvexifyBadInput, OverlappingComponents)
{
  // two blocks that overlap in space without sharing points: the boundaries intersect
  TetMeshData d = Append(test::Block(3, 3, 3), test::Block(3, 3, 3), { 0.5, 0.5, 0.5 }, false);
  ExpectError(RunConvexify(d), "36 boundary triangles that intersect others");
}

TEST(ConvexifyBadInput, EmptyMesh)
{
  TetMeshData d;
  ExpectError(RunConvexify(d), "no cells");
}

TEST(ConvexifyBadInput, NonFiniteCoordinates)
{
  TetMeshData d = test::Block(3, 3, 2);
  d.points[4] = std::nan("");
  ExpectError(RunConvexify(d), "non-finite");
}

TEST(ConvexifyBadInput, TimeLimitStopsTetGen)
{
  const TetMeshData d = test::Generated(GenerateTrefoilTube, 20000);
  ConvexifyOptions o = TestOptions();
  o.timeLimitSeconds = 0.02;
  const ConvexifyRun run = RunConvexify(d, o);
  ExpectError(run, "time limit", 5.0);
}

TEST(ConvexifyBadInput, MemoryLimitStopsTetGen)
{
#if defined(__SANITIZE_ADDRESS__)
  // Under AddressSanitizer the child's address space is mostly ASan's shadow and allocator
  // reservations made before RLIMIT_AS is set, so the limit does not bound TetGen there: the time
  // limit ends the run first (issue 14). The limit is tested in the normal build.
  GTEST_SKIP() << "RLIMIT_AS does not bound an AddressSanitizer process";
#endif
  const TetMeshData d = test::Generated(GenerateTrefoilTube, 20000);
  ConvexifyOptions o = TestOptions();
  o.memoryLimitMiB = 1.0;
  double cpu = ProcessorSeconds();
  const ConvexifyRun limited = RunConvexify(d, o);
  const double limitedCpu = ProcessorSeconds() - cpu;
  // the message tells the memory limit from the time limit (20 s); wall time is not checked: at
  // load 15 it missed a 10 s bound once although the run costs milliseconds of processor time
  ExpectError(limited, "memory", o.timeLimitSeconds);
  // Negative control: without the limit TetGen finishes, so the error above is the limit's, and
  // the limited run must cost far less processor time (parent and TetGen child) than a full one.
  cpu = ProcessorSeconds();
  const ConvexifyRun full = RunConvexify(d);
  const double fullCpu = ProcessorSeconds() - cpu;
  EXPECT_EQ(full.status.code, Status::Code::Ok) << full.status.message;
  EXPECT_GT(full.result.NumberOfImaginaryCells(), 0);
  RecordProperty("limited_cpu_ms", int(1000 * limitedCpu));
  RecordProperty("full_cpu_ms", int(1000 * fullCpu));
  EXPECT_LT(limitedCpu, 0.5 * fullCpu)
    << "limited " << limitedCpu << " s, full " << fullCpu << " s";
}

TEST(ConvexifyBadInput, AbortStopsQuickly)
{
  const TetMeshData d = test::Generated(GenerateTrefoilTube, 3000);
  Visitor stop(0.3);
  const ConvexifyRun run = RunConvexify(d, TestOptions(), &stop);
  EXPECT_EQ(run.status.code, Status::Code::Aborted) << run.status.message;
  EXPECT_EQ(run.result.NumberOfImaginaryCells(), 0);
  EXPECT_LT(run.seconds, 10.0);
}
