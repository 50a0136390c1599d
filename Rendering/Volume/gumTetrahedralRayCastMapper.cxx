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
#include <array>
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
/// The faces rays enter through, as triangles (face 4 t + i): the boundary (and non-manifold)
/// faces of the mesh, or with `state` those of the cells with a nonzero state byte whose
/// neighbour is outside or has state 0 (the boundary of the region walked when transparent
/// cells are jumped over).
void BuildBoundary(const gum::TetMesh& mesh, const gumRayCastFrame& F,
  const std::vector<std::uint8_t>* state, std::vector<gumRayCastBoundaryVertex>& out)
{
  out.clear();
  const gum::Index n = mesh.NumberOfCells();
  for (gum::Index t = 0; t < n; ++t)
  {
    if (state && (*state)[std::size_t(t)] == 0)
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      const std::int32_t a = F.Neighbors[std::size_t(4 * t + i)];
      if (a >= 0 && !(state && (*state)[std::size_t(a >> 2)] == 0))
      {
        continue;
      }
      gumRayCastBoundaryVertex v[3];
      bool finite = true;
      for (int j = 0; j < 3; ++j)
      {
        const glm::dvec3 p = mesh.Point(mesh.FacePoint(t, i, j)) - F.Geometry.origin;
        v[j] = { float(p.x), float(p.y), float(p.z), std::int32_t(4 * t + i) };
        finite = finite && std::isfinite(v[j].x) && std::isfinite(v[j].y) && std::isfinite(v[j].z);
      }
      if (finite)
      {
        out.insert(out.end(), v, v + 3);
      }
    }
  }
}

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
  BuildBoundary(mesh, F, nullptr, F.Boundary);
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

void gumTetrahedralRayCastMapper::SetNumberOfIsoValues(int n)
{
  if (this->Frame->SetNumberOfIsoValues(n))
  {
    this->Modified();
  }
}

int gumTetrahedralRayCastMapper::GetNumberOfIsoValues()
{
  return int(this->Frame->IsoValues.size());
}

void gumTetrahedralRayCastMapper::SetIsoValue(int i, double value)
{
  if (this->Frame->SetIsoValue(i, value))
  {
    this->Modified();
  }
}

double gumTetrahedralRayCastMapper::GetIsoValue(int i)
{
  return this->Frame->GetIsoValue(i);
}

void gumTetrahedralRayCastMapper::SetIsoColor(int i, double r, double g, double b)
{
  if (this->Frame->SetIsoColor(this, "SetIsoColor", i, r, g, b, false))
  {
    this->Modified();
  }
}

void gumTetrahedralRayCastMapper::SetIsoBackColor(int i, double r, double g, double b)
{
  if (this->Frame->SetIsoColor(this, "SetIsoBackColor", i, r, g, b, true))
  {
    this->Modified();
  }
}

void gumTetrahedralRayCastMapper::SetIsoOpacity(int i, double opacity)
{
  if (this->Frame->SetIsoOpacity(this, i, opacity))
  {
    this->Modified();
  }
}

void gumTetrahedralRayCastMapper::Render(vtkRenderer*, vtkVolume*)
{
  vtkErrorMacro("gumTetrahedralRayCastMapper has no device implementation here: link or "
                "import gum::RenderingVolumeOpenGL2 (the gum Python package does)");
}

void gumTetrahedralRayCastMapper::ReleaseGraphicsResources(vtkWindow*) {}

//------------------------------------------------------------------------------------------------
bool gumTetrahedralRayCastMapper::PrepareData(vtkUnstructuredGrid* input, vtkDataArray* scalars)
{
  gumRayCastFrame& F = *this->Frame;
  if (!F.CheckUnstructuredData(this, input, scalars))
  {
    return false;
  }
  if (input->GetNumberOfCells() >= (vtkIdType(1) << 29))
  {
    vtkErrorMacro("the mesh has " << input->GetNumberOfCells()
                                  << " cells; the ray caster supports fewer than 2^29");
    return false;
  }
  if (F.IsBuiltInput(input, scalars))
  {
    return F.LastInputError.empty(); // built already: nothing to do, no progress
  }
  F.ReportsProgress = false;
  // the frame's data stages (per-cell data, adjacency, layout) onto [0, 1]
  const bool ok = this->PrepareGeometry(input, scalars, 1.0 / PROGRESS_LAYOUT);
  F.EndProgress(this);
  F.PreparedAhead = ok;
  return ok;
}

