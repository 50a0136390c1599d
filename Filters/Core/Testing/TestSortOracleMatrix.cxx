// SPDX-License-Identifier: BSD-3-Clause
// The oracle matrix of issue 4: for every method (centroid depth - the order of VTK's
// vtkCellCenterDepthSort -, MPVO-BFS, MPVO-DFS, MPVOC, MPVONC, MPVONCC) and every test mesh
// (convex sphere-distance cube, tetrahedralized curvilinear grid, trefoil tube, heat sink,
// Williams' three-tetrahedron cycle, convexified trefoil and heat sink), 100 random viewpoints
// in perspective and 100 in orthographic projection; every pixel of a 20 x 20 image is traced by
// gum::SortOracle. Meshes are small (a few thousand tets) so the test stays fast; the benchmark
// (gumBenchVisibilitySort) runs the same matrix on 20 k-tet meshes at 96 x 96 pixels.
//
// Required (issue 4): zero violations on convex acyclic meshes and on convexified meshes
// (MPVOC, emitting only the real cells); cycles found as clusters; on non-convex meshes without
// convexification MPVONC's violation rate is reported and lower than the centroid sort's.
#include "SortOracle.h"
#include "SortTestSupport.h"

#include "gum/Convexify.h"
#include "gum/VisibilitySort.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

using namespace gum;
using namespace gum::sorttest;

