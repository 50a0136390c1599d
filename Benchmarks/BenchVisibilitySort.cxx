// SPDX-License-Identifier: BSD-3-Clause
// Visibility sorting (thesis §4.3, Tables 4.1/4.2): gum's MPVO-BFS, MPVO-DFS, MPVOC, MPVONC,
// MPVONCC and centroid sort against VTK's vtkCellCenterDepthSort, in the same run, on the same
// meshes. Two sections in one CSV (one header, unused columns empty):
//   timing     sort time per method and projection with phase I cached (median over `repeats`
//              viewpoints): phase II, occlusion constraints, phase III, total, tets per second,
//              bytes per tet; "cached" rows re-sort for an unchanged camera; vtk rows time
//              vtkCellCenterDepthSort's InitTraversal + GetNextCells loop as the projected
//              tetrahedra mapper runs it (1000 cells per call), gumVisibilitySort the same way;
//   violations for 100 random viewpoints per projection: pixels whose compositing order is
//              wrong (gum::SortOracle: exact ray walk through every pixel, cyclic clusters exempt)
//              on a convex mesh, a curvilinear grid, the trefoil tube, the heat sink, the
//              three-tetrahedron cycle, and convexified trefoil / heat sink (gum::Convexify;
//              MPVOC on all cells, emitting only real ones) plus a convex block with imaginary
//              cells carving out a cavity and a notch.
//   usage: gumBenchVisibilitySort [repeats=5] [maxCells=1000000] [views=100] [pixels=64]
//          gumBenchVisibilitySort 1 0 0 PIXELS MAPS.ppm   (violation maps for the docs only)
//          gumBenchVisibilitySort 3 5000000 0   (the long run, about 10 min: timing rows of the
//                                                convex mesh from 2 M tets up to maxCells and of
//                                                the 1 M-tet trefoil and heat sink; no violations)
#include "BenchUtilities.h"
#include "SortOracle.h"      // the tests' ray oracle (gumCoreTestSupport)
#include "SortTestSupport.h" // the sort tests' viewpoints (Random, RandomCamera) and grid split
#include "gumVisibilitySort.h"