//------------------------------------------------------------------------------------------------
bool gumTetrahedralRayCastMapper::PrepareFrame(vtkRenderer* ren, vtkVolume* vol)
{
  gumRayCastFrame& F = *this->Frame;
  this->LastRays = 0;
  this->LastSteps = this->LastSkippedSteps = 0.0;
  this->LastPeels = 0;
  this->LastTruncatedRays = this->LastTerminatedRays = this->LastStuckWalks = 0;
  this->LastPausedRays = 0;
  F.ReportsProgress = false;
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
    F.EndProgress(this);
    return false;
  }
  double eye[3], focal[3];
  std::string error;
  if (!F.UpdateCamera(
        ren->GetActiveCamera(), vol->GetMatrix(), &F.Geometry.origin[0], eye, focal, error))
  {
    vtkErrorMacro(<< error);
    F.EndProgress(this);
    return false;
  }
  this->LocateEye();
  this->CutNearPlane(ren);
  if (this->PrepareTables(vol->GetProperty()) && this->PrepareState(grid) &&
    this->PrepareGradients(vol->GetProperty(), scalars))
  {
    F.ReportProgress(this, PROGRESS_TABLES);
    return true; // the device implementation reports the upload and ends the progress
  }
  F.EndProgress(this);
  return false;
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

