// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumCriticalPoints
 * @brief Classifies every point of an image as regular, minimum, maximum or saddle (thesis
 * §5.2.1).
 *
 * Input: a vtkImageData (2D or 3D) with a point array, selected with
 * SetInputArrayToProcess(0, 0, 0, POINTS, name) (default: the active point scalars), of any
 * numeric type; Component picks the component of a multi-component array. Cell data is an
 * error (convert with vtkCellDataToPointData).
 *
 * Output: the input with a point array "CriticalType" (unsigned char: 0 regular, 1 minimum,
 * 2 maximum, 3 saddle) and field data gumNumberOfRegularPoints, gumNumberOfMinima,
 * gumNumberOfMaxima, gumNumberOfSaddles.
 *
 * The classification uses a virtual simplicial decomposition of the grid (five tetrahedra per
 * cell in 3D, two triangles per square in 2D, never stored), the links of the thesis (3D:
 * octahedron and triangulated cuboctahedron; 2D: 4- and 8-neighbour polygons), lookup tables
 * built automatically by counting the components of the marked link, mirroring at the
 * boundary, ties broken by point index, NaN points regular. See gum/CriticalPoints.h.
 * @sa gum::ClassifyCriticalPoints, gumTopologyGuidedDownsampling
 */
#ifndef gumCriticalPoints_h
#define gumCriticalPoints_h

#include "gumFiltersImageModule.h"

#include <vtkImageAlgorithm.h>

class GUMFILTERSIMAGE_EXPORT gumCriticalPoints : public vtkImageAlgorithm
{
public:
  static gumCriticalPoints* New();
  vtkTypeMacro(gumCriticalPoints, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum NeighbourhoodTypes
  {
    UNIFORM =
      0, ///< the thesis's choice: 8-neighbour polygon / triangulated cuboctahedron everywhere
    DECOMPOSITION = 1 ///< the link of the actual decomposition by point parity (8 or 4 / 18 or 6)
  };

  ///@{
  /// Which link classifies a point (default UNIFORM, the thesis's choice for its examples).
  vtkSetClampMacro(Neighbourhood, int, UNIFORM, DECOMPOSITION);
  vtkGetMacro(Neighbourhood, int);
  ///@}

  ///@{
  /// Component of the selected array (default 0).
  vtkSetClampMacro(Component, int, 0, VTK_INT_MAX);
  vtkGetMacro(Component, int);
  ///@}

  ///@{
  /// Results of the last execution.
  vtkGetMacro(NumberOfMinima, vtkIdType);
  vtkGetMacro(NumberOfMaxima, vtkIdType);
  vtkGetMacro(NumberOfSaddles, vtkIdType);
  vtkGetMacro(NumberOfRegularPoints, vtkIdType);
  ///@}

protected:
  gumCriticalPoints();
  ~gumCriticalPoints() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  gumCriticalPoints(const gumCriticalPoints&) = delete;
  void operator=(const gumCriticalPoints&) = delete;

  int Neighbourhood = UNIFORM;
  int Component = 0;
  vtkIdType NumberOfMinima = 0;
  vtkIdType NumberOfMaxima = 0;
  vtkIdType NumberOfSaddles = 0;
  vtkIdType NumberOfRegularPoints = 0;
};

#endif
