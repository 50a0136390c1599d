// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Generators.h
 * @brief Reproducible synthetic tetrahedral meshes from the thesis (Figs. 3.3, 4.2, 4.3c, 4.21).
 *
 * Each generator is sized by a target number of tets (from 1 k to 20 M; the result is within a
 * factor of about 1.5 of the target) and reproducible from a seed: the same (target, seed,
 * jitter) always gives the same mesh, bit for bit, with the same compiler and maths library (the
 * generators use their own integer random generator, never std:: distributions, and are compiled
 * without fused multiply-adds; std::sin/cos/exp may differ between maths libraries). The seed drives an optional jitter of
 * interior points (a fraction of the local cell size, 0 = regular) that makes the meshes
 * "unpleasant" without inverting cells.
 *
 * Every mesh is conforming (face-matching), positively oriented (gum::Orient3D > 0 for every
 * cell) and carries one scalar per point.
 */
#ifndef gum_Generators_h
#define gum_Generators_h

#include "gum/Status.h"
#include "gum/TetMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace gum
{

/// An owning tetrahedral mesh: the output of generators and a convenient test fixture.
struct TetMeshData
{
  std::vector<double> points;     ///< xyz interleaved
  std::vector<std::int64_t> tets; ///< 4 point ids per cell
  std::vector<double> scalars;    ///< one value per point
  std::string scalarName;         ///< name for the scalar array
  Index NumberOfPoints() const { return Index(this->points.size() / 3); }
  Index NumberOfCells() const { return Index(this->tets.size() / 4); }
  /// A TetMesh view over this data (valid while this object lives and is not resized).
  TetMesh View() const
  {
    return TetMesh(PointView(this->points.data(), this->NumberOfPoints()),
      TetView(this->tets.data(), this->NumberOfCells()));
  }
};

struct GeneratorOptions
{
  Index targetCells =
    20000; ///< approximate number of tets, clamped to [1, 2e7] (three-tet cycle: ignored)
  std::uint64_t seed = 1; ///< drives the jitter
  double jitter = 0.0;    ///< interior point displacement, fraction of the local spacing, [0, 0.25]
};

/**
 * Thesis Fig. 3.3: the cube [-1, 1]^3 tetrahedralized (alternating five-tet split of a regular
 * grid); scalar "SphereDistance" = unsigned distance to the sphere of radius 0.6 centred at the
 * origin. Convex.
 */
Status GenerateSphereDistance(const GeneratorOptions& options, TetMeshData& out);

/**
 * Thesis Fig. 4.2: a tube around a trefoil knot (closed, periodic along the knot), built from
 * a structured (along x around x radial) grid whose cells are split into tets with matching
 * face diagonals (including across the seam where the tube closes). Non-convex, genus 1. Tube
 * radius 0.35 around the curve (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t). Scalar
 * "TubeField": radial distance from the knot's centre line divided by the tube radius
 * (0 on the curve, 1 on the surface) plus 0.5 * (1 + sin 3t) along the knot.
 */
Status GenerateTrefoilTube(const GeneratorOptions& options, TetMeshData& out);

/**
 * A heat-sink-like block (thesis Fig. 4.3c, Tables 4.1, 4.2: HeatSink): a base plate
 * [0, 4] x [0, 4] x [0, 1] with five fins (thickness 0.4, height 2, along y) on top, and a
 * closed cubic cavity [1.5, 2.5] x [1.5, 2.5] x [0.25, 0.75] inside the base (an internal void:
 * a second boundary component). Built from a voxel mask split into tets with the alternating
 * five-tet rule. Non-convex. Scalar "Temperature": 1 at the bottom (z = 0), decaying
 * exponentially with height and distance from the plate centre.
 */
Status GenerateHeatSink(const GeneratorOptions& options, TetMeshData& out);

/**
 * Williams' three-tetrahedron visibility cycle (thesis Fig. 4.21, §4.3): three disjoint
 * tetrahedra interlocked so that, seen along -z, each one is partly in front of the next (a
 * cyclic "in front of" relation that no back-to-front order satisfies). 3 cells, 12 points,
 * scalar "CellIndex" = 0, 1, 2 per tetrahedron (on its points).
 */
Status GenerateThreeTetCycle(TetMeshData& out);

/// Names accepted by GenerateByName: "SphereDistance", "TrefoilTube", "HeatSink", "ThreeTetCycle".
Status GenerateByName(const std::string& name, const GeneratorOptions& options, TetMeshData& out);

} // namespace gum

#endif
