// The shortcuts a planner takes through the motion checker: the inscribed disk that answers for
// every yaw or along an edge, and edges from one pose that share what their turns met. They may
// only ever say "collides" where the full check says so too.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rrt_replanner/collision/edges_from_pose.h"
#include "rrt_replanner/world/constant_velocity_trajectory.h"

using namespace rrt_replanner;

namespace {

// A 10 x 10 arena with one 2 x 2 block at the origin and, optionally, a Husky-sized obstacle
// driving east along y = -2 at 1 m/s; robot 1.0 x 0.6 with a 0.1 m margin.
MotionChecker makeChecker(const bool with_traffic) {
  CheckerParams params;
  params.margin = 0.1;
  auto scene = std::make_shared<const StaticScene>(
      Arena{10.0, 10.0, 0.5, 1.0, {}},
      std::vector<OrientedBox>{OrientedBox{"block", Pose2{0, 0, 0}, 2.0, 2.0, 1.0}});
  std::vector<MovingObstacleModel> moving;
  if (with_traffic) {
    moving.push_back(MovingObstacleModel{
        "husky", Footprint::centered(1.0, 0.7),
        std::make_shared<const ConstantVelocityTrajectory>(Point2{-4, -2}, Point2{1, 0}, 0.0)});
  }
  return MotionChecker(scene, Footprint::centered(1.0, 0.6), std::move(moving), params);
}

}  // namespace

TEST(InscribedDisk, RadiusIsTheNearestSide) {
  EXPECT_DOUBLE_EQ((Box2{-0.6, 0.4, -0.3, 0.35}).inscribedRadius(), 0.3);
  EXPECT_DOUBLE_EQ((Box2{0.1, 0.4, -0.3, 0.3}).inscribedRadius(), 0.0);
}

TEST(InscribedDisk, CollidesAtEveryYawOnlyWhenEveryYawCollides) {
  for (const bool traffic : {false, true}) {
    const MotionChecker checker = makeChecker(traffic);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> coordinate(-5.5, 5.5), time(0.0, 8.0);
    int said = 0, every = 0;
    for (int i = 0; i < 4000; ++i) {
      const Point2 p{coordinate(rng), coordinate(rng)};
      const double t = time(rng);
      bool all = true;
      for (int k = 0; k < 32 && all; ++k) {
        all = checker.checkPose(Pose2{p.x, p.y, k * M_PI / 16}, t).collides;
      }
      every += all;
      if (checker.collidesAtEveryYaw(p, t)) {
        ++said;
        EXPECT_TRUE(all) << "(" << p.x << ", " << p.y << ") at t = " << t;
      }
      // Against the walls and the block alone it sees no traffic.
      if (checker.collidesAtEveryYaw(p, t, Against::kStatic)) {
        for (int k = 0; k < 32; ++k) {
          EXPECT_TRUE(checker.checkStaticPose(Pose2{p.x, p.y, k * M_PI / 16}).collides);
        }
      }
    }
    // It answers for most of the points where the footprint collides at every yaw.
    EXPECT_GT(said, every / 2) << "traffic " << traffic;
  }
  const MotionChecker checker = makeChecker(true);
  EXPECT_TRUE(checker.collidesAtEveryYaw(Point2{0.5, 0.5}, 0.0));    // in the block
  EXPECT_TRUE(checker.collidesAtEveryYaw(Point2{5.0, 3.0}, 0.0));    // past the wall
  EXPECT_TRUE(checker.collidesAtEveryYaw(Point2{-1.0, -2.0}, 3.0));  // the Husky's there
  EXPECT_FALSE(checker.collidesAtEveryYaw(Point2{-1.0, -2.0}, 3.0, Against::kStatic));
  EXPECT_FALSE(checker.collidesAtEveryYaw(Point2{-1.0, -2.0}, 0.0));  // not yet
  EXPECT_FALSE(checker.collidesAtEveryYaw(Point2{NAN, 0.0}, 0.0));
}

