// SPDX-License-Identifier: BSD-3-Clause
#include "gumTetrahedralRayCastMapper.h"

#include "gumTetrahedralRayCastFrame.h"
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
#include <atomic>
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
  this->LastRays = 0;
  this->LastSteps = this->LastSkippedSteps = 0.0;
  this->LastPeels = 0;
  this->LastTruncatedRays = this->LastTerminatedRays = this->LastStuckWalks = 0;
  vtkUnstructuredGrid* grid = nullptr;
  vtkDataArray* scalars = nullptr;
  if (!F.CheckUnstructuredInput(this, ren, vol, grid, scalars))
  {
    return false;
  }
  if (grid->GetNumberOfCells() >= (vtkIdType(1) << 29))
  {
    vtkErrorMacro("the mesh has " << grid->GetNumberOfCells()
                                  << " cells; the ray caster supports fewer than 2^29");
    return false;
  }
  if (!this->PrepareGeometry(grid, scalars))
  {
    return false;
  }
  double eye[3], focal[3];
  std::string error;
  if (!F.UpdateCamera(
        ren->GetActiveCamera(), vol->GetMatrix(), &F.Geometry.origin[0], eye, focal, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  this->LocateEye();
  return this->PrepareTables(vol->GetProperty()) && this->PrepareState(grid);
}

/// Perspective: the cell that contains the eye (point location by the cells' face planes, in
/// parallel; only when the camera moved or the mesh changed), so that a camera inside the mesh
/// starts its rays there; -1 outside the mesh (rays enter through the boundary) and in
/// orthographic views.
void gumTetrahedralRayCastMapper::LocateEye()
{
  gumRayCastFrame& F = *this->Frame;
  if (F.Parallel)
  {
    F.StartCell = -1;
    return;
  }
  if (!F.CameraMoved && F.StartCellGeometry == F.GeometryVersion)
  {
    return;
  }
  F.StartCellGeometry = F.GeometryVersion;
  F.StartCell = -1;
  const double* b = F.Input->GetBounds();
  const glm::dvec3 eye(F.Eye[0], F.Eye[1], F.Eye[2]);
  const glm::dvec3 e = eye + F.Geometry.origin; // unshifted, against the bounds
  if (e.x < b[0] || e.x > b[1] || e.y < b[2] || e.y > b[3] || e.z < b[4] || e.z > b[5])
  {
    return;
  }
  const double slack = 1e-7 * F.Geometry.maximumEdgeLength;
  const std::int64_t n = std::int64_t(F.Geometry.valid.size());
  std::atomic<std::int64_t> found(-1);
  gum::ParallelFor(n, [&](std::int64_t first, std::int64_t last) {
    for (std::int64_t t = first; t < last && found.load(std::memory_order_relaxed) < 0; ++t)
    {
      const float* p = F.Planes.data() + 16 * t;
      bool inside = p[0] != 0.0f || p[1] != 0.0f || p[2] != 0.0f;
      for (int i = 0; i < 4 && inside; ++i)
      {
        inside =
          p[4 * i] * eye.x + p[4 * i + 1] * eye.y + p[4 * i + 2] * eye.z - p[4 * i + 3] <= slack;
      }
      if (inside)
      {
        found.store(t);
      }
    }
  });
  F.StartCell = found.load();
}

/// The per-cell layout and the boundary faces, rebuilt when the input or its scalars changed.
bool gumTetrahedralRayCastMapper::PrepareGeometry(vtkUnstructuredGrid* grid, vtkDataArray* scalars)
{
  gumRayCastFrame& F = *this->Frame;
  if (grid != F.Input || grid->GetMTime() != F.InputTime || scalars != F.Scalars ||
    scalars->GetMTime() != F.ScalarsTime)
  {
    F.Input = grid;
    F.InputTime = grid->GetMTime();
    F.Scalars = scalars;
    F.ScalarsTime = scalars->GetMTime();
    F.LastInputError.clear();
    F.Geometry = gum::ProjectedTetrahedraGeometry();
    F.Planes.clear();
    F.Neighbors.clear();
    F.Functions.clear();
    F.Boundary.clear();
    ++F.GeometryVersion;
    F.Tables.Invalidate();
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
    if (F.FirstTime("no-valid"))
    {
      vtkWarningMacro("no cell can be drawn (all have NaN/Inf values or are flat)");
    }
    return false;
  }
  return true;
}

/// The transfer function (EXACT) or its 3D table (TABLE), through the shared cache.
bool gumTetrahedralRayCastMapper::PrepareTables(vtkVolumeProperty* property)
{
  gumRayCastFrame& F = *this->Frame;
  double range[2] = { F.Geometry.scalarRange[0], F.Geometry.scalarRange[1] };
  if (!(range[1] > range[0]))
  {
    const double pad = std::max(0.5, 1e-6 * std::abs(range[0]));
    range[0] -= pad;
    range[1] += pad;
  }
  const bool exact = this->IntegrationMode == EXACT;
  gumTransferFunctionTableCache::Key key;
  key.scalarRange[0] = range[0];
  key.scalarRange[1] = range[1];
  key.mode = this->IntegrationMode;
  key.conversion.mapping = gumTransferFunctionAdapter::FromInt(this->OpacityMapping);
  key.volumeTable = !exact; // EXACT needs the function only
  key.method = gum::PreIntegrationMethod::Exact3D;
  key.scalarResolution = this->TableSize;
  key.lengthResolution = this->LengthTableSize;
  key.length = std::max(F.Geometry.maximumEdgeLength * F.LengthScale, 1e-30);
  const gumTransferFunctionTableCache::Result r = F.Tables.Update(property, key);
  if (!r.warning.empty() && F.FirstTime("tf:" + r.warning))
  {
    vtkWarningMacro(<< r.warning);
  }
  if (!r.ok)
  {
    vtkErrorMacro(<< (r.stage == gumTransferFunctionTableCache::Stage::Conversion
                         ? "cannot use the volume property: "
                         : "cannot build the pre-integration table: ")
                  << r.error);
    return false;
  }
  if (r.change != gumTransferFunctionTableCache::Change::None)
  {
    ++this->NumberOfTableBuilds;
  }
  F.Exact = exact;
  F.HasVolume = true;
  F.VolumeIs2D = false;
  F.TableRange[0] = range[0];
  F.TableRange[1] = range[1];
  F.TableLength = key.length;
  return true;
}

/// The state bytes: 1 integrate, 0 only walk through (transparent scalar range, imaginary).
bool gumTetrahedralRayCastMapper::PrepareState(vtkUnstructuredGrid* grid)
{
  gumRayCastFrame& F = *this->Frame;
  std::ostringstream sk;
  sk << F.GeometryVersion << ' ' << F.Tables.GetVersion() << ' ' << this->SkipTransparentCells
     << ' ' << (this->ImaginaryArrayName ? this->ImaginaryArrayName : "");
  vtkDataArray* imag = (this->ImaginaryArrayName && *this->ImaginaryArrayName)
    ? grid->GetCellData()->GetArray(this->ImaginaryArrayName)
    : nullptr;
  if (imag)
  {
    sk << ' ' << imag->GetMTime();
  }
  if (sk.str() == F.StateKey)
  {
    return true;
  }
  gum::Index culled = 0;
  std::vector<std::uint8_t> visible;
  gum::Status st =
    gum::ComputeTransparentCells(F.Geometry, F.Tables.GetFunction(), {}, true, visible, &culled);
  if (!st.HasResult())
  {
    vtkErrorMacro("cell culling failed: " << st.message);
    return false;
  }
  this->LastCulledCells = vtkIdType(culled);
  if (!this->SkipTransparentCells)
  {
    // integrate the transparent cells too: only the cells that cannot be drawn stay 0
    for (std::size_t c = 0; c < visible.size(); ++c)
    {
      visible[c] = F.Geometry.valid[c] ? 1 : 0;
    }
  }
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
  os << indent << "SkipTransparentCells: " << this->SkipTransparentCells << "\n";
  os << indent << "Renderer: " << this->RendererString << "\n";
}
