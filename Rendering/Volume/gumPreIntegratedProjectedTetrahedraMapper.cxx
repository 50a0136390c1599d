// SPDX-License-Identifier: BSD-3-Clause
#include "gumPreIntegratedProjectedTetrahedraMapper.h"

#include "gumPreIntegratedProjectedTetrahedraFrame.h"
#include "gumTransferFunctionAdapter.h"

#include "gum/MeshProperties.h"

#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkRenderer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

vtkObjectFactoryNewMacro(gumPreIntegratedProjectedTetrahedraMapper);

namespace
{
/// Largest singular value of the 3x3 part of m (power iteration on M^T M).
double SpectralNorm(const double m[16])
{
  double v[3] = { 1.0, 0.7, 0.3 };
  double s = 0.0;
  for (int it = 0; it < 50; ++it)
  {
    double w[3], u[3];
    for (int r = 0; r < 3; ++r)
    {
      w[r] = m[4 * r] * v[0] + m[4 * r + 1] * v[1] + m[4 * r + 2] * v[2];
    }
    for (int c = 0; c < 3; ++c)
    {
      u[c] = m[c] * w[0] + m[4 + c] * w[1] + m[8 + c] * w[2];
    }
    const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    if (!(n > 0.0))
    {
      return 0.0;
    }
    for (int c = 0; c < 3; ++c)
    {
      v[c] = u[c] / n;
    }
    s = std::sqrt(n);
  }
  return s;
}
/// The isosurfaces of the tables: colours resolved against `function` where unset.
std::vector<gum::Isosurface> ResolveIsosurfaces(
  const std::vector<gumPTIso>& values, const gum::TransferFunction& function)
{
  std::vector<gum::Isosurface> isos;
  for (const gumPTIso& iso : values)
  {
    gum::Isosurface s;
    s.value = iso.value;
    const glm::dvec3 tfColor = function.Color(iso.value);
    s.colorIncreasing =
      iso.color[0] >= 0.0 ? glm::dvec3(iso.color[0], iso.color[1], iso.color[2]) : tfColor;
    s.colorDecreasing = iso.backColor[0] >= 0.0
      ? glm::dvec3(iso.backColor[0], iso.backColor[1], iso.backColor[2])
      : s.colorIncreasing;
    s.opacity = iso.opacity;
    if (std::isfinite(s.value))
    {
      isos.push_back(s);
    }
  }
  return isos;
}

/// Same isovalues, colours and opacities (the isosurface tables depend on them, not only on
/// the transfer function, so a change needs a rebuild).
bool SameIsosurfaces(const std::vector<gum::Isosurface>& a, const std::vector<gum::Isosurface>& b)
{
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
    [](const gum::Isosurface& x, const gum::Isosurface& y) {
      return x.value == y.value && x.colorIncreasing == y.colorIncreasing &&
        x.colorDecreasing == y.colorDecreasing && x.opacity == y.opacity;
    });
}
} // namespace


//------------------------------------------------------------------------------------------------
gumPreIntegratedProjectedTetrahedraMapper::gumPreIntegratedProjectedTetrahedraMapper()
  : Frame(new gumPTFrame)
{
  this->SetImaginaryArrayName("Imaginary");
}

gumPreIntegratedProjectedTetrahedraMapper::~gumPreIntegratedProjectedTetrahedraMapper()
{
  this->SetImaginaryArrayName(nullptr);
  if (this->CapturedImage)
  {
    this->CapturedImage->Delete();
  }
}

const char* gumPreIntegratedProjectedTetrahedraMapper::GetModeAsString()
{
  switch (this->Mode)
  {
    case THESIS_PT:
      return "ThesisPT";
    case FAST_2D:
      return "Fast2D";
    default:
      return "Exact";
  }
}

void gumPreIntegratedProjectedTetrahedraMapper::SetNumberOfIsoValues(int n)
{
  n = std::max(0, std::min(n, 4096));
  if (n != int(this->Frame->IsoValues.size()))
  {
    this->Frame->IsoValues.resize(std::size_t(n));
    this->Modified();
  }
}

int gumPreIntegratedProjectedTetrahedraMapper::GetNumberOfIsoValues()
{
  return int(this->Frame->IsoValues.size());
}

void gumPreIntegratedProjectedTetrahedraMapper::SetIsoValue(int i, double value)
{
  if (i < 0)
  {
    return;
  }
  if (i >= this->GetNumberOfIsoValues())
  {
    this->SetNumberOfIsoValues(i + 1);
  }
  if (this->Frame->IsoValues[i].value != value)
  {
    this->Frame->IsoValues[i].value = value;
    this->Modified();
  }
}

