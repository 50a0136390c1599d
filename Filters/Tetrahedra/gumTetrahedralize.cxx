// SPDX-License-Identifier: BSD-3-Clause
#include "gumTetrahedralize.h"

#include "gumCellHelpers.h"
#include "gumProgressAdapter.h"
#include "gumStatusAdapter.h"
#include "gumTetMeshAdapter.h"

#include "gum/Tetrahedralize.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkRectilinearGrid.h>
#include <vtkStructuredGrid.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <string>
#include <vector>

vtkStandardNewMacro(gumTetrahedralize);

gumTetrahedralize::gumTetrahedralize() = default;
gumTetrahedralize::~gumTetrahedralize() = default;

void gumTetrahedralize::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HexSplit: " << (this->HexSplit == FIVE_TETS ? "FIVE_TETS" : "SIX_TETS") << "\n";
  os << indent << "NumberOfReorientedCells: " << this->NumberOfReorientedCells << "\n";
  os << indent << "NumberOfDroppedCells: " << this->NumberOfDroppedCells << "\n";
}

int gumTetrahedralize::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int gumTetrahedralize::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  this->NumberOfReorientedCells = 0;
  this->NumberOfDroppedCells = 0;
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkWarningMacro("The input has no cells; the output is empty.");
    return 1;
  }

  // an array of the wrong length was passed on to the output (issue 14's sanitizer driver: a
  // 3-tuple point array on 5 points came out as it was, a 1-tuple cell array came out empty)
  std::string arrays;
  if (!gumTetMeshAdapter::CheckArrayLengths(input, arrays))
  {
    vtkErrorMacro(<< arrays);
    return 0;
  }

  // points shared by input and output (structured inputs get explicit points)
  vtkSmartPointer<vtkPoints> points;
  int dims[3] = { 0, 0, 0 };
  vtkUnstructuredGrid* ugInput = vtkUnstructuredGrid::SafeDownCast(input);
  if (auto* sg = vtkStructuredGrid::SafeDownCast(input))
  {
    sg->GetDimensions(dims);
    points = sg->GetPoints();
  }
  else if (auto* img = vtkImageData::SafeDownCast(input))
  {
    img->GetDimensions(dims);
  }
  else if (auto* rg = vtkRectilinearGrid::SafeDownCast(input))
  {
    rg->GetDimensions(dims);
  }
  else if (ugInput)
  {
    points = ugInput->GetPoints();
  }
  else
  {
    vtkErrorMacro("Unsupported input type " << input->GetClassName()
                                            << ": expected a vtkUnstructuredGrid, vtkImageData, "
                                               "vtkRectilinearGrid or vtkStructuredGrid.");
    return 0;
  }
  if (!points)
  {
    vtkNew<vtkPoints> explicitPoints;
    explicitPoints->SetDataTypeToDouble();
    explicitPoints->SetNumberOfPoints(input->GetNumberOfPoints());
    for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
    {
      explicitPoints->SetPoint(p, input->GetPoint(p));
    }
    points = explicitPoints;
  }

  vtkSmartPointer<vtkDataArray> keep;
  const gum::PointView pointView = gumTetMeshAdapter::ViewPoints(points, keep);
  gum::TetrahedralizeResult result;
  gumProgressAdapter progress(this, 0.0, 0.8);
  gum::Status st;
  if (ugInput)
  {
    vtkCellArray* cells = ugInput->GetCells();
    vtkNew<vtkTypeInt64Array> offsets64, conn64;
    const std::int64_t* offsets;
    const std::int64_t* conn;
    if (cells->IsStorage64Bit())
    {
      offsets = reinterpret_cast<const std::int64_t*>(cells->GetOffsetsArray64()->GetPointer(0));
      conn = reinterpret_cast<const std::int64_t*>(cells->GetConnectivityArray64()->GetPointer(0));
    }
    else
    {
      offsets64->DeepCopy(cells->GetOffsetsArray());
      conn64->DeepCopy(cells->GetConnectivityArray());
      offsets = reinterpret_cast<const std::int64_t*>(offsets64->GetPointer(0));
      conn = reinterpret_cast<const std::int64_t*>(conn64->GetPointer(0));
    }
    gum::CellArrayView view{ offsets, conn, ugInput->GetCellTypesArray()->GetPointer(0),
      ugInput->GetNumberOfCells() };
    st = gum::TetrahedralizeCells(pointView, view, result, &progress);
  }
  else
  {
    // blanked cells (the HIDDENCELL bit of the ghost array, e.g. PLOT3D iblank) are skipped
    std::vector<std::uint8_t> mask;
    if (vtkUnsignedCharArray* ghosts = input->GetCellData()->GetGhostArray())
    {
      mask.resize(std::size_t(input->GetNumberOfCells()));
      for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
      {
        mask[std::size_t(c)] = (ghosts->GetValue(c) & vtkDataSetAttributes::HIDDENCELL) ? 0 : 1;
      }
    }
    st = gum::TetrahedralizeStructured(pointView, dims,
      this->HexSplit == FIVE_TETS ? gum::HexSplit::Five : gum::HexSplit::Six, result, &progress,
      mask.empty() ? nullptr : mask.data());
  }
  const gumOutcome checked = gumCheckStatus(this, st, "Tetrahedralization");
  if (checked != gumOutcome::Continue)
  {
    return gumRequestDataResult(checked);
  }
  this->NumberOfReorientedCells = result.reorientedCells;
  this->NumberOfDroppedCells = result.skippedCells + result.unsupportedCells;

  // cells
  const vtkIdType nt = result.NumberOfTets();
  output->SetPoints(points);
  output->SetCells(VTK_TETRA, gumMakeTetCells(result.tets));
  output->GetPointData()->PassData(input->GetPointData());
  this->UpdateProgress(0.9);

  // cell data: each tet inherits its parent cell's values
  vtkNew<vtkIdList> from, to;
  from->SetNumberOfIds(nt);
  to->SetNumberOfIds(nt);
  vtkNew<vtkIdTypeArray> parent;
  parent->SetName("gumOriginalCellId");
  parent->SetNumberOfValues(nt);
  for (vtkIdType t = 0; t < nt; ++t)
  {
    from->SetId(t, result.parentCell[t]);
    to->SetId(t, t);
    parent->SetValue(t, result.parentCell[t]);
  }
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(input->GetCellData(), nt);
  outCD->CopyData(input->GetCellData(), from, to);
  outCD->AddArray(parent);
  output->GetFieldData()->PassData(input->GetFieldData());
  gumSetFieldValue(output->GetFieldData(), "gumReorientedCells", result.reorientedCells);
  gumSetFieldValue(output->GetFieldData(), "gumDroppedCells", this->NumberOfDroppedCells);
  gumFinishExecution(this, { output }); // an abort asked for at the end empties it
  return 1;
}
