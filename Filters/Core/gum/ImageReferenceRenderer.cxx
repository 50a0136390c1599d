// SPDX-License-Identifier: BSD-3-Clause
#include "gum/ImageReferenceRenderer.h"

#include "gum/GaussKronrod.h"
#include "gum/LinearPieceIntegral.h"
#include "gum/Parallel.h"
#include "gum/ReferenceRenderer.h"
#include "gum/SegmentIntegrator.h"

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace gum
{

namespace
{

double MaxChannel(const glm::dvec3& v)
{
  return std::max(std::abs(v.x), std::max(std::abs(v.y), std::abs(v.z)));
}

/// A polynomial of degree <= 3 in w: c[0] + c[1] w + c[2] w^2 + c[3] w^3.
struct Cubic
{
  double c[4] = { 0.0, 0.0, 0.0, 0.0 };
  double At(double w) const
  {
    return this->c[0] + w * (this->c[1] + w * (this->c[2] + w * this->c[3]));
  }
};

/// p + (q - p) (a + b w): one step of the trilinear interpolation along the ray (degree + 1).
Cubic LerpAlong(const Cubic& p, const Cubic& q, double a, double b)
{
  Cubic r;
  for (int k = 0; k < 4; ++k)
  {
    const double d = q.c[k] - p.c[k];
    r.c[k] += p.c[k] + d * a;
    if (k < 3)
    {
      r.c[k + 1] += d * b;
    }
  }
  return r;
}

/**
 * The trilinear field of one voxel cell along a ray part: corner values v (bit 0: x, bit 1: y,
 * bit 2: z), cell coordinates f0 at w = 0 and f1 at w = 1. Interpolated along x, then y, then z
 * (differences of values, as the trilinear formula itself), so s(w) is exact up to rounding.
 */
Cubic CellCubic(const double v[8], const double f0[3], const double f1[3])
{
  const double ax = f0[0], bx = f1[0] - f0[0];
  const double ay = f0[1], by = f1[1] - f0[1];
  const double az = f0[2], bz = f1[2] - f0[2];
  Cubic e[4];
  for (int yz = 0; yz < 4; ++yz)
  {
    Cubic lo, hi;
    lo.c[0] = v[2 * yz];
    hi.c[0] = v[2 * yz + 1];
    e[yz] = LerpAlong(lo, hi, ax, bx);
  }
  const Cubic f0z = LerpAlong(e[0], e[1], ay, by);
  const Cubic f1z = LerpAlong(e[2], e[3], ay, by);
  return LerpAlong(f0z, f1z, az, bz);
}

/// Roots of s'(w) = c1 + 2 c2 w + 3 c3 w^2 strictly inside (0, 1), ascending (at most two).
int ExtremaInside(const Cubic& s, double roots[2])
{
  const double a = 3.0 * s.c[3], b = 2.0 * s.c[2], c = s.c[1];
  const double scale = std::abs(a) + std::abs(b) + std::abs(c);
  int n = 0;
  double r[2];
  if (!(scale > 0.0))
  {
    return 0;
  }
  if (std::abs(a) <= 1e-14 * scale)
  {
    if (std::abs(b) > 1e-14 * scale)
    {
      r[n++] = -c / b;
    }
  }
  else
  {
    const double disc = b * b - 4.0 * a * c;
    if (disc > 0.0)
    {
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      r[n++] = q / a;
      if (q != 0.0)
      {
        r[n++] = c / q;
      }
    }
  }
  int kept = 0;
  for (int k = 0; k < n; ++k)
  {
    if (r[k] > 0.0 && r[k] < 1.0)
    {
      roots[kept++] = r[k];
    }
  }
  if (kept == 2 && roots[0] > roots[1])
  {
    std::swap(roots[0], roots[1]);
  }
  return kept;
}

/// The w in [wa, wb] where the monotone s crosses `level` (s(wa) on the `up ? below : above` side).
double Crossing(const Cubic& s, double wa, double wb, double level, bool up)
{
  double a = wa, b = wb;
  for (int it = 0; it < 200; ++it)
  {
    const double m = 0.5 * (a + b);
    if (!(m > a && m < b))
    {
      break;
    }
    const bool before = up ? s.At(m) < level : s.At(m) > level;
    (before ? a : b) = m;
  }
  return 0.5 * (a + b);
}

/// Shared state of one ray.
struct RayState
{
  const TransferFunction& tf;
  const ImageReferenceOptions& options;
  ImageRayStatistics& stats;
  glm::dvec3 color{ 0.0 };
  double depth = 0.0;
  bool stopped = false; ///< truncated (the rest of the ray is below the bound) or opaque
  bool opaque = false;  ///< stopped by an opaque isosurface (exactly: nothing behind counts)
  double truncatedAt = 0.0;
};

/// The voxel cell a cell segment lies in, for the gradients of shaded isosurfaces: corner
/// values v (bit 0: x, bit 1: y, bit 2: z), cell coordinates at the segment's ends, the spacing
/// and the unit direction towards the eye.
struct CellFrame
{
  const double* v = nullptr;
  const double* f0 = nullptr;
  const double* f1 = nullptr;
  glm::dvec3 spacing{ 1.0 };
  glm::dvec3 toEye{ 0.0, 0.0, 1.0 };

  /// The gradient (world units) of the cell's trilinear field at the segment's fraction w.
  glm::dvec3 Gradient(double w) const
  {
    const double x = this->f0[0] + w * (this->f1[0] - this->f0[0]);
    const double y = this->f0[1] + w * (this->f1[1] - this->f0[1]);
    const double z = this->f0[2] + w * (this->f1[2] - this->f0[2]);
    const double* c = this->v;
    const double dx = (1 - y) * (1 - z) * (c[1] - c[0]) + y * (1 - z) * (c[3] - c[2]) +
      (1 - y) * z * (c[5] - c[4]) + y * z * (c[7] - c[6]);
    const double dy = (1 - x) * (1 - z) * (c[2] - c[0]) + x * (1 - z) * (c[3] - c[1]) +
      (1 - x) * z * (c[6] - c[4]) + x * z * (c[7] - c[5]);
    const double dz = (1 - x) * (1 - y) * (c[4] - c[0]) + x * (1 - y) * (c[5] - c[1]) +
      (1 - x) * y * (c[6] - c[2]) + x * y * (c[7] - c[3]);
    return glm::dvec3(dx, dy, dz) / this->spacing;
  }
};

/// Composites isosurface `iso` met running up (or down) the scalar into the ray, at the
/// fraction w of the cell segment `cell` (lit when the options say so).
void CompositeIsosurface(
  RayState& ray, const Isosurface& iso, bool up, const CellFrame& cell, double w)
{
  const double front = std::exp(-ray.depth);
  const glm::dvec3 rgb = up ? iso.colorIncreasing : iso.colorDecreasing;
  const IsosurfaceLighting& lighting = ray.options.lighting;
  ray.color += front * iso.opacity *
    (lighting.enabled ? ShadeIsosurface(lighting, rgb, cell.Gradient(w), cell.toEye) : rgb);
  ray.stats.isoCrossings += 1;
  if (iso.opacity >= 1.0)
  {
    ray.depth = std::numeric_limits<double>::infinity();
    ray.stopped = ray.opaque = true;
    return;
  }
  ray.depth += -std::log1p(-iso.opacity);
}

/// A crossing of a breakpoint (iso < 0) or of isosurface `iso` at scalar `level`.
struct Event
{
  double level;
  int iso;
};

/**
 * One piece of a cell segment on which the transfer function piece P applies: the field
 * g(y) = s(w0 + y (w1 - w0)) - reference, y in [0, 1], length lp; integrates it into the ray.
 */
struct PieceIntegrand
{
  const TransferFunction::Piece& piece;
  bool associated = false;
  bool finite = false; ///< a piece between two breakpoints (not an end piece)
  double e[4];         ///< g(y) - its scalar relative to piece.low
  double width = 1.0;  ///< piece.high - piece.low
  double slope = 0.0;  ///< d tau / d s
  double lp = 0.0;     ///< world length

  PieceIntegrand(const TransferFunction::Piece& p, bool assoc) : piece(p), associated(assoc) {}

  double Relative(double y) const
  {
    return std::clamp(
      (this->e[0] + y * (this->e[1] + y * (this->e[2] + y * this->e[3]))) / this->width, 0.0, 1.0);
  }
  /// Optical depth from y = 0 to y (exact antiderivative of the unclamped quartic).
  double Depth(double y) const
  {
    if (!this->finite)
    {
      return this->lp * this->piece.extinctionLow * y;
    }
    const double g =
      y * (this->e[0] + y * (this->e[1] / 2.0 + y * (this->e[2] / 3.0 + y * this->e[3] / 4.0)));
    return std::max(0.0, this->lp * (this->piece.extinctionLow * y + this->slope * g));
  }
  /// The emitted colour density (per unit length) at y.
  glm::dvec3 Emission(double y) const
  {
    if (!this->finite)
    {
      return this->associated ? this->piece.colorLow
                              : this->piece.extinctionLow * this->piece.colorLow;
    }
    const double r = this->Relative(y);
    const glm::dvec3 c = this->piece.colorLow + r * (this->piece.colorHigh - this->piece.colorLow);
    if (this->associated)
    {
      return c;
    }
    const double tau =
      this->piece.extinctionLow + r * (this->piece.extinctionHigh - this->piece.extinctionLow);
    return tau * c;
  }
};

/// GK15 of lp * emission * e^-depth over [y0, y1]; returns K and sets G (Gauss 7).
glm::dvec3 Kronrod(const PieceIntegrand& f, double y0, double y1, glm::dvec3& gauss)
{
  const double half = 0.5 * (y1 - y0);
  const double centre = 0.5 * (y0 + y1);
  auto value = [&](double y) { return f.Emission(y) * std::exp(-f.Depth(y)); };
  const glm::dvec3 mid = value(centre);
  glm::dvec3 k = gk15::KronrodWeight[7] * mid;
  glm::dvec3 g = gk15::GaussWeight[3] * mid;
  for (int i = 0; i < 7; ++i)
  {
    const double x = half * gk15::KronrodNode[i];
    const glm::dvec3 pair = value(centre - x) + value(centre + x);
    k += gk15::KronrodWeight[i] * pair;
    if (i % 2 == 1)
    {
      g += gk15::GaussWeight[i / 2] * pair;
    }
  }
  gauss = g * (half * f.lp);
  return k * (half * f.lp);
}

/// Integrates one piece into the ray (adaptive, front to back, stops at the truncation depth).
void IntegratePiece(RayState& ray, const PieceIntegrand& f, bool constant)
{
  const ImageReferenceOptions& o = ray.options;
  const double pieceDepth = f.Depth(1.0);
  if (constant)
  {
    // tau and colour constant: closed form
    const double tau = f.finite
      ? f.piece.extinctionLow + f.Relative(0.5) * (f.piece.extinctionHigh - f.piece.extinctionLow)
      : f.piece.extinctionLow;
    const double r = f.finite ? f.Relative(0.5) : 0.0;
    const glm::dvec3 c = f.piece.colorLow + r * (f.piece.colorHigh - f.piece.colorLow);
    const double d = tau * f.lp;
    const double front = std::exp(-ray.depth);
    if (f.associated)
    {
      const double m = d > 0.0 ? linear::OneMinusExp(d) / d : 1.0;
      ray.color += front * f.lp * m * c;
    }
    else
    {
      ray.color += front * linear::OneMinusExp(d) * c;
    }
    ray.depth += d;
    return;
  }
  struct Panel
  {
    double y0, y1;
    int level;
  };
  thread_local std::vector<Panel> stack;
  stack.clear();
  stack.push_back({ 0.0, 1.0, 0 });
  while (!stack.empty())
  {
    const Panel p = stack.back();
    stack.pop_back();
    const double u0 = f.Depth(p.y0);
    const double u1 = f.Depth(p.y1);
    if (ray.depth + u0 > o.truncationDepth)
    {
      ray.stopped = true;
      ray.truncatedAt = ray.depth + u0;
      return;
    }
    const double mid = 0.5 * (p.y0 + p.y1);
    const bool canSplit = p.level < o.maxBisections && mid > p.y0 && mid < p.y1;
    if (u1 - u0 > o.panelDepth && canSplit)
    {
      stack.push_back({ mid, p.y1, p.level + 1 });
      stack.push_back({ p.y0, mid, p.level + 1 });
      continue;
    }
    glm::dvec3 gauss;
    const glm::dvec3 kronrod = Kronrod(f, p.y0, p.y1, gauss);
    ray.stats.evaluations += 15;
    const double front = std::exp(-ray.depth);
    const double error = MaxChannel(kronrod - gauss) * front;
    const bool accurate =
      error <= o.relativeTolerance * MaxChannel(kronrod) * front + o.absoluteTolerance;
    if (!accurate && canSplit)
    {
      stack.push_back({ mid, p.y1, p.level + 1 });
      stack.push_back({ p.y0, mid, p.level + 1 });
      continue;
    }
    ray.stats.unconverged += accurate ? 0 : 1;
    ray.stats.panels += 1;
    ray.stats.residual += error;
    ray.color += front * kronrod;
  }
  ray.depth += pieceDepth;
}

/// Integrates one cell segment (field cubic s over w in [0, 1], world length `length`).
void IntegrateCell(RayState& ray, const Cubic& s, double length, const CellFrame& cell)
{
  const TransferFunction& tf = ray.tf;
  const ImageReferenceOptions& o = ray.options;
  const bool associated = tf.GetColorKind() == ColorKind::Associated;
  const double scale = std::abs(s.c[0]) + std::abs(s.c[1]) + std::abs(s.c[2]) + std::abs(s.c[3]);
  const std::vector<Isosurface>& isos = o.isosurfaces;
  bool isoInside = false;
  if (!isos.empty())
  {
    const double s0 = s.c[0], s1 = s.c[0] + s.c[1] + s.c[2] + s.c[3];
    const double lo = std::min(s0, s1) - 1e-9 * scale, hi = std::max(s0, s1) + 1e-9 * scale;
    const auto at = std::lower_bound(
      isos.begin(), isos.end(), lo, [](const Isosurface& a, double v) { return a.value < v; });
    isoInside = at != isos.end() && at->value <= hi;
  }
  if (o.linearShortcut && !isoInside && !o.isosurfacesOnly &&
    std::abs(s.c[2]) + std::abs(s.c[3]) <= 1e-13 * scale)
  {
    SegmentIntegrationOptions linear;
    linear.relativeTolerance = std::min(1e-3, o.relativeTolerance);
    SegmentIntegrationResult r;
    const double sf = s.c[0];
    const double sb = s.c[0] + s.c[1] + s.c[2] + s.c[3];
    if (IntegrateSegment(tf, sf, sb, length, linear, r).HasResult())
    {
      const double front = std::exp(-ray.depth);
      ray.color += front * r.rgba.color;
      ray.stats.residual += front * r.colorError;
      ray.stats.evaluations += r.evaluations;
      ray.depth += r.opticalDepth;
      ray.stats.linearSegments += 1;
    }
    return;
  }
  // monotone parts: cut at the extrema of the cubic
  double cuts[4] = { 0.0, 0.0, 0.0, 1.0 };
  double roots[2];
  const int extrema = ExtremaInside(s, roots);
  int ncuts = 1;
  for (int k = 0; k < extrema; ++k)
  {
    cuts[ncuts++] = roots[k];
  }
  cuts[ncuts++] = 1.0;
  const std::vector<double>& breakpoints = tf.Breakpoints();
  for (int part = 0; part + 1 < ncuts && !ray.stopped; ++part)
  {
    const double wa = cuts[part], wb = cuts[part + 1];
    if (!(wb > wa))
    {
      continue;
    }
    const double sa = s.At(wa), sb = s.At(wb);
    const bool up = sb > sa;
    // the transfer function piece at the part's start, on the side the field runs to
    std::size_t index = up || sa == sb ? tf.PieceIndex(sa) : tf.PieceIndexFromAbove(sa);
    // the crossings in the order the ray meets them: breakpoints strictly between sa and sb,
    // isovalues in (sa, sb] running up, [sb, sa) running down (so a ray counts each once)
    thread_local std::vector<Event> events;
    events.clear();
    const double low = std::min(sa, sb), high = std::max(sa, sb);
    if (sa != sb)
    {
      for (auto b = std::upper_bound(breakpoints.begin(), breakpoints.end(), low);
           b != breakpoints.end() && *b < high; ++b)
      {
        events.push_back({ *b, -1 });
      }
      for (std::size_t k = 0; k < isos.size(); ++k)
      {
        const double v = isos[k].value;
        if (up ? (v > sa && v <= sb) : (v >= sb && v < sa))
        {
          events.push_back({ v, int(k) });
        }
      }
      std::sort(events.begin(), events.end(), [up](const Event& a, const Event& b) {
        return up ? a.level < b.level : a.level > b.level;
      });
    }
    const std::size_t crossings = events.size();
    double w0 = wa;
    for (std::size_t c = 0; c <= crossings && !ray.stopped; ++c)
    {
      double w1 = wb;
      if (c < crossings)
      {
        w1 = std::max(w0, Crossing(s, w0, wb, events[c].level, up));
      }
      const double delta = w1 - w0;
      if (delta > 0.0)
      {
        const TransferFunction::Piece& P = tf.GetPiece(std::min(index, tf.NumberOfPieces() - 1));
        PieceIntegrand f(P, associated);
        f.finite = std::isfinite(P.low) && std::isfinite(P.high) && P.high > P.low;
        f.lp = length * delta;
        // s about w0, scaled to y = (w - w0) / delta
        const double d0 = s.At(w0);
        const double d1 = s.c[1] + w0 * (2.0 * s.c[2] + 3.0 * s.c[3] * w0);
        const double d2 = s.c[2] + 3.0 * s.c[3] * w0;
        const double d3 = s.c[3];
        f.e[0] = d0 - (f.finite ? P.low : 0.0);
        f.e[1] = d1 * delta;
        f.e[2] = d2 * delta * delta;
        f.e[3] = d3 * delta * delta * delta;
        if (f.finite)
        {
          f.width = P.high - P.low;
          f.slope = (P.extinctionHigh - P.extinctionLow) / f.width;
        }
        const bool flat = !f.finite ||
          (P.extinctionLow == P.extinctionHigh && P.colorLow == P.colorHigh) ||
          (f.e[1] == 0.0 && f.e[2] == 0.0 && f.e[3] == 0.0);
        const bool dark =
          o.isosurfacesOnly || (!associated && P.extinctionLow == 0.0 && P.extinctionHigh == 0.0);
        if (!dark)
        {
          ray.stats.pieces += 1;
          IntegratePiece(ray, f, flat);
        }
      }
      w0 = w1;
      if (c < crossings && !ray.stopped)
      {
        if (events[c].iso < 0)
        {
          index = up ? index + 1 : (index > 0 ? index - 1 : 0);
        }
        else
        {
          CompositeIsosurface(ray, isos[std::size_t(events[c].iso)], up, cell, w1);
        }
      }
    }
  }
}

} // namespace

Status ValidateImageReferenceOptions(const ImageReferenceOptions& o)
{
  if (!(o.relativeTolerance > 0.0 && o.relativeTolerance <= 1e-3) ||
    !(o.absoluteTolerance >= 0.0 && o.absoluteTolerance <= 1e-3))
  {
    return Status::Error("the tolerances must be in (0, 1e-3] (relative) and [0, 1e-3] (absolute)");
  }
  if (!(o.panelDepth > 0.0 && o.panelDepth <= 4.0))
  {
    return Status::Error("the panel depth must be in (0, 4]");
  }
  if (!(o.truncationDepth >= 20.0 && o.truncationDepth <= 700.0))
  {
    return Status::Error("the truncation depth must be in [20, 700]");
  }
  if (o.maxBisections < 0 || o.maxBisections > 60)
  {
    return Status::Error("maxBisections must be in [0, 60]");
  }
  if (std::isnan(o.tMin) || std::isnan(o.tMax) || !std::isfinite(o.pixelOffset[0]) ||
    !std::isfinite(o.pixelOffset[1]))
  {
    return Status::Error("tMin, tMax and the pixel offset must not be NaN");
  }
  for (std::size_t k = 0; k < o.isosurfaces.size(); ++k)
  {
    const Isosurface& iso = o.isosurfaces[k];
    const bool colours =
      std::isfinite(iso.colorIncreasing.x + iso.colorIncreasing.y + iso.colorIncreasing.z +
        iso.colorDecreasing.x + iso.colorDecreasing.y + iso.colorDecreasing.z) &&
      glm::all(glm::greaterThanEqual(iso.colorIncreasing, glm::dvec3(0.0))) &&
      glm::all(glm::greaterThanEqual(iso.colorDecreasing, glm::dvec3(0.0)));
    if (!std::isfinite(iso.value) || !(iso.opacity >= 0.0 && iso.opacity <= 1.0) || !colours)
    {
      return Status::Error("isosurface " + std::to_string(k) +
        ": the value must be finite, the opacity in [0, 1], the colours finite and >= 0");
    }
    if (k > 0 && o.isosurfaces[k - 1].value > iso.value)
    {
      return Status::Error("the isosurfaces must be sorted by value");
    }
  }
  const IsosurfaceLighting& light = o.lighting;
  if (light.enabled)
  {
    bool valid = std::isfinite(light.ambient + light.diffuse + light.specular) &&
      light.ambient >= 0.0 && light.diffuse >= 0.0 && light.specular >= 0.0 &&
      std::isfinite(light.specularPower) && light.specularPower >= 0.0;
    for (const ShadingLight& l : light.lights)
    {
      const double n = glm::length(l.direction);
      valid = valid && std::abs(n - 1.0) <= 1e-6 &&
        std::isfinite(
          l.diffuse.x + l.diffuse.y + l.diffuse.z + l.specular.x + l.specular.y + l.specular.z);
    }
    if (!valid)
    {
      return Status::Error("isosurface lighting: the coefficients must be finite and >= 0, the "
                           "light directions unit vectors, their colours finite");
    }
  }
  if (o.maxPixels < 1 || !(o.maxCellVisits >= 1.0))
  {
    return Status::Error("maxPixels and maxCellVisits must be at least 1");
  }
  return Status::Ok();
}

double ImageReferenceRenderer::ScalarAt(const glm::dvec3& x) const
{
  if (!this->Validation.HasResult())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const ImageGeometry& g = this->Grid;
  std::int64_t base[3];
  double f[3];
  std::int64_t step[3] = { 1, g.dimensions[0], g.dimensions[0] * g.dimensions[1] };
  for (int a = 0; a < 3; ++a)
  {
    const std::int64_t cells = g.dimensions[a] - 1;
    const double q = std::clamp(
      (x[a] - g.origin[a]) / g.spacing[a], 0.0, double(std::max<std::int64_t>(cells, 0)));
    base[a] =
      std::min<std::int64_t>(std::int64_t(std::floor(q)), std::max<std::int64_t>(cells - 1, 0));
    f[a] = cells > 0 ? q - double(base[a]) : 0.0;
    if (cells == 0)
    {
      step[a] = 0;
    }
  }
  double v[8];
  const std::int64_t p = g.Index(base[0], base[1], base[2]);
  for (int c = 0; c < 8; ++c)
  {
    v[c] =
      this->Fetch(p + ((c & 1) ? step[0] : 0) + ((c & 2) ? step[1] : 0) + ((c & 4) ? step[2] : 0));
  }
  const double f1[3] = { f[0], f[1], f[2] };
  return CellCubic(v, f, f1).At(0.0);
}

SegmentRGBA ImageReferenceRenderer::IntegrateRay(const TransferFunction& tf,
  const glm::dvec3& origin, const glm::dvec3& direction, double tMin, double tMax,
  const ImageReferenceOptions& options, ImageRayStatistics* statistics) const
{
  ImageRayStatistics local;
  ImageRayStatistics& stats = statistics ? *statistics : local;
  SegmentRGBA out;
  const ImageGeometry& g = this->Grid;
  std::int64_t cells[3];
  double q0[3], dq[3];
  double t0 = tMin, t1 = tMax;
  for (int a = 0; a < 3; ++a)
  {
    cells[a] = g.dimensions[a] - 1;
    if (cells[a] < 1)
    {
      return out;
    }
    q0[a] = (origin[a] - g.origin[a]) / g.spacing[a];
    dq[a] = direction[a] / g.spacing[a];
    if (dq[a] == 0.0)
    {
      if (!(q0[a] >= 0.0 && q0[a] <= double(cells[a])))
      {
        return out;
      }
    }
    else
    {
      double ta = -q0[a] / dq[a];
      double tb = (double(cells[a]) - q0[a]) / dq[a];
      if (ta > tb)
      {
        std::swap(ta, tb);
      }
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
  }
  if (!(t1 > t0) || !std::isfinite(t0) || !std::isfinite(t1))
  {
    return out;
  }
  const double speed = glm::length(direction);
  // next face crossing per axis: face index m (position q = m), its t, the step direction
  std::int64_t face[3];
  double next[3];
  int sign[3];
  auto faceT = [&](int a) {
    return face[a] >= 0 && face[a] <= cells[a] ? (double(face[a]) - q0[a]) / dq[a]
                                               : std::numeric_limits<double>::infinity();
  };
  for (int a = 0; a < 3; ++a)
  {
    if (dq[a] == 0.0)
    {
      sign[a] = 0;
      face[a] = -1;
      next[a] = std::numeric_limits<double>::infinity();
      continue;
    }
    const double q = q0[a] + t0 * dq[a];
    sign[a] = dq[a] > 0.0 ? 1 : -1;
    face[a] = sign[a] > 0 ? std::int64_t(std::floor(q)) + 1 : std::int64_t(std::ceil(q)) - 1;
    next[a] = faceT(a);
    while (next[a] <= t0)
    {
      face[a] += sign[a];
      next[a] = faceT(a);
    }
  }
  RayState ray{ tf, options, stats };
  const std::int64_t bound = 4 * (cells[0] + cells[1] + cells[2]) + 16;
  double t = t0;
  for (std::int64_t step = 0; step < bound && !ray.stopped; ++step)
  {
    const double tEnd = std::min(t1, std::min(next[0], std::min(next[1], next[2])));
    if (tEnd > t)
    {
      const double mid = 0.5 * (t + tEnd);
      std::int64_t idx[3];
      double fIn[3], fOut[3];
      for (int a = 0; a < 3; ++a)
      {
        idx[a] =
          std::clamp<std::int64_t>(std::int64_t(std::floor(q0[a] + mid * dq[a])), 0, cells[a] - 1);
        fIn[a] = std::clamp(q0[a] + t * dq[a] - double(idx[a]), 0.0, 1.0);
        fOut[a] = std::clamp(q0[a] + tEnd * dq[a] - double(idx[a]), 0.0, 1.0);
      }
      const std::int64_t p = g.Index(idx[0], idx[1], idx[2]);
      const std::int64_t sx = 1, sy = g.dimensions[0], sz = g.dimensions[0] * g.dimensions[1];
      double v[8];
      bool finite = true;
      for (int c = 0; c < 8; ++c)
      {
        v[c] = this->Fetch(p + ((c & 1) ? sx : 0) + ((c & 2) ? sy : 0) + ((c & 4) ? sz : 0));
        finite = finite && std::isfinite(v[c]);
      }
      stats.cellSegments += 1;
      if (!finite)
      {
        stats.nanSegments += 1;
      }
      else
      {
        CellFrame frame;
        frame.v = v;
        frame.f0 = fIn;
        frame.f1 = fOut;
        frame.spacing = glm::dvec3(g.spacing[0], g.spacing[1], g.spacing[2]);
        frame.toEye = -direction / speed;
        IntegrateCell(ray, CellCubic(v, fIn, fOut), (tEnd - t) * speed, frame);
        if (ray.opaque)
        {
          break;
        }
        if (!ray.stopped && ray.depth > options.truncationDepth)
        {
          ray.stopped = true;
          ray.truncatedAt = ray.depth;
        }
        if (ray.stopped && !ray.opaque)
        {
          // what lies behind: at most max colour e^-depth (associated: max emission * length)
          const double behind = std::exp(-ray.truncatedAt);
          const double bound = tf.GetColorKind() == ColorKind::Associated
            ? MaxChannel(tf.MaximumEmission()) * (t1 - t) * speed
            : MaxChannel(tf.MaximumColor());
          stats.residual += behind * std::max(1.0, bound);
          stats.truncated += 1;
          ray.depth = std::max(ray.depth, ray.truncatedAt);
        }
      }
    }
    if (tEnd >= t1)
    {
      break;
    }
    for (int a = 0; a < 3; ++a)
    {
      if (next[a] <= tEnd)
      {
        face[a] += sign[a];
        next[a] = faceT(a);
      }
    }
    t = tEnd;
  }
  out.color = ray.color;
  out.alpha = linear::OneMinusExp(ray.depth);
  return out;
}

Status ImageReferenceRenderer::Render(const Camera& camera, const TransferFunction& tf,
  ImageReferenceImage& image, const ImageReferenceOptions& options, ProgressVisitor* progress) const
{
  image = ImageReferenceImage();
  if (!this->Validation.HasResult())
  {
    return this->Validation;
  }
  if (!tf.IsValid())
  {
    return Status::Error("the transfer function is not valid");
  }
  const Status optionStatus = ValidateImageReferenceOptions(options);
  if (!optionStatus.HasResult())
  {
    return optionStatus;
  }
  const Status cameraStatus = ValidateRenderCamera(camera, options.pixelOffset);
  if (!cameraStatus.HasResult())
  {
    return cameraStatus;
  }
  const double pixels = double(camera.width) * double(camera.height);
  if (pixels > double(options.maxPixels))
  {
    return Status::Error("the image of " + std::to_string(camera.width) + " x " +
      std::to_string(camera.height) + " pixels is larger than the reference renderer accepts (" +
      std::to_string(options.maxPixels) + " pixels)");
  }
  const ImageGeometry& g = this->Grid;
  double crossed = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    crossed += double(std::max<std::int64_t>(g.dimensions[a] - 1, 0));
  }
  if (pixels * crossed > options.maxCellVisits)
  {
    return Status::Error("rendering " + std::to_string(camera.width) + " x " +
      std::to_string(camera.height) + " pixels through " + std::to_string(g.dimensions[0]) + "x" +
      std::to_string(g.dimensions[1]) + "x" + std::to_string(g.dimensions[2]) +
      " points could visit more cells than the bound of " + std::to_string(options.maxCellVisits));
  }
  const int width = camera.width;
  const int height = camera.height;
  image.width = width;
  image.height = height;
  image.rgba.assign(std::size_t(width) * std::size_t(height) * 4, 0.0f);
  image.residual.assign(std::size_t(width) * std::size_t(height), 0.0f);
  if (g.dimensions[0] < 2 || g.dimensions[1] < 2 || g.dimensions[2] < 2)
  {
    image.statistics.rays = std::int64_t(width) * height;
    return Status::Warn("the grid (" + std::to_string(g.dimensions[0]) + "x" +
      std::to_string(g.dimensions[1]) + "x" + std::to_string(g.dimensions[2]) +
      " points) has no voxel cell: it is not a volume, the image is transparent");
  }

  const int threads = int(std::min<unsigned>(NumberOfThreads(), unsigned(height)));
  std::vector<ImageRenderStatistics> locals(std::size_t(std::max(threads, 1)));
  const bool completed =
    ParallelDynamic(height, threads, progress, [&](std::int64_t row, std::int64_t slot) {
      const int j = int(row);
      ImageRenderStatistics& local = locals[std::size_t(slot)];
      for (int i = 0; i < width; ++i)
      {
        glm::dvec3 origin, direction;
        PixelRay(camera, i + options.pixelOffset[0], j + options.pixelOffset[1], origin, direction);
        ImageRayStatistics ray;
        const SegmentRGBA c =
          this->IntegrateRay(tf, origin, direction, options.tMin, options.tMax, options, &ray);
        const std::size_t pixel = std::size_t(i) + std::size_t(width) * j;
        float* px = image.rgba.data() + 4 * pixel;
        px[0] = float(c.color.r);
        px[1] = float(c.color.g);
        px[2] = float(c.color.b);
        px[3] = float(c.alpha);
        image.residual[pixel] = float(ray.residual);
        local.rays += 1;
        local.hitRays += ray.cellSegments > 0 ? 1 : 0;
        local.maxResidual = std::max(local.maxResidual, ray.residual);
        local.sum.Add(ray);
      }
    });
  if (!completed)
  {
    image = ImageReferenceImage();
    return Status::Aborted();
  }
  ImageRenderStatistics total;
  for (const ImageRenderStatistics& local : locals)
  {
    total.rays += local.rays;
    total.hitRays += local.hitRays;
    total.maxResidual = std::max(total.maxResidual, local.maxResidual);
    total.sum.Add(local.sum);
  }
  image.statistics = total;
  Status status;
  if (total.sum.nanSegments > 0)
  {
    status.AddWarning(std::to_string(total.sum.nanSegments) +
      " ray parts crossed voxel cells with a NaN or infinite corner value; those cells are "
      "transparent");
  }
  if (total.sum.unconverged > 0)
  {
    status.AddWarning(std::to_string(total.sum.unconverged) +
      " integration panels did not reach the tolerance at the bisection limit (their error "
      "estimate is in the residual)");
  }
  return status;
}

} // namespace gum
