// SPDX-License-Identifier: BSD-3-Clause
#include "gumTransferFunctionAdapter.h"

#include <vtkColorTransferFunction.h>
#include <vtkPiecewiseFunction.h>
#include <vtkSmartPointer.h>
#include <vtkVolumeProperty.h>

#include <glm/common.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

namespace
{
using Value = std::array<double, 3>;
using Curve = std::function<Value(double)>;
/// The curve between node i - 1 and node i (VTK's functions search all nodes per evaluation:
/// evaluating a copy of just the two nodes keeps the conversion linear in the node count).
using IntervalCurve = std::function<Curve(std::size_t i)>;

struct Sample
{
  double scalar;
  Value value;
};

bool FiniteValue(const Value& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

/**
 * Appends samples in (a, b] so that the chords between them follow `curve` to `tolerance`
 * (checked at the quarter points of every chord), b last.
 */
void Refine(const Curve& curve, int channels, double a, double b, const Value& fa, const Value& fb,
  double tolerance, int depth, std::vector<Sample>& out)
{
  bool straight = true;
  if (depth > 0)
  {
    for (double t : { 0.25, 0.5, 0.75 })
    {
      const Value v = curve(a + t * (b - a));
      for (int c = 0; c < channels && straight; ++c)
      {
        straight = std::abs(v[c] - ((1.0 - t) * fa[c] + t * fb[c])) <= tolerance;
      }
      if (!straight)
      {
        break;
      }
    }
  }
  if (straight)
  {
    out.push_back({ b, fb });
    return;
  }
  const double m = 0.5 * (a + b);
  const Value fm = curve(m);
  Refine(curve, channels, a, m, fa, fm, tolerance, depth - 1, out);
  Refine(curve, channels, m, b, fm, fb, tolerance, depth - 1, out);
}

/**
 * Samples a VTK function given by its node scalars and node values (`nodes`) and its curve:
 * nodes as they are (equal scalars: a step), the intervals between them refined. Clamping off:
 * zero-width steps to `zero` at both ends.
 */
std::vector<Sample> SampleFunction(const std::vector<Sample>& nodes,
  const IntervalCurve& intervalCurve, int channels, bool clamping, const Value& zero,
  double tolerance, int depth)
{
  std::vector<Sample> out;
  if (!clamping)
  {
    out.push_back({ nodes.front().scalar, zero });
  }
  out.push_back(nodes.front());
  for (std::size_t i = 1; i < nodes.size(); ++i)
  {
    const Sample& a = nodes[i - 1];
    const Sample& b = nodes[i];
    if (b.scalar == a.scalar)
    {
      out.push_back(b);
      continue;
    }
    Refine(intervalCurve(i), channels, a.scalar, b.scalar, a.value, b.value, tolerance, depth, out);
  }
  if (!clamping)
  {
    out.push_back({ nodes.back().scalar, zero });
  }
  return out;
}
void AddNote(std::string& notes, const std::string& m)
{
  notes += notes.empty() ? m : "; " + m;
}

/// The checks of the options that do not need the property; false with `error` set.
bool CheckOptions(const gumTransferFunctionAdapter::Options& options, std::string& error)
{
  if (options.component < 0 || options.component > 3)
  {
    error = "the component must be in [0, 3]";
    return false;
  }
  if (!(options.maximumOpacity > 0.0 && options.maximumOpacity < 1.0))
  {
    error = "maximumOpacity must be in (0, 1)";
    return false;
  }
  if (!(options.tolerance > 0.0) || options.maximumDepth < 0 || options.maximumDepth > 16)
  {
    error = "tolerance must be > 0 and maximumDepth in [0, 16]";
    return false;
  }
  return true;
}

/// Notes on the parts of the property that the conversion does not use.
void NoteIgnoredProperties(vtkVolumeProperty* property, int component, std::string& notes)
{
  if (!property->GetIndependentComponents())
  {
    AddNote(notes,
      "dependent components are not supported: component " + std::to_string(component) +
        " is used as an independent scalar");
  }
  if (property->GetShade(component))
  {
    AddNote(notes,
      "shading of the volume is ignored (Shade lights only the isosurfaces of the image-data "
      "mapper)");
  }
  if (!property->GetDisableGradientOpacity(component) && property->HasGradientOpacity(component))
  {
    AddNote(notes, "gradient opacity is ignored");
  }
}

/**
 * The extinction samples of the scalar opacity of `component` (opacity over the unit distance
 * `unit`, mapped as `options.mapping` says); its nodes (or one sample at range[0]) in
 * `opacityNodes`.
 */
std::vector<Sample> SampleExtinction(vtkVolumeProperty* property, int component,
  const double range[2], double unit, const gumTransferFunctionAdapter::Options& options,
  std::vector<Sample>& opacityNodes)
{
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(component);
  const bool transmittance =
    options.mapping == gumTransferFunctionAdapter::OpacityMapping::Transmittance;
  const double maximumOpacity = options.maximumOpacity;
  const auto toTau = [&](double o) {
    if (!std::isfinite(o))
    {
      return o;
    }
    o = std::max(o, 0.0);
    return transmittance ? -std::log1p(-std::min(o, maximumOpacity)) / unit : o / unit;
  };
  const int opacitySize = opacity ? opacity->GetSize() : 0;
  for (int i = 0; i < opacitySize; ++i)
  {
    double node[4];
    opacity->GetNodeValue(i, node);
    opacityNodes.push_back({ node[0], { toTau(node[1]), 0.0, 0.0 } });
  }
  if (opacityNodes.empty())
  {
    opacityNodes.push_back(
      { range[0], { toTau(opacity ? opacity->GetValue(range[0]) : 0.0), 0.0, 0.0 } });
  }
  const IntervalCurve opacityCurve = [&](std::size_t i) -> Curve {
    vtkSmartPointer<vtkPiecewiseFunction> local = vtkSmartPointer<vtkPiecewiseFunction>::New();
    local->SetUseLogScale(opacity->GetUseLogScale());
    local->AllowDuplicateScalarsOn();
    for (int k : { int(i) - 1, int(i) })
    {
      double node[4];
      opacity->GetNodeValue(k, node);
      local->AddPoint(node[0], node[1], node[2], node[3]);
    }
    return [local, toTau](double s) -> Value { return { toTau(local->GetValue(s)), 0.0, 0.0 }; };
  };
  // the tolerance is in opacity over one unit distance: tau error <= tolerance / u
  return SampleFunction(opacityNodes, opacityCurve, 1, !opacity || opacity->GetClamping(),
    { 0.0, 0.0, 0.0 }, options.tolerance / unit, options.maximumDepth);
}

/**
 * The colour samples of `component` (RGB or gray transfer function); its nodes (or one sample
 * at range[0]) in `colorNodes`.
 */
std::vector<Sample> SampleColor(vtkVolumeProperty* property, int component, const double range[2],
  const gumTransferFunctionAdapter::Options& options, std::vector<Sample>& colorNodes)
{
  Curve colorCurve; // the whole function, where there is no node
  IntervalCurve colorInterval;
  bool clamping = true;
  if (property->GetColorChannels(component) == 3)
  {
    vtkColorTransferFunction* color = property->GetRGBTransferFunction(component);
    clamping = !color || color->GetClamping();
    for (int i = 0; color && i < color->GetSize(); ++i)
    {
      double node[6];
      color->GetNodeValue(i, node);
      colorNodes.push_back({ node[0], { node[1], node[2], node[3] } });
    }
    colorCurve = [color](double s) -> Value {
      Value v{ 0.0, 0.0, 0.0 };
      if (color)
      {
        color->GetColor(s, v.data());
      }
      return v;
    };
    colorInterval = [color](std::size_t i) -> Curve {
      vtkSmartPointer<vtkColorTransferFunction> local =
        vtkSmartPointer<vtkColorTransferFunction>::New();
      local->SetColorSpace(color->GetColorSpace());
      local->SetHSVWrap(color->GetHSVWrap());
      local->SetScale(color->GetScale());
      local->AllowDuplicateScalarsOn();
      for (int k : { int(i) - 1, int(i) })
      {
        double node[6];
        color->GetNodeValue(k, node);
        local->AddRGBPoint(node[0], node[1], node[2], node[3], node[4], node[5]);
      }
      return [local](double s) -> Value {
        Value v{ 0.0, 0.0, 0.0 };
        local->GetColor(s, v.data());
        return v;
      };
    };
  }
  else
  {
    vtkPiecewiseFunction* gray = property->GetGrayTransferFunction(component);
    clamping = !gray || gray->GetClamping();
    for (int i = 0; gray && i < gray->GetSize(); ++i)
    {
      double node[4];
      gray->GetNodeValue(i, node);
      colorNodes.push_back({ node[0], { node[1], node[1], node[1] } });
    }
    colorCurve = [gray](double s) -> Value {
      const double g = gray ? gray->GetValue(s) : 0.0;
      return { g, g, g };
    };
    colorInterval = [gray](std::size_t i) -> Curve {
      vtkSmartPointer<vtkPiecewiseFunction> local = vtkSmartPointer<vtkPiecewiseFunction>::New();
      local->SetUseLogScale(gray->GetUseLogScale());
      local->AllowDuplicateScalarsOn();
      for (int k : { int(i) - 1, int(i) })
      {
        double node[4];
        gray->GetNodeValue(k, node);
        local->AddPoint(node[0], node[1], node[2], node[3]);
      }
      return [local](double s) -> Value {
        const double g = local->GetValue(s);
        return { g, g, g };
      };
    };
  }
  if (colorNodes.empty())
  {
    colorNodes.push_back({ range[0], colorCurve(range[0]) });
  }
  return SampleFunction(colorNodes, colorInterval, 3, clamping, { 0.0, 0.0, 0.0 },
    options.tolerance, options.maximumDepth);
}
} // namespace

bool gumTransferFunctionAdapter::Convert(
  vtkVolumeProperty* property, const double range[2], gum::TransferFunction& tf, std::string& error)
{
  return Convert(property, range, Options(), tf, error, nullptr, nullptr);
}

bool gumTransferFunctionAdapter::Convert(vtkVolumeProperty* property, const double range[2],
  const Options& options, gum::TransferFunction& tf, std::string& error, std::string* warning,
  Report* report)
{
  tf = gum::TransferFunction();
  std::string notes;
  const auto note = [&notes](const std::string& m) { AddNote(notes, m); };
  if (!property)
  {
    error = "no volume property";
    return false;
  }
  if (!range || !std::isfinite(range[0]) || !std::isfinite(range[1]) || range[0] > range[1])
  {
    error = "the scalar range must be finite with range[0] <= range[1]";
    return false;
  }
  if (!CheckOptions(options, error))
  {
    return false;
  }
  const int component = options.component;
  const double unit = property->GetScalarOpacityUnitDistance(component);
  if (!std::isfinite(unit) || !(unit > 0.0))
  {
    error = "the scalar opacity unit distance must be finite and > 0";
    return false;
  }
  NoteIgnoredProperties(property, component, notes);

  // ---- extinction from the scalar opacity ----------------------------------------------------
  std::vector<Sample> opacityNodes;
  const std::vector<Sample> tauSamples =
    SampleExtinction(property, component, range, unit, options, opacityNodes);

  // ---- colour ----------------------------------------------------------------------------------
  std::vector<Sample> colorNodes;
  const std::vector<Sample> colorSamples =
    SampleColor(property, component, range, options, colorNodes);

  // ---- gum nodes -------------------------------------------------------------------------------
  std::vector<gum::ColorNode> gumColors;
  std::vector<gum::ExtinctionNode> gumExtinctions;
  bool negative = false;
  for (const Sample& s : colorSamples)
  {
    if (!std::isfinite(s.scalar) || !FiniteValue(s.value))
    {
      error = "the colour transfer function has NaN or Inf values";
      return false;
    }
    const glm::dvec3 c(s.value[0], s.value[1], s.value[2]);
    negative = negative || c.x < 0.0 || c.y < 0.0 || c.z < 0.0;
    gumColors.push_back({ s.scalar, glm::max(c, glm::dvec3(0.0)) });
  }
  for (const Sample& s : tauSamples)
  {
    if (!std::isfinite(s.scalar) || !std::isfinite(s.value[0]))
    {
      error = "the scalar opacity function has NaN or Inf values";
      return false;
    }
    gumExtinctions.push_back({ s.scalar, s.value[0] });
  }
  if (negative)
  {
    note("negative colours clamped to 0");
  }
  const gum::Status status = tf.Set(gumColors, gumExtinctions, gum::ColorKind::NonAssociated);
  if (!status.IsOk())
  {
    error = status.message;
    return false;
  }
  if (warning)
  {
    *warning = notes;
  }
  if (report)
  {
    report->colorNodes = int(colorNodes.size());
    report->colorPoints = int(gumColors.size());
    report->opacityNodes = int(opacityNodes.size());
    report->extinctionPoints = int(gumExtinctions.size());
  }
  return true;
}
