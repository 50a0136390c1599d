// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the reference renderer (gum::ReferenceRenderer, gum::RayWalker): render time
// against mesh size (10 k .. 1 M tets) at 256^2 and 512^2, orthographic and perspective, for a
// convex mesh (SphereDistance) and two non-convex ones (TrefoilTube, HeatSink). Two shaders:
// "constant" (constant extinction: measures the walk and compositing) and, at 256^2, "exact"
// (gum::ExactSegmentShader with a piecewise-linear transfer function: the ground-truth cost).
// One CSV row per (mesh, cells, size, projection, shader): median of `repeats` renders, wall
// clock and process CPU time (all threads; less sensitive to other work on the machine), and
// the bytes the walker holds (BVH, orientations, private adjacency: RayWalker::MemoryInBytes).
//   usage: gumBenchReferenceRenderer [repeats=3] [maxCells=1000000]
#include "BenchUtilities.h"
#include "gum/Camera.h"
#include "gum/Generators.h"
#include "gum/Parallel.h"
#include "gum/ReferenceRenderer.h"
#include "gum/SegmentIntegrator.h"
#include "gum/TransferFunction.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

using gumbench::TimeIt;

namespace
{
/// Constant extinction tau and white colour: alpha = 1 - exp(-tau l).
class ConstantExtinctionShader : public gum::SegmentShader
{
public:
  explicit ConstantExtinctionShader(double tau) : Tau(tau) {}
  gum::SegmentRGBA Shade(double, double, double length) const override
  {
    gum::SegmentRGBA r;
    r.alpha = -std::expm1(-this->Tau * length);
    r.color = glm::dvec3(r.alpha);
    return r;
  }

private:
  double Tau;
};

/// A camera that frames the mesh's bounding sphere from a fixed oblique direction.
gum::Camera Frame(const gum::TetMeshData& data, bool parallel, int size)
{
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (gum::Index p = 0; p < data.NumberOfPoints(); ++p)
  {
    const glm::dvec3 x(data.points[3 * p], data.points[3 * p + 1], data.points[3 * p + 2]);
    lo = glm::min(lo, x);
    hi = glm::max(hi, x);
  }
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const double radius = 0.5 * glm::length(hi - lo);
  gum::Camera c;
  c.focalPoint = centre;
  c.viewUp = { 0.0, 0.0, 1.0 };
  c.parallel = parallel;
  c.viewAngle = 30.0;
  c.parallelScale = 1.02 * radius;
  const double distance = 1.02 * radius / std::sin(0.5 * c.viewAngle * 3.14159265358979 / 180.0);
  c.position = centre + distance * glm::normalize(glm::dvec3(0.6, -0.7, 0.4));
  c.width = size;
  c.height = size;
  return c;
}

/// Piecewise-linear transfer function over the scalar range: two soft peaks, colour ramp.
gum::TransferFunction MakeTransferFunction(const std::vector<double>& s, double depthScale)
{
  const auto range = std::minmax_element(s.begin(), s.end());
  const double a = *range.first, b = *range.second, w = b - a;
  std::vector<gum::ColorNode> colours = { { a, { 0.1, 0.2, 1.0 } },
    { a + 0.5 * w, { 0.2, 1.0, 0.3 } }, { b, { 1.0, 0.3, 0.1 } } };
  std::vector<gum::ExtinctionNode> extinction = { { a, 0.0 }, { a + 0.2 * w, 2.0 * depthScale },
    { a + 0.35 * w, 0.1 * depthScale }, { a + 0.6 * w, 0.3 * depthScale },
    { a + 0.7 * w, 4.0 * depthScale }, { b, 0.0 } };
  gum::TransferFunction tf;
  tf.Set(colours, extinction, gum::ColorKind::NonAssociated);
  return tf;
}
} // namespace

int main(int argc, char** argv)
{
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 3;
  const long long maxCells = argc > 2 ? std::atoll(argv[2]) : 1000000;
  std::printf("mesh,cells,width,height,projection,shader,threads,prepare_seconds,render_seconds,"
              "render_cpu_seconds,rays,hit_rays,segments,segments_per_hit_ray,rays_per_second,"
              "segments_per_second,segments_per_cpu_second,walker_bytes\n");
  for (const char* name : { "SphereDistance", "TrefoilTube", "HeatSink" })
  {
    for (long long target : { 10000LL, 100000LL, 1000000LL })
    {
      if (target > maxCells)
      {
        continue;
      }
      gum::GeneratorOptions options;
      options.targetCells = target;
      gum::TetMeshData data;
      if (!gum::GenerateByName(name, options, data).HasResult())
      {
        std::fprintf(stderr, "generation of %s failed\n", name);
        return 1;
      }
      const gum::TetMesh mesh = data.View();
      const gum::ScalarView scalars(data.scalars.data(), data.NumberOfPoints());
      double prepare = 0.0;
      bool prepared = true;
      // Prepare is timed on its own renderer (adjacency + BVH + linear functions)
      prepare = TimeIt(repeats, [&]() {
        gum::ReferenceRenderer r(mesh, scalars);
        prepared = r.Prepare().HasResult() && prepared;
      });
      gum::ReferenceRenderer renderer(mesh, scalars);
      if (!prepared || !renderer.Prepare().HasResult())
      {
        std::fprintf(stderr, "prepare failed for %s\n", name);
        return 1;
      }
      const ConstantExtinctionShader constant(1.0);
      const gum::TransferFunction tf = MakeTransferFunction(data.scalars, 1.0);
      const gum::ExactSegmentShader exact(tf);
      for (int size : { 256, 512 })
      {
        for (bool parallel : { true, false })
        {
          for (int which = 0; which < 2; ++which)
          {
            if (which == 1 && size != 256)
            {
              continue; // the exact shader costs ~10x; one size shows it
            }
            const gum::SegmentShader& shader =
              which == 0 ? static_cast<const gum::SegmentShader&>(constant) : exact;
            const gum::Camera camera = Frame(data, parallel, size);
            gum::ReferenceImage image;
            bool ok = true;
            std::vector<double> cpu;
            const double seconds = TimeIt(repeats, [&]() {
              const std::clock_t c0 = std::clock();
              ok = renderer.Render(camera, shader, image).HasResult() && ok;
              cpu.push_back(double(std::clock() - c0) / CLOCKS_PER_SEC);
            });
            const double cpuSeconds = gumbench::Median(cpu);
            if (!ok)
            {
              std::fprintf(stderr, "render failed for %s\n", name);
              return 1;
            }
            const gum::RenderStatistics& s = image.statistics;
            std::printf(
              "%s,%lld,%d,%d,%s,%s,%u,%.6f,%.6f,%.6f,%lld,%lld,%lld,%.2f,%.0f,%.0f,%.0f,%zu\n",
              name, (long long)data.NumberOfCells(), size, size, parallel ? "ortho" : "perspective",
              which == 0 ? "constant" : "exact", gum::NumberOfThreads(), prepare, seconds,
              cpuSeconds, (long long)s.rays, (long long)s.hitRays, (long long)s.segments,
              s.hitRays ? double(s.segments) / double(s.hitRays) : 0.0, double(s.rays) / seconds,
              double(s.segments) / seconds, double(s.segments) / cpuSeconds,
              renderer.Walker().MemoryInBytes());
            std::fflush(stdout);
          }
        }
      }
    }
  }
  return 0;
}
