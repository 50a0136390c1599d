// SPDX-License-Identifier: BSD-3-Clause
#include "gum/PreIntegrationTable.h"

#include "gum/LinearPieceIntegral.h"
#include "gum/Parallel.h"
#include "gum/SplitMix64.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <new>
#include <queue>
#include <string>
#include <utility>

namespace gum
{

namespace
{
constexpr double ScalarLimit = 1e300;
constexpr std::int64_t MaximumBytes = std::int64_t(4) << 30;
constexpr int MaximumResolution = 4096;

bool IsTabulatedByIntegration(PreIntegrationMethod m)
{
  return m == PreIntegrationMethod::Exact3D || m == PreIntegrationMethod::Exact2D ||
    m == PreIntegrationMethod::LinearLength2D || m == PreIntegrationMethod::IsoStoppedVolume;
}

bool IsIntegralFunctions(PreIntegrationMethod m)
{
  return m == PreIntegrationMethod::IntegralFunctions ||
    m == PreIntegrationMethod::IntegralFunctionsAttenuated;
}

bool HasLengthAxis(PreIntegrationMethod m)
{
  return m == PreIntegrationMethod::Exact3D || m == PreIntegrationMethod::IsoStoppedVolume;
}

bool HasOpticalAxis(const PreIntegrationTableOptions& o)
{
  return o.lengthAxis == LengthAxis::OpticalDepth &&
    (o.method == PreIntegrationMethod::Exact3D || o.method == PreIntegrationMethod::LinearLength2D);
}

/**
 * OpticalDepth axis: the slice coordinate in [0, 1] of length l (<= lMax) for an entry of mean
 * extinction tauBar: z(l) / z(lMax) with z = x / (1 + x), x = (tauBar + 1 / lMax) l.
 */
double OpticalCoordinate(double tauBar, double lMax, double l)
{
  const double reference = tauBar + 1.0 / lMax;
  const double x = reference * l;
  const double X = reference * lMax;
  return std::clamp(x * (1.0 + X) / (X * (1.0 + x)), 0.0, 1.0);
}

/// The inverse of OpticalCoordinate at slice k of nl (slice nl - 1: lMax exactly).
double OpticalSliceLength(double tauBar, double lMax, int k, int nl)
{
  if (k <= 0 || nl <= 1)
  {
    return nl <= 1 ? lMax : 0.0;
  }
  if (k >= nl - 1)
  {
    return lMax;
  }
  const double reference = tauBar + 1.0 / lMax;
  const double X = reference * lMax;
  const double z = double(k) / double(nl - 1) * (X / (1.0 + X));
  return z / (1.0 - z) / reference;
}

float ToFloat(double v)
{
  const double big = double(std::numeric_limits<float>::max());
  return float(std::clamp(v, 0.0, big));
}

/**
 * Runs row(r) for r in [0, rows) on all threads (one when `parallel` is false: for work of a
 * few milliseconds, starting threads on a busy machine costs more than it saves), rows handed
 * out one at a time (dynamic: rows differ in cost). Progress is reported from the calling
 * thread only.
 * @return false when the visitor asked to stop.
 */
template <typename Row>
bool ForEachRow(int rows, ProgressVisitor* progress, Row&& row, bool parallel = true)
{
  return ParallelDynamic(rows, parallel ? std::int64_t(NumberOfThreads()) : 1, progress,
    [&](std::int64_t r, std::int64_t) { row(int(r)); });
}

/// The first isovalue a segment sf -> sb crosses ((sf, sb] or [sb, sf)); false when none.
bool FirstCrossing(const std::vector<Isosurface>& sorted, double sf, double sb, double& value)
{
  if (sf < sb)
  {
    for (const Isosurface& iso : sorted)
    {
      if (sf < iso.value && iso.value <= sb)
      {
        value = iso.value;
        return true;
      }
    }
  }
  else if (sf > sb)
  {
    for (auto it = sorted.rbegin(); it != sorted.rend(); ++it)
    {
      if (sb <= it->value && it->value < sf)
      {
        value = it->value;
        return true;
      }
    }
  }
  return false;
}

/// Front-to-back composite of every isosurface the segment crosses.
SegmentRGBA IsosurfaceEntry(const std::vector<Isosurface>& sorted, double sf, double sb)
{
  SegmentRGBA out;
  const auto add = [&out](const glm::dvec3& color, double opacity) {
    SegmentRGBA layer;
    layer.color = opacity * color;
    layer.alpha = opacity;
    out.Under(layer);
  };
  if (sf < sb)
  {
    for (const Isosurface& iso : sorted)
    {
      if (sf < iso.value && iso.value <= sb)
      {
        add(iso.colorIncreasing, iso.opacity);
      }
    }
  }
  else if (sf > sb)
  {
    for (auto it = sorted.rbegin(); it != sorted.rend(); ++it)
    {
      if (sb <= it->value && it->value < sf)
      {
        add(it->colorDecreasing, it->opacity);
      }
    }
  }
  return out;
}

Status ValidateOptions(const PreIntegrationTableOptions& o)
{
  if (o.scalarResolution < 1 || o.scalarResolution > MaximumResolution)
  {
    return Status::Error("scalarResolution must be in [1, 4096]");
  }
  if (HasLengthAxis(o.method) && (o.lengthResolution < 1 || o.lengthResolution > MaximumResolution))
  {
    return Status::Error("lengthResolution must be in [1, 4096]");
  }
  if (!std::isfinite(o.scalarMin) || !std::isfinite(o.scalarMax))
  {
    return Status::Error("the table's scalar range is NaN or Inf");
  }
  if (std::abs(o.scalarMin) > ScalarLimit || std::abs(o.scalarMax) > ScalarLimit)
  {
    return Status::Error("the table's scalar range exceeds 1e300");
  }
  if (!(o.scalarMin < o.scalarMax))
  {
    return Status::Error("the table's scalar range is empty (scalarMin >= scalarMax)");
  }
  if (IsTabulatedByIntegration(o.method) && !(std::isfinite(o.length) && o.length > 0.0))
  {
    return Status::Error("the table length must be finite and > 0");
  }
  if (!(o.uniformShare >= 0.0 && o.uniformShare <= 1.0))
  {
    return Status::Error("uniformShare must be in [0, 1]");
  }
  if (!(o.tailWeight >= 0.0 && o.tailWeight <= 100.0))
  {
    return Status::Error("tailWeight must be in [0, 100]");
  }
  if (o.lengthAxis == LengthAxis::OpticalDepth && !HasOpticalAxis(o))
  {
    return Status::Error("the OpticalDepth length axis needs the Exact3D or LinearLength2D method");
  }
  if (o.errorSamples < 0 || o.errorSamples > 10000000)
  {
    return Status::Error("errorSamples must be in [0, 1e7]");
  }
  if (!(std::isfinite(o.errorLength) && o.errorLength >= 0.0))
  {
    return Status::Error("errorLength must be finite and >= 0");
  }
  for (std::size_t i = 0; i < o.isosurfaces.size(); ++i)
  {
    const Isosurface& iso = o.isosurfaces[i];
    const glm::dvec3 a = iso.colorIncreasing;
    const glm::dvec3 b = iso.colorDecreasing;
    const bool finite = std::isfinite(iso.value) && std::isfinite(iso.opacity) &&
      std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z) && std::isfinite(b.x) &&
      std::isfinite(b.y) && std::isfinite(b.z);
    if (!finite)
    {
      return Status::Error("isosurface " + std::to_string(i) + " is not finite (NaN or Inf)");
    }
    if (iso.opacity < 0.0 || iso.opacity > 1.0)
    {
      return Status::Error("isosurface " + std::to_string(i) + ": opacity outside [0, 1]");
    }
    if (glm::min(a, b).x < 0.0 || glm::min(a, b).y < 0.0 || glm::min(a, b).z < 0.0)
    {
      return Status::Error("isosurface " + std::to_string(i) + ": negative colour");
    }
  }
  return ValidateIntegrationOptions(o.integration);
}

// Gauss-Legendre 7 on [-1, 1]
static constexpr double GaussNode[4] = { 0.949107912342758524526189684047851,
  0.741531185599394439863864773280788, 0.405845151377397166906606412076961, 0.0 };
static constexpr double GaussWeight[4] = { 0.129484966168869693270611432679082,
  0.279705391489276667901467771423780, 0.381830050505118944950369775488975,
  0.417959183673469387755102040816327 };
// a group of span 1 needs degree 18: 1 / 19! = 8e-18
static constexpr int MaximumDegree = 18;
static constexpr double GroupSpan = 1.0;

/**
 * AllLengths, step 1: the weights W_i (w) and depths at lMax x_i (x) of the quadrature nodes of
 * the equal-depth panels of every piece, up to `limit` when `deep`.
 */
static inline void LayOutNodes(const std::vector<SegmentPiece>& pieces, ColorKind kind, double lMax,
  bool deep, double limit, const SegmentIntegrationOptions& options, std::vector<glm::dvec3>& w,
  std::vector<double>& x)
{
  const double* node = GaussNode;
  const double* weight = GaussWeight;
  double front = 0.0; // depth per unit length in front of the current piece
  for (const SegmentPiece& p : pieces)
  {
    const double fraction = p.omega1 - p.omega0;
    if (!(fraction > 0.0))
    {
      continue;
    }
    const double tau0 = p.extinction0;
    const double tauDelta = p.extinction1 - p.extinction0;
    const glm::dvec3 colorDelta = p.color1 - p.color0;
    const double depth = fraction * 0.5 * (p.extinction0 + p.extinction1);
    if (deep && lMax * front >= limit)
    {
      break;
    }
    // the fraction of the piece's depth that gets nodes (< 1: the piece reaches `limit`)
    double reach = 1.0;
    double laid = depth * lMax;
    if (deep && lMax * front + laid > limit)
    {
      laid = limit - lMax * front;
      reach = laid / (depth * lMax);
    }
    const int panels = int(std::clamp(std::ceil(laid / options.panelDepth), 1.0, 4096.0));
    const double m = std::max(p.extinction0, p.extinction1);
    // r at which the depth inside the piece reaches the fraction f of the piece's depth
    const auto invert = [&](double f) {
      const double qm = 0.5 * (p.extinction0 + p.extinction1) * f / m;
      const double a = tau0 / m;
      const double root = std::sqrt(std::max(0.0, a * a + 2.0 * (tauDelta / m) * qm));
      const double r = 2.0 * qm / (a + root);
      return std::isfinite(r) ? std::clamp(r, 0.0, 1.0) : 1.0;
    };
    double r0 = 0.0;
    for (int k = 1; k <= panels; ++k)
    {
      const double r1 =
        k == panels && reach == 1.0 ? 1.0 : std::max(r0, invert(reach * double(k) / panels));
      const double half = 0.5 * (r1 - r0);
      const double mid = r0 + half;
      for (int g = 0; g < 7; ++g)
      {
        const double xg = g < 3 ? -node[g] : (g == 3 ? 0.0 : node[6 - g]);
        const double wg = weight[g < 4 ? g : 6 - g];
        const double r = mid + half * xg;
        const glm::dvec3 c = p.color0 + r * colorDelta;
        const glm::dvec3 emission = kind == ColorKind::Associated ? c : c * (tau0 + r * tauDelta);
        w.push_back((fraction * half * wg) * emission);
        x.push_back(lMax * (front + fraction * r * (tau0 + 0.5 * tauDelta * r)));
      }
      r0 = r1;
    }
    front += depth;
  }
}

/// The groups of AllLengths (see there): per group q = exp(-x_0 / (nl - 1)), x_0 (first),
/// coefficients a[offset .. offset + degree]; power and delta are scratch.
struct LengthGroups
{
  std::vector<double> q, first;
  std::vector<int> offset, degree;
  std::vector<glm::dvec3> a;
  std::vector<double> power, delta;
};

/**
 * AllLengths, step 2b: coefficient[m] = sum_j wi[j] (x_j - x_0)^m / m!, m = 0 .. order, for the
 * `size` nodes of one group (wi, x: its first node).
 */
static inline void GroupCoefficients(const glm::dvec3* wi, const double* x, std::size_t size,
  int order, std::vector<double>& power, std::vector<double>& delta, glm::dvec3* coefficient)
{
  // degree outside, nodes inside: independent products (no dependency chain per node), two
  // sets of scalar sums (kept in registers)
  power.assign(size, 1.0); // (x_j - x_0)^m
  delta.resize(size);
  for (std::size_t j = 0; j < size; ++j)
  {
    delta[j] = x[j] - x[0];
  }
  double inverseFactorial = 1.0; // 1 / m!
  for (int mm = 0; mm <= order; ++mm)
  {
    double r0 = 0.0, g0 = 0.0, b0 = 0.0, r1 = 0.0, g1 = 0.0, b1 = 0.0;
    std::size_t j = 0;
    for (; j + 1 < size; j += 2)
    {
      const double p0 = power[j];
      const double p1 = power[j + 1];
      r0 += p0 * wi[j].x;
      g0 += p0 * wi[j].y;
      b0 += p0 * wi[j].z;
      r1 += p1 * wi[j + 1].x;
      g1 += p1 * wi[j + 1].y;
      b1 += p1 * wi[j + 1].z;
      power[j] = p0 * delta[j];
      power[j + 1] = p1 * delta[j + 1];
    }
    if (j < size)
    {
      r0 += power[j] * wi[j].x;
      g0 += power[j] * wi[j].y;
      b0 += power[j] * wi[j].z;
      power[j] *= delta[j];
    }
    coefficient[mm] = inverseFactorial * glm::dvec3(r0 + r1, g0 + g1, b0 + b1);
    inverseFactorial /= double(mm + 1);
  }
}

/// AllLengths, step 2: the nodes (w, x) gathered into groups (see AllLengths).
static inline void BuildGroups(
  const std::vector<glm::dvec3>& w, const std::vector<double>& x, double step, LengthGroups& groups)
{
  groups.q.clear();
  groups.first.clear();
  groups.offset.clear();
  groups.degree.clear();
  groups.a.clear();
  const auto single = [&](std::size_t i) {
    groups.q.push_back(std::exp(-step * x[i]));
    groups.first.push_back(x[i]);
    groups.offset.push_back(int(groups.a.size()));
    groups.degree.push_back(0);
    groups.a.push_back(w[i]);
  };
  const std::size_t count = w.size();
  std::size_t i = 0;
  while (i < count)
  {
    std::size_t e = i + 1;
    while (e < count && x[e] - x[i] <= GroupSpan)
    {
      ++e;
    }
    const double span = x[e - 1] - x[i];
    // smallest M with span^(M+1) / (M+1)! <= 1e-16
    int order = 0;
    for (double bound = span; order < MaximumDegree && bound > 1e-16;)
    {
      ++order;
      bound *= span / double(order + 1);
    }
    if (e - i <= std::size_t(order) + 1)
    {
      for (; i < e; ++i)
      {
        single(i);
      }
      continue;
    }
    groups.q.push_back(std::exp(-step * x[i]));
    groups.first.push_back(x[i]);
    groups.offset.push_back(int(groups.a.size()));
    groups.degree.push_back(order);
    groups.a.resize(groups.a.size() + std::size_t(order) + 1, glm::dvec3(0.0));
    GroupCoefficients(w.data() + i, x.data() + i, e - i, order, groups.power, groups.delta,
      groups.a.data() + groups.offset.back());
    i = e;
  }
}

/**
 * All lengths l_k = k lMax / (nl - 1) of one segment at once. The quadrature nodes of the
 * equal-depth panels do not move with l (the optical depth scales with l), so
 *   C~(l) = l sum_i W_i exp(-t x_i),  alpha(l) = 1 - exp(-l U),  t = l / lMax,
 * with W_i >= 0 the Gauss weight times emission times piece fraction and x_i the optical depth
 * at lMax from the front to node i (non-decreasing in i). Panels laid out for lMax are at most
 * `panelDepth` deep at every l.
 *
 * The sum over nodes is not evaluated node by node for every length. Consecutive nodes whose
 * depths lie within GroupSpan of the group's first node x_0 form a group, and
 *   sum_group W_i exp(-t x_i) = exp(-t x_0) sum_{m <= M} (-t)^m A_m,
 *   A_m = sum_group W_i (x_i - x_0)^m / m!,
 * the Taylor series of exp(-t (x_i - x_0)) cut after degree M. Since t (x_i - x_0) is in
 * [0, X] (X: the group's span, <= GroupSpan) the remainder is below X^(M+1) / (M+1)! times
 * the group's weight (Lagrange form: every derivative of exp(-y) is at most 1 for y >= 0), and M
 * is the smallest degree that makes this <= 1e-16, so the result is the Gauss sum to rounding
 * (relative 1e-15; the series' terms add up to at most e^X times the sum, no cancellation). A
 * group of fewer nodes than M + 1 keeps its nodes (degree 0 each). A smooth segment of depth
 * <= 1 at lMax becomes one group of <= 19 terms instead of 7 nodes per transfer-function piece,
 * and the exponentials are one per group, not one per node.
 */
template <typename Store>
bool AllLengths(const std::vector<SegmentPiece>& pieces, ColorKind kind, double lMax, int nl,
  const double* lengths, const SegmentIntegrationOptions& options, Store&& store)
{
  double total = 0.0; // optical depth per unit length
  for (const SegmentPiece& p : pieces)
  {
    total += (p.omega1 - p.omega0) * 0.5 * (p.extinction0 + p.extinction1);
  }
  // Deeper than the truncation depth at lMax: length l_k needs the nodes up to depth
  // truncationDepth at l_k, i.e. truncationDepth (nl - 1) / k at lMax, so nodes are laid out up
  // to `limit` (what l_1 needs) and every length stops at the first group beyond its own
  // truncation depth (what lies behind is below e^-truncationDepth of the emission, the per-length
  // integrator's truncation). Refused (false: integrate length by length) when that takes more
  // than 4096 panels.
  // lengths (non-uniform axis): slice k at lengths[k] <= lMax, lengths[0] = 0; the nodes must
  // reach the truncation depth of the shortest non-zero length
  const double deepest = total * lMax;
  const double limit = lengths ? options.truncationDepth * (lMax / std::max(lengths[1], 1e-300))
                               : options.truncationDepth * double(nl - 1);
  const bool deep = !(deepest <= options.truncationDepth);
  if (deep && !(std::min(deepest, limit) <= 4096.0 * options.panelDepth))
  {
    return false;
  }
  thread_local std::vector<glm::dvec3> w;
  thread_local std::vector<double> x;
  w.clear();
  x.clear();
  LayOutNodes(pieces, kind, lMax, deep, limit, options, w, x);
  // groups: attenuation factor per length step q = exp(-x_0 / (nl - 1)), running power z,
  // coefficients a[offset .. offset + degree]
  thread_local LengthGroups lengthGroups;
  thread_local std::vector<double> z;
  const double step = 1.0 / double(nl - 1);
  BuildGroups(w, x, step, lengthGroups);
  const std::vector<double>& q = lengthGroups.q;
  const std::vector<double>& first = lengthGroups.first;
  const std::vector<int>& offset = lengthGroups.offset;
  const std::vector<int>& degree = lengthGroups.degree;
  const std::vector<glm::dvec3>& a = lengthGroups.a;
  std::size_t groups = q.size();
  z.assign(groups, 1.0);
  store(0, SegmentRGBA());
  for (int k = 1; k < nl; ++k)
  {
    const double tk = lengths ? lengths[k] / lMax : step * k;
    const double t = lengths ? -tk : -step * k;
    // groups that start beyond this length's truncation depth are left out (x_0 grows)
    while (deep && groups > 0 && first[groups - 1] * tk > options.truncationDepth)
    {
      --groups;
    }
    double r = 0.0, gg = 0.0, b = 0.0;
    for (std::size_t g = 0; g < groups; ++g)
    {
      // uniform slices: exp(-t x_0) by one factor per step; otherwise directly
      z[g] = lengths ? std::exp(t * first[g]) : z[g] * q[g];
      const glm::dvec3* coefficient = a.data() + offset[g];
      glm::dvec3 v = coefficient[degree[g]];
      for (int mm = degree[g] - 1; mm >= 0; --mm)
      {
        v = v * t + coefficient[mm];
      }
      r += v.x * z[g];
      gg += v.y * z[g];
      b += v.z * z[g];
    }
    const double l = lengths ? lengths[k] : lMax * step * k;
    SegmentRGBA v;
    v.color = l * glm::dvec3(r, gg, b);
    v.alpha = -std::expm1(-l * total);
    store(k, v);
  }
  return true;
}

/// Computes the entries of row `back` (all fronts, all lengths) whose segment meets
/// [low, high]; every entry when `all`. Returns the number of entries written.
std::int64_t ComputeRow(const PreIntegrationTable& table, const TransferFunction& tf, float* data,
  int back, bool all, double low, double high)
{
  const PreIntegrationTableOptions& o = table.GetOptions();
  const int n = table.ScalarResolution();
  const int nl = table.LengthResolution();
  const double sb = table.ScalarAt(back);
  const bool optical = HasOpticalAxis(o);
  thread_local std::vector<SegmentPiece> pieces;
  thread_local std::vector<double> lengths;
  std::int64_t written = 0;
  for (int front = 0; front < n; ++front)
  {
    const double sf = table.ScalarAt(front);
    if (!all && (std::max(sf, sb) < low || std::min(sf, sb) > high))
    {
      continue;
    }
    // OpticalDepth: the alpha channel holds the mean extinction, the slices their own lengths
    const double tauBar = optical ? tf.AverageExtinction(sf, sb) : 0.0;
    const auto store = [&](int k, const SegmentRGBA& v) {
      float* e = data + 4 * table.EntryIndex(front, back, k);
      e[0] = ToFloat(v.color.x);
      e[1] = ToFloat(v.color.y);
      e[2] = ToFloat(v.color.z);
      e[3] = ToFloat(optical ? tauBar : v.alpha);
    };
    const bool ownLengths = optical && nl > 1;
    if (ownLengths)
    {
      lengths.resize(std::size_t(nl));
      for (int k = 0; k < nl; ++k)
      {
        lengths[std::size_t(k)] = OpticalSliceLength(tauBar, o.length, k, nl);
      }
    }
    written += nl;
    if (o.method == PreIntegrationMethod::Isosurfaces)
    {
      store(0, IsosurfaceEntry(o.isosurfaces, sf, sb));
      continue;
    }
    double end = sb;
    double fraction = 1.0;
    if (o.method == PreIntegrationMethod::IsoStoppedVolume &&
      FirstCrossing(o.isosurfaces, sf, sb, end))
    {
      fraction = (end - sf) / (sb - sf);
    }
    SplitSegment(tf, sf, end, pieces);
    // optical slices of a deep segment: most slices are short, and integrating each on its
    // own (panels of depth <= 1 at its own length) is cheaper than one exponential per group
    // of the longest length per slice
    const bool perSlice = ownLengths && tauBar * table.LengthAt(nl - 1) * fraction > 4.0;
    if (nl >= 3 && !perSlice &&
      AllLengths(pieces, tf.GetColorKind(), table.LengthAt(nl - 1) * fraction, nl,
        ownLengths ? lengths.data() : nullptr, o.integration, store))
    {
      continue;
    }
    for (int k = 0; k < nl; ++k)
    {
      SegmentIntegrationResult r;
      const double length = ownLengths ? lengths[std::size_t(k)] : table.LengthAt(k);
      IntegratePieces(pieces.data(), pieces.size(), tf.GetColorKind(), length * fraction,
        tf.MaximumColor(), o.integration, r);
      store(k, r.rgba);
    }
  }
  return written;
}

/// Mean extinction and emission of every node pair from the integral functions (Eqs. 2.10-2.12).
bool BuildIntegralFunctionTable(const PreIntegrationTable& table, const TransferFunction& tf,
  std::vector<float>& data, ProgressVisitor* progress)
{
  const int n = table.ScalarResolution();
  std::vector<double> s(n), t(n);
  std::vector<glm::dvec3> k(n);
  for (int i = 0; i < n; ++i)
  {
    s[i] = table.ScalarAt(i);
    t[i] = tf.ExtinctionIntegral(s[i]);
    k[i] = tf.EmissionIntegral(s[i]);
  }
  return ForEachRow(
    n, progress,
    [&](int back) {
      for (int front = 0; front < n; ++front)
      {
        double tau;
        glm::dvec3 emission;
        if (front == back)
        {
          // the s_f = s_b limit of the difference quotients
          tau = tf.Extinction(s[front]);
          emission = tf.Emission(s[front]);
        }
        else
        {
          const double ds = s[back] - s[front];
          tau = (t[back] - t[front]) / ds;
          emission = (k[back] - k[front]) / ds;
        }
        float* e = data.data() + 4 * table.EntryIndex(front, back, 0);
        e[0] = ToFloat(emission.x);
        e[1] = ToFloat(emission.y);
        e[2] = ToFloat(emission.z);
        e[3] = ToFloat(tau);
      }
    },
    std::int64_t(n) * n >= (std::int64_t(1) << 20));
}
} // namespace