namespace
{
constexpr int Views = 100;
constexpr int Pixels = 20;

struct Variant
{
  const char* name;
  SortMethod method;
  OcclusionConstraints occlusion;
};

/// The thesis's algorithms as published (no occlusion constraints) plus gum's default MPVOC.
const std::vector<Variant> PlainVariants = {
  { "Centroid", SortMethod::Centroid, OcclusionConstraints::Off },
  { "MPVO-BFS", SortMethod::MpvoBfs, OcclusionConstraints::Off },
  { "MPVO-DFS", SortMethod::MpvoDfs, OcclusionConstraints::Off },
  { "MPVOC", SortMethod::Mpvoc, OcclusionConstraints::Off },
  { "MPVONC", SortMethod::Mpvonc, OcclusionConstraints::Off },
  { "MPVONCC", SortMethod::Mpvoncc, OcclusionConstraints::Off },
  { "MPVOC+occlusion", SortMethod::Mpvoc, OcclusionConstraints::Auto },
};

struct Tally
{
  Index hit = 0;
  Index violated = 0;
  Index cycles = 0;
  Index viewsWithCycles = 0;
  Index largestCycle = 0;
  Index emitted = 0;
  double Rate() const { return this->hit ? double(this->violated) / double(this->hit) : 0.0; }
};

/**
 * One tally per variant over `Views` random viewpoints (trace once per view, count every
 * variant's order against the same rays).
 */
std::vector<Tally> Matrix(const char* meshName, const TetMeshData& data, bool parallel,
  std::uint64_t seed, const std::vector<Variant>& variants,
  const std::vector<std::uint8_t>* imaginary = nullptr)
{
  TetMesh mesh = data.View();
  EXPECT_TRUE(mesh.BuildAdjacency().HasResult());
  SortOracle oracle(mesh);
  EXPECT_TRUE(oracle.Prepare().HasResult());
  VisibilitySortCells cells;
  cells.imaginary = imaginary ? imaginary->data() : nullptr;
  std::vector<VisibilitySorter> sorters(variants.size());
  for (std::size_t v = 0; v < variants.size(); ++v)
  {
    sorters[v].SetMesh(&mesh, 1);
    VisibilitySortOptions o;
    o.method = variants[v].method;
    o.occlusion = variants[v].occlusion;
    sorters[v].SetOptions(o);
    sorters[v].SetCells(cells);
  }
  const Bounds b = BoundsOf(data);
  Random random(seed);
  std::vector<Tally> tallies(variants.size());
  for (int view = 0; view < Views; ++view)
  {
    const Camera camera = RandomCamera(random, b, parallel, Pixels);
    RayCellSequences sequences;
    EXPECT_TRUE(oracle.Trace(camera, SortOracleOptions(), sequences).IsOk());
    EXPECT_EQ(sequences.stuckWalks, 0);
    for (std::size_t v = 0; v < variants.size(); ++v)
    {
      const Status st = sorters[v].Sort(camera);
      EXPECT_TRUE(st.HasResult()) << variants[v].name << ": " << st.message;
      const VisibilitySortResult& r = sorters[v].Result();
      SortOracleReport report;
      EXPECT_TRUE(
        SortOracle::Count(sequences, mesh.NumberOfCells(), r.order, false, r.clusters, report)
          .IsOk());
      Tally& t = tallies[v];
      t.hit += report.pixelsHit;
      t.violated += report.violatedPixels;
      t.cycles += r.statistics.cycles;
      t.viewsWithCycles += r.statistics.cycles > 0;
      t.largestCycle = std::max(t.largestCycle, r.statistics.largestCycle);
      t.emitted = r.statistics.emittedCells;
    }
  }
  // the table, for the documentation (docs quote the benchmark's larger run)
  for (std::size_t v = 0; v < variants.size(); ++v)
  {
    std::printf("[matrix] %-24s %-12s %-16s hit %7lld violated %6lld rate %.5f cycles %lld\n",
      meshName, parallel ? "orthographic" : "perspective", variants[v].name,
      (long long)tallies[v].hit, (long long)tallies[v].violated, tallies[v].Rate(),
      (long long)tallies[v].cycles);
  }
  return tallies;
}

std::size_t Find(const std::vector<Variant>& variants, const char* name)
{
  for (std::size_t v = 0; v < variants.size(); ++v)
  {
    if (std::string(variants[v].name) == name)
    {
      return v;
    }
  }
  ADD_FAILURE() << "no variant " << name;
  return 0;
}

void ExpectConvexAcyclic(const char* name, const TetMeshData& data, std::uint64_t seed)
{
  for (bool parallel : { false, true })
  {
    const std::vector<Tally> t = Matrix(name, data, parallel, seed, PlainVariants);
    for (std::size_t v = 0; v < PlainVariants.size(); ++v)
    {
      // every pixel of every view meets the mesh's centre region: the check is not vacuous
      EXPECT_GT(t[v].hit, Views * Pixels * Pixels / 4) << PlainVariants[v].name;
      EXPECT_EQ(t[v].cycles, 0) << "a convex tetrahedralization has no visibility cycle";
      if (PlainVariants[v].method == SortMethod::Centroid)
      {
        continue;
      }
      // all graph methods are exact on a convex acyclic mesh: there the face relations are
      // all the constraints, and a depth-first post-order is a topological order whatever the
      // roots (MPVONC's root list contains MPVO's unobstructed cells, so every cell is reached)
      EXPECT_EQ(t[v].violated, 0) << name << " " << PlainVariants[v].name
                                  << (parallel ? " orthographic" : " perspective");
    }
  }
}

void ExpectNonConvex(const char* name, const TetMeshData& data, std::uint64_t seed)
{
  for (bool parallel : { false, true })
  {
    const std::vector<Tally> t = Matrix(name, data, parallel, seed, PlainVariants);
    const Tally& centroid = t[Find(PlainVariants, "Centroid")];
    const Tally& mpvonc = t[Find(PlainVariants, "MPVONC")];
    const Tally& mpvoncc = t[Find(PlainVariants, "MPVONCC")];
    const Tally& mpvo = t[Find(PlainVariants, "MPVO-DFS")];
    const Tally& exact = t[Find(PlainVariants, "MPVOC+occlusion")];
    const char* projection = parallel ? " orthographic" : " perspective";
    EXPECT_GT(centroid.violated, 0) << name << projection << ": the centroid sort is inexact";
    // MPVONC is inexact by design (VisibilitySort.MpvoncIsInexactByDesign shows a case), but
    // on these meshes it is usually right: its rate must stay below the centroid sort's
    EXPECT_GT(mpvo.violated, mpvonc.violated)
      << name << projection << ": plain MPVO ignores the non-convex boundary";
    EXPECT_LT(mpvonc.Rate(), centroid.Rate()) << name << projection;
    EXPECT_LT(mpvoncc.Rate(), centroid.Rate()) << name << projection;
    EXPECT_EQ(exact.violated, 0) << name << projection << ": occlusion constraints are exact";
    EXPECT_GT(exact.hit, Views * Pixels * Pixels / 10);
  }
}

/// A mesh convexified by gum::Convexify (imaginary flag per cell).
struct Convexified
{
  TetMeshData data;
  std::vector<std::uint8_t> imaginary;
  Index real = 0;
};

Convexified Convexify(const TetMeshData& input)
{
  TetMesh mesh = input.View();
  ConvexifyOptions options;
  options.timeLimitSeconds = 20.0;
  options.memoryLimitMiB = 2048.0;
  ConvexifyResult result;
  const Status st = gum::Convexify(mesh, options, result);
  EXPECT_TRUE(st.HasResult()) << st.message;
  ConvexifiedMesh c;
  AssembleConvexified(mesh, ScalarView(), result, c);
  Convexified out;
  out.data.points = c.points;
  out.data.tets.assign(c.tets.begin(), c.tets.end());
  out.imaginary = c.imaginary;
  out.real = result.numberOfRealCells;
  return out;
}

void ExpectConvexifiedExact(const char* name, const TetMeshData& input, std::uint64_t seed)
{
  const Convexified c = Convexify(input);
  ASSERT_GT(c.data.NumberOfCells(), c.real) << "there are imaginary cells";
  ASSERT_EQ(c.real, input.NumberOfCells());
  const std::vector<Variant> variants = {
    { "Centroid", SortMethod::Centroid, OcclusionConstraints::Off },
    { "MPVOC", SortMethod::Mpvoc, OcclusionConstraints::Off },
    { "MPVO-DFS", SortMethod::MpvoDfs, OcclusionConstraints::Off },
  };
  for (bool parallel : { false, true })
  {
    const std::vector<Tally> t = Matrix(name, c.data, parallel, seed, variants, &c.imaginary);
    const char* projection = parallel ? " orthographic" : " perspective";
    for (std::size_t v = 0; v < variants.size(); ++v)
    {
      EXPECT_EQ(t[v].emitted, c.real) << "only the real cells are emitted";
    }
    EXPECT_GT(t[0].violated, 0) << name << projection;
    EXPECT_EQ(t[1].violated, 0) << name << projection << ": convexified MPVOC is exact";
    EXPECT_EQ(t[1].cycles, 0) << name << projection;
    EXPECT_EQ(t[2].violated, 0) << name << projection;
    EXPECT_GT(t[1].hit, Views * Pixels * Pixels / 10);
  }
}
} // namespace