#include "gum/Convexify.h"
#include "gum/Generators.h"
#include "gum/VisibilitySort.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellCenterDepthSort.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace
{
using gum::sorttest::Bounds;
using gum::sorttest::BoundsOf;
using gum::sorttest::Pi;
using gum::sorttest::Random;
using gum::sorttest::RandomCamera;
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t)
{
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// A mesh with owned arrays (and optional imaginary flags).
struct Mesh
{
  std::string name;
  std::vector<double> points;
  std::vector<std::int64_t> tets;
  std::vector<std::uint8_t> imaginary; ///< empty: none
  gum::Index Cells() const { return gum::Index(this->tets.size() / 4); }
  gum::TetMesh View() const
  {
    return gum::TetMesh(gum::PointView(this->points.data(), gum::Index(this->points.size() / 3)),
      gum::TetView(this->tets.data(), this->Cells()));
  }
};

Mesh FromData(const std::string& name, gum::TetMeshData&& d)
{
  Mesh m;
  m.name = name;
  m.points = std::move(d.points);
  m.tets = std::move(d.tets);
  return m;
}

Mesh Generated(const std::string& generator, gum::Index target, double jitter = 0.0)
{
  gum::GeneratorOptions o;
  o.targetCells = target;
  o.jitter = jitter;
  gum::TetMeshData d;
  gum::GenerateByName(generator, o, d);
  return FromData(generator, std::move(d));
}

/// A curvilinear grid: n^3 points, a boundary-preserving warp, sheared (convex); the sort tests'
/// CurvilinearMesh but for the rounding of its warp (kept: the benchmark's published meshes).
Mesh Curvilinear(int n)
{
  gum::TetMeshData m;
  const double h = 1.0 / (n - 1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double x = i * h, y = j * h, z = k * h;
        const double a = 0.25 * h * std::sin(Pi * x) * std::sin(Pi * y) * std::sin(Pi * z);
        glm::dvec3 p(
          x + a * std::sin(2 * Pi * y), y + a * std::sin(2 * Pi * z), z + a * std::sin(2 * Pi * x));
        p = glm::dvec3(p.x + 0.3 * p.y, p.y + 0.2 * p.z, p.z);
        m.points.insert(m.points.end(), { p.x, p.y, p.z });
      }
  gum::sorttest::TetrahedralizeGrid(m, n);
  return FromData("Curvilinear", std::move(m));
}

/// Convexified with gum::Convexify; empty name when it fails.
Mesh Convexified(const Mesh& input)
{
  gum::TetMesh mesh = input.View();
  gum::ConvexifyOptions options;
  options.timeLimitSeconds = 120.0;
  gum::ConvexifyResult result;
  const gum::Status st = gum::Convexify(mesh, options, result);
  Mesh out;
  if (!st.HasResult())
  {
    std::fprintf(stderr, "convexify %s failed: %s\n", input.name.c_str(), st.message.c_str());
    return out;
  }
  gum::ConvexifiedMesh c;
  gum::AssembleConvexified(mesh, gum::ScalarView(), result, c);
  out.name = input.name + "+convexified";
  out.points = c.points;
  out.tets = c.tets;
  out.imaginary = c.imaginary;
  return out;
}

/// The convex sphere-distance cube with a spherical cavity and an octant notch made imaginary.
Mesh CavityCube(gum::Index target)
{
  Mesh m = Generated("SphereDistance", target, 0.1);
  m.name = "CavityCube+imaginary";
  m.imaginary.assign(std::size_t(m.Cells()), 0);
  for (gum::Index t = 0; t < m.Cells(); ++t)
  {
    glm::dvec3 c(0.0);
    for (int k = 0; k < 4; ++k)
    {
      const std::int64_t p = m.tets[4 * t + k];
      c += glm::dvec3(m.points[3 * p], m.points[3 * p + 1], m.points[3 * p + 2]);
    }
    c *= 0.25;
    m.imaginary[t] = glm::length(c) < 0.55 || (c.x > 0.2 && c.y > 0.2 && c.z > 0.2);
  }
  return m;
}

vtkSmartPointer<vtkUnstructuredGrid> ToVTK(const Mesh& m)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vtkIdType(m.points.size() / 3));
  std::copy(
    m.points.begin(), m.points.end(), static_cast<double*>(points->GetData()->GetVoidPointer(0)));
  ug->SetPoints(points);
  vtkNew<vtkTypeInt64Array> connectivity, offsets;
  connectivity->SetNumberOfValues(vtkIdType(m.tets.size()));
  std::copy(m.tets.begin(), m.tets.end(), connectivity->GetPointer(0));
  offsets->SetNumberOfValues(m.Cells() + 1);
  for (vtkIdType t = 0; t <= m.Cells(); ++t)
  {
    offsets->SetValue(t, 4 * t);
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  ug->SetCells(VTK_TETRA, cells);
  return ug;
}

void ToVTKCamera(const gum::Camera& c, vtkCamera* camera)
{
  camera->SetPosition(c.position.x, c.position.y, c.position.z);
  camera->SetFocalPoint(c.focalPoint.x, c.focalPoint.y, c.focalPoint.z);
  camera->SetViewUp(c.viewUp.x, c.viewUp.y, c.viewUp.z);
  camera->SetParallelProjection(c.parallel);
}

/// The order a vtkVisibilitySort gives a mapper (InitTraversal + GetNextCells, 1000 per call).
std::vector<gum::Index> Traverse(vtkVisibilitySort* sort)
{
  std::vector<gum::Index> order;
  sort->SetMaxCellsReturned(1000);
  sort->InitTraversal();
  for (vtkIdTypeArray* batch = sort->GetNextCells(); batch; batch = sort->GetNextCells())
  {
    for (vtkIdType k = 0; k < batch->GetNumberOfTuples(); ++k)
    {
      order.push_back(gum::Index(batch->GetValue(k)));
    }
  }
  return order;
}

void Header()
{
  std::printf("section,mesh,cells,method,projection,samples,phase1_s,phase2_s,occlusion_s,"
              "phase3_s,total_s,best_total_s,tets_per_s,bytes_per_tet,pixels,hit_pixels,"
              "violated_pixels,violation_rate,max_view_rate,cycles,views_with_cycles,"
              "largest_cycle\n");
}

