// SPDX-License-Identifier: BSD-3-Clause
// Transfer-function helpers shared by the transfer-function, segment-integrator and
// pre-integration-table tests.
#ifndef gum_TransferFunctionTestSupport_h
#define gum_TransferFunctionTestSupport_h

#include "gum/TransferFunction.h"

#include <gtest/gtest.h>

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
} // namespace test
} // namespace gum

#endif
