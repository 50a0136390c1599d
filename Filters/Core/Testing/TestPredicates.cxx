// SPDX-License-Identifier: BSD-3-Clause
#include "gum/Predicates.h"

#include <gtest/gtest.h>

#include <cmath>

using gum::Orient3D;

TEST(Predicates, UnitTetIsPositive)
{
  EXPECT_EQ(Orient3D({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }), 1)
    << "gum's positive orientation must be VTK's: det(p1-p0, p2-p0, p3-p0) > 0";
  EXPECT_EQ(Orient3D({ 0, 0, 0 }, { 0, 1, 0 }, { 1, 0, 0 }, { 0, 0, 1 }), -1)
    << "swapping two vertices flips the sign";
  EXPECT_NEAR(
    gum::SignedVolume({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }), 1.0 / 6.0, 1e-15);
}

TEST(Predicates, ExactOnNearlyCoplanarInput)
{
  // d lies exactly in the plane z = x*1e-17... constructed so naive evaluation rounds wrongly:
  // points on the plane x + y + z = 1 with coordinates that are exact in binary
  const glm::dvec3 a(0.5, 0.25, 0.25), b(0.25, 0.5, 0.25), c(0.25, 0.25, 0.5);
  const glm::dvec3 onPlane(0.125, 0.375, 0.5);
  EXPECT_EQ(Orient3D(a, b, c, onPlane), 0) << "a point on the plane must give exactly 0";
  const glm::dvec3 above(0.125, 0.375, std::nextafter(0.5, 1.0));
  const glm::dvec3 below(0.125, 0.375, std::nextafter(0.5, 0.0));
  EXPECT_EQ(Orient3D(a, b, c, above), -Orient3D(a, b, c, below))
    << "one ulp above and below the plane must give opposite, non-zero signs";
  EXPECT_NE(Orient3D(a, b, c, above), 0);
}

TEST(Predicates, Orient2D)
{
  EXPECT_EQ(gum::Orient2D(0, 0, 1, 0, 0, 1), 1);
  EXPECT_EQ(gum::Orient2D(0, 0, 1, 0, 2, 0), 0);
  EXPECT_EQ(gum::Orient2D(0, 0, 0, 1, 1, 0), -1);
}
