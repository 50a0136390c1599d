// SPDX-License-Identifier: BSD-3-Clause
// Transfer-function helpers shared by the transfer-function, segment-integrator and
// pre-integration-table tests.
#ifndef gum_TransferFunctionTestSupport_h
#define gum_TransferFunctionTestSupport_h

#include "gum/SegmentIntegrator.h"
#include "gum/TransferFunction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace gum
{
namespace test
{
inline constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double Inf = std::numeric_limits<double>::infinity();

/// A transfer function of these nodes; a test failure where TransferFunction::Set rejects them.
inline TransferFunction Make(const std::vector<ColorNode>& c, const std::vector<ExtinctionNode>& e,
  ColorKind kind = ColorKind::NonAssociated)
{
  TransferFunction tf;
  EXPECT_TRUE(tf.Set(c, e, kind).IsOk());
  return tf;
}

/// Largest absolute error over colour channels and alpha.
inline double AbsoluteError(const SegmentRGBA& v, const SegmentRGBA& exact)
{
  double e = std::abs(v.alpha - exact.alpha);
  for (int c = 0; c < 3; ++c)
  {
    e = std::max(e, std::abs(v.color[c] - exact.color[c]));
  }
  return e;
}

/// A tent of extinction `height` and full width `width` centred at 0.5 on [0, 1], colour
/// blue -> red across [0, 1] (non-associated, like a VTK colour map).
inline TransferFunction Tent(double width, double height)
{
  return Make({ { 0.0, { 0.0, 0.2, 1.0 } }, { 1.0, { 1.0, 0.3, 0.0 } } },
    { { 0.0, 0.0 }, { 0.5 - 0.5 * width, 0.0 }, { 0.5, height }, { 0.5 + 0.5 * width, 0.0 },
      { 1.0, 0.0 } });
}
} // namespace test
} // namespace gum

#endif
