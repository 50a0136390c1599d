// SPDX-License-Identifier: BSD-3-Clause
#include "gumVolumeRenderFrame.h"

#include "gum/MeshProperties.h"
#include "gum/ProjectedTetrahedra.h"

#include <vtkAlgorithm.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkMatrix4x4.h>
#include <vtkObject.h>
#include <vtkPoints.h>
#include <vtkRenderer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGridVolumeMapper.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

bool gumFrameProgress::Progress(double fraction)
{
  this->Mapper->UpdateProgress(this->Begin + (this->End - this->Begin) * fraction);
  return true;
}

void gumVolumeRenderFrame::ReportProgress(vtkAlgorithm* mapper, double fraction)
{
  if (this->ReportsProgress)
  {
    mapper->UpdateProgress(fraction);
  }
}

void gumVolumeRenderFrame::BeginFrameAfterPrepare(vtkAlgorithm* mapper)
{
  if (this->PreparedAhead)
  {
    this->PreparedAhead = false;
    this->ReportsProgress = true;
    mapper->UpdateProgress(0.0);
  }
}

void gumVolumeRenderFrame::EndProgress(vtkAlgorithm* mapper)
{
  if (this->ReportsProgress)
  {
    mapper->UpdateProgress(1.0);
    this->ReportsProgress = false;
  }
}

/// Largest singular value of the 3x3 part of m (power iteration on M^T M).
double gumVolumeRenderFrame::SpectralNorm(const double m[16])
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

bool gumVolumeRenderFrame::UpdateCamera(vtkCamera* camera, vtkMatrix4x4* matrix,
  const double origin[3], double eye[3], double focal[3], std::string& error)
{
  if (!(camera->GetDistance() > 1e-20))
  {
    // issue 14: a scene scaled by 1e-30 rendered wrongly with only an edge-on warning
    std::ostringstream distance;
    distance << camera->GetDistance();
    error = "the camera's focal point is " + distance.str() +
      " from its position, vtkCamera's smallest distance (1e-20; below it vtkCamera moves the "
      "focal point, which turns the view): a scene this small is not supported; scale it up";
    return false;
  }
  double M[16], Minv[16];
  for (int k = 0; k < 16; ++k)
  {
    M[k] = matrix->GetElement(k / 4, k % 4);
  }
  // a singular matrix (a volume scaled by 0) has no inverse: say so, not that the camera is bad
  const double det = vtkMatrix4x4::Determinant(M);
  if (!(det != 0.0) || !std::isfinite(det))
  {
    std::ostringstream d;
    d << det;
    error = "the volume's matrix is singular or not finite (determinant " + d.str() +
      "; a scale of 0?): nothing is drawn";
    return false;
  }
  vtkMatrix4x4::Invert(M, Minv);
  std::copy(M, M + 16, this->ModelToWorld);
  this->LengthScale = gumVolumeRenderFrame::SpectralNorm(M);
  auto toModel = [&Minv](const double w[3], double out[3]) {
    double v[4] = { w[0], w[1], w[2], 1.0 };
    double r[4];
    vtkMatrix4x4::MultiplyPoint(Minv, v, r);
    for (int k = 0; k < 3; ++k)
    {
      out[k] = r[k] / r[3];
    }
  };
  double eyeW[3], focalW[3];
  camera->GetPosition(eyeW);
  camera->GetFocalPoint(focalW);
  toModel(eyeW, eye);
  toModel(focalW, focal);
  this->Parallel = camera->GetParallelProjection() != 0;
  double dir[3] = { focal[0] - eye[0], focal[1] - eye[1], focal[2] - eye[2] };
  const double dn = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  if (!(dn > 0.0) || !std::isfinite(dn))
  {
    error = "the camera's position and focal point coincide or are not finite";
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    this->Direction[k] = dir[k] / dn;
    this->Eye[k] = eye[k] - origin[k];
  }
  const double key[7] = { eye[0], eye[1], eye[2], focal[0], focal[1], focal[2],
    double(this->Parallel) };
  this->CameraMoved = !std::equal(key, key + 7, this->LastViewKey);
  std::copy(key, key + 7, this->LastViewKey);
  return true;
}

