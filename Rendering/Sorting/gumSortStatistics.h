// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumSortStatistics.h
 * @brief The statistics of the last sort that gumVisibilitySort and gumVisibilitySortFilter
 * report (C++ only, not wrapped): one struct both classes hold and their getters read, filled
 * from gum::VisibilitySortStatistics by gumFillSortStatistics and printed by
 * gumPrintSortStatistics (gumSortGlue.h).
 */
#ifndef gumSortStatistics_h
#define gumSortStatistics_h

#include <vtkType.h>

struct gumSortStatistics
{
  vtkIdType NumberOfCycles = 0;         ///< visibility cycles (MPVOC / MPVONCC)
  vtkIdType LargestCycle = 0;           ///< cells in the largest cycle
  vtkIdType NumberOfCellsInCycles = 0;  ///< cells in all cycles
  vtkIdType NumberOfEdgeOnFaces = 0;    ///< shared faces seen edge-on
  vtkIdType NumberOfOcclusionEdges = 0; ///< occlusion constraints added
  vtkIdType NumberOfEmittedCells = 0;   ///< cells in the order (not imaginary, visible)
  double Phase2Time = 0.0;              ///< seconds, behind relations
  double Phase3Time = 0.0;              ///< seconds, topological sort
  double SortTime = 0.0;                ///< seconds, the whole sort (0 when reused)
  bool LastSortReused = false;          ///< the cached order was used
};

#endif