double gumPreIntegratedProjectedTetrahedraMapper::GetIsoValue(int i)
{
  return (i >= 0 && i < this->GetNumberOfIsoValues()) ? this->Frame->IsoValues[i].value : 0.0;
}

void gumPreIntegratedProjectedTetrahedraMapper::SetIsoColor(int i, double r, double g, double b)
{
  if (i < 0 || i >= this->GetNumberOfIsoValues())
  {
    vtkErrorMacro("SetIsoColor: no isovalue " << i);
    return;
  }
  double* c = this->Frame->IsoValues[i].color;
  c[0] = r;
  c[1] = g;
  c[2] = b;
  this->Modified();
}

void gumPreIntegratedProjectedTetrahedraMapper::SetIsoBackColor(
  int i, double r, double g, double b)
{
  if (i < 0 || i >= this->GetNumberOfIsoValues())
  {
    vtkErrorMacro("SetIsoBackColor: no isovalue " << i);
    return;
  }
  double* c = this->Frame->IsoValues[i].backColor;
  c[0] = r;
  c[1] = g;
  c[2] = b;
  this->Modified();
}

void gumPreIntegratedProjectedTetrahedraMapper::SetIsoOpacity(int i, double opacity)
{
  if (i < 0 || i >= this->GetNumberOfIsoValues())
  {
    vtkErrorMacro("SetIsoOpacity: no isovalue " << i);
    return;
  }
  this->Frame->IsoValues[i].opacity = std::max(0.0, std::min(1.0, opacity));
  this->Modified();
}

vtkFloatArray* gumPreIntegratedProjectedTetrahedraMapper::GetCapturedImage()
{
  return this->CapturedImage;
}

void gumPreIntegratedProjectedTetrahedraMapper::Render(vtkRenderer*, vtkVolume*)
{
  vtkErrorMacro("gumPreIntegratedProjectedTetrahedraMapper has no device implementation here: "
                "link or import gum::RenderingVolumeOpenGL2 (the gum Python package does)");
}

void gumPreIntegratedProjectedTetrahedraMapper::ReleaseGraphicsResources(vtkWindow*) {}

