// SPDX-License-Identifier: BSD-3-Clause
#include "gumTopologyGuidedDownsampling.h"

#include "gumImageDataAdapter.h"
#include "gumCellHelpers.h"
#include "gumProgressAdapter.h"
#include "gumStatusAdapter.h"

#include "gum/TopologyGuidedDownsampling.h"

#include <vtkAbstractArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMatrix3x3.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <cstring>
#include <string>
#include <vector>

vtkStandardNewMacro(gumTopologyGuidedDownsampling);

namespace
{
const char* const MethodNames[] = { "TOPOLOGY", "AVERAGE", "SUBSAMPLE" };

/// The geometry of the input in continuous-index units (origin 0 at the extent's first point,
/// spacing 1): the coarse levels' origins and spacings are then mapped through the image's own
/// index-to-physical transform, so a direction matrix is respected.
gum::ImageGeometry IndexGeometry(const int extent[6])
{
  gum::ImageGeometry g;
  for (int a = 0; a < 3; ++a)
  {
    g.dimensions[std::size_t(a)] = std::int64_t(extent[2 * a + 1]) - extent[2 * a] + 1;
    g.origin[std::size_t(a)] = 0.0;
    g.spacing[std::size_t(a)] = 1.0;
  }
  return g;
}

/// Physical origin and spacing of a level given in index units of an image.
void PhysicalGeometry(const gum::ImageGeometry& level, const int extent[6], const double origin[3],
  const double spacing[3], const double* direction, double outOrigin[3], double outSpacing[3])
{
  double index[3];
  for (int a = 0; a < 3; ++a)
  {
    index[a] = (extent[2 * a] + level.origin[std::size_t(a)]) * spacing[a];
    outSpacing[a] = spacing[a] * level.spacing[std::size_t(a)];
  }
  for (int r = 0; r < 3; ++r)
  {
    outOrigin[r] = origin[r] + direction[3 * r] * index[0] + direction[3 * r + 1] * index[1] +
      direction[3 * r + 2] * index[2];
  }
}

gum::DownsamplingOptions Options(gumTopologyGuidedDownsampling* self)
{
  gum::DownsamplingOptions o;
  o.method = self->GetMethod() == gumTopologyGuidedDownsampling::TOPOLOGY
    ? gum::DownsamplingMethod::Topology
    : self->GetMethod() == gumTopologyGuidedDownsampling::AVERAGE
    ? gum::DownsamplingMethod::Average
    : gum::DownsamplingMethod::Subsample;
  o.neighbourhood = self->GetNeighbourhood() == gumTopologyGuidedDownsampling::UNIFORM
    ? gum::Neighbourhood::Uniform
    : gum::Neighbourhood::Decomposition;
  o.numberOfLevels = self->GetNumberOfLevels();
  o.targetSize = self->GetTargetSize();
  o.keepGlobalExtrema = self->GetKeepGlobalExtrema();
  o.numberOfThreads = self->GetNumberOfThreads();
  return o;
}

/// The point arrays carried to the coarse levels: every numeric array but the selected one,
/// in standard (AOS) layout; `skipped` gets the names of the others (string, bit arrays).
std::vector<vtkSmartPointer<vtkDataArray>> CarriedArrays(
  vtkPointData* pd, vtkDataArray* selected, std::string& skipped)
{
  std::vector<vtkSmartPointer<vtkDataArray>> carried;
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* abstract = pd->GetAbstractArray(a);
    vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
    gum::ScalarType type;
    if (array == selected)
    {
      continue;
    }
    if (!array || !gumImageDataAdapter::ToScalarType(array->GetDataType(), type))
    {
      skipped += std::string(skipped.empty() ? "" : ", ") +
        (abstract->GetName() ? abstract->GetName() : "(unnamed)");
      continue;
    }
    if (array->HasStandardMemoryLayout())
    {
      carried.emplace_back(array);
      continue;
    }
    auto copy =
      vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(array->GetDataType()));
    copy->DeepCopy(array);
    carried.push_back(copy);
  }
  return carried;
}

