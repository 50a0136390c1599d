// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumCellHelpers.h
 * @brief Small builders of VTK output shared by the gum filters (C++ only).
 */
#ifndef gumCellHelpers_h
#define gumCellHelpers_h

#include "gumFiltersAdaptorsModule.h"

#include "gum/TetMesh.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkCellArray;
class vtkFieldData;

/// A vtkCellArray of tetrahedra from 4 point ids per cell.
GUMFILTERSADAPTORS_EXPORT vtkSmartPointer<vtkCellArray> gumMakeTetCells(
  const std::vector<gum::Index>& tets);

/// Adds (or replaces) a one-value vtkIdTypeArray named `name` in field data.
GUMFILTERSADAPTORS_EXPORT void gumSetFieldValue(
  vtkFieldData* fd, const char* name, long long value);

#endif
