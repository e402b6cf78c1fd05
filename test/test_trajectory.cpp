// Exact pose(t) of moving obstacles: loop, patrol, heading, backwards return, breakpoints.
#include <gtest/gtest.h>

#include <cmath>

#include "rrt_replanner/world/path_trajectory.h"

using namespace rrt_replanner;

TEST(PathTrajectory, LoopClosesThePolyline) {
  // The report's husky_obs_1: up 12 m, down 24 m, up 12 m back to the start, at 0.8 m/s.
  const PathTrajectory t({{0, 0}, {0, 12}, {0, -12}}, PathMode::kLoop, 0.8);
  EXPECT_NEAR(t.period(), 48.0 / 0.8, 1e-12);
  EXPECT_NEAR(t.pose(5.0).y, 4.0, 1e-12);
  EXPECT_NEAR(t.pose(5.0).yaw, M_PI / 2, 1e-12);
  EXPECT_NEAR(t.pose(20.0).y, 12.0 - 0.8 * 5.0, 1e-12);  // on the way down
  EXPECT_NEAR(t.pose(20.0).yaw, -M_PI / 2, 1e-12);
  EXPECT_NEAR(t.pose(50.0).y, -12.0 + 0.8 * 5.0, 1e-12);  // closing leg, up again
  EXPECT_NEAR(t.pose(t.period() + 5.0).y, 4.0, 1e-9);     // periodic
  EXPECT_NEAR(t.pose(-5.0).y, -4.0, 1e-9);                // and before the start
}

TEST(PathTrajectory, RepeatedFirstPointClosesLoopOnce) {
  const PathTrajectory t({{0, 0}, {4, 0}, {4, 3}, {0, 0}}, PathMode::kLoop, 1.0);
  EXPECT_NEAR(t.period(), 12.0, 1e-12);
}

TEST(PathTrajectory, PatrolDrivesBackwardsKeepingHeading) {
  // The report's husky_obs_2: (12, 0) to (-7, 0) and back at 0.5 m/s.
  const PathTrajectory t({{12, 0}, {-7, 0}}, PathMode::kPatrol, 0.5);
  EXPECT_NEAR(t.period(), 76.0, 1e-12);
  const Pose2 going = t.pose(10.0);
  EXPECT_NEAR(going.x, 7.0, 1e-12);
  EXPECT_NEAR(std::abs(going.yaw), M_PI, 1e-12);
  const Pose2 back = t.pose(38.0 + 10.0);
  EXPECT_NEAR(back.x, -2.0, 1e-12);
  EXPECT_NEAR(std::abs(back.yaw), M_PI, 1e-12) << "reverses instead of turning round";
}

TEST(PathTrajectory, PositionIsContinuousAndSpeedConstant) {
  const PathTrajectory t({{0, 0}, {3, 4}, {3, -1}}, PathMode::kPatrol, 0.7);
  for (double s = 0.0; s < 3 * t.period(); s += 0.01) {
    const Pose2 a = t.pose(s), b = t.pose(s + 0.01);
    EXPECT_LE(std::hypot(b.x - a.x, b.y - a.y), 0.7 * 0.01 + 1e-9) << s;
  }
}

TEST(PathTrajectory, BreakpointsAtEveryCorner) {
  const PathTrajectory t({{0, 0}, {2, 0}, {2, 2}}, PathMode::kPatrol, 1.0);
  // Corners at 2, 4 (reversal), 6, 8 (reversal, start of next cycle), 10, ...
  std::vector<double> cuts;
  t.breakpoints(0.0, 11.0, cuts);
  const std::vector<double> expected{2.0, 4.0, 6.0, 8.0, 10.0};
  ASSERT_EQ(cuts.size(), expected.size());
  for (size_t i = 0; i < cuts.size(); ++i) EXPECT_NEAR(cuts[i], expected[i], 1e-12);
  cuts.clear();
  t.breakpoints(2.0, 4.0, cuts);  // strictly inside
  EXPECT_TRUE(cuts.empty());
  // Between breakpoints the motion is linear: the checker relies on it.
  const Pose2 a = t.pose(2.2), b = t.pose(3.8), m = t.pose(3.0);
  EXPECT_NEAR(m.x, 0.5 * (a.x + b.x), 1e-12);
  EXPECT_NEAR(m.y, 0.5 * (a.y + b.y), 1e-12);
  EXPECT_EQ(a.yaw, b.yaw);
}

TEST(PathTrajectory, RejectsBadInput) {
  EXPECT_THROW(PathTrajectory({{0, 0}}, PathMode::kLoop, 1.0), std::invalid_argument);
  EXPECT_THROW(PathTrajectory({{0, 0}, {0, 0}}, PathMode::kPatrol, 1.0), std::invalid_argument);
  EXPECT_THROW(PathTrajectory({{0, 0}, {1, 0}}, PathMode::kLoop, 0.0), std::invalid_argument);
  EXPECT_THROW(PathTrajectory({{0, 0}, {1, NAN}}, PathMode::kLoop, 1.0), std::invalid_argument);
}
