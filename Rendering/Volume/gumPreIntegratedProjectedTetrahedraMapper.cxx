// SPDX-License-Identifier: BSD-3-Clause
#include "gumPreIntegratedProjectedTetrahedraMapper.h"

#include "gumProjectedTetrahedraFrame.h"
#include "gumTransferFunctionAdapter.h"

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
#include <type_traits>

vtkObjectFactoryNewMacro(gumPreIntegratedProjectedTetrahedraMapper);

//------------------------------------------------------------------------------------------------
gumPreIntegratedProjectedTetrahedraMapper::gumPreIntegratedProjectedTetrahedraMapper()
  : Frame(new gumProjectedTetrahedraFrame)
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
  if (this->Frame->SetNumberOfIsoValues(n))
  {
    this->Modified();
  }
}

int gumPreIntegratedProjectedTetrahedraMapper::GetNumberOfIsoValues()
{
  return int(this->Frame->IsoValues.size());
}

void gumPreIntegratedProjectedTetrahedraMapper::SetIsoValue(int i, double value)
{
  if (this->Frame->SetIsoValue(i, value))
  {
    this->Modified();
  }
}

double gumPreIntegratedProjectedTetrahedraMapper::GetIsoValue(int i)
{
  return this->Frame->GetIsoValue(i);
}

void gumPreIntegratedProjectedTetrahedraMapper::SetIsoColor(int i, double r, double g, double b)
{
  if (this->Frame->SetIsoColor(this, "SetIsoColor", i, r, g, b, false))
  {
    this->Modified();
  }
}

void gumPreIntegratedProjectedTetrahedraMapper::SetIsoBackColor(int i, double r, double g, double b)
{
  if (this->Frame->SetIsoColor(this, "SetIsoBackColor", i, r, g, b, true))
  {
    this->Modified();
  }
}

void gumPreIntegratedProjectedTetrahedraMapper::SetIsoOpacity(int i, double opacity)
{
  if (this->Frame->SetIsoOpacity(this, i, opacity))
  {
    this->Modified();
  }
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
  gumProjectedTetrahedraFrame& F = *this->Frame;
  this->LastDrawnCells = 0;
  this->LastClusters = 0;
  this->LastSortTime = 0.0;
  F.ReportsProgress = false;
  vtkUnstructuredGrid* grid = nullptr;
  vtkDataArray* scalars = nullptr;
  if (!this->CheckInput(ren, vol, grid, scalars))
  {
    return false;
  }
  const bool ready = this->PrepareGeometry(grid, scalars);
  if (!ready)
  {
    F.EndProgress(this);
    return false;
  }
  // the camera in the data's coordinates
  double eye[3], focal[3];
  std::string error;
  if (!F.UpdateCamera(
        ren->GetActiveCamera(), vol->GetMatrix(), &F.Geometry.origin[0], eye, focal, error))
  {
    vtkErrorMacro(<< error);
    F.EndProgress(this); // a frame that rebuilt the data ends its progress at 1 here too
    return false;
  }
  vtkVolumeProperty* property = vol->GetProperty();
  if (this->PrepareTables(property) && this->PrepareIsosurfaces(property, scalars) &&
    this->PrepareCull(grid) && this->PrepareSort(eye, focal))
  {
    F.ReportProgress(this, PROGRESS_SORTED);
    return true; // the device implementation reports the upload and ends the progress
  }
  F.EndProgress(this);
  return false;
}

//------------------------------------------------------------------------------------------------
bool gumPreIntegratedProjectedTetrahedraMapper::CheckInput(
  vtkRenderer* ren, vtkVolume* vol, vtkUnstructuredGrid*& grid, vtkDataArray*& scalars)
{
  return this->Frame->CheckUnstructuredInput(this, ren, vol, grid, scalars);
}

