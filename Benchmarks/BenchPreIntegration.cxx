// SPDX-License-Identifier: BSD-3-Clause
// Pre-integration tables: build time against table error, every gum method and resolution, and
// VTK's vtkUnstructuredGridPreIntegration in the same run on the same transfer function and
// resolution. One CSV row per (transfer function, method, lookup, resolution):
//   seconds        median wall-clock build time (gum: all cores; VTK: one thread)
//   max_err_255    largest |table lookup - exact| over any RGBA channel, in units of 1/255,
//   rms_err_255    and its RMS, over 20 000 random segments (s_f, s_b uniform in the range,
//                  l uniform in the method's length range); the exact value is
//                  gum::IntegrateSegment (adaptive Gauss-Kronrod, error < 1e-12)
//   updated        fraction of the entries a local update recomputed (1 for builds)
//   threads        threads used
//   edit_width     local updates: width of the edited sub-range (fraction of the scalar range)
//   rebuild_seconds local updates: median full build of the edited table, timed alongside
//   cpu_seconds    median process CPU time of the build or update (all threads)
//   rebuild_cpu_seconds  local updates: the same for the full build
// Transfer functions (a vtkVolumeProperty converted by gumTransferFunctionAdapter with VTK's
// unstructured-grid convention tau = o / u, so both libraries integrate the same function):
//   smooth  six opacity nodes, five colours, optical depth up to 4 over the longest segment
//   peak    opacity 0 except a triangle of width 1/512 of the range (delta-like), white
// Lengths: the table covers 0 .. lMax = 2 (VTK: the largest cell diagonal, a tetrahedron made
// for it); exact 2D at l = lMax / 2; linear-in-l at l_bar = lMax / 4, evaluated on
// l in [0, 2 l_bar]; integral functions on l in [0, lMax].
//   usage: gumBenchPreIntegration [repeats=3] [maxCells=1000000]
//   (maxCells below 1,000,000: quick mode, 3D tables up to 64^3)
#include "BenchUtilities.h"
#include "gumTransferFunctionAdapter.h"

#include "gum/Parallel.h"
#include "gum/PreIntegrationTable.h"
#include "gum/SegmentIntegrator.h"

#include <vtkAutoInit.h>
#include <vtkCellType.h>
#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridPreIntegration.h>
#include <vtkUnstructuredGridVolumeRayCastMapper.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <random>
#include <string>
#include <vector>

// the ray-cast mapper (only the holder of the grid VTK's table reads its longest cell from)
// needs its image display helper, an OpenGL2 override
VTK_MODULE_INIT(vtkRenderingVolumeOpenGL2);

