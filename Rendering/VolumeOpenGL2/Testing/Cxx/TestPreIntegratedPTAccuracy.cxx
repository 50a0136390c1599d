// SPDX-License-Identifier: BSD-3-Clause
// Accuracy of gum's pre-integrated projected tetrahedra (EXACT mode) against gum's reference
// renderer, on the float image the mapper composited (premultiplied RGBA over transparent black):
//  - against the reference with the *same* pre-integration table (gum::TableSegmentShader,
//    trilinear): the renderer's own error (entry / exit / s_f / s_b / l per fragment, float
//    arithmetic, GPU texture filtering, compositing order): 99.9th percentile of the per-pixel
//    error <= 2/255, RMS < 0.5/255 (the true max and the pixels above 2/255 are printed);
//  - against the reference with exact integration (gum::ExactSegmentShader): the table's
//    resolution adds its error; printed, and held to the same bounds at TableSize 256;
//  - a wrong image (transfer function 10 % more opaque, camera turned by 2 degrees) fails both.
// Scenes: sphere-distance cube with the two-ring transfer function of thesis Fig. 3.3
// (orthographic and perspective), trefoil-knot tube (non-convex), three-tetrahedron cycle
// (cyclic cluster, Eq. 4.1, in the EXACT and THESIS_PT modes). Also FAST_2D against the
// reference with its own 2D table (Eq. 3.2) and isosurfaces against the isosurface /
// iso-stopped tables.
#include "gumMeshSource.h"
#include "gumOpenGLPreIntegratedProjectedTetrahedraMapper.h"
#include "gumPreIntegratedProjectedTetrahedraMapper.h"
#include "gumTetMeshAdapter.h"
#include "gumTransferFunctionAdapter.h"

#include "gum/ImageMetrics.h"
#include "gum/PreIntegrationTable.h"
#include "gum/ReferenceRenderer.h"
#include "gum/SegmentIntegrator.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{
int failures = 0;
const auto Start = std::chrono::steady_clock::now();

void Check(bool ok, const std::string& what)
{
  std::printf("[%5.1f s] %s: %s\n",
    std::chrono::duration<double>(std::chrono::steady_clock::now() - Start).count(),
    ok ? "ok" : "FAILED", what.c_str());
  if (!ok)
  {
    ++failures;
  }
}

vtkSmartPointer<vtkUnstructuredGrid> Mesh(int type, vtkIdType cells)
{
  vtkNew<gumMeshSource> src;
  src->SetMeshType(type);
  src->SetTargetNumberOfCells(cells);
  src->Update();
  vtkSmartPointer<vtkUnstructuredGrid> g = src->GetOutput();
  return g;
}

/// Thesis Fig. 3.3: opacity zero except on two small intervals of the distance to the sphere.
vtkSmartPointer<vtkVolumeProperty> TwoRings(double opacityScale = 1.0, double unit = 0.25)
{
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->AddRGBPoint(0.0, 1.0, 0.9, 0.3);
  ctf->AddRGBPoint(0.3, 1.0, 0.3, 0.1);
  ctf->AddRGBPoint(0.6, 0.2, 0.4, 1.0);
  ctf->AddRGBPoint(1.2, 0.2, 0.8, 1.0);
  vtkNew<vtkPiecewiseFunction> otf;
  otf->AddPoint(-1.0, 0.0);
  otf->AddPoint(0.165, 0.0);
  otf->AddPoint(0.2, std::min(1.0, 0.8 * opacityScale));
  otf->AddPoint(0.235, 0.0);
  otf->AddPoint(0.415, 0.0);
  otf->AddPoint(0.45, std::min(1.0, 0.6 * opacityScale));
  otf->AddPoint(0.485, 0.0);
  otf->AddPoint(2.0, 0.0);
  prop->SetColor(ctf);
  prop->SetScalarOpacity(otf);
  prop->SetScalarOpacityUnitDistance(unit);
  return prop;
}

