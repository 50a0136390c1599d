// SPDX-License-Identifier: BSD-3-Clause
#include "gum/TetMesh.h"

#include "gum/Parallel.h"
#include "gum/Predicates.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace gum
{

constexpr int TetMesh::FaceVertex[4][3];
constexpr int TetMesh::OppositeVertex[4];
constexpr int TetMesh::FaceOppositeVertex[4];

namespace
{
struct FaceEntry
{
  Index mid;
  Index max;
  Index face; // 4 * t + i
};

inline void SortedTriple(Index a, Index b, Index c, Index& lo, Index& mi, Index& hi)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  if (b > c)
  {
    std::swap(b, c);
  }
  if (a > b)
  {
    std::swap(a, b);
  }
  lo = a;
  mi = b;
  hi = c;
}
} // namespace

Status TetMesh::Validate() const
{
  const Index n = this->NumberOfCells();
  const Index np = this->NumberOfPoints();
  for (Index t = 0; t < n; ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      const Index v = this->TetsView.Vertex(t, k);
      if (v < 0 || v >= np)
      {
        return Status::Error("cell " + std::to_string(t) + " refers to point " + std::to_string(v) +
          ", but the mesh has " + std::to_string(np) + " points");
      }
    }
  }
  return Status::Ok();
}

Status TetMesh::BuildAdjacency(ProgressVisitor* progress)
{
  const Index n = this->NumberOfCells();
  const Index np = this->NumberOfPoints();
  this->NeighborTable.assign(4 * n, NoNeighbor);
  this->NeighborFaceTable.assign(4 * n, -1);
  this->Boundary.clear();
  this->NonManifoldFaces = 0;
  if (n == 0)
  {
    return Status::Ok();
  }
  // an aborted build leaves no tables behind, so HasAdjacency() never reports half a build
  auto aborted = [this]() {
    this->NeighborTable.clear();
    this->NeighborFaceTable.clear();
    this->Boundary.clear();
    this->NonManifoldFaces = 0;
    this->PairedByPosition = 0;
    return Status::Aborted();
  };

  // 1. bucket every face by its smallest point id (counting sort): O(n + np)
  std::vector<Index> offsets(np + 1, 0);
  for (Index t = 0; t < n; ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      Index lo, mi, hi;
      SortedTriple(
        this->FacePoint(t, i, 0), this->FacePoint(t, i, 1), this->FacePoint(t, i, 2), lo, mi, hi);
      ++offsets[lo + 1];
    }
  }
  for (Index p = 0; p < np; ++p)
  {
    offsets[p + 1] += offsets[p];
  }
  if (progress && !progress->Progress(0.2))
  {
    return aborted();
  }
  std::vector<FaceEntry> entries(4 * n);
  {
    std::vector<Index> cursor(offsets.begin(), offsets.end() - 1);
    for (Index t = 0; t < n; ++t)
    {
      for (int i = 0; i < 4; ++i)
      {
        Index lo, mi, hi;
        SortedTriple(
          this->FacePoint(t, i, 0), this->FacePoint(t, i, 1), this->FacePoint(t, i, 2), lo, mi, hi);
        entries[cursor[lo]++] = { mi, hi, 4 * t + i };
      }
    }
  }
  if (progress && !progress->Progress(0.5))
  {
    return aborted();
  }

  // 2. inside each bucket (a few dozen faces) sort by the two other ids and pair equal runs
  std::atomic<Index> nonManifoldTotal{ 0 };
  Index* nbr = this->NeighborTable.data();
  std::int8_t* nbrFace = this->NeighborFaceTable.data();
  ParallelFor(
    np,
    [&](Index begin, Index end) {
      Index nonManifold = 0;
      for (Index p = begin; p < end; ++p)
      {
        FaceEntry* b = entries.data() + offsets[p];
        FaceEntry* e = entries.data() + offsets[p + 1];
        if (e - b < 2)
        {
          continue;
        }
        std::sort(b, e, [](const FaceEntry& x, const FaceEntry& y) {
          return x.mid < y.mid ||
            (x.mid == y.mid && (x.max < y.max || (x.max == y.max && x.face < y.face)));
        });
        for (FaceEntry* r = b; r < e;)
        {
          FaceEntry* s = r + 1;
          while (s < e && s->mid == r->mid && s->max == r->max)
          {
            ++s;
          }
          const Index run = s - r;
          if (run == 2 && r[0].face / 4 == r[1].face / 4)
          {
            // a cell repeating a point id has two identical faces: never pair a cell with itself
            ++nonManifold;
            nbrFace[r[0].face] = -2;
            nbrFace[r[1].face] = -2;
          }
          else if (run == 2)
          {
            nbr[r[0].face] = r[1].face / 4;
            nbrFace[r[0].face] = std::int8_t(r[1].face % 4);
            nbr[r[1].face] = r[0].face / 4;
            nbrFace[r[1].face] = std::int8_t(r[0].face % 4);
          }
          else if (run > 2)
          {
            ++nonManifold;
            for (FaceEntry* q = r; q < s; ++q)
            {
              nbrFace[q->face] = -2; // marks a non-manifold face: unpaired, not boundary
            }
          }
          r = s;
        }
      }
      nonManifoldTotal += nonManifold;
    },
    8192);
  this->NonManifoldFaces = nonManifoldTotal.load();
  this->PairedByPosition = 0;
  if (this->Matching == FaceMatching::ByPosition)
  {
    this->NonManifoldFaces += this->PairOpenFacesByPosition();
  }
  if (progress && !progress->Progress(0.9))
  {
    return aborted();
  }

  // 3. boundary list, in cell order
  for (Index f = 0; f < 4 * n; ++f)
  {
    if (nbr[f] == NoNeighbor && nbrFace[f] == -1)
    {
      this->Boundary.push_back({ f / 4, int(f % 4) });
    }
  }
  if (this->NonManifoldFaces > 0)
  {
    return Status::Warn(std::to_string(this->NonManifoldFaces) +
      " non-manifold faces (a triangle shared by more than two cells); they were left unpaired");
  }
  return Status::Ok();
}