/// `fine` (a carried array on the level of geometry `fine`) on the next coarser level, through
/// that level's selection (gum::CarryPointArray: the selected point's tuple, or the average).
vtkSmartPointer<vtkDataArray> CarryArray(vtkDataArray* fine, const gum::ImageGeometry& geometry,
  const std::vector<std::uint8_t>& selection)
{
  gum::ScalarType type;
  gumImageDataAdapter::ToScalarType(fine->GetDataType(), type);
  vtkSmartPointer<vtkDataArray> coarse = vtkSmartPointer<vtkDataArray>::Take(fine->NewInstance());
  coarse->SetName(fine->GetName());
  coarse->SetNumberOfComponents(fine->GetNumberOfComponents());
  coarse->CopyComponentNames(fine);
  coarse->SetNumberOfTuples(vtkIdType(selection.size()));
  gum::DispatchScalarType(type, [&](auto tag) {
    using T = decltype(tag);
    gum::CarryPointArray(geometry, static_cast<const T*>(fine->GetVoidPointer(0)),
      fine->GetNumberOfComponents(), selection.data(), static_cast<T*>(coarse->GetVoidPointer(0)));
    return 0;
  });
  return coarse;
}
} // namespace

gumTopologyGuidedDownsampling::gumTopologyGuidedDownsampling()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

gumTopologyGuidedDownsampling::~gumTopologyGuidedDownsampling() = default;

void gumTopologyGuidedDownsampling::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << MethodNames[this->Method] << "\n";
  os << indent << "NumberOfLevels: " << this->NumberOfLevels << "\n";
  os << indent << "TargetSize: " << this->TargetSize << "\n";
  os << indent
     << "Neighbourhood: " << (this->Neighbourhood == UNIFORM ? "UNIFORM" : "DECOMPOSITION") << "\n";
  os << indent << "KeepGlobalExtrema: " << this->KeepGlobalExtrema << "\n";
  os << indent << "Component: " << this->Component << "\n";
  os << indent << "GeneratePyramid: " << this->GeneratePyramid << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}

vtkMultiBlockDataSet* gumTopologyGuidedDownsampling::GetPyramidOutput()
{
  return vtkMultiBlockDataSet::SafeDownCast(this->GetOutputDataObject(1));
}

int gumTopologyGuidedDownsampling::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkMultiBlockDataSet");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int gumTopologyGuidedDownsampling::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  double origin[3] = { 0, 0, 0 }, spacing[3] = { 1, 1, 1 };
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  if (inInfo->Has(vtkDataObject::ORIGIN()))
  {
    inInfo->Get(vtkDataObject::ORIGIN(), origin);
  }
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), spacing);
  }
  double direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  if (inInfo->Has(vtkDataObject::DIRECTION()))
  {
    inInfo->Get(vtkDataObject::DIRECTION(), direction);
  }
  gum::ImageGeometry g = IndexGeometry(extent);
  if (g.NumberOfPoints() > 0)
  {
    const int levels = gum::NumberOfLevelsFor(g, Options(this));
    for (int l = 0; l < levels; ++l)
    {
      g = gum::CoarserGeometry(g);
    }
  }
  int outExtent[6];
  for (int a = 0; a < 3; ++a)
  {
    outExtent[2 * a] = 0;
    outExtent[2 * a + 1] = int(g.dimensions[std::size_t(a)]) - 1;
  }
  double outOrigin[3], outSpacing[3];
  PhysicalGeometry(g, extent, origin, spacing, direction, outOrigin, outSpacing);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), outExtent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), outOrigin, 3);
  outInfo->Set(vtkDataObject::SPACING(), outSpacing, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), direction, 9);
  return 1;
}

int gumTopologyGuidedDownsampling::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // every level needs the whole input (groups and links span the image)
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int extent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  return 1;
}

