// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of edge-collapse simplification (thesis §4.2, F5-F11): reduction against error and
// time, gum's collapses in the convexified mesh next to VTK's vtkUnstructuredGridQuadricDecimation
// on the original mesh, in the same run, on the same data. One CSV row per (mesh, cells, method,
// target reduction):
//   real_cells       real cells left (VTK: all its cells)
//   seconds          the whole simplification call (gum: validation, boundary analysis,
//                    quadrics, the loop and the output; not the convexification, reported apart
//                    as convexify_seconds), wall clock
//   collapses_per_s  gum's accepted collapses per wall-clock second of that whole call
//   cpu_seconds      processor time of the whole call (the machine may be shared: wall time
//                    then exceeds it)
//   setup_cpu_seconds   gum: processor time of the set-up (validation, incidence, OpenMesh
//                    boundary surface, quadrics)
//   loop_seconds, loop_cpu_seconds   gum: wall and processor time of the simplification loop
//                    alone (filling the queue, popping it, testing, committing, re-queueing)
//   queue_cpu_seconds   gum: the part of loop_cpu_seconds spent filling the queue with every
//                    edge at the start of each pass
//   loop_collapses_per_s, loop_collapses_per_cpu_s   gum: collapses / loop_seconds and
//                    collapses / loop_cpu_seconds (the rate of the target)
// With repeats > 1 every time is the median of the runs.
//   inverted, flat   cells with a negative / zero exact orientation in the result
//   smallest_shape, slivers   the smallest volume / longest edge^3 over the result's cells
//                    (imaginary ones too; a regular tetrahedron has 0.118), and the number of
//                    cells below 1e-6
//   self_intersections  pairs of intersecting boundary triangles (exact, only up to 3000
//                    boundary triangles; -1 when skipped)
//   hausdorff, boundary_rms   distance between the original boundary surface and the result's
//                    (symmetric, vertex to surface), relative to the bounding-box diagonal
//   scalar_max, scalar_rms   |s_result(x) - s(x)| at the original points x, relative to the
//                    scalar range (points outside the result are counted in `outside`)
//   image_rms, image_max     error of an exactly pre-integrated rendering (gum::ReferenceRenderer
//                    with gum::ExactSegmentShader, 160 x 160, real cells only) of the result
//                    against the same rendering of the unsimplified mesh, in 1/255
// Methods: gum's greedy (exact priority-queue) order with the midpoint, best and optimal
// placements, gum's multiple-choice selection (EdgeSelection::MultipleChoice, 8 candidates per
// step, seed 1: "_mc") with the midpoint and optimal placements, and VTK's decimation.
// Sizes: 10 k and 100 k cells, every method and reduction; with maxCells >= 1 M also the 1 M
// trefoil: gum's midpoint placement in both selection modes at reductions 0.5 and 0.9 and its
// optimal placement in both at 0.9, one run each (the default run stays short: about 4
// minutes on the shared machine).
// A third argument runs only the methods whose label contains it (and the sizes of at least
// 100 k cells when it is given), for quick comparisons.
//   usage: gumBenchEdgeCollapse [repeats=1] [maxCells=1000000] [method-filter]
#include "gum/Camera.h"
#include "gum/ConvexHull.h"
#include "gum/Convexify.h"
#include "gum/EdgeCollapse.h"
#include "gum/Generators.h"
#include "gum/ImageMetrics.h"
#include "gum/Predicates.h"
#include "gum/ReferenceRenderer.h"
#include "gum/SegmentIntegrator.h"
#include "gum/TransferFunction.h"