bool gumVolumeRenderFrame::CheckUnstructuredInput(vtkUnstructuredGridVolumeMapper* mapper,
  vtkRenderer* ren, vtkVolume* vol, vtkUnstructuredGrid*& grid, vtkDataArray*& scalars)
{
  auto once = [this](const std::string& m) { return this->FirstTime(m); };
  vtkUnstructuredGridBase* base = mapper->GetInput();
  grid = vtkUnstructuredGrid::SafeDownCast(base);
  if (!base)
  {
    vtkErrorWithObjectMacro(mapper, "no input");
    return false;
  }
  if (!grid)
  {
    vtkErrorWithObjectMacro(mapper,
      "the input must be a vtkUnstructuredGrid of tetrahedra, not " << base->GetClassName());
    return false;
  }
  if (!ren || !vol || !vol->GetProperty())
  {
    vtkErrorWithObjectMacro(mapper, "no renderer, volume or volume property");
    return false;
  }
  const int* size = ren->GetSize();
  if (size[0] <= 0 || size[1] <= 0)
  {
    if (once("zero-size"))
    {
      vtkWarningWithObjectMacro(mapper,
        "the viewport has zero size (" << size[0] << " x " << size[1] << "): nothing to draw");
    }
    return false;
  }
  scalars = nullptr; // the mapper's selection
  return this->CheckUnstructuredData(mapper, grid, scalars);
}

bool gumVolumeRenderFrame::CheckUnstructuredData(
  vtkUnstructuredGridVolumeMapper* mapper, vtkUnstructuredGrid* grid, vtkDataArray*& scalars)
{
  auto once = [this](const std::string& m) { return this->FirstTime(m); };
  if (!grid)
  {
    vtkErrorWithObjectMacro(mapper, "no input");
    return false;
  }
  if (grid->GetNumberOfCells() == 0 || grid->GetNumberOfPoints() == 0)
  {
    if (once("empty"))
    {
      vtkWarningWithObjectMacro(mapper, "the input mesh is empty: nothing to draw");
    }
    return false;
  }
  if (scalars)
  {
    // given by the caller (PrepareData): it must be a field on the points of this grid
    if (scalars->GetNumberOfTuples() != grid->GetNumberOfPoints())
    {
      vtkErrorWithObjectMacro(mapper,
        "the scalars \"" << (scalars->GetName() ? scalars->GetName() : "") << "\" have "
                         << scalars->GetNumberOfTuples() << " tuples, the mesh has "
                         << grid->GetNumberOfPoints() << " points");
      return false;
    }
    return true;
  }
  int cellFlag = 0;
  scalars = vtkAbstractMapper::GetScalars(grid, mapper->GetScalarMode(),
    mapper->GetArrayAccessMode(), mapper->GetArrayId(), mapper->GetArrayName(), cellFlag);
  if (!scalars)
  {
    vtkErrorWithObjectMacro(mapper,
      "the input has no point scalars to render (set them active or select them "
      "with SelectScalarArray)");
    return false;
  }
  if (cellFlag != 0)
  {
    vtkErrorWithObjectMacro(mapper,
      "cell scalars are not supported (\""
        << (scalars->GetName() ? scalars->GetName() : "") << "\"): pre-integration needs point "
        << "scalars interpolated linearly in each tetrahedron; convert them with "
           "vtkCellDataToPointData");
    scalars = nullptr;
    return false;
  }
  return true;
}

namespace
{
/// The parts of an unstructured input that its per-cell data are built from, with their MTimes.
void BuiltInputParts(
  vtkUnstructuredGrid* grid, vtkDataArray* scalars, vtkObject* parts[4], vtkMTimeType times[4])
{
  parts[0] = grid->GetPoints();
  parts[1] = grid->GetCells();
  parts[2] = grid->GetCellTypesArray();
  parts[3] = scalars;
  for (int i = 0; i < 4; ++i)
  {
    times[i] = parts[i] ? parts[i]->GetMTime() : 0;
  }
}
} // namespace

bool gumVolumeRenderFrame::IsBuiltInput(vtkUnstructuredGrid* grid, vtkDataArray* scalars) const
{
  if (!grid || (grid == this->Input && grid->GetMTime() != this->InputTime))
  {
    return false; // the grid the data were built from, modified since
  }
  vtkObject* parts[4];
  vtkMTimeType times[4];
  BuiltInputParts(grid, scalars, parts, times);
  for (int i = 0; i < 4; ++i)
  {
    if (parts[i] != this->BuiltParts[i].Get() || times[i] != this->BuiltTimes[i])
    {
      return false;
    }
  }
  return true;
}

