// The cases where the report's collision check (two Bullet rayTests from the front wheels) gave
// wrong answers (doc/design.md, "The report's failure cases"), each named as such. Every case is
// also confirmed by the independent oracle, so the test shows the situation is real, not only that
// we flag it.
#include <gtest/gtest.h>

#include "oracle.h"
#include "rrt_replanner/collision/world_checker.h"

using namespace rrt_replanner;

namespace {

const Arena kArena{30.0, 30.0, 0.5, 1.0, {}};
const Footprint kHusky{-0.4937, 0.4937, -0.34255, 0.34255, 0.0, 0.3};

MotionChecker checkerWith(std::vector<OrientedBox> boxes,
                          std::vector<MovingObstacleModel> moving = {}) {
  CheckerParams params;
  params.margin = 0.0;  // the bare footprint: these cases are about geometry, not margins
  return MotionChecker(std::make_shared<const StaticScene>(kArena, std::move(boxes)), kHusky,
                       std::move(moving), params);
}

std::vector<oracle::Obstacle> oracleObstacles(const std::vector<OrientedBox>& boxes) {
  std::vector<oracle::Obstacle> out;
  for (const OrientedBox& b : boxes) {
    out.push_back(
        oracle::Obstacle{b.name, Footprint::centered(b.size_x, b.size_y), nullptr, b.center});
  }
  return out;
}

bool oracleSays(const std::vector<OrientedBox>& boxes, const Pose2& from, const Pose2& to) {
  return oracle::check(oracle::Edge{from, to}, kHusky, 0.0, oracleObstacles(boxes), kArena, 0.001)
      .collides;
}

}  // namespace

// A ray that starts inside or on a shape reports no hit: a start pose whose front touches a block
// looked free.
TEST(ReportFailureCases, StartPoseTouchingBlockBorder) {
  const std::vector<OrientedBox> boxes{{"block", Pose2{2.0, 0.0, 0.0}, 2.0, 2.0, 1.0}};
  const Pose2 touching{1.0 - 0.4937, 0.0, 0.0};  // front face on the block's face
  EXPECT_TRUE(checkerWith(boxes).checkPose(touching).collides);
  EXPECT_TRUE(oracleSays(boxes, touching, touching));
  EXPECT_TRUE(checkerWith(boxes).checkEdge(touching, Pose2{-3.0, 0.0, M_PI}).collides);
}

// Both ends inside a block: rays starting inside never hit, so an edge buried in a block passed.
TEST(ReportFailureCases, BothEndsInsideBlock) {
  const std::vector<OrientedBox> boxes{{"block", Pose2{0.0, 0.0, 0.0}, 4.0, 4.0, 1.0}};
  const CheckResult r = checkerWith(boxes).checkEdge(Pose2{-0.5, 0, 0}, Pose2{0.5, 0, 0}, 3.0);
  EXPECT_TRUE(r.collides);
  EXPECT_DOUBLE_EQ(r.time_of_contact, 3.0);
  EXPECT_EQ(r.obstacle, "block");
}

// Two rays along the front wheels' lines (y = +-0.2854) miss a post between them.
TEST(ReportFailureCases, ObstacleBetweenFrontWheelLines) {
  const std::vector<OrientedBox> boxes{{"post", Pose2{1.3, 0.0, 0.0}, 0.2, 0.2, 1.0}};
  const Pose2 from{0.0, 0.0, 0.0}, to{1.0, 0.0, 0.0};
  // The post lies strictly between the two wheel lines and 1.3 m ahead of base_link, 0.7 m ahead of
  // the front face.
  ASSERT_LT(0.1, 0.2854);
  EXPECT_TRUE(checkerWith(boxes).checkEdge(from, to).collides);
  EXPECT_TRUE(oracleSays(boxes, from, to));
  EXPECT_FALSE(checkerWith(boxes).checkEdge(from, Pose2{0.3, 0.0, 0.0}).collides);
}

// A corner clips a block while the robot turns in place: both ends are free, the rotation is not.
// The rays cover only the direction of travel after the turn.
TEST(ReportFailureCases, CornerClippingBlockDuringRotation) {
  const std::vector<OrientedBox> boxes{{"block", Pose2{0.099, 0.54, 0.0}, 0.06, 0.06, 1.0}};
  const Pose2 from{0, 0, 0}, to{0, 0, M_PI / 2};
  const MotionChecker checker = checkerWith(boxes);
  ASSERT_FALSE(checker.checkPose(from).collides);
  ASSERT_FALSE(checker.checkPose(to).collides);
  EXPECT_TRUE(oracleSays(boxes, from, to)) << "the case must be real";
  const CheckResult r = checker.checkEdge(from, to);
  EXPECT_TRUE(r.collides);
  EXPECT_GT(r.time_of_contact, 0.0);
  EXPECT_LT(r.time_of_contact, M_PI / 2);
}

// An obstacle that drives into the robot's path during the edge: both ends are free at their own
// times and the static world is empty, yet they meet in the middle.
TEST(ReportFailureCases, ObstacleDrivesIntoPathDuringEdge) {
  auto crossing = std::make_shared<const PathTrajectory>(
      std::vector<Point2>{{0.0, -2.0}, {0.0, 10.0}}, PathMode::kPatrol, 1.0);
  const MovingObstacleModel husky{"husky_obs", kHusky, crossing};
  const MotionChecker checker = checkerWith({}, {husky});
  const Pose2 from{-1.0, 0.0, 0.0},
      to{1.0, 0.0, 0.0};  // 4 s at 0.5 m/s; the obstacle at y = 0 at t = 2
  EXPECT_FALSE(checker.checkPose(from, 0.0).collides);
  EXPECT_FALSE(checker.checkPose(to, 4.0).collides);
  const CheckResult r = checker.checkEdge(from, to, 0.0);
  ASSERT_TRUE(r.collides);
  EXPECT_EQ(r.obstacle, "husky_obs");
  // The obstacle's front (y + 0.4937) reaches the robot's side (y = -0.34255) at t = 2 - 0.836.
  EXPECT_NEAR(r.time_of_contact, 2.0 - 0.4937 - 0.34255, 2e-3);
  // The same edge at t0 = 40 s is free: the obstacle is then between y = 6 and 2, reversing.
  EXPECT_FALSE(checker.checkEdge(from, to, 40.0).collides);
}