/// One timing row; tets_per_s from the median total (left empty for cached rows).
void TimingRow(const Mesh& m, const char* method, bool parallel, int samples, double p1, double p2,
  double po, double p3, const std::vector<double>& totals, double bytesPerTet, bool cached = false)
{
  const double total = gumbench::Median(totals);
  const double best = *std::min_element(totals.begin(), totals.end());
  char rate[32] = "";
  if (!cached && total > 0.0)
  {
    std::snprintf(rate, sizeof(rate), "%.0f", double(m.Cells()) / total);
  }
  std::printf("timing,%s,%lld,%s,%s,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%s,%.1f,,,,,,,,\n",
    m.name.c_str(), (long long)m.Cells(), method, parallel ? "parallel" : "perspective", samples,
    p1, p2, po, p3, total, best, rate, bytesPerTet);
  std::fflush(stdout);
}

const gum::SortMethod Methods[] = { gum::SortMethod::MpvoBfs, gum::SortMethod::MpvoDfs,
  gum::SortMethod::Mpvoc, gum::SortMethod::Mpvonc, gum::SortMethod::Mpvoncc,
  gum::SortMethod::Centroid };

void Timing(const Mesh& m, int repeats)
{
  gum::TetMesh mesh = m.View();
  const Bounds b = BoundsOf(m.points);
  gum::VisibilitySorter sorter;
  sorter.SetMesh(&mesh, 1);
  const auto t1 = Clock::now();
  sorter.Prepare();
  const bool convex = sorter.MeshIsConvex();
  const double phase1 = Since(t1);
  gum::VisibilitySortCells cells;
  cells.imaginary = m.imaginary.empty() ? nullptr : m.imaginary.data();
  sorter.SetCells(cells);
  (void)convex;
  for (bool parallel : { false, true })
  {
    for (gum::SortMethod method : Methods)
    {
      for (int threads : { 0, 1 })
      {
        if (threads == 0 && method != gum::SortMethod::Mpvoc)
        {
          continue; // one single-thread row, for MPVOC
        }
        gum::VisibilitySortOptions o;
        o.method = method;
        o.parallel = threads == 1;
        sorter.SetOptions(o);
        sorter.ReleaseWorkMemory(); // bytes per tet of this method alone
        Random random(1000 + int(method));
        std::vector<double> p2, po, p3, total;
        double bytes = 0.0;
        for (int r = 0; r < repeats; ++r)
        {
          const gum::Camera camera = RandomCamera(random, b, parallel, 16);
          sorter.Sort(camera);
          const gum::VisibilitySortStatistics& s = sorter.Result().statistics;
          p2.push_back(s.phase2Seconds);
          po.push_back(s.occlusionSeconds);
          p3.push_back(s.phase3Seconds);
          total.push_back(s.totalSeconds);
          bytes = double(s.memoryBytes) / double(m.Cells());
        }
        std::string name = gum::SortMethodName(method);
        if (threads == 0)
        {
          name += " (1 thread)";
        }
        TimingRow(m, name.c_str(), parallel, repeats, phase1, gumbench::Median(p2),
          gumbench::Median(po), gumbench::Median(p3), total, bytes);
        if (method == gum::SortMethod::Mpvoc && threads == 1)
        {
          // the same viewpoint again: the cached order
          std::vector<double> cached;
          for (int r = 0; r < repeats; ++r)
          {
            sorter.Sort(RandomCamera(random, b, parallel, 16));
            const gum::Camera camera = RandomCamera(random, b, parallel, 16);
            sorter.Sort(camera);
            sorter.Sort(camera);
            cached.push_back(sorter.Result().statistics.totalSeconds);
          }
          TimingRow(
            m, "MPVOC (cached)", parallel, repeats, 0.0, 0.0, 0.0, 0.0, cached, bytes, true);
        }
      }
    }
    // VTK's own sort, and gum's through the same VTK interface, as the mapper drives them
    auto ug = ToVTK(m);
    vtkNew<vtkCamera> camera;
    vtkNew<vtkCellCenterDepthSort> vtkSort;
    vtkSort->SetInput(ug);
    vtkSort->SetCamera(camera);
    vtkNew<gumVisibilitySort> gumSort;
    gumSort->SetInput(ug);
    gumSort->SetCamera(camera);
    Random random(7);
    std::vector<double> vtkTimes, gumTimes;
    for (int r = 0; r < repeats + 1; ++r)
    {
      ToVTKCamera(RandomCamera(random, b, parallel, 16), camera);
      auto t = Clock::now();
      Traverse(vtkSort);
      const double tv = Since(t);
      t = Clock::now();
      Traverse(gumSort);
      const double tg = Since(t);
      if (r > 0) // the first traversal builds cell centres / phase I
      {
        vtkTimes.push_back(tv);
        gumTimes.push_back(tg);
      }
    }
    TimingRow(m, "vtkCellCenterDepthSort", parallel, repeats, 0.0, 0.0, 0.0, 0.0, vtkTimes, 0.0);
    TimingRow(m, "gumVisibilitySort (MPVOC via vtkVisibilitySort)", parallel, repeats, 0.0, 0.0,
      0.0, 0.0, gumTimes, double(gumSort->GetMemoryInBytes()) / m.Cells());
  }
}

