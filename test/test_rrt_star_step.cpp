// The RRT* step that RRT*, informed RRT* and Dynamic RRT share: steering, the same tree in both
// directions where every edge is free, and what each NearestRule asks of the nearest node.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planning_worlds.h"
#include "rrt_replanner/planning/rrt_star_step.h"

using namespace rrt_replanner;

namespace {

// A start-rooted tree at (-4, 0) heading +x, with a node at (0, 2) under it, and a post of 0.4 m
// at (0, 1.1) between that node and (0, 0). The robot fits at (0, 0) at any heading, and drives
// from the root straight along y = 0 clear of the post; from (0, 2) down to (0, 0) it hits it.
struct PostBetween {
  std::shared_ptr<const MotionChecker> checker =
      checkerWith(emptyWorld(), {obstacle("post", 0.0, 1.1, 0.4)});
  Tree tree{checker->params().timing, TreeDirection::kFromRoot};
  PostBetween() {
    tree.addRoot(Pose2{-4.0, 0.0, 0.0});
    tree.addNode(tree.poseUnder(Point2{0.0, 2.0}, 0), 0);
  }
  int extend(const NearestRule rule, const double radius) {
    RrtStarStep step(2.5, rule);
    const bool screen = rule == NearestRule::kCheckedLast;
    return step.extend(tree, Point2{0.0, 0.0}, radius, StartTreeChecks(tree, *checker, screen));
  }
};

}  // namespace

TEST(Steer, StopsAtTheTargetOrOneStepTowardsIt) {
  const Pose2 from{1.0, 2.0, 3.0};
  const Pose2 near = steer(from, Point2{1.3, 2.4}, 1.0);
  // The sample itself, bit for bit, facing the way from `from`.
  EXPECT_EQ(near.x, 1.3);
  EXPECT_EQ(near.y, 2.4);
  EXPECT_NEAR(near.yaw, std::atan2(0.4, 0.3), 1e-12);
  const Pose2 far = steer(from, Point2{7.0, 10.0}, 2.0);
  EXPECT_NEAR(far.x, 1.0 + 2.0 * 0.6, 1e-12);
  EXPECT_NEAR(far.y, 2.0 + 2.0 * 0.8, 1e-12);
  EXPECT_NEAR(far.yaw, std::atan2(8.0, 6.0), 1e-12);
}

TEST(RrtStarStep, BothDirectionsGrowTheSameTreeInTheOpen) {
  // Away from the walls every edge is free whichever way it is driven, and a length is the same
  // both ways: a start-rooted and a goal-rooted tree fed the same samples are the same tree, to
  // the bit. The direction changes how edges are checked, not what grows.
  const auto checker = checkerWith(emptyWorld(), {});
  const Pose2 root{-2.0, 1.0, 0.0};
  Tree from_root(checker->params().timing, TreeDirection::kFromRoot);
  Tree to_root(checker->params().timing, TreeDirection::kToRoot);
  from_root.addRoot(root);
  to_root.addRoot(root);
  RrtStarStep from_step(1.0, NearestRule::kCheckedFirst);
  RrtStarStep to_step(1.0, NearestRule::kAnyNeighbour);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(-6.0, 6.0);
  for (int i = 0; i < 400; ++i) {
    const Point2 target{coordinate(rng), coordinate(rng)};
    const int a =
        from_step.extend(from_root, target, 3.0, StartTreeChecks(from_root, *checker, false));
    const int b = to_step.extend(to_root, target, 3.0,
                                 GoalTreeChecks(to_root, *checker, Point2{6.0, 6.0}, 0.0, 10.0));
    ASSERT_EQ(a, b) << "sample " << i;
  }
  ASSERT_EQ(from_root.size(), to_root.size());
  int rewired = 0;
  for (int i = 1; i < from_root.size(); ++i) {
    const TreeNode& a = from_root.node(i);
    const TreeNode& b = to_root.node(i);
    EXPECT_EQ(a.pose.x, b.pose.x) << i;
    EXPECT_EQ(a.pose.y, b.pose.y) << i;
    EXPECT_EQ(a.parent, b.parent) << i;
    EXPECT_EQ(a.cost, b.cost) << i;
    // Away from the root and towards it: opposite headings along the same edge.
    EXPECT_NEAR(std::abs(wrapAngle(a.pose.yaw - b.pose.yaw)), M_PI, 1e-9) << i;
    // A node is added under an older one: a younger parent is a rewire.
    if (a.parent > i) ++rewired;
  }
  EXPECT_GT(rewired, 10);
}

TEST(RrtStarStep, TheReportsRrtStarNeedsTheNearestNodesEdge) {
  // Its nearest node (0, 2) cannot reach (0, 0): the report's RRT* drops the sample although the
  // root reaches it, and more cheaply.
  PostBetween world;
  EXPECT_EQ(world.extend(NearestRule::kCheckedFirst, 5.0), -1);
  EXPECT_EQ(world.tree.size(), 2);
}

TEST(RrtStarStep, LazyCheckingTakesACheaperNeighbourFirst) {
  PostBetween world;
  const int added = world.extend(NearestRule::kCheckedLast, 5.0);
  ASSERT_EQ(added, 2);
  EXPECT_EQ(world.tree.node(added).parent, 0);
  EXPECT_DOUBLE_EQ(world.tree.node(added).cost, 4.0);
}

TEST(RrtStarStep, OnlyDynamicRrtTakesADearerNeighbour) {
  // The root, 4 m away, is outside a radius of 3 m: the only other neighbour is the blocked
  // nearest node. Then (-3, -1), on the root's side, costs more through it than the nearest node
  // would: RRT* drops the sample, Dynamic RRT's rule takes it.
  PostBetween lazy;
  lazy.tree.addNode(lazy.tree.poseUnder(Point2{-1.0, -2.5}, 0), 0);
  EXPECT_EQ(lazy.extend(NearestRule::kCheckedLast, 3.0), -1);
  PostBetween any;
  any.tree.addNode(any.tree.poseUnder(Point2{-1.0, -2.5}, 0), 0);
  const int added = any.extend(NearestRule::kAnyNeighbour, 3.0);
  ASSERT_EQ(added, 3);
  EXPECT_EQ(any.tree.node(added).parent, 2);
}
