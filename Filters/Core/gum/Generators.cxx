// SPDX-License-Identifier: BSD-3-Clause
#include "gum/Generators.h"

#include "gum/Parallel.h"
#include "gum/Predicates.h"
#include "gum/SplitMix64.h"
#include "gum/Tetrahedralize.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace gum
{
namespace
{
constexpr Index MaximumCells = 20000000;
constexpr double MaximumJitter = 0.25;
constexpr double Pi = 3.14159265358979323846;

// ---- random numbers (gum::SplitMix64) ------------------------------------------------------------

/// A random point of the closed unit ball (rejection from the cube), from the stream of point p.
glm::dvec3 RandomInBall(std::uint64_t seed, Index p)
{
  // decorrelate the per-point streams: a first splitmix64 step over (seed, p)
  SplitMix64 mix(seed ^ (std::uint64_t(p) * 0xD1B54A32D192ED03ull));
  SplitMix64 rng(mix.Next());
  for (;;)
  {
    const glm::dvec3 v(rng.NextSigned(), rng.NextSigned(), rng.NextSigned());
    if (glm::dot(v, v) <= 1.0)
    {
      return v;
    }
  }
}

// ---- options ----------------------------------------------------------------------------------

struct Settings
{
  Index targetCells;
  std::uint64_t seed;
  double jitter;
};

/// Clamps the options into their documented ranges; a clamped value adds a warning to status.
Settings Normalize(const GeneratorOptions& options, Status& status)
{
  Settings s{ options.targetCells, options.seed, options.jitter };
  if (s.targetCells < 1 || s.targetCells > MaximumCells)
  {
    s.targetCells = std::clamp<Index>(s.targetCells, 1, MaximumCells);
    status.AddWarning("targetCells " + std::to_string(options.targetCells) +
      " is outside [1, 20000000]; using " + std::to_string(s.targetCells));
  }
  if (!(s.jitter >= 0.0 && s.jitter <= MaximumJitter)) // also catches NaN
  {
    s.jitter = std::isnan(s.jitter) ? 0.0 : std::clamp(s.jitter, 0.0, MaximumJitter);
    status.AddWarning("jitter " + std::to_string(options.jitter) + " is outside [0, 0.25]; using " +
      std::to_string(s.jitter));
  }
  return s;
}

// ---- alternating five-tet split ---------------------------------------------------------------

/// Corners of a hexahedron in VTK order, as offsets along the block's three index directions.
constexpr int HexCorner[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
  { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };

/**
 * The two five-tet splits of a hexahedron: a central tet on the four corners of one local
 * parity plus the four corner tets cut off it. An "even" cell (i + j + k even) uses the even
 * local corners, an "odd" cell the odd ones, so every face diagonal joins two points of even
 * *global* parity and face neighbours always agree. Each tet is ordered to be positive in the
 * reference cube (a right-handed block).
 */
struct FiveSplit
{
  std::array<std::array<int, 4>, 5> tets[2];

  FiveSplit()
    : tets{ { { { 0, 2, 5, 7 }, { 1, 0, 2, 5 }, { 3, 0, 2, 7 }, { 4, 0, 5, 7 }, { 6, 2, 5, 7 } } },
        { { { 1, 3, 4, 6 }, { 0, 1, 3, 4 }, { 2, 1, 3, 6 }, { 5, 1, 4, 6 }, { 7, 3, 4, 6 } } } }
  {
    for (auto& split : this->tets)
    {
      for (auto& t : split)
      {
        const glm::dvec3 p[4] = { Reference(t[0]), Reference(t[1]), Reference(t[2]),
          Reference(t[3]) };
        if (glm::dot(glm::cross(p[1] - p[0], p[2] - p[0]), p[3] - p[0]) < 0.0)
        {
          std::swap(t[2], t[3]);
        }
      }
    }
  }
  static glm::dvec3 Reference(int corner)
  {
    return { double(HexCorner[corner][0]), double(HexCorner[corner][1]),
      double(HexCorner[corner][2]) };
  }
};

const FiveSplit& FiveSplitTables()
{
  static const FiveSplit tables;
  return tables;
}

/**
 * Appends the five tets of one hexahedron (point ids in VTK hex order). odd: parity of the
 * cell's index sum. leftHanded: the block's index directions map to a left-handed frame in space,
 * so every tet gets two vertices swapped.
 */
void EmitFiveTets(const Index ids[8], bool odd, bool leftHanded, std::vector<std::int64_t>& tets)
{
  for (const std::array<int, 4>& t : FiveSplitTables().tets[odd ? 1 : 0])
  {
    tets.push_back(ids[t[0]]);
    tets.push_back(ids[t[leftHanded ? 2 : 1]]);
    tets.push_back(ids[t[leftHanded ? 1 : 2]]);
    tets.push_back(ids[t[3]]);
  }
}

// ---- jitter -----------------------------------------------------------------------------------

/**
 * Moves every point with movable[p] != 0 by a random vector of length at most jitter * spacing(p),
 * from its own random stream (seed, p), so the result does not depend on the order of work. The
 * local spacing is the shortest edge at p, but at most twice the smallest altitude of a cell at p:
 * with jitter <= 0.25 a vertex and the opposite face then close in by at most about one altitude
 * even in thin cells (the trefoil's O-grid corners); in the cube-shaped voxels the shortest edge
 * is the smaller of the two. Then, as a guarantee rather than a hope, any cell that is no longer
 * strictly positive (exact Orient3D) gets its four points put back; this repeats until no point
 * moves back any more (so with a valid unjittered mesh no non-positive cell is left).
 */
void JitterPoints(
  TetMeshData& mesh, const std::vector<char>& movable, std::uint64_t seed, double jitter)
{
  if (jitter <= 0.0)
  {
    return;
  }
  const Index np = mesh.NumberOfPoints();
  const Index nc = mesh.NumberOfCells();
  std::vector<double>& xyz = mesh.points;
  const std::vector<std::int64_t>& tets = mesh.tets;
  auto point = [&xyz](Index p) { return glm::dvec3(xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2]); };

  std::vector<double> spacing(std::size_t(np), std::numeric_limits<double>::infinity());
  for (Index t = 0; t < nc; ++t)
  {
    const std::int64_t* v = tets.data() + 4 * t;
    const glm::dvec3 p[4] = { point(v[0]), point(v[1]), point(v[2]), point(v[3]) };
    const double volume6 = glm::dot(glm::cross(p[1] - p[0], p[2] - p[0]), p[3] - p[0]);
    double altitude = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k)
    {
      const glm::dvec3& a = p[(k + 1) % 4];
      const double area2 = glm::length(glm::cross(p[(k + 2) % 4] - a, p[(k + 3) % 4] - a));
      altitude = std::min(altitude, std::abs(volume6) / area2); // 3 V / area
    }
    for (int a = 0; a < 4; ++a)
    {
      spacing[v[a]] = std::min(spacing[v[a]], 2.0 * altitude);
      for (int b = a + 1; b < 4; ++b)
      {
        const double length = glm::length(p[a] - p[b]);
        spacing[v[a]] = std::min(spacing[v[a]], length);
        spacing[v[b]] = std::min(spacing[v[b]], length);
      }
    }
  }

  const std::vector<double> original = xyz;
  ParallelFor(np, [&](Index begin, Index end) {
    for (Index p = begin; p < end; ++p)
    {
      if (!movable[p] || !std::isfinite(spacing[p]))
      {
        continue;
      }
      const glm::dvec3 d = RandomInBall(seed, p) * (jitter * spacing[p]);
      xyz[3 * p] += d.x;
      xyz[3 * p + 1] += d.y;
      xyz[3 * p + 2] += d.z;
    }
  });

  std::vector<char> bad(std::size_t(nc), 0);
  for (;;)
  {
    ParallelFor(nc, [&](Index begin, Index end) {
      for (Index t = begin; t < end; ++t)
      {
        const std::int64_t* v = tets.data() + 4 * t;
        bad[t] = Orient3D(point(v[0]), point(v[1]), point(v[2]), point(v[3])) <= 0 ? 1 : 0;
      }
    });
    bool restored = false; // stop once nothing changes (even if a cell was bad to begin with)
    for (Index t = 0; t < nc; ++t)
    {
      if (!bad[t])
      {
        continue;
      }
      for (int k = 0; k < 4; ++k)
      {
        const std::int64_t p = tets[4 * t + k];
        for (int c = 0; c < 3; ++c)
        {
          restored = restored || xyz[3 * p + c] != original[3 * p + c];
          xyz[3 * p + c] = original[3 * p + c];
        }
      }
    }
    if (!restored)
    {
      return;
    }
  }
}

// ---- trefoil ----------------------------------------------------------------------------------

constexpr double TubeRadius = 0.35;

glm::dvec3 TrefoilPoint(double t)
{
  return { std::sin(t) + 2.0 * std::sin(2.0 * t), std::cos(t) - 2.0 * std::cos(2.0 * t),
    -std::sin(3.0 * t) };
}

glm::dvec3 TrefoilDerivative(double t)
{
  return { std::cos(t) + 4.0 * std::cos(2.0 * t), -std::sin(t) + 4.0 * std::sin(2.0 * t),
    -3.0 * std::cos(3.0 * t) };
}

/// Position and frame (T, N, B right-handed) of one cross-section of the tube.
struct Slice
{
  double t;
  double speed; ///< |c'(t)|
  glm::dvec3 centre, tangent, normal, binormal;
};

namespace
{
/// One cross-section of the trefoil tube: q x q core cells, `layers` rings of `around` points.
struct TubeSection
{
  Index q = 2, layers = 0, around = 8, corePoints = 9, slicePoints = 9;
  std::vector<Index> walk;     ///< core boundary walk: position a -> core point id
  std::vector<double> section; ///< cross-section coordinates (x along N, y along B) per point
  std::vector<char> onSurface; ///< per point of the section: on the tube's surface
};

/// The cross-section's points: the core grid, then the rings blending from the core's
/// boundary to the circle (or, without rings, the core's boundary on the circle).
void BuildTubeSection(double coreHalfWidth, TubeSection& ts)
{
  const Index q = ts.q, layers = ts.layers, around = ts.around;
  const Index corePoints = ts.corePoints, slicePoints = ts.slicePoints;
  // core boundary walk: position a -> core point id
  ts.walk.assign(static_cast<std::size_t>(around), 0);
  std::vector<Index>& walk = ts.walk;
  for (Index a = 0; a < around; ++a)
  {
    Index u, v;
    if (a < q)
    {
      u = a, v = 0;
    }
    else if (a < 2 * q)
    {
      u = q, v = a - q;
    }
    else if (a < 3 * q)
    {
      u = 3 * q - a, v = q;
    }
    else
    {
      u = 0, v = 4 * q - a;
    }
    walk[a] = u + (q + 1) * v;
  }

  // cross-section coordinates (x along N, y along B) of one slice
  ts.section.assign(static_cast<std::size_t>(2 * slicePoints), 0.0);
  std::vector<double>& section = ts.section;
  for (Index v = 0; v <= q; ++v)
  {
    for (Index u = 0; u <= q; ++u)
    {
      const Index p = u + (q + 1) * v;
      section[2 * p] = coreHalfWidth * (-1.0 + 2.0 * double(u) / double(q));
      section[2 * p + 1] = coreHalfWidth * (-1.0 + 2.0 * double(v) / double(q));
    }
  }
  // the surface: ring L, or the core's boundary when there is no annulus
  ts.onSurface.assign(static_cast<std::size_t>(slicePoints), 0);
  std::vector<char>& onSurface = ts.onSurface;
  if (layers == 0)
  {
    for (Index a = 0; a < around; ++a)
    {
      const double angle = 1.25 * Pi + 2.0 * Pi * double(a) / double(around);
      section[2 * walk[a]] = TubeRadius * std::cos(angle);
      section[2 * walk[a] + 1] = TubeRadius * std::sin(angle);
      onSurface[walk[a]] = 1;
    }
  }
  else
  {
    std::fill(onSurface.begin() + corePoints + (layers - 1) * around, onSurface.end(), 1);
  }
  for (Index r = 1; r <= layers; ++r)
  {
    const double w = double(r) / double(layers);
    for (Index a = 0; a < around; ++a)
    {
      const double angle = 1.25 * Pi + 2.0 * Pi * double(a) / double(around);
      const Index p = corePoints + (r - 1) * around + a;
      const Index b = walk[a];
      section[2 * p] = (1.0 - w) * section[2 * b] + w * TubeRadius * std::cos(angle);
      section[2 * p + 1] = (1.0 - w) * section[2 * b + 1] + w * TubeRadius * std::sin(angle);
    }
  }
}

/// The cells: every core hexahedron (i, u, v) and annulus hexahedron (i, a, r) of each slice,
/// five tets each (EmitFiveTets, alternating by the parity of the index sum).
void EmitTubeCells(const TubeSection& ts, Index slices, std::vector<std::int64_t>& tets)
{
  const Index q = ts.q, layers = ts.layers, around = ts.around;
  const Index corePoints = ts.corePoints, slicePoints = ts.slicePoints;
  const std::vector<Index>& walk = ts.walk;
  Index ids[8];
  for (Index i = 0; i < slices; ++i)
  {
    // core hexes
    for (Index v = 0; v < q; ++v)
    {
      for (Index u = 0; u < q; ++u)
      {
        for (int c = 0; c < 8; ++c)
        {
          const Index slice = (i + HexCorner[c][0]) % slices;
          ids[c] = slice * slicePoints + (u + HexCorner[c][1]) + (q + 1) * (v + HexCorner[c][2]);
        }
        EmitFiveTets(ids, ((i + u + v) & 1) != 0, false, tets);
      }
    }
    // annulus hexes
    for (Index r = 0; r < layers; ++r)
    {
      for (Index a = 0; a < around; ++a)
      {
        for (int c = 0; c < 8; ++c)
        {
          const Index slice = (i + HexCorner[c][0]) % slices;
          const Index position = (a + HexCorner[c][1]) % around;
          const Index ring = r + HexCorner[c][2];
          const Index local =
            ring == 0 ? walk[position] : corePoints + (ring - 1) * around + position;
          ids[c] = slice * slicePoints + local;
        }
        EmitFiveTets(ids, ((i + a + r) & 1) != 0, true, tets);
      }
    }
  }
}

} // namespace

/**
 * The frame is the fixed axis z projected onto the normal plane: N = normalize(z - (z.T) T),
 * B = T x N. It is smooth and periodic because the tangent of this trefoil never comes within
 * 45 degrees of +-z: |T_z| = 3|cos 3t| / |c'| and |c'_xy|^2 = 17 + 8 cos 3t >= 9 >= (c'_z)^2,
 * so |z - (z.T) T| >= sin 45 deg. No holonomy correction is needed, the frame closes by itself.
 */
Slice MakeSlice(double t)
{
  Slice s;
  s.t = t;
  s.centre = TrefoilPoint(t);
  const glm::dvec3 d = TrefoilDerivative(t);
  s.speed = glm::length(d);
  s.tangent = d / s.speed;
  s.normal = glm::normalize(glm::dvec3(0.0, 0.0, 1.0) - s.tangent.z * s.tangent);
  s.binormal = glm::cross(s.tangent, s.normal);
  return s;
}

} // namespace

