// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumImageDataAdapter.h
 * @brief Glue between vtkImageData and the VTK-free core's gum::ImageGrid (not wrapped, not
 * installed API).
 *
 * Views one component of a point-data array of any VTK numeric type without copying. Cell data
 * is rejected with a message that says what to do (vtkCellDataToPointData); the dimensions are
 * checked against the array's length, the spacing must be positive and finite, the origin
 * finite; an inverted extent (maximum below minimum - 1) is an error (VTK counts its points
 * as a negative or, with two axes inverted, a positive product). The core's origin is the position of the first point of
 * the extent (origin + extent minimum * spacing); a direction matrix is not applied (the
 * filters copy it to their output).
 */
#ifndef gumImageDataAdapter_h
#define gumImageDataAdapter_h

#include "gumFiltersAdaptorsModule.h"

#include "gum/ImageGrid.h"

#include <string>

class vtkInformation;
class vtkDataArray;
class vtkImageData;

/// A typed view of one component of a vtkImageData point array, for the core.
class GUMFILTERSADAPTORS_EXPORT gumImageDataAdapter
{
public:
  /**
   * Builds the view of `array` (a point array of `image`), component `component`. Returns false
   * with a message when the array is missing, is cell data, is not numeric, the component is
   * out of range, the extent is inverted, the dimensions do not match its length, the spacing is not positive and
   * finite, or the origin (of the extent's first point) is not finite.
   */
  bool SetInput(vtkImageData* image, vtkDataArray* array, int component, std::string& error);

  /// Checks the array a filter's GetInputArrayToProcess(0, image, association) found (falls back
  /// to the active point scalars); cell data and missing arrays are errors (nullptr + message).
  static vtkDataArray* SelectArray(vtkImageData* image, vtkDataArray* array, int association,
    vtkInformation* arrayInformation, std::string& error);

  /// Maps a VTK type id (VTK_UNSIGNED_CHAR, ...) onto the core's tag; false when not numeric.
  static bool ToScalarType(int vtkType, gum::ScalarType& type);
  /// The VTK type id of a core tag.
  static int ToVTKType(gum::ScalarType type);

  gum::ScalarType Type() const { return this->TheType; }
  const gum::ImageGeometry& Geometry() const { return this->TheGeometry; }

  /// A typed view (T must match Type()).
  template <typename T>
  gum::ImageGrid<T> View() const
  {
    gum::ImageGrid<T> g;
    g.geometry = this->TheGeometry;
    g.data = static_cast<const T*>(this->Data);
    g.numberOfTuples = this->Tuples;
    g.numberOfComponents = this->Components;
    g.component = this->Component;
    return g;
  }

private:
  gum::ScalarType TheType = gum::ScalarType::Float32;
  gum::ImageGeometry TheGeometry;
  const void* Data = nullptr;
  long long Tuples = 0;
  int Components = 1;
  int Component = 0;
};

#endif
