// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CleanTetrahedra.h
 * @brief Merges duplicate points and removes collapsed, degenerate, inverted and duplicate
 * tetrahedra (thesis §4.1: Blunt Fin 187,395 -> 187,318 tets without the degenerate ones).
 *
 * Order of the steps, each counted in CleanResult:
 *  1. merge points closer than `mergeTolerance * diagonal of the bounding box` (0: only points
 *     whose coordinates compare equal, so 0.0 and -0.0 merge; ids are remapped to the smallest
 *     id of each group). With a tolerance the merge is greedy in point order: a point joins the
 *     first earlier kept point within the tolerance, so chains (0, 0.6 tol, 1.2 tol) merge only
 *     their first pair;
 *  2. drop cells that repeat a point id after merging (collapsed);
 *  3. classify the rest with the exact predicate gum::Orient3D: 0 -> degenerate (removed);
 *     negative -> inverted (removed, flipped or kept, see InvertedPolicy);
 *  4. drop near-degenerate cells: a cell whose normalised volume
 *       q = 6 sqrt(2) |V| / L_max^3   (1 for the regular tetrahedron, 0 for a flat one;
 *                                      L_max = longest edge)
 *     is at most `degenerateTolerance` (default 1e-12: only numerically flat cells);
 *  5. drop duplicate cells (the same four points as an earlier cell, any order);
 *  6. drop points no remaining cell uses (optional).
 * Removing a cell of positive volume leaves a hole: keep degenerateTolerance tiny unless holes
 * are acceptable.
 */
#ifndef gum_CleanTetrahedra_h
#define gum_CleanTetrahedra_h

#include "gum/Status.h"
#include "gum/TetMesh.h"

#include <vector>

namespace gum
{

enum class InvertedPolicy
{
  Remove, ///< drop inverted cells (default)
  Flip,   ///< swap two vertices so the cell becomes positive
  Keep    ///< keep them as they are (still counted)
};

struct CleanOptions
{
  double mergeTolerance = 0.0;        ///< relative to the bounding-box diagonal, >= 0
  double degenerateTolerance = 1e-12; ///< on the normalised volume q in [0, 1]
  InvertedPolicy inverted = InvertedPolicy::Remove;
  bool removeDuplicateCells = true;
  bool removeUnusedPoints = true;
};

struct CleanResult
{
  std::vector<Index> pointMap; ///< output point -> input point it was taken from
  std::vector<Index> tets;     ///< 4 output point ids per output cell
  std::vector<Index> cellMap;  ///< output cell -> input cell
  Index mergedPoints = 0;      ///< input points merged into another point
  Index unusedPoints = 0;      ///< points removed because no kept cell uses them
  Index collapsedCells = 0;    ///< cells repeating a point id (after merging)
  Index degenerateCells = 0;   ///< exactly flat (Orient3D == 0) or below degenerateTolerance
  Index invertedCells = 0;     ///< negatively oriented cells (removed, flipped or kept)
  Index duplicateCells = 0;    ///< cells on the same four points as an earlier cell
  Index NumberOfCells() const { return Index(this->tets.size() / 4); }
};

/**
 * Cleans `mesh` (its views only; no derived tables needed). NaN/Inf coordinates or point ids out
 * of range: Error. Removals are counted in `out`, not reported as warnings; the status is a
 * Warning only when most cells are inverted (a mesh written with the opposite vertex order).
 */
Status CleanTetrahedra(const TetMesh& mesh, const CleanOptions& options, CleanResult& out,
  ProgressVisitor* progress = nullptr);

/// Normalised volume q = 6 sqrt(2) |V| / L_max^3 of four points (0 for coincident points).
double NormalisedVolume(
  const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

} // namespace gum

#endif