void TetMesh::SetFaceMatching(FaceMatching matching)
{
  if (matching != this->Matching)
  {
    this->Matching = matching;
    this->NeighborTable.clear();
    this->NeighborFaceTable.clear();
    this->Boundary.clear();
    this->NonManifoldFaces = 0;
    this->PairedByPosition = 0;
  }
}

namespace
{
/// A hash of a point's exact coordinates (-0 counted as +0, so that equal coordinates hash alike).
inline std::uint64_t PositionHash(const glm::dvec3& x)
{
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int c = 0; c < 3; ++c)
  {
    const double v = x[c] + 0.0; // -0.0 + 0.0 = +0.0
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h ^= bits + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
  }
  return h;
}
} // namespace

Index TetMesh::PairOpenFacesByPosition()
{
  const Index n = this->NumberOfCells();
  const Index np = this->NumberOfPoints();
  Index* nbr = this->NeighborTable.data();
  std::int8_t* nbrFace = this->NeighborFaceTable.data();
  std::vector<Index> open;
  for (Index f = 0; f < 4 * n; ++f)
  {
    if (nbr[f] == NoNeighbor && nbrFace[f] == -1)
    {
      open.push_back(f);
    }
  }
  if (open.size() < 2)
  {
    return 0;
  }

  // representatives: the smallest id among the open faces' points at the same (finite)
  // coordinates; exact equality, as gum::CleanTetrahedra merges points. The points are entered
  // in increasing id into a hash table of their coordinates (open addressing, O(1) expected per
  // point), so the first id found at a position is the smallest.
  std::vector<std::uint8_t> seen(std::size_t(np), 0);
  Index candidates = 0;
  for (const Index f : open)
  {
    for (int j = 0; j < 3; ++j)
    {
      std::uint8_t& s = seen[std::size_t(this->FacePoint(f / 4, int(f % 4), j))];
      candidates += s == 0;
      s = 1;
    }
  }
  std::size_t capacity = 16;
  while (capacity < 2 * std::size_t(candidates))
  {
    capacity *= 2;
  }
  std::vector<Index> table(capacity, -1);
  std::vector<Index> representative;
  for (Index p = 0; p < np; ++p)
  {
    if (!seen[std::size_t(p)])
    {
      continue;
    }
    const glm::dvec3 x = this->Point(p);
    if (!(std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z)))
    {
      continue;
    }
    std::size_t slot = std::size_t(PositionHash(x)) & (capacity - 1);
    while (table[slot] >= 0 && this->Point(table[slot]) != x)
    {
      slot = (slot + 1) & (capacity - 1);
    }
    if (table[slot] < 0)
    {
      table[slot] = p;
    }
    else
    {
      if (representative.empty())
      {
        representative.resize(std::size_t(np));
        for (Index q = 0; q < np; ++q)
        {
          representative[std::size_t(q)] = q;
        }
      }
      representative[std::size_t(p)] = table[slot];
    }
  }
  if (representative.empty())
  {
    return 0; // no two open faces can coincide
  }
  table = std::vector<Index>();
  seen = std::vector<std::uint8_t>();

  // pair open faces with the same three representatives, as step 2 pairs ids: bucketed by the
  // smallest representative (counting sort, O(b + np)), each bucket sorted by the other two
  struct OpenFace
  {
    Index mi, hi, face;
  };
  const auto triple = [this, &representative](Index f, Index& lo, Index& mi, Index& hi) {
    SortedTriple(representative[std::size_t(this->FacePoint(f / 4, int(f % 4), 0))],
      representative[std::size_t(this->FacePoint(f / 4, int(f % 4), 1))],
      representative[std::size_t(this->FacePoint(f / 4, int(f % 4), 2))], lo, mi, hi);
  };
  std::vector<Index> offsets(std::size_t(np) + 1, 0);
  for (const Index f : open)
  {
    Index lo, mi, hi;
    triple(f, lo, mi, hi);
    ++offsets[std::size_t(lo) + 1];
  }
  for (Index p = 0; p < np; ++p)
  {
    offsets[std::size_t(p) + 1] += offsets[std::size_t(p)];
  }
  std::vector<OpenFace> bucketed(open.size());
  {
    std::vector<Index> cursor(offsets.begin(), offsets.end() - 1);
    for (const Index f : open)
    {
      Index lo, mi, hi;
      triple(f, lo, mi, hi);
      bucketed[std::size_t(cursor[std::size_t(lo)]++)] = { mi, hi, f };
    }
  }
  open = std::vector<Index>();
  representative = std::vector<Index>();
  Index nonManifold = 0;
  for (Index p = 0; p < np; ++p)
  {
    OpenFace* b = bucketed.data() + offsets[std::size_t(p)];
    OpenFace* e = bucketed.data() + offsets[std::size_t(p) + 1];
    if (e - b < 2)
    {
      continue;
    }
    std::sort(b, e, [](const OpenFace& x, const OpenFace& y) {
      return x.mi < y.mi || (x.mi == y.mi && (x.hi < y.hi || (x.hi == y.hi && x.face < y.face)));
    });
    for (OpenFace* r = b; r < e;)
    {
      OpenFace* q = r + 1;
      while (q < e && q->mi == r->mi && q->hi == r->hi)
      {
        ++q;
      }
      const Index run = Index(q - r);
      if (run == 2 && r[0].face / 4 != r[1].face / 4)
      {
        const Index a = r[0].face, c = r[1].face;
        nbr[a] = c / 4;
        nbrFace[a] = std::int8_t(c % 4);
        nbr[c] = a / 4;
        nbrFace[c] = std::int8_t(a % 4);
        this->PairedByPosition += 2;
      }
      else if (run >= 2)
      {
        // more than two coincident faces, or one cell with two: unpaired, not boundary (step 2)
        ++nonManifold;
        for (OpenFace* x = r; x < q; ++x)
        {
          nbrFace[x->face] = -2;
        }
      }
      r = q;
    }
  }
  return nonManifold;
}

