// SPDX-License-Identifier: BSD-3-Clause
#include "gumImageSource.h"

#include "gumProgressAdapter.h"
#include "gumStatusAdapter.h"

#include "gum/ImageGenerators.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedShortArray.h>

#include <algorithm>

vtkStandardNewMacro(gumImageSource);

namespace
{
const char* const TypeNames[] = { "NOISY_BLOBS", "VESSEL_TREE", "THREE_MATERIAL" };
}

gumImageSource::gumImageSource()
{
  this->SetNumberOfInputPorts(0);
}

gumImageSource::~gumImageSource() = default;

void gumImageSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ImageType: " << TypeNames[this->ImageType] << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "OutputScalarType: " << this->OutputScalarType << "\n";
}

int gumImageSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6];
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = 0;
    extent[2 * a + 1] = std::max(1, std::min(1024, this->Dimensions[a])) - 1;
  }
  const double origin[3] = { 0, 0, 0 }, spacing[3] = { 1, 1, 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  const int types[3] = { VTK_UNSIGNED_CHAR, VTK_UNSIGNED_SHORT, VTK_FLOAT };
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, types[this->OutputScalarType], 1);
  return 1;
}

int gumImageSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  const std::array<std::int64_t, 3> dims{ { this->Dimensions[0], this->Dimensions[1],
    this->Dimensions[2] } };
  gum::ImageBuffer<float> image;
  gumProgressAdapter progress(this, 0.0, 0.8); // issue 14: the source ignored abort
  const gum::Status st =
    gum::GenerateImage(gum::ImageKind(this->ImageType), dims, this->Seed, image, 0, &progress);
  const gumOutcome checked = gumCheckStatus(this, st, "Image generation");
  if (checked != gumOutcome::Continue)
  {
    output->Initialize();
    return gumRequestDataResult(checked);
  }
  output->SetExtent(0, int(dims[0]) - 1, 0, int(dims[1]) - 1, 0, int(dims[2]) - 1);
  output->SetOrigin(0, 0, 0);
  output->SetSpacing(1, 1, 1);
  const vtkIdType n = vtkIdType(image.values.size());
  if (this->OutputScalarType == FLOAT)
  {
    vtkNew<vtkFloatArray> a;
    a->SetName("Intensity");
    a->SetNumberOfTuples(n);
    std::copy(image.values.begin(), image.values.end(), a->GetPointer(0));
    output->GetPointData()->SetScalars(a);
  }
  else if (this->OutputScalarType == UNSIGNED_SHORT)
  {
    gum::ImageBuffer<std::uint16_t> q;
    gum::QuantizeImage(image, q);
    vtkNew<vtkUnsignedShortArray> a;
    a->SetName("Intensity");
    a->SetNumberOfTuples(n);
    std::copy(q.values.begin(), q.values.end(), a->GetPointer(0));
    output->GetPointData()->SetScalars(a);
  }
  else
  {
    gum::ImageBuffer<std::uint8_t> q;
    gum::QuantizeImage(image, q);
    vtkNew<vtkUnsignedCharArray> a;
    a->SetName("Intensity");
    a->SetNumberOfTuples(n);
    std::copy(q.values.begin(), q.values.end(), a->GetPointer(0));
    output->GetPointData()->SetScalars(a);
  }
  gumFinishExecution(this, { output }); // an abort asked for at the end empties it
  return 1;
}
