// SPDX-License-Identifier: BSD-3-Clause
#include "gumAdaptiveVolumeTexture.h"

#include "gumCellHelpers.h"
#include "gumImageDataAdapter.h"
#include "gumProgressAdapter.h"
#include "gumStatusAdapter.h"

#include "gum/AdaptiveVolumeTexture.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>
#include <cstring>
#include <utility>
#include <vector>

vtkStandardNewMacro(gumAdaptiveVolumeTexture);

namespace
{
/// A field-data array of doubles.
void SetFieldDoubles(vtkFieldData* fd, const char* name, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(vtkIdType(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    a->SetValue(vtkIdType(i), values[i]);
  }
  fd->RemoveArray(name);
  fd->AddArray(a);
}
} // namespace

gumAdaptiveVolumeTexture::gumAdaptiveVolumeTexture()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

gumAdaptiveVolumeTexture::~gumAdaptiveVolumeTexture() = default;

void gumAdaptiveVolumeTexture::SetTransparencyFunction(vtkPiecewiseFunction* f)
{
  if (this->TransparencyFunction != f)
  {
    this->TransparencyFunction = f;
    this->Modified();
  }
}

vtkPiecewiseFunction* gumAdaptiveVolumeTexture::GetTransparencyFunction()
{
  return this->TransparencyFunction;
}

vtkMTimeType gumAdaptiveVolumeTexture::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->TransparencyFunction)
  {
    t = std::max(t, this->TransparencyFunction->GetMTime());
  }
  return t;
}

void gumAdaptiveVolumeTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BlockSize: " << this->BlockSize << "\n";
  os << indent << "ErrorBound: " << this->ErrorBound
     << (this->ErrorBoundIsRelative ? " (of the range)" : "") << "\n";
  os << indent << "Norm: " << (this->Norm == LINF ? "LINF" : "L2") << "\n";
  os << indent << "LevelSource: " << this->LevelSource << "\n";
  os << indent << "UseEmptyRange: " << this->UseEmptyRange << " [" << this->EmptyRange[0] << ", "
     << this->EmptyRange[1] << "]\n";
  os << indent << "TransparencyFunction: " << this->TransparencyFunction.GetPointer() << "\n";
  os << indent << "Component: " << this->Component << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "MemoryBytes: " << this->MemoryBytes << " of " << this->FullMemoryBytes << "\n";
  os << indent << "ErrorReached: " << this->ErrorReached << "\n";
}

int gumAdaptiveVolumeTexture::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // blocks and levels span the whole image
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int extent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  return 1;
}

