// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumMeshProperties
 * @brief Gradients, boundary faces, convexity and connected components of a tetrahedral mesh.
 *
 * Input: a vtkUnstructuredGrid of tetrahedra (anything else is an error), and optionally the
 * point scalar selected with SetInputArrayToProcess(0, 0, 0, POINTS, name) (default: the active
 * point scalars). Output port 0: the input with added arrays
 *  - point "gumGradient": average of the incident cells' constant gradients (thesis F3);
 *  - cell "gumCellGradient": g_t of the cell's linear interpolant;
 *  - cell "gumComponent": face-connected component id;
 *  - cell "gumBoundaryFaces": number of the cell's faces on the boundary (0-4);
 *  - field data gumIsConvex (0/1), gumNumberOfNonConvexEdges, gumNumberOfBoundaryFaces,
 *    gumNumberOfBoundaryEdges, gumNumberOfBoundarySurfaces, gumNumberOfComponents,
 *    gumNumberOfFoldedFaces, gumNumberOfInvertedCells, gumNumberOfDegenerateCells,
 *    gumNumberOfNonManifoldFaces, gumNumberOfNonManifoldBoundaryEdges.
 * Output port 1: the boundary surface as a vtkPolyData: its triangles (cell data "gumCellId" of
 * the tet they belong to) and, as line cells, its non-convex (reflex) edges; cell data
 * "gumNonConvexEdge" is 1 on those lines and 0 on the triangles.
 *
 * Kraus 2003 §2.8 (the boundary question), §4.1 (convexity), F3 (vertex gradients).
 * @sa gum::ComputeMeshProperties
 */
#ifndef gumMeshProperties_h
#define gumMeshProperties_h

#include "gumFiltersTetrahedraModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

class vtkPolyData;

class GUMFILTERSTETRAHEDRA_EXPORT gumMeshProperties : public vtkUnstructuredGridAlgorithm
{
public:
  static gumMeshProperties* New();
  vtkTypeMacro(gumMeshProperties, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Compute point and cell gradients of the selected scalars (default on).
  vtkSetMacro(ComputeGradients, bool);
  vtkGetMacro(ComputeGradients, bool);
  vtkBooleanMacro(ComputeGradients, bool);
  ///@}

  ///@{
  /// Results of the last execution.
  vtkGetMacro(IsConvex, bool);
  vtkGetMacro(NumberOfNonConvexEdges, vtkIdType);
  vtkGetMacro(NumberOfBoundaryFaces, vtkIdType);
  vtkGetMacro(NumberOfComponents, vtkIdType);
  vtkGetMacro(NumberOfFoldedFaces, vtkIdType);
  ///@}

  /// The boundary surface with its non-convex edges (output port 1).
  vtkPolyData* GetBoundaryOutput();

protected:
  gumMeshProperties();
  ~gumMeshProperties() override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  gumMeshProperties(const gumMeshProperties&) = delete;
  void operator=(const gumMeshProperties&) = delete;

  bool ComputeGradients = true;
  bool IsConvex = false;
  vtkIdType NumberOfNonConvexEdges = 0;
  vtkIdType NumberOfBoundaryFaces = 0;
  vtkIdType NumberOfComponents = 0;
  vtkIdType NumberOfFoldedFaces = 0;
};

#endif