TEST(SortOracleMatrix, ConvexSphereDistanceCube)
{
  ExpectConvexAcyclic("sphere-distance cube", SphereMesh(1500, 0.15), 101);
}

TEST(SortOracleMatrix, TetrahedralizedCurvilinearGrid)
{
  ExpectConvexAcyclic("curvilinear grid", CurvilinearMesh(7, 0.25), 102);
}

TEST(SortOracleMatrix, TrefoilTube)
{
  ExpectNonConvex("trefoil tube", Trefoil(2000), 103);
}

TEST(SortOracleMatrix, HeatSink)
{
  ExpectNonConvex("heat sink", HeatSink(2000), 104);
}

TEST(SortOracleMatrix, ConvexifiedTrefoilTube)
{
  ExpectConvexifiedExact("trefoil tube+convexified", Trefoil(2000), 105);
}

TEST(SortOracleMatrix, ConvexifiedHeatSink)
{
  ExpectConvexifiedExact("heat sink+convexified", HeatSink(2000), 106);
}

TEST(SortOracleMatrix, ThreeTetrahedronCycle)
{
  TetMeshData data;
  ASSERT_TRUE(GenerateThreeTetCycle(data).IsOk());
  for (bool parallel : { false, true })
  {
    const std::vector<Tally> t = Matrix("three-tet cycle", data, parallel, 107, PlainVariants);
    const Tally& exact = t[Find(PlainVariants, "MPVOC+occlusion")];
    const Tally& centroid = t[Find(PlainVariants, "Centroid")];
    // from viewpoints near the axis the three cells overlap cyclically: MPVOC finds one
    // cluster of three, and with the cluster exempt no pixel is composited wrongly
    EXPECT_GT(exact.viewsWithCycles, 0);
    EXPECT_EQ(exact.largestCycle, 3);
    EXPECT_EQ(exact.cycles, exact.viewsWithCycles) << "one cycle per view at most";
    EXPECT_EQ(exact.violated, 0);
    EXPECT_GT(centroid.violated, 0) << "no linear order is right where the cycle is seen";
    // the cells share no face: without occlusion constraints the graph has no edge at all
    EXPECT_EQ(t[Find(PlainVariants, "MPVOC")].cycles, 0);
  }
}