SegmentIntegrationOptions TableIntegrationOptions()
{
  SegmentIntegrationOptions o;
  o.adaptive = false;
  o.panelDepth = 1.0;
  o.gradedPanels = true;
  return o;
}

namespace
{
/// The uniform axis' node i of n on [a, b].
double UniformNode(double a, double b, int i, int n)
{
  if (n <= 1)
  {
    return 0.5 * a + 0.5 * b;
  }
  const double r = double(i) / double(n - 1);
  return (1.0 - r) * a + r * b;
}

/// The variation of tau and colour over [lo, hi] (one linear piece of tf), normalised.
double IntervalVariation(const TransferFunction& tf, double lo, double hi)
{
  const TransferFunction::Piece& p = tf.GetPiece(tf.PieceIndex(0.5 * lo + 0.5 * hi));
  const double tauScale = tf.MaximumExtinction() > 0.0 ? 1.0 / tf.MaximumExtinction() : 0.0;
  const glm::dvec3 c = tf.MaximumColor();
  const double colorScale =
    std::max({ c.x, c.y, c.z }) > 0.0 ? 1.0 / std::max({ c.x, c.y, c.z }) : 0.0;
  const glm::dvec3 dc = TransferFunction::PieceColor(p, hi) - TransferFunction::PieceColor(p, lo);
  return std::abs(
           TransferFunction::PieceExtinction(p, hi) - TransferFunction::PieceExtinction(p, lo)) *
    tauScale +
    std::max({ std::abs(dc.x), std::abs(dc.y), std::abs(dc.z) }) * colorScale;
}

/// The jump of tau and colour at breakpoint s (normalised like IntervalVariation).
double JumpAt(const TransferFunction& tf, double s)
{
  const TransferFunction::Piece& below = tf.GetPiece(tf.PieceIndexFromAbove(s));
  const TransferFunction::Piece& above = tf.GetPiece(tf.PieceIndex(s));
  const double tauScale = tf.MaximumExtinction() > 0.0 ? 1.0 / tf.MaximumExtinction() : 0.0;
  const glm::dvec3 c = tf.MaximumColor();
  const double colorScale =
    std::max({ c.x, c.y, c.z }) > 0.0 ? 1.0 / std::max({ c.x, c.y, c.z }) : 0.0;
  const glm::dvec3 dc =
    TransferFunction::PieceColor(above, s) - TransferFunction::PieceColor(below, s);
  return std::abs(TransferFunction::PieceExtinction(above, s) -
           TransferFunction::PieceExtinction(below, s)) *
    tauScale +
    std::max({ std::abs(dc.x), std::abs(dc.y), std::abs(dc.z) }) * colorScale;
}
} // namespace