/// A smooth, everywhere semi-transparent function (for the trefoil and the cycle).
vtkSmartPointer<vtkVolumeProperty> Smooth(double lo, double hi, double unit)
{
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->AddRGBPoint(lo, 0.1, 0.3, 1.0);
  ctf->AddRGBPoint(0.5 * (lo + hi), 0.9, 0.9, 0.2);
  ctf->AddRGBPoint(hi, 1.0, 0.2, 0.1);
  vtkNew<vtkPiecewiseFunction> otf;
  otf->AddPoint(lo, 0.3);
  otf->AddPoint(hi, 0.9);
  prop->SetColor(ctf);
  prop->SetScalarOpacity(otf);
  prop->SetScalarOpacityUnitDistance(unit);
  return prop;
}

struct View
{
  bool parallel = true;
  double azimuth = 30.0, elevation = 20.0, distance = 5.0, angle = 30.0, scale = 1.25;
  double focal[3] = { 0, 0, 0 };
};

void SetCamera(vtkCamera* cam, const View& v)
{
  const double a = v.azimuth * M_PI / 180.0, e = v.elevation * M_PI / 180.0;
  const double d[3] = { std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a) };
  cam->SetFocalPoint(v.focal);
  cam->SetPosition(
    v.focal[0] + v.distance * d[0], v.focal[1] + v.distance * d[1], v.focal[2] + v.distance * d[2]);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelProjection(v.parallel ? 1 : 0);
  cam->SetParallelScale(v.scale);
  cam->SetViewAngle(v.angle);
  cam->SetClippingRange(0.1, 100.0);
}

gum::Camera CoreCamera(vtkCamera* c, int w, int h)
{
  gum::Camera g;
  double p[3], f[3], u[3];
  c->GetPosition(p);
  c->GetFocalPoint(f);
  c->GetViewUp(u);
  g.position = { p[0], p[1], p[2] };
  g.focalPoint = { f[0], f[1], f[2] };
  g.viewUp = { u[0], u[1], u[2] };
  g.parallel = c->GetParallelProjection() != 0;
  g.viewAngle = c->GetViewAngle();
  g.parallelScale = c->GetParallelScale();
  g.width = w;
  g.height = h;
  return g;
}

struct Rendered
{
  std::vector<float> rgba;
  double range[2] = { 0, 1 };
  double length = 1;
  int sorts = 0, builds = 0;
  vtkIdType clusters = 0;
  int opacityMapping = gumPreIntegratedProjectedTetrahedraMapper::LINEAR_ATTENUATION;
};

const int Size = 128;