struct Tally
{
  long long pixels = 0, hit = 0, violated = 0, cycles = 0, viewsWithCycles = 0, largest = 0;
  double maxRate = 0.0;
  void Add(const gum::SortOracleReport& r, gum::Index cycleCount, gum::Index largestCycle)
  {
    this->pixels += r.pixels;
    this->hit += r.pixelsHit;
    this->violated += r.violatedPixels;
    this->maxRate = std::max(this->maxRate, r.ViolationRate());
    this->cycles += cycleCount;
    this->viewsWithCycles += cycleCount > 0;
    this->largest = std::max<long long>(this->largest, largestCycle);
  }
};

void ViolationRow(
  const Mesh& m, const std::string& method, bool parallel, int views, const Tally& t)
{
  std::printf("violations,%s,%lld,%s,%s,%d,,,,,,,,,%lld,%lld,%lld,%.6f,%.6f,%lld,%lld,%lld\n",
    m.name.c_str(), (long long)m.Cells(), method.c_str(), parallel ? "parallel" : "perspective",
    views, t.pixels, t.hit, t.violated, t.hit ? double(t.violated) / double(t.hit) : 0.0, t.maxRate,
    t.cycles, t.viewsWithCycles, t.largest);
  std::fflush(stdout);
}

void Violations(const Mesh& m, int views, int pixels)
{
  gum::TetMesh mesh = m.View();
  mesh.BuildAdjacency();
  gum::SortOracle oracle(mesh);
  if (!oracle.Prepare().HasResult())
  {
    std::fprintf(stderr, "oracle failed on %s\n", m.name.c_str());
    return;
  }
  const Bounds b = BoundsOf(m.points);
  const bool convexified = !m.imaginary.empty();
  struct Variant
  {
    std::string name;
    gum::SortMethod method;
    gum::OcclusionConstraints occlusion;
  };
  std::vector<Variant> variants;
  if (convexified)
  {
    variants = { { "MPVOC", gum::SortMethod::Mpvoc, gum::OcclusionConstraints::Off },
      { "MPVO-DFS", gum::SortMethod::MpvoDfs, gum::OcclusionConstraints::Off },
      { "Centroid", gum::SortMethod::Centroid, gum::OcclusionConstraints::Off } };
  }
  else
  {
    variants = { { "Centroid", gum::SortMethod::Centroid, gum::OcclusionConstraints::Auto },
      { "MPVO-BFS", gum::SortMethod::MpvoBfs, gum::OcclusionConstraints::Auto },
      { "MPVO-DFS", gum::SortMethod::MpvoDfs, gum::OcclusionConstraints::Auto },
      { "MPVOC", gum::SortMethod::Mpvoc, gum::OcclusionConstraints::Auto },
      { "MPVOC (no occlusion)", gum::SortMethod::Mpvoc, gum::OcclusionConstraints::Off },
      { "MPVONC", gum::SortMethod::Mpvonc, gum::OcclusionConstraints::Auto },
      { "MPVONCC", gum::SortMethod::Mpvoncc, gum::OcclusionConstraints::Auto } };
  }
  std::vector<gum::VisibilitySorter> sorters(variants.size());
  gum::VisibilitySortCells cells;
  cells.imaginary = convexified ? m.imaginary.data() : nullptr;
  for (std::size_t v = 0; v < variants.size(); ++v)
  {
    sorters[v].SetMesh(&mesh, 1);
    gum::VisibilitySortOptions o;
    o.method = variants[v].method;
    o.occlusion = variants[v].occlusion;
    sorters[v].SetOptions(o);
    sorters[v].SetCells(cells);
  }
  auto ug = ToVTK(m);
  vtkNew<vtkCamera> vtkCam;
  vtkNew<vtkCellCenterDepthSort> vtkSort;
  vtkSort->SetInput(ug);
  vtkSort->SetCamera(vtkCam);
  for (bool parallel : { false, true })
  {
    std::vector<Tally> tallies(variants.size() + 1);
    Random random(parallel ? 4242 : 2424);
    for (int view = 0; view < views; ++view)
    {
      const gum::Camera camera = RandomCamera(random, b, parallel, pixels);
      gum::RayCellSequences sequences;
      oracle.Trace(camera, gum::SortOracleOptions(), sequences);
      for (std::size_t v = 0; v < variants.size(); ++v)
      {
        sorters[v].Sort(camera);
        const gum::VisibilitySortResult& r = sorters[v].Result();
        gum::SortOracleReport report;
        gum::SortOracle::Count(sequences, m.Cells(), r.order, false, r.clusters, report);
        tallies[v].Add(report, r.statistics.cycles, r.statistics.largestCycle);
      }
      ToVTKCamera(camera, vtkCam);
      std::vector<gum::Index> order = Traverse(vtkSort);
      if (convexified)
      {
        order.erase(std::remove_if(order.begin(), order.end(),
                      [&](gum::Index c) { return m.imaginary[c] != 0; }),
          order.end());
      }
      gum::SortOracleReport report;
      gum::SortOracle::Count(sequences, m.Cells(), order, false, {}, report);
      tallies.back().Add(report, 0, 0);
    }
    for (std::size_t v = 0; v < variants.size(); ++v)
    {
      ViolationRow(m, variants[v].name, parallel, views, tallies[v]);
    }
    ViolationRow(m, "vtkCellCenterDepthSort", parallel, views, tallies.back());
  }
}
/**
 * Violation maps for the documentation: one perspective view of `m`, the pixels each method
 * composites in a wrong order (red), right (grey) and empty (white), side by side in a binary
 * PPM image.
 */