namespace
{
/// More intervals than this: no tails (each node placement would cost O(intervals)).
constexpr int MaximumTailedIntervals = 256;

/**
 * The cumulative node density R(s) of a TransferFunction axis on [a, b], R(a) = 0, R(b) = 1:
 * the share uniformShare spread by width, the rest over the intervals between the knots in
 * proportion to their variation V_j. Interval j of width w_j puts its part uniformly inside
 * itself and, with weight tailWeight, on both sides with density 1 / (w_j + d) at distance d (a
 * geometric grading: node spacing growing in proportion to the distance from the feature). The
 * tails are what a segment that starts or ends near a narrow feature needs: its entry changes
 * with the fraction of the segment inside the feature, (p - s_f) / (s_b - s_f), on the scale of
 * the distance to the feature, not of the feature's width.
 */
struct NodeDensity
{
  std::vector<double> knots, mass; ///< knots; per interval its share of the variation
  double a = 0.0, b = 1.0, share = 1.0, tail = 0.0;

  double operator()(double s) const
  {
    double r = this->share * (s - this->a) / (this->b - this->a);
    for (std::size_t j = 0; j + 1 < this->knots.size(); ++j)
    {
      if (this->mass[j] == 0.0)
      {
        continue;
      }
      const double lo = this->knots[j], hi = this->knots[j + 1], w = hi - lo;
      double f = std::clamp(s - lo, 0.0, w) / w;
      double total = 1.0;
      if (this->tail > 0.0)
      {
        const double left = std::log1p((lo - this->a) / w);
        const double right = std::log1p((this->b - hi) / w);
        total += this->tail * (left + right);
        f += this->tail *
          (s < lo ? left - std::log1p((lo - s) / w)
                  : left + (s > hi ? std::log1p((s - hi) / w) : 0.0));
      }
      r += (1.0 - this->share) * this->mass[j] * f / total;
    }
    return r;
  }