#include <vtkCellArray.h>
#include <vtkCellLocator.h>
#include <vtkDoubleArray.h>
#include <vtkGenericCell.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProbeFilter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridQuadricDecimation.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// The median of the values (the mean of the middle two for an even count); 0 when empty.
double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// A tetrahedral mesh (points, cells, scalars, imaginary flags) in plain arrays.
struct Mesh
{
  std::vector<double> points;
  std::vector<std::int64_t> tets;
  std::vector<double> scalars;
  std::vector<std::uint8_t> imaginary;
  gum::Index Cells() const { return gum::Index(this->tets.size() / 4); }
  gum::Index Points() const { return gum::Index(this->points.size() / 3); }
  gum::TetMesh View() const
  {
    return gum::TetMesh(gum::PointView(this->points.data(), this->Points()),
      gum::TetView(this->tets.data(), this->Cells()));
  }
};

vtkSmartPointer<vtkUnstructuredGrid> ToVTK(const Mesh& m, bool realOnly)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(m.Points());
  for (gum::Index p = 0; p < m.Points(); ++p)
  {
    points->SetPoint(p, &m.points[std::size_t(3 * p)]);
  }
  ug->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  for (gum::Index t = 0; t < m.Cells(); ++t)
  {
    if (realOnly && !m.imaginary.empty() && m.imaginary[std::size_t(t)])
    {
      continue;
    }
    const vtkIdType ids[4] = { m.tets[std::size_t(4 * t)], m.tets[std::size_t(4 * t + 1)],
      m.tets[std::size_t(4 * t + 2)], m.tets[std::size_t(4 * t + 3)] };
    cells->InsertNextCell(4, ids);
  }
  ug->SetCells(VTK_TETRA, cells);
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  s->SetNumberOfValues(m.Points());
  for (gum::Index p = 0; p < m.Points(); ++p)
  {
    s->SetValue(p, m.scalars.empty() ? 0.0 : m.scalars[std::size_t(p)]);
  }
  ug->GetPointData()->SetScalars(s);
  return ug;
}

Mesh FromVTK(vtkUnstructuredGrid* ug)
{
  Mesh m;
  for (vtkIdType p = 0; p < ug->GetNumberOfPoints(); ++p)
  {
    double x[3];
    ug->GetPoint(p, x);
    m.points.insert(m.points.end(), { x[0], x[1], x[2] });
  }
  vtkDataArray* s = ug->GetPointData()->GetScalars();
  for (vtkIdType p = 0; p < ug->GetNumberOfPoints(); ++p)
  {
    m.scalars.push_back(s ? s->GetComponent(p, 0) : 0.0);
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType t = 0; t < ug->GetNumberOfCells(); ++t)
  {
    ug->GetCellPoints(t, ids);
    if (ids->GetNumberOfIds() != 4)
    {
      continue;
    }
    for (int k = 0; k < 4; ++k)
    {
      m.tets.push_back(ids->GetId(k));
    }
  }
  m.imaginary.assign(std::size_t(m.Cells()), 0);
  return m;
}

/// The faces between real cells and imaginary cells or the outside.
std::vector<std::array<gum::Index, 3>> RealBoundary(const Mesh& m)
{
  gum::TetMesh view = m.View();
  view.BuildAdjacency();
  std::vector<std::array<gum::Index, 3>> faces;
  for (gum::Index t = 0; t < m.Cells(); ++t)
  {
    if (m.imaginary[std::size_t(t)])
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      const gum::Index u = view.Neighbor(t, i);
      if (u < 0 || m.imaginary[std::size_t(u)])
      {
        faces.push_back(
          { view.FacePoint(t, i, 0), view.FacePoint(t, i, 1), view.FacePoint(t, i, 2) });
      }
    }
  }
  return faces;
}

vtkSmartPointer<vtkPolyData> Surface(const Mesh& m, const std::vector<std::array<gum::Index, 3>>& f)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(m.Points());
  for (gum::Index p = 0; p < m.Points(); ++p)
  {
    points->SetPoint(p, &m.points[std::size_t(3 * p)]);
  }
  pd->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  for (const auto& t : f)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  pd->SetPolys(polys);
  return pd;
}

