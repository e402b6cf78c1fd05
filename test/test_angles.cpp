#include <gtest/gtest.h>

#include <cmath>

#include "rrt_replanner/world/geometry.h"

using rrt_replanner::shortestRotation;
using rrt_replanner::wrapAngle;

TEST(Angles, WrapIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapAngle(M_PI), -M_PI);
  EXPECT_DOUBLE_EQ(wrapAngle(-M_PI), -M_PI);
  EXPECT_NEAR(wrapAngle(3.0 * M_PI / 2.0), -M_PI / 2.0, 1e-12);
  EXPECT_NEAR(wrapAngle(-7.0 * M_PI / 2.0), M_PI / 2.0, 1e-12);
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = wrapAngle(a);
    EXPECT_GE(w, -M_PI);
    EXPECT_LT(w, M_PI);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-12);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-12);
  }
}

TEST(Angles, ShortestRotationTakesTheShortWayRound) {
  EXPECT_NEAR(shortestRotation(0.1, -0.1), -0.2, 1e-12);
  EXPECT_NEAR(shortestRotation(3.0, -3.0), 2.0 * M_PI - 6.0, 1e-12);
  EXPECT_NEAR(shortestRotation(-3.0, 3.0), 6.0 - 2.0 * M_PI, 1e-12);
}
