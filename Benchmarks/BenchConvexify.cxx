// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of convexification (thesis §4.1, F4): wall-clock time and imaginary cells added for
// generated non-convex meshes of growing size. One CSV row per (mesh, size): median of
// `repeats` runs of gum::Convexify with its default options (TetGen in a bounded child process,
// validation on); seconds_tetgen is the TetGen part of the median run.
//   usage: gumBenchConvexify [repeats=3] [maxCells=1000000]
#include "BenchUtilities.h"
#include "gum/Convexify.h"
#include "gum/Generators.h"
#include "gum/Tetrahedralize.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
/// A quarter of a thick annulus (radii 1 to 2, height 1) as a curvilinear grid of about
/// `target` tets (five per hexahedron): non-convex at its inner cylindrical face.
gum::TetMeshData QuarterAnnulus(long long target)
{
  const double hexes = double(target) / 5.0;
  // nr : nt : nz = 1 : 3 : 1 cells
  const int n = std::max(2, int(std::cbrt(hexes / 3.0)));
  const int nr = n + 1, nt = 3 * n + 1, nz = n + 1;
  gum::TetMeshData m;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nt; ++j)
      for (int i = 0; i < nr; ++i)
      {
        const double r = 1.0 + double(i) / (nr - 1);
        const double t = 0.5 * M_PI * double(j) / (nt - 1);
        m.points.insert(m.points.end(), { r * std::cos(t), r * std::sin(t), double(k) / (nz - 1) });
        m.scalars.push_back(r);
      }
  const int dims[3] = { nr, nt, nz };
  gum::TetrahedralizeResult r;
  gum::TetrahedralizeStructured(
    gum::PointView(m.points.data(), m.NumberOfPoints()), dims, gum::HexSplit::Five, r);
  m.tets.assign(r.tets.begin(), r.tets.end());
  return m;
}
} // namespace

int main(int argc, char** argv)
{
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const long long maxCells = argc > 2 ? std::atoll(argv[2]) : 1000000;
  std::printf("mesh,cells,points,boundary_faces,boundary_surfaces,imaginary_cells,"
              "imaginary_percent,new_points,gap_regions,tetgen_cells,seconds,seconds_tetgen,"
              "status\n");
  for (const char* name : { "TrefoilTube", "HeatSink", "QuarterAnnulus" })
  {
    for (long long target : { 10000LL, 30000LL, 100000LL, 300000LL, 1000000LL, 2000000LL })
    {
      if (target > maxCells)
      {
        continue;
      }
      gum::TetMeshData data;
      if (std::string(name) == "QuarterAnnulus")
      {
        data = QuarterAnnulus(target);
      }
      else
      {
        gum::GeneratorOptions options;
        options.targetCells = target;
        if (!gum::GenerateByName(name, options, data).HasResult())
        {
          std::fprintf(stderr, "generation of %s failed\n", name);
          return 1;
        }
      }
      gum::ConvexifyResult result;
      gum::Status status;
      std::vector<double> seconds, tetgen;
      for (int r = 0; r < repeats; ++r)
      {
        gum::TetMesh mesh = data.View();
        const auto start = std::chrono::steady_clock::now();
        status = gum::Convexify(mesh, gum::ConvexifyOptions(), result);
        seconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        tetgen.push_back(result.tetgenSeconds);
      }
      const double median = gumbench::Median(seconds);
      const double n = double(data.NumberOfCells());
      std::printf("%s,%lld,%lld,%lld,%lld,%lld,%.3f,%lld,%lld,%lld,%.4f,%.4f,%s\n", name,
        (long long)data.NumberOfCells(), (long long)data.NumberOfPoints(),
        (long long)result.numberOfBoundaryFaces, (long long)result.numberOfBoundarySurfaces,
        (long long)result.NumberOfImaginaryCells(),
        100.0 * double(result.NumberOfImaginaryCells()) / n, (long long)result.NumberOfNewPoints(),
        (long long)result.numberOfGapRegions, (long long)result.numberOfTetGenCells, median,
        gumbench::Median(tetgen), status.HasResult() ? "ok" : "error");
      std::fflush(stdout);
      if (!status.HasResult())
      {
        std::fprintf(stderr, "%s %lld: %s\n", name, target, status.message.c_str());
      }
    }
  }
  return 0;
}