void TetMesh::BuildVertexCells()
{
  const Index n = this->NumberOfCells();
  const Index np = this->NumberOfPoints();
  this->VertexCellOffsets.assign(np + 1, 0);
  for (Index t = 0; t < n; ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      ++this->VertexCellOffsets[this->TetsView.Vertex(t, k) + 1];
    }
  }
  for (Index p = 0; p < np; ++p)
  {
    this->VertexCellOffsets[p + 1] += this->VertexCellOffsets[p];
  }
  this->VertexCellList.resize(4 * n);
  std::vector<Index> cursor(this->VertexCellOffsets.begin(), this->VertexCellOffsets.end() - 1);
  for (Index t = 0; t < n; ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      const Index v = this->TetsView.Vertex(t, k);
      // a cell listing the same point twice (degenerate) is listed once
      if (k > 0)
      {
        bool seen = false;
        for (int j = 0; j < k; ++j)
        {
          seen = seen || this->TetsView.Vertex(t, j) == v;
        }
        if (seen)
        {
          continue;
        }
      }
      this->VertexCellList[cursor[v]++] = t;
    }
  }
  // compact the gaps left by repeated points (rare; only degenerate cells)
  Index write = 0;
  Index begin = 0;
  for (Index p = 0; p < np; ++p)
  {
    const Index end = cursor[p];
    const Index start = begin;
    begin = this->VertexCellOffsets[p + 1];
    this->VertexCellOffsets[p] = write;
    for (Index q = start; q < end; ++q)
    {
      this->VertexCellList[write++] = this->VertexCellList[q];
    }
  }
  this->VertexCellOffsets[np] = write;
  this->VertexCellList.resize(write);
}

std::vector<std::int8_t> TetMesh::ComputeOrientations() const
{
  const Index n = this->NumberOfCells();
  std::vector<std::int8_t> o(n);
  ParallelFor(n, [&](Index b, Index e) {
    for (Index t = b; t < e; ++t)
    {
      o[t] = std::int8_t(Orient3D(this->CellPoint(t, 0), this->CellPoint(t, 1),
        this->CellPoint(t, 2), this->CellPoint(t, 3)));
    }
  });
  return o;
}