void ViolationMaps(const Mesh& m, const char* path, int pixels)
{
  gum::TetMesh mesh = m.View();
  mesh.BuildAdjacency();
  gum::SortOracle oracle(mesh);
  oracle.Prepare();
  const Bounds b = BoundsOf(m.points);
  gum::Camera camera;
  camera.focalPoint = b.center;
  camera.position = b.center + 3.0 * b.radius * glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
  camera.viewUp = glm::dvec3(0, 0, 1);
  camera.viewAngle = 2.0 * std::asin(1.05 / 3.0) * 180.0 / Pi;
  camera.width = camera.height = pixels;
  gum::RayCellSequences sequences;
  oracle.Trace(camera, gum::SortOracleOptions(), sequences);
  std::vector<std::vector<std::uint8_t>> maps;
  std::vector<std::string> names;
  auto add = [&](const std::string& name, const std::vector<gum::Index>& order,
               const std::vector<gum::SortCluster>& clusters) {
    gum::SortOracleReport report;
    std::vector<std::uint8_t> violated;
    gum::SortOracle::Count(sequences, m.Cells(), order, false, clusters, report, &violated);
    for (gum::Index r = 0; r < sequences.NumberOfRays(); ++r)
    {
      if (sequences.offsets[r + 1] > sequences.offsets[r] && !violated[r])
      {
        violated[r] = 2; // covered, right
      }
    }
    maps.push_back(violated);
    std::printf("%s,%.6f\n", name.c_str(), report.ViolationRate());
    names.push_back(name);
  };
  auto ug = ToVTK(m);
  vtkNew<vtkCamera> vtkCam;
  ToVTKCamera(camera, vtkCam);
  vtkNew<vtkCellCenterDepthSort> vtkSort;
  vtkSort->SetInput(ug);
  vtkSort->SetCamera(vtkCam);
  add("vtkCellCenterDepthSort", Traverse(vtkSort), {});
  for (auto variant : { std::make_pair(gum::SortMethod::Mpvoc, gum::OcclusionConstraints::Off),
         std::make_pair(gum::SortMethod::Mpvonc, gum::OcclusionConstraints::Auto),
         std::make_pair(gum::SortMethod::Mpvoc, gum::OcclusionConstraints::Auto) })
  {
    gum::VisibilitySortOptions o;
    o.method = variant.first;
    o.occlusion = variant.second;
    gum::VisibilitySortResult r;
    gum::SortCells(mesh, camera, o, r);
    add(std::string(gum::SortMethodName(o.method)) +
        (o.occlusion == gum::OcclusionConstraints::Off ? " (no occlusion)" : ""),
      r.order, r.clusters);
  }
  FILE* f = std::fopen(path, "wb");
  if (!f)
  {
    return;
  }
  const int w = sequences.width, h = sequences.height, gap = 8;
  const int total = int(maps.size()) * w + (int(maps.size()) - 1) * gap;
  std::fprintf(f, "P6\n%d %d\n255\n", total, h);
  for (int row = h - 1; row >= 0; --row) // PPM rows run top to bottom
  {
    for (std::size_t k = 0; k < maps.size(); ++k)
    {
      for (int col = 0; col < w; ++col)
      {
        const std::uint8_t v = maps[k][std::size_t(row) * w + col];
        const unsigned char rgb[3] = { std::uint8_t(v == 1 ? 220 : (v == 2 ? 200 : 255)),
          std::uint8_t(v == 1 ? 30 : (v == 2 ? 200 : 255)),
          std::uint8_t(v == 1 ? 30 : (v == 2 ? 200 : 255)) };
        std::fwrite(rgb, 1, 3, f);
      }
      if (k + 1 < maps.size())
      {
        const unsigned char white[3] = { 255, 255, 255 };
        for (int g = 0; g < gap; ++g)
        {
          std::fwrite(white, 1, 3, f);
        }
      }
    }
  }
  std::fclose(f);
}
} // namespace

