// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SortOracle.h
 * @brief Correctness oracle for visibility sorts: casts one ray per pixel, takes the true
 * front-to-back sequence of cells each ray meets (gum::RayWalker, re-entries into non-convex
 * meshes included), and counts the pixels whose compositing order a sort gets wrong (thesis
 * §4.3: a visibility ordering lists b before a whenever a obstructs b).
 *
 * **Violation.** For one pixel let c_1, ..., c_k be the cells its ray meets, front to back,
 * keeping only cells that are in the order being checked (imaginary or invisible cells are not
 * composited, so they cannot be composited wrongly) and whose segment is longer than
 * `minimumSegment` (a cell the ray only grazes adds nothing). A back-to-front order composites
 * c_i before c_j when c_i comes earlier in it. The pixel is **violated** when some pair
 * c_i, c_j (i < j, c_i nearer) is composited in the wrong relative order, i.e. c_i before c_j,
 * unless both cells belong to the same cyclic cluster (clusters are composited by an
 * order-independent method, thesis §4.4, and are exempt). Because cluster members are
 * contiguous in the order, giving every cluster member the position of its cluster makes this
 * "the positions along the ray are not non-increasing", which is decided by consecutive pairs
 * alone; `violatedPairs` counts the consecutive pairs out of order.
 *
 * **Rays** are gum::Camera::Ray through the pixel centres (every `pixelStride`-th pixel in x and
 * y). Perspective rays start at the eye (cells behind it are not seen and not checked);
 * orthographic rays are walked along the whole line, as the sorter treats the view direction.
 *
 * Typical use: Prepare once per mesh, Trace once per camera, Count once per order to compare.
 *
 * Test support: built into the static library gumCoreTestSupport, which the core tests and the
 * benchmarks link; it is not part of the shipped core (gumCore).
 */
#ifndef gum_SortOracle_h
#define gum_SortOracle_h

#include "gum/Camera.h"
#include "gum/RayWalker.h"
#include "gum/Status.h"
#include "gum/TetMesh.h"
#include "gum/VisibilitySort.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace gum
{

struct SortOracleOptions
{
  /// Trace every pixelStride-th pixel in x and in y. Unit: pixels. Default 1, range >= 1.
  int pixelStride = 1;
  /**
   * Segments at most this long are ignored (a ray grazing a cell). Unit: fraction of the mesh's
   * bounding-box diagonal. Default 1e-9, range [0, 1e-3].
   */
  double minimumSegment = 1e-9;
  /// Trace the rays on gum::NumberOfThreads() threads. Default true.
  bool parallel = true;
};

/// The true front-to-back cells met by the traced rays of one camera.
struct RayCellSequences
{
  int width = 0;              ///< traced columns
  int height = 0;             ///< traced rows
  int stride = 1;             ///< pixel stride used
  std::vector<Index> offsets; ///< width * height + 1 entries, row-major from the bottom row
  std::vector<Index> cells;   ///< cells of ray r: cells[offsets[r] .. offsets[r + 1])
  Index stuckWalks = 0;       ///< walks the walker could not finish (inconsistent meshes)
  Index NumberOfRays() const { return Index(this->width) * this->height; }
};

struct SortOracleReport
{
  Index pixels = 0;          ///< rays traced
  Index pixelsHit = 0;       ///< rays meeting at least one cell of the order
  Index pixelsOrdered = 0;   ///< rays meeting at least two (where the order matters)
  Index violatedPixels = 0;  ///< rays whose cells are composited in a wrong relative order
  Index violatedPairs = 0;   ///< consecutive met cells out of order, over all rays
  Index exemptPairs = 0;     ///< consecutive met cells in the same cyclic cluster
  Index skippedSegments = 0; ///< segments of cells not in the order (imaginary, invisible)
  Index stuckWalks = 0;      ///< from the walker: its result may be incomplete when > 0
  /// violatedPixels / pixelsHit (0 when nothing was hit).
  double ViolationRate() const
  {
    return this->pixelsHit ? double(this->violatedPixels) / double(this->pixelsHit) : 0.0;
  }
};

class SortOracle
{
public:
  /// @param mesh the mesh; it must outlive the oracle.
  explicit SortOracle(const TetMesh& mesh);
  ~SortOracle();

  /// Prepares the ray walker (errors: bad point ids, non-finite coordinates).
  Status Prepare(ProgressVisitor* progress = nullptr);

  /// The true cell sequences of the camera's pixels (camera.width x camera.height image).
  Status Trace(const Camera& camera, const SortOracleOptions& options, RayCellSequences& out,
    ProgressVisitor* progress = nullptr) const;

  /**
   * Counts the violations of an order against traced sequences.
   * @param order cell ids in compositing order (back to front, or front to back when
   *        `frontToBack`); cells absent from it are skipped; ids out of range give an Error
   * @param clusters cyclic clusters as ranges of `order` (exempt pairs)
   * @param violated optional: one flag per traced ray (1 = violated), for pictures
   */
  static Status Count(const RayCellSequences& sequences, Index numberOfCells,
    const std::vector<Index>& order, bool frontToBack, const std::vector<SortCluster>& clusters,
    SortOracleReport& report, std::vector<std::uint8_t>* violated = nullptr);

  /// Trace + Count for a sort result (direction from `frontToBack`).
  Status Check(const Camera& camera, const VisibilitySortResult& result, bool frontToBack,
    const SortOracleOptions& options, SortOracleReport& report) const;

  const RayWalker& Walker() const { return *this->TheWalker; }

private:
  const TetMesh& Mesh;
  std::unique_ptr<RayWalker> TheWalker;
  bool Prepared = false;
  double Diagonal = 0.0;
  glm::dvec3 Center{ 0.0 };
};

} // namespace gum

#endif
