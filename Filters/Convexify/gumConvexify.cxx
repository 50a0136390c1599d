// SPDX-License-Identifier: BSD-3-Clause
#include "gumConvexify.h"

#include "gumCellHelpers.h"
#include "gumProgressAdapter.h"
#include "gumStatusAdapter.h"
#include "gumTetMeshAdapter.h"

#include "gum/Convexify.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <vector>

vtkStandardNewMacro(gumConvexify);

gumConvexify::gumConvexify() = default;

gumConvexify::~gumConvexify() = default;

void gumConvexify::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TimeLimit: " << this->TimeLimit << "\n";
  os << indent << "MemoryLimit: " << this->MemoryLimit << "\n";
  os << indent << "MaximumNumberOfSteinerPoints: " << this->MaximumNumberOfSteinerPoints << "\n";
  os << indent << "Validate: " << this->Validate << "\n";
  os << indent << "RunInChildProcess: " << this->RunInChildProcess << "\n";
  os << indent << "Convexified: " << this->Convexified << "\n";
  os << indent << "AlreadyConvex: " << this->AlreadyConvex << "\n";
  os << indent << "NumberOfImaginaryCells: " << this->NumberOfImaginaryCells << "\n";
  os << indent << "NumberOfNewPoints: " << this->NumberOfNewPoints << "\n";
  os << indent << "NumberOfGapRegions: " << this->NumberOfGapRegions << "\n";
  os << indent << "ImaginaryVolume: " << this->ImaginaryVolume << "\n";
}

int gumConvexify::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  this->Convexified = this->AlreadyConvex = false;
  this->NumberOfImaginaryCells = this->NumberOfNewPoints = this->NumberOfGapRegions = 0;
  this->ImaginaryVolume = 0.0;
  const gumOutcome whole = gumRequireWholeMesh(this, input, "Convexification (thesis §4.1)");
  if (whole != gumOutcome::Continue)
  {
    return gumRequestDataResult(whole);
  }
  gumTetMeshAdapter adapter;
  const gumOutcome prepared = gumPrepareTetrahedra(this, input, adapter);
  if (prepared != gumOutcome::Continue)
  {
    return gumRequestDataResult(prepared);
  }

  gum::ConvexifyOptions options;
  options.timeLimitSeconds = this->TimeLimit;
  options.memoryLimitMiB = this->MemoryLimit;
  options.maxSteinerPoints = this->MaximumNumberOfSteinerPoints;
  options.validate = this->Validate;
  options.isolate = this->RunInChildProcess;
  gum::ConvexifyResult result;
  gumProgressAdapter progress(this, 0.0, 0.9);
  const gum::Status st = gum::Convexify(adapter.Mesh(), options, result, &progress);
  // an error (named by the core: which boundary surface, what failed) gives vtkErrorMacro, an
  // empty output and 0, as in every gum filter; abort gives an empty output
  const gumOutcome outcome = gumCheckStatus(this, st, "Convexification");
  if (outcome != gumOutcome::Continue)
  {
    return gumRequestDataResult(outcome);
  }

  const vtkIdType np = input->GetNumberOfPoints();
  const vtkIdType n = input->GetNumberOfCells();
  const vtkIdType nNew = result.NumberOfNewPoints();
  const vtkIdType ni = result.NumberOfImaginaryCells();

  // points and point data: the input's, then the new points interpolated
  if (nNew == 0)
  {
    output->SetPoints(input->GetPoints());
    output->GetPointData()->PassData(input->GetPointData());
  }
  else
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(np + nNew);
    for (vtkIdType p = 0; p < np; ++p)
    {
      points->SetPoint(p, input->GetPoint(p));
    }
    for (vtkIdType k = 0; k < nNew; ++k)
    {
      points->SetPoint(np + k, &result.newPoints[std::size_t(3 * k)]);
    }
    output->SetPoints(points);
    vtkPointData* inPd = input->GetPointData();
    vtkPointData* outPd = output->GetPointData();
    outPd->InterpolateAllocate(inPd, np + nNew);
    outPd->CopyData(inPd, 0, np, 0);
    vtkNew<vtkIdList> ids;
    std::vector<double> weights;
    for (vtkIdType k = 0; k < nNew; ++k)
    {
      const gum::Index begin = result.newPointOffsets[std::size_t(k)];
      const gum::Index end = result.newPointOffsets[std::size_t(k + 1)];
      ids->SetNumberOfIds(end - begin);
      weights.resize(std::size_t(end - begin));
      for (gum::Index e = begin; e < end; ++e)
      {
        ids->SetId(e - begin, result.newPointIds[std::size_t(e)]);
        weights[std::size_t(e - begin)] = result.newPointWeights[std::size_t(e)];
      }
      outPd->InterpolatePoint(inPd, np + k, ids, weights.data());
    }
  }
  this->UpdateProgress(0.93);

  // cells: the input's, then the imaginary ones
  std::vector<gum::Index> tets(std::size_t(4 * (n + ni)));
  for (vtkIdType t = 0; t < n; ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      tets[std::size_t(4 * t + k)] = adapter.Mesh().Tets().Vertex(t, k);
    }
  }
  std::copy(result.imaginaryTets.begin(), result.imaginaryTets.end(), tets.begin() + 4 * n);
  output->SetCells(VTK_TETRA, gumMakeTetCells(tets));
  vtkCellData* inCd = input->GetCellData();
  vtkCellData* outCd = output->GetCellData();
  if (ni == 0)
  {
    outCd->PassData(inCd);
  }
  else
  {
    outCd->CopyAllocate(inCd, n + ni);
    outCd->CopyData(inCd, 0, n, 0);
    for (vtkIdType t = n; t < n + ni; ++t)
    {
      outCd->NullData(t);
    }
  }
  vtkNew<vtkUnsignedCharArray> imaginary;
  imaginary->SetName("Imaginary");
  imaginary->SetNumberOfValues(n + ni);
  for (vtkIdType t = 0; t < n + ni; ++t)
  {
    imaginary->SetValue(t, t >= n ? 1 : 0);
  }
  outCd->AddArray(imaginary);

  vtkFieldData* fd = output->GetFieldData();
  fd->PassData(input->GetFieldData());
  gumSetFieldValue(fd, "gumNumberOfImaginaryCells", ni);
  gumSetFieldValue(fd, "gumNumberOfNewPoints", nNew);
  gumSetFieldValue(fd, "gumNumberOfGapRegions", result.numberOfGapRegions);
  gumSetFieldValue(fd, "gumAlreadyConvex", result.alreadyConvex ? 1 : 0);

  if (!gumFinishExecution(this, { output }))
  {
    return 1; // aborted after the core's last check: an empty output, nothing convexified
  }
  this->Convexified = true;
  this->AlreadyConvex = result.alreadyConvex;
  this->NumberOfImaginaryCells = ni;
  this->NumberOfNewPoints = nNew;
  this->NumberOfGapRegions = result.numberOfGapRegions;
  this->ImaginaryVolume = result.imaginaryVolume;
  return 1;
}
