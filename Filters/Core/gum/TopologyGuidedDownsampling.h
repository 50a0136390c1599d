// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TopologyGuidedDownsampling.h
 * @brief Topology-guided downsampling of uniform grids (thesis §5.2.2), with 2x2x2 averaging
 * and subsampling as options of the same code path.
 *
 * Each level replaces every disjoint 2x2x2 group of vertices (2x2 in 2D, 2 in 1D) by one
 * vertex. Method::Topology classifies the group's vertices on the current level (thesis
 * §5.2.1, gum/CriticalPoints.h; classification is redone on every level) and selects:
 *  1. classify every vertex, compute the group's average;
 *  2. no critical point: the average;
 *  3. exactly one critical point: its value;
 *  4. several saddles, no extremum: the saddle farthest (absolute difference) from the average;
 *  5. saddles and exactly one extremum: the extremum's value;
 *  6. otherwise (two or more extrema): the extremum farthest from the average.
 * Among equally far candidates the first in group order (x fastest, then y, then z) wins.
 *
 * **Global extrema** (gum's addition, option keepGlobalExtrema, on by default): rule 6 can drop
 * the global maximum or minimum of the data, when the same group holds another extremum farther
 * from the group's average (measured: 3 of 3 synthetic 40x36x30 volumes lose one within 4
 * levels). With the option, the group holding the level's global maximum (the largest value,
 * the highest index among equal values: the top of the tie-break order) or global minimum (the
 * smallest value, the lowest index) selects it — both kept if in different groups, otherwise the
 * one farther from the average — so every level has exactly the data range of the input.
 * Method::Average gives every coarse vertex the group's average, Method::Subsample the value
 * of the group's first vertex (lowest i, j, k; what vtkImageShrink3D's subsampling takes).
 *
 * **Odd dimensions**: smaller boundary groups (as the thesis's 2D example, "groups of four (or
 * less) vertices"): an axis of n points becomes ceil(n / 2) points; when n is odd the last group
 * along it holds one layer. An axis of 1 point stays 1 (2D images). The coarse grid has origin
 * origin + spacing / 2 and spacing 2 * spacing on every downsampled axis (the average of a full
 * group's positions, the same grid as 2x2x2 averaging); the coarse vertex of a one-layer group
 * therefore lies half a fine spacing beyond the fine grid's last layer.
 *
 * **Integer types**: the average is computed in double and rounded to the nearest integer
 * (halves away from zero); selected values are copied exactly.
 *
 * **NaN** (float types): NaN vertices are regular (never selected); the average skips them; a
 * group of NaNs only gives NaN. Subsampling copies whatever the first vertex holds.
 *
 * **Other point arrays** are carried through the *selection*: per coarse vertex, the position in
 * its group (group order) of the fine vertex whose value it took, or SelectedAverage where it is
 * the group's average (rule 2, Method::Average). CarryPointArray() then gives every coarse vertex
 * the selected fine vertex's tuple, or the component-wise average of the group's tuples (the same
 * rounding and NaN rule as the scalars), so a label or a second field stays with the value that
 * was chosen: topology rules and subsampling copy a vertex, averaging averages.
 *
 * Levels: a number of levels, or a target: stop when no axis has more points than the target
 * (and at most 30 levels); an axis of one point is never downsampled further. Every level is
 * computed from the previous one. Multithreaded (gum/Parallel.h), progress and abort through a
 * ProgressVisitor.
 */
#ifndef gum_TopologyGuidedDownsampling_h
#define gum_TopologyGuidedDownsampling_h

#include "gum/CriticalPoints.h"
#include "gum/ImageGrid.h"
#include "gum/Status.h"

#include <array>
#include <cstdint>
#include <vector>

namespace gum
{

enum class DownsamplingMethod
{
  Topology, ///< the six selection rules of thesis §5.2.2
  Average,  ///< 2x2x2 averaging (the thesis's baseline)
  Subsample ///< the first vertex of every group
};

struct DownsamplingOptions
{
  DownsamplingMethod method = DownsamplingMethod::Topology;
  Neighbourhood neighbourhood = Neighbourhood::Uniform; ///< link used to classify (Topology)
  int numberOfLevels = 1; ///< levels to compute, >= 1 (ignored when targetSize > 0)
  /// when > 0: downsample until no axis has more than targetSize points
  std::int64_t targetSize = 0;
  /// Topology: the groups holding the global maximum / minimum select them (see above)
  bool keepGlobalExtrema = true;
  int numberOfThreads = 0; ///< 0 = all hardware threads
  /// refuse (Error, before allocating) when all levels together would need more bytes
  std::uint64_t memoryLimitBytes = std::uint64_t(16) << 30;
  /// bytes per coarse point the caller will add (carried arrays), counted in the memory check
  std::uint64_t carriedBytesPerPoint = 0;
};

/// The selection of a coarse vertex that is its group's average (see CarryPointArray).
constexpr std::uint8_t SelectedAverage = 0xFF;

/// What one level did: how many groups each rule (2-6) decided, and the types of the fine level.
struct DownsamplingLevelStatistics
{
  std::array<std::int64_t, 7> groupsByRule{}; ///< [2..6]: groups decided by rule 2..6 (Topology)
  CriticalPointCounts fineCounts;             ///< vertex types of the level that was downsampled
};

/**
 * One group's value by the six rules. values/types: the group's n vertices (n <= 8) in group
 * order; rule (optional) receives the rule (2-6) that decided.
 */
template <typename T>
T SelectGroupValue(const T* values, const CriticalType* types, int n, int* rule = nullptr);

/// The same decision as SelectGroupValue, as the position (0 .. n - 1) of the selected vertex in
/// the group, or -1 when the group's value is its average (rule 2).
template <typename T>
int SelectGroupVertex(const T* values, const CriticalType* types, int n, int* rule = nullptr);

/// The average of a group's values as the type T: NaN skipped, integers rounded to nearest
/// (halves away from zero) and clamped to T's range; NaN when every value is NaN.
template <typename T>
T GroupAverageAs(const T* values, int n);

/**
 * Carries a point array of the fine level `fine` (tuples of `components` values, x fastest) to
 * the next coarser level through that level's `selection` (one entry per coarse vertex, from
 * Downsample): coarse[c] = the tuple of the selected fine vertex, or the component-wise
 * GroupAverageAs of the group's tuples where selection[c] == SelectedAverage. `coarse` must hold
 * CoarserGeometry(fine).NumberOfPoints() * components values. Defined for every ScalarType.
 */
template <typename T>
void CarryPointArray(const ImageGeometry& fine, const T* fineTuples, int components,
  const std::uint8_t* selection, T* coarseTuples);

/// The geometry of the next coarser level (see the file comment).
ImageGeometry CoarserGeometry(const ImageGeometry& fine);

/// Number of levels the options ask for on an input of `geometry` (0 when nothing to do).
int NumberOfLevelsFor(const ImageGeometry& geometry, const DownsamplingOptions& options);

/**
 * Downsamples `input` by the options' method; levels[0] is the first coarser level, levels.back()
 * the coarsest. Errors: an invalid view, numberOfLevels < 1, output over memoryLimitBytes (checked
 * before allocating). Warning: nothing to downsample (every axis has one point): levels gets one
 * copy of the input. Aborted: the visitor asked to stop (levels cleared). `statistics`, when
 * given, gets one entry per level. `selections`, when given, gets one entry per level: per coarse
 * vertex, the position in its group of the fine vertex it took, or SelectedAverage (for
 * CarryPointArray; empty for the warning's copy). Defined for every ScalarType.
 */
template <typename T>
Status Downsample(const ImageGrid<T>& input, const DownsamplingOptions& options,
  std::vector<ImageBuffer<T>>& levels,
  std::vector<DownsamplingLevelStatistics>* statistics = nullptr,
  ProgressVisitor* progress = nullptr,
  std::vector<std::vector<std::uint8_t>>* selections = nullptr);

} // namespace gum

#endif