std::vector<Rendered> RenderGum(vtkUnstructuredGrid* grid, vtkVolumeProperty* prop,
  const std::vector<View>& views, int mode, int tableSize,
  const std::vector<double>& isovalues = {}, bool isoOnly = false, int maximumCluster = 64,
  int isoShading = gumPreIntegratedProjectedTetrahedraMapper::FLAT,
  int opacityMapping = gumPreIntegratedProjectedTetrahedraMapper::LINEAR_ATTENUATION)
{
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);
  win->SetSize(Size, Size);
  vtkNew<vtkRenderer> ren;
  win->AddRenderer(ren);
  auto mapper = vtkSmartPointer<gumPreIntegratedProjectedTetrahedraMapper>::Take(
    gumPreIntegratedProjectedTetrahedraMapper::New());
  mapper->SetInputData(grid);
  mapper->SetMode(mode);
  mapper->SetOpacityMapping(opacityMapping);
  mapper->SetTableSize(tableSize);
  mapper->SetSortMethod(gumPreIntegratedProjectedTetrahedraMapper::SORT_MPVOC);
  mapper->SetNumberOfIsoValues(int(isovalues.size()));
  for (std::size_t i = 0; i < isovalues.size(); ++i)
  {
    mapper->SetIsoValue(int(i), isovalues[i]);
  }
  mapper->SetIsoSurfacesOnly(isoOnly);
  mapper->SetIsoSurfaceShading(isoShading);
  mapper->CaptureImageOn();
  if (auto* gl = gumOpenGLPreIntegratedProjectedTetrahedraMapper::SafeDownCast(mapper))
  {
    gl->SetMaximumClusterSize(maximumCluster);
  }
  vtkNew<vtkVolume> vol;
  vol->SetMapper(mapper);
  vol->SetProperty(prop);
  ren->AddVolume(vol);
  std::vector<Rendered> out;
  for (const View& view : views)
  {
    SetCamera(ren->GetActiveCamera(), view);
    win->Render();
    Rendered r;
    vtkFloatArray* a = mapper->GetCapturedImage();
    if (a && mapper->GetCapturedImageSize()[0] == Size)
    {
      r.rgba.assign(a->GetPointer(0), a->GetPointer(0) + 4 * Size * Size);
    }
    mapper->GetTableRange(r.range);
    r.length = mapper->GetTableLength();
    r.clusters = mapper->GetLastClusters();
    r.opacityMapping = mapper->GetOpacityMapping();
    std::printf("  renderer: %s; %lld cells drawn, %lld culled, %lld clusters, sort %.4f s, "
                "draw %.4f s, table builds %d\n",
      mapper->GetRendererString(), (long long)mapper->GetLastDrawnCells(),
      (long long)mapper->GetLastCulledCells(), (long long)mapper->GetLastClusters(),
      mapper->GetLastSortTime(), mapper->GetLastDrawTime(), mapper->GetNumberOfTableBuilds());
    out.push_back(r);
  }
  return out;
}

/// The reference image: exact integration, or lookups in a table built like the mapper's.
std::vector<float> Reference(vtkUnstructuredGrid* grid, vtkVolumeProperty* prop, const View& view,
  const Rendered& r, int tableSize, gum::PreIntegrationMethod method, bool exact,
  const std::vector<double>& isovalues = {}, bool adaptedAxes = false)
{
  gumTetMeshAdapter adapter;
  std::string error;
  if (!adapter.SetInput(grid, error))
  {
    std::printf("adapter: %s\n", error.c_str());
    return {};
  }
  gum::ScalarView scalars = adapter.Scalars(grid->GetPointData()->GetScalars());
  gum::TransferFunction tf;
  gumTransferFunctionAdapter::Options conversion; // the mapper's opacity mapping
  conversion.mapping = gumTransferFunctionAdapter::FromInt(r.opacityMapping);
  if (!gumTransferFunctionAdapter::Convert(prop, r.range, conversion, tf, error))
  {
    std::printf("tf: %s\n", error.c_str());
    return {};
  }
  gum::ReferenceRenderer renderer(adapter.Mesh(), scalars);
  renderer.Prepare();
  vtkNew<vtkCamera> cam;
  SetCamera(cam, view);
  gum::ReferenceImage image;
  gum::PreIntegrationTable table;
  if (exact)
  {
    gum::ExactSegmentShader shader(tf);
    renderer.Render(CoreCamera(cam, Size, Size), shader, image);
  }
  else
  {
    gum::PreIntegrationTableOptions o;
    o.method = method;
    o.scalarResolution = tableSize;
    o.lengthResolution = method == gum::PreIntegrationMethod::LinearLength2D ||
        method == gum::PreIntegrationMethod::Isosurfaces
      ? 1
      : 64;
    o.scalarMin = r.range[0];
    o.scalarMax = r.range[1];
    o.length = r.length;
    if (adaptedAxes)
    {
      // the table of THESIS_PT / FAST_2D (AdaptTableAxes): nodes on the transfer function,
      // lengths even in optical depth
      o.scalarAxis = gum::ScalarAxis::TransferFunction;
      o.lengthAxis = gum::LengthAxis::OpticalDepth;
    }
    for (double v : isovalues)
    {
      gum::Isosurface s;
      s.value = v;
      s.colorIncreasing = s.colorDecreasing = tf.Color(v);
      o.isosurfaces.push_back(s);
    }
    gum::BuildPreIntegrationTable(tf, o, table);
    gum::TableSegmentShader shader(table, gum::TableInterpolation::Linear);
    renderer.Render(CoreCamera(cam, Size, Size), shader, image);
  }
  return image.rgba;
}

