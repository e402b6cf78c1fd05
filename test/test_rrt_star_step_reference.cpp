// RrtStarStep against a plain RRT* step written here straight from the algorithm: every
// candidate parent's edge checked and the cheapest free one taken (ties to the lower index), every
// neighbour made cheaper tried in the radius query's order, costs and times recomputed from the
// root. Fed the same samples among blocks, with and without moving obstacles, both grow the same
// tree, to the bit, under every NearestRule: RrtStarStep's shortcuts change what it costs, never
// what grows.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <random>

#include "planning_worlds.h"
#include "rrt_replanner/planning/rrt_star_step.h"

using namespace rrt_replanner;

namespace {

class ReferenceStep {
 public:
  ReferenceStep(const double step_length, const NearestRule rule)
      : step_length_(step_length), rule_(rule) {}

  int extend(Tree& tree, const Point2& target, const double radius, const EdgeChecks& checks) {
    const int nearest = tree.nearest(target);
    const Pose2 steered = steer(tree.node(nearest).pose, target, step_length_);
    if (planarDistance(tree.node(nearest).pose, steered) <= 1e-9) return -1;
    if (!checks.admits(steered, nearest)) return -1;
    const Point2 at{steered.x, steered.y};
    const bool nearest_checked = rule_ == NearestRule::kCheckedFirst;
    if (nearest_checked && !checks.edgeFreeUnder(nearest, tree.poseUnder(at, nearest))) return -1;
    std::vector<int> near;
    tree.near(at, radius, near);
    const int parent = chooseParent(tree, at, nearest, near, checks);
    if (parent < 0) return -1;
    const int added = tree.addNode(tree.poseUnder(at, parent), parent);
    rewire(tree, added, near, checks);
    return added;
  }

 private:
  int chooseParent(const Tree& tree, const Point2& at, const int nearest,
                   const std::vector<int>& near, const EdgeChecks& checks) const {
    const auto cost_through = [&](const int n) {
      return tree.node(n).cost + planarDistance(tree.node(n).pose, at);
    };
    const double nearest_cost = cost_through(nearest);
    std::vector<int> candidates{nearest};
    for (const int n : near) {
      if (n != nearest) candidates.push_back(n);
    }
    int parent = -1;
    double parent_cost = std::numeric_limits<double>::infinity();
    for (const int n : candidates) {
      const double cost = cost_through(n);
      if (n != nearest && rule_ != NearestRule::kAnyNeighbour && !(cost < nearest_cost)) continue;
      const bool free = (n == nearest && rule_ == NearestRule::kCheckedFirst) ||
                        checks.edgeFreeUnder(n, tree.poseUnder(at, n));
      if (free && (cost < parent_cost || (cost == parent_cost && n < parent))) {
        parent = n;
        parent_cost = cost;
      }
    }
    return parent;
  }

  static void rewire(Tree& tree, const int added, const std::vector<int>& near,
                     const EdgeChecks& checks) {
    for (const int n : near) {
      if (n == tree.node(added).parent || n == 0) continue;
      const TreeNode& node = tree.node(n);
      if (!(tree.node(added).cost + planarDistance(tree.node(added).pose, node.pose) < node.cost)) {
        continue;
      }
      const Pose2 moved = tree.poseUnder(Point2{node.pose.x, node.pose.y}, added);
      if (checks.reparentFree(n, added, moved)) tree.reparent(n, added, moved.yaw);
    }
  }

  double step_length_;
  NearestRule rule_;
};

// 20 x 20 m with blocks of several sizes and angles: edges blocked, turns blocked, narrow gaps.
World blockedWorld() {
  return parseWorld(
      "format: 1\nname: t\narena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}\n"
      "robot: {urdf: husky.urdf, start: [-8.0, 0.0, 0.0], goal: [8.0, 0.0, 0.0]}\n"
      "blocks:\n"
      "  - {name: a, center: [-4.0, 2.0], size: [1.0, 8.0], height: 1.0}\n"
      "  - {name: b, center: [0.0, -3.0], size: [3.0, 3.0], height: 1.0, yaw: 0.5}\n"
      "  - {name: c, center: [4.0, 4.0], size: [6.0, 0.6], height: 1.0}\n"
      "  - {name: d, center: [5.5, -5.0], size: [1.5, 1.5], height: 1.0}\n"
      "  - {name: e, center: [1.5, 7.0], size: [0.8, 5.0], height: 1.0, yaw: -0.3}\n",
      "t.yaml");
}

// Every node's cost and time as the root's plus each edge on the way, its parent's children
// listing it: what Tree::reparent must leave behind.
void expectRecomputed(const Tree& tree, const MotionChecker& checker) {
  const EdgeTiming& timing = checker.params().timing;
  for (int i = 1; i < tree.size(); ++i) {
    const TreeNode& node = tree.node(i);
    const TreeNode& parent = tree.node(node.parent);
    ASSERT_EQ(node.cost, parent.cost + planarDistance(parent.pose, node.pose)) << i;
    const bool from_root = tree.direction() == TreeDirection::kFromRoot;
    const Pose2 to = from_root || parent.parent >= 0
                         ? parent.pose
                         : Pose2{parent.pose.x, parent.pose.y, node.pose.yaw};
    const double duration = from_root ? EdgeMotion::naturalDuration(parent.pose, node.pose, timing)
                                      : EdgeMotion::naturalDuration(node.pose, to, timing);
    ASSERT_EQ(node.time, parent.time + duration) << i;
    ASSERT_EQ(std::count(parent.children.begin(), parent.children.end(), i), 1) << i;
  }
}

void expectSameTree(const Tree& a, const Tree& b) {
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.size(); ++i) {
    const TreeNode& x = a.node(i);
    const TreeNode& y = b.node(i);
    ASSERT_EQ(x.pose.x, y.pose.x) << i;
    ASSERT_EQ(x.pose.y, y.pose.y) << i;
    ASSERT_EQ(x.pose.yaw, y.pose.yaw) << i;
    ASSERT_EQ(x.parent, y.parent) << i;
    ASSERT_EQ(x.cost, y.cost) << i;
    ASSERT_EQ(x.time, y.time) << i;
    ASSERT_EQ(x.children, y.children) << i;
  }
}

