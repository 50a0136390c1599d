// SPDX-License-Identifier: BSD-3-Clause
#include "gumPreIntegrationTable.h"

#include "gumTransferFunctionAdapter.h"
#include "gumTransferFunctionTableCache.h"

#include "gum/PreIntegrationTable.h"
#include "gum/SegmentIntegrator.h"

#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDataSet.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkVolumeProperty.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <vector>

vtkStandardNewMacro(gumPreIntegrationTable);
vtkCxxSetObjectMacro(gumPreIntegrationTable, VolumeProperty, vtkVolumeProperty);

namespace
{
/// Forwards the core's progress to ProgressEvent observers of a vtkObject.
class EventProgress : public gum::ProgressVisitor
{
public:
  explicit EventProgress(vtkObject* object) : Object(object) {}
  bool Progress(double fraction) override
  {
    this->Object->InvokeEvent(vtkCommand::ProgressEvent, &fraction);
    return true;
  }

private:
  vtkObject* Object;
};

gum::PreIntegrationMethod ToMethod(int method)
{
  switch (method)
  {
    case gumPreIntegrationTable::EXACT_2D:
      return gum::PreIntegrationMethod::Exact2D;
    case gumPreIntegrationTable::LINEAR_LENGTH_2D:
      return gum::PreIntegrationMethod::LinearLength2D;
    case gumPreIntegrationTable::INTEGRAL_FUNCTIONS:
      return gum::PreIntegrationMethod::IntegralFunctions;
    case gumPreIntegrationTable::INTEGRAL_FUNCTIONS_ATTENUATED:
      return gum::PreIntegrationMethod::IntegralFunctionsAttenuated;
    case gumPreIntegrationTable::ISOSURFACES:
      return gum::PreIntegrationMethod::Isosurfaces;
    case gumPreIntegrationTable::ISO_STOPPED_VOLUME:
      return gum::PreIntegrationMethod::IsoStoppedVolume;
    default:
      return gum::PreIntegrationMethod::Exact3D;
  }
}
} // namespace

struct gumPreIntegrationTable::Internals
{
  gumTransferFunctionTableCache cache; ///< the property's function and the table
  std::vector<gum::Isosurface> isosurfaces;
  bool valid = false;
  vtkTimeStamp arrayTime; ///< when Table was last copied from `table`
  vtkTimeStamp dataTime;  ///< when `table` last changed
  /// The table (empty unless valid).
  const gum::PreIntegrationTable& table() const
  {
    static const gum::PreIntegrationTable empty;
    return this->valid ? this->cache.GetVolumeTable() : empty;
  }
};

gumPreIntegrationTable::gumPreIntegrationTable() : Internal(new Internals) {}

gumPreIntegrationTable::~gumPreIntegrationTable()
{
  this->SetVolumeProperty(nullptr);
}

void gumPreIntegrationTable::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VolumeProperty: " << this->VolumeProperty << "\n";
  os << indent << "ScalarRange: " << this->ScalarRange[0] << " " << this->ScalarRange[1] << "\n";
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "ScalarResolution: " << this->ScalarResolution << "\n";
  os << indent << "LengthResolution: " << this->LengthResolution << "\n";
  os << indent << "Length: " << this->Length << "\n";
  os << indent << "OpacityMapping: " << this->OpacityMapping << "\n";
  os << indent << "MaximumOpacity: " << this->MaximumOpacity << "\n";
  os << indent << "Component: " << this->Component << "\n";
  os << indent << "LocalUpdates: " << this->LocalUpdates << "\n";
  os << indent << "Interpolation: " << this->Interpolation << "\n";
  os << indent << "NumberOfIsosurfaces: " << this->Internal->isosurfaces.size() << "\n";
  os << indent << "BuildTime: " << this->BuildTime << "\n";
  os << indent << "NumberOfBuilds: " << this->NumberOfBuilds << "\n";
  os << indent << "NumberOfLocalUpdates: " << this->NumberOfLocalUpdates << "\n";
}

void gumPreIntegrationTable::AddIsosurface(
  double value, double r, double g, double b, double opacity)
{
  this->AddTwoSidedIsosurface(value, r, g, b, r, g, b, opacity);
}