namespace
{
const double MaxLength = 2.0;

struct Segment
{
  double sf, sb, l;
  gum::SegmentRGBA exact;
};

struct Error
{
  double max = 0.0;
  double rms = 0.0;
};

/// Process CPU seconds (all threads) of the last Time() call: the median over its runs. Less
/// sensitive than wall-clock time to other work on a shared machine; printed with each row.
double LastCpuSeconds = 0.0;

/// Median wall-clock seconds of `repeats` runs, or of one when a run takes more than a second;
/// sets LastCpuSeconds.
double Time(int repeats, const std::function<void()>& f)
{
  std::vector<double> wall, cpu;
  for (int r = 0; r < std::max(repeats, 1); ++r)
  {
    const std::clock_t c = std::clock();
    const auto a = std::chrono::steady_clock::now();
    f();
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
    cpu.push_back(double(std::clock() - c) / CLOCKS_PER_SEC);
    if (wall.front() > 1.0)
    {
      break;
    }
  }
  LastCpuSeconds = gumbench::Median(cpu);
  return gumbench::Median(wall);
}

std::vector<Segment> Segments(const gum::TransferFunction& tf, double l0, double l1)
{
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> s(0.0, 1.0), l(l0, l1);
  std::vector<Segment> out(20000);
  for (Segment& g : out)
  {
    g.sf = s(rng);
    g.sb = s(rng);
    g.l = l(rng);
  }
  gum::ParallelFor(
    std::int64_t(out.size()),
    [&](std::int64_t b, std::int64_t e) {
      for (std::int64_t i = b; i < e; ++i)
      {
        gum::SegmentIntegrationResult r;
        gum::IntegrateSegment(tf, out[i].sf, out[i].sb, out[i].l, {}, r);
        out[i].exact = r.rgba;
      }
    },
    256);
  return out;
}

Error Measure(const std::vector<Segment>& segments,
  const std::function<gum::SegmentRGBA(double, double, double)>& lookup)
{
  Error e;
  double sum = 0.0;
  for (const Segment& g : segments)
  {
    const gum::SegmentRGBA v = lookup(g.sf, g.sb, g.l);
    const double d[4] = { v.color.x - g.exact.color.x, v.color.y - g.exact.color.y,
      v.color.z - g.exact.color.z, v.alpha - g.exact.alpha };
    for (double x : d)
    {
      e.max = std::max(e.max, std::abs(x));
      sum += x * x;
    }
  }
  e.max *= 255.0;
  e.rms = 255.0 * std::sqrt(sum / (4.0 * segments.size()));
  return e;
}

/// Trilinear lookup in a node-centred RGBA table of n x n x nl entries over [0, 1]^2 x [0, lMax].
gum::SegmentRGBA Trilinear(const float* table, int n, int nl, double sf, double sb, double l)
{
  const auto coordinate = [](double v, int size) {
    return std::clamp(v * (size - 1), 0.0, double(size - 1));
  };
  const double x = coordinate(sf, n), y = coordinate(sb, n), z = coordinate(l / MaxLength, nl);
  const int x0 = std::min(int(x), n - 1), y0 = std::min(int(y), n - 1),
            z0 = std::min(int(z), nl - 1);
  const int x1 = std::min(x0 + 1, n - 1), y1 = std::min(y0 + 1, n - 1),
            z1 = std::min(z0 + 1, nl - 1);
  double out[4] = { 0, 0, 0, 0 };
  for (int c = 0; c < 8; ++c)
  {
    const double w = ((c & 1) ? x - x0 : 1 - (x - x0)) * ((c & 2) ? y - y0 : 1 - (y - y0)) *
      ((c & 4) ? z - z0 : 1 - (z - z0));
    const float* e = table +
      4 * ((std::int64_t((c & 4) ? z1 : z0) * n + ((c & 2) ? y1 : y0)) * n + ((c & 1) ? x1 : x0));
    for (int k = 0; k < 4; ++k)
    {
      out[k] += w * e[k];
    }
  }
  gum::SegmentRGBA v;
  v.color = glm::dvec3(out[0], out[1], out[2]);
  v.alpha = out[3];
  return v;
}

/// The transfer functions as VTK properties (opacity nodes repeated in the colour function: VTK
/// 9.2's integrator splits segments only at colour nodes).
void MakeProperty(const std::string& name, vtkVolumeProperty* property)
{
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkColorTransferFunction> color;
  double unit = 0.25;
  if (name == "smooth")
  {
    const double nodes[6][2] = { { 0.0, 0.0 }, { 0.2, 0.3 }, { 0.4, 0.05 }, { 0.6, 0.5 },
      { 0.8, 0.1 }, { 1.0, 0.4 } };
    for (const auto& p : nodes)
    {
      opacity->AddPoint(p[0], p[1]);
    }
    color->AddRGBPoint(0.0, 0.1, 0.1, 0.9);
    color->AddRGBPoint(0.25, 0.1, 0.8, 0.8);
    color->AddRGBPoint(0.5, 0.2, 0.9, 0.2);
    color->AddRGBPoint(0.75, 0.9, 0.8, 0.1);
    color->AddRGBPoint(1.0, 0.9, 0.1, 0.1);
  }
  else
  {
    unit = 0.01; // tau up to 100 in the peak
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(0.5 - 1.0 / 1024, 0.0);
    opacity->AddPoint(0.5, 1.0);
    opacity->AddPoint(0.5 + 1.0 / 1024, 0.0);
    opacity->AddPoint(1.0, 0.0);
    color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
    color->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
  }
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    double node[4], rgb[3];
    opacity->GetNodeValue(i, node);
    color->GetColor(node[0], rgb);
    color->AddRGBPoint(node[0], rgb[0], rgb[1], rgb[2]);
  }
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(unit);
}