//------------------------------------------------------------------------------------------------
bool gumPreIntegratedProjectedTetrahedraMapper::PrepareGeometry(
  vtkUnstructuredGrid* grid, vtkDataArray* scalars, double geometryEnd)
{
  gumProjectedTetrahedraFrame& F = *this->Frame;
  if (F.InputChanged(this, grid, scalars))
  {
    F.HostGeometryReleased = false;
    F.FlagsKey.clear();
    F.Geometry = gum::ProjectedTetrahedraGeometry();
    if (F.SetMesh(grid))
    {
      // the sort's phase I (face adjacency by position, orientations, components) before the
      // per-cell data: its transient tables (the faces paired by position) are gone before the
      // per-cell host data exist, so the first frame never holds both (10 M tets: peak 296 ->
      // 245 B/tet above the mesh with the upload's early frees; projected-tetrahedra.md,
      // "The first frame's peak"). A phase I that fails here fails again in the sort, which
      // reports it.
      F.Sorter.SetMesh(&F.Adapter.Mesh(), F.GeometryVersion);
      const double adjacencyEnd = 0.5 * geometryEnd;
      gumFrameProgress adjacency(this, 0.0, adjacencyEnd);
      F.Sorter.Prepare(&adjacency);
      if (F.BuildCellData(this, scalars, F.Geometry, adjacencyEnd, geometryEnd))
      {
        double thick = 0.0;
        gum::Status tt = gum::AverageCellThickness(F.Adapter.Mesh(), thick);
        F.AverageThickness =
          (tt.HasResult() && thick > 0.0) ? thick : 0.5 * F.Geometry.maximumEdgeLength;
      }
    }
  }
  else if (geometryEnd == PROGRESS_GEOMETRY)
  {
    F.BeginFrameAfterPrepare(this); // a frame on data PrepareData built
  }
  return F.CheckGeometry(this, F.Geometry);
}

int gumPreIntegratedProjectedTetrahedraMapper::GetNumberOfDataBuilds()
{
  return this->Frame->DataBuilds;
}

//------------------------------------------------------------------------------------------------
bool gumPreIntegratedProjectedTetrahedraMapper::PrepareData(
  vtkUnstructuredGrid* input, vtkDataArray* scalars)
{
  gumProjectedTetrahedraFrame& F = *this->Frame;
  if (!F.CheckUnstructuredData(this, input, scalars))
  {
    return false;
  }
  if (F.IsBuiltInput(input, scalars))
  {
    // built already (here or by a frame): nothing to do, no progress
    return F.LastInputError.empty();
  }
  F.ReportsProgress = false;
  // the mesh model, the sort's phase I (face adjacency by position, orientations, components)
  // and the per-cell data
  bool ok = this->PrepareGeometry(input, scalars, 1.0);
  if (ok)
  {
    const gum::Status st = F.Sorter.Prepare(); // done: its status (an error is reported here)
    if (!st.HasResult())
    {
      vtkErrorMacro("visibility sort: " << st.message);
      ok = false;
    }
  }
  F.EndProgress(this);
  F.PreparedAhead = ok;
  return ok;
}

//------------------------------------------------------------------------------------------------
bool gumPreIntegratedProjectedTetrahedraMapper::PrepareIsosurfaces(
  vtkVolumeProperty* property, vtkDataArray* scalars)
{
  gumProjectedTetrahedraFrame& F = *this->Frame;
  auto once = [&F](const std::string& m) { return F.FirstTime(m); };
  F.PerFragmentIsos = false;
  F.LightIsos = false;
  const bool smooth = this->IsoSurfaceShading == SMOOTH;
  if (this->IsoSurfaceShading != TABLE && !F.Tables.GetIsosurfaces().empty())
  {
    if (this->Mode == THESIS_PT)
    {
      if (smooth && once("smooth-thesis"))
      {
        vtkWarningMacro("smooth isosurface shading needs the EXACT or FAST_2D mode: the "
                        "THESIS_PT mode draws the isosurfaces flat");
      }
    }
    else if (F.Tables.GetIsosurfaces().size() > 16)
    {
      if (smooth && once("smooth-many"))
      {
        vtkWarningMacro("smooth isosurface shading supports up to 16 isovalues, not "
          << F.Tables.GetIsosurfaces().size() << ": drawn flat");
      }
    }
    else
    {
      if (smooth && !F.UpdateGradientField(this, scalars, F.Geometry))
      {
        return false;
      }
      F.SortedIsos = F.Tables.GetIsosurfaces();
      std::sort(F.SortedIsos.begin(), F.SortedIsos.end(),
        [](const gum::Isosurface& a, const gum::Isosurface& b) { return a.value < b.value; });
      F.SetLighting(property);
      F.PerFragmentIsos = true;
      F.LightIsos = smooth;
    }
  }
  return true;
}