void gumPreIntegrationTable::AddTwoSidedIsosurface(double value, double rUp, double gUp, double bUp,
  double rDown, double gDown, double bDown, double opacity)
{
  gum::Isosurface iso;
  iso.value = value;
  iso.colorIncreasing = glm::dvec3(rUp, gUp, bUp);
  iso.colorDecreasing = glm::dvec3(rDown, gDown, bDown);
  iso.opacity = opacity;
  this->Internal->isosurfaces.push_back(iso);
  this->Modified();
}

void gumPreIntegrationTable::RemoveAllIsosurfaces()
{
  if (!this->Internal->isosurfaces.empty())
  {
    this->Internal->isosurfaces.clear();
    this->Modified();
  }
}

int gumPreIntegrationTable::GetNumberOfIsosurfaces()
{
  return int(this->Internal->isosurfaces.size());
}

void gumPreIntegrationTable::Clear()
{
  this->Internal->cache.Invalidate();
  this->Internal->valid = false;
  this->Internal->dataTime.Modified();
  this->Table = nullptr;
  this->TableImage = nullptr;
}

bool gumPreIntegrationTable::Update()
{
  if (!this->VolumeProperty)
  {
    vtkErrorMacro("No volume property: call SetVolumeProperty first.");
    this->Clear();
    return false;
  }
  if (!std::isfinite(this->ScalarRange[0]) || !std::isfinite(this->ScalarRange[1]) ||
    !(this->ScalarRange[0] < this->ScalarRange[1]))
  {
    vtkErrorMacro("The scalar range must be finite with range[0] < range[1], not "
      << this->ScalarRange[0] << " " << this->ScalarRange[1] << ".");
    this->Clear();
    return false;
  }
  const bool parametersChanged = !this->Internal->valid || this->GetMTime() > this->TableTime;
  const bool propertyChanged = this->VolumeProperty->GetMTime() > this->TableTime;
  if (!parametersChanged && !propertyChanged)
  {
    return true;
  }

  if (parametersChanged)
  {
    this->Internal->cache.Invalidate();
  }
  gumTransferFunctionTableCache::Key key;
  key.scalarRange[0] = this->ScalarRange[0];
  key.scalarRange[1] = this->ScalarRange[1];
  key.conversion.component = this->Component;
  key.conversion.mapping = gumTransferFunctionAdapter::FromInt(this->OpacityMapping);
  key.conversion.maximumOpacity = this->MaximumOpacity;
  key.method = ToMethod(this->Method);
  key.scalarResolution = this->ScalarResolution;
  key.lengthResolution = this->LengthResolution;
  key.length = this->Length;
  for (const gum::Isosurface& iso : this->Internal->isosurfaces)
  {
    gumTransferFunctionTableCache::Isosurface spec;
    spec.value = iso.value;
    spec.opacity = iso.opacity;
    for (int k = 0; k < 3; ++k)
    {
      spec.color[k] = iso.colorIncreasing[k];
      spec.backColor[k] = iso.colorDecreasing[k];
    }
    key.isosurfaces.push_back(spec);
  }
  key.localUpdates = this->LocalUpdates;

  EventProgress progress(this);
  const auto start = std::chrono::steady_clock::now();
  const gumTransferFunctionTableCache::Result r =
    this->Internal->cache.Update(this->VolumeProperty, key, &progress);
  if (!r.warning.empty())
  {
    vtkDebugMacro(<< r.warning);
  }
  if (!r.ok)
  {
    if (r.stage == gumTransferFunctionTableCache::Stage::Conversion)
    {
      vtkErrorMacro("Invalid transfer function: " << r.error);
    }
    else
    {
      vtkErrorMacro("Pre-integration table failed: " << r.error);
    }
    this->Clear();
    return false;
  }
  // an unchanged function counts as a local update of no entry
  this->LastUpdateWasLocal = r.change != gumTransferFunctionTableCache::Change::Rebuilt;
  this->LastUpdatedFraction = r.updatedFraction;
  if (r.change == gumTransferFunctionTableCache::Change::Rebuilt)
  {
    ++this->NumberOfBuilds;
  }
  else if (r.change == gumTransferFunctionTableCache::Change::Updated && r.updatedFraction > 0.0)
  {
    ++this->NumberOfLocalUpdates;
  }
  this->BuildTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  this->Internal->valid = true;
  this->Internal->dataTime.Modified();
  this->TableTime.Modified();
  return true;
}