/// Largest and RMS distance from the vertices of surface `from` to surface `to`.
void OneSided(vtkPolyData* from, const std::vector<std::array<gum::Index, 3>>& faces,
  vtkPolyData* to, double& worst, double& sumSquares, double& count)
{
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(to);
  locator->BuildLocator();
  std::vector<char> used(std::size_t(from->GetNumberOfPoints()), 0);
  for (const auto& t : faces)
  {
    used[std::size_t(t[0])] = used[std::size_t(t[1])] = used[std::size_t(t[2])] = 1;
  }
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType p = 0; p < from->GetNumberOfPoints(); ++p)
  {
    if (!used[std::size_t(p)])
    {
      continue;
    }
    double x[3], closest[3], d2;
    vtkIdType cellId;
    int subId;
    from->GetPoint(p, x);
    locator->FindClosestPoint(x, closest, cell, cellId, subId, d2);
    worst = std::max(worst, std::sqrt(d2));
    sumSquares += d2;
    count += 1.0;
  }
}

struct Quality
{
  long long inverted = 0, flat = 0, selfIntersections = -1, outside = 0, slivers = 0;
  double smallestShape = HUGE_VAL;
  double hausdorff = 0, boundaryRms = 0, scalarMax = 0, scalarRms = 0;
  double imageRms = -1, imageMax = -1;
};

/// A camera that frames the points from a fixed oblique direction.
gum::Camera Frame(const Mesh& m, int size)
{
  glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
  for (gum::Index p = 0; p < m.Points(); ++p)
  {
    const glm::dvec3 x(m.points[std::size_t(3 * p)], m.points[std::size_t(3 * p + 1)],
      m.points[std::size_t(3 * p + 2)]);
    lo = glm::min(lo, x);
    hi = glm::max(hi, x);
  }
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const double radius = 0.5 * glm::length(hi - lo);
  gum::Camera c;
  c.focalPoint = centre;
  c.viewUp = { 0.0, 0.0, 1.0 };
  c.parallel = true;
  c.parallelScale = 1.02 * radius;
  c.position = centre + 3.0 * radius * glm::normalize(glm::dvec3(0.6, -0.7, 0.4));
  c.width = size;
  c.height = size;
  return c;
}

/// Colour ramp and two extinction peaks over [a, b]; extinction scaled to the mesh size.
gum::TransferFunction MakeTransferFunction(double a, double b, double diagonal)
{
  const double w = b - a, k = 8.0 / diagonal;
  gum::TransferFunction tf;
  tf.Set({ { a, { 0.1, 0.2, 1.0 } }, { a + 0.5 * w, { 0.2, 1.0, 0.3 } }, { b, { 1.0, 0.3, 0.1 } } },
    { { a, 0.2 * k }, { a + 0.3 * w, 1.5 * k }, { a + 0.5 * w, 0.2 * k }, { a + 0.75 * w, 2.0 * k },
      { b, 0.3 * k } },
    gum::ColorKind::NonAssociated);
  return tf;
}

/// Exactly pre-integrated rendering of the real cells of `m`.
std::vector<float> Render(
  const Mesh& m, const gum::Camera& camera, const gum::SegmentShader& shader)
{
  Mesh real;
  real.points = m.points;
  real.scalars = m.scalars;
  for (gum::Index t = 0; t < m.Cells(); ++t)
  {
    if (m.imaginary.empty() || !m.imaginary[std::size_t(t)])
    {
      real.tets.insert(real.tets.end(), m.tets.begin() + 4 * t, m.tets.begin() + 4 * t + 4);
    }
  }
  gum::TetMesh view = real.View();
  gum::ReferenceRenderer renderer(view, gum::ScalarView(real.scalars.data(), real.Points()));
  gum::ReferenceImage image;
  if (!renderer.Prepare().HasResult() || !renderer.Render(camera, shader, image).HasResult())
  {
    return {};
  }
  return image.rgba;
}

