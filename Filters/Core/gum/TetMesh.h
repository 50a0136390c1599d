// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TetMesh.h
 * @brief The tetrahedral mesh model of gum: non-owning views of points, cells and scalars, plus
 * the derived tables every algorithm needs (thesis §3.3: face neighbours and normals;
 * §4.2: vertex neighbours).
 *
 * Notation follows Kraus 2003, §3.3 (Fig. 3.14):
 *  - cells t = 0..n-1, each with four faces i = 0..3 and four vertices v_{t,i};
 *  - *contrary to the usual convention, vertex v_{t,i} lies in face i*: face i is made of the
 *    cell's local vertices (i, i+1, i+2) mod 4 and lies opposite local vertex (i+3) mod 4;
 *  - a_{t,i}: the cell across face i (NoNeighbor on the boundary), f_{t,i}: the index of that
 *    face inside a_{t,i};
 *  - n_{t,i}: outward unit normal of face i;
 *  - s_t(x) = g_t . x + ghat_t: the cell's linear scalar function (gradient g_t, offset ghat_t).
 *
 * The points, cells and scalars are *views* (no copy) over arrays owned by the caller, e.g. a
 * vtkUnstructuredGrid's vtkPoints and vtkCellArray; float or double coordinates and 32- or
 * 64-bit ids are accepted as they are. Derived tables are owned by the TetMesh and built on
 * demand; each Build* call is O(n + number of points) (adjacency: bucketing by smallest vertex
 * id plus tiny per-bucket sorts).
 *
 * @sa gum::Orient3D (exact signs), gum::MeshProperties (analysis on top of this model)
 */
#ifndef gum_TetMesh_h
#define gum_TetMesh_h

