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

/// Median seconds of `repeats` runs, or of one when a run takes more than a second.
double Time(int repeats, const std::function<void()>& f)
{
  const auto a = std::chrono::steady_clock::now();
  f();
  const double first = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
  if (first > 1.0 || repeats <= 1)
  {
    return first;
  }
  std::vector<double> t{ first };
  for (int r = 1; r < repeats; ++r)
  {
    t.push_back(gumbench::TimeIt(1, f));
  }
  return gumbench::Median(t);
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
    [&](std::int64_t b, std::int64_t e)
    {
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
  const auto coordinate = [](double v, int size)
  { return std::clamp(v * (size - 1), 0.0, double(size - 1)); };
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
    const float* e =
      table + 4 * ((std::int64_t((c & 4) ? z1 : z0) * n + ((c & 2) ? y1 : y0)) * n +
                    ((c & 1) ? x1 : x0));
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
              "rms_err_255,updated,threads\n");
  const unsigned threads = gum::NumberOfThreads();
  const auto row = [threads](const std::string& tf, const char* method, const char* lookup,
                     int n, int nl, double seconds, const Error& e, double updated,
                     bool singleThread)
  {
    const long long entries = (long long)n * n * nl;
    std::printf("%s,%s,%s,%d,%d,%lld,%lld,%.6f,%.4f,%.4f,%.4f,%u\n", tf.c_str(), method, lookup,
      n, nl, entries, entries * 16, seconds, e.max, e.rms, updated, singleThread ? 1u : threads);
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
                            gum::PreIntegrationTable& table)
    {
      gum::PreIntegrationTableOptions o;
      o.method = method;
      o.scalarResolution = n;
      o.lengthResolution = nl;
      o.length = length;
      return Time(repeats, [&]() { gum::BuildPreIntegrationTable(tf, o, table); });
    };
    const auto lookup = [](const gum::PreIntegrationTable& t, gum::TableInterpolation mode)
    {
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
        const double s = Time(repeats,
          [&]()
          {
            vtkTable->Modified(); // Initialize rebuilds only when something changed
            vtkTable->Initialize(volume, grid->GetPointData()->GetScalars());
          });
        const float* data = vtkTable->GetPreIntegrationTable(0);
        const auto vtkNearest = [&](double sf, double sb, double l)
        {
          const float* e = vtkTable->GetTableEntry(sf, sb, l, 0);
          gum::SegmentRGBA v;
          v.color = glm::dvec3(e[0], e[1], e[2]);
          v.alpha = e[3];
          return v;
        };
        const auto vtkLinear = [&](double sf, double sb, double l)
        { return Trilinear(data, n, nl, sf, sb, l); };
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

    // ---- local update of a 5 % sub-range (exact 3D) --------------------------------------------
    // the edited function gets nodes at both ends of the sub-range and a changed node inside,
    // so gum::ChangedScalarRange is exactly the 5 % interval
    for (const double low : { 0.475, 0.90 })
    {
      std::vector<gum::ColorNode> colors = tf.GetColorNodes();
      std::vector<gum::ExtinctionNode> base = tf.GetExtinctionNodes();
      const double high = low + 0.05;
      for (double x : { low, low + 0.025, high })
      {
        base.push_back({ x, tf.Extinction(x) });
      }
      std::sort(base.begin(), base.end(),
        [](const gum::ExtinctionNode& a, const gum::ExtinctionNode& b)
        { return a.scalar < b.scalar; });
      std::vector<gum::ExtinctionNode> edited = base;
      for (gum::ExtinctionNode& e : edited)
      {
        if (e.scalar == low + 0.025)
        {
          e.extinction = 3.0 * e.extinction + 1.0;
        }
      }
      gum::TransferFunction before, after;
      before.Set(colors, base, tf.GetColorKind());
      after.Set(colors, edited, tf.GetColorKind());
      for (const auto& [n, nl] : sizes)
      {
        if ((quick && n > 64) || n < 128)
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
        std::vector<double> times;
        for (int r = 0; r < std::min(repeats, 3); ++r)
        {
          table = original;
          const auto a = std::chrono::steady_clock::now();
          gum::UpdatePreIntegrationTable(after, table, nullptr, &report);
          times.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
        }
        gum::BuildPreIntegrationTable(after, o, rebuilt);
        const bool equal = std::memcmp(table.GetData().data(), rebuilt.GetData().data(),
                             table.MemoryInBytes()) == 0;
        if (!equal)
        {
          std::fprintf(stderr, "local update differs from the rebuild\n");
          return 1;
        }
        const std::vector<Segment> edits = Segments(after, 0.0, MaxLength);
        const std::string method = low < 0.5 ? "local_update_mid5pct" : "local_update_end5pct";
        row(name, method.c_str(), "linear", n, nl, gumbench::Median(times),
          Measure(edits, lookup(table, gum::TableInterpolation::Linear)),
          double(report.updatedEntries) / double(report.totalEntries), false);
      }
    }
  }
  return 0;
}