void gumVolumeRenderFrame::SetBuiltInput(vtkUnstructuredGrid* grid, vtkDataArray* scalars)
{
  vtkObject* parts[4];
  BuiltInputParts(grid, scalars, parts, this->BuiltTimes);
  for (int i = 0; i < 4; ++i)
  {
    this->BuiltParts[i] = parts[i];
  }
  this->Input = grid;
  this->InputTime = grid->GetMTime();
  this->Scalars = scalars;
  this->ScalarsTime = scalars ? scalars->GetMTime() : 0;
}

bool gumVolumeRenderFrame::SetNumberOfIsoValues(int n)
{
  n = std::max(0, std::min(n, 4096));
  if (n == int(this->IsoValues.size()))
  {
    return false;
  }
  this->IsoValues.resize(std::size_t(n));
  return true;
}

bool gumVolumeRenderFrame::SetIsoValue(int i, double value)
{
  if (i < 0 || i >= 4096)
  {
    return false;
  }
  bool changed = false;
  if (i >= int(this->IsoValues.size()))
  {
    changed = this->SetNumberOfIsoValues(i + 1);
  }
  double& v = this->IsoValues[std::size_t(i)].value;
  if (!(v == value))
  {
    v = value;
    changed = true;
  }
  return changed;
}

double gumVolumeRenderFrame::GetIsoValue(int i) const
{
  return i >= 0 && i < int(this->IsoValues.size()) ? this->IsoValues[std::size_t(i)].value : 0.0;
}

bool gumVolumeRenderFrame::SetIsoColor(
  vtkObject* owner, const char* what, int i, double r, double g, double b, bool back)
{
  if (i < 0 || i >= int(this->IsoValues.size()))
  {
    vtkErrorWithObjectMacro(owner, << what << ": no isovalue " << i);
    return false;
  }
  gumTransferFunctionTableCache::Isosurface& iso = this->IsoValues[std::size_t(i)];
  double* c = back ? iso.backColor : iso.color;
  c[0] = r;
  c[1] = g;
  c[2] = b;
  return true;
}

bool gumVolumeRenderFrame::SetIsoOpacity(vtkObject* owner, int i, double opacity)
{
  if (i < 0 || i >= int(this->IsoValues.size()))
  {
    vtkErrorWithObjectMacro(owner, << "SetIsoOpacity: no isovalue " << i);
    return false;
  }
  this->IsoValues[std::size_t(i)].opacity = std::max(0.0, std::min(1.0, opacity));
  return true;
}

bool gumVolumeRenderFrame::UpdateGradientField(
  vtkObject* owner, vtkDataArray* scalars, const gum::ProjectedTetrahedraGeometry& geometry)
{
  if (this->GradientGeometry == this->GeometryVersion)
  {
    return true;
  }
  gum::MeshPropertiesOptions po;
  po.convexity = false;
  po.components = false;
  gum::MeshPropertiesResult pr;
  gum::Status gs =
    gum::ComputeMeshProperties(this->Adapter.Mesh(), this->Adapter.Scalars(scalars), po, pr);
  if (gs.HasResult())
  {
    gs = gum::BuildVertexGradientFields(
      this->Adapter.Mesh(), geometry, pr.vertexGradients, this->GradientField);
  }
  if (!gs.HasResult())
  {
    vtkErrorWithObjectMacro(owner, "cannot compute the vertex gradients: " << gs.message);
    return false;
  }
  this->GradientGeometry = this->GeometryVersion;
  ++this->GradientVersion;
  return true;
}

bool gumVolumeRenderFrame::NewPropertyWarning(
  vtkVolumeProperty* property, const std::string& message)
{
  if (message.empty())
  {
    return false;
  }
  const vtkMTimeType t = property ? property->GetMTime() : 0;
  if (property == this->WarnedProperty && t == this->WarnedPropertyTime &&
    message == this->WarnedPropertyMessage)
  {
    return false;
  }
  this->WarnedProperty = property;
  this->WarnedPropertyTime = t;
  this->WarnedPropertyMessage = message;
  return true;
}

void gumVolumeRenderFrame::SetLighting(vtkVolumeProperty* property)
{
  this->Lighting[0] = property->GetAmbient();
  this->Lighting[1] = property->GetDiffuse();
  this->Lighting[2] = property->GetSpecular();
  this->Lighting[3] = property->GetSpecularPower();
}