// ---- SphereDistance ---------------------------------------------------------------------------

Status GenerateSphereDistance(const GeneratorOptions& options, TetMeshData& out)
{
  out = TetMeshData();
  Status status;
  const Settings s = Normalize(options, status);

  // n^3 hexes of 5 tets: the n closest to the target on a log scale
  Index n = std::max<Index>(1, Index(std::cbrt(double(s.targetCells) / 5.0)));
  if (std::abs(std::log(5.0 * double((n + 1) * (n + 1) * (n + 1)) / double(s.targetCells))) <
    std::abs(std::log(5.0 * double(n * n * n) / double(s.targetCells))))
  {
    ++n;
  }
  const Index np1 = n + 1;
  const double h = 2.0 / double(n);
  out.points.resize(std::size_t(3 * np1 * np1 * np1));
  std::vector<char> movable(std::size_t(np1 * np1 * np1), 0);
  for (Index k = 0; k <= n; ++k)
  {
    for (Index j = 0; j <= n; ++j)
    {
      for (Index i = 0; i <= n; ++i)
      {
        const Index p = i + np1 * (j + np1 * k);
        // i == n gives exactly 1.0: the boundary stays on the cube
        out.points[3 * p] = i == n ? 1.0 : -1.0 + h * double(i);
        out.points[3 * p + 1] = j == n ? 1.0 : -1.0 + h * double(j);
        out.points[3 * p + 2] = k == n ? 1.0 : -1.0 + h * double(k);
        movable[p] = (i > 0 && i < n && j > 0 && j < n && k > 0 && k < n) ? 1 : 0;
      }
    }
  }
  const int dims[3] = { int(np1), int(np1), int(np1) };
  TetrahedralizeResult split;
  const Status st = TetrahedralizeStructured(
    PointView(out.points.data(), out.NumberOfPoints()), dims, HexSplit::Five, split);
  if (!st.HasResult())
  {
    out = TetMeshData();
    return Status::Error("the cube grid could not be split into tets: " + st.message);
  }
  out.tets = std::move(split.tets);
  JitterPoints(out, movable, s.seed, s.jitter);

  out.scalarName = "SphereDistance";
  out.scalars.resize(std::size_t(out.NumberOfPoints()));
  for (Index p = 0; p < out.NumberOfPoints(); ++p)
  {
    const glm::dvec3 x(out.points[3 * p], out.points[3 * p + 1], out.points[3 * p + 2]);
    out.scalars[p] = std::abs(glm::length(x) - 0.6);
  }
  return status;
}