  /// The s in [lo, hi] with R(s) = target (bisection; R is continuous and increasing).
  double Inverse(double target, double lo, double hi) const
  {
    for (int it = 0; it < 200 && hi - lo > 1e-15 * (std::abs(lo) + std::abs(hi)); ++it)
    {
      const double mid = 0.5 * lo + 0.5 * hi;
      if (mid <= lo || mid >= hi)
      {
        break;
      }
      ((*this)(mid) < target ? lo : hi) = mid;
    }
    return 0.5 * lo + 0.5 * hi;
  }
};
} // namespace

std::vector<double> TransferFunctionScalarNodes(const TransferFunction& tf,
  const std::vector<Isosurface>& isosurfaces, double a, double b, int n, double uniformShare,
  double tailWeight, bool& holdsAll)
{
  holdsAll = true;
  std::vector<double> nodes;
  if (n <= 2 || !tf.IsValid() || !(a < b))
  {
    for (int i = 0; i < n; ++i)
    {
      nodes.push_back(UniformNode(a, b, i, n));
    }
    holdsAll = n >= 2 || tf.Breakpoints().empty();
    return nodes;
  }
  // the knots: the range's ends and every breakpoint and isovalue inside it
  NodeDensity density;
  std::vector<double>& knots = density.knots;
  knots.push_back(a);
  for (double p : tf.Breakpoints())
  {
    if (p > a && p < b)
    {
      knots.push_back(p);
    }
  }
  for (const Isosurface& iso : isosurfaces)
  {
    if (iso.value > a && iso.value < b)
    {
      knots.push_back(iso.value);
    }
  }
  knots.push_back(b);
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
  const int intervals = int(knots.size()) - 1;
  const int cells = n - 1;
  // each interval's variation, with half of each end's jump
  density.mass.assign(std::size_t(intervals), 0.0);
  double totalVariation = 0.0;
  for (int j = 0; j < intervals; ++j)
  {
    const double lo = knots[std::size_t(j)], hi = knots[std::size_t(j) + 1];
    double v = IntervalVariation(tf, lo, hi);
    v += 0.5 * (j > 0 ? JumpAt(tf, lo) : 0.0) + 0.5 * (j + 1 < intervals ? JumpAt(tf, hi) : 0.0);
    density.mass[std::size_t(j)] = v;
    totalVariation += v;
  }
  for (double& m : density.mass)
  {
    m = totalVariation > 0.0 ? m / totalVariation : 0.0;
  }
  density.a = a;
  density.b = b;
  // a floor keeps the density positive (share 0 on a flat stretch)
  density.share = totalVariation > 0.0 ? std::max(uniformShare, 1e-9) : 1.0;
  density.tail = intervals <= MaximumTailedIntervals ? tailWeight : 0.0;
  nodes.reserve(std::size_t(n));
  if (intervals > cells)
  {
    // more intervals than cells: equidistribute the density over the whole range
    holdsAll = false;
    nodes.push_back(a);
    for (int i = 1; i < cells; ++i)
    {
      nodes.push_back(density.Inverse(double(i) / double(cells), nodes.back(), b));
    }
    nodes.push_back(b);
    return nodes;
  }
  // one cell each, the rest by the highest quotient mass / (cells + 1) (D'Hondt)
  std::vector<double> at(knots.size());
  for (std::size_t k = 0; k < knots.size(); ++k)
  {
    at[k] = density(knots[k]);
  }
  std::vector<int> count(static_cast<std::size_t>(intervals), 1);
  std::priority_queue<std::pair<double, int>> next;
  for (int j = 0; j < intervals; ++j)
  {
    next.push({ (at[std::size_t(j) + 1] - at[std::size_t(j)]) / 2.0, -j }); // ties: lower first
  }
  for (int left = cells - intervals; left > 0; --left)
  {
    const int j = -next.top().second;
    next.pop();
    ++count[std::size_t(j)];
    next.push(
      { (at[std::size_t(j) + 1] - at[std::size_t(j)]) / double(count[std::size_t(j)] + 1), -j });
  }
  // inside each interval its cells equidistribute the density
  for (int j = 0; j < intervals; ++j)
  {
    const double lo = knots[std::size_t(j)], hi = knots[std::size_t(j) + 1];
    const double r0 = at[std::size_t(j)], r1 = at[std::size_t(j) + 1];
    const int c = count[std::size_t(j)];
    nodes.push_back(lo);
    for (int k = 1; k < c; ++k)
    {
      nodes.push_back(density.Inverse(r0 + (r1 - r0) * double(k) / double(c), nodes.back(), hi));
    }
  }
  nodes.push_back(b);
  return nodes;
}

