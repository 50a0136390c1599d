// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumCleanTetrahedra
 * @brief Merges duplicate points and removes collapsed, degenerate, inverted and duplicate
 * tetrahedra, reporting every count in field data.
 *
 * Input: a vtkUnstructuredGrid of tetrahedra only (anything else is an error: run
 * gumTetrahedralize first). Output: the cleaned grid; point and cell data follow their points
 * and cells. Field data (one vtkIdType each): gumMergedPoints, gumUnusedPoints,
 * gumCollapsedCells, gumDegenerateCells, gumInvertedCells, gumDuplicateCells.
 *
 * Degeneracy uses the exact orientation predicate (a flat cell is always removed) plus the
 * normalised volume q = 6 sqrt(2) |V| / L_max^3 (1 for a regular tetrahedron): cells with
 * q <= DegenerateTolerance are removed. Kraus 2003 F2 (Blunt Fin 187,395 -> 187,318 tets).
 * @sa gum::CleanTetrahedra
 */
#ifndef gumCleanTetrahedra_h
#define gumCleanTetrahedra_h

#include "gumFiltersTetrahedraModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

class GUMFILTERSTETRAHEDRA_EXPORT gumCleanTetrahedra : public vtkUnstructuredGridAlgorithm
{
public:
  static gumCleanTetrahedra* New();
  vtkTypeMacro(gumCleanTetrahedra, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum InvertedCellModes
  {
    REMOVE_INVERTED = 0, ///< drop negatively oriented cells (default)
    FLIP_INVERTED = 1,   ///< swap two vertices to make them positive
    KEEP_INVERTED = 2    ///< leave them (still counted)
  };

  ///@{
  /**
   * Points closer than MergeTolerance x (bounding-box diagonal) are merged. 0 (default) merges
   * only points with identical coordinates. Range [0, 1].
   */
  vtkSetClampMacro(MergeTolerance, double, 0.0, 1.0);
  vtkGetMacro(MergeTolerance, double);
  ///@}

  ///@{
  /**
   * Cells whose normalised volume q (1 = regular tetrahedron) is at most this are removed as
   * degenerate. Default 1e-12 (numerically flat cells only); range [0, 1]. Larger values remove
   * slivers but leave holes.
   */
  vtkSetClampMacro(DegenerateTolerance, double, 0.0, 1.0);
  vtkGetMacro(DegenerateTolerance, double);
  ///@}

  ///@{
  /// What to do with inverted (negatively oriented) cells; default REMOVE_INVERTED.
  vtkSetClampMacro(InvertedCells, int, REMOVE_INVERTED, KEEP_INVERTED);
  vtkGetMacro(InvertedCells, int);
  ///@}

  ///@{
  /// Remove cells on the same four points as an earlier cell (default on).
  vtkSetMacro(RemoveDuplicateCells, bool);
  vtkGetMacro(RemoveDuplicateCells, bool);
  vtkBooleanMacro(RemoveDuplicateCells, bool);
  ///@}

  ///@{
  /// Remove points that no output cell uses (default on).
  vtkSetMacro(RemoveUnusedPoints, bool);
  vtkGetMacro(RemoveUnusedPoints, bool);
  vtkBooleanMacro(RemoveUnusedPoints, bool);
  ///@}

protected:
  gumCleanTetrahedra();
  ~gumCleanTetrahedra() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  gumCleanTetrahedra(const gumCleanTetrahedra&) = delete;
  void operator=(const gumCleanTetrahedra&) = delete;

  double MergeTolerance = 0.0;
  double DegenerateTolerance = 1e-12;
  int InvertedCells = REMOVE_INVERTED;
  bool RemoveDuplicateCells = true;
  bool RemoveUnusedPoints = true;
};

#endif
