// SPDX-License-Identifier: BSD-3-Clause
#include "gum/TransferFunction.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace gum
{

namespace
{
constexpr double ScalarLimit = 1e300;
constexpr double ValueLimit = 1e100;
constexpr double Infinity = std::numeric_limits<double>::infinity();

bool Finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Linear interpolation that is exact at both ends (r = 0 gives a, r = 1 gives b).
template <typename T>
T Lerp(const T& a, const T& b, double r)
{
  return (1.0 - r) * a + r * b;
}

/// Value of a node list at x, approaching from below (left limit) or from above (right limit).
template <typename Node, typename Value, typename Get>
Value Limit(const std::vector<Node>& nodes, double x, bool fromAbove, Get get)
{
  const auto less = [](const Node& n, double v) { return n.scalar < v; };
  const auto greater = [](double v, const Node& n) { return v < n.scalar; };
  if (!fromAbove)
  {
    // first node with scalar >= x
    const auto it = std::lower_bound(nodes.begin(), nodes.end(), x, less);
    if (it == nodes.begin())
    {
      return get(nodes.front());
    }
    if (it == nodes.end())
    {
      return get(nodes.back());
    }
    if (it->scalar == x)
    {
      return get(*it);
    }
    const Node& a = *(it - 1);
    const Node& b = *it;
    return Lerp(get(a), get(b), (x - a.scalar) / (b.scalar - a.scalar));
  }
  // first node with scalar > x
  const auto it = std::upper_bound(nodes.begin(), nodes.end(), x, greater);
  if (it == nodes.begin())
  {
    return get(nodes.front());
  }
  if (it == nodes.end())
  {
    return get(nodes.back());
  }
  const Node& a = *(it - 1);
  if (a.scalar == x)
  {
    return get(a);
  }
  const Node& b = *it;
  return Lerp(get(a), get(b), (x - a.scalar) / (b.scalar - a.scalar));
}

glm::dvec3 GetColor(const ColorNode& n)
{
  return n.color;
}
double GetExtinction(const ExtinctionNode& n)
{
  return n.extinction;
}

bool SameNode(const ColorNode& a, const ColorNode& b)
{
  return a.scalar == b.scalar && a.color == b.color;
}
bool SameNode(const ExtinctionNode& a, const ExtinctionNode& b)
{
  return a.scalar == b.scalar && a.extinction == b.extinction;
}

/// Hull of the nodes that differ between two lists, with their unchanged neighbours.
template <typename Node>
void ListChange(
  const std::vector<Node>& a, const std::vector<Node>& b, bool& differ, double& low, double& high)
{
  const std::size_t na = a.size();
  const std::size_t nb = b.size();
  std::size_t prefix = 0;
  while (prefix < na && prefix < nb && SameNode(a[prefix], b[prefix]))
  {
    ++prefix;
  }
  if (prefix == na && prefix == nb)
  {
    differ = false;
    return;
  }
  std::size_t suffix = 0;
  while (suffix < na - prefix && suffix < nb - prefix &&
    SameNode(a[na - 1 - suffix], b[nb - 1 - suffix]))
  {
    ++suffix;
  }
  differ = true;
  low = prefix > 0 ? a[prefix - 1].scalar : -Infinity;
  high = suffix > 0 ? a[na - suffix].scalar : Infinity;
}
} // namespace

Status TransferFunction::Set(const std::vector<ColorNode>& colorNodes,
  const std::vector<ExtinctionNode>& extinctionNodes, ColorKind kind)
{
  *this = TransferFunction();
  if (colorNodes.empty() || extinctionNodes.empty())
  {
    return Status::Error("a transfer function needs at least one colour and one extinction node");
  }
  for (std::size_t i = 0; i < colorNodes.size(); ++i)
  {
    const ColorNode& n = colorNodes[i];
    if (!std::isfinite(n.scalar) || !Finite(n.color))
    {
      return Status::Error("colour node " + std::to_string(i) + " is not finite (NaN or Inf)");
    }
    if (std::abs(n.scalar) > ScalarLimit)
    {
      return Status::Error("colour node " + std::to_string(i) + ": |scalar| above 1e300");
    }
    if (n.color.x < 0.0 || n.color.y < 0.0 || n.color.z < 0.0)
    {
      return Status::Error("colour node " + std::to_string(i) + " is negative");
    }
    if (n.color.x > ValueLimit || n.color.y > ValueLimit || n.color.z > ValueLimit)
    {
      return Status::Error("colour node " + std::to_string(i) + " is above 1e100");
    }
    if (i > 0 && n.scalar < colorNodes[i - 1].scalar)
    {
      return Status::Error(
        "colour nodes are not sorted by scalar (node " + std::to_string(i) + ")");
    }
  }
  for (std::size_t i = 0; i < extinctionNodes.size(); ++i)
  {
    const ExtinctionNode& n = extinctionNodes[i];
    if (!std::isfinite(n.scalar) || !std::isfinite(n.extinction))
    {
      return Status::Error("extinction node " + std::to_string(i) + " is not finite (NaN or Inf)");
    }
    if (std::abs(n.scalar) > ScalarLimit)
    {
      return Status::Error("extinction node " + std::to_string(i) + ": |scalar| above 1e300");
    }
    if (n.extinction < 0.0)
    {
      return Status::Error("extinction node " + std::to_string(i) + " is negative");
    }
    if (n.extinction > ValueLimit)
    {
      return Status::Error("extinction node " + std::to_string(i) + " is above 1e100");
    }
    if (i > 0 && n.scalar < extinctionNodes[i - 1].scalar)
    {
      return Status::Error(
        "extinction nodes are not sorted by scalar (node " + std::to_string(i) + ")");
    }
  }

  this->Kind = kind;
  this->ColorNodes = colorNodes;
  this->ExtinctionNodes = extinctionNodes;
  for (const ColorNode& n : colorNodes)
  {
    this->BreakpointList.push_back(n.scalar);
    this->MaxColor = glm::max(this->MaxColor, n.color);
  }
  for (const ExtinctionNode& n : extinctionNodes)
  {
    this->BreakpointList.push_back(n.scalar);
    this->MaxExtinction = std::max(this->MaxExtinction, n.extinction);
  }
  std::sort(this->BreakpointList.begin(), this->BreakpointList.end());
  this->BreakpointList.erase(std::unique(this->BreakpointList.begin(), this->BreakpointList.end()),
    this->BreakpointList.end());
  this->MaxEmission =
    kind == ColorKind::Associated ? this->MaxColor : this->MaxColor * this->MaxExtinction;

  const std::vector<double>& bp = this->BreakpointList;
  const std::size_t m = bp.size();
  const auto colorAt = [this](double x, bool fromAbove) {
    return Limit<ColorNode, glm::dvec3>(this->ColorNodes, x, fromAbove, GetColor);
  };
  const auto extinctionAt = [this](double x, bool fromAbove) {
    return Limit<ExtinctionNode, double>(this->ExtinctionNodes, x, fromAbove, GetExtinction);
  };
  this->Pieces.resize(m + 1);
  {
    Piece& first = this->Pieces.front();
    first.low = -Infinity;
    first.high = bp.front();
    first.colorLow = first.colorHigh = colorAt(bp.front(), false);
    first.extinctionLow = first.extinctionHigh = extinctionAt(bp.front(), false);
  }
  for (std::size_t k = 1; k < m; ++k)
  {
    Piece& p = this->Pieces[k];
    p.low = bp[k - 1];
    p.high = bp[k];
    p.colorLow = colorAt(p.low, true);
    p.colorHigh = colorAt(p.high, false);
    p.extinctionLow = extinctionAt(p.low, true);
    p.extinctionHigh = extinctionAt(p.high, false);
  }
  {
    Piece& last = this->Pieces.back();
    last.low = bp.back();
    last.high = Infinity;
    last.colorLow = last.colorHigh = colorAt(bp.back(), true);
    last.extinctionLow = last.extinctionHigh = extinctionAt(bp.back(), true);
  }
  this->Valid = true;

  this->ExtinctionPrefix.assign(m, 0.0);
  this->EmissionPrefix.assign(m, glm::dvec3(0.0));
  for (std::size_t k = 1; k < m; ++k)
  {
    const Piece& p = this->Pieces[k];
    this->ExtinctionPrefix[k] =
      this->ExtinctionPrefix[k - 1] + this->PieceExtinctionIntegral(p, p.low, p.high);
    this->EmissionPrefix[k] =
      this->EmissionPrefix[k - 1] + this->PieceEmissionIntegral(p, p.low, p.high);
  }
  return Status::Ok();
}

std::size_t TransferFunction::PieceIndex(double s) const
{
  return std::size_t(std::upper_bound(this->BreakpointList.begin(), this->BreakpointList.end(), s) -
    this->BreakpointList.begin());
}

std::size_t TransferFunction::PieceIndexFromAbove(double s) const
{
  return std::size_t(std::lower_bound(this->BreakpointList.begin(), this->BreakpointList.end(), s) -
    this->BreakpointList.begin());
}

glm::dvec3 TransferFunction::PieceColor(const Piece& p, double s)
{
  if (!std::isfinite(p.low) || !std::isfinite(p.high))
  {
    return p.colorLow;
  }
  const double r = std::clamp((s - p.low) / (p.high - p.low), 0.0, 1.0);
  return Lerp(p.colorLow, p.colorHigh, r);
}

double TransferFunction::PieceExtinction(const Piece& p, double s)
{
  if (!std::isfinite(p.low) || !std::isfinite(p.high))
  {
    return p.extinctionLow;
  }
  const double r = std::clamp((s - p.low) / (p.high - p.low), 0.0, 1.0);
  return Lerp(p.extinctionLow, p.extinctionHigh, r);
}

double TransferFunction::Extinction(double s) const
{
  if (!this->Valid || std::isnan(s))
  {
    return 0.0;
  }
  return this->PieceExtinction(this->Pieces[this->PieceIndex(s)], s);
}

glm::dvec3 TransferFunction::Color(double s) const
{
  if (!this->Valid || std::isnan(s))
  {
    return glm::dvec3(0.0);
  }
  return this->PieceColor(this->Pieces[this->PieceIndex(s)], s);
}

glm::dvec3 TransferFunction::Emission(double s) const
{
  if (!this->Valid || std::isnan(s))
  {
    return glm::dvec3(0.0);
  }
  const Piece& p = this->Pieces[this->PieceIndex(s)];
  const glm::dvec3 c = this->PieceColor(p, s);
  return this->Kind == ColorKind::Associated ? c : c * this->PieceExtinction(p, s);
}

double TransferFunction::PieceExtinctionIntegral(const Piece& p, double x0, double x1) const
{
  return 0.5 * (x1 - x0) * (this->PieceExtinction(p, x0) + this->PieceExtinction(p, x1));
}

glm::dvec3 TransferFunction::PieceEmissionIntegral(const Piece& p, double x0, double x1) const
{
  const glm::dvec3 c0 = this->PieceColor(p, x0);
  const glm::dvec3 c1 = this->PieceColor(p, x1);
  if (this->Kind == ColorKind::Associated)
  {
    return 0.5 * (x1 - x0) * (c0 + c1);
  }
  // tau * c is quadratic on the piece: Simpson's rule is exact
  const double t0 = this->PieceExtinction(p, x0);
  const double t1 = this->PieceExtinction(p, x1);
  const glm::dvec3 mid = 0.25 * (c0 + c1) * (t0 + t1);
  return ((x1 - x0) / 6.0) * (c0 * t0 + 4.0 * mid + c1 * t1);
}

double TransferFunction::ExtinctionIntegral(double s) const
{
  if (!this->Valid || std::isnan(s))
  {
    return 0.0;
  }
  const std::size_t k = this->PieceIndex(s);
  const Piece& p = this->Pieces[k];
  if (k == 0)
  {
    return (s - p.high) * p.extinctionLow;
  }
  return this->ExtinctionPrefix[k - 1] + this->PieceExtinctionIntegral(p, p.low, s);
}

glm::dvec3 TransferFunction::EmissionIntegral(double s) const
{
  if (!this->Valid || std::isnan(s))
  {
    return glm::dvec3(0.0);
  }
  const std::size_t k = this->PieceIndex(s);
  const Piece& p = this->Pieces[k];
  if (k == 0)
  {
    return -this->PieceEmissionIntegral(p, s, p.high);
  }
  return this->EmissionPrefix[k - 1] + this->PieceEmissionIntegral(p, p.low, s);
}

double TransferFunction::AverageExtinction(double a, double b) const
{
  if (!this->Valid || std::isnan(a) || std::isnan(b))
  {
    return 0.0;
  }
  const double low = std::min(a, b);
  const double high = std::max(a, b);
  if (low == high)
  {
    return this->Extinction(low);
  }
  double sum = 0.0;
  const std::size_t last = this->PieceIndexFromAbove(high);
  for (std::size_t k = this->PieceIndex(low); k <= last; ++k)
  {
    const Piece& p = this->Pieces[k];
    sum += this->PieceExtinctionIntegral(p, std::max(low, p.low), std::min(high, p.high));
  }
  return sum / (high - low);
}

glm::dvec3 TransferFunction::AverageEmission(double a, double b) const
{
  if (!this->Valid || std::isnan(a) || std::isnan(b))
  {
    return glm::dvec3(0.0);
  }
  const double low = std::min(a, b);
  const double high = std::max(a, b);
  if (low == high)
  {
    return this->Emission(low);
  }
  glm::dvec3 sum(0.0);
  const std::size_t last = this->PieceIndexFromAbove(high);
  for (std::size_t k = this->PieceIndex(low); k <= last; ++k)
  {
    const Piece& p = this->Pieces[k];
    sum += this->PieceEmissionIntegral(p, std::max(low, p.low), std::min(high, p.high));
  }
  return sum / (high - low);
}

void ChangedScalarRange(
  const TransferFunction& a, const TransferFunction& b, bool& differ, double& low, double& high)
{
  if (!a.IsValid() || !b.IsValid() || a.GetColorKind() != b.GetColorKind())
  {
    differ = true;
    low = -Infinity;
    high = Infinity;
    return;
  }
  bool colorDiffer = false;
  bool extinctionDiffer = false;
  double colorLow = 0.0, colorHigh = 0.0, extinctionLow = 0.0, extinctionHigh = 0.0;
  ListChange(a.GetColorNodes(), b.GetColorNodes(), colorDiffer, colorLow, colorHigh);
  ListChange(a.GetExtinctionNodes(), b.GetExtinctionNodes(), extinctionDiffer, extinctionLow,
    extinctionHigh);
  differ = colorDiffer || extinctionDiffer;
  if (colorDiffer && extinctionDiffer)
  {
    low = std::min(colorLow, extinctionLow);
    high = std::max(colorHigh, extinctionHigh);
  }
  else if (colorDiffer)
  {
    low = colorLow;
    high = colorHigh;
  }
  else if (extinctionDiffer)
  {
    low = extinctionLow;
    high = extinctionHigh;
  }
}

} // namespace gum