/// Where no ray starts at the eye: the near plane's cut through the mesh, as triangles of the
/// cells it cuts (gumRayCastFrame::NearCut), recomputed when the plane (camera, clipping range,
/// volume matrix) or the mesh changed. The plane is the one the rays start on (window depth 0
/// of the same projection, so the shaders' near points lie on it). Each cut edge's point is
/// computed from its lower point id, so neighbouring cells' polygons share their vertices bit
/// for bit and rasterise without gaps or overlaps.
void gumTetrahedralRayCastMapper::CutNearPlane(vtkRenderer* ren)
{
  gumRayCastFrame& F = *this->Frame;
  // the near plane in shifted data coordinates: clip z + w = 0, i.e. (row 2 + row 3) of the
  // composite projection, through the volume's matrix and the shift
  vtkMatrix4x4* wc = ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    ren->GetTiledAspectRatio(), -1.0, 1.0);
  double pw[4], pd[4] = { 0.0, 0.0, 0.0, 0.0 };
  for (int k = 0; k < 4; ++k)
  {
    pw[k] = wc->GetElement(2, k) + wc->GetElement(3, k);
  }
  for (int k = 0; k < 4; ++k)
  {
    for (int r = 0; r < 4; ++r)
    {
      pd[k] += pw[r] * F.ModelToWorld[4 * r + k];
    }
  }
  const glm::dvec3& o = F.Geometry.origin;
  pd[3] += pd[0] * o.x + pd[1] * o.y + pd[2] * o.z;
  const double norm = std::sqrt(pd[0] * pd[0] + pd[1] * pd[1] + pd[2] * pd[2]);
  std::vector<double> key;
  if (F.StartCell < 0 && norm > 0.0 && std::isfinite(norm))
  {
    key = { pd[0] / norm, pd[1] / norm, pd[2] / norm, pd[3] / norm, double(F.GeometryVersion) };
  }
  if (key == F.NearCutKey)
  {
    return;
  }
  F.NearCutKey = key;
  const bool hadCut = !F.NearCut.empty();
  F.NearCut.clear();
  this->LastNearPlaneCells = 0;
  const gum::TetMesh& mesh = F.Adapter.Mesh();
  const gum::Index np = mesh.NumberOfPoints();
  bool below = false, above = false; // a quick test on the bounding box first
  if (!key.empty())
  {
    const double* b = F.Input->GetBounds();
    for (int c = 0; c < 8; ++c)
    {
      const glm::dvec3 x(b[c & 1] - o.x, b[2 + ((c >> 1) & 1)] - o.y, b[4 + ((c >> 2) & 1)] - o.z);
      const double f = key[0] * x.x + key[1] * x.y + key[2] * x.z + key[3];
      below = below || f < 0.0;
      above = above || f >= 0.0;
    }
  }
  if (!(below && above))
  {
    if (hadCut)
    {
      ++F.NearCutVersion;
    }
    return;
  }
  // the plane's value at every point (> 0: beyond the near plane, visible)
  std::vector<double> f(static_cast<std::size_t>(np));
  gum::ParallelFor(std::int64_t(np), [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t p = b; p < e; ++p)
    {
      const glm::dvec3 x = mesh.Point(p) - o;
      f[std::size_t(p)] = key[0] * x.x + key[1] * x.y + key[2] * x.z + key[3];
    }
  });
  const gum::Index n = mesh.NumberOfCells();
  // per cell: the triangles of its cut (0, 1 or 2), then their vertices
  std::vector<std::uint8_t> count(std::size_t(n), 0);
  gum::ParallelFor(std::int64_t(n), [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t t = b; t < e; ++t)
    {
      const float* pl = F.Planes.data() + 16 * t;
      if (pl[0] == 0.0f && pl[1] == 0.0f && pl[2] == 0.0f)
      {
        continue; // a cell without planes (non-finite points) starts no walk
      }
      const std::array<gum::Index, 4> v = mesh.Tets()[t];
      int negative = 0;
      for (int k = 0; k < 4; ++k)
      {
        negative += f[std::size_t(v[k])] < 0.0 ? 1 : 0;
      }
      count[std::size_t(t)] = std::uint8_t(negative == 2 ? 2 : (negative == 1 || negative == 3));
    }
  });
  std::vector<std::size_t> first(std::size_t(n) + 1, 0);
  for (gum::Index t = 0; t < n; ++t)
  {
    first[std::size_t(t) + 1] = first[std::size_t(t)] + count[std::size_t(t)];
    this->LastNearPlaneCells += count[std::size_t(t)] > 0 ? 1 : 0;
  }
  F.NearCut.resize(3 * first[std::size_t(n)]);
  gum::ParallelFor(std::int64_t(n), [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t t = b; t < e; ++t)
    {
      if (count[std::size_t(t)] == 0)
      {
        continue;
      }
      const std::array<gum::Index, 4> v = mesh.Tets()[t];
      int neg[4], pos[4], nn = 0, npos = 0;
      for (int k = 0; k < 4; ++k)
      {
        if (f[std::size_t(v[k])] < 0.0)
        {
          neg[nn++] = k;
        }
        else
        {
          pos[npos++] = k;
        }
      }
      // the point where edge (a, b) crosses the plane, from its lower point id
      const auto cut = [&](int a, int bb) {
        gum::Index p = v[a], q = v[bb];
        if (p > q)
        {
          std::swap(p, q);
        }
        const double fp = f[std::size_t(p)], fq = f[std::size_t(q)];
        const glm::dvec3 x = mesh.Point(p) - o, y = mesh.Point(q) - o;
        const glm::dvec3 c = x + (fp / (fp - fq)) * (y - x);
        return gumRayCastBoundaryVertex{ float(c.x), float(c.y), float(c.z),
          std::int32_t(-(t + 1)) };
      };
      gumRayCastBoundaryVertex* out = F.NearCut.data() + 3 * first[std::size_t(t)];
      if (nn == 1 || nn == 3)
      {
        const int apex = nn == 1 ? neg[0] : pos[0];
        const int* rest = nn == 1 ? pos : neg;
        for (int k = 0; k < 3; ++k)
        {
          out[k] = cut(apex, rest[k]);
        }
      }
      else
      {
        // two on each side: the quad (a c, a d, b d, b c) as two triangles
        const gumRayCastBoundaryVertex ac = cut(neg[0], pos[0]), ad = cut(neg[0], pos[1]),
                                       bd = cut(neg[1], pos[1]), bc = cut(neg[1], pos[0]);
        out[0] = ac;
        out[1] = ad;
        out[2] = bd;
        out[3] = ac;
        out[4] = bd;
        out[5] = bc;
      }
    }
  });
  ++F.NearCutVersion;
}

