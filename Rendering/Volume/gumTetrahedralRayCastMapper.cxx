// SPDX-License-Identifier: BSD-3-Clause
#include "gumTetrahedralRayCastMapper.h"

#include "gumTetrahedralRayCastFrame.h"
#include "gumTransferFunctionAdapter.h"
#include "gumVolumeRenderFrame.h"

#include "gum/Parallel.h"

#include <glm/geometric.hpp>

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
#include <sstream>

vtkObjectFactoryNewMacro(gumTetrahedralRayCastMapper);

namespace
{
/// The per-cell GPU layout of gumRayCastFrame from the mesh (with adjacency) and its geometry.
/// Cells the geometry flags invalid (NaN / Inf scalars, flat) still get face planes when their
/// coordinates are finite, so rays walk through them; planes are outward for the cell's own
/// orientation (inverted cells included).
void BuildLayout(const gum::TetMesh& mesh, gumRayCastFrame& F)
{
  const gum::ProjectedTetrahedraGeometry& g = F.Geometry;
  const gum::Index n = mesh.NumberOfCells();
  F.Planes = g.planes;
  F.Functions.assign(4 * std::size_t(n), 0.0f);
  F.Neighbors.assign(4 * std::size_t(n), -1);
  gum::ParallelFor(std::int64_t(n), [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t t = b; t < e; ++t)
    {
      std::copy_n(g.functions.data() + 8 * t, 4, F.Functions.data() + 4 * t);
      for (int i = 0; i < 4; ++i)
      {
        const gum::Index a = mesh.Neighbor(t, i);
        const int f = mesh.NeighborFace(t, i);
        F.Neighbors[std::size_t(4 * t + i)] =
          (a >= 0 && f >= 0) ? std::int32_t(4 * a + f) : std::int32_t(-1);
      }
      if (g.valid[std::size_t(t)])
      {
        continue;
      }
      glm::dvec3 x[4];
      bool finite = true;
      for (int k = 0; k < 4; ++k)
      {
        x[k] = mesh.CellPoint(t, k) - g.origin;
        finite = finite && std::isfinite(x[k].x) && std::isfinite(x[k].y) && std::isfinite(x[k].z);
      }
      float* pl = F.Planes.data() + 16 * t;
      std::fill_n(pl, 16, 0.0f);
      if (!finite)
      {
        continue; // no planes: a ray reaching it ends its walk there (counted as stuck)
      }
      for (int i = 0; i < 4; ++i)
      {
        const int a = gum::TetMesh::FaceVertex[i][0], bb = gum::TetMesh::FaceVertex[i][1],
                  c = gum::TetMesh::FaceVertex[i][2], o = gum::TetMesh::OppositeVertex[i];
        glm::dvec3 nn = glm::cross(x[bb] - x[a], x[c] - x[a]);
        if (glm::dot(nn, x[o] - x[a]) > 0.0)
        {
          nn = -nn;
        }
        const double len = glm::length(nn);
        if (!(len > 0.0))
        {
          continue;
        }
        nn /= len;
        const double d = glm::dot(nn, (x[a] + x[bb] + x[c]) / 3.0);
        pl[4 * i + 0] = float(nn.x);
        pl[4 * i + 1] = float(nn.y);
        pl[4 * i + 2] = float(nn.z);
        pl[4 * i + 3] = float(d);
      }
    }
  });
  // boundary (and non-manifold) faces: the faces rays enter the mesh through
  F.Boundary.clear();
  for (gum::Index t = 0; t < n; ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (F.Neighbors[std::size_t(4 * t + i)] >= 0)
      {
        continue;
      }
      gumRayCastBoundaryVertex v[3];
      bool finite = true;
      for (int j = 0; j < 3; ++j)
      {
        const glm::dvec3 p = mesh.Point(mesh.FacePoint(t, i, j)) - g.origin;
        v[j] = { float(p.x), float(p.y), float(p.z), std::int32_t(4 * t + i) };
        finite = finite && std::isfinite(v[j].x) && std::isfinite(v[j].y) && std::isfinite(v[j].z);
      }
      if (finite)
      {
        F.Boundary.insert(F.Boundary.end(), v, v + 3);
      }
    }
  }
}
} // namespace

//------------------------------------------------------------------------------------------------
gumTetrahedralRayCastMapper::gumTetrahedralRayCastMapper() : Frame(new gumRayCastFrame)
{
  this->SetImaginaryArrayName("Imaginary");
}

gumTetrahedralRayCastMapper::~gumTetrahedralRayCastMapper()
{
  this->SetImaginaryArrayName(nullptr);
  if (this->CapturedImage)
  {
    this->CapturedImage->Delete();
  }
}

void gumTetrahedralRayCastMapper::Render(vtkRenderer*, vtkVolume*)
{
  vtkErrorMacro("gumTetrahedralRayCastMapper has no device implementation here: link or "
                "import gum::RenderingVolumeOpenGL2 (the gum Python package does)");
}