void Compare(const std::string& name, const std::vector<float>& a, const std::vector<float>& b,
  double maxBound, double rmsBound, bool expectPass)
{
  if (a.size() != b.size() || a.empty())
  {
    Check(false, name + ": images missing or of different sizes");
    return;
  }
  if (const char* dump = std::getenv("GUM_PT_DUMP"))
  {
    const std::string base = std::string(dump) + "/" + name;
    FILE* f = std::fopen((base + ".gum.f32").c_str(), "wb");
    std::fwrite(a.data(), sizeof(float), a.size(), f);
    std::fclose(f);
    f = std::fopen((base + ".ref.f32").c_str(), "wb");
    std::fwrite(b.data(), sizeof(float), b.size(), f);
    std::fclose(f);
  }
  gum::ImageView va(a.data(), Size, Size, 4), vb(b.data(), Size, Size, 4);
  gum::ImageErrors e;
  gum::CompareImages(va, vb, e);
  double p999 = 0.0;
  gum::PercentilePixelError(va, vb, 99.9, p999);
  std::vector<double> pixel;
  gum::PixelErrors(va, vb, pixel);
  const long above =
    long(std::count_if(pixel.begin(), pixel.end(), [maxBound](double v) { return v > maxBound; }));
  // max error over all but 0.1 % of the pixels (the project's image criterion: single pixels
  // whose ray grazes a cell edge are decided by the rasteriser's tie rule on one side and by the
  // walker on the other), and the RMS over all pixels; the true max is printed
  char buf[320];
  std::snprintf(buf, sizeof buf,
    "%s: p99.9 %.3f/255 (%s %.2f), RMS %.4f/255 (%s %.2f); max %.3f/255, %ld pixel(s) above %.1f",
    name.c_str(), p999, expectPass ? "<=" : "fails", maxBound, e.rmsError, expectPass ? "<" : "or",
    rmsBound, e.maxError, above, maxBound);
  const bool pass = p999 <= maxBound && e.rmsError < rmsBound;
  Check(pass == expectPass, buf);
}

double Coverage(const std::vector<float>& a)
{
  double s = 0;
  for (std::size_t p = 3; p < a.size(); p += 4)
  {
    s += a[p];
  }
  return s / double(a.size() / 4);
}
/// The three-tetrahedron cycle (cyclic cluster, Eq. 4.1), a smooth function, a front view.
void CycleScene(
  vtkSmartPointer<vtkUnstructuredGrid>& cycle, vtkSmartPointer<vtkVolumeProperty>& cprop, View& cv)
{
  cycle = Mesh(3, 3);
  double cr[2];
  cycle->GetPointData()->GetScalars()->GetRange(cr);
  double cb[6];
  cycle->GetBounds(cb);
  // unit distance 0.12 of the width (0.3 before LINEAR_ATTENUATION became the default: o / u
  // is 2.5 times thinner than -ln(1 - o) / u at o = 0.9, and at 0.3 the image without Eq. 4.1
  // came within the bounds, p99.9 1.86/255)
  cprop = Smooth(cr[0], cr[1], 0.12 * (cb[1] - cb[0]));
  cv.focal[0] = 0.5 * (cb[0] + cb[1]);
  cv.focal[1] = 0.5 * (cb[2] + cb[3]);
  cv.focal[2] = 0.5 * (cb[4] + cb[5]);
  cv.azimuth = 0.0;
  cv.elevation = 0.0;
  cv.distance = 10.0 * (cb[1] - cb[0]);
  cv.scale = 0.7 * std::max(cb[1] - cb[0], cb[3] - cb[2]);
}
} // namespace