double PreIntegrationTable::ScalarAt(int i) const
{
  if (i >= 0 && i < int(this->Nodes.size()))
  {
    return this->Nodes[std::size_t(i)];
  }
  return UniformNode(this->Options.scalarMin, this->Options.scalarMax, i, this->Ns);
}

std::vector<int> PreIntegrationTable::ScalarAxisKnots() const
{
  std::vector<int> knots;
  const int n = int(this->Nodes.size());
  if (n == 0)
  {
    return knots;
  }
  knots.push_back(0);
  if (this->Options.scalarAxis == ScalarAxis::TransferFunction)
  {
    for (int i = 1; i + 1 < n; ++i)
    {
      const double before = this->Nodes[std::size_t(i)] - this->Nodes[std::size_t(i) - 1];
      const double after = this->Nodes[std::size_t(i) + 1] - this->Nodes[std::size_t(i)];
      if (std::abs(after - before) > 1e-9 * (after + before))
      {
        knots.push_back(i);
      }
    }
  }
  if (n > 1)
  {
    knots.push_back(n - 1);
  }
  return knots;
}

double PreIntegrationTable::LengthAt(int front, int back, int k) const
{
  if (!HasOpticalAxis(this->Options) || this->Nl <= 1)
  {
    return this->LengthAt(k);
  }
  const double tauBar =
    this->Function.AverageExtinction(this->ScalarAt(front), this->ScalarAt(back));
  return OpticalSliceLength(tauBar, this->Options.length, k, this->Nl);
}

