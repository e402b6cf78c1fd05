// The optimum reference on hand-made cases with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "rrt_replanner/planning/optimum.h"
#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;

namespace {
const Arena kArena{20.0, 20.0, 0.5, 1.0, {}};
}

TEST(Optimum, EmptyArenaIsTheStraightLine) {
  for (const auto arcs : {ArcApproximation::kInside, ArcApproximation::kOutside}) {
    const DiskPath path = shortestDiskPath(kArena, {}, Point2{-5, -5}, Point2{5, 5}, 0.5, arcs);
    ASSERT_TRUE(path.found);
    EXPECT_NEAR(path.length, std::hypot(10, 10), 1e-12);
    EXPECT_EQ(path.points.size(), 2u);
  }
}

TEST(Optimum, AroundOneSquareMatchesTheAnalyticPath) {
  // A 2 x 2 block at the origin, start (-5, 0), goal (5, 0), disk radius r. The shortest path:
  // tangent to the rounded corner at (-1, 1), arc, along the top, arc, tangent to the goal.
  const double r = 0.5;
  const double d = std::hypot(4.0, 1.0);
  const double turn = std::atan2(1.0, 4.0) + std::asin(r / d);
  const double exact = 2.0 * (std::sqrt(d * d - r * r) + r * turn) + 2.0;
  const std::vector<OrientedBox> blocks{{"b", Pose2{0, 0, 0}, 2.0, 2.0, 1.0}};
  const DiskPath inside =
      shortestDiskPath(kArena, blocks, Point2{-5, 0}, Point2{5, 0}, r, ArcApproximation::kInside);
  const DiskPath outside =
      shortestDiskPath(kArena, blocks, Point2{-5, 0}, Point2{5, 0}, r, ArcApproximation::kOutside);
  ASSERT_TRUE(inside.found);
  ASSERT_TRUE(outside.found);
  EXPECT_LE(inside.length, exact + 1e-9) << "lower bound";
  EXPECT_GE(outside.length, exact - 1e-9) << "achievable";
  EXPECT_NEAR(inside.length, exact, 1e-3 * exact);
  EXPECT_NEAR(outside.length, exact, 1e-3 * exact);
}

TEST(Optimum, GapOpenForASmallDiskOnly) {
  // A wall across the arena with a 1 m gap: a disk of radius 0.4 passes, one of 0.6 does not.
  const std::vector<OrientedBox> wall{{"south", Pose2{0, -5.25, 0}, 0.4, 9.5, 1.0},
                                      {"north", Pose2{0, 5.25, 0}, 0.4, 9.5, 1.0}};
  const DiskPath thin =
      shortestDiskPath(kArena, wall, Point2{-5, 3}, Point2{5, 3}, 0.4, ArcApproximation::kOutside);
  ASSERT_TRUE(thin.found);
  // The disk's centre can cross at y = 0.1 at best: no shorter than the two straight lines there.
  EXPECT_GE(thin.length, 2.0 * std::hypot(5.0, 2.9) - 1e-9);
  EXPECT_LE(thin.length, 2.0 * std::hypot(5.0, 3.0) + 0.2);
  EXPECT_FALSE(
      shortestDiskPath(kArena, wall, Point2{-5, 3}, Point2{5, 3}, 0.6, ArcApproximation::kOutside)
          .found);
  // A start inside an inflated block is not free for the disk.
  EXPECT_FALSE(
      shortestDiskPath(kArena, wall, Point2{0.5, 3}, Point2{5, 3}, 0.4, ArcApproximation::kInside)
          .found);
}

TEST(Optimum, UnreachableGoalIsProven) {
  const World world = loadWorld(std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/narrow_gap.yaml");
  const Point2 start{-7, 0}, goal{7, 0};
  // The 1 m gap: a Husky with 0.1 m margins (0.885 m wide) passes, with 0.2 m (1.085 m) it cannot.
  EXPECT_FALSE(goalProvablyUnreachable(world, world.robot().footprint.inflated(0.1), start, goal));
  EXPECT_TRUE(goalProvablyUnreachable(world, world.robot().footprint.inflated(0.2), start, goal));
}

TEST(Optimum, RotatedBlockIsHonoured) {
  // A 6 x 0.2 bar beside the diagonal from (-4, -4) to (4, 4): turned along it, the line passes;
  // turned across it, the line is blocked. Ignoring the yaw would get one of the two wrong.
  const std::vector<OrientedBox> bar{{"bar", Pose2{1, -1, M_PI / 4}, 6.0, 0.2, 1.0}};
  const DiskPath path =
      shortestDiskPath(kArena, bar, Point2{-4, -4}, Point2{4, 4}, 0.3, ArcApproximation::kOutside);
  ASSERT_TRUE(path.found);
  // The bar is parallel to the diagonal at distance sqrt(2) = 1.41 > 0.1 + 0.3: straight line.
  EXPECT_NEAR(path.length, std::hypot(8, 8), 1e-9);
  const std::vector<OrientedBox> across{{"bar", Pose2{0, 0, -M_PI / 4}, 6.0, 0.2, 1.0}};
  EXPECT_GT(shortestDiskPath(kArena, across, Point2{-4, -4}, Point2{4, 4}, 0.3,
                             ArcApproximation::kOutside)
                .length,
            std::hypot(8, 8) + 1.0);
}

TEST(Optimum, ReportWorldBracketsAndSubtractsTheGoalRegion) {
  const World world =
      loadWorld(std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/report_static.yaml");
  const Footprint f = world.robot().footprint.inflated(0.1);
  const OptimumReference ref = optimumReference(world, f, Point2{-12, 12}, Point2{12, 12}, 0.5);
  ASSERT_TRUE(std::isfinite(ref.lower_bound));
  ASSERT_TRUE(std::isfinite(ref.achievable));
  EXPECT_GE(ref.lower_bound, 24.0 - 0.5);  // at least the straight line
  EXPECT_LE(ref.lower_bound, ref.achievable);
  EXPECT_LT(ref.achievable, 30.0);
}