int TestPreIntegratedPTAccuracy(const std::string& part)
{
  const int exact = gumPreIntegratedProjectedTetrahedraMapper::EXACT;
  const auto M3 = gum::PreIntegrationMethod::Exact3D;
  View ortho;
  View persp;
  persp.parallel = false;
  persp.distance = 4.0;
  persp.angle = 40.0;

  if (part == "sphere")
  {
    // ---- sphere distance, two rings (Fig. 3.3), orthographic and perspective ---------------
    auto sphere = Mesh(0, 12000);
    auto rings = TwoRings();
    std::vector<Rendered> g = RenderGum(sphere, rings, { ortho, persp }, exact, 128);
    std::printf("  coverage (mean alpha) %.4f\n", Coverage(g[0].rgba));
    Check(Coverage(g[0].rgba) > 0.05, "sphere image is not empty");
    const std::vector<float> exactOrtho = Reference(sphere, rings, ortho, g[0], 0, M3, true);
    const std::vector<float> exactPersp = Reference(sphere, rings, persp, g[1], 0, M3, true);
    // EXACT integrates across the control points in the shader: exact whatever the table size
    Compare("sphere ortho (EXACT) vs exact reference", g[0].rgba, exactOrtho, 2.0, 0.5, true);
    Compare("sphere perspective (EXACT) vs exact reference", g[1].rgba, exactPersp, 2.0, 0.5, true);
    // the old path (the default 128 x 128 x 64 table) fails the same bound: the narrow rings
    // are resolved only to a few 1/255
    Compare("old table path (128) vs exact reference",
      Reference(sphere, rings, ortho, g[0], 128, M3, false), exactOrtho, 2.0, 0.5, false);
  }
  else if (part == "sphere256")
  {
    // ---- the same with a 256 x 256 x 64 table, and wrong images --------------------------
    auto sphere = Mesh(0, 12000);
    auto rings = TwoRings();
    std::vector<Rendered> g256 = RenderGum(sphere, rings, { ortho, persp }, exact, 256);
    const std::vector<float> exactOrtho = Reference(sphere, rings, ortho, g256[0], 0, M3, true);
    const std::vector<float> exactPersp = Reference(sphere, rings, persp, g256[1], 0, M3, true);
    Compare(
      "sphere ortho (table 256) vs exact reference", g256[0].rgba, exactOrtho, 2.0, 0.5, true);
    Compare("sphere perspective (table 256) vs exact reference", g256[1].rgba, exactPersp, 2.0, 0.5,
      true);
    // the same thresholds reject wrong images
    Compare("opacity +10% vs exact reference", g256[0].rgba,
      Reference(sphere, TwoRings(1.1), ortho, g256[0], 0, M3, true), 2.0, 0.5, false);
    View turned = ortho;
    turned.azimuth += 2.0;
    Compare("camera turned 2 degrees vs exact reference", g256[0].rgba,
      Reference(sphere, rings, turned, g256[0], 0, M3, true), 2.0, 0.5, false);
    Compare(
      "orthographic image vs perspective reference", g256[0].rgba, exactPersp, 2.0, 0.5, false);
  }
  else if (part == "meshes")
  {
    // ---- non-convex: trefoil tube -----------------------------------------------------------
    auto trefoil = Mesh(1, 12000);
    double tr[2];
    trefoil->GetPointData()->GetScalars()->GetRange(tr);
    auto smooth = Smooth(tr[0], tr[1], 0.5);
    View tv;
    tv.scale = 1.6;
    tv.elevation = 50.0;
    View tp = tv;
    tp.parallel = false;
    tp.angle = 45.0;
    std::vector<Rendered> gt = RenderGum(trefoil, smooth, { tv, tp }, exact, 128);
    Check(Coverage(gt[0].rgba) > 0.05, "trefoil image is not empty");
    Compare("trefoil vs same-table reference", gt[0].rgba,
      Reference(trefoil, smooth, tv, gt[0], 128, M3, false), 2.0, 0.5, true);
    Compare("trefoil vs exact reference", gt[0].rgba,
      Reference(trefoil, smooth, tv, gt[0], 0, M3, true), 2.0, 0.5, true);
    Compare("trefoil perspective vs exact reference", gt[1].rgba,
      Reference(trefoil, smooth, tp, gt[1], 0, M3, true), 2.0, 0.5, true);
    // ---- the other opacity convention (OpacityMapping, issue 13): EXACT, THESIS_PT and
    // FAST_2D follow it, each against the reference of the same convention (exact, or the
    // same table), and each fails against the reference of the other convention
    const int transmittance = gumPreIntegratedProjectedTetrahedraMapper::TRANSMITTANCE;
    struct
    {
      const char* name;
      int mode;
      gum::PreIntegrationMethod method;
      bool exactReference;
    } conventionCases[] = { { "EXACT", exact, M3, true },
      { "THESIS_PT", gumPreIntegratedProjectedTetrahedraMapper::THESIS_PT, M3, false },
      { "FAST_2D", gumPreIntegratedProjectedTetrahedraMapper::FAST_2D,
        gum::PreIntegrationMethod::LinearLength2D, false } };
    for (const auto& c : conventionCases)
    {
      std::vector<Rendered> gT = RenderGum(trefoil, smooth, { tv }, c.mode, 128, {}, false, 64,
        gumPreIntegratedProjectedTetrahedraMapper::FLAT, transmittance);
      Check(gT[0].opacityMapping == transmittance, "the mapper keeps TRANSMITTANCE");
      const std::string what = std::string("trefoil ") + c.name + " TRANSMITTANCE vs ";
      Compare(what + "the TRANSMITTANCE reference", gT[0].rgba,
        Reference(trefoil, smooth, tv, gT[0], 128, c.method, c.exactReference, {}, !c.exactReference),
        2.0, 0.5, true);
      Rendered other = gT[0];
      other.opacityMapping = gumPreIntegratedProjectedTetrahedraMapper::LINEAR_ATTENUATION;
      Compare(what + "the LINEAR_ATTENUATION reference (must fail)", gT[0].rgba,
        Reference(trefoil, smooth, tv, other, 128, c.method, c.exactReference, {}, !c.exactReference),
        2.0, 0.5, false);
    }
    Rendered other = gt[0];
    other.opacityMapping = transmittance;
    Compare("trefoil EXACT (default LINEAR_ATTENUATION) vs the TRANSMITTANCE reference (must fail)",
      gt[0].rgba, Reference(trefoil, smooth, tv, other, 0, M3, true), 2.0, 0.5, false);

    // ---- cyclic cluster: three-tetrahedron cycle (Eq. 4.1) ----------------------------------
    vtkSmartPointer<vtkUnstructuredGrid> cycle;
    vtkSmartPointer<vtkVolumeProperty> cprop;
    View cv;
    CycleScene(cycle, cprop, cv);
    std::vector<Rendered> gc = RenderGum(cycle, cprop, { cv }, exact, 128);
    std::printf("  three-tet cycle: %lld cluster(s)\n", (long long)gc[0].clusters);
    Check(gc[0].clusters >= 1, "the three-tet cycle is sorted into a cyclic cluster");
    const std::vector<float> cref = Reference(cycle, cprop, cv, gc[0], 128, M3, false);
    Compare("three-tet cycle vs same-table reference", gc[0].rgba, cref, 2.0, 0.5, true);
    // without Eq. 4.1 (the cluster drawn in the sort's order) the image is wrong
    std::vector<Rendered> plain = RenderGum(cycle, cprop, { cv }, exact, 128, {}, false, 2);
    Compare("three-tet cycle without Eq. 4.1 (must fail)", plain[0].rgba, cref, 2.0, 0.5, false);
  }
  else if (part == "cycle")
  {
    // THESIS_PT composites the three-tet cycle's cluster with Eq. 4.1 as EXACT does
    // (orthographic: its screen-space interpolated s_f, s_b, l are exact, same bounds)
    vtkSmartPointer<vtkUnstructuredGrid> cycle;
    vtkSmartPointer<vtkVolumeProperty> cprop;
    View cv;
    CycleScene(cycle, cprop, cv);
    const int thesisMode = gumPreIntegratedProjectedTetrahedraMapper::THESIS_PT;
    std::vector<Rendered> tc = RenderGum(cycle, cprop, { cv }, thesisMode, 128);
    std::printf("  three-tet cycle, THESIS_PT: %lld cluster(s)\n", (long long)tc[0].clusters);
    Check(tc[0].clusters >= 1, "THESIS_PT: the three-tet cycle is sorted into a cyclic cluster");
    const std::vector<float> cref = Reference(cycle, cprop, cv, tc[0], 128, M3, false, {}, true);
    Compare("three-tet cycle THESIS_PT vs same-table reference", tc[0].rgba, cref, 2.0, 0.5, true);
    std::vector<Rendered> tplain = RenderGum(cycle, cprop, { cv }, thesisMode, 128, {}, false, 2);
    Compare("three-tet cycle THESIS_PT without Eq. 4.1 (must fail)", tplain[0].rgba, cref, 2.0, 0.5,
      false);
  }
  else if (part == "modes")
  {
    auto sphere = Mesh(0, 12000);
    auto rings = TwoRings();
    // ---- FAST_2D against its own table (Eq. 3.2) --------------------------------------------
    std::vector<Rendered> gf =
      RenderGum(sphere, rings, { ortho }, gumPreIntegratedProjectedTetrahedraMapper::FAST_2D, 128);
    Compare("FAST_2D vs reference with the same 2D table (nodes on the function)", gf[0].rgba,
      Reference(sphere, rings, ortho, gf[0], 128, gum::PreIntegrationMethod::LinearLength2D, false,
        {}, true),
      2.0, 0.5, true);
    Compare("FAST_2D vs reference with the uniform 2D table of Eq. 3.2 (must differ)", gf[0].rgba,
      Reference(sphere, rings, ortho, gf[0], 128, gum::PreIntegrationMethod::LinearLength2D, false),
      2.0, 0.5, false);
    // with the adapted axes FAST_2D comes close to exact integration on the two rings (measured
    // p99.9 0.80, RMS 0.10; the uniform Eq. 3.2 table: max 23, RMS 1.7), within the same bounds
    Compare("FAST_2D vs exact reference (adapted axes)", gf[0].rgba,
      Reference(sphere, rings, ortho, gf[0], 0, M3, true), 2.0, 0.5, true);
    // ---- isosurfaces only -------------------------------------------------------------------
    const std::vector<double> isos = { 0.15, 0.3, 0.5 };
    // TABLE: the thesis's isosurface table, against the reference with the same table
    std::vector<Rendered> gi = RenderGum(sphere, rings, { ortho }, exact, 128, isos, true, 64,
      gumPreIntegratedProjectedTetrahedraMapper::TABLE);
    Check(Coverage(gi[0].rgba) > 0.3, "isosurface image is not empty");
    const std::vector<float> isoRef = Reference(
      sphere, rings, ortho, gi[0], 128, gum::PreIntegrationMethod::Isosurfaces, false, isos);
    Compare("isosurfaces (TABLE) vs reference with the same isosurface table", gi[0].rgba, isoRef,
      2.0, 0.5, true);
    // FLAT finds the crossings per fragment: not the table's image (no cracks, no smoothing)
    std::vector<Rendered> gx = RenderGum(sphere, rings, { ortho }, exact, 128, isos, true);
    Compare("isosurfaces (FLAT, per-fragment crossings) vs the table reference (must differ)",
      gx[0].rgba, isoRef, 2.0, 0.5, false);
  }
  else
  {
    std::printf("unknown part %s (sphere, sphere256, meshes, cycle, modes)\n", part.c_str());
    return 1;
  }
  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? 0 : 1;
}

int main(int argc, char* argv[])
{
  return TestPreIntegratedPTAccuracy(argc > 1 ? argv[1] : "sphere");
}