// ---- TrefoilTube ------------------------------------------------------------------------------

/*
 * Layout. The cross-section is an "O-grid" so that the centre line is an ordinary grid point:
 *  - a core: a q x q square grid of half-width 0.45 R (points (u, v), u, v = 0..q);
 *  - an annulus of L layers (rings r = 0..L, M = 4q points a = 0..M-1 each, periodic in a): ring
 *    0 *is* the core's boundary walked counter-clockwise from the corner (0, 0), ring L lies on
 *    the circle of radius R at the angles 5pi/4 + 2 pi a / M (so corners match corners), and the
 *    rings in between blend linearly from the square to the circle.
 *  - below ~2.9 k tets the cross-section is just q = 2 with no annulus (L = 0): the core's eight
 *    boundary points go onto the circle, four kites around the centre line (the same octagon
 *    as q = 2, L = 1, with a third of the cells, so that the knot gets more slices).
 * Along the knot, N slices at t = 2 pi i / N, periodic in i. Every hexahedron (core: (i, u, v),
 * annulus: (i, a, r)) gets the alternating five-tet split by the parity of its index sum; all
 * face diagonals then join points of even index sum, which is consistent everywhere because
 *  - across the seam i = N -> 0: N is even;
 *  - across a = M -> 0: M = 4q is even;
 *  - between core and annulus: the walk position a of a core boundary point (u, v) has a = u + v
 *    modulo 2 (each step of the walk changes u + v by one and a starts at 0 on (0, 0)).
 * The core's (i, u, v) map to the right-handed (T, N, B); the annulus' (i, a, r) to the
 * left-handed (T, e_theta, e_r), whose tets get two vertices swapped.
 */
