// SPDX-License-Identifier: BSD-3-Clause
// The pre-integration table's axes: uniform (thesis §3.1) against placed on the transfer
// function (gum::ScalarAxis::TransferFunction with gum::LengthAxis::OpticalDepth), for the 3D
// table (THESIS_PT) and the 2D table linear in l (FAST_2D), on the scenes of issue 13: one
// opacity tent of 1/200 and of 1/1000 of the range (extinction 13.8 per unit at its peak, what
// VTK's opacity 1 becomes with the default opacity clamp, and 500 per unit: opaque cells), and a
// smooth ramp to 300 per unit (thick cells). One CSV row per (function, method, axes, size):
//   seconds      median wall-clock build time (all cores), cpu_seconds its process CPU time
//   rms_err_255  RMS and largest |lookup - exact| over RGBA in 1/255 over 20 000 random segments:
//   max_err_255  s_f, s_b half uniform in the range, half uniform in a random interval between
//                breakpoints (gum::EstimateTableError's sampling), l uniform in [0, 1]; the exact
//                value is the closed form across the control points (double)
//   nodes_on_feature  scalar nodes inside the tent (its interval for the ramp)
//   usage: gumBenchTableAxes [repeats=3] [maxResolution=512]
#include "BenchUtilities.h"

#include "gum/PreIntegrationTable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

namespace
{
double CpuSeconds()
{
  return double(std::clock()) / CLOCKS_PER_SEC;
}

gum::TransferFunction Tent(double width, double height)
{
  gum::TransferFunction tf;
  tf.Set({ { 0.0, { 0.2, 0.4, 1.0 } }, { 0.5, { 1.0, 0.9, 0.3 } }, { 1.0, { 1.0, 0.3, 0.1 } } },
    { { 0.0, 0.0 }, { 0.55 - 0.5 * width, 0.0 }, { 0.55, height }, { 0.55 + 0.5 * width, 0.0 },
      { 1.0, 0.0 } },
    gum::ColorKind::NonAssociated);
  return tf;
}
} // namespace

int main(int argc, char** argv)
{
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const int maxResolution = argc > 2 ? std::atoi(argv[2]) : 512;
  struct Function
  {
    std::string name;
    gum::TransferFunction tf;
    double low, high; ///< the feature
  };
  std::vector<Function> functions;
  for (double height : { 13.8, 500.0 })
  {
    for (int inverse : { 200, 1000 })
    {
      const double w = 1.0 / inverse;
      functions.push_back(
        { "tent" + std::to_string(inverse) + "_tau" + std::to_string(int(std::lround(height))),
          Tent(w, height), 0.55 - 0.5 * w, 0.55 + 0.5 * w });
    }
  }
  gum::TransferFunction ramp;
  ramp.Set({ { 0.0, { 1.0, 0.0, 0.0 } }, { 1.0, { 0.0, 1.0, 0.5 } } },
    { { 0.0, 0.0 }, { 1.0, 300.0 } }, gum::ColorKind::NonAssociated);
  functions.push_back({ "ramp_tau300", ramp, 0.0, 1.0 });

  std::printf("tf,method,axes,resolution,length_resolution,seconds,cpu_seconds,rms_err_255,"
              "max_err_255,nodes_on_feature\n");
  for (const Function& f : functions)
  {
    for (gum::PreIntegrationMethod method :
      { gum::PreIntegrationMethod::Exact3D, gum::PreIntegrationMethod::LinearLength2D })
    {
      const bool is3D = method == gum::PreIntegrationMethod::Exact3D;
      for (int n : { 32, 64, 128, 256, 512 })
      {
        if (n > maxResolution || (is3D && n > 256))
        {
          continue;
        }
        const int nl = is3D ? 64 : 1;
        for (bool adapted : { false, true })
        {
          gum::PreIntegrationTableOptions o;
          o.method = method;
          o.scalarResolution = n;
          o.lengthResolution = nl;
          o.length = is3D ? 1.0 : 0.25; // FAST_2D: l_bar a quarter of the longest length
          o.scalarAxis = adapted ? gum::ScalarAxis::TransferFunction : gum::ScalarAxis::Uniform;
          o.lengthAxis = adapted ? gum::LengthAxis::OpticalDepth : gum::LengthAxis::Uniform;
          gum::PreIntegrationTable table;
          double cpu = 0.0;
          std::vector<double> cpus;
          const double seconds = gumbench::TimeIt(repeats, [&]() {
            const double c0 = CpuSeconds();
            gum::BuildPreIntegrationTable(f.tf, o, table);
            cpus.push_back(CpuSeconds() - c0);
          });
          cpu = gumbench::Median(cpus);
          gum::TableErrorEstimate e;
          gum::EstimateTableError(table, f.tf, 20000, 1.0, 7, e);
          const std::vector<double>& nodes = table.ScalarNodes();
          const long inside = std::count_if(
            nodes.begin(), nodes.end(), [&](double s) { return s >= f.low && s <= f.high; });
          std::printf("%s,%s,%s,%d,%d,%.6f,%.6f,%.4f,%.4f,%ld\n", f.name.c_str(),
            is3D ? "exact3d" : "linear_length2d", adapted ? "adapted" : "uniform", n, nl, seconds,
            cpu, 255.0 * e.rms, 255.0 * e.maximum, inside);
          std::fflush(stdout);
        }
      }
    }
  }
  return 0;
}
