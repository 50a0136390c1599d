// SPDX-License-Identifier: BSD-3-Clause
#include "gumTetMeshAdapter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <initializer_list>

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

namespace
{
/// The first array of `data` whose tuple count is not `expected`, described in `error`.
bool CheckArrayLengths(vtkDataSetAttributes* data, vtkIdType expected, const char* what,
  const char* per, std::string& error)
{
  const int arrays = data ? data->GetNumberOfArrays() : 0;
  for (int a = 0; a < arrays; ++a)
  {
    vtkAbstractArray* array = data->GetAbstractArray(a);
    if (array && array->GetNumberOfTuples() != expected)
    {
      const char* name = array->GetName();
      error = std::string(what) + " array '" + (name ? name : "(unnamed)") + "' has " +
        std::to_string(array->GetNumberOfTuples()) + " tuples, but the grid has " +
        std::to_string(expected) + " " + per;
      return false;
    }
  }
  return true;
}

/// The first cell whose point count is not 4 (the core reads the connectivity with a stride of
/// 4), described in `error`. Reads only the offsets array: O(n).
bool CheckFourIdsPerCell(vtkCellArray* cells, vtkIdType n, std::string& error)
{
  vtkDataArray* offsets = cells->GetOffsetsArray();
  if (!offsets || offsets->GetNumberOfTuples() != n + 1)
  {
    error = "the cell array's offsets do not match its " + std::to_string(n) + " cells";
    return false;
  }
  vtkIdType bad = -1;
  vtkIdType count = 0;
  auto scan = [&](const auto* off) {
    for (vtkIdType c = 0; c < n; ++c)
    {
      if (off[c + 1] - off[c] != 4)
      {
        bad = c;
        count = vtkIdType(off[c + 1] - off[c]);
        return;
      }
    }
  };
  if (cells->IsStorage64Bit())
  {
    scan(cells->GetOffsetsArray64()->GetPointer(0));
  }
  else
  {
    scan(cells->GetOffsetsArray32()->GetPointer(0));
  }
  if (bad >= 0)
  {
    error = "cell " + std::to_string(bad) + " is a VTK_TETRA with " + std::to_string(count) +
      " point ids; a tetrahedron has 4";
    return false;
  }
  if (n > 0 && cells->GetConnectivityArray()->GetNumberOfTuples() != 4 * n)
  {
    error = "the cell array holds " +
      std::to_string(cells->GetConnectivityArray()->GetNumberOfTuples()) + " point ids for " +
      std::to_string(n) + " tetrahedra";
    return false;
  }
  return true;
}
} // namespace

bool gumTetMeshAdapter::SetInput(vtkUnstructuredGrid* grid, std::string& error)
{
  this->TheMesh = gum::TetMesh();
  if (!grid)
  {
    error = "no input grid";
    return false;
  }
  const vtkIdType nonTets = CountNonTetrahedra(grid);
  if (nonTets > 0)
  {
    error = std::to_string(nonTets) + " of " + std::to_string(grid->GetNumberOfCells()) +
      " cells are not tetrahedra; run gumTetrahedralize first";
    return false;
  }
  vtkCellArray* cells = grid->GetCells();
  const gum::Index n = grid->GetNumberOfCells();
  if (n > 0 && (!cells || !CheckFourIdsPerCell(cells, n, error)))
  {
    if (!cells)
    {
      error = "the grid has cell types but no cell array";
    }
    return false;
  }
  if (!CheckArrayLengths(grid, error))
  {
    return false;
  }
  const gum::PointView points = ViewPoints(grid->GetPoints(), this->PointsKeep);
  gum::TetView tets;
  if (n > 0)
  {
    if (cells->IsStorage64Bit())
    {
      tets = gum::TetView(
        reinterpret_cast<const std::int64_t*>(cells->GetConnectivityArray64()->GetPointer(0)), n);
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
  // other types, or component 0 of a multi-component array
  vtkNew<vtkDoubleArray> copy;
  copy->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    copy->SetValue(i, array->GetComponent(i, 0));
  }
  this->ScalarsKeep = copy;
  return gum::ScalarView(copy->GetPointer(0), n);
}

std::size_t gumTetMeshAdapter::MemoryInBytes() const
{
  std::size_t bytes =
    this->TheMesh.MemoryInBytes() + this->Connectivity.capacity() * sizeof(std::int64_t);
  for (vtkDataArray* copy : { this->PointsKeep.Get(), this->ScalarsKeep.Get() })
  {
    if (copy)
    {
      bytes += std::size_t(copy->GetNumberOfValues()) * std::size_t(copy->GetDataTypeSize());
    }
  }
  return bytes;
}

bool gumTetMeshAdapter::CheckArrayLengths(vtkDataSet* data, std::string& error)
{
  return !data ||
    (::CheckArrayLengths(
       data->GetPointData(), data->GetNumberOfPoints(), "point", "points", error) &&
      ::CheckArrayLengths(data->GetCellData(), data->GetNumberOfCells(), "cell", "cells", error));
}
