// SPDX-License-Identifier: BSD-3-Clause
#include "gumCleanTetrahedra.h"

#include "gumCellHelpers.h"
#include "gumProgressAdapter.h"
#include "gumStatusAdapter.h"
#include "gumTetMeshAdapter.h"

#include "gum/CleanTetrahedra.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(gumCleanTetrahedra);

gumCleanTetrahedra::gumCleanTetrahedra() = default;
gumCleanTetrahedra::~gumCleanTetrahedra() = default;

void gumCleanTetrahedra::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
  os << indent << "DegenerateTolerance: " << this->DegenerateTolerance << "\n";
  os << indent << "InvertedCells: " << this->InvertedCells << "\n";
  os << indent << "RemoveDuplicateCells: " << this->RemoveDuplicateCells << "\n";
  os << indent << "RemoveUnusedPoints: " << this->RemoveUnusedPoints << "\n";
}

int gumCleanTetrahedra::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  gumTetMeshAdapter adapter;
  const gumOutcome prepared = gumPrepareTetrahedra(this, input, adapter);
  if (prepared != gumOutcome::Continue)
  {
    return gumRequestDataResult(prepared);
  }
  gum::CleanOptions options;
  options.mergeTolerance = this->MergeTolerance;
  options.degenerateTolerance = this->DegenerateTolerance;
  options.inverted = this->InvertedCells == FLIP_INVERTED
    ? gum::InvertedPolicy::Flip
    : (this->InvertedCells == KEEP_INVERTED ? gum::InvertedPolicy::Keep
                                            : gum::InvertedPolicy::Remove);
  options.removeDuplicateCells = this->RemoveDuplicateCells;
  options.removeUnusedPoints = this->RemoveUnusedPoints;
  gum::CleanResult result;
  gumProgressAdapter progress(this, 0.0, 0.8);
  const gum::Status st = gum::CleanTetrahedra(adapter.Mesh(), options, result, &progress);
  const gumOutcome checked = gumCheckStatus(this, st, "Cleaning");
  if (checked != gumOutcome::Continue)
  {
    return gumRequestDataResult(checked);
  }

  // points and point data
  const vtkIdType np = vtkIdType(result.pointMap.size());
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints()->GetDataType());
  points->SetNumberOfPoints(np);
  vtkNew<vtkIdList> from, to;
  from->SetNumberOfIds(np);
  to->SetNumberOfIds(np);
  for (vtkIdType p = 0; p < np; ++p)
  {
    points->SetPoint(p, input->GetPoint(result.pointMap[p]));
    from->SetId(p, result.pointMap[p]);
    to->SetId(p, p);
  }
  output->SetPoints(points);
  output->GetPointData()->CopyAllocate(input->GetPointData(), np);
  output->GetPointData()->CopyData(input->GetPointData(), from, to);

  // cells and cell data
  const vtkIdType nt = result.NumberOfCells();
  output->SetCells(VTK_TETRA, gumMakeTetCells(result.tets));
  from->SetNumberOfIds(nt);
  to->SetNumberOfIds(nt);
  for (vtkIdType t = 0; t < nt; ++t)
  {
    from->SetId(t, result.cellMap[t]);
    to->SetId(t, t);
  }
  output->GetCellData()->CopyAllocate(input->GetCellData(), nt);
  output->GetCellData()->CopyData(input->GetCellData(), from, to);

  vtkFieldData* fd = output->GetFieldData();
  fd->PassData(input->GetFieldData());
  gumSetFieldValue(fd, "gumMergedPoints", result.mergedPoints);
  gumSetFieldValue(fd, "gumUnusedPoints", result.unusedPoints);
  gumSetFieldValue(fd, "gumCollapsedCells", result.collapsedCells);
  gumSetFieldValue(fd, "gumDegenerateCells", result.degenerateCells);
  gumSetFieldValue(fd, "gumInvertedCells", result.invertedCells);
  gumSetFieldValue(fd, "gumDuplicateCells", result.duplicateCells);
  gumFinishExecution(this, { output }); // an abort asked for at the end empties it
  return 1;
}