#include "gum/Status.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace gum
{

using Index = std::int64_t;

/// Non-owning view of n points with interleaved xyz coordinates (float or double).
class PointView
{
public:
  PointView() = default;
  PointView(const double* xyz, Index n) : D(xyz), N(n) {}
  PointView(const float* xyz, Index n) : F(xyz), N(n) {}
  Index Size() const { return this->N; }
  glm::dvec3 operator[](Index i) const
  {
    if (this->D)
    {
      const double* p = this->D + 3 * i;
      return { p[0], p[1], p[2] };
    }
    const float* p = this->F + 3 * i;
    return { p[0], p[1], p[2] };
  }

private:
  const double* D = nullptr;
  const float* F = nullptr;
  Index N = 0;
};

/// Non-owning view of n tetrahedra, 4 point ids each, contiguous (32- or 64-bit ids).
class TetView
{
public:
  TetView() = default;
  TetView(const std::int64_t* ids, Index n) : I64(ids), N(n) {}
  TetView(const std::int32_t* ids, Index n) : I32(ids), N(n) {}
  Index Size() const { return this->N; }
  Index Vertex(Index t, int k) const
  {
    return this->I64 ? Index(this->I64[4 * t + k]) : Index(this->I32[4 * t + k]);
  }
  std::array<Index, 4> operator[](Index t) const
  {
    return { this->Vertex(t, 0), this->Vertex(t, 1), this->Vertex(t, 2), this->Vertex(t, 3) };
  }

private:
  const std::int64_t* I64 = nullptr;
  const std::int32_t* I32 = nullptr;
  Index N = 0;
};

/// Non-owning view of one scalar per point (float or double).
class ScalarView
{
public:
  ScalarView() = default;
  ScalarView(const double* s, Index n) : D(s), N(n) {}
  ScalarView(const float* s, Index n) : F(s), N(n) {}
  Index Size() const { return this->N; }
  bool Empty() const { return this->N == 0; }
  double operator[](Index i) const { return this->D ? this->D[i] : double(this->F[i]); }

private:
  const double* D = nullptr;
  const float* F = nullptr;
  Index N = 0;
};

/// One face of one cell: (cell t, local face i).
struct FaceRef
{
  Index cell;
  int face;
};

class TetMesh
{
public:
  static constexpr Index NoNeighbor = -1;
  /// Local vertices of face i (thesis §3.3: vertex v_{t,i} lies in face i).
  static constexpr int FaceVertex[4][3] = { { 0, 1, 2 }, { 1, 2, 3 }, { 2, 3, 0 }, { 3, 0, 1 } };
  /// Local vertex opposite face i.
  static constexpr int OppositeVertex[4] = { 3, 0, 1, 2 };
  /// Local face opposite local vertex k (inverse of OppositeVertex).
  static constexpr int FaceOppositeVertex[4] = { 1, 2, 3, 0 };

  TetMesh() = default;
  TetMesh(PointView points, TetView tets) : PointsView(points), TetsView(tets) {}

  const PointView& Points() const { return this->PointsView; }
  const TetView& Tets() const { return this->TetsView; }
  Index NumberOfPoints() const { return this->PointsView.Size(); }
  Index NumberOfCells() const { return this->TetsView.Size(); }
  glm::dvec3 Point(Index p) const { return this->PointsView[p]; }
  glm::dvec3 CellPoint(Index t, int k) const
  {
    return this->PointsView[this->TetsView.Vertex(t, k)];
  }
  /// Global point id of face i's j-th vertex.
  Index FacePoint(Index t, int i, int j) const
  {
    return this->TetsView.Vertex(t, FaceVertex[i][j]);
  }

  /// Checks that every point id is in range. O(n). Error status names the first bad cell.
  Status Validate() const;

  // ---- face adjacency (D1) -------------------------------------------------------------------
  /**
   * Builds a_{t,i}, f_{t,i}, the boundary-face list and the count of non-manifold faces (a
   * triangle shared by more than two cells, or twice by one cell that repeats a point id: those
   * faces are left unpaired, are not boundary faces, and are counted).
   * Requires Validate() to pass; returns Aborted if the visitor stops it.
   */
  Status BuildAdjacency(ProgressVisitor* progress = nullptr);

  /// How BuildAdjacency decides that two cells share a face.
  enum class FaceMatching
  {
    /// the same three point ids (default; what every topological filter needs)
    ByPointId,
    /// the same three point ids, or else three points at exactly the same coordinates: cells
    /// that do not share points (vtkShrinkFilter at factor 1, discontinuous-Galerkin and many FEM
    /// exports) are then as adjacent as their merged twin, without changing their point ids or
    /// scalars. For the visibility sort and the renderers (thesis §4.3 needs the face
    /// adjacency of the geometry, not of the ids). Costs O(b log b) for b faces left unpaired by
    /// the ids, nothing more when no two of their points coincide.
    ByPosition
  };
  /// Sets the rule of the next BuildAdjacency; a change drops the current adjacency.
  void SetFaceMatching(FaceMatching matching);
  FaceMatching GetFaceMatching() const { return this->Matching; }
  /// Faces that BuildAdjacency paired by position only (0 with ByPointId).
  Index NumberOfFacesPairedByPosition() const { return this->PairedByPosition; }
  bool HasAdjacency() const { return !this->NeighborTable.empty() || this->NumberOfCells() == 0; }
  Index Neighbor(Index t, int i) const { return this->NeighborTable[4 * t + i]; }
  int NeighborFace(Index t, int i) const { return this->NeighborFaceTable[4 * t + i]; }
  const std::vector<Index>& NeighborTableData() const { return this->NeighborTable; }
  const std::vector<std::int8_t>& NeighborFaceTableData() const { return this->NeighborFaceTable; }
  const std::vector<FaceRef>& BoundaryFaces() const { return this->Boundary; }
  Index NumberOfNonManifoldFaces() const { return this->NonManifoldFaces; }

  // ---- vertex -> cell adjacency (D3) ---------------------------------------------------------
  /// Builds the compressed (CSR) table of cells incident to each point. O(n).
  void BuildVertexCells();
  bool HasVertexCells() const { return !this->VertexCellOffsets.empty(); }
  Index NumberOfVertexCells(Index p) const
  {
    return this->VertexCellOffsets[p + 1] - this->VertexCellOffsets[p];
  }
  const Index* VertexCellsBegin(Index p) const
  {
    return this->VertexCellList.data() + this->VertexCellOffsets[p];
  }
  const Index* VertexCellsEnd(Index p) const
  {
    return this->VertexCellList.data() + this->VertexCellOffsets[p + 1];
  }

  // ---- geometry --------------------------------------------------------------------------------
  /// Exact orientation sign of every cell (+1 positive, 0 degenerate, -1 inverted).
  std::vector<std::int8_t> ComputeOrientations() const;
  /// Floating-point signed volume of cell t (positive for gum's/VTK's orientation).
  double SignedVolume(Index t) const;
  /**
   * Builds outward unit normals n_{t,i}. "Outward" is decided per cell from the position of the
   * opposite vertex, so inverted cells get outward normals too; degenerate cells get (0,0,0).
   */
  void BuildFaceNormals();
  bool HasFaceNormals() const { return !this->Normals.empty() || this->NumberOfCells() == 0; }
  const glm::dvec3& FaceNormal(Index t, int i) const { return this->Normals[4 * t + i]; }

  // ---- per-cell linear function (D2) ---------------------------------------------------------
  /**
   * Builds g_t and ghat_t for the scalar field s (one value per point): s_t(x) = g_t . x + ghat_t
   * on cell t. Degenerate cells get g_t = 0 and ghat_t = mean of their vertex values; cells with a
   * non-finite vertex value get g_t = 0, ghat_t = NaN. Returns a Warning with the counts of both.
   */
  Status BuildLinearFunctions(const ScalarView& scalars);
  bool HasLinearFunctions() const { return !this->Gradients.empty() || this->NumberOfCells() == 0; }
  const glm::dvec3& CellGradient(Index t) const { return this->Gradients[t]; }
  double CellOffset(Index t) const { return this->Offsets[t]; }

  /// Bytes held by the derived tables (not the views).
  std::size_t MemoryInBytes() const;

private:
  PointView PointsView;
  TetView TetsView;

  std::vector<Index> NeighborTable;
  std::vector<std::int8_t> NeighborFaceTable;
  std::vector<FaceRef> Boundary;
  Index NonManifoldFaces = 0;
  FaceMatching Matching = FaceMatching::ByPointId;
  Index PairedByPosition = 0;

  /// BuildAdjacency's step for FaceMatching::ByPosition; returns the new non-manifold faces.
  Index PairOpenFacesByPosition();

  std::vector<Index> VertexCellOffsets;
  std::vector<Index> VertexCellList;

  std::vector<glm::dvec3> Normals;

  std::vector<glm::dvec3> Gradients;
  std::vector<double> Offsets;
};

/// Gradient of the linear function through four points with values s (Cramer's rule).
/// @return false (and g = 0) when the points are coplanar in floating point.
bool LinearGradient(const glm::dvec3 p[4], const double s[4], glm::dvec3& g);

} // namespace gum

#endif