vtkFloatArray* gumPreIntegrationTable::GetTable()
{
  if (!this->Internal->valid)
  {
    return nullptr;
  }
  if (!this->Table || this->Internal->arrayTime < this->Internal->dataTime)
  {
    const std::vector<float>& data = this->Internal->table().GetData();
    if (!this->Table)
    {
      this->Table = vtkSmartPointer<vtkFloatArray>::New();
      this->Table->SetName("gumPreIntegration");
      this->Table->SetNumberOfComponents(4);
    }
    this->Table->SetNumberOfTuples(vtkIdType(data.size() / 4));
    std::memcpy(this->Table->GetPointer(0), data.data(), data.size() * sizeof(float));
    this->Table->Modified();
    this->Internal->arrayTime.Modified();
  }
  return this->Table;
}

vtkImageData* gumPreIntegrationTable::GetTableImage()
{
  vtkFloatArray* array = this->GetTable();
  if (!array)
  {
    return nullptr;
  }
  const gum::PreIntegrationTable& t = this->Internal->table();
  const int n = t.ScalarResolution();
  const int slices = t.LengthResolution();
  if (!this->TableImage)
  {
    this->TableImage = vtkSmartPointer<vtkImageData>::New();
  }
  this->TableImage->SetDimensions(n, n, slices);
  this->TableImage->SetOrigin(t.ScalarAt(0), t.ScalarAt(0), slices > 1 ? 0.0 : t.LengthAt(0));
  const double ds = n > 1 ? t.ScalarAt(1) - t.ScalarAt(0) : 1.0;
  const double dl = slices > 1 ? t.LengthAt(1) : 1.0;
  this->TableImage->SetSpacing(ds, ds, dl);
  this->TableImage->GetPointData()->SetScalars(array);
  return this->TableImage;
}

vtkIdType gumPreIntegrationTable::GetMemorySize()
{
  return vtkIdType(this->Internal->table().MemoryInBytes());
}

void gumPreIntegrationTable::Lookup(double sf, double sb, double length, double rgba[4])
{
  const gum::SegmentRGBA v = this->Internal->table().Lookup(sf, sb, length,
    this->Interpolation == NEAREST ? gum::TableInterpolation::Nearest
                                   : gum::TableInterpolation::Linear);
  rgba[0] = v.color.x;
  rgba[1] = v.color.y;
  rgba[2] = v.color.z;
  rgba[3] = v.alpha;
}

void gumPreIntegrationTable::Integrate(double sf, double sb, double length, double rgba[4])
{
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0;
  if (!this->Internal->valid)
  {
    return;
  }
  gum::SegmentIntegrationResult r;
  if (!gum::IntegrateSegment(this->Internal->table().GetTransferFunction(), sf, sb, length,
        gum::SegmentIntegrationOptions(), r)
         .IsOk())
  {
    return;
  }
  rgba[0] = r.rgba.color.x;
  rgba[1] = r.rgba.color.y;
  rgba[2] = r.rgba.color.z;
  rgba[3] = r.rgba.alpha;
}

double gumPreIntegrationTable::ComputeAverageCellThickness(vtkDataSet* grid)
{
  if (!grid)
  {
    return 0.0;
  }
  double volume = 0.0;
  double area = 0.0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
    {
      continue;
    }
    grid->GetCellPoints(c, ids);
    glm::dvec3 p[4];
    for (int k = 0; k < 4; ++k)
    {
      double x[3];
      grid->GetPoint(ids->GetId(k), x);
      p[k] = glm::dvec3(x[0], x[1], x[2]);
    }
    volume += std::abs(glm::dot(p[1] - p[0], glm::cross(p[2] - p[0], p[3] - p[0]))) / 6.0;
    const int faces[4][3] = { { 0, 1, 2 }, { 1, 2, 3 }, { 2, 3, 0 }, { 3, 0, 1 } };
    for (const auto& f : faces)
    {
      area += 0.5 * glm::length(glm::cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]]));
    }
  }
  return area > 0.0 && std::isfinite(volume) ? 4.0 * volume / area : 0.0;
}

double gumPreIntegrationTable::ComputeMaximumCellLength(vtkDataSet* grid)
{
  double longest = 0.0;
  if (!grid)
  {
    return longest;
  }
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    double b[6];
    grid->GetCellBounds(c, b);
    longest = std::max(longest,
      std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
        (b[5] - b[4]) * (b[5] - b[4])));
  }
  return longest;
}