double PreIntegrationTable::LengthAt(int k) const
{
  if (this->Nl <= 1)
  {
    return this->Options.length;
  }
  return this->Options.length * (double(k) / double(this->Nl - 1));
}

double PreIntegrationTable::ScalarCoordinate(double s) const
{
  if (this->Ns <= 1)
  {
    return 0.0;
  }
  if (this->Options.scalarAxis == ScalarAxis::TransferFunction &&
    int(this->Nodes.size()) == this->Ns)
  {
    // m(s): the cell of s by bisection, linear inside it
    const std::vector<double>& nodes = this->Nodes;
    if (!(s > nodes.front()))
    {
      return 0.0;
    }
    if (!(s < nodes.back()))
    {
      return double(this->Ns - 1);
    }
    const std::size_t i =
      std::size_t(std::upper_bound(nodes.begin(), nodes.end(), s) - nodes.begin()) - 1;
    const double width = nodes[i + 1] - nodes[i];
    return double(i) + (width > 0.0 ? std::clamp((s - nodes[i]) / width, 0.0, 1.0) : 0.0);
  }
  const double a = this->Options.scalarMin;
  const double b = this->Options.scalarMax;
  const double x = (s - a) / (b - a) * double(this->Ns - 1);
  return std::clamp(x, 0.0, double(this->Ns - 1));
}

void PreIntegrationTable::Fetch(
  double x, double y, double z, TableInterpolation interpolation, double out[4]) const
{
  if (interpolation == TableInterpolation::Nearest)
  {
    const float* e = this->Entry(int(x + 0.5), int(y + 0.5), int(z + 0.5));
    for (int c = 0; c < 4; ++c)
    {
      out[c] = e[c];
    }
    return;
  }
  const int x0 = std::min(int(x), this->Ns - 1);
  const int y0 = std::min(int(y), this->Ns - 1);
  const int z0 = std::min(int(z), this->Nl - 1);
  const int x1 = std::min(x0 + 1, this->Ns - 1);
  const int y1 = std::min(y0 + 1, this->Ns - 1);
  const int z1 = std::min(z0 + 1, this->Nl - 1);
  const double fx = x - x0;
  const double fy = y - y0;
  const double fz = z - z0;
  for (int c = 0; c < 4; ++c)
  {
    out[c] = 0.0;
  }
  for (int corner = 0; corner < 8; ++corner)
  {
    const bool bx = corner & 1;
    const bool by = corner & 2;
    const bool bz = corner & 4;
    const double w = (bx ? fx : 1.0 - fx) * (by ? fy : 1.0 - fy) * (bz ? fz : 1.0 - fz);
    if (w == 0.0)
    {
      continue;
    }
    const float* e = this->Entry(bx ? x1 : x0, by ? y1 : y0, bz ? z1 : z0);
    for (int c = 0; c < 4; ++c)
    {
      out[c] += w * double(e[c]);
    }
  }
}