/// The per-cell layout and the boundary faces, rebuilt when the input or its scalars changed.
bool gumTetrahedralRayCastMapper::PrepareGeometry(
  vtkUnstructuredGrid* grid, vtkDataArray* scalars, double progressScale)
{
  gumRayCastFrame& F = *this->Frame;
  if (F.InputChanged(this, grid, scalars))
  {
    F.Planes.clear();
    F.Neighbors.clear();
    F.Functions.clear();
    F.Boundary.clear();
    F.StateKey.clear();
    // rays walk from a cell into its neighbour across coincident faces of cells that share no
    // points (BuildGeometry matches faces by position), as in the merged twin
    if (F.BuildGeometry(this, grid, scalars, F.Geometry, progressScale * PROGRESS_GEOMETRY))
    {
      gumFrameProgress adjacency(
        this, progressScale * PROGRESS_GEOMETRY, progressScale * PROGRESS_ADJACENCY);
      const gum::Status as = F.Adapter.Mesh().HasAdjacency()
        ? gum::Status()
        : F.Adapter.Mesh().BuildAdjacency(&adjacency);
      if (!as.HasResult())
      {
        F.LastInputError = as.message;
        F.Geometry = gum::ProjectedTetrahedraGeometry();
      }
      else
      {
        F.ReportProgress(this, progressScale * PROGRESS_ADJACENCY);
        BuildLayout(F.Adapter.Mesh(), F);
        F.ReportProgress(this, progressScale * PROGRESS_LAYOUT);
      }
    }
  }
  else if (progressScale == 1.0)
  {
    F.BeginFrameAfterPrepare(this); // a frame on data PrepareData built
  }
  return F.CheckGeometry(this, F.Geometry);
}

int gumTetrahedralRayCastMapper::GetNumberOfDataBuilds()
{
  return this->Frame->DataBuilds;
}

/// The transfer function (EXACT) or its 3D table (TABLE), through the shared cache.
bool gumTetrahedralRayCastMapper::PrepareTables(vtkVolumeProperty* property)
{
  gumRayCastFrame& F = *this->Frame;
  double range[2];
  F.TableScalarRange(this, F.Geometry, range);
  const bool exact = this->IntegrationMode == EXACT;
  const bool hasIso = !F.IsoValues.empty();
  F.HasVolume = !(hasIso && this->IsoSurfacesOnly);
  gumTransferFunctionTableCache::Key key;
  key.scalarRange[0] = range[0];
  key.scalarRange[1] = range[1];
  key.mode = this->IntegrationMode;
  key.conversion.mapping = gumTransferFunctionAdapter::FromInt(this->OpacityMapping);
  key.volumeTable = !exact && F.HasVolume; // EXACT needs the function only
  // the isosurfaces' colours are resolved by the cache (no isosurface table: the crossings are
  // found per segment)
  key.isosurfaces = F.IsoValues;
  key.method = gum::PreIntegrationMethod::Exact3D;
  key.scalarResolution = this->TableSize;
  key.lengthResolution = this->LengthTableSize;
  key.length = std::max(F.Geometry.maximumEdgeLength * F.LengthScale, 1e-30);
  gumFrameProgress progress(this, PROGRESS_LAYOUT, PROGRESS_TABLES);
  const gumTransferFunctionTableCache::Result r =
    F.Tables.Update(property, key, F.ReportsProgress ? &progress : nullptr);
  if (F.NewPropertyWarning(property, r.warning))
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
    std::vector<gum::Isosurface> isos = F.Tables.GetIsosurfaces();
    std::sort(isos.begin(), isos.end(),
      [](const gum::Isosurface& a, const gum::Isosurface& b) { return a.value < b.value; });
    F.IsoTexels = gumVolumeRenderFrame::PackIsosurfaces(isos);
  }
  F.Exact = exact;
  F.VolumeIs2D = false;
  F.TableRange[0] = range[0];
  F.TableRange[1] = range[1];
  F.TableLength = key.length;
  return true;
}

