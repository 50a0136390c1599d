// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumTransferFunctionAdapter.h
 * @brief Converts a vtkVolumeProperty (colour transfer function, scalar opacity, scalar opacity
 * unit distance of one component) into a gum::TransferFunction (C++ only, not wrapped).
 *
 * Colour: the RGB (or grey) transfer function becomes gum's non-associated colour c(s)
 * (ColorKind::NonAssociated: VTK colours are not premultiplied; the emission is tau c).
 *
 * Opacity -> extinction. VTK's scalar opacity o(s) with unit distance u is read in one of two
 * ways:
 *
 *   tau(s) = o(s) / u                                    (OpacityMapping::LinearAttenuation)
 *
 * o is an attenuation coefficient per unit distance: what VTK's unstructured-grid mappers do
 * (vtkProjectedTetrahedraMapper, measured; vtkUnstructuredGridLinearRayIntegrator,
 * ...PartialPreIntegration, ...PreIntegration, documented): with it gum shows the same volume as
 * ParaView's *Volume* representation of an unstructured grid for the same colour map (measured
 * on a smooth opacity ramp against vtkProjectedTetrahedraMapper,
 * Documentation/algorithms/pre-integration.md: 0.9/255 RMS, against 6.1/255 for the other).
 * It is the default of gum's mappers (their OpacityMapping property), gumReferenceRenderer,
 * gumPreIntegrationTable and this adapter.
 *
 *   tau(s) = -ln(1 - o(s)) / u                           (OpacityMapping::Transmittance)
 *
 * o is the opacity of a slab of thickness u: light crossing it keeps the fraction 1 - o, so over
 * a length l it keeps (1 - o)^(l / u) = exp(-tau l). This is what VTK's ray casters of image
 * data do per sample (opacity correction 1 - (1 - o)^(d / u)). Because o is clamped to at most
 * `maximumOpacity` (default 1 - 1e-6) before the logarithm, o = 1 gives
 * tau = -ln(1e-6) / u = 13.8155 / u.
 *
 * Piecewise linearity: gum's functions are piecewise linear in tau and in RGB. VTK's are
 * piecewise linear in o (and in RGB only for the RGB colour space, midpoint 0.5, sharpness 0).
 * The converter therefore samples every interval between two nodes adaptively (bisection,
 * checking the quarter points against the chord) until the linear pieces differ from VTK's curve
 * by at most `tolerance` (colour units; for tau: `tolerance / u`, i.e. opacity over one unit
 * distance), at most 2^maximumDepth pieces per interval. Linear intervals stay one piece. So
 * tau = -ln(1 - o) / u, HSV / Lab / diverging colour spaces, midpoints and sharpness are all
 * reproduced to the tolerance; sharpness 1 (a step) becomes a ramp of width 2^-maximumDepth of
 * its interval. This is done once per conversion, and the number of points it added is in the
 * Report (not a warning: it is the expected way of reading a non-RGB colour map). The cost is
 * linear in the number of nodes (each interval is evaluated on a copy of its two nodes; VTK's
 * own evaluation searches all nodes each time, which made thousands of nodes quadratic).
 *
 * Clamping: a function with Clamping off is 0 (black, transparent) outside its nodes; the
 * converter adds zero-width steps at its first and last node. Ignored: shading, gradient opacity,
 * dependent components, the colour function's below/above-range and NaN colours.
 */
#ifndef gumTransferFunctionAdapter_h
#define gumTransferFunctionAdapter_h

#include "gumRenderingVolumeModule.h"

#include "gum/TransferFunction.h"

#include <string>

class vtkVolumeProperty;

class GUMRENDERINGVOLUME_EXPORT gumTransferFunctionAdapter
{
public:
  /// The values are those of the classes' OpacityMappings enums (TRANSMITTANCE = 0,
  /// LINEAR_ATTENUATION = 1), so an int property converts with FromInt.
  enum class OpacityMapping
  {
    Transmittance = 0,    ///< tau = -ln(1 - o) / u (VTK's ray casters of image data)
    LinearAttenuation = 1 ///< tau = o / u (VTK's unstructured-grid mappers; default)
  };
  /// 1 (LINEAR_ATTENUATION) -> LinearAttenuation, anything else -> Transmittance.
  static OpacityMapping FromInt(int mapping)
  {
    return mapping == 1 ? OpacityMapping::LinearAttenuation : OpacityMapping::Transmittance;
  }

  /// What a conversion made of the VTK functions.
  struct Report
  {
    int colorNodes = 0;       ///< nodes of VTK's colour (or grey) function
    int colorPoints = 0;      ///< gum colour nodes made from them
    int opacityNodes = 0;     ///< nodes of VTK's scalar opacity function
    int extinctionPoints = 0; ///< gum extinction nodes made from them
    /// points added to follow curved intervals (colour spaces other than RGB, midpoints,
    /// sharpness, the transmittance logarithm, clamping steps)
    int AddedPoints() const
    {
      return (this->colorPoints - this->colorNodes) + (this->extinctionPoints - this->opacityNodes);
    }
  };

  struct Options
  {
    /// Which component of the property; [0, 3], default 0.
    int component = 0;
    OpacityMapping mapping = OpacityMapping::LinearAttenuation;
    /// Transmittance mapping: o is clamped to this before the logarithm; (0, 1), default 1 - 1e-6.
    double maximumOpacity = 1.0 - 1e-6;
    /// Largest deviation of the piecewise-linear result from VTK's curve (see above); > 0,
    /// default 1e-4.
    double tolerance = 1e-4;
    /// Deepest bisection of one interval between nodes; [0, 16], default 14 (at 10, the kinks of
    /// an HSV map were 2.7e-4 off: the depth, not the tolerance, limited them).
    int maximumDepth = 14;
  };

  /**
   * Converts component 0 with the default options.
   * @param range the scalar range the function will be used on (finite, range[0] <= range[1]);
   * a function with no node gets its constant value over it.
   * @return false with a message in `error` for a null property, NaN/Inf range or node values,
   * a unit distance <= 0, or a gum::TransferFunction::Set error.
   */
  static bool Convert(vtkVolumeProperty* property, const double range[2], gum::TransferFunction& tf,
    std::string& error);

  /// The same with options; `warning` (optional) receives what was ignored (shading, gradient
  /// opacity, dependent components, negative colours); `report` (optional) the node counts.
  static bool Convert(vtkVolumeProperty* property, const double range[2], const Options& options,
    gum::TransferFunction& tf, std::string& error, std::string* warning = nullptr,
    Report* report = nullptr);
};

#endif