/// One tetrahedron whose bounding-box diagonal is MaxLength, scalars spanning [0, 1].
void MakeGrid(vtkUnstructuredGrid* grid)
{
  const double a = MaxLength / std::sqrt(3.0);
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(a, 0, 0);
  points->InsertNextPoint(0, a, 0);
  points->InsertNextPoint(0, 0, a);
  grid->SetPoints(points);
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  grid->InsertNextCell(VTK_TETRA, 4, ids);
  vtkNew<vtkFloatArray> s;
  s->SetName("s");
  for (double v : { 0.0, 1.0, 0.5, 0.25 })
  {
    s->InsertNextValue(float(v));
  }
  grid->GetPointData()->SetScalars(s);
}
} // namespace

int main(int argc, char** argv)
{
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const long long maxCells = argc > 2 ? std::atoll(argv[2]) : 1000000;
  const bool quick = maxCells < 1000000;
  std::printf("tf,method,lookup,resolution,length_resolution,entries,bytes,seconds,max_err_255,"
              "rms_err_255,updated,threads,edit_width,rebuild_seconds,cpu_seconds,"
              "rebuild_cpu_seconds\n");
  const unsigned threads = gum::NumberOfThreads();
  const auto row = [threads](const std::string& tf, const char* method, const char* lookup, int n,
                     int nl, double seconds, const Error& e, double updated, bool singleThread,
                     double editWidth = 0.0, double rebuild = 0.0, double rebuildCpu = 0.0) {
    const long long entries = (long long)n * n * nl;
    std::printf("%s,%s,%s,%d,%d,%lld,%lld,%.6f,%.4f,%.4f,%.4f,%u,%.4f,%.6f,%.6f,%.6f\n", tf.c_str(),
      method, lookup, n, nl, entries, entries * 16, seconds, e.max, e.rms, updated,
      singleThread ? 1u : threads, editWidth, rebuild, LastCpuSeconds, rebuildCpu);
    std::fflush(stdout);
  };

  vtkNew<vtkUnstructuredGrid> grid;
  MakeGrid(grid);
  vtkNew<vtkUnstructuredGridVolumeRayCastMapper> mapper;
  mapper->SetInputData(grid);

  for (const std::string name : { "smooth", "peak" })
  {
    vtkNew<vtkVolumeProperty> property;
    MakeProperty(name, property);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);

    gumTransferFunctionAdapter::Options options;
    options.mapping = gumTransferFunctionAdapter::OpacityMapping::LinearAttenuation;
    const double range[2] = { 0.0, 1.0 };
    gum::TransferFunction tf;
    std::string error;
    if (!gumTransferFunctionAdapter::Convert(property, range, options, tf, error))
    {
      std::fprintf(stderr, "transfer function: %s\n", error.c_str());
      return 1;
    }
    const std::vector<Segment> all = Segments(tf, 0.0, MaxLength);
    const std::vector<Segment> half = Segments(tf, 0.5 * MaxLength, 0.5 * MaxLength);
    const std::vector<Segment> thin = Segments(tf, 0.0, 0.5 * MaxLength);

    const auto gumTable = [&](gum::PreIntegrationMethod method, int n, int nl, double length,
                            gum::PreIntegrationTable& table) {
      gum::PreIntegrationTableOptions o;
      o.method = method;
      o.scalarResolution = n;
      o.lengthResolution = nl;
      o.length = length;
      return Time(repeats, [&]() { gum::BuildPreIntegrationTable(tf, o, table); });
    };
    const auto lookup = [](const gum::PreIntegrationTable& t, gum::TableInterpolation mode) {
      return [&t, mode](double sf, double sb, double l) { return t.Lookup(sf, sb, l, mode); };
    };

    // ---- exact 3D (gum) and vtkUnstructuredGridPreIntegration at the same resolutions ------
    std::vector<std::pair<int, int>> sizes = { { 32, 32 }, { 64, 64 }, { 128, 64 }, { 128, 128 },
      { 256, 256 } };
    for (const auto& [n, nl] : sizes)
    {
      if (quick && n > 64)
      {
        continue;
      }
      {
        gum::PreIntegrationTable table;
        const double s = gumTable(gum::PreIntegrationMethod::Exact3D, n, nl, MaxLength, table);
        row(name, "exact3d", "linear", n, nl, s,
          Measure(all, lookup(table, gum::TableInterpolation::Linear)), 1.0, false);
        row(name, "exact3d", "nearest", n, nl, s,
          Measure(all, lookup(table, gum::TableInterpolation::Nearest)), 1.0, false);
      }
      for (bool incremental : { true, false })
      {
        if (!incremental && (long long)n * n * nl > 128LL * 128 * 64)
        {
          continue; // integrating every entry through VTK's arrays takes minutes
        }
        vtkNew<vtkUnstructuredGridPreIntegration> vtkTable;
        vtkTable->SetIntegrationTableScalarResolution(n);
        vtkTable->SetIntegrationTableLengthResolution(nl);
        vtkTable->SetIncrementalPreIntegration(incremental);
        const double s = Time(repeats, [&]() {
          vtkTable->Modified(); // Initialize rebuilds only when something changed
          vtkTable->Initialize(volume, grid->GetPointData()->GetScalars());
        });
        const float* data = vtkTable->GetPreIntegrationTable(0);
        const auto vtkNearest = [&](double sf, double sb, double l) {
          const float* e = vtkTable->GetTableEntry(sf, sb, l, 0);
          gum::SegmentRGBA v;
          v.color = glm::dvec3(e[0], e[1], e[2]);
          v.alpha = e[3];
          return v;
        };
        const auto vtkLinear = [&](double sf, double sb, double l) {
          return Trilinear(data, n, nl, sf, sb, l);
        };
        const char* method = incremental ? "vtk_incremental" : "vtk_direct";
        row(name, method, "linear", n, nl, s, Measure(all, vtkLinear), 1.0, true);
        row(name, method, "nearest", n, nl, s, Measure(all, vtkNearest), 1.0, true);
      }
    }

    // ---- 2D tables --------------------------------------------------------------------------
    for (int n : { 64, 128, 256, 512, 1024 })
    {
      gum::PreIntegrationTable table;
      double s = gumTable(gum::PreIntegrationMethod::Exact2D, n, 1, 0.5 * MaxLength, table);
      row(name, "exact2d", "linear", n, 1, s,
        Measure(half, lookup(table, gum::TableInterpolation::Linear)), 1.0, false);
      s = gumTable(gum::PreIntegrationMethod::LinearLength2D, n, 1, 0.25 * MaxLength, table);
      row(name, "linear_length2d", "linear", n, 1, s,
        Measure(thin, lookup(table, gum::TableInterpolation::Linear)), 1.0, false);
      s = gumTable(gum::PreIntegrationMethod::IntegralFunctions, n, 1, 0.0, table);
      row(name, "integral", "linear", n, 1, s,
        Measure(all, lookup(table, gum::TableInterpolation::Linear)), 1.0, false);
      s = gumTable(gum::PreIntegrationMethod::IntegralFunctionsAttenuated, n, 1, 0.0, table);
      row(name, "integral_attenuated", "linear", n, 1, s,
        Measure(all, lookup(table, gum::TableInterpolation::Linear)), 1.0, false);
    }

    // ---- local updates (exact 3D): an edit of width w at the top end [1 - w, 1] and in the
    // middle [0.5 - w/2, 0.5 + w/2]. The edited function gets nodes at both ends of the
    // sub-range and a changed node inside, so gum::ChangedScalarRange is exactly the interval.
    // Every entry whose [min(s_f, s_b), max(s_f, s_b)] meets [a, b] changes value (it integrates
    // over the edit), a fraction 1 - a^2 - (1 - b)^2 of the table: 2w - w^2 at the end
    // (proportional to w), 2 a (1 - a) + ... in the middle (half the table even for w -> 0).
    // rebuild_seconds: a full build of the same table, timed next to the update.
    const std::vector<double> widths =
      quick ? std::vector<double>{ 0.05 } : std::vector<double>{ 0.01, 0.02, 0.05, 0.1, 0.2 };
    for (const bool middle : { true, false })
    {
      for (const double w : widths)
      {
        const double low = middle ? 0.5 - 0.5 * w : 1.0 - w;
        const double high = middle ? 0.5 + 0.5 * w : 1.0;
        const double centre = 0.5 * (low + high);
        std::vector<gum::ExtinctionNode> base = tf.GetExtinctionNodes();
        for (double x : { low, centre, high })
        {
          const bool present = std::any_of(
            base.begin(), base.end(), [x](const gum::ExtinctionNode& e) { return e.scalar == x; });
          if (!present)
          {
            base.push_back({ x, tf.Extinction(x) });
          }
        }
        std::sort(
          base.begin(), base.end(), [](const gum::ExtinctionNode& a, const gum::ExtinctionNode& b) {
            return a.scalar < b.scalar;
          });
        std::vector<gum::ExtinctionNode> edited = base;
        for (gum::ExtinctionNode& e : edited)
        {
          if (e.scalar == centre)
          {
            e.extinction = 3.0 * e.extinction + 1.0;
          }
        }
        gum::TransferFunction before, after;
        before.Set(tf.GetColorNodes(), base, tf.GetColorKind());
        after.Set(tf.GetColorNodes(), edited, tf.GetColorKind());
        for (const auto& [n, nl] : sizes)
        {
          // the sweep at 128^2 x 64 (the target size); w = 5 % also at the larger tables
          if ((quick && n > 64) || (!quick && n < 128) || (w != 0.05 && (n != 128 || nl != 64)))
          {
            continue;
          }
          gum::PreIntegrationTableOptions o;
          o.scalarResolution = n;
          o.lengthResolution = nl;
          o.length = MaxLength;
          gum::PreIntegrationTable original, table, rebuilt;
          gum::BuildPreIntegrationTable(before, o, original);
          gum::TableUpdateReport report;
          const int r = std::min(repeats, 3);
          const double rebuildSeconds =
            Time(r, [&]() { gum::BuildPreIntegrationTable(after, o, rebuilt); });
          const double rebuildCpu = LastCpuSeconds;
          std::vector<double> wall, cpu; // the copy of the original table is not timed
          for (int k = 0; k < r; ++k)
          {
            table = original;
            const std::clock_t c = std::clock();
            const auto a = std::chrono::steady_clock::now();
            gum::UpdatePreIntegrationTable(after, table, nullptr, &report);
            wall.push_back(
              std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
            cpu.push_back(double(std::clock() - c) / CLOCKS_PER_SEC);
          }
          const double updateSeconds = gumbench::Median(wall);
          LastCpuSeconds = gumbench::Median(cpu);
          const bool equal = std::memcmp(table.GetData().data(), rebuilt.GetData().data(),
                               table.MemoryInBytes()) == 0;
          if (!equal || report.changedLow < low || report.changedHigh > high)
          {
            std::fprintf(stderr, "local update differs from the rebuild or the range\n");
            return 1;
          }
          const std::vector<Segment> edits = Segments(after, 0.0, MaxLength);
          row(name, middle ? "local_update_mid" : "local_update_end", "linear", n, nl,
            updateSeconds, Measure(edits, lookup(table, gum::TableInterpolation::Linear)),
            double(report.updatedEntries) / double(report.totalEntries), false, w, rebuildSeconds,
            rebuildCpu);
        }
      }
    }
  }
  return 0;
}