Status GenerateTrefoilTube(const GeneratorOptions& options, TetMeshData& out)
{
  out = TetMeshData();
  Status status;
  const Settings s = Normalize(options, status);

  // Sizes: 5 N (q^2 + 4 q L) tets with L = q / 2 layers (cross-section spacing ~0.9 R / q in
  // the core and ~0.55 R / L radially). The cells are about 3 times longer along the knot than
  // across (curve length 28.83, N ~ 30 q), which keeps the cross-section round at small sizes
  // (q = 4, a 16-gon, from 20 k tets on): 5 * 3 q^2 * 30 q = 450 q^3 tets. At least 48 slices
  // (24 for the smallest targets), so that consecutive cross-sections turn by < 30 degrees.
  const Index q = std::max<Index>(2, std::llround(std::cbrt(double(s.targetCells) / 450.0)));
  const Index fewSlices = 48;
  Index layers = std::max<Index>(1, std::llround(0.5 * double(q)));
  if (q == 2 && s.targetCells < 5 * (4 + 8) * fewSlices)
  {
    layers = 0;
  }
  const Index around = 4 * q;
  const Index crossCells = q * q + around * layers;
  const Index slices =
    std::max<Index>(24, 2 * std::llround(double(s.targetCells) / double(10 * crossCells)));
  const Index corePoints = (q + 1) * (q + 1);
  const Index slicePoints = corePoints + layers * around;
  const double coreHalfWidth = 0.45 * TubeRadius;

  TubeSection ts;
  ts.q = q;
  ts.layers = layers;
  ts.around = around;
  ts.corePoints = corePoints;
  ts.slicePoints = slicePoints;
  BuildTubeSection(coreHalfWidth, ts);
  const std::vector<double>& section = ts.section;
  const std::vector<char>& onSurface = ts.onSurface;

  const Index np = slices * slicePoints;
  out.points.resize(std::size_t(3 * np));
  std::vector<char> movable(std::size_t(np), 1);
  std::vector<Slice> frames(static_cast<std::size_t>(slices));
  for (Index i = 0; i < slices; ++i)
  {
    const Slice f = MakeSlice(2.0 * Pi * double(i) / double(slices));
    frames[i] = f;
    for (Index p = 0; p < slicePoints; ++p)
    {
      const glm::dvec3 x = f.centre + section[2 * p] * f.normal + section[2 * p + 1] * f.binormal;
      const Index g = i * slicePoints + p;
      out.points[3 * g] = x.x;
      out.points[3 * g + 1] = x.y;
      out.points[3 * g + 2] = x.z;
      movable[g] = onSurface[p] ? 0 : 1;
    }
  }

  out.tets.reserve(std::size_t(4 * 5 * slices * crossCells));
  EmitTubeCells(ts, slices, out.tets);
  JitterPoints(out, movable, s.seed, s.jitter);

  // TubeField from the final positions, in the frame of the point's own slice (exact without
  // jitter; with jitter, t is corrected to first order by the offset along the tangent)
  out.scalarName = "TubeField";
  out.scalars.resize(std::size_t(np));
  for (Index g = 0; g < np; ++g)
  {
    const Slice& f = frames[g / slicePoints];
    const glm::dvec3 d =
      glm::dvec3(out.points[3 * g], out.points[3 * g + 1], out.points[3 * g + 2]) - f.centre;
    const double along = glm::dot(d, f.tangent);
    const double radial = glm::length(d - along * f.tangent);
    const double t = f.t + along / f.speed;
    out.scalars[g] = radial / TubeRadius + 0.5 * (1.0 + std::sin(3.0 * t));
  }
  return status;
}

