// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Tetrahedralize.h
 * @brief Splits hexahedra, voxels, wedges and pyramids (and structured grids) into tetrahedra
 * whose shared faces match exactly (thesis §2.6, §4.1).
 *
 * Two rules, both crack-free between face neighbours:
 *  - **global-id rule** (any unstructured mix of cells, and structured grids in mode Six): each
 *    quadrilateral face is split along the diagonal through its smallest point id, so two cells
 *    sharing the face always agree. A cell is split by coning the faces that do not contain its
 *    smallest point id from that point: 6 tets per hexahedron, 3 per wedge, 2 per pyramid.
 *    Exact for convex cells (the cone is a valid tetrahedralization of a convex polyhedron).
 *  - **alternating five** (structured grids only, mode Five, the scheme of the thesis for Blunt
 *    Fin): 5 tets per hexahedron, a central tet on the four corners of one parity of
 *    (i + j + k), alternating from cell to cell so that face diagonals match.
 *
 * Orientation: every output tet of a cell is ordered combinatorially (in the cell's reference
 * shape) so that all of them share one orientation; the whole cell's tets are then flipped
 * together if their total signed volume is negative (a left-handed cell), which is counted in
 * `reorientedCells`. Tetrahedra in the input pass through unchanged; a locally folded cell keeps
 * its negative tets, for gum::CleanTetrahedra to report.
 */
#ifndef gum_Tetrahedralize_h
#define gum_Tetrahedralize_h

#include "gum/Status.h"
#include "gum/TetMesh.h"

#include <cstdint>
#include <vector>

namespace gum
{

/// Cell type ids, equal to VTK's (vtkCellType.h) so wrappers can pass VTK's types through.
enum CellType : std::uint8_t
{
  EmptyCell = 0,
  Vertex = 1,
  Line = 3,
  Triangle = 5,
  Quad = 9,
  Tetra = 10,
  Voxel = 11,
  Hexahedron = 12,
  Wedge = 13,
  Pyramid = 14
};

/// Non-owning view of a mixed-cell array in VTK 9 layout: offsets (n + 1) into connectivity.
struct CellArrayView
{
  const std::int64_t* offsets = nullptr;
  const std::int64_t* connectivity = nullptr;
  const std::uint8_t* types = nullptr;
  Index numberOfCells = 0;
};

enum class HexSplit
{
  Five, ///< alternating 5-tet split (structured grids only)
  Six   ///< global-id rule, 6 tets per hexahedron
};

struct TetrahedralizeResult
{
  std::vector<Index> tets;       ///< 4 point ids per output tet
  std::vector<Index> parentCell; ///< input cell of each output tet
  Index reorientedCells = 0;     ///< left-handed cells whose tets were all flipped
  Index skippedCells = 0;        ///< cells not 3D (vertices, lines, polygons) or blanked (mask 0)
  Index unsupportedCells = 0;    ///< 3D cells of a type this splitter does not know
  Index collapsedTets = 0;       ///< tets dropped because a cell repeated a point id
  Index NumberOfTets() const { return Index(this->tets.size() / 4); }
};

/**
 * Tetrahedralizes a mixed unstructured cell array with the global-id rule.
 * @param points  coordinates (used only to orient left-handed cells)
 */
Status TetrahedralizeCells(const PointView& points, const CellArrayView& cells,
  TetrahedralizeResult& out, ProgressVisitor* progress = nullptr);

/**
 * Tetrahedralizes a structured grid of nx * ny * nz points (point id i + nx * (j + ny * k)).
 * Every dimension must be at least 2. `cellMask`, when given, has one entry per cell (cell id
 * i + (nx-1) * (j + (ny-1) * k)); cells whose entry is 0 (blanked) are skipped and counted in
 * `skippedCells`.
 */
Status TetrahedralizeStructured(const PointView& points, const int dims[3], HexSplit split,
  TetrahedralizeResult& out, ProgressVisitor* progress = nullptr,
  const std::uint8_t* cellMask = nullptr);

} // namespace gum

#endif