/// SMOOTH isosurfaces: the per-cell affine gradient fields (once per data change) and the
/// lighting of the volume property.
bool gumTetrahedralRayCastMapper::PrepareGradients(
  vtkVolumeProperty* property, vtkDataArray* scalars)
{
  gumRayCastFrame& F = *this->Frame;
  F.LitIsos = this->IsoSurfaceShading == SMOOTH && !F.IsoTexels.empty();
  if (!F.LitIsos)
  {
    return true;
  }
  if (!F.UpdateGradientField(this, scalars, F.Geometry))
  {
    return false;
  }
  F.SetLighting(property);
  return true;
}

/// The state bytes: 1 integrate, 0 only walk through (transparent scalar range, imaginary).
bool gumTetrahedralRayCastMapper::PrepareState(vtkUnstructuredGrid* grid)
{
  gumRayCastFrame& F = *this->Frame;
  std::ostringstream sk;
  sk << F.GeometryVersion << ' ' << F.Tables.GetVersion() << ' ' << this->SkipTransparentCells
     << ' ' << F.HasVolume << ' ' << (this->ImaginaryArrayName ? this->ImaginaryArrayName : "");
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
  // bit 2: the cell's scalar range [min, max] holds an isovalue (its crossings are found per
  // segment); isosurfaces only: no volume bit
  this->LastIsoCells = 0;
  const std::vector<float>& iso = F.IsoTexels;
  for (std::size_t c = 0; c < visible.size(); ++c)
  {
    std::uint8_t bits = F.HasVolume ? visible[c] : std::uint8_t(0);
    if (!iso.empty() && F.Geometry.valid[c])
    {
      const float lo = F.Geometry.functions[8 * c + 4], hi = F.Geometry.functions[8 * c + 5];
      // the isovalues are ascending: the first one >= lo, then whether it is <= hi
      std::size_t a = 0, b = iso.size() / 12;
      while (a < b)
      {
        const std::size_t m = (a + b) / 2;
        a = iso[12 * m] < lo ? m + 1 : a;
        b = iso[12 * m] < lo ? b : m;
      }
      if (a < iso.size() / 12 && iso[12 * a] <= hi)
      {
        bits = std::uint8_t(bits | 2);
        ++this->LastIsoCells;
      }
    }
    visible[c] = bits;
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
  // jumping over the cells not integrated: the entries are the faces of the region walked
  F.Jump = this->JumpTransparentCells;
  if (F.Jump && F.JumpBoundaryState != F.StateVersion)
  {
    BuildBoundary(F.Adapter.Mesh(), F, &F.State, F.JumpBoundary);
    F.JumpBoundaryState = F.StateVersion;
    ++F.JumpBoundaryVersion;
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
  os << indent << "SkipTransparentCells: " << this->SkipTransparentCells << "\n";
  os << indent << "JumpTransparentCells: " << this->JumpTransparentCells << "\n";
  os << indent << "NumberOfIsoValues: " << this->GetNumberOfIsoValues() << "\n";
  os << indent << "IsoSurfacesOnly: " << this->IsoSurfacesOnly << "\n";
  os << indent << "IsoSurfaceShading: " << (this->IsoSurfaceShading == SMOOTH ? "Smooth" : "Flat")
     << "\n";
  os << indent << "InteractiveStepsPerRay: " << this->InteractiveStepsPerRay << "\n";
  os << indent << "Renderer: " << this->RendererString << "\n";
}