// ---- HeatSink ---------------------------------------------------------------------------------

namespace
{
// Feature coordinates; every one of them is a grid line, so the mask is exact at every size.
// Fins: thickness 0.4, gaps 0.5, flush with x = 0 and x = 4: [0, 0.4], [0.9, 1.3], ..., [3.6, 4].
constexpr double HeatSinkX[] = { 0.0, 0.4, 0.9, 1.3, 1.5, 1.8, 2.2, 2.5, 2.7, 3.1, 3.6, 4.0 };
constexpr double HeatSinkY[] = { 0.0, 1.5, 2.5, 4.0 };
constexpr double HeatSinkZ[] = { 0.0, 0.25, 0.75, 1.0, 3.0 };
constexpr int HeatSinkFins = 5;
constexpr double FinThickness = 0.4;
constexpr double FinPitch = 0.9;

/// Solid at a point strictly inside a voxel (its centre): base minus cavity, plus fins.
bool HeatSinkSolid(double x, double y, double z)
{
  if (z < 1.0)
  {
    const bool cavity = x > 1.5 && x < 2.5 && y > 1.5 && y < 2.5 && z > 0.25 && z < 0.75;
    return !cavity;
  }
  for (int f = 0; f < HeatSinkFins; ++f)
  {
    const double x0 = FinPitch * f;
    if (x > x0 && x < x0 + FinThickness)
    {
      return true;
    }
  }
  return false;
}

/// Divisions of every feature interval for the target spacing h (at least one each).
template <std::size_t N>
std::array<Index, N - 1> Divisions(const double (&breaks)[N], double h)
{
  std::array<Index, N - 1> d;
  for (std::size_t k = 0; k + 1 < N; ++k)
  {
    d[k] = std::max<Index>(1, std::llround((breaks[k + 1] - breaks[k]) / h));
  }
  return d;
}

/// Grid coordinates: every interval cut into its divisions; the breakpoints themselves exact.
template <std::size_t N>
std::vector<double> GridLines(const double (&breaks)[N], const std::array<Index, N - 1>& d)
{
  std::vector<double> lines;
  for (std::size_t k = 0; k + 1 < N; ++k)
  {
    for (Index m = 0; m < d[k]; ++m)
    {
      lines.push_back(breaks[k] + (breaks[k + 1] - breaks[k]) * double(m) / double(d[k]));
    }
  }
  lines.push_back(breaks[N - 1]);
  return lines;
}

Index HeatSinkSolidVoxels(double h)
{
  const auto dx = Divisions(HeatSinkX, h);
  const auto dy = Divisions(HeatSinkY, h);
  const auto dz = Divisions(HeatSinkZ, h);
  Index count = 0;
  for (std::size_t c = 0; c < dz.size(); ++c)
  {
    for (std::size_t b = 0; b < dy.size(); ++b)
    {
      for (std::size_t a = 0; a < dx.size(); ++a)
      {
        if (HeatSinkSolid(0.5 * (HeatSinkX[a] + HeatSinkX[a + 1]),
              0.5 * (HeatSinkY[b] + HeatSinkY[b + 1]), 0.5 * (HeatSinkZ[c] + HeatSinkZ[c + 1])))
        {
          count += dx[a] * dy[b] * dz[c];
        }
      }
    }
  }
  return count;
}
} // namespace