int gumTopologyGuidedDownsampling::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkMultiBlockDataSet* pyramid = vtkMultiBlockDataSet::GetData(outputVector, 1);
  this->NumberOfLevelsComputed = 0;
  if (!input || !output)
  {
    return 0;
  }
  output->Initialize();
  if (pyramid)
  {
    pyramid->Initialize();
  }
  if (input->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("the input image is empty (no points)");
    return 1;
  }
  std::string error;
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* array =
    gumImageDataAdapter::SelectArray(input, this->GetInputArrayToProcess(0, input, association),
      association, this->GetInputArrayInformation(0), error);
  gumImageDataAdapter adapter;
  if (!array || !adapter.SetInput(input, array, this->Component, error))
  {
    vtkErrorMacro("Topology-guided downsampling: " << error);
    return 0;
  }
  int extent[6];
  input->GetExtent(extent);
  double origin[3], spacing[3];
  input->GetOrigin(origin);
  input->GetSpacing(spacing);
  const double* direction = input->GetDirectionMatrix()->GetData();
  gumProgressAdapter progress(this);
  std::string skipped;
  const std::vector<vtkSmartPointer<vtkDataArray>> carried =
    CarriedArrays(input->GetPointData(), array, skipped);
  if (!skipped.empty())
  {
    vtkWarningMacro("point arrays not carried to the coarse levels (not numeric): " << skipped);
  }
  gum::DownsamplingOptions options = Options(this);
  for (vtkDataArray* c : carried)
  {
    options.carriedBytesPerPoint +=
      std::uint64_t(c->GetNumberOfComponents()) * c->GetDataTypeSize();
  }
  const int vtkType = gumImageDataAdapter::ToVTKType(adapter.Type());
  const std::string name = array->GetName() ? array->GetName() : "Scalars";

  // each level as a vtkImageData (in index units -> physical geometry of the input)
  std::vector<vtkSmartPointer<vtkImageData>> images;
  const gum::Status st = gum::DispatchScalarType(adapter.Type(), [&](auto tag) {
    using T = decltype(tag);
    gum::ImageGrid<T> view = adapter.View<T>();
    view.geometry = IndexGeometry(extent);
    std::vector<gum::ImageBuffer<T>> levels;
    std::vector<std::vector<std::uint8_t>> selections;
    gum::Status s = gum::Downsample(
      view, options, levels, nullptr, &progress, carried.empty() ? nullptr : &selections);
    if (!s.HasResult())
    {
      return s;
    }
    std::vector<vtkSmartPointer<vtkDataArray>> arrays = carried; // on the previous level
    gum::ImageGeometry previous = view.geometry;
    for (std::size_t l = 0; l < levels.size(); ++l)
    {
      const auto& level = levels[l];
      auto img = vtkSmartPointer<vtkImageData>::New();
      const auto& d = level.geometry.dimensions;
      img->SetExtent(0, int(d[0]) - 1, 0, int(d[1]) - 1, 0, int(d[2]) - 1);
      double o[3], sp[3];
      PhysicalGeometry(level.geometry, extent, origin, spacing, direction, o, sp);
      img->SetOrigin(o);
      img->SetSpacing(sp);
      img->SetDirectionMatrix(input->GetDirectionMatrix());
      vtkSmartPointer<vtkDataArray> values =
        vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(vtkType));
      values->SetName(name.c_str());
      values->SetNumberOfComponents(1);
      values->SetNumberOfTuples(vtkIdType(level.values.size()));
      std::memcpy(values->GetVoidPointer(0), level.values.data(), level.values.size() * sizeof(T));
      img->GetPointData()->SetScalars(values);
      for (auto& a : arrays)
      {
        // an empty selection: the warning's copy of the input, the arrays as they are
        a = selections[l].empty() ? a : CarryArray(a, previous, selections[l]);
        img->GetPointData()->AddArray(a);
      }
      for (int t = 0; t < vtkDataSetAttributes::NUM_ATTRIBUTES; ++t)
      {
        // the input's active vectors, normals, ... stay active (the scalars are the selected array)
        vtkDataArray* active = input->GetPointData()->GetAttribute(t);
        if (t != vtkDataSetAttributes::SCALARS && active && active != array && active->GetName() &&
          img->GetPointData()->GetArray(active->GetName()))
        {
          img->GetPointData()->SetActiveAttribute(active->GetName(), t);
        }
      }
      previous = level.geometry;
      images.push_back(img);
    }
    return s;
  });
  const gumOutcome checked = gumCheckStatus(this, st, "Topology-guided downsampling");
  if (checked != gumOutcome::Continue)
  {
    return gumRequestDataResult(checked);
  }
  if (images.empty())
  {
    return 1;
  }
  this->NumberOfLevelsComputed = st.IsOk() ? int(images.size()) : 0;
  output->ShallowCopy(images.back());
  gumSetFieldValue(output->GetFieldData(), "gumNumberOfLevels", this->NumberOfLevelsComputed);
  if (pyramid && this->GeneratePyramid)
  {
    pyramid->SetNumberOfBlocks(unsigned(images.size() + 1));
    vtkNew<vtkImageData> level0;
    level0->ShallowCopy(input);
    pyramid->SetBlock(0, level0);
    pyramid->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "Level 0");
    for (std::size_t l = 0; l < images.size(); ++l)
    {
      pyramid->SetBlock(unsigned(l + 1), images[l]);
      pyramid->GetMetaData(unsigned(l + 1))
        ->Set(vtkCompositeDataSet::NAME(), ("Level " + std::to_string(l + 1)).c_str());
    }
  }
  return 1;
}