//------------------------------------------------------------------------------------------------
bool gumPreIntegratedProjectedTetrahedraMapper::PrepareCull(vtkUnstructuredGrid* grid)
{
  gumProjectedTetrahedraFrame& F = *this->Frame;
  std::ostringstream fk;
  fk << F.GeometryVersion << ' ' << F.Tables.GetVersion() << ' '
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
    for (const gumTransferFunctionTableCache::Isosurface& iso : F.IsoValues)
    {
      isovalues.push_back(iso.value);
    }
    gum::Index culled = 0;
    std::vector<std::uint8_t> visible;
    gum::Status st = gum::ComputeTransparentCells(
      F.Geometry, F.Tables.GetFunction(), isovalues, F.HasVolume, visible, &culled);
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
  return true;
}

//------------------------------------------------------------------------------------------------
bool gumPreIntegratedProjectedTetrahedraMapper::PrepareSort(
  const double eye[3], const double focal[3])
{
  gumProjectedTetrahedraFrame& F = *this->Frame;
  auto once = [&F](const std::string& m) { return F.FirstTime(m); };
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
  gumFrameProgress progress(this, PROGRESS_TABLES, PROGRESS_SORTED);
  gum::Status st = F.Sorter.Sort(gc, F.ReportsProgress ? &progress : nullptr);
  if (!st.HasResult())
  {
    vtkErrorMacro("visibility sort failed: " << st.message);
    return false;
  }
  const gum::VisibilitySortResult& res = F.Sorter.Result();
  if (!res.statistics.reused)
  {
    // warn only where the picture may be wrong: cycles are composited (Eq. 4.1), edge-on faces
    // and components ordered by occlusion constraints are exact (statistics, Debug)
    const gum::Status picture = F.Sorter.PictureWarnings(true);
    if (picture.code == gum::Status::Code::Warning && once("sort:" + picture.message))
    {
      vtkWarningMacro("visibility sort: " << picture.message);
    }
    else if (st.code == gum::Status::Code::Warning)
    {
      vtkDebugMacro("visibility sort: " << st.message);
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

//------------------------------------------------------------------------------------------------
bool gumPreIntegratedProjectedTetrahedraMapper::PrepareTables(vtkVolumeProperty* property)
{
  gumProjectedTetrahedraFrame& F = *this->Frame;
  double range[2];
  F.TableScalarRange(this, F.Geometry, range);
  const bool hasIso = !F.IsoValues.empty();
  const double maxLength = std::max(F.Geometry.maximumEdgeLength * F.LengthScale, 1e-30);
  const double lbar = std::max(F.AverageThickness * F.LengthScale, 1e-30);
  // everything but the transfer function itself: while the key stays the same, an edit of the
  // transfer function is applied to the tables by a local update (thesis §2.5.2)
  gumTransferFunctionTableCache::Key key;
  key.scalarRange[0] = range[0];
  key.scalarRange[1] = range[1];
  key.mode = this->Mode;
  key.conversion.mapping = gumTransferFunctionAdapter::FromInt(this->OpacityMapping);
  key.scalarResolution = this->TableSize;
  // EXACT (and FAST_2D with isovalues, whose exact mix has no 2D form, thesis §3.1.2)
  // integrates the volume across the control points and isovalues per fragment: no volume table
  F.HasVolume = !(hasIso && this->IsoSurfacesOnly);
  F.ExactVolume = F.HasVolume && (this->Mode == EXACT || (this->Mode == FAST_2D && hasIso));
  key.volumeTable = F.HasVolume && !F.ExactVolume;
  key.isosurfaceTable = hasIso;
  key.isosurfaces = F.IsoValues;
  if (F.ExactVolume)
  {
    key.method = gum::PreIntegrationMethod::Exact3D; // not built; fixed so the key stays
    key.lengthResolution = 1;
    key.length = 1.0;
  }
  else if (hasIso)
  {
    // the exact mix of volume and isosurfaces (thesis §3.1.2) has no 2D form
    key.method = gum::PreIntegrationMethod::IsoStoppedVolume;
    key.lengthResolution = this->LengthTableSize;
    key.length = maxLength;
  }
  else if (this->Mode == FAST_2D)
  {
    key.method = gum::PreIntegrationMethod::LinearLength2D;
    key.lengthResolution = 1;
    key.length = lbar;
  }
  else
  {
    key.method = gum::PreIntegrationMethod::Exact3D;
    key.lengthResolution = this->LengthTableSize;
    key.length = maxLength;
  }
  if (!hasIso && this->Mode != EXACT && this->AdaptTableAxes)
  {
    // nodes where the transfer function changes, lengths even in optical depth, the error
    // estimated at each build (gum::PreIntegrationTable: ScalarAxis, LengthAxis)
    key.scalarAxis = gum::ScalarAxis::TransferFunction;
    key.lengthAxis = gum::LengthAxis::OpticalDepth;
    key.errorSamples = 4096;
    key.errorLength = maxLength;
  }
  F.VolumeIs2D = key.volumeTable && key.method == gum::PreIntegrationMethod::LinearLength2D;
  key.maximumTableWork = MAXIMUM_TABLE_WORK; // 3D tables only (lengthResolution > 1)

  gumFrameProgress progress(this, PROGRESS_GEOMETRY, PROGRESS_TABLES);
  const gumTransferFunctionTableCache::Result r =
    F.Tables.Update(property, key, F.ReportsProgress ? &progress : nullptr);
  F.ReportProgress(this, PROGRESS_TABLES);
  if (r.propertyChecked)
  {
    this->LastNumberOfControlPoints = r.ok ? int(F.Tables.GetFunction().Breakpoints().size()) : 0;
    this->LastNumberOfAddedControlPoints = r.ok ? r.report.AddedPoints() : 0;
  }
  if (F.NewPropertyWarning(property, r.warning))
  {
    vtkWarningMacro(<< r.warning);
  }
  switch (r.stage)
  {
    case gumTransferFunctionTableCache::Stage::None:
      break;
    case gumTransferFunctionTableCache::Stage::Conversion:
      vtkErrorMacro("cannot use the volume property: " << r.error);
      return false;
    case gumTransferFunctionTableCache::Stage::Update:
      vtkErrorMacro("cannot update the pre-integration table: " << r.error);
      return false;
    case gumTransferFunctionTableCache::Stage::VolumeTable:
      vtkErrorMacro("cannot build the pre-integration table: " << r.error);
      return false;
    case gumTransferFunctionTableCache::Stage::IsosurfaceTable:
      vtkErrorMacro("cannot build the isosurface table: " << r.error);
      return false;
  }
  if (F.ExactVolume && F.Tables.GetFunction().Breakpoints().size() > MAXIMUM_CONTROL_POINTS)
  {
    vtkErrorMacro("EXACT integrates across at most "
      << int(MAXIMUM_CONTROL_POINTS) << " control points; the transfer function has "
      << F.Tables.GetFunction().Breakpoints().size()
      << ": nothing is drawn (use fewer points, or the THESIS_PT or FAST_2D mode)");
    return false;
  }
  if (r.change != gumTransferFunctionTableCache::Change::None)
  {
    const gum::TableErrorEstimate& e = F.Tables.GetVolumeTable().GetErrorEstimate();
    this->LastTableMaximumError = e.samples > 0 ? 255.0 * e.maximum : -1.0;
    this->LastTableRMSError = e.samples > 0 ? 255.0 * e.rms : -1.0;
  }
  if (r.change == gumTransferFunctionTableCache::Change::Updated)
  {
    this->LastTableUpdateFraction = r.updatedFraction;
    ++this->NumberOfTableUpdates;
    F.TableUpdateIsLocal = r.volumeOnly;
    F.UpdatedLow = r.updatedLow;
    F.UpdatedHigh = r.updatedHigh;
  }
  else if (r.change == gumTransferFunctionTableCache::Change::Rebuilt)
  {
    this->TableRange[0] = range[0];
    this->TableRange[1] = range[1];
    this->TableLength = key.length;
    ++this->NumberOfTableBuilds;
    this->LastTableUpdateFraction = 1.0;
    F.TableUpdateIsLocal = false;
  }
  return true;
}

//------------------------------------------------------------------------------------------------
void gumPreIntegratedProjectedTetrahedraMapper::ReleaseHostGeometry()
{
  gumProjectedTetrahedraFrame& F = *this->Frame;
  std::vector<float>().swap(F.Geometry.points);
  std::vector<std::int32_t>().swap(F.Geometry.triangles);
  std::vector<float>().swap(F.Geometry.planes);
  F.HostGeometryReleased = true;
}

bool gumPreIntegratedProjectedTetrahedraMapper::RestoreHostGeometry()
{
  gumProjectedTetrahedraFrame& F = *this->Frame;
  if (!F.HostGeometryReleased)
  {
    return true;
  }
  // the same mesh model and scalars as the first build (PrepareGeometry), hence the same data
  gum::ProjectedTetrahedraGeometry rebuilt;
  gum::Status st =
    gum::BuildProjectedTetrahedraGeometry(F.Adapter.Mesh(), F.Adapter.Scalars(F.Scalars), rebuilt);
  if (!st.HasResult())
  {
    vtkErrorMacro(<< "cannot rebuild the per-cell data: " << st.message);
    return false;
  }
  F.Geometry = std::move(rebuilt);
  F.HostGeometryReleased = false;
  return true;
}

//------------------------------------------------------------------------------------------------
vtkIdType gumPreIntegratedProjectedTetrahedraMapper::GetMemoryInBytes(int category)
{
  const gumProjectedTetrahedraFrame& F = *this->Frame;
  const auto bytes = [](const auto& v) {
    return vtkIdType(v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type));
  };
  switch (category)
  {
    case MEMORY_MESH_MODEL:
      return vtkIdType(F.Adapter.MemoryInBytes());
    case MEMORY_CELL_DATA:
      return bytes(F.Geometry.points) + bytes(F.Geometry.triangles) + bytes(F.Geometry.planes) +
        bytes(F.Geometry.functions) + bytes(F.Geometry.valid) + bytes(F.GradientField);
    case MEMORY_SORT:
      return vtkIdType(F.Sorter.MemoryInBytes()) + bytes(F.Order) + bytes(F.Clusters) +
        bytes(F.Visible) + bytes(F.Imaginary);
    case MEMORY_TABLES:
      return vtkIdType(
        F.Tables.GetVolumeTable().MemoryInBytes() + F.Tables.GetIsosurfaceTable().MemoryInBytes());
    case MEMORY_DEVICE_HOST_COPIES:
    case MEMORY_GPU_CELL_DATA:
    case MEMORY_GPU_TABLES:
    case MEMORY_GPU_IMAGES:
      return this->DeviceMemory[category - MEMORY_DEVICE_HOST_COPIES];
    default:
      return 0;
  }
}

const char* gumPreIntegratedProjectedTetrahedraMapper::GetMemoryCategoryName(int category)
{
  static const char* const names[NUMBER_OF_MEMORY_CATEGORIES] = { "mesh model", "cell data", "sort",
    "tables", "device host copies", "GPU cell data", "GPU tables", "GPU images" };
  return (category >= 0 && category < NUMBER_OF_MEMORY_CATEGORIES) ? names[category] : "";
}

vtkIdType gumPreIntegratedProjectedTetrahedraMapper::GetHostMemoryInBytes()
{
  vtkIdType sum = 0;
  for (int c = MEMORY_MESH_MODEL; c <= MEMORY_DEVICE_HOST_COPIES; ++c)
  {
    sum += this->GetMemoryInBytes(c);
  }
  return sum;
}

vtkIdType gumPreIntegratedProjectedTetrahedraMapper::GetGPUMemoryInBytes()
{
  vtkIdType sum = 0;
  for (int c = MEMORY_GPU_CELL_DATA; c < NUMBER_OF_MEMORY_CATEGORIES; ++c)
  {
    sum += this->GetMemoryInBytes(c);
  }
  return sum;
}

void gumPreIntegratedProjectedTetrahedraMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << this->GetModeAsString() << "\n";
  os << indent << "OpacityMapping: "
     << (this->OpacityMapping == LINEAR_ATTENUATION ? "LinearAttenuation" : "Transmittance")
     << "\n";
  os << indent << "TableSize: " << this->TableSize << "\n";
  os << indent << "LengthTableSize: " << this->LengthTableSize << "\n";
  os << indent << "AdaptTableAxes: " << this->AdaptTableAxes << "\n";
  os << indent << "NumberOfIsoValues: " << this->GetNumberOfIsoValues() << "\n";
  os << indent << "IsoSurfacesOnly: " << this->IsoSurfacesOnly << "\n";
  os << indent << "IsoSurfaceShading: "
     << (this->IsoSurfaceShading == SMOOTH ? "Smooth"
                                           : (this->IsoSurfaceShading == TABLE ? "Table" : "Flat"))
     << "\n";
  os << indent << "SortMethod: " << this->SortMethod << "\n";
  os << indent << "LODBudget: " << this->LODBudget << "\n";
  os << indent
     << "ImaginaryArrayName: " << (this->ImaginaryArrayName ? this->ImaginaryArrayName : "(none)")
     << "\n";
  os << indent << "Renderer: " << this->RendererString << "\n";
}
