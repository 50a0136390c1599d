// SPDX-License-Identifier: BSD-3-Clause
#include "gumCellHelpers.h"

#include <vtkCellArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>

#include <algorithm>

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

void gumSetFieldValue(vtkFieldData* fd, const char* name, long long value)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, vtkIdType(value));
  fd->RemoveArray(name);
  fd->AddArray(a);
}
