// SPDX-License-Identifier: BSD-3-Clause
#include "gumImageDataAdapter.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkPointData.h>
#include <vtkType.h>

#include <cmath>

bool gumImageDataAdapter::ToScalarType(int vtkType, gum::ScalarType& type)
{
  switch (vtkType)
  {
    case VTK_SIGNED_CHAR:
      type = gum::ScalarType::Int8;
      return true;
    case VTK_CHAR:
      type = gum::ScalarType::Int8;
      return true; // char is signed on x86-64 Linux
    case VTK_UNSIGNED_CHAR:
      type = gum::ScalarType::UInt8;
      return true;
    case VTK_SHORT:
      type = gum::ScalarType::Int16;
      return true;
    case VTK_UNSIGNED_SHORT:
      type = gum::ScalarType::UInt16;
      return true;
    case VTK_INT:
      type = gum::ScalarType::Int32;
      return true;
    case VTK_UNSIGNED_INT:
      type = gum::ScalarType::UInt32;
      return true;
    case VTK_LONG:
    case VTK_LONG_LONG:
    case VTK_ID_TYPE:
      type =
        sizeof(long) == 8 || vtkType != VTK_LONG ? gum::ScalarType::Int64 : gum::ScalarType::Int32;
      return true;
    case VTK_UNSIGNED_LONG:
    case VTK_UNSIGNED_LONG_LONG:
      type = sizeof(unsigned long) == 8 || vtkType != VTK_UNSIGNED_LONG ? gum::ScalarType::UInt64
                                                                        : gum::ScalarType::UInt32;
      return true;
    case VTK_FLOAT:
      type = gum::ScalarType::Float32;
      return true;
    case VTK_DOUBLE:
      type = gum::ScalarType::Float64;
      return true;
    default:
      return false;
  }
}

int gumImageDataAdapter::ToVTKType(gum::ScalarType type)
{
  switch (type)
  {
    case gum::ScalarType::Int8:
      return VTK_SIGNED_CHAR;
    case gum::ScalarType::UInt8:
      return VTK_UNSIGNED_CHAR;
    case gum::ScalarType::Int16:
      return VTK_SHORT;
    case gum::ScalarType::UInt16:
      return VTK_UNSIGNED_SHORT;
    case gum::ScalarType::Int32:
      return VTK_INT;
    case gum::ScalarType::UInt32:
      return VTK_UNSIGNED_INT;
    case gum::ScalarType::Int64:
      return VTK_LONG_LONG;
    case gum::ScalarType::UInt64:
      return VTK_UNSIGNED_LONG_LONG;
    case gum::ScalarType::Float32:
      return VTK_FLOAT;
    case gum::ScalarType::Float64:
      return VTK_DOUBLE;
  }
  return VTK_FLOAT;
}

vtkDataArray* gumImageDataAdapter::SelectArray(vtkImageData* image, vtkDataArray* array,
  int association, vtkInformation* info, std::string& error)
{
  const char* name = info && info->Has(vtkDataObject::FIELD_NAME())
    ? info->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  bool inCellData = false;
  for (int a = 0; array && a < image->GetCellData()->GetNumberOfArrays(); ++a)
  {
    inCellData = inCellData || image->GetCellData()->GetArray(a) == array;
  }
  if (array && (association == vtkDataObject::FIELD_ASSOCIATION_CELLS || inCellData))
  {
    error = std::string("the array '") + (array->GetName() ? array->GetName() : "") +
      "' is cell data; this filter needs point data (convert with vtkCellDataToPointData / "
      "ParaView's Cell Data to Point Data)";
    return nullptr;
  }
  if (!array && name && image->GetCellData()->GetArray(name))
  {
    error = std::string("the array '") + name +
      "' is cell data; this filter needs point data (convert with vtkCellDataToPointData / "
      "ParaView's Cell Data to Point Data)";
    return nullptr;
  }
  if (!array)
  {
    array = image->GetPointData()->GetScalars();
  }
  if (!array)
  {
    if (image->GetCellData()->GetScalars())
    {
      error = "the image has only cell data scalars; this filter needs point data (convert with "
              "vtkCellDataToPointData / ParaView's Cell Data to Point Data)";
    }
    else
    {
      error = name ? std::string("no point array named '") + name + "'"
                   : "the image has no point scalars";
    }
    return nullptr;
  }
  return array;
}

bool gumImageDataAdapter::SetInput(
  vtkImageData* image, vtkDataArray* array, int component, std::string& error)
{
  if (!image || !array)
  {
    error = "no input array";
    return false;
  }
  if (!ToScalarType(array->GetDataType(), this->TheType))
  {
    error = std::string("the array type ") + array->GetDataTypeAsString() + " is not numeric";
    return false;
  }
  if (component < 0 || component >= array->GetNumberOfComponents())
  {
    error = "component " + std::to_string(component) + " is not in [0, " +
      std::to_string(array->GetNumberOfComponents()) + ")";
    return false;
  }
  int extent[6];
  image->GetExtent(extent);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    this->TheGeometry.dimensions[std::size_t(a)] =
      std::int64_t(extent[2 * a + 1]) - extent[2 * a] + 1;
    this->TheGeometry.origin[std::size_t(a)] = origin[a] + extent[2 * a] * spacing[a];
    this->TheGeometry.spacing[std::size_t(a)] = spacing[a];
  }
  const auto& dims = this->TheGeometry.dimensions;
  if (dims[0] < 0 || dims[1] < 0 || dims[2] < 0)
  {
    // VTK counts such an image's points as a negative product (or a positive one, with two
    // axes inverted) instead of 0
    error = "the extent " + std::to_string(extent[0]) + " " + std::to_string(extent[1]) + " " +
      std::to_string(extent[2]) + " " + std::to_string(extent[3]) + " " +
      std::to_string(extent[4]) + " " + std::to_string(extent[5]) +
      " is inverted (a maximum below its minimum minus 1)";
    return false;
  }
  const std::int64_t n = this->TheGeometry.NumberOfPoints();
  if (n < 0 || n != std::int64_t(array->GetNumberOfTuples()))
  {
    const auto& d = this->TheGeometry.dimensions;
    error = "the image dimensions " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
      std::to_string(d[2]) + " do not match the array '" +
      (array->GetName() ? array->GetName() : "") + "' of " +
      std::to_string(array->GetNumberOfTuples()) + " tuples";
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a]))
    {
      error = "the image spacing must be positive and finite, not " + std::to_string(spacing[0]) +
        " " + std::to_string(spacing[1]) + " " + std::to_string(spacing[2]);
      return false;
    }
    if (!std::isfinite(this->TheGeometry.origin[std::size_t(a)]))
    {
      error = "the image origin must be finite, not " + std::to_string(origin[0]) + " " +
        std::to_string(origin[1]) + " " + std::to_string(origin[2]);
      return false;
    }
  }
  this->Data = array->GetVoidPointer(0);
  this->Tuples = array->GetNumberOfTuples();
  this->Components = array->GetNumberOfComponents();
  this->Component = component;
  return true;
}