/*
 * The grid is rectilinear: its lines are all the feature coordinates (fin faces, cavity faces,
 * plate top), and every interval between two of them is cut into round(length / h) equal parts
 * (at least one), so the fins, plate and cavity are exact at every size and the voxels are
 * near-cubes of edge ~h once h is below the features (a single uniform spacing would have to
 * divide 0.25 and 0.1, i.e. h = 0.05 / m, which is ~1 M tets at m = 1). h is the value of the
 * scan h_k = 2 * 0.98^k whose tet count 5 * (solid voxels) is closest to the target on a log
 * scale; the coarsest mesh (every interval one voxel) has 555 tets.
 *
 * Temperature = exp(-(z / 1.5) * (1 + rho / 2)), rho = distance from the plate's vertical axis
 * (x, y) = (2, 2): exactly 1 on the bottom, decaying exponentially with height (length 1.5 on the
 * axis), and the farther from the centre the faster (at fixed z > 0 it decays exponentially in
 * rho, length 3 / z).
 */
Status GenerateHeatSink(const GeneratorOptions& options, TetMeshData& out)
{
  out = TetMeshData();
  Status status;
  const Settings s = Normalize(options, status);

  double bestH = 2.0;
  double bestError = std::numeric_limits<double>::infinity();
  double h = 2.0;
  for (int k = 0; k < 400; ++k, h *= 0.98)
  {
    const double error =
      std::abs(std::log(5.0 * double(HeatSinkSolidVoxels(h)) / double(s.targetCells)));
    if (error < bestError)
    {
      bestError = error;
      bestH = h;
    }
  }
  const std::vector<double> xs = GridLines(HeatSinkX, Divisions(HeatSinkX, bestH));
  const std::vector<double> ys = GridLines(HeatSinkY, Divisions(HeatSinkY, bestH));
  const std::vector<double> zs = GridLines(HeatSinkZ, Divisions(HeatSinkZ, bestH));
  const Index nx = Index(xs.size()), ny = Index(ys.size()), nz = Index(zs.size());
  const Index vx = nx - 1, vy = ny - 1, vz = nz - 1;

  std::vector<char> solid(static_cast<std::size_t>(vx * vy * vz));
  for (Index k = 0; k < vz; ++k)
  {
    for (Index j = 0; j < vy; ++j)
    {
      for (Index i = 0; i < vx; ++i)
      {
        solid[i + vx * (j + vy * k)] = HeatSinkSolid(
          0.5 * (xs[i] + xs[i + 1]), 0.5 * (ys[j] + ys[j + 1]), 0.5 * (zs[k] + zs[k + 1]));
      }
    }
  }
  auto isSolid = [&](Index i, Index j, Index k) {
    return i >= 0 && j >= 0 && k >= 0 && i < vx && j < vy && k < vz &&
      solid[i + vx * (j + vy * k)] != 0;
  };

  // compact numbering of the grid points used by solid voxels; interior = all 8 voxels solid
  std::vector<Index> id(std::size_t(nx * ny * nz), -1);
  std::vector<char> movable;
  Index np = 0;
  for (Index k = 0; k < nz; ++k)
  {
    for (Index j = 0; j < ny; ++j)
    {
      for (Index i = 0; i < nx; ++i)
      {
        int around = 0;
        for (int c = 0; c < 8; ++c)
        {
          around += isSolid(i - (c & 1), j - ((c >> 1) & 1), k - ((c >> 2) & 1)) ? 1 : 0;
        }
        if (around == 0)
        {
          continue;
        }
        id[i + nx * (j + ny * k)] = np++;
        out.points.insert(out.points.end(), { xs[i], ys[j], zs[k] });
        movable.push_back(around == 8 ? 1 : 0);
      }
    }
  }

  Index ids[8];
  for (Index k = 0; k < vz; ++k)
  {
    for (Index j = 0; j < vy; ++j)
    {
      for (Index i = 0; i < vx; ++i)
      {
        if (!solid[i + vx * (j + vy * k)])
        {
          continue;
        }
        for (int c = 0; c < 8; ++c)
        {
          const Index gi = i + HexCorner[c][0], gj = j + HexCorner[c][1], gk = k + HexCorner[c][2];
          ids[c] = id[gi + nx * (gj + ny * gk)];
        }
        EmitFiveTets(ids, ((i + j + k) & 1) != 0, false, out.tets);
      }
    }
  }
  JitterPoints(out, movable, s.seed, s.jitter);

  out.scalarName = "Temperature";
  out.scalars.resize(std::size_t(np));
  for (Index p = 0; p < np; ++p)
  {
    const double x = out.points[3 * p] - 2.0, y = out.points[3 * p + 1] - 2.0;
    const double z = out.points[3 * p + 2];
    out.scalars[p] = std::exp(-(z / 1.5) * (1.0 + 0.5 * std::sqrt(x * x + y * y)));
  }
  return status;
}

