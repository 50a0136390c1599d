// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ProjectedTetrahedra.h
 * @brief Device-free geometry of gum's pre-integrated projected tetrahedra (thesis §3.1, §3.3):
 * what a GPU needs per cell to compute, for every fragment, the exact entry, exit, s_f, s_b and
 * l of its ray; the transparent-cell cull; and the Shirley-Tuchman classification of a
 * projected tetrahedron.
 *
 * Per-cell data (BuildProjectedTetrahedraGeometry), in coordinates shifted by `origin` (the
 * centre of the points' bounding box, so that float keeps the precision of small cells far from
 * the world origin):
 *  - the four face planes n_i . x = d_i with unit *outward* normals n_i, face i made of the local
 *    vertices TetMesh::FaceVertex[i] (thesis §3.3, Fig. 3.14). A ray x = p + t r inside the cell
 *    leaves it at t = min over the faces with n_i . r > 0 of (d_i - n_i . p) / (n_i . r);
 *  - the linear scalar function s(x) = g . x + c (thesis §3.3: g_t and ghat_t), from the four
 *    vertex scalars, and the cell's scalar range [min, max] of its vertex values;
 *  - the face triangles wound counter-clockwise seen from outside (so back-face culling keeps
 *    exactly the faces a ray enters through).
 * All of it is computed in double and stored as float. Cells that cannot be drawn are flagged
 * invalid and counted: a NaN or infinite coordinate or scalar, or a flat cell (|6 V| at or below
 * 1e-12 times the cube of its longest edge: no face plane or gradient is defined).
 *
 * Cull (ComputeTransparentCells): a cell adds nothing to any pixel when the extinction of the
 * transfer function is zero on its whole scalar range (thesis §3.1.2; exact
 * for gum's piecewise-linear functions, no sampling) - unless an isovalue lies in that range.
 *
 * Shirley-Tuchman (ClassifyProjectedTetrahedron): the projected profile of a tetrahedron is
 * class 1 (one vertex inside the triangle of the other three: 3 triangles around the thick
 * vertex) or class 2 (two edges cross: 4 triangles around the crossing); degenerate projections
 * fall into the class of a perturbed neighbour. The thick point carries (s_f, s_b, l): the two
 * points of the cell on the ray through it, nearest first (Shirley and Tuchman's
 * classification, thesis ref. [61], Fig. 3.1).
 */
#ifndef gum_ProjectedTetrahedra_h
#define gum_ProjectedTetrahedra_h

#include "gum/Status.h"
#include "gum/TetMesh.h"
#include "gum/TransferFunction.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace gum
{

/// Per-cell data for exact per-fragment projection (see the file comment).
struct ProjectedTetrahedraGeometry
{
  glm::dvec3 origin{ 0.0 }; ///< subtracted from every coordinate below
  /// 4 floats per point: x, y, z (shifted), scalar (NaN scalars stay NaN).
  std::vector<float> points;
  /// 12 point ids per cell: the 4 faces' triangles wound CCW seen from outside; face i first.
  std::vector<std::int32_t> triangles;
  /// 16 floats per cell: for face i, (n_i, d_i) with unit outward n_i, n_i . x = d_i.
  std::vector<float> planes;
  /// 8 floats per cell: (g, c) with s(x) = g . x + c, then (min, max, 0, 0) of its vertex scalars.
  std::vector<float> functions;
  /// 1: drawable, 0: invalid (NaN / Inf, flat).
  std::vector<std::uint8_t> valid;
  Index invalidCells = 0;         ///< cells flagged 0 in `valid`
  Index nonFiniteCells = 0;       ///< of which with a NaN / Inf coordinate or scalar
  Index flatCells = 0;            ///< of which flat
  double maximumEdgeLength = 0.0; ///< longest edge of a valid cell: the longest chord of any cell
  double scalarRange[2] = { 0.0, 0.0 }; ///< of the finite scalars of valid cells (0, 0: none)
};

/**
 * Smooth isosurface shading (thesis §3.1.2): the per-vertex gradients
 * (gum::ComputeMeshProperties: average of the incident cells' gradients) interpolated
 * linearly in each cell are an affine field G(x) = A x + b per cell; `out` gets 12 floats per
 * cell, the rows (A_r, b_r), r = 0..2, in the shifted coordinates of `geometry`
 * (so G at a fragment's iso crossing is three dot products). Invalid cells get their own
 * constant gradient (zeros when flat or not finite).
 * @return Error when `vertexGradients` does not have one entry per mesh point or the geometry
 * does not belong to the mesh.
 */
Status BuildVertexGradientFields(const TetMesh& mesh, const ProjectedTetrahedraGeometry& geometry,
  const std::vector<glm::dvec3>& vertexGradients, std::vector<float>& out);

/**
 * Builds the per-cell data of `mesh` with point scalars `scalars`.
 * @return Error for a scalar array of the wrong size, bad point ids, more than 2^31 - 1 points;
 * Warning (result valid) when some cells are invalid (counted, and named in the message);
 * Aborted when the visitor stops it.
 */
Status BuildProjectedTetrahedraGeometry(const TetMesh& mesh, const ScalarView& scalars,
  ProjectedTetrahedraGeometry& out, ProgressVisitor* progress = nullptr);

/**
 * The closed scalar intervals on which the extinction of `tf` is zero (end pieces extend to
 * -inf / +inf), sorted, disjoint. An invalid function gives none.
 */
std::vector<std::array<double, 2>> ZeroExtinctionIntervals(const TransferFunction& tf);

/**
 * visible[t] = 0 for the valid cells whose scalar range [min, max] lies inside one interval of
 * ZeroExtinctionIntervals(tf) and contains none of `isovalues`; 1 otherwise (invalid cells: 0).
 * With `volume` false only the isovalues count (isosurfaces-only rendering).
 * @param[out] culled number of valid cells set to 0
 */
Status ComputeTransparentCells(const ProjectedTetrahedraGeometry& geometry,
  const TransferFunction& tf, const std::vector<double>& isovalues, bool volume,
  std::vector<std::uint8_t>& visible, Index* culled = nullptr);

/// One projected vertex for the Shirley-Tuchman decomposition.
struct ProjectedVertex
{
  glm::dvec2 screen{ 0.0 }; ///< projected position (any 2D frame, e.g. window coordinates)
  glm::dvec3 world{ 0.0 };  ///< position in the space where lengths are measured
  double depth = 0.0;       ///< increasing away from the viewer (distance along the view ray)
  double scalar = 0.0;
};

/// A triangle fan of the decomposition: the thick point first, then the silhouette.
struct ShirleyTuchmanDecomposition
{
  int profileClass = 0; ///< 1 or 2 (0: degenerate, nothing to draw)
  glm::dvec2 thickScreen{ 0.0 };
  double thickFront = 0.0;  ///< s_f at the thick point
  double thickBack = 0.0;   ///< s_b at the thick point
  double thickLength = 0.0; ///< l at the thick point (world length between front and back point)
  double thickDepth = 0.0;  ///< depth of the front point
  /// Silhouette vertices (local ids 0..3) in fan order; 3 (class 1) or 4 (class 2).
  std::array<int, 4> silhouette{ { 0, 0, 0, 0 } };
  int silhouetteSize = 0;
};

/**
 * Shirley-Tuchman classification of a projected tetrahedron (thesis §3.1.1, Fig. 3.1; thesis
 * ref. [61]): class 1 when one vertex projects inside (or on) the triangle of the other three,
 * else class 2 (two crossing edges). Returns class 0 when the projection has no area.
 */
ShirleyTuchmanDecomposition ClassifyProjectedTetrahedron(const std::array<ProjectedVertex, 4>& v);

} // namespace gum

#endif
