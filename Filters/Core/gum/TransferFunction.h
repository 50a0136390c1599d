// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TransferFunction.h
 * @brief Piecewise-linear colour and extinction on a scalar domain: the classification that every
 * gum integrator and pre-integration table works from (thesis §2.4.1, §2.5.1, Eqs. 2.7-2.9).
 *
 * A transfer function has two node lists, like VTK's colour and opacity functions:
 *  - colour nodes (s_i, rgb_i): the colour, linear between nodes;
 *  - extinction nodes (s_j, tau_j): the extinction coefficient tau in 1 / (unit of length),
 *    linear between nodes.
 * Beyond the first / last node a function keeps its end value (VTK's "clamping").
 *
 * The colour is either
 *  - ColorKind::NonAssociated: the given colour is c(s) and the emitted colour density is
 *    c~(s) = tau(s) c(s) (Eq. 2.9; VTK's convention); or
 *  - ColorKind::Associated: the given colour is the colour density c~(s) itself, in colour per
 *    unit of length (Eq. 2.8); it emits even where tau = 0.
 *
 * Zero-width steps: two nodes of one list may share a scalar; the function jumps there. At the
 * step itself Extinction(s) / Color(s) return the value after the step (right-continuous); an
 * integral never depends on that choice, only a segment with s_f = s_b exactly on the step does.
 * More than two nodes at one scalar: the first and the last define the step, the others are
 * ignored.
 *
 * The union of both node lists (the breakpoints) cuts the scalar axis into pieces on which colour
 * and extinction are both linear; integrators split segments there.
 *
 * Validation (Set): at least one node per list; every value finite; scalars non-decreasing and
 * |s| <= 1e300; colours and extinctions >= 0 and <= 1e100. Anything else is an Error and leaves
 * the function invalid (IsValid() false, every evaluation 0).
 *
 * @sa gum::IntegrateSegment (exact integration), gum::BuildPreIntegrationTable (tables)
 */
#ifndef gum_TransferFunction_h
#define gum_TransferFunction_h

#include "gum/Status.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <vector>

namespace gum
{

/// How the colour nodes of a TransferFunction are meant (Eq. 2.8 vs Eq. 2.9).
enum class ColorKind
{
  NonAssociated, ///< colour c(s); emission c~ = tau c (VTK's convention)
  Associated     ///< colour density c~(s) per unit length, given directly
};

/// One colour node: scalar value and RGB colour (>= 0; usually in [0, 1]).
struct ColorNode
{
  double scalar = 0.0;
  glm::dvec3 color{ 0.0 };
};

/// One extinction node: scalar value and extinction tau >= 0 per unit length.
struct ExtinctionNode
{
  double scalar = 0.0;
  double extinction = 0.0;
};

class TransferFunction
{
public:
  /**
   * One interval between consecutive breakpoints, on which colour and extinction are linear:
   * value(s) = valueLow + (s - low) / (high - low) * (valueHigh - valueLow). The first piece is
   * (-inf, first breakpoint) and the last (last breakpoint, +inf); both are constant.
   */
  struct Piece
  {
    double low = 0.0;
    double high = 0.0;
    glm::dvec3 colorLow{ 0.0 };
    glm::dvec3 colorHigh{ 0.0 };
    double extinctionLow = 0.0;
    double extinctionHigh = 0.0;
  };

  TransferFunction() = default;

  /**
   * Sets both node lists (see the file comment for the rules) and prepares the pieces.
   * @return Error (and an invalid function) for empty lists, NaN/Inf, unsorted scalars,
   * negative or too large values.
   */
  Status Set(const std::vector<ColorNode>& colorNodes,
    const std::vector<ExtinctionNode>& extinctionNodes, ColorKind kind);

  /// True after a successful Set.
  bool IsValid() const { return this->Valid; }
  ColorKind GetColorKind() const { return this->Kind; }
  const std::vector<ColorNode>& GetColorNodes() const { return this->ColorNodes; }
  const std::vector<ExtinctionNode>& GetExtinctionNodes() const { return this->ExtinctionNodes; }

  /// Sorted, distinct scalars of all nodes.
  const std::vector<double>& Breakpoints() const { return this->BreakpointList; }
  /// Breakpoints().size() + 1 (0 when invalid).
  std::size_t NumberOfPieces() const { return this->Pieces.size(); }
  const Piece& GetPiece(std::size_t index) const { return this->Pieces[index]; }
  /// The piece whose half-open interval [low, high) contains s (right-continuous).
  std::size_t PieceIndex(double s) const;
  /// The piece whose interval (low, high] contains s (left-continuous: for rays running down).
  std::size_t PieceIndexFromAbove(double s) const;

  /// Extinction tau(s) per unit length.
  double Extinction(double s) const;
  /// The colour as given: c(s) (non-associated) or c~(s) (associated).
  glm::dvec3 Color(double s) const;
  /// The emitted colour density c~(s): c(s) tau(s) (non-associated) or c~(s) (associated).
  glm::dvec3 Emission(double s) const;

  /**
   * Integral functions of Eqs. 2.10-2.12, measured from the first breakpoint:
   * T(s) = int tau, K(s) = int c~ (associated: K; non-associated: K^tau = int tau c).
   * Exact (piecewise quadratic / cubic), negative below the first breakpoint.
   */
  double ExtinctionIntegral(double s) const;
  glm::dvec3 EmissionIntegral(double s) const;

  /**
   * Mean of tau (resp. c~) over the scalar interval between a and b, in either order, summed
   * piece by piece (no cancellation for |a - b| -> 0); for a == b the value at a.
   */
  double AverageExtinction(double a, double b) const;
  glm::dvec3 AverageEmission(double a, double b) const;

  /// Largest extinction of any node.
  double MaximumExtinction() const { return this->MaxExtinction; }
  /// Largest colour of any node, per channel (the colour as given).
  glm::dvec3 MaximumColor() const { return this->MaxColor; }
  /// Largest emitted colour density c~ anywhere, per channel (bound used by error estimates).
  glm::dvec3 MaximumEmission() const { return this->MaxEmission; }

  /// The colour as given on piece p at s (clamped into the piece; constant on the end pieces).
  static glm::dvec3 PieceColor(const Piece& p, double s);
  /// The extinction on piece p at s (clamped into the piece; constant on the end pieces).
  static double PieceExtinction(const Piece& p, double s);

private:
  /// int over [x0, x1] (inside piece p) of tau resp. c~, exact.
  double PieceExtinctionIntegral(const Piece& p, double x0, double x1) const;
  glm::dvec3 PieceEmissionIntegral(const Piece& p, double x0, double x1) const;

  bool Valid = false;
  ColorKind Kind = ColorKind::NonAssociated;
  std::vector<ColorNode> ColorNodes;
  std::vector<ExtinctionNode> ExtinctionNodes;
  std::vector<double> BreakpointList;
  std::vector<Piece> Pieces;
  std::vector<double> ExtinctionPrefix;   ///< T at each breakpoint
  std::vector<glm::dvec3> EmissionPrefix; ///< K at each breakpoint
  double MaxExtinction = 0.0;
  glm::dvec3 MaxColor{ 0.0 };
  glm::dvec3 MaxEmission{ 0.0 };
};

/**
 * The scalar interval outside of which two transfer functions are computed identically: every
 * evaluation at a scalar outside [low, high] uses the same nodes and the same arithmetic in both
 * (so pre-integration entries whose segment stays outside it are bit-for-bit equal). It is the
 * hull, over both node lists, of the nodes that differ and their unchanged neighbours.
 * @param[out] differ false when the functions are identical (low, high then undefined);
 * low may be -inf and high +inf. Different colour kinds or an invalid function: the whole axis.
 */
void ChangedScalarRange(
  const TransferFunction& a, const TransferFunction& b, bool& differ, double& low, double& high);

} // namespace gum

#endif