Quality Measure(const Mesh& original, const Mesh& result, double diagonal, double range,
  const gum::Camera& camera, const gum::SegmentShader& shader, const std::vector<float>& reference)
{
  Quality q;
  const std::vector<float> image = Render(result, camera, shader);
  if (!image.empty() && image.size() == reference.size())
  {
    gum::ImageErrors errors;
    if (gum::CompareImages(gum::ImageView(image.data(), camera.width, camera.height, 4),
          gum::ImageView(reference.data(), camera.width, camera.height, 4), errors)
          .HasResult())
    {
      q.imageRms = errors.rmsError;
      q.imageMax = errors.maxError;
    }
  }
  gum::TetMesh view = result.View();
  for (std::int8_t o : view.ComputeOrientations())
  {
    q.inverted += o < 0;
    q.flat += o == 0;
  }
  for (gum::Index t = 0; t < view.NumberOfCells(); ++t)
  {
    double longest = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        longest = std::max(longest, glm::length(view.CellPoint(t, i) - view.CellPoint(t, j)));
      }
    }
    const double shape = view.SignedVolume(t) / (longest * longest * longest);
    q.smallestShape = std::min(q.smallestShape, shape);
    q.slivers += shape < 1e-6;
  }
  const auto fo = RealBoundary(original);
  const auto fr = RealBoundary(result);
  if (fr.size() <= 3000 && q.inverted == 0 && q.flat == 0)
  {
    q.selfIntersections = gum::CountIntersectingTrianglePairs(
      gum::PointView(result.points.data(), result.Points()), fr);
  }
  vtkSmartPointer<vtkPolyData> so = Surface(original, fo), sr = Surface(result, fr);
  double worst = 0.0, sum = 0.0, count = 0.0;
  OneSided(so, fo, sr, worst, sum, count);
  OneSided(sr, fr, so, worst, sum, count);
  q.hausdorff = worst / diagonal;
  q.boundaryRms = std::sqrt(sum / std::max(count, 1.0)) / diagonal;
  // scalars of the result at the original real points
  vtkSmartPointer<vtkUnstructuredGrid> target = ToVTK(result, false);
  vtkNew<vtkPolyData> probes;
  vtkNew<vtkPoints> pts;
  std::vector<double> expected;
  std::vector<char> real(std::size_t(original.Points()), 0);
  for (gum::Index t = 0; t < original.Cells(); ++t)
  {
    if (!original.imaginary[std::size_t(t)])
    {
      for (int k = 0; k < 4; ++k)
      {
        real[std::size_t(original.tets[std::size_t(4 * t + k)])] = 1;
      }
    }
  }
  for (gum::Index p = 0; p < original.Points(); ++p)
  {
    if (real[std::size_t(p)])
    {
      pts->InsertNextPoint(&original.points[std::size_t(3 * p)]);
      expected.push_back(original.scalars[std::size_t(p)]);
    }
  }
  probes->SetPoints(pts);
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputData(probes);
  probe->SetSourceData(target);
  probe->SetTolerance(1e-9 * diagonal);
  probe->Update();
  vtkDataArray* values = probe->GetOutput()->GetPointData()->GetArray("s");
  vtkDataArray* valid =
    probe->GetOutput()->GetPointData()->GetArray(probe->GetValidPointMaskArrayName());
  double sumScalar = 0.0;
  long long inside = 0;
  for (std::size_t k = 0; k < expected.size(); ++k)
  {
    if (!valid || valid->GetComponent(vtkIdType(k), 0) == 0.0)
    {
      ++q.outside;
      continue;
    }
    const double e = std::abs(values->GetComponent(vtkIdType(k), 0) - expected[k]) / range;
    q.scalarMax = std::max(q.scalarMax, e);
    sumScalar += e * e;
    ++inside;
  }
  q.scalarRms = std::sqrt(sumScalar / double(std::max<long long>(inside, 1)));
  return q;
}
} // namespace

