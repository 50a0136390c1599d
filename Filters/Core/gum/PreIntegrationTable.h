// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PreIntegrationTable.h
 * @brief Pre-integration tables: the colour C~ and opacity alpha of a segment with linear scalar
 * looked up from (s_f, s_b, l) instead of integrated (thesis §2.5, §3.1;
 * Eqs. 2.10-2.12, 3.1, 3.2; Eqs. 2.7-2.9 with the factor d that Eqs. 2.10-2.12 carry, and the
 * 2D blend of §3.1 as (1 - (l / l_bar) alpha_2D) C~, where the printed text misplaces a bracket).
 *
 * Methods (PreIntegrationMethod):
 *  - Exact3D: C~, alpha (s_f, s_b, l) of Eq. 3.1 integrated with Gauss 7 on panels of optical
 *    depth <= 1 (error < 1e-10 relative, far below float precision), all lengths of one
 *    (s_f, s_b) at once (see the .cxx: the quadrature nodes' sums over all lengths in groups of
 *    depth <= 1 expanded in Taylor series, one exponential per group, not per node and length;
 *    beyond the truncation depth every length stops at its own);
 *  - Exact2D: the same for one constant length (ray casting with equal steps, §2.5.2 item 1);
 *    the lookup ignores l;
 *  - LinearLength2D: Eq. 3.2: the exact table at l_bar = `length` (the average cell thickness)
 *    and a lookup linear in l: alpha = (l / l_bar) alpha_2D, C~ = (l / l_bar) RGB_2D, with
 *    explicit clamping: when (l / l_bar) alpha_2D would exceed 1 the factor is limited to
 *    1 / alpha_2D for colour and opacity alike (the ratio C~ / alpha is kept; alpha <= 1);
 *  - IntegralFunctions: Eqs. 2.10-2.12: the table stores the mean extinction
 *    (T(s_b) - T(s_f)) / (s_b - s_f) and mean emission (K or K^tau), built from the exact
 *    integral functions T, K, K^tau at the table nodes in O(1) per entry; the diagonal
 *    s_f = s_b holds the exact limit tau(s_f), c~(s_f). Lookup for any l: alpha = 1 - e^{-l tau}
 *    (exact for the stored mean), C~ = l c~ (no self-attenuation, thesis), clamped for a
 *    non-associated function to C~ <= alpha * (largest node colour) per channel;
 *  - IntegralFunctionsAttenuated (gum, beyond the thesis): the same table with the colour
 *    corrected for self-attenuation, C~ = c~ (1 - e^{-l tau}) / tau: exact whenever the colour
 *    c is constant on the segment;
 *  - Isosurfaces: flat-shaded isosurfaces as opaque or semi-transparent Heaviside steps (§3.1.4,
 *    Fig. 3.6): entry (s_f, s_b) composites, front to back, every isovalue the segment crosses —
 *    ascending for s_f < s_b, descending for s_f > s_b — each with its colour for that direction
 *    (two-sided) times its opacity. A crossing counts when the isovalue lies in (s_f, s_b]
 *    (resp. [s_b, s_f)), so consecutive segments of a ray count it once. Independent of l;
 *  - IsoStoppedVolume: Exact3D whose integration halts at the first isovalue crossed (§3.1.5,
 *    Fig. 3.5b): the entry is the exact integral of the segment's part in front of the
 *    isosurface.
 *
 * Sampling: node-centred, like VTK's vtkUnstructuredGridPreIntegration. Scalar axis
 * (ScalarAxis):
 *  - Uniform (default): scalar node i of N is scalarMin + i (scalarMax - scalarMin) / (N - 1)
 *    (N = 1: the middle of the range);
 *  - TransferFunction (gum, beyond the thesis): the nodes are placed where the transfer function
 *    changes. Every breakpoint of the function (and every isovalue) inside the range is a node,
 *    so that a feature narrower than a uniform cell is never lost between nodes; the N - 1 cells
 *    are shared out among the intervals between consecutive breakpoints, at least one each, in
 *    proportion to their mass of a node density rho(s), by the highest-quotient rule (D'Hondt),
 *    and placed inside each interval so that they equidistribute rho. rho is the share
 *    uniformShare (the minimum share of flat stretches) spread by width plus, for the rest,
 *    each interval I_j's part V_j / sum V (V_j its variation: |delta tau| / tau_max +
 *    max |delta colour| / colour_max over the interval plus half of the jumps at its ends)
 *    spread uniformly inside I_j and, with weight tailWeight, with density 1 / (|I_j| + d) at
 *    distance d beside it: a geometric grading of the flat stretches next to a feature, which a
 *    segment that starts beside a narrow feature and ends in it needs (its entry changes with
 *    (p - s_f) / (s_b - s_f), on the scale of the distance to the feature). The lookup maps s to
 *    its node coordinate u = m(s) (monotone, piecewise linear, linear between consecutive
 *    nodes), so every entry is integrated in s exactly as before. More intervals than cells:
 *    the nodes equidistribute rho and no longer hold every breakpoint (HoldsAllBreakpoints()
 *    false); more than 256 intervals: no tails. Limit: near a breakpoint p on the diagonal
 *    s_f = s_b = p an entry depends on the direction from (p, p) (a fan), which bilinear
 *    interpolation cannot follow at any resolution, so the largest error over all (s_f, s_b, l)
 *    stays large for optically thick features while the RMS error falls (measured in
 *    TestPreIntegrationTableAxes and Documentation/algorithms/pre-integration.md).
 * Length axis (LengthAxis; Exact3D and LinearLength2D):
 *  - Uniform (default): length node k of Nl is k length / (Nl - 1) (Nl = 1: `length`);
 *  - OpticalDepth (gum): the alpha channel holds the entry's mean extinction tau_bar (s_f, s_b)
 *    (TransferFunction::AverageExtinction; the same in every slice) and alpha = 1 - exp(-tau_bar
 *    l) is computed at lookup, exact for every length. Exact3D: slice k of entry (s_f, s_b) is
 *    at the length where z(l) = x / (1 + x), x = (tau_bar + 1 / length) l, equals
 *    k / (Nl - 1) z(length): the colour varies evenly in z whatever the optical depth (bounded
 *    derivatives for thin and for opaque cells: as tau_bar l grows both alpha and the colour
 *    converge, and z converges with them), instead of saturating inside the first slice of a
 *    uniform axis. LinearLength2D: the stored colour is C~ at l_bar and the lookup scales it by
 *    alpha(l) / alpha(l_bar) (l / l_bar where tau_bar l_bar < 1e-9), which is Eq. 3.2 for thin
 *    cells and exact in alpha and in the opaque limit of a cell thicker than l_bar.
 * Layout: RGBA floats, entry (front i, back j, length k) at 4 ((k N + j) N + i), front index
 * fastest (VTK's order). Lookups clamp scalars to [scalarMin, scalarMax] and lengths to
 * [0, length] (OpticalDepth: alpha uses the length unclamped).
 *
 * Error estimate (errorSamples > 0): when the table is built or updated, the lookup is compared
 * with the closed form across the control points (linear::IntegrateAcrossControlPoints, double)
 * at errorSamples random segments (fixed seed; scalars half uniform on the range, half uniform
 * in a random interval between consecutive breakpoints, so narrow features are sampled whatever
 * the axis; lengths uniform in [0, errorLength]); GetErrorEstimate() has the largest and the
 * RMS absolute error over RGBA (premultiplied colour, alpha).
 *
 * Local update (UpdatePreIntegrationTable): an entry depends on the transfer function only for
 * scalars between its s_f and s_b (§2.5.2 item 2), so after an edit only the entries whose
 * interval meets gum::ChangedScalarRange(old, new) are recomputed; they are computed by the same
 * code as a full build, so the result is bit-for-bit a rebuild (tested).
 *
 * Building is parallel over rows of s_b (gum::ParallelFor, dynamic rows); progress and abort go
 * through the ProgressVisitor from the calling thread only.
 *
 * @sa gum::IntegrateSegment (the reference), gum::TransferFunction
 */
#ifndef gum_PreIntegrationTable_h
#define gum_PreIntegrationTable_h

#include "gum/Segment.h"
#include "gum/SegmentIntegrator.h"
#include "gum/Status.h"
#include "gum/TetMesh.h"
#include "gum/TransferFunction.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gum
{

enum class PreIntegrationMethod
{
  Exact3D,
  Exact2D,
  LinearLength2D,
  IntegralFunctions,
  IntegralFunctionsAttenuated,
  Isosurfaces,
  IsoStoppedVolume
};

/// An isosurface for the Isosurfaces and IsoStoppedVolume tables.
struct Isosurface
{
  double value = 0.0;                ///< isovalue (scalar units), finite
  glm::dvec3 colorIncreasing{ 1.0 }; ///< colour seen by rays running up the scalar (s_f < s_b)
  glm::dvec3 colorDecreasing{ 1.0 }; ///< colour seen by rays running down (s_f > s_b)
  double opacity = 1.0;              ///< in [0, 1]; 1: opaque
};

enum class TableInterpolation
{
  Nearest, ///< nearest node (what VTK's table lookup does)
  Linear   ///< bilinear in (s_f, s_b), trilinear with l for 3D tables
};

/// Where the scalar nodes lie (see the file comment).
enum class ScalarAxis
{
  Uniform,         ///< equally spaced over the range
  TransferFunction ///< every breakpoint a node, the rest by the function's variation
};

/// How the length slices are placed (see the file comment).
enum class LengthAxis
{
  Uniform,     ///< equally spaced lengths, alpha tabulated
  OpticalDepth ///< mean extinction tabulated, slices even in x / (1 + x), x ~ tau_bar l
};

/// What the error estimate found (see the file comment); samples 0: not estimated.
struct TableErrorEstimate
{
  int samples = 0;
  double maximum = 0.0; ///< largest absolute error over RGBA
  double rms = 0.0;     ///< root mean square of the per-sample largest error
  double worstFront = 0.0, worstBack = 0.0, worstLength = 0.0; ///< where the largest occurred
};

/// The options gum's tables integrate with: Gauss 7, panels of optical depth <= 1 (graded beyond
/// depth 4, SegmentIntegrationOptions::gradedPanels), no estimate.
SegmentIntegrationOptions TableIntegrationOptions();

struct PreIntegrationTableOptions
{
  PreIntegrationMethod method = PreIntegrationMethod::Exact3D;
  /// Scalar nodes N per axis; [1, 4096], default 128.
  int scalarResolution = 128;
  /// Length nodes Nl of Exact3D / IsoStoppedVolume; [1, 4096], default 64; other methods: 1.
  int lengthResolution = 64;
  /// Scalar range covered by the table (scalar units); finite, scalarMin < scalarMax.
  double scalarMin = 0.0;
  double scalarMax = 1.0;
  /**
   * In the unit of length of tau; finite, > 0. Exact3D / IsoStoppedVolume: the largest length
   * tabulated (e.g. the largest cell diameter); Exact2D: the constant segment length;
   * LinearLength2D: l_bar, the average cell thickness (see AverageCellThickness). Unused by the
   * integral-function and isosurface tables. Default 1.
   */
  double length = 1.0;
  /// Isosurfaces / IsoStoppedVolume: the isovalues (any order; sorted when the table is built).
  std::vector<Isosurface> isosurfaces;
  /// How the numerically integrated tables integrate (see TableIntegrationOptions).
  SegmentIntegrationOptions integration = TableIntegrationOptions();
  /// Scalar node placement (default Uniform).
  ScalarAxis scalarAxis = ScalarAxis::Uniform;
  /// TransferFunction axis: share of the cells spread by width alone; [0, 1], default 0.25.
  double uniformShare = 0.25;
  /// TransferFunction axis: weight of the graded tails beside each interval (see the file
  /// comment); [0, 100], default 0.2.
  double tailWeight = 0.2;
  /// Length slices (default Uniform); OpticalDepth needs Exact3D or LinearLength2D.
  LengthAxis lengthAxis = LengthAxis::Uniform;
  /// Random segments of the error estimate; 0 (default): none; [0, 1e7].
  int errorSamples = 0;
  /// Longest length the estimate samples; 0 (default): `length`.
  double errorLength = 0.0;
};

/// What UpdatePreIntegrationTable did.
struct TableUpdateReport
{
  bool changed = false;            ///< the transfer function differed from the table's
  bool full = false;               ///< every entry was recomputed (integral-function tables)
  double changedLow = 0.0;         ///< gum::ChangedScalarRange of the edit (may be -inf)
  double changedHigh = 0.0;        ///< (may be +inf)
  std::int64_t updatedEntries = 0; ///< entries recomputed (all lengths counted)
  std::int64_t totalEntries = 0;
};

class PreIntegrationTable
{
public:
  bool IsEmpty() const { return this->Data.empty(); }
  const PreIntegrationTableOptions& GetOptions() const { return this->Options; }
  PreIntegrationMethod GetMethod() const { return this->Options.method; }
  /// The transfer function the table was built (or last updated) with.
  const TransferFunction& GetTransferFunction() const { return this->Function; }
  int ScalarResolution() const { return this->Ns; }
  /// Length slices stored (1 for every 2D method).
  int LengthResolution() const { return this->Nl; }
  std::int64_t NumberOfEntries() const { return std::int64_t(this->Data.size() / 4); }
  /// RGBA floats in the layout of the file comment.
  const std::vector<float>& GetData() const { return this->Data; }
  std::size_t MemoryInBytes() const { return this->Data.size() * sizeof(float); }

  /// Scalar at node i; length at slice k (see the file comment; OpticalDepth: the length of
  /// slice k of entry (front, back), LengthAt(front, back, k)).
  double ScalarAt(int i) const;
  double LengthAt(int k) const;
  double LengthAt(int front, int back, int k) const;
  /// The scalar nodes, ascending.
  const std::vector<double>& ScalarNodes() const { return this->Nodes; }
  /// Node coordinate of s in [0, N - 1]: the remapping u = m(s) (linear between nodes).
  double ScalarCoordinate(double s) const;
  /**
   * The nodes where m changes slope (the first and the last included): m is linear between
   * consecutive ones, so (ScalarAt(k), k) for these k describe it completely (what a shader
   * needs to remap s). Uniform axis: { 0, N - 1 }.
   */
  std::vector<int> ScalarAxisKnots() const;
  /// TransferFunction axis: whether every breakpoint inside the range is a node (true for a
  /// uniform axis).
  bool HoldsAllBreakpoints() const { return this->AllBreakpoints; }
  /// The estimate of the last build or update (samples 0 when not requested).
  const TableErrorEstimate& GetErrorEstimate() const { return this->Estimate; }
  std::int64_t EntryIndex(int front, int back, int k) const
  {
    return (std::int64_t(k) * this->Ns + back) * this->Ns + front;
  }
  /// Pointer to the 4 floats of an entry (indices unchecked).
  const float* Entry(int front, int back, int k) const
  {
    return this->Data.data() + 4 * this->EntryIndex(front, back, k);
  }

  /**
   * Colour and opacity of a segment by table lookup, evaluated the way the method prescribes
   * (see the file comment). Empty table, NaN/Inf input or a negative length: transparent black.
   */
  SegmentRGBA Lookup(double sf, double sb, double length, TableInterpolation interpolation) const;

private:
  friend Status BuildPreIntegrationTable(const TransferFunction&, const PreIntegrationTableOptions&,
    PreIntegrationTable&, ProgressVisitor*);
  friend Status UpdatePreIntegrationTable(
    const TransferFunction&, PreIntegrationTable&, ProgressVisitor*, TableUpdateReport*);

  /// Stored RGBA interpolated at fractional node coordinates.
  void Fetch(double x, double y, double z, TableInterpolation interpolation, double out[4]) const;

  PreIntegrationTableOptions Options;
  TransferFunction Function;
  std::vector<float> Data;
  std::vector<double> Nodes;
  bool AllBreakpoints = true;
  TableErrorEstimate Estimate;
  int Ns = 0;
  int Nl = 0;
  glm::dvec3 ColorClamp{ 0.0 }; ///< largest node colour (integral-function clamping)
};

/**
 * Builds `table` for `tf` (replacing its content).
 * @return Error (empty table) for an invalid `tf` or options outside their ranges, or a table
 * above 4 GiB; Aborted (empty table) when the visitor asked to stop.
 */
Status BuildPreIntegrationTable(const TransferFunction& tf,
  const PreIntegrationTableOptions& options, PreIntegrationTable& table,
  ProgressVisitor* progress = nullptr);

/**
 * Brings `table` up to date with `tf`, recomputing only the entries whose [min(s_f, s_b),
 * max(s_f, s_b)] meets ChangedScalarRange(table's function, tf) (integral-function tables are
 * rebuilt: O(N^2) from O(N) integral functions). The result equals BuildPreIntegrationTable(tf,
 * table.GetOptions()) bit for bit.
 * @return Error (table unchanged) for an invalid `tf` or an empty table; Aborted: the table is
 * left partly updated and must be rebuilt.
 */
Status UpdatePreIntegrationTable(const TransferFunction& tf, PreIntegrationTable& table,
  ProgressVisitor* progress = nullptr, TableUpdateReport* report = nullptr);

/**
 * The error estimate of the file comment for `table` (built for `tf`): `samples` random
 * segments, lengths in [0, maxLength], seed `seed`. Not for the isosurface methods (Error).
 */
Status EstimateTableError(const PreIntegrationTable& table, const TransferFunction& tf, int samples,
  double maxLength, std::uint64_t seed, TableErrorEstimate& estimate);

/**
 * The scalar nodes of a TransferFunction axis (see the file comment) for `tf`, the isovalues,
 * range [a, b], n nodes and the uniform share; `holdsAll`: every breakpoint inside (a, b) is
 * a node.
 */
std::vector<double> TransferFunctionScalarNodes(const TransferFunction& tf,
  const std::vector<Isosurface>& isosurfaces, double a, double b, int n, double uniformShare,
  double tailWeight, bool& holdsAll);

/// A SegmentShader that looks segments up in a table (which must outlive the shader).
class TableSegmentShader : public SegmentShader
{
public:
  explicit TableSegmentShader(
    const PreIntegrationTable& table, TableInterpolation interpolation = TableInterpolation::Linear)
    : Table(table), Interpolation(interpolation)
  {
  }
  SegmentRGBA Shade(double sf, double sb, double length) const override
  {
    return this->Table.Lookup(sf, sb, length, this->Interpolation);
  }

private:
  const PreIntegrationTable& Table;
  TableInterpolation Interpolation;
};

/**
 * l_bar for LinearLength2D: the mean length of the segments that rays cut out of the cells,
 * averaged over all rays and directions. By Cauchy's formula a convex cell's mean chord is
 * 4 V / S (volume, surface area), and weighting each cell by its mean projected area S / 4 gives
 * l_bar = 4 sum(V) / sum(S). Units of the mesh coordinates.
 * @return Error for an empty mesh, NaN/Inf coordinates or zero total area.
 */
Status AverageCellThickness(const TetMesh& mesh, double& thickness);

} // namespace gum

#endif
