// SPDX-License-Identifier: BSD-3-Clause
#include "gumSortedVolumeRepresentation.h"

#include "gumVisibilitySort.h"

#include <vtkAbstractVolumeMapper.h>
#include <vtkObjectFactory.h>
#include <vtkPiecewiseFunction.h>
#include <vtkProjectedTetrahedraMapper.h>
#include <vtkVolumeProperty.h>

vtkStandardNewMacro(gumSortedVolumeRepresentation);

gumSortedVolumeRepresentation::gumSortedVolumeRepresentation()
{
  // the stock mappers are added by vtkSIUnstructuredGridVolumeRepresentationProxy afterwards
  this->GumMapper->SetVisibilitySort(this->Sort);
  this->AddVolumeMapper(gumSortedVolumeRepresentation::GetGumMapperName(), this->GumMapper);
  this->SetActiveVolumeMapper(gumSortedVolumeRepresentation::GetGumMapperName());
}

gumSortedVolumeRepresentation::~gumSortedVolumeRepresentation() = default;

void gumSortedVolumeRepresentation::SetSortMethod(int method)
{
  if (method != this->Sort->GetMethod())
  {
    this->Sort->SetMethod(method);
    this->Modified(); // a new frame, no pipeline update
  }
}

int gumSortedVolumeRepresentation::GetSortMethod()
{
  return this->Sort->GetMethod();
}

void gumSortedVolumeRepresentation::SetOcclusion(int mode)
{
  if (mode != this->Sort->GetOcclusion())
  {
    this->Sort->SetOcclusion(mode);
    this->Modified();
  }
}

int gumSortedVolumeRepresentation::GetOcclusion()
{
  return this->Sort->GetOcclusion();
}

void gumSortedVolumeRepresentation::SetSkipTransparentCells(bool skip)
{
  if (skip != this->SkipTransparentCells)
  {
    this->SkipTransparentCells = skip;
    this->Modified();
  }
}

vtkIdType gumSortedVolumeRepresentation::GetNumberOfSorts()
{
  return this->Sort->GetNumberOfSorts();
}

vtkIdType gumSortedVolumeRepresentation::GetNumberOfTraversals()
{
  return this->Sort->GetNumberOfTraversals();
}

vtkIdType gumSortedVolumeRepresentation::GetNumberOfCycles()
{
  return this->Sort->GetNumberOfCycles();
}

vtkIdType gumSortedVolumeRepresentation::GetNumberOfCellsReturned()
{
  return this->Sort->GetNumberOfCellsReturned();
}

void gumSortedVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();
  // the stock code selected the colour array on the active mapper; the sort hides cells by
  // the same point array under the same opacity function
  const bool pointArray = this->GumMapper->GetScalarMode() == VTK_SCALAR_MODE_USE_POINT_FIELD_DATA;
  if (this->SkipTransparentCells && pointArray && this->GumMapper->GetArrayName())
  {
    this->Sort->SetScalarArrayName(this->GumMapper->GetArrayName());
    this->Sort->SetScalarOpacity(this->Property->GetScalarOpacity());
  }
  else
  {
    this->Sort->SetScalarOpacity(nullptr);
  }
}

void gumSortedVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SkipTransparentCells: " << this->SkipTransparentCells << "\n";
  os << indent << "Sort: " << this->Sort << "\n";
}