int main(int argc, char** argv)
{
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 1;
  const long long maxCells = argc > 2 ? std::atoll(argv[2]) : 1000000;
  const std::string filter = argc > 3 ? argv[3] : "";
  std::printf("mesh,cells,method,target_reduction,real_cells,reduction,seconds,convexify_seconds,"
              "collapses,collapses_per_s,inverted,flat,self_intersections,hausdorff,boundary_rms,"
              "scalar_max,scalar_rms,outside,image_rms,image_max,cpu_seconds,setup_cpu_seconds,"
              "loop_seconds,loop_cpu_seconds,queue_cpu_seconds,loop_collapses_per_s,"
              "loop_collapses_per_cpu_s,smallest_shape,slivers\n");
  for (const char* name : { "TrefoilTube", "HeatSink" })
  {
    for (long long target : { 10000LL, 100000LL, 1000000LL })
    {
      const bool large = target >= 1000000LL;
      if (target > maxCells || (large && std::string(name) != "TrefoilTube") ||
        (!filter.empty() && target < 100000LL))
      {
        continue;
      }
      gum::GeneratorOptions g;
      g.targetCells = target;
      gum::TetMeshData data;
      gum::GenerateByName(name, g, data);
      Mesh original;
      original.points = data.points;
      original.tets = data.tets;
      original.scalars = data.scalars;
      original.imaginary.assign(std::size_t(original.Cells()), 0);
      double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
      for (gum::Index p = 0; p < original.Points(); ++p)
      {
        for (int k = 0; k < 3; ++k)
        {
          lo[k] = std::min(lo[k], original.points[std::size_t(3 * p + k)]);
          hi[k] = std::max(hi[k], original.points[std::size_t(3 * p + k)]);
        }
      }
      const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
        (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
      const auto range = std::minmax_element(original.scalars.begin(), original.scalars.end());
      const double scalarRange = *range.second - *range.first;

      // convexify once
      gum::TetMesh view = data.View();
      gum::ConvexifyResult convex;
      const auto startConvex = std::chrono::steady_clock::now();
      if (!gum::Convexify(view, gum::ConvexifyOptions(), convex).HasResult())
      {
        std::fprintf(stderr, "convexification of %s failed\n", name);
        return 1;
      }
      const double convexSeconds = Seconds(startConvex);
      gum::ConvexifiedMesh assembled;
      gum::AssembleConvexified(
        view, gum::ScalarView(data.scalars.data(), data.NumberOfPoints()), convex, assembled);
      const gum::Camera camera = Frame(original, 160);
      const gum::TransferFunction tf = MakeTransferFunction(*range.first, *range.second, diagonal);
      const gum::ExactSegmentShader shader(tf);
      const std::vector<float> reference = Render(original, camera, shader);

      // gum's methods (placement, selection), then VTK's decimation (method kMethods - 1)
      struct GumMethod
      {
        const char* label;
        gum::VertexPlacement placement;
        gum::EdgeSelection selection;
        double largeFrom; ///< on the 1 M mesh: the reductions from this one up (> 1: none)
      };
      const GumMethod gumMethods[] = {
        { "gum_midpoint", gum::VertexPlacement::Midpoint, gum::EdgeSelection::Greedy, 0.5 },
        { "gum_best", gum::VertexPlacement::Best, gum::EdgeSelection::Greedy, 2.0 },
        { "gum_optimal", gum::VertexPlacement::Optimal, gum::EdgeSelection::Greedy, 0.9 },
        { "gum_midpoint_mc", gum::VertexPlacement::Midpoint, gum::EdgeSelection::MultipleChoice,
          0.5 },
        { "gum_optimal_mc", gum::VertexPlacement::Optimal, gum::EdgeSelection::MultipleChoice,
          0.9 },
      };
      const int kGum = int(sizeof(gumMethods) / sizeof(gumMethods[0]));
      for (double reduction : { 0.5, 0.75, 0.9 })
      {
        if (large && reduction == 0.75)
        {
          continue;
        }
        for (int method = 0; method <= kGum; ++method)
        {
          if ((large && (method == kGum || reduction < gumMethods[method].largeFrom)) ||
            (!filter.empty() &&
              std::string(method < kGum ? gumMethods[method].label : "vtk_quadric_decimation")
                  .find(filter) == std::string::npos))
          {
            continue;
          }
          Mesh result;
          // whole call wall, cpu; gum: setup cpu, loop wall, loop cpu, queue cpu
          std::vector<double> times[6];
          long long collapses = 0;
          std::string label;
          for (int r = 0; r < (large ? 1 : repeats); ++r)
          {
            if (method < kGum)
            {
              label = gumMethods[method].label;
              gum::EdgeCollapseOptions o;
              o.targetFraction = 1.0 - reduction;
              o.placement = gumMethods[method].placement;
              o.selection = gumMethods[method].selection;
              gum::TetMesh m = assembled.View();
              gum::EdgeCollapseResult er;
              const auto start = std::chrono::steady_clock::now();
              const std::clock_t cpuStart = std::clock();
              gum::SimplifyByEdgeCollapse(m, assembled.imaginary.data(),
                gum::ScalarView(assembled.scalars.data(), assembled.NumberOfPoints()), o, true, er);
              times[0].push_back(Seconds(start));
              times[1].push_back(double(std::clock() - cpuStart) / CLOCKS_PER_SEC);
              times[2].push_back(er.setupCpuSeconds);
              times[3].push_back(er.loopSeconds);
              times[4].push_back(er.loopCpuSeconds);
              times[5].push_back(er.queueCpuSeconds);
              collapses = er.collapses;
              result.points = er.points;
              result.tets = er.tets;
              result.scalars = er.scalars;
              result.imaginary = er.imaginary;
            }
            else
            {
              label = "vtk_quadric_decimation";
              vtkSmartPointer<vtkUnstructuredGrid> ug = ToVTK(original, true);
              vtkNew<vtkUnstructuredGridQuadricDecimation> decimate;
              decimate->SetInputData(ug);
              decimate->SetTargetReduction(reduction);
              const auto start = std::chrono::steady_clock::now();
              const std::clock_t cpuStart = std::clock();
              decimate->Update();
              times[0].push_back(Seconds(start));
              times[1].push_back(double(std::clock() - cpuStart) / CLOCKS_PER_SEC);
              result = FromVTK(decimate->GetOutput());
            }
          }
          const double seconds = Median(times[0]), cpuSeconds = Median(times[1]);
          const double setupCpu = Median(times[2]), loopWall = Median(times[3]),
                       loopCpu = Median(times[4]), queueCpu = Median(times[5]);
          const bool isGum = method < kGum;
          gum::Index real = 0;
          for (std::uint8_t f : result.imaginary)
          {
            real += f == 0;
          }
          const Quality q =
            Measure(original, result, diagonal, scalarRange, camera, shader, reference);
          std::printf("%s,%lld,%s,%.2f,%lld,%.4f,%.4f,%.4f,%lld,%.0f,%lld,%lld,%lld,%.6f,%.6f,"
                      "%.6f,%.6f,%lld,%.3f,%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.0f,%.0f,%.3g,%lld\n",
            name, (long long)original.Cells(), label.c_str(), reduction, (long long)real,
            1.0 - double(real) / double(original.Cells()), seconds, isGum ? convexSeconds : 0.0,
            collapses, isGum ? double(collapses) / seconds : 0.0, q.inverted, q.flat,
            q.selfIntersections, q.hausdorff, q.boundaryRms, q.scalarMax, q.scalarRms, q.outside,
            q.imageRms, q.imageMax, cpuSeconds, isGum ? setupCpu : 0.0, isGum ? loopWall : 0.0,
            isGum ? loopCpu : 0.0, isGum ? queueCpu : 0.0,
            isGum && loopWall > 0.0 ? double(collapses) / loopWall : 0.0,
            isGum && loopCpu > 0.0 ? double(collapses) / loopCpu : 0.0, q.smallestShape, q.slivers);
          std::fflush(stdout);
        }
      }
    }
  }
  return 0;
}
