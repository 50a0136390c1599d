// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumTetrahedralize
 * @brief Splits 3D cells and structured grids into tetrahedra with matching face diagonals.
 *
 * Input: a vtkUnstructuredGrid (tetrahedra, hexahedra, voxels, wedges, pyramids; other cells
 * are dropped with a warning), or a vtkImageData / vtkRectilinearGrid / vtkStructuredGrid
 * (curvilinear). Output: a vtkUnstructuredGrid of VTK_TETRA cells on the same points (point data
 * passed through unchanged), with the input cell data copied to every tet of a cell and a cell
 * array "gumOriginalCellId".
 *
 * Unstructured cells use the global-id rule (each quadrilateral is split along the diagonal
 * through its smallest point id: 6 tets per hexahedron, 3 per wedge, 2 per pyramid); structured
 * grids use the alternating five-tet split of the thesis (HexSplit = FIVE_TETS, default) or the
 * global-id rule (SIX_TETS). Either way neighbouring cells agree on every shared face, so the
 * result has no cracks. Blanked cells of structured inputs (HIDDENCELL in the ghost array) are
 * skipped. Left-handed cells are reoriented (counted in field data
 * "gumReorientedCells"); dropped cells (lower dimension, unsupported type, blanked) are counted in
 * "gumDroppedCells". See Documentation/algorithms/tetrahedralize.md.
 *
 * Kraus 2003, §2.6 and §4.1 (Blunt Fin: 39x31x31 hexahedra x 5 = 187,395 tets).
 * @sa gum::TetrahedralizeCells, gum::TetrahedralizeStructured, gumCleanTetrahedra
 */
#ifndef gumTetrahedralize_h
#define gumTetrahedralize_h

#include "gumFiltersTetrahedraModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

class GUMFILTERSTETRAHEDRA_EXPORT gumTetrahedralize : public vtkUnstructuredGridAlgorithm
{
public:
  static gumTetrahedralize* New();
  vtkTypeMacro(gumTetrahedralize, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum HexSplitModes
  {
    FIVE_TETS = 0, ///< alternating five-tet split (structured grids)
    SIX_TETS = 1   ///< global-id rule, six tets per hexahedron
  };

  ///@{
  /**
   * How structured-grid hexahedra are split: FIVE_TETS (default, thesis) or SIX_TETS.
   * Unstructured hexahedra always use the global-id rule (six tets), which is the only rule
   * that stays crack-free across arbitrary cell neighbourhoods.
   */
  vtkSetClampMacro(HexSplit, int, FIVE_TETS, SIX_TETS);
  vtkGetMacro(HexSplit, int);
  ///@}

  /// Statistics of the last execution: left-handed cells flipped; cells dropped (lower
  /// dimension, unsupported type, or blanked).
  vtkGetMacro(NumberOfReorientedCells, vtkIdType);
  vtkGetMacro(NumberOfDroppedCells, vtkIdType);

protected:
  gumTetrahedralize();
  ~gumTetrahedralize() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  gumTetrahedralize(const gumTetrahedralize&) = delete;
  void operator=(const gumTetrahedralize&) = delete;

  int HexSplit = FIVE_TETS;
  vtkIdType NumberOfReorientedCells = 0;
  vtkIdType NumberOfDroppedCells = 0;
};

#endif
