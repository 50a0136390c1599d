// SPDX-License-Identifier: BSD-3-Clause
#include "gumTetMeshAdapter.h"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>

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
