// SPDX-License-Identifier: BSD-3-Clause
#include "gumTetMeshAdapter.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>

bool gumProgressAdapter::Progress(double fraction)
{
  this->Algorithm->UpdateProgress(this->Begin + (this->End - this->Begin) * fraction);
  return !this->Algorithm->GetAbortExecute();
}

gum::PointView gumTetMeshAdapter::ViewPoints(vtkPoints* points, vtkSmartPointer<vtkDataArray>& keep)
{
  if (!points || points->GetNumberOfPoints() == 0)
  {
    return {};
  }
  vtkDataArray* data = points->GetData();
  const gum::Index n = points->GetNumberOfPoints();
  if (auto* d = vtkDoubleArray::SafeDownCast(data))
  {
    return gum::PointView(d->GetPointer(0), n);
  }
  if (auto* f = vtkFloatArray::SafeDownCast(data))
  {
    return gum::PointView(f->GetPointer(0), n);
  }
  vtkNew<vtkDoubleArray> copy;
  copy->SetNumberOfComponents(3);
  copy->DeepCopy(data);
  keep = copy;
  return gum::PointView(copy->GetPointer(0), n);
}

vtkIdType gumTetMeshAdapter::CountNonTetrahedra(vtkUnstructuredGrid* grid)
{
  vtkUnsignedCharArray* types = grid->GetCellTypesArray();
  vtkIdType count = 0;
  const vtkIdType n = grid->GetNumberOfCells();
  for (vtkIdType c = 0; c < n; ++c)
  {
    count += types->GetValue(c) != VTK_TETRA;
  }
  return count;
}

bool gumTetMeshAdapter::SetInput(vtkUnstructuredGrid* grid, std::string& error)
{
  const vtkIdType nonTets = CountNonTetrahedra(grid);
  if (nonTets > 0)
  {
    error = std::to_string(nonTets) + " of " + std::to_string(grid->GetNumberOfCells()) +
      " cells are not tetrahedra; run gumTetrahedralize first";
    return false;
  }
  const gum::PointView points = ViewPoints(grid->GetPoints(), this->PointsKeep);
  vtkCellArray* cells = grid->GetCells();
  const gum::Index n = grid->GetNumberOfCells();
  gum::TetView tets;
  if (n > 0)
  {
    if (cells->IsStorage64Bit())
    {
      tets = gum::TetView(reinterpret_cast<const std::int64_t*>(
                            cells->GetConnectivityArray64()->GetPointer(0)),
        n);
    }
    else
    {
      vtkDataArray* conn = cells->GetConnectivityArray();
      this->Connectivity.resize(std::size_t(conn->GetNumberOfTuples()));
      for (vtkIdType k = 0; k < conn->GetNumberOfTuples(); ++k)
      {
        this->Connectivity[std::size_t(k)] = std::int64_t(conn->GetTuple1(k));
      }
      tets = gum::TetView(this->Connectivity.data(), n);
    }
  }
  this->TheMesh = gum::TetMesh(points, tets);
  gum::Status st = this->TheMesh.Validate();
  if (!st.HasResult())
  {
    error = st.message;
    return false;
  }
  return true;
}

gum::ScalarView gumTetMeshAdapter::Scalars(vtkDataArray* array)
{
  if (!array)
  {
    return {};
  }
  const gum::Index n = array->GetNumberOfTuples();
  if (array->GetNumberOfComponents() == 1)
  {
    if (auto* d = vtkDoubleArray::SafeDownCast(array))
    {
      return gum::ScalarView(d->GetPointer(0), n);
    }
    if (auto* f = vtkFloatArray::SafeDownCast(array))
    {
      return gum::ScalarView(f->GetPointer(0), n);
    }
  }
  // other types, or the magnitude of a vector array
  vtkNew<vtkDoubleArray> copy;
  copy->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double v;
    if (array->GetNumberOfComponents() == 1)
    {
      v = array->GetComponent(i, 0);
    }
    else
    {
      double s = 0.0;
      for (int c = 0; c < array->GetNumberOfComponents(); ++c)
      {
        const double x = array->GetComponent(i, c);
        s += x * x;
      }
      v = std::sqrt(s);
    }
    copy->SetValue(i, v);
  }
  this->ScalarsKeep = copy;
  return gum::ScalarView(copy->GetPointer(0), n);
}

void gumSetFieldValue(vtkFieldData* fd, const char* name, long long value)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, vtkIdType(value));
  fd->RemoveArray(name);
  fd->AddArray(a);
}

vtkSmartPointer<vtkCellArray> gumMakeTetCells(const std::vector<gum::Index>& tets)
{
  const vtkIdType nt = vtkIdType(tets.size() / 4);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(4 * nt);
  std::copy(tets.begin(), tets.end(), connectivity->GetPointer(0));
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(nt + 1);
  for (vtkIdType t = 0; t <= nt; ++t)
  {
    offsets->SetValue(t, 4 * t);
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  return cells;
}

gumOutcome gumPrepareTetrahedra(
  vtkAlgorithm* algorithm, vtkUnstructuredGrid* input, gumTetMeshAdapter& adapter)
{
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkWarningWithObjectMacro(algorithm, "The input has no cells; the output is empty.");
    return gumOutcome::Empty;
  }
  std::string error;
  if (!adapter.SetInput(input, error))
  {
    vtkErrorWithObjectMacro(algorithm, << error);
    return gumOutcome::Fail;
  }
  return gumOutcome::Continue;
}

gumOutcome gumCheckStatus(vtkAlgorithm* algorithm, const gum::Status& status, const char* what)
{
  switch (status.code)
  {
    case gum::Status::Code::Ok:
      return gumOutcome::Continue;
    case gum::Status::Code::Warning:
      vtkWarningWithObjectMacro(algorithm, << status.message);
      return gumOutcome::Continue;
    case gum::Status::Code::Aborted:
      return gumOutcome::Empty;
    case gum::Status::Code::Error:
    default:
      vtkErrorWithObjectMacro(algorithm, << what << " failed: " << status.message);
      return gumOutcome::Fail;
  }
}