SegmentRGBA PreIntegrationTable::Lookup(
  double sf, double sb, double length, TableInterpolation interpolation) const
{
  SegmentRGBA out;
  if (this->Data.empty() || !std::isfinite(sf) || !std::isfinite(sb) || !std::isfinite(length) ||
    length < 0.0)
  {
    return out;
  }
  const double x = this->ScalarCoordinate(sf);
  const double y = this->ScalarCoordinate(sb);
  if (HasOpticalAxis(this->Options))
  {
    // the mean extinction (the same in every slice), alpha exact for it, the colour at the
    // entry's own slice coordinate (3D) or scaled from l_bar (2D)
    double v0[4];
    this->Fetch(x, y, 0.0, interpolation, v0);
    const double tauBar = std::max(v0[3], 0.0);
    const double lMax = this->Options.length;
    out.alpha = std::clamp(-std::expm1(-tauBar * length), 0.0, 1.0);
    glm::dvec3 color(v0[0], v0[1], v0[2]);
    if (this->Options.method == PreIntegrationMethod::Exact3D && this->Nl > 1)
    {
      const double z =
        OpticalCoordinate(tauBar, lMax, std::min(length, lMax)) * double(this->Nl - 1);
      double v[4];
      this->Fetch(x, y, z, interpolation, v);
      color = glm::dvec3(v[0], v[1], v[2]);
    }
    else if (this->Options.method == PreIntegrationMethod::LinearLength2D)
    {
      const double depth = tauBar * lMax;
      color *= depth > 1e-9 ? out.alpha / -std::expm1(-depth) : length / lMax;
    }
    out.color = glm::clamp(color, glm::dvec3(0.0), glm::dvec3(std::numeric_limits<double>::max()));
    return out;
  }
  double z = 0.0;
  if (HasLengthAxis(this->Options.method) && this->Nl > 1)
  {
    z = std::clamp(length / this->Options.length * double(this->Nl - 1), 0.0, double(this->Nl - 1));
  }
  double v[4];
  this->Fetch(x, y, z, interpolation, v);
  glm::dvec3 color(v[0], v[1], v[2]);
  double alpha = v[3];
  switch (this->Options.method)
  {
    case PreIntegrationMethod::LinearLength2D:
    {
      // Eq. 3.2 (the §3.1 blend (1 - (l / l_bar) alpha_2D) C~; the printed bracket is misplaced): linear in l / l_bar, clamped so alpha <= 1
      double factor = length / this->Options.length;
      if (alpha > 0.0 && factor * alpha > 1.0)
      {
        factor = 1.0 / alpha;
      }
      color *= factor;
      alpha *= factor;
      break;
    }
    case PreIntegrationMethod::IntegralFunctions:
    case PreIntegrationMethod::IntegralFunctionsAttenuated:
    {
      const double tau = alpha;
      const double depth = length * tau;
      alpha = -std::expm1(-depth);
      if (this->Options.method == PreIntegrationMethod::IntegralFunctions)
      {
        color *= length; // Eqs. 2.11 / 2.12: no attenuation inside the segment
      }
      else
      {
        color *= depth > 0.0 ? alpha / tau : length;
      }
      if (this->Function.GetColorKind() == ColorKind::NonAssociated)
      {
        color = glm::min(color, alpha * this->ColorClamp);
      }
      break;
    }
    default:
      break;
  }
  const double big = std::numeric_limits<double>::max();
  out.color = glm::clamp(color, glm::dvec3(0.0), glm::dvec3(big));
  out.alpha = std::clamp(alpha, 0.0, 1.0);
  return out;
}

Status BuildPreIntegrationTable(const TransferFunction& tf,
  const PreIntegrationTableOptions& options, PreIntegrationTable& table, ProgressVisitor* progress)
{
  table = PreIntegrationTable();
  if (!tf.IsValid())
  {
    return Status::Error("the transfer function is not valid");
  }
  Status status = ValidateOptions(options);
  if (!status.IsOk())
  {
    return status;
  }
  const int n = options.scalarResolution;
  const int nl = HasLengthAxis(options.method) ? options.lengthResolution : 1;
  const std::int64_t entries = std::int64_t(n) * n * nl;
  if (entries * 4 * std::int64_t(sizeof(float)) > MaximumBytes)
  {
    return Status::Error("the table would exceed 4 GiB");
  }
  try
  {
    table.Data.assign(std::size_t(entries) * 4, 0.0f);
  }
  catch (const std::bad_alloc&)
  {
    table = PreIntegrationTable();
    return Status::Error("out of memory for the table");
  }
  table.Options = options;
  std::sort(table.Options.isosurfaces.begin(), table.Options.isosurfaces.end(),
    [](const Isosurface& a, const Isosurface& b) { return a.value < b.value; });
  table.Function = tf;
  table.Ns = n;
  table.Nl = nl;
  table.ColorClamp = tf.MaximumColor();
  table.AllBreakpoints = true;
  if (options.scalarAxis == ScalarAxis::TransferFunction)
  {
    table.Nodes = TransferFunctionScalarNodes(tf, table.Options.isosurfaces, options.scalarMin,
      options.scalarMax, n, options.uniformShare, options.tailWeight, table.AllBreakpoints);
  }
  else
  {
    table.Nodes.resize(std::size_t(n));
    for (int i = 0; i < n; ++i)
    {
      table.Nodes[std::size_t(i)] = UniformNode(options.scalarMin, options.scalarMax, i, n);
    }
  }

  bool completed = true;
  if (IsIntegralFunctions(options.method))
  {
    completed = BuildIntegralFunctionTable(table, tf, table.Data, progress);
  }
  else
  {
    float* data = table.Data.data();
    completed =
      ForEachRow(n, progress, [&](int back) { ComputeRow(table, tf, data, back, true, 0.0, 0.0); });
  }
  if (!completed)
  {
    table = PreIntegrationTable();
    return Status::Aborted();
  }
  if (options.errorSamples > 0 && options.method != PreIntegrationMethod::Isosurfaces &&
    options.method != PreIntegrationMethod::IsoStoppedVolume)
  {
    EstimateTableError(table, tf, options.errorSamples,
      options.errorLength > 0.0 ? options.errorLength : options.length, 1, table.Estimate);
  }
  return Status::Ok();
}

