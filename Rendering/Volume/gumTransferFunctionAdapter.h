// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumTransferFunctionAdapter.h
 * @brief Converts a vtkVolumeProperty (colour transfer function, scalar opacity, scalar opacity
 * unit distance of one component) into a gum::TransferFunction (C++ only, not wrapped).
 *
 * Colour: the RGB (or grey) transfer function becomes gum's non-associated colour c(s)
 * (ColorKind::NonAssociated: VTK colours are not premultiplied; the emission is tau c).
 *
 * Opacity -> extinction. VTK's scalar opacity o(s) with unit distance u is the opacity of a slab
 * of thickness u: light crossing it keeps the fraction 1 - o, so over a length l it keeps
 * (1 - o)^(l / u) = exp(-tau l) with
 *
 *   tau(s) = -ln(1 - o(s)) / u                           (OpacityMapping::Transmittance)
 *
 * This is what VTK's ray casters do per sample (opacity correction 1 - (1 - o)^(d / u)), and
 * the default. Because o is clamped to at most `maximumOpacity` (default 1 - 1e-6) before the
 * logarithm, o = 1 gives tau = -ln(1e-6) / u = 13.8155 / u: a segment of one unit distance lets
 * 1e-6 of the light through, one of u / 10 still 25 %. VTK's unstructured-grid ray integrators
 * (vtkUnstructuredGridLinearRayIntegrator, ...PartialPreIntegration, ...PreIntegration) read the
 * same property differently, as an attenuation coefficient:
 *
 *   tau(s) = o(s) / u                                    (OpacityMapping::LinearAttenuation)
 *
 * (no clamping needed). Use that mapping to compare with those classes.
 *
 * Piecewise linearity: gum's functions are piecewise linear in tau and in RGB. VTK's are
 * piecewise linear in o (and in RGB only for the RGB colour space, midpoint 0.5, sharpness 0).
 * The converter therefore samples every interval between two nodes adaptively (bisection,
 * checking the quarter points against the chord) until the linear pieces differ from VTK's curve
 * by at most `tolerance` (colour units; for tau: `tolerance / u`, i.e. opacity over one unit
 * distance), at most 2^maximumDepth pieces per interval. Linear intervals stay one piece. So
 * tau = -ln(1 - o) / u, HSV / Lab / diverging colour spaces, midpoints and sharpness are all
 * reproduced to the tolerance; sharpness 1 (a step) becomes a ramp of width 2^-maximumDepth of
 * its interval.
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
  enum class OpacityMapping
  {
    Transmittance,    ///< tau = -ln(1 - o) / u (VTK's ray casters; default)
    LinearAttenuation ///< tau = o / u (VTK's unstructured-grid ray integrators)
  };

  struct Options
  {
    /// Which component of the property; [0, 3], default 0.
    int component = 0;
    OpacityMapping mapping = OpacityMapping::Transmittance;
    /// Transmittance mapping: o is clamped to this before the logarithm; (0, 1), default 1 - 1e-6.
    double maximumOpacity = 1.0 - 1e-6;
    /// Largest deviation of the piecewise-linear result from VTK's curve (see above); > 0,
    /// default 1e-4.
    double tolerance = 1e-4;
    /// Deepest bisection of one interval between nodes; [0, 16], default 10.
    int maximumDepth = 10;
  };

  /**
   * Converts component 0 with the default options.
   * @param range the scalar range the function will be used on (finite, range[0] <= range[1]);
   * a function with no node gets its constant value over it.
   * @return false with a message in `error` for a null property, NaN/Inf range or node values,
   * a unit distance <= 0, or a gum::TransferFunction::Set error.
   */
  static bool Convert(vtkVolumeProperty* property, const double range[2],
    gum::TransferFunction& tf, std::string& error);

  /// The same with options; `warning` (optional) receives what was ignored or approximated.
  static bool Convert(vtkVolumeProperty* property, const double range[2], const Options& options,
    gum::TransferFunction& tf, std::string& error, std::string* warning = nullptr);
};

#endif
