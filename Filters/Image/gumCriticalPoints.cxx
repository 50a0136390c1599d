// SPDX-License-Identifier: BSD-3-Clause
#include "gumCriticalPoints.h"

#include "gumImageDataAdapter.h"
#include "gumCellHelpers.h"
#include "gumProgressAdapter.h"
#include "gumStatusAdapter.h"

#include "gum/CriticalPoints.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

vtkStandardNewMacro(gumCriticalPoints);

gumCriticalPoints::gumCriticalPoints()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

gumCriticalPoints::~gumCriticalPoints() = default;

void gumCriticalPoints::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "Neighbourhood: " << (this->Neighbourhood == UNIFORM ? "UNIFORM" : "DECOMPOSITION") << "\n";
  os << indent << "Component: " << this->Component << "\n";
}

int gumCriticalPoints::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  this->NumberOfMinima = this->NumberOfMaxima = this->NumberOfSaddles =
    this->NumberOfRegularPoints = 0;
  if (!input || !output)
  {
    return 0;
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
    vtkErrorMacro("Critical points: " << error);
    return 0;
  }
  gum::CriticalPointOptions options;
  options.neighbourhood = this->Neighbourhood == UNIFORM ? gum::Neighbourhood::Uniform
                                                         : gum::Neighbourhood::Decomposition;
  std::vector<gum::CriticalType> types;
  gum::CriticalPointCounts counts;
  gumProgressAdapter progress(this);
  const gum::Status st = gum::DispatchScalarType(adapter.Type(), [&](auto tag) {
    using T = decltype(tag);
    return gum::ClassifyCriticalPoints(adapter.View<T>(), options, types, &counts, &progress);
  });
  const gumOutcome checked = gumCheckStatus(this, st, "Critical points");
  if (checked != gumOutcome::Continue)
  {
    return gumRequestDataResult(checked);
  }
  output->ShallowCopy(input);
  vtkNew<vtkUnsignedCharArray> type;
  type->SetName("CriticalType");
  type->SetNumberOfTuples(vtkIdType(types.size()));
  std::transform(types.begin(), types.end(), type->GetPointer(0),
    [](gum::CriticalType t) { return static_cast<unsigned char>(t); });
  output->GetPointData()->AddArray(type);
  this->NumberOfMinima = counts.minima;
  this->NumberOfMaxima = counts.maxima;
  this->NumberOfSaddles = counts.saddles;
  this->NumberOfRegularPoints = counts.regular;
  vtkFieldData* fd = output->GetFieldData();
  gumSetFieldValue(fd, "gumNumberOfRegularPoints", counts.regular);
  gumSetFieldValue(fd, "gumNumberOfMinima", counts.minima);
  gumSetFieldValue(fd, "gumNumberOfMaxima", counts.maxima);
  gumSetFieldValue(fd, "gumNumberOfSaddles", counts.saddles);
  return 1;
}