int main(int argc, char** argv)
{
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const long long maxCells = argc > 2 ? std::atoll(argv[2]) : 1000000;
  const int views = argc > 3 ? std::max(0, std::atoi(argv[3])) : 100;
  const int pixels = argc > 4 ? std::max(8, std::atoi(argv[4])) : 64;
  if (argc > 5)
  {
    // documentation picture only: gumBenchVisibilitySort 1 0 0 256 maps.ppm
    ViolationMaps(Generated("TrefoilTube", 20000), argv[5], pixels);
    return 0;
  }
  Header();
  if (views == 0)
  {
    // the long run (minutes per size above 2 M tets): timing only
    for (long long s : { 2000000LL, 5000000LL })
    {
      if (s <= maxCells)
      {
        Timing(Generated("SphereDistance", s, 0.15), repeats);
      }
    }
    for (const char* generator : { "TrefoilTube", "HeatSink" })
    {
      Timing(Generated(generator, 1000000), repeats);
    }
    return 0;
  }

  // ---- timing: 100 k tets up to maxCells ----------------------------------------------------
  std::vector<long long> sizes;
  for (long long s : { 100000LL, 300000LL, 1000000LL, 2000000LL, 5000000LL })
  {
    if (s <= maxCells)
    {
      sizes.push_back(s);
    }
  }
  if (sizes.empty() || sizes.back() < maxCells)
  {
    sizes.push_back(maxCells);
  }
  for (long long s : sizes)
  {
    Timing(Generated("SphereDistance", s, 0.15), repeats);
  }
  for (const char* generator : { "TrefoilTube", "HeatSink" })
  {
    Timing(Generated(generator, 100000), repeats); // 1 M: in the long run (views = 0)
  }

  // ---- violations -----------------------------------------------------------------------------
  const gum::Index target = 20000;
  const Mesh trefoil = Generated("TrefoilTube", target);
  const Mesh heatSink = Generated("HeatSink", target);
  Violations(Generated("SphereDistance", target, 0.15), views, pixels);
  Violations(Curvilinear(16), views, pixels);
  Violations(trefoil, views, pixels);
  Violations(heatSink, views, pixels);
  Violations(Generated("ThreeTetCycle", 3), views, pixels);
  for (const Mesh* m : { &trefoil, &heatSink })
  {
    const Mesh c = Convexified(*m);
    if (!c.name.empty())
    {
      Violations(c, views, pixels);
    }
  }
  Violations(CavityCube(target), views, pixels);
  return 0;
}