std::vector<float> gumVolumeRenderFrame::PackIsosurfaces(
  const std::vector<gum::Isosurface>& ascending)
{
  std::vector<float> texels;
  texels.reserve(12 * ascending.size());
  for (const gum::Isosurface& iso : ascending)
  {
    const float t[12] = { float(iso.value), 0.0f, 0.0f, 0.0f, float(iso.colorIncreasing[0]),
      float(iso.colorIncreasing[1]), float(iso.colorIncreasing[2]), float(iso.opacity),
      float(iso.colorDecreasing[0]), float(iso.colorDecreasing[1]), float(iso.colorDecreasing[2]),
      float(iso.opacity) };
    texels.insert(texels.end(), t, t + 12);
  }
  return texels;
}

bool gumVolumeRenderFrame::InputChanged(
  vtkAlgorithm* mapper, vtkUnstructuredGrid* grid, vtkDataArray* scalars)
{
  if (this->IsBuiltInput(grid, scalars))
  {
    // the same contents (also a shallow copy of the grid PrepareData was given): the grid the
    // device reads from now on
    this->Input = grid;
    this->InputTime = grid->GetMTime();
    return false;
  }
  this->SetBuiltInput(grid, scalars);
  this->PreparedAhead = false;
  ++this->DataBuilds;
  this->LastInputError.clear();
  ++this->GeometryVersion;
  this->Tables.Invalidate();
  // a frame that rebuilds the per-cell data (the first, or after a data change) reports its
  // progress (ProgressEvent) up to 1 at its end
  this->ReportsProgress = true;
  mapper->UpdateProgress(0.0);
  return true;
}

bool gumVolumeRenderFrame::SetMesh(vtkUnstructuredGrid* grid)
{
  std::string error;
  if (!this->Adapter.SetInput(grid, error))
  {
    this->LastInputError = error;
    return false;
  }
  this->Adapter.Mesh().SetFaceMatching(gum::TetMesh::FaceMatching::ByPosition);
  return true;
}

bool gumVolumeRenderFrame::BuildCellData(vtkAlgorithm* mapper, vtkDataArray* scalars,
  gum::ProjectedTetrahedraGeometry& geometry, double progressBegin, double progressEnd)
{
  geometry = gum::ProjectedTetrahedraGeometry();
  gumFrameProgress progress(mapper, progressBegin, progressEnd);
  const gum::Status st = gum::BuildProjectedTetrahedraGeometry(
    this->Adapter.Mesh(), this->Adapter.Scalars(scalars), geometry, &progress);
  if (!st.HasResult())
  {
    this->LastInputError = st.message;
    geometry = gum::ProjectedTetrahedraGeometry();
    return false;
  }
  if (st.code == gum::Status::Code::Warning)
  {
    vtkWarningWithObjectMacro(mapper, << st.message);
  }
  return true;
}

bool gumVolumeRenderFrame::BuildGeometry(vtkAlgorithm* mapper, vtkUnstructuredGrid* grid,
  vtkDataArray* scalars, gum::ProjectedTetrahedraGeometry& geometry, double progressEnd)
{
  geometry = gum::ProjectedTetrahedraGeometry();
  return this->SetMesh(grid) && this->BuildCellData(mapper, scalars, geometry, 0.0, progressEnd);
}

bool gumVolumeRenderFrame::CheckGeometry(
  vtkAlgorithm* mapper, const gum::ProjectedTetrahedraGeometry& geometry)
{
  if (!this->LastInputError.empty())
  {
    vtkErrorWithObjectMacro(mapper, << this->LastInputError);
    return false;
  }
  if (geometry.valid.empty() || geometry.invalidCells == gum::Index(geometry.valid.size()))
  {
    if (this->FirstTime("no-valid"))
    {
      vtkWarningWithObjectMacro(
        mapper, "no cell can be drawn (all have NaN/Inf values or are flat)");
    }
    return false;
  }
  return true;
}

void gumVolumeRenderFrame::TableScalarRange(
  vtkAlgorithm* mapper, const gum::ProjectedTetrahedraGeometry& geometry, double range[2])
{
  range[0] = geometry.scalarRange[0];
  range[1] = geometry.scalarRange[1];
  if (!(range[1] > range[0]))
  {
    if (this->FirstTime("zero-range"))
    {
      vtkWarningWithObjectMacro(mapper,
        "the scalar range has zero width (every scalar is "
          << range[0] << "): the volume is homogeneous, one colour and extinction");
    }
    const double pad = std::max(0.5, 1e-6 * std::abs(range[0]));
    range[0] -= pad;
    range[1] += pad;
  }
}