void gumTetrahedralRayCastMapper::ReleaseGraphicsResources(vtkWindow*) {}

//------------------------------------------------------------------------------------------------
bool gumTetrahedralRayCastMapper::PrepareFrame(vtkRenderer* ren, vtkVolume* vol)
{
  gumRayCastFrame& F = *this->Frame;
  auto once = [&F](const std::string& m) { return F.Reported.insert(m).second; };
  this->LastRays = 0;
  this->LastSteps = 0.0;
  this->LastPeels = 0;
  this->LastTruncatedRays = this->LastTerminatedRays = this->LastStuckWalks = 0;

  vtkUnstructuredGridBase* base = this->GetInput();
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::SafeDownCast(base);
  if (!base)
  {
    vtkErrorMacro("no input");
    return false;
  }
  if (!grid)
  {
    vtkErrorMacro(
      "the input must be a vtkUnstructuredGrid of tetrahedra, not " << base->GetClassName());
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
      vtkWarningMacro(
        "the viewport has zero size (" << size[0] << " x " << size[1] << "): nothing to draw");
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
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    grid, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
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
  if (grid->GetNumberOfCells() >= (vtkIdType(1) << 29))
  {
    vtkErrorMacro("the mesh has " << grid->GetNumberOfCells()
                                  << " cells; the ray caster supports fewer than 2^29");
    return false;
  }

  // ---- per-cell layout ----------------------------------------------------------------------
  if (grid != F.Grid || grid->GetMTime() != F.GridTime || scalars != F.Scalars ||
    scalars->GetMTime() != F.ScalarsTime)
  {
    F.Grid = grid;
    F.GridTime = grid->GetMTime();
    F.Scalars = scalars;
    F.ScalarsTime = scalars->GetMTime();
    F.LastInputError.clear();
    F.Geometry = gum::ProjectedTetrahedraGeometry();
    F.Planes.clear();
    F.Neighbors.clear();
    F.Functions.clear();
    F.Boundary.clear();
    ++F.GeometryVersion;
    F.TableKey.clear();
    F.StateKey.clear();
    std::string error;
    if (!F.Adapter.SetInput(grid, error))
    {
      F.LastInputError = error;
    }
    else
    {
      // rays walk from a cell into its neighbour across coincident faces of cells that share no
      // points, as in the merged twin; each cell keeps its own scalars
      F.Adapter.Mesh().SetFaceMatching(gum::TetMesh::FaceMatching::ByPosition);
      gum::Status st = gum::BuildProjectedTetrahedraGeometry(
        F.Adapter.Mesh(), F.Adapter.Scalars(scalars), F.Geometry);
      if (st.HasResult())
      {
        if (st.code == gum::Status::Code::Warning)
        {
          vtkWarningMacro(<< st.message);
        }
        gum::Status as =
          F.Adapter.Mesh().HasAdjacency() ? gum::Status() : F.Adapter.Mesh().BuildAdjacency();
        if (!as.HasResult())
        {
          st = as;
        }
      }
      if (!st.HasResult())
      {
        F.LastInputError = st.message;
        F.Geometry = gum::ProjectedTetrahedraGeometry();
      }
      else
      {
        BuildLayout(F.Adapter.Mesh(), F);
      }
    }
  }
  if (!F.LastInputError.empty())
  {
    vtkErrorMacro(<< F.LastInputError);
    return false;
  }
  if (F.Geometry.valid.empty() || F.Geometry.invalidCells == gum::Index(F.Geometry.valid.size()))
  {
    if (once("no-valid"))
    {
      vtkWarningMacro("no cell can be drawn (all have NaN/Inf values or are flat)");
    }
    return false;
  }

  // ---- camera in the data's coordinates -----------------------------------------------------
  vtkCamera* cam = ren->GetActiveCamera();
  vtkMatrix4x4* m = vol->GetMatrix();
  double M[16], Minv[16];
  for (int k = 0; k < 16; ++k)
  {
    M[k] = m->GetElement(k / 4, k % 4);
  }
  vtkMatrix4x4::Invert(M, Minv);
  std::copy(M, M + 16, F.ModelToWorld);
  const double lengthScale = gumVolumeRenderFrame::SpectralNorm(M);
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

  // ---- transfer function and table ------------------------------------------------------------
  double range[2] = { F.Geometry.scalarRange[0], F.Geometry.scalarRange[1] };
  if (!(range[1] > range[0]))
  {
    const double pad = std::max(0.5, 1e-6 * std::abs(range[0]));
    range[0] -= pad;
    range[1] += pad;
  }
  vtkVolumeProperty* property = vol->GetProperty();
  const double maxLength = std::max(F.Geometry.maximumEdgeLength * lengthScale, 1e-30);
  std::ostringstream tk;
  tk.precision(17);
  const bool exact = this->IntegrationMode == EXACT;
  tk << range[0] << ' ' << range[1] << ' ' << exact << ' ' << this->TableSize << ' '
     << this->LengthTableSize << ' ' << maxLength << ' ' << property->GetMTime() << ' '
     << this->OpacityMapping;
  if (tk.str() != F.TableKey)
  {
    F.TableKey.clear();
    std::string error, warning;
    gum::TransferFunction function;
    gumTransferFunctionAdapter::Options conversion;
    conversion.mapping = gumTransferFunctionAdapter::FromInt(this->OpacityMapping);
    if (!gumTransferFunctionAdapter::Convert(
          property, range, conversion, function, error, &warning))
    {
      vtkErrorMacro("cannot use the volume property: " << error);
      return false;
    }
    if (!warning.empty() && once("tf:" + warning))
    {
      vtkWarningMacro(<< warning);
    }
    gum::PreIntegrationTableOptions vo;
    vo.scalarMin = range[0];
    vo.scalarMax = range[1];
    vo.scalarResolution = this->TableSize;
    vo.method = gum::PreIntegrationMethod::Exact3D;
    vo.lengthResolution = this->LengthTableSize;
    vo.length = maxLength;
    gum::PreIntegrationTable table;
    if (!exact)
    {
      gum::Status st = gum::BuildPreIntegrationTable(function, vo, table);
      if (!st.HasResult())
      {
        vtkErrorMacro("cannot build the pre-integration table: " << st.message);
        return false;
      }
    }
    // an edit of the property that leaves the table (TABLE) or the function (EXACT) alone keeps
    // the version
    bool differ = true;
    double low = 0.0, high = 0.0;
    gum::ChangedScalarRange(function, F.Function, differ, low, high);
    if (exact != F.Exact || F.TableVersion == 0 ||
      (exact ? differ : F.Volume.IsEmpty() || table.GetData() != F.Volume.GetData()))
    {
      ++F.TableVersion;
    }
    F.Exact = exact;
    F.Function = function;
    F.Volume = std::move(table);
    F.TableRange[0] = range[0];
    F.TableRange[1] = range[1];
    F.TableLength = maxLength;
    ++this->NumberOfTableBuilds;
    F.TableKey = tk.str();
  }

  // ---- state bytes: integrate, or only walk through ---------------------------------------------
  std::ostringstream sk;
  sk << F.GeometryVersion << ' ' << F.TableVersion << ' '
     << (this->ImaginaryArrayName ? this->ImaginaryArrayName : "");
  vtkDataArray* imag = (this->ImaginaryArrayName && *this->ImaginaryArrayName)
    ? grid->GetCellData()->GetArray(this->ImaginaryArrayName)
    : nullptr;
  if (imag)
  {
    sk << ' ' << imag->GetMTime();
  }
  if (sk.str() != F.StateKey)
  {
    gum::Index culled = 0;
    std::vector<std::uint8_t> visible;
    gum::Status st =
      gum::ComputeTransparentCells(F.Geometry, F.Function, {}, true, visible, &culled);
    if (!st.HasResult())
    {
      vtkErrorMacro("cell culling failed: " << st.message);
      return false;
    }
    this->LastCulledCells = vtkIdType(culled);
    this->LastImaginaryCells = 0;
    if (imag && imag->GetNumberOfTuples() == grid->GetNumberOfCells())
    {
      for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
      {
        if (imag->GetComponent(c, 0) != 0.0)
        {
          visible[std::size_t(c)] = 0;
          ++this->LastImaginaryCells;
        }
      }
    }
    if (visible != F.State)
    {
      F.State.swap(visible);
      ++F.StateVersion;
    }
    F.StateKey = sk.str();
  }
  return true;
}

void gumTetrahedralRayCastMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "IntegrationMode: " << (this->IntegrationMode == EXACT ? "EXACT" : "TABLE")
     << "\n";
  os << indent << "OpacityMapping: "
     << (this->OpacityMapping == LINEAR_ATTENUATION ? "LinearAttenuation" : "Transmittance")
     << "\n";
  os << indent << "TableSize: " << this->TableSize << "\n";
  os << indent << "LengthTableSize: " << this->LengthTableSize << "\n";
  os << indent << "EarlyTerminationOpacity: " << this->EarlyTerminationOpacity << "\n";
  os << indent << "MaximumStepsPerRay: " << this->MaximumStepsPerRay << "\n";
  os << indent << "MaximumEntriesPerRay: " << this->MaximumEntriesPerRay << "\n";
  os << indent
     << "ImaginaryArrayName: " << (this->ImaginaryArrayName ? this->ImaginaryArrayName : "(none)")
     << "\n";
  os << indent << "ComputeStatistics: " << this->ComputeStatistics << "\n";
  os << indent << "Renderer: " << this->RendererString << "\n";
}