double TetMesh::SignedVolume(Index t) const
{
  return gum::SignedVolume(
    this->CellPoint(t, 0), this->CellPoint(t, 1), this->CellPoint(t, 2), this->CellPoint(t, 3));
}

void TetMesh::BuildFaceNormals()
{
  const Index n = this->NumberOfCells();
  this->Normals.assign(4 * n, glm::dvec3(0.0));
  ParallelFor(n, [&](Index b, Index e) {
    for (Index t = b; t < e; ++t)
    {
      glm::dvec3 p[4];
      for (int k = 0; k < 4; ++k)
      {
        p[k] = this->CellPoint(t, k);
      }
      for (int i = 0; i < 4; ++i)
      {
        const glm::dvec3& a = p[FaceVertex[i][0]];
        glm::dvec3 nrm = glm::cross(p[FaceVertex[i][1]] - a, p[FaceVertex[i][2]] - a);
        const double side = glm::dot(nrm, p[OppositeVertex[i]] - a);
        const double len = glm::length(nrm);
        if (len == 0.0 || side == 0.0 || !std::isfinite(len))
        {
          continue; // degenerate: (0,0,0)
        }
        this->Normals[4 * t + i] = (side > 0.0 ? -nrm : nrm) / len;
      }
    }
  });
}

bool LinearGradient(const glm::dvec3 p[4], const double s[4], glm::dvec3& g)
{
  const glm::dvec3 e1 = p[1] - p[0];
  const glm::dvec3 e2 = p[2] - p[0];
  const glm::dvec3 e3 = p[3] - p[0];
  const glm::dvec3 c23 = glm::cross(e2, e3);
  const double det = glm::dot(e1, c23);
  if (det == 0.0 || !std::isfinite(det))
  {
    g = glm::dvec3(0.0);
    return false;
  }
  // rows of M are e1, e2, e3; M g = ds  =>  g = (ds1 (e2 x e3) + ds2 (e3 x e1) + ds3 (e1 x e2)) / det
  g = ((s[1] - s[0]) * c23 + (s[2] - s[0]) * glm::cross(e3, e1) +
        (s[3] - s[0]) * glm::cross(e1, e2)) /
    det;
  return true;
}

Status TetMesh::BuildLinearFunctions(const ScalarView& scalars)
{
  const Index n = this->NumberOfCells();
  if (scalars.Size() != this->NumberOfPoints())
  {
    return Status::Error("the scalar array has " + std::to_string(scalars.Size()) +
      " values but the mesh has " + std::to_string(this->NumberOfPoints()) + " points");
  }
  this->Gradients.assign(n, glm::dvec3(0.0));
  this->Offsets.assign(n, 0.0);
  Index nDegenerate = 0, nNonFinite = 0;
  for (Index t = 0; t < n; ++t)
  {
    glm::dvec3 p[4];
    double s[4];
    bool finite = true;
    for (int k = 0; k < 4; ++k)
    {
      p[k] = this->CellPoint(t, k);
      s[k] = scalars[this->TetsView.Vertex(t, k)];
      finite = finite && std::isfinite(s[k]);
    }
    if (!finite)
    {
      ++nNonFinite;
      this->Offsets[t] = std::nan("");
      continue;
    }
    glm::dvec3 g;
    if (!LinearGradient(p, s, g))
    {
      ++nDegenerate;
      this->Offsets[t] = 0.25 * s[0] + 0.25 * s[1] + 0.25 * s[2] + 0.25 * s[3]; // no overflow
      continue;
    }
    this->Gradients[t] = g;
    this->Offsets[t] = s[0] - glm::dot(g, p[0]);
  }
  Status st;
  if (nDegenerate)
  {
    st.AddWarning(std::to_string(nDegenerate) + " degenerate cells got a zero gradient");
  }
  if (nNonFinite)
  {
    st.AddWarning(std::to_string(nNonFinite) +
      " cells have a NaN or infinite vertex scalar: zero gradient, NaN offset");
  }
  return st;
}

std::size_t TetMesh::MemoryInBytes() const
{
  return this->NeighborTable.capacity() * sizeof(Index) + this->NeighborFaceTable.capacity() +
    this->Boundary.capacity() * sizeof(FaceRef) +
    (this->VertexCellOffsets.capacity() + this->VertexCellList.capacity()) * sizeof(Index) +
    this->Normals.capacity() * sizeof(glm::dvec3) +
    this->Gradients.capacity() * sizeof(glm::dvec3) + this->Offsets.capacity() * sizeof(double);
}

} // namespace gum