// ---- ThreeTetCycle ----------------------------------------------------------------------------

/*
 * Three long thin "sticks", a pinwheel of 120 degrees: the centre lines run along the sides of the
 * equilateral triangle V_k = (cos(90 + 120 k), sin(90 + 120 k)) deg, stick k from 0.5 before V_k
 * to 0.5 past V_{k+1}, rising from z = 0 at its tail to z = 1 at its head. Each stick is the tet
 * on a short horizontal edge at the tail (half-width 0.2, across the stick, z = 0) and a short
 * vertical edge at the head (z = 1 -+ 0.2). Near V_{k+1} stick k (at its head, z ~ 0.65..0.98)
 * passes over stick k + 1 (at its tail, z ~ 0.15..0.22): 0 over 1, 1 over 2, 2 over 0.
 */
Status GenerateThreeTetCycle(TetMeshData& out)
{
  out = TetMeshData();
  const double overhang = 0.5;
  const double halfWidth = 0.2;
  glm::dvec3 corner[3];
  for (int k = 0; k < 3; ++k)
  {
    const double angle = Pi * (0.5 + 2.0 * k / 3.0);
    corner[k] = glm::dvec3(std::cos(angle), std::sin(angle), 0.0);
  }
  for (int k = 0; k < 3; ++k)
  {
    const glm::dvec3 d = glm::normalize(corner[(k + 1) % 3] - corner[k]);
    const glm::dvec3 across(-d.y, d.x, 0.0);
    const glm::dvec3 tail = corner[k] - overhang * d;
    const glm::dvec3 head = corner[(k + 1) % 3] + overhang * d + glm::dvec3(0.0, 0.0, 1.0);
    glm::dvec3 p[4] = { tail - halfWidth * across, tail + halfWidth * across,
      head - glm::dvec3(0.0, 0.0, halfWidth), head + glm::dvec3(0.0, 0.0, halfWidth) };
    if (Orient3D(p[0], p[1], p[2], p[3]) < 0)
    {
      std::swap(p[2], p[3]);
    }
    for (int v = 0; v < 4; ++v)
    {
      out.points.insert(out.points.end(), { p[v].x, p[v].y, p[v].z });
      out.tets.push_back(4 * k + v);
      out.scalars.push_back(double(k));
    }
  }
  out.scalarName = "CellIndex";
  return Status::Ok();
}

// ---- by name ----------------------------------------------------------------------------------

Status GenerateByName(const std::string& name, const GeneratorOptions& options, TetMeshData& out)
{
  if (name == "SphereDistance")
  {
    return GenerateSphereDistance(options, out);
  }
  if (name == "TrefoilTube")
  {
    return GenerateTrefoilTube(options, out);
  }
  if (name == "HeatSink")
  {
    return GenerateHeatSink(options, out);
  }
  if (name == "ThreeTetCycle")
  {
    return GenerateThreeTetCycle(out);
  }
  out = TetMeshData();
  return Status::Error("unknown generator \"" + name +
    "\"; the valid names are SphereDistance, TrefoilTube, HeatSink and ThreeTetCycle");
}

} // namespace gum