//------------------------------------------------------------------------------------------------
bool gumPreIntegratedProjectedTetrahedraMapper::PrepareFrame(vtkRenderer* ren, vtkVolume* vol)
{
  gumPTFrame& F = *this->Frame;
  // warnings are reported once per distinct message (a render loop would repeat them)
  auto once = [&F](const std::string& m) { return F.Reported.insert(m).second; };
  this->LastDrawnCells = 0;
  this->LastClusters = 0;
  this->LastSortTime = 0.0;

  vtkUnstructuredGridBase* base = this->GetInput();
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::SafeDownCast(base);
  if (!base)
  {
    vtkErrorMacro("no input");
    return false;
  }
  if (!grid)
  {
    vtkErrorMacro("the input must be a vtkUnstructuredGrid of tetrahedra, not "
      << base->GetClassName());
    return false;
  }
  if (!ren || !vol || !vol->GetProperty())
  {
    vtkErrorMacro("no renderer, volume or volume property");
    return false;
  }
  const int* size = ren->GetSize();
  if (size[0] <= 0 || size[1] <= 0)
  {
    if (once("zero-size"))
    {
      vtkWarningMacro("the viewport has zero size (" << size[0] << " x " << size[1]
                                                     << "): nothing to draw");
    }
    return false;
  }
  if (grid->GetNumberOfCells() == 0 || grid->GetNumberOfPoints() == 0)
  {
    if (once("empty"))
    {
      vtkWarningMacro("the input mesh is empty: nothing to draw");
    }
    return false;
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(grid, this->ScalarMode,
    this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    vtkErrorMacro("the input has no point scalars to render (set them active or select them "
                  "with SelectScalarArray)");
    return false;
  }
  if (cellFlag != 0)
  {
    vtkErrorMacro("cell scalars are not supported (\""
      << (scalars->GetName() ? scalars->GetName() : "") << "\"): pre-integration needs point "
      << "scalars interpolated linearly in each tetrahedron; convert them with "
         "vtkCellDataToPointData");
    return false;
  }

  // ---- per-cell data ----------------------------------------------------------------------
  if (grid != F.Grid || grid->GetMTime() != F.GridTime || scalars != F.Scalars ||
    scalars->GetMTime() != F.ScalarsTime)
  {
    F.Grid = grid;
    F.GridTime = grid->GetMTime();
    F.Scalars = scalars;
    F.ScalarsTime = scalars->GetMTime();
    F.LastInputError.clear();
    F.Geometry = gum::ProjectedTetrahedraGeometry();
    ++F.GeometryVersion;
    F.TableKey.clear();
    F.FlagsKey.clear();
    std::string error;
    if (!F.Adapter.SetInput(grid, error))
    {
      F.LastInputError = error;
    }
    else
    {
      gum::Status st =
        gum::BuildProjectedTetrahedraGeometry(F.Adapter.Mesh(), F.Adapter.Scalars(scalars),
          F.Geometry);
      if (!st.HasResult())
      {
        F.LastInputError = st.message;
        F.Geometry = gum::ProjectedTetrahedraGeometry();
      }
      else
      {
        if (st.code == gum::Status::Code::Warning)
        {
          vtkWarningMacro(<< st.message);
        }
        double thick = 0.0;
        gum::Status tt = gum::AverageCellThickness(F.Adapter.Mesh(), thick);
        F.AverageThickness =
          (tt.HasResult() && thick > 0.0) ? thick : 0.5 * F.Geometry.maximumEdgeLength;
        F.Sorter.SetMesh(&F.Adapter.Mesh(), F.GeometryVersion);
      }
    }
  }
  if (!F.LastInputError.empty())
  {
    vtkErrorMacro(<< F.LastInputError);
    return false;
  }
  if (F.Geometry.valid.size() == 0 ||
    F.Geometry.invalidCells == gum::Index(F.Geometry.valid.size()))
  {
    if (once("no-valid"))
    {
      vtkWarningMacro("no cell can be drawn (all have NaN/Inf values or are flat)");
    }
    return false;
  }

  // ---- camera in the data's coordinates ---------------------------------------------------
  vtkCamera* cam = ren->GetActiveCamera();
  vtkMatrix4x4* m = vol->GetMatrix();
  double M[16], Minv[16];
  for (int k = 0; k < 16; ++k)
  {
    M[k] = m->GetElement(k / 4, k % 4);
  }
  vtkMatrix4x4::Invert(M, Minv);
  std::copy(M, M + 16, F.ModelToWorld);
  F.LengthScale = SpectralNorm(M);
  auto toModel = [&Minv](const double w[3], double out[3]) {
    double v[4] = { w[0], w[1], w[2], 1.0 };
    double r[4];
    vtkMatrix4x4::MultiplyPoint(Minv, v, r);
    for (int k = 0; k < 3; ++k)
    {
      out[k] = r[k] / r[3];
    }
  };
  double eyeW[3], focalW[3], eye[3], focal[3];
  cam->GetPosition(eyeW);
  cam->GetFocalPoint(focalW);
  toModel(eyeW, eye);
  toModel(focalW, focal);
  F.Parallel = cam->GetParallelProjection() != 0;
  double dir[3] = { focal[0] - eye[0], focal[1] - eye[1], focal[2] - eye[2] };
  const double dn = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  if (!(dn > 0.0) || !std::isfinite(dn))
  {
    vtkErrorMacro("the camera's position and focal point coincide or are not finite");
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    F.Direction[k] = dir[k] / dn;
    F.Eye[k] = eye[k] - F.Geometry.origin[k];
  }
  const double key[7] = { eye[0], eye[1], eye[2], focal[0], focal[1], focal[2],
    double(F.Parallel) };
  F.CameraMoved = !std::equal(key, key + 7, F.LastViewKey);
  std::copy(key, key + 7, F.LastViewKey);

  // ---- transfer function and tables -------------------------------------------------------
  double range[2] = { F.Geometry.scalarRange[0], F.Geometry.scalarRange[1] };
  if (!(range[1] > range[0]))
  {
    const double pad = std::max(0.5, 1e-6 * std::abs(range[0]));
    range[0] -= pad;
    range[1] += pad;
  }
  vtkVolumeProperty* property = vol->GetProperty();
  const bool hasIso = !F.IsoValues.empty();
  const double maxLength = std::max(F.Geometry.maximumEdgeLength * F.LengthScale, 1e-30);
  const double lbar = std::max(F.AverageThickness * F.LengthScale, 1e-30);
  std::ostringstream tk;
  tk.precision(17);
  // everything but the transfer function itself: while this part stays the same, an edit of
  // the transfer function can be applied to the tables by a local update
  tk << range[0] << ' ' << range[1] << ' ' << this->Mode << ' ' << this->TableSize << ' '
     << this->LengthTableSize << ' ' << this->IsoSurfacesOnly << ' '
     << maxLength << ' ' << lbar;
  for (const gumPTIso& iso : F.IsoValues)
  {
    tk << ' ' << iso.value << ' ' << iso.opacity;
    for (int k = 0; k < 3; ++k)
    {
      tk << ' ' << iso.color[k] << ' ' << iso.backColor[k];
    }
  }
  if (tk.str() != F.TableKey || property->GetMTime() != F.PropertyTime)
  {
    const bool sameOptions = tk.str() == F.TableKey && !F.TableKey.empty();
    F.TableKey.clear();
    F.PropertyTime = property->GetMTime();
    std::string error, warning;
    gum::TransferFunction function;
    if (!gumTransferFunctionAdapter::Convert(property, range, gumTransferFunctionAdapter::Options(),
          function, error, &warning))
    {
      vtkErrorMacro("cannot use the volume property: " << error);
      return false;
    }
    if (!warning.empty() && once("tf:" + warning))
    {
      vtkWarningMacro(<< warning);
    }
    std::vector<gum::Isosurface> isosNew = ResolveIsosurfaces(F.IsoValues, function);
    // same options and the same isosurfaces: compare the functions; an unchanged one keeps the
    // tables, a sub-range edit updates the entries it reaches (thesis §2.5.2 item 2,
    // gum::UpdatePreIntegrationTable, bit for bit a rebuild), anything else rebuilds
    bool differ = true;
    double low = 0.0, high = 0.0;
    if (sameOptions && SameIsosurfaces(isosNew, F.TableIsos))
    {
      gum::ChangedScalarRange(F.Function, function, differ, low, high);
    }
    F.Function = function;
    if (sameOptions && !differ)
    {
      F.TableKey = tk.str(); // e.g. a volume-property edit that leaves the function alone
    }
    else if (sameOptions && SameIsosurfaces(isosNew, F.TableIsos) &&
      (low > range[0] || high < range[1]))
    {
      std::int64_t updated = 0, total = 0;
      bool isoTableChanged = false;
      for (gum::PreIntegrationTable* table : { &F.Volume, &F.Iso })
      {
        if (table->IsEmpty())
        {
          continue;
        }
        gum::TableUpdateReport report;
        gum::Status st = gum::UpdatePreIntegrationTable(F.Function, *table, nullptr, &report);
        if (!st.HasResult())
        {
          vtkErrorMacro("cannot update the pre-integration table: " << st.message);
          *table = gum::PreIntegrationTable();
          return false;
        }
        updated += report.updatedEntries;
        total += report.totalEntries;
        isoTableChanged = isoTableChanged || (table == &F.Iso && report.updatedEntries > 0);
      }
      this->LastTableUpdateFraction = total > 0 ? double(updated) / double(total) : 0.0;
      ++this->NumberOfTableUpdates;
      ++F.TableVersion;
      // the nodes the update reached (gum::UpdatePreIntegrationTable rewrites an entry when
      // max(s_f, s_b) >= low and min(s_f, s_b) <= high): for a partial upload
      F.TableUpdateIsLocal = !isoTableChanged && !F.Volume.IsEmpty();
      F.UpdatedLow = F.Volume.ScalarResolution();
      F.UpdatedHigh = -1;
      for (int i = 0; i < F.Volume.ScalarResolution(); ++i)
      {
        const double s = F.Volume.ScalarAt(i);
        if (s >= low && i < F.UpdatedLow)
        {
          F.UpdatedLow = i;
        }
        if (s <= high)
        {
          F.UpdatedHigh = i;
        }
      }
      F.TableKey = tk.str();
    }
  }
  if (tk.str() != F.TableKey)
  {
    gum::PreIntegrationTableOptions vo;
    vo.scalarMin = range[0];
    vo.scalarMax = range[1];
    vo.scalarResolution = this->TableSize;
    const std::vector<gum::Isosurface> isos = ResolveIsosurfaces(F.IsoValues, F.Function);
    F.TableIsos = isos;
    F.HasVolume = !(hasIso && this->IsoSurfacesOnly);
    F.VolumeIs2D = false;
    if (hasIso)
    {
      vo.method = gum::PreIntegrationMethod::IsoStoppedVolume;
      vo.lengthResolution = this->LengthTableSize;
      vo.length = maxLength;
      vo.isosurfaces = isos;
    }
    else if (this->Mode == FAST_2D)
    {
      vo.method = gum::PreIntegrationMethod::LinearLength2D;
      vo.lengthResolution = 1;
      vo.length = lbar;
      F.VolumeIs2D = true;
    }
    else
    {
      vo.method = gum::PreIntegrationMethod::Exact3D;
      vo.lengthResolution = this->LengthTableSize;
      vo.length = maxLength;
    }
    F.Volume = gum::PreIntegrationTable();
    F.Iso = gum::PreIntegrationTable();
    if (F.HasVolume)
    {
      gum::Status st = gum::BuildPreIntegrationTable(F.Function, vo, F.Volume);
      if (!st.HasResult())
      {
        vtkErrorMacro("cannot build the pre-integration table: " << st.message);
        return false;
      }
    }
    if (hasIso)
    {
      gum::PreIntegrationTableOptions io = vo;
      io.method = gum::PreIntegrationMethod::Isosurfaces;
      io.lengthResolution = 1;
      gum::Status st = gum::BuildPreIntegrationTable(F.Function, io, F.Iso);
      if (!st.HasResult())
      {
        vtkErrorMacro("cannot build the isosurface table: " << st.message);
        return false;
      }
    }
    this->TableRange[0] = range[0];
    this->TableRange[1] = range[1];
    this->TableLength = F.VolumeIs2D ? lbar : maxLength;
    ++this->NumberOfTableBuilds;
    this->LastTableUpdateFraction = 1.0;
    ++F.TableVersion;
    F.TableUpdateIsLocal = false;
    F.TableKey = tk.str();
  }

  // ---- isosurfaces crossed per fragment (FLAT, SMOOTH); gradient fields for SMOOTH -------
  F.PerFragmentIsos = false;
  F.LightIsos = false;
  const bool smooth = this->IsoSurfaceShading == SMOOTH;
  if (this->IsoSurfaceShading != TABLE && !F.TableIsos.empty())
  {
    if (this->Mode == THESIS_PT)
    {
      if (smooth && once("smooth-thesis"))
      {
        vtkWarningMacro("smooth isosurface shading needs the EXACT or FAST_2D mode: the "
                        "THESIS_PT mode draws the isosurfaces flat");
      }
    }
    else if (F.TableIsos.size() > 16)
    {
      if (smooth && once("smooth-many"))
      {
        vtkWarningMacro("smooth isosurface shading supports up to 16 isovalues, not "
          << F.TableIsos.size() << ": drawn flat");
      }
    }
    else
    {
      if (smooth && F.GradientGeometry != F.GeometryVersion)
      {
        gum::MeshPropertiesOptions po;
        po.convexity = false;
        po.components = false;
        gum::MeshPropertiesResult pr;
        gum::Status gs = gum::ComputeMeshProperties(
          F.Adapter.Mesh(), F.Adapter.Scalars(scalars), po, pr);
        if (gs.HasResult())
        {
          gs = gum::BuildVertexGradientFields(
            F.Adapter.Mesh(), F.Geometry, pr.vertexGradients, F.GradientField);
        }
        if (!gs.HasResult())
        {
          vtkErrorMacro("cannot compute the vertex gradients: " << gs.message);
          return false;
        }
        F.GradientGeometry = F.GeometryVersion;
        ++F.GradientVersion;
      }
      F.SortedIsos = F.TableIsos;
      std::sort(F.SortedIsos.begin(), F.SortedIsos.end(),
        [](const gum::Isosurface& a, const gum::Isosurface& b) { return a.value < b.value; });
      F.Lighting[0] = property->GetAmbient();
      F.Lighting[1] = property->GetDiffuse();
      F.Lighting[2] = property->GetSpecular();
      F.Lighting[3] = property->GetSpecularPower();
      F.PerFragmentIsos = true;
      F.LightIsos = smooth;
    }
  }

  // ---- cull fully transparent cells, flags for the sort -----------------------------------
  std::ostringstream fk;
  fk << F.GeometryVersion << ' ' << F.TableVersion << ' '
     << (this->ImaginaryArrayName ? this->ImaginaryArrayName : "");
  if (fk.str() != F.FlagsKey)
  {
    // imaginary flags (convexified meshes): sorted, never drawn
    std::vector<std::uint8_t> imaginary(std::size_t(grid->GetNumberOfCells()), 0);
    vtkDataArray* imag = (this->ImaginaryArrayName && *this->ImaginaryArrayName)
      ? grid->GetCellData()->GetArray(this->ImaginaryArrayName)
      : nullptr;
    if (imag && imag->GetNumberOfTuples() == grid->GetNumberOfCells())
    {
      for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
      {
        imaginary[std::size_t(c)] = imag->GetComponent(c, 0) != 0.0 ? 1 : 0;
      }
    }
    std::vector<double> isovalues;
    for (const gumPTIso& iso : F.IsoValues)
    {
      isovalues.push_back(iso.value);
    }
    gum::Index culled = 0;
    std::vector<std::uint8_t> visible;
    gum::Status st = gum::ComputeTransparentCells(
      F.Geometry, F.Function, isovalues, F.HasVolume, visible, &culled);
    if (!st.HasResult())
    {
      vtkErrorMacro("cell culling failed: " << st.message);
      return false;
    }
    this->LastCulledCells = vtkIdType(culled);
    // a transfer-function edit that keeps the same cells visible keeps the sort
    if (visible != F.Visible || imaginary != F.Imaginary)
    {
      F.Visible.swap(visible);
      F.Imaginary.swap(imaginary);
      ++F.FlagsVersion;
    }
    gum::VisibilitySortCells cells;
    cells.imaginary = F.Imaginary.data();
    cells.visible = F.Visible.data();
    cells.version = F.FlagsVersion;
    F.Sorter.SetCells(cells);
    F.FlagsKey = fk.str();
  }

  // ---- sort -------------------------------------------------------------------------------
  gum::VisibilitySortOptions so = F.Sorter.GetOptions();
  if (this->SortMethod == SORT_AUTO)
  {
    // MPVOC everywhere: exact on convex and convexified meshes, and - with gum's occlusion
    // constraints, which the sorter adds on non-convex meshes - on non-convex and disconnected
    // ones too; visibility cycles come out as clusters for Eq. 4.1
    so.method = gum::SortMethod::Mpvoc;
  }
  else
  {
    so.method = gum::SortMethod(this->SortMethod);
  }
  if (so.method != F.Sorter.GetOptions().method)
  {
    F.Sorter.SetOptions(so);
  }
  gum::Camera gc;
  gc.position = glm::dvec3(eye[0], eye[1], eye[2]);
  gc.focalPoint = glm::dvec3(focal[0], focal[1], focal[2]);
  gc.parallel = F.Parallel;
  gum::Status st = F.Sorter.Sort(gc);
  if (!st.HasResult())
  {
    vtkErrorMacro("visibility sort failed: " << st.message);
    return false;
  }
  const gum::VisibilitySortResult& res = F.Sorter.Result();
  if (!res.statistics.reused)
  {
    if (st.code == gum::Status::Code::Warning && once("sort:" + st.message))
    {
      vtkWarningMacro("visibility sort: " << st.message);
    }
    F.Order.resize(res.order.size());
    std::transform(res.order.begin(), res.order.end(), F.Order.begin(),
      [](gum::Index c) { return std::int32_t(c); });
    F.Clusters.clear();
    for (const gum::SortCluster& c : res.clusters)
    {
      F.Clusters.push_back({ { c.begin, c.size } });
    }
    ++F.OrderVersion;
    ++this->NumberOfSorts;
    this->LastSortTime = res.statistics.totalSeconds;
  }
  this->LastDrawnCells = vtkIdType(F.Order.size());
  this->LastClusters = vtkIdType(F.Clusters.size());
  return !F.Order.empty();
}

void gumPreIntegratedProjectedTetrahedraMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << this->GetModeAsString() << "\n";
  os << indent << "TableSize: " << this->TableSize << "\n";
  os << indent << "LengthTableSize: " << this->LengthTableSize << "\n";
  os << indent << "NumberOfIsoValues: " << this->GetNumberOfIsoValues() << "\n";
  os << indent << "IsoSurfacesOnly: " << this->IsoSurfacesOnly << "\n";
  os << indent << "IsoSurfaceShading: "
     << (this->IsoSurfaceShading == SMOOTH ? "Smooth"
                                           : (this->IsoSurfaceShading == TABLE ? "Table" : "Flat"))
     << "\n";
  os << indent << "SortMethod: " << this->SortMethod << "\n";
  os << indent << "LODBudget: " << this->LODBudget << "\n";
  os << indent << "ImaginaryArrayName: "
     << (this->ImaginaryArrayName ? this->ImaginaryArrayName : "(none)") << "\n";
  os << indent << "Renderer: " << this->RendererString << "\n";
}