struct Growth {
  NearestRule rule;
  TreeDirection direction;
  bool screen_poses;  // StartTreeChecks' lazy screening
  bool moving;        // a moving obstacle crosses the arena
};

// Grows a tree with RrtStarStep and one with ReferenceStep from the same samples and compares
// them after every step; returns how many nodes were rewired in the end.
int growBoth(const Growth& growth, const unsigned seed) {
  std::vector<MovingObstacleModel> moving;
  if (growth.moving) moving.push_back(obstacle("cart", -9.0, -1.0, 1.0, Point2{0.3, 0.05}));
  const auto checker = checkerWith(blockedWorld(), std::move(moving));
  const Pose2 root{-8.0, -8.0, 0.3};
  Tree fast(checker->params().timing, growth.direction);
  Tree plain(checker->params().timing, growth.direction);
  fast.addRoot(root);
  plain.addRoot(root);
  RrtStarStep fast_step(1.0, growth.rule);
  ReferenceStep plain_step(1.0, growth.rule);
  const auto checks = [&](const Tree& tree) -> std::unique_ptr<EdgeChecks> {
    if (growth.direction == TreeDirection::kFromRoot) {
      return std::make_unique<StartTreeChecks>(tree, *checker, growth.screen_poses);
    }
    return std::make_unique<GoalTreeChecks>(tree, *checker, Point2{8.0, 8.0}, 0.0, 20.0);
  };
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coordinate(-9.5, 9.5);
  for (int i = 0; i < 1500; ++i) {
    const Point2 target{coordinate(rng), coordinate(rng)};
    const double radius = i % 2 == 0 ? 3.0 : 1.5;
    const int a = fast_step.extend(fast, target, radius, *checks(fast));
    const int b = plain_step.extend(plain, target, radius, *checks(plain));
    if (a != b) {
      ADD_FAILURE() << "sample " << i << ": " << a << " != " << b;
      return 0;
    }
  }
  expectSameTree(fast, plain);
  expectRecomputed(fast, *checker);
  int rewired = 0;
  for (int i = 1; i < fast.size(); ++i) rewired += fast.node(i).parent > i ? 1 : 0;
  return rewired;
}

}  // namespace

TEST(RrtStarStepReference, CheckedFirstGrowsThePlainTree) {
  for (const unsigned seed : {1u, 2u, 3u}) {
    EXPECT_GT(growBoth({NearestRule::kCheckedFirst, TreeDirection::kFromRoot, false, false}, seed),
              20);
  }
}

TEST(RrtStarStepReference, CheckedLastGrowsThePlainTree) {
  for (const unsigned seed : {4u, 5u}) {
    EXPECT_GT(growBoth({NearestRule::kCheckedLast, TreeDirection::kFromRoot, true, false}, seed),
              20);
  }
}

TEST(RrtStarStepReference, AnyNeighbourGrowsThePlainTree) {
  for (const unsigned seed : {6u, 7u}) {
    EXPECT_GT(growBoth({NearestRule::kAnyNeighbour, TreeDirection::kToRoot, false, false}, seed),
              20);
  }
}

TEST(RrtStarStepReference, MovingObstaclesGrowThePlainTree) {
  // The checks now depend on when each edge is driven, and a rewire checks the whole subtree.
  EXPECT_GT(growBoth({NearestRule::kCheckedFirst, TreeDirection::kFromRoot, false, true}, 8), 20);
  EXPECT_GT(growBoth({NearestRule::kCheckedLast, TreeDirection::kFromRoot, true, true}, 9), 20);
  EXPECT_GT(growBoth({NearestRule::kAnyNeighbour, TreeDirection::kToRoot, false, true}, 10), 20);
}