int gumAdaptiveVolumeTexture::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->MemoryBytes = this->FullMemoryBytes = this->ErrorReached = 0.0;
  if (!input || !output)
  {
    return 0;
  }
  gumProgressAdapter progress(this);
  output->Initialize();
  if (input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("Adaptive volume texture: the input image is empty (no points)");
    return 0;
  }
  std::string error;
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* array =
    gumImageDataAdapter::SelectArray(input, this->GetInputArrayToProcess(0, input, association),
      association, this->GetInputArrayInformation(0), error);
  gumImageDataAdapter adapter;
  if (!array || !adapter.SetInput(input, array, this->Component, error))
  {
    vtkErrorMacro("Adaptive volume texture: " << error);
    return 0;
  }

  gum::AdaptiveTextureOptions o;
  o.blockSize = this->BlockSize;
  o.norm = this->Norm == L2 ? gum::AdaptiveNorm::L2 : gum::AdaptiveNorm::LInfinity;
  o.levelSource = this->LevelSource == SUBSAMPLE ? gum::AdaptiveLevelSource::Subsample
    : this->LevelSource == TOPOLOGY_GUIDED       ? gum::AdaptiveLevelSource::TopologyGuided
                                                 : gum::AdaptiveLevelSource::Average;
  o.numberOfThreads = this->NumberOfThreads;
  double range[2] = { 0.0, 0.0 };
  array->GetRange(range, this->Component);
  o.errorBound = this->ErrorBound * (this->ErrorBoundIsRelative ? (range[1] - range[0]) : 1.0);
  if (this->UseEmptyRange)
  {
    o.emptyRanges.push_back({ { this->EmptyRange[0], this->EmptyRange[1] } });
    o.emptyValue = this->EmptyRange[0];
  }
  if (this->TransparencyFunction && this->TransparencyFunction->GetSize() > 0)
  {
    // the function's nodes, linear between them (ParaView's default midpoint and sharpness),
    // copied so the predicate is safe on the core's threads
    std::vector<std::pair<double, double>> nodes;
    for (int i = 0; i < this->TransparencyFunction->GetSize(); ++i)
    {
      double v[4];
      this->TransparencyFunction->GetNodeValue(i, v);
      nodes.emplace_back(v[0], v[1]);
    }
    std::sort(nodes.begin(), nodes.end());
    o.emptyPredicate = [nodes](double x) {
      if (x <= nodes.front().first)
      {
        return nodes.front().second <= 0.0;
      }
      if (x >= nodes.back().first)
      {
        return nodes.back().second <= 0.0;
      }
      const auto hi = std::upper_bound(nodes.begin(), nodes.end(), std::make_pair(x, 1e300));
      const auto lo = hi - 1;
      const double t = (x - lo->first) / std::max(hi->first - lo->first, 1e-300);
      return lo->second + t * (hi->second - lo->second) <= 0.0;
    };
    if (!this->UseEmptyRange)
    {
      for (const auto& n : nodes)
      {
        if (n.second <= 0.0)
        {
          o.emptyValue = n.first;
          break;
        }
      }
    }
  }

  gum::AdaptiveTexture texture;
  const gum::Status st = gum::DispatchScalarType(adapter.Type(), [&](auto tag) {
    using T = decltype(tag);
    return gum::BuildAdaptiveTexture(adapter.View<T>(), o, texture, &progress);
  });
  const gumOutcome checked = gumCheckStatus(this, st, "Adaptive volume texture");
  if (checked != gumOutcome::Continue)
  {
    output->Initialize();
    return gumRequestDataResult(checked);
  }

  std::vector<float> values;
  std::vector<int> levels;
  gum::ReconstructAdaptiveTexture(texture, values, &levels);
  output->CopyStructure(input);
  vtkNew<vtkFloatArray> rec;
  rec->SetName(array->GetName() ? array->GetName() : "Scalars");
  rec->SetNumberOfTuples(vtkIdType(values.size()));
  std::memcpy(rec->GetPointer(0), values.data(), values.size() * sizeof(float));
  vtkNew<vtkIntArray> lm;
  lm->SetName("AdaptiveLevel");
  lm->SetNumberOfTuples(vtkIdType(levels.size()));
  std::memcpy(lm->GetPointer(0), levels.data(), levels.size() * sizeof(int));
  output->GetPointData()->SetScalars(rec);
  output->GetPointData()->AddArray(lm);

  this->MemoryBytes = double(texture.packedBytes + texture.indexBytes);
  this->FullMemoryBytes = double(texture.fullBytes);
  this->ErrorReached = texture.ErrorReached();
  vtkFieldData* fd = output->GetFieldData();
  SetFieldDoubles(fd, "gumAdaptiveMemoryBytes", { this->MemoryBytes });
  SetFieldDoubles(fd, "gumFullMemoryBytes", { this->FullMemoryBytes });
  SetFieldDoubles(fd, "gumMemoryRatio", { texture.MemoryRatio() });
  SetFieldDoubles(fd, "gumErrorReached", { texture.ErrorReached() });
  SetFieldDoubles(fd, "gumErrorBound", { o.errorBound });
  SetFieldDoubles(fd, "gumMaxError", { texture.maxError });
  SetFieldDoubles(fd, "gumRMSError", { texture.rmsError });
  SetFieldDoubles(fd, "gumEmptyError", { texture.emptyError });
  gumSetFieldValue(fd, "gumNumberOfBlocks", (long long)texture.levels.size());
  gumSetFieldValue(fd, "gumNumberOfEmptyBlocks", (long long)texture.emptyBlocks);
  const auto& pd = texture.packedDimensions;
  const auto& id = texture.indexDimensions;
  SetFieldDoubles(fd, "gumPackedDimensions", { double(pd[0]), double(pd[1]), double(pd[2]) });
  SetFieldDoubles(fd, "gumIndexDimensions", { double(id[0]), double(id[1]), double(id[2]) });
  std::vector<double> perLevel(texture.blocksPerLevel.begin(), texture.blocksPerLevel.end());
  SetFieldDoubles(fd, "gumBlocksPerLevel", perLevel);
  return 1;
}