Status UpdatePreIntegrationTable(const TransferFunction& tf, PreIntegrationTable& table,
  ProgressVisitor* progress, TableUpdateReport* report)
{
  TableUpdateReport local;
  TableUpdateReport& r = report ? *report : local;
  r = TableUpdateReport();
  if (!tf.IsValid())
  {
    return Status::Error("the transfer function is not valid");
  }
  if (table.IsEmpty())
  {
    return Status::Error("the table is empty: build it first");
  }
  r.totalEntries = table.NumberOfEntries();
  bool differ = false;
  double low = 0.0;
  double high = 0.0;
  ChangedScalarRange(table.Function, tf, differ, low, high);
  r.changed = differ;
  r.changedLow = low;
  r.changedHigh = high;
  if (!differ)
  {
    return Status::Ok();
  }
  const PreIntegrationMethod method = table.Options.method;
  if (table.Options.scalarAxis == ScalarAxis::TransferFunction &&
    method != PreIntegrationMethod::Isosurfaces)
  {
    // the nodes follow the function: where they move, every entry moves (a rebuild)
    bool holdsAll = true;
    const std::vector<double> nodes = TransferFunctionScalarNodes(tf, table.Options.isosurfaces,
      table.Options.scalarMin, table.Options.scalarMax, table.Ns, table.Options.uniformShare,
      table.Options.tailWeight, holdsAll);
    if (nodes != table.Nodes)
    {
      const PreIntegrationTableOptions options = table.Options;
      const Status st = BuildPreIntegrationTable(tf, options, table, progress);
      r.full = true;
      r.updatedEntries = st.HasResult() ? table.NumberOfEntries() : 0;
      return st;
    }
  }
  table.Function = tf;
  table.ColorClamp = tf.MaximumColor();
  if (method == PreIntegrationMethod::Isosurfaces)
  {
    return Status::Ok(); // independent of the transfer function
  }
  bool completed = true;
  if (IsIntegralFunctions(method))
  {
    r.full = true;
    r.updatedEntries = r.totalEntries;
    completed = BuildIntegralFunctionTable(table, tf, table.Data, progress);
  }
  else
  {
    const int n = table.Ns;
    std::atomic<std::int64_t> updated{ 0 };
    float* data = table.Data.data();
    completed = ForEachRow(n, progress,
      [&](int back) { updated += ComputeRow(table, tf, data, back, false, low, high); });
    r.updatedEntries = updated.load();
    r.full = r.updatedEntries == r.totalEntries;
  }
  if (completed && table.Options.errorSamples > 0 &&
    method != PreIntegrationMethod::IsoStoppedVolume)
  {
    const PreIntegrationTableOptions& o = table.Options;
    EstimateTableError(
      table, tf, o.errorSamples, o.errorLength > 0.0 ? o.errorLength : o.length, 1, table.Estimate);
  }
  return completed ? Status::Ok() : Status::Aborted();
}

Status EstimateTableError(const PreIntegrationTable& table, const TransferFunction& tf, int samples,
  double maxLength, std::uint64_t seed, TableErrorEstimate& estimate)
{
  estimate = TableErrorEstimate();
  const PreIntegrationMethod method = table.GetMethod();
  if (table.IsEmpty() || !tf.IsValid())
  {
    return Status::Error("no table or no valid transfer function");
  }
  if (method == PreIntegrationMethod::Isosurfaces ||
    method == PreIntegrationMethod::IsoStoppedVolume)
  {
    return Status::Error("the error estimate is for volume tables (no isosurfaces)");
  }
  if (samples < 0 || !(std::isfinite(maxLength) && maxLength >= 0.0))
  {
    return Status::Error("samples must be >= 0 and maxLength finite and >= 0");
  }
  const PreIntegrationTableOptions& o = table.GetOptions();
  const double a = o.scalarMin, b = o.scalarMax;
  // the intervals between consecutive breakpoints inside the range (axis-independent)
  std::vector<double> knots{ a };
  for (double p : tf.Breakpoints())
  {
    if (p > a && p < b)
    {
      knots.push_back(p);
    }
  }
  knots.push_back(b);
  const std::vector<linear::ControlPoint<double>> points = MakeControlPoints<double>(tf);
  const int count = int(points.size());
  const bool associated = tf.GetColorKind() == ColorKind::Associated;
  SplitMix64 random(seed);
  const auto unit = [&random]() { return 0.5 * random.NextSigned() + 0.5; };
  const auto scalar = [&]() {
    if (random.Next() & 1)
    {
      return a + (b - a) * unit();
    }
    const std::size_t j = std::size_t(random.Next() % (knots.size() - 1));
    return knots[j] + (knots[j + 1] - knots[j]) * unit();
  };
  double sum = 0.0;
  for (int i = 0; i < samples; ++i)
  {
    const double sf = scalar();
    const double sb = scalar();
    const double l = method == PreIntegrationMethod::Exact2D ? o.length : maxLength * unit();
    const linear::SegmentColor<double> exact =
      linear::IntegrateAcrossControlPoints(points.data(), count, sf, sb, l, associated, count + 2);
    const SegmentRGBA got = table.Lookup(sf, sb, l, TableInterpolation::Linear);
    double e = std::abs(got.alpha - exact.alpha);
    for (int c = 0; c < 3; ++c)
    {
      e = std::max(e, std::abs(got.color[c] - exact.color[c]));
    }
    sum += e * e;
    if (e > estimate.maximum || i == 0)
    {
      estimate.maximum = e;
      estimate.worstFront = sf;
      estimate.worstBack = sb;
      estimate.worstLength = l;
    }
  }
  estimate.samples = samples;
  estimate.rms = samples > 0 ? std::sqrt(sum / samples) : 0.0;
  return Status::Ok();
}

Status AverageCellThickness(const TetMesh& mesh, double& thickness)
{
  thickness = 0.0;
  if (mesh.NumberOfCells() == 0)
  {
    return Status::Error("the mesh has no cells");
  }
  double volume = 0.0;
  double area = 0.0;
  for (Index t = 0; t < mesh.NumberOfCells(); ++t)
  {
    glm::dvec3 p[4];
    for (int k = 0; k < 4; ++k)
    {
      const Index id = mesh.Tets().Vertex(t, k);
      if (id < 0 || id >= mesh.NumberOfPoints())
      {
        return Status::Error("cell " + std::to_string(t) + " has a point id out of range");
      }
      p[k] = mesh.Point(id);
    }
    volume += std::abs(glm::dot(p[1] - p[0], glm::cross(p[2] - p[0], p[3] - p[0]))) / 6.0;
    for (int f = 0; f < 4; ++f)
    {
      const glm::dvec3& a = p[TetMesh::FaceVertex[f][0]];
      const glm::dvec3& b = p[TetMesh::FaceVertex[f][1]];
      const glm::dvec3& c = p[TetMesh::FaceVertex[f][2]];
      area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
  }
  if (!std::isfinite(volume) || !std::isfinite(area))
  {
    return Status::Error("NaN or Inf coordinates");
  }
  if (!(area > 0.0))
  {
    return Status::Error("the cells have no surface area");
  }
  thickness = 4.0 * volume / area;
  return Status::Ok();
}

} // namespace gum
