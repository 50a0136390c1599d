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
 * Sampling: node-centred, like VTK's vtkUnstructuredGridPreIntegration: scalar node i of N is
 * scalarMin + i (scalarMax - scalarMin) / (N - 1) (N = 1: the middle of the range); length node k
 * of Nl is k length / (Nl - 1) (Nl = 1: `length`). Layout: RGBA floats, entry
 * (front i, back j, length k) at 4 ((k N + j) N + i), front index fastest (VTK's order).
 * Lookups clamp scalars to [scalarMin, scalarMax] and lengths to [0, length].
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

/// The options gum's tables integrate with: Gauss 7, panels of optical depth <= 1, no estimate.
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

  /// Scalar at node i; length at slice k (see the file comment).
  double ScalarAt(int i) const;
  double LengthAt(int k) const;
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
  double ScalarCoordinate(double s) const;

  PreIntegrationTableOptions Options;
  TransferFunction Function;
  std::vector<float> Data;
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