TEST(MotionChecker, EdgeCollidesIsTheFullChecksAnswer) {
  // Random edges, many of them across the block or the walls, some grazing a corner, some in the
  // traffic's way: the answer without the time of contact (and, for most edges that collide,
  // without a sweep: the inscribed disk meets the block) is the full check's, every time.
  for (const bool traffic : {false, true}) {
    const MotionChecker checker = makeChecker(traffic);
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> coordinate(-5.5, 5.5), yaw(-M_PI, M_PI), time(0, 8);
    int colliding = 0;
    for (int i = 0; i < 3000; ++i) {
      const Pose2 from{coordinate(rng), coordinate(rng), yaw(rng)};
      const Point2 to{from.x + 0.3 * coordinate(rng), from.y + 0.3 * coordinate(rng)};
      const Pose2 driven{to.x, to.y,
                         i % 3 == 0 ? yaw(rng) : std::atan2(to.y - from.y, to.x - from.x)};
      const double t0 = time(rng);
      const bool collides = checker.checkEdge(from, driven, t0).collides;
      colliding += collides;
      EXPECT_EQ(checker.edgeCollides(from, driven, t0), collides) << i;
      EXPECT_EQ(checker.staticEdgeCollides(from, driven),
                checker.checkStaticEdge(from, driven).collides)
          << i;
    }
    EXPECT_GT(colliding, 600) << "traffic " << traffic;
    EXPECT_LT(colliding, 2400) << "traffic " << traffic;
  }
  const MotionChecker checker = makeChecker(false);
  EXPECT_TRUE(checker.edgeCollides(Pose2{NAN, 0.0, 0.0}, Pose2{1.0, 4.0, 0.0}, 0.0));
  EXPECT_TRUE(checker.staticEdgeCollides(Pose2{-3.0, 0.0, 0.0}, Pose2{1.0, INFINITY, 0.0}));
}

TEST(EdgesFromPose, SameAnswersAsTheCheckerWithFewerChecks) {
  // Poses hugging the block and the Husky's lane, edges to everywhere around: a boxed-in robot's
  // connection attempts.
  for (const bool traffic : {false, true}) {
    const MotionChecker checker = makeChecker(traffic);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    long edges = 0, skipped = 0;
    for (int i = 0; i < 200; ++i) {
      const double side = 2.0 * M_PI * unit(rng);
      const Pose2 from{1.75 * std::cos(side), 1.75 * std::sin(side), 2.0 * M_PI * unit(rng)};
      const double t0 = 4.0 * unit(rng);
      if (checker.checkPose(from, t0).collides) continue;
      EdgesFromPose from_pose(checker, from, t0);
      for (int k = 0; k < 40; ++k) {
        const double a = 2.0 * M_PI * unit(rng), r = 0.3 + 3.0 * unit(rng);
        const Pose2 to{from.x + r * std::cos(a), from.y + r * std::sin(a), 2.0 * M_PI * unit(rng)};
        const CheckResult exact = checker.checkEdge(from, to, t0);
        const CheckResult answer = from_pose.check(to);
        ASSERT_EQ(answer.collides, exact.collides)
            << "from (" << from.x << ", " << from.y << ", " << from.yaw << ") at " << t0 << " to ("
            << to.x << ", " << to.y << ")";
        // Asking again is free and the same.
        EXPECT_EQ(from_pose.check(to).collides, exact.collides);
        ++edges;
      }
      skipped += from_pose.skipped();
    }
    // Each edge was asked twice: the repeats alone are `edges` skips; the turns save more.
    EXPECT_GT(skipped, edges + edges / 10) << "traffic " << traffic;
  }
}

TEST(EdgesFromPose, BadInputIsTheCheckersAnswer) {
  const MotionChecker checker = makeChecker(false);
  EdgesFromPose from_pose(checker, Pose2{-3, 0, 0}, 0.0);
  const CheckResult r = from_pose.check(Pose2{NAN, 0, 0});
  EXPECT_TRUE(r.collides);
  EXPECT_EQ(r.obstacle, "invalid_input");
}
