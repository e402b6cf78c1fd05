// Dynamic RRT's pieces on hand-built trees (trimming, invalidation), the timed path check that
// triggers replanning, and the planner itself: plan, repair after an obstacle appears, reuse.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "planning_worlds.h"
#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/planning/dynamic_rrt.h"
#include "rrt_replanner/planning/path_check.h"

using namespace rrt_replanner;

namespace {

// A goal-rooted tree by hand: root 0 at the goal (8, 0); a chain 0 <- 1 <- 2 <- 3 <- 4 along
// y = 0 towards x = 0, a branch 2 <- 5 <- 6 going up to y = 4, and 0 <- 7 <- 8 along y = -4.
void buildTree(Tree& tree) {
  const auto add = [&](const double x, const double y, const int parent) {
    const Pose2& p = tree.node(parent).pose;
    return tree.addNode(Pose2{x, y, std::atan2(p.y - y, p.x - x)}, parent);
  };
  tree.addRoot(Pose2{8.0, 0.0, 0.0});
  add(6.0, 0.0, 0);   // 1
  add(4.0, 0.0, 1);   // 2
  add(2.0, 0.0, 2);   // 3
  add(0.0, 0.0, 3);   // 4
  add(4.0, 2.0, 2);   // 5
  add(4.0, 4.0, 5);   // 6
  add(8.0, -4.0, 0);  // 7
  add(6.0, -4.0, 7);  // 8
}

std::set<std::pair<double, double>> positions(const Tree& tree) {
  std::set<std::pair<double, double>> out;
  for (int i = 0; i < tree.size(); ++i) out.insert({tree.node(i).pose.x, tree.node(i).pose.y});
  return out;
}

}  // namespace

TEST(Trim, RemovesEveryDescendantOfAnInvalidNodeAndNothingElse) {
  Tree tree(EdgeTiming{}, TreeDirection::kToRoot);
  buildTree(tree);
  // Node 2's edge is invalid: 2, its children 3 and 5, and their children 4 and 6 go (the report's
  // trimRRT would have kept 4 and 6, grandchildren of the invalid node).
  const std::vector<int> renumbered = tree.removeSubtrees({2});
  EXPECT_EQ(tree.size(), 4);
  EXPECT_EQ(positions(tree), (std::set<std::pair<double, double>>{
                                 {8.0, 0.0}, {6.0, 0.0}, {8.0, -4.0}, {6.0, -4.0}}));
  for (const int gone : {2, 3, 4, 5, 6}) EXPECT_EQ(renumbered[gone], -1) << gone;
  for (const int kept : {0, 1, 7, 8}) EXPECT_GE(renumbered[kept], 0) << kept;
  // The rest is a consistent tree: parents and children agree, costs unchanged, queries work.
  for (int i = 1; i < tree.size(); ++i) {
    const std::vector<int>& siblings = tree.node(tree.node(i).parent).children;
    EXPECT_EQ(std::count(siblings.begin(), siblings.end(), i), 1);
  }
  EXPECT_DOUBLE_EQ(tree.node(renumbered[8]).cost, 6.0);
  EXPECT_EQ(tree.nearest(Point2{5.9, -3.9}), renumbered[8]);
  EXPECT_TRUE(tree.node(renumbered[1]).children.empty());
}

TEST(Trim, SeveralInvalidNodesInOneSubtreeAndTheRoot) {
  Tree tree(EdgeTiming{}, TreeDirection::kToRoot);
  buildTree(tree);
  tree.removeSubtrees({6, 3, 5});  // 4 goes with 3; 2 stays (its own edge is valid)
  EXPECT_EQ(positions(tree), (std::set<std::pair<double, double>>{
                                 {8.0, 0.0}, {6.0, 0.0}, {4.0, 0.0}, {8.0, -4.0}, {6.0, -4.0}}));
  tree.removeSubtrees({0});
  EXPECT_TRUE(tree.empty());
}

TEST(Trim, GoalRootedTimesAreTheDriveToTheRoot) {
  Tree tree(EdgeTiming{}, TreeDirection::kToRoot);
  buildTree(tree);
  // Node 6 (4, 4): 4 m down through 5 to 2 at 0.5 m/s, a quarter turn at 2, 4 m along to the
  // root; no turn at the root.
  EXPECT_NEAR(tree.node(6).time, 16.0 + M_PI / 2.0, 1e-9);
  EXPECT_NEAR(tree.node(4).time, 16.0, 1e-9);
}

TEST(Invalidation, FindsExactlyTheEdgesAnObstacleBlocks) {
  const World world = emptyWorld();
  Tree tree(EdgeTiming{}, TreeDirection::kToRoot);
  buildTree(tree);
  // A 1 m obstacle standing across the edge 6 -> 5 and clear of the robot at 5 (the robot with
  // its margin is 1.2 x 0.9 m), and a 0.6 m one across the edge 1 -> 0, clear of the robot at 1
  // and on the edge 7 -> 0.
  const auto checker =
      checkerWith(world, {obstacle("a", 4.0, 3.2, 1.0), obstacle("b", 7.1, 0.0, 0.6)});
  const GoalTreeChecks checks(tree, *checker, Point2{0.0, 0.0}, 0.0, 30.0);
  std::vector<int> colliding = checks.collidingEdges();
  std::sort(colliding.begin(), colliding.end());
  EXPECT_EQ(colliding, (std::vector<int>{1, 6}));
  // The same obstacles beyond the horizon of a robot far away: predictions are not trusted there.
  const GoalTreeChecks far(tree, *checker, Point2{-9.0, 9.0}, 0.0, 2.0);
  EXPECT_TRUE(far.collidingEdges().empty());
  // Moving obstacles are checked at the time the robot can be there: one that drives through the
  // edge 8 -> 7 during the first seconds and is gone when a robot from (0, 0) gets there is not
  // in the way; one that arrives then is.
  const auto passing = checkerWith(world, {obstacle("c", 7.0, -7.0, 1.0, Point2{0.0, 2.0})});
  EXPECT_TRUE(GoalTreeChecks(tree, *passing, Point2{0.0, 0.0}, 0.0, 30.0).collidingEdges().empty());
  const auto arriving = checkerWith(world, {obstacle("d", 7.0, -20.0, 1.0, Point2{0.0, 1.0})});
  EXPECT_EQ(GoalTreeChecks(tree, *arriving, Point2{0.0, 0.0}, 0.0, 30.0).collidingEdges(),
            (std::vector<int>{8}));
}

TEST(Invalidation, ASampleBlockedAtEveryYawHasNoFreeEdge) {
  // Growth drops such a sample before checking its neighbours' edges: it must be one that none of
  // them would take, at the time the checks use (and with predictions only within the horizon).
  const World world = emptyWorld();
  Tree tree(EdgeTiming{}, TreeDirection::kToRoot);
  buildTree(tree);
  const auto checker = checkerWith(
      world, {obstacle("a", 4.0, 3.2, 1.0), obstacle("b", -6.0, 2.0, 1.0, Point2{1.0, 0.0})});
  int blocked = 0;
  for (const double horizon : {30.0, 3.0}) {
    const GoalTreeChecks checks(tree, *checker, Point2{0.0, 0.0}, 0.0, horizon);
    for (double x = -9.5; x <= 9.5; x += 0.25) {
      for (double y = -9.5; y <= 9.5; y += 0.25) {
        if (!checks.blockedAt(Point2{x, y})) continue;
        ++blocked;
        for (int n = 0; n < tree.size(); ++n) {
          const Pose2& p = tree.node(n).pose;
          const Pose2 from{x, y, std::atan2(p.y - y, p.x - x)};
          EXPECT_FALSE(checks.edgeFree(from, n)) << "(" << x << ", " << y << ") to node " << n;
        }
      }
    }
  }
  EXPECT_GT(blocked, 100);  // near the walls, around both obstacles
  // b drives along y = 2 and is at (0, 2) at t = 6: the robot could be at (0, 2) at t = 4.
  EXPECT_FALSE(GoalTreeChecks(tree, *checker, Point2{0.0, 0.0}, 0.0, 30.0).blockedAt({0.0, 2.0}));
  EXPECT_TRUE(GoalTreeChecks(tree, *checker, Point2{0.0, -1.0}, 0.0, 30.0).blockedAt({0.0, 2.0}));
}

TEST(PathCheck, AnObstacleCrossingAheadTriggersAndOneBehindDoesNot) {
  const World world = emptyWorld();
  // The robot drives from (-6, 0) to (6, 0) at 0.5 m/s: at x = 2 after 16 s.
  const std::vector<Pose2> path{{-6.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {6.0, 0.0, 0.0}};
  // Crossing x = 2 from the south at 1 m/s, reaching y = 0 at t = 16: ahead of the robot, then.
  const auto ahead = checkerWith(world, {obstacle("ahead", 2.0, -16.0, 1.0, {0.0, 1.0})});
  const PathContact contact = firstContactOnPath(*ahead, path[0], 0.0, path, 1, 30.0);
  ASSERT_TRUE(contact.result.collides);
  EXPECT_EQ(contact.result.obstacle, "ahead");
  EXPECT_EQ(contact.waypoint, 2);
  EXPECT_NEAR(contact.result.time_of_contact, 16.0, 2.0);
  // A path known to be free of walls and blocks is checked against the traffic alone.
  EXPECT_EQ(firstContactOnPath(*ahead, path[0], 0.0, path, 1, 30.0, Against::kMoving).waypoint, 2);
  EXPECT_FALSE(
      firstContactOnPath(*ahead, path[0], 0.0, path, 1, 30.0, Against::kStatic).result.collides);
  // Crossing x = -4 at t = 16, when the robot is long past it: behind the robot.
  const auto behind = checkerWith(world, {obstacle("behind", -4.0, -16.0, 1.0, {0.0, 1.0})});
  EXPECT_FALSE(firstContactOnPath(*behind, path[0], 0.0, path, 1, 30.0).result.collides);
  // The one ahead, with a horizon too short to see it: not yet a reason to replan.
  EXPECT_FALSE(firstContactOnPath(*ahead, path[0], 0.0, path, 1, 5.0).result.collides);
}

TEST(PathCheck, ShortcutsSkipWhatAStraightEdgeCanAndOnlyThat) {
  const World world = emptyWorld();
  // A zigzag from (-6, 0) to (6, 0): with nothing in the way, one straight edge.
  const std::vector<Pose2> zigzag{
      {-6.0, 0.0, 0.0}, {-3.0, 1.0, 0.3}, {0.0, -1.0, -0.6}, {3.0, 1.0, 0.6}, {6.0, 0.0, -0.3}};
  const auto free = checkerWith(world, {});
  const std::vector<Pose2> straight = shortcutPath(*free, zigzag, 0.0, 60.0);
  ASSERT_EQ(straight.size(), 2u);
  EXPECT_EQ(straight.back().x, 6.0);
  EXPECT_NEAR(straight.back().yaw, 0.0, 1e-12) << "the heading of the new edge";
  // An obstacle standing at (0, 0.8) blocks the straight edge, not the zigzag's edges: the path
  // keeps a waypoint below it, and whatever is kept is free when the robot gets there.
  const auto standing = checkerWith(world, {obstacle("s", 0.0, 0.8, 1.0)});
  const std::vector<Pose2> around = shortcutPath(*standing, zigzag, 0.0, 60.0);
  EXPECT_GT(around.size(), 2u);
  EXPECT_LT(around.size(), zigzag.size());
  EXPECT_FALSE(firstContactOnPath(*standing, around[0], 0.0, around, 1, 60.0).result.collides);
  // One crossing x = 2 at the time the straight edge would get there (16 s at 0.5 m/s) is not
  // skipped past either; a path of two waypoints is what it is.
  const auto crossing = checkerWith(world, {obstacle("c", 2.0, -16.0, 1.0, {0.0, 1.0})});
  EXPECT_TRUE(crossing->checkEdge(zigzag.front(), Pose2{6.0, 0.0, 0.0}, 0.0).collides);
  const std::vector<Pose2> timed = shortcutPath(*crossing, zigzag, 0.0, 60.0);
  EXPECT_GT(timed.size(), 2u);
  EXPECT_FALSE(firstContactOnPath(*crossing, timed[0], 0.0, timed, 1, 60.0).result.collides);
  EXPECT_EQ(shortcutPath(*crossing, {zigzag[0], zigzag[1]}, 0.0, 60.0).size(), 2u);
}

TEST(DynamicRrt, PlansRepairsAroundANewObstacleAndReusesTheTree) {
  const World world = emptyWorld();
  std::mt19937_64 rng(3);
  DynamicRrt drrt(PlannerParams{}, 8.0, rng);
  const PlanningProblem problem{Pose2{-8.0, 0.0, 0.0}, Point2{8.0, 0.0}, 0.0};
  ASSERT_EQ(drrt.replan(problem, checkerWith(world, {}), Termination{1000}),
            PlannerStatus::kSolved);
  EXPECT_TRUE(drrt.lastRepair().rebuilt);
  const std::vector<Pose2> first = drrt.path();
  ASSERT_GE(first.size(), 2u);
  EXPECT_DOUBLE_EQ(first.front().x, -8.0);
  EXPECT_LE(std::hypot(first.back().x - 8.0, first.back().y), 1e-9) << "ends at the root";
  const int grown = drrt.tree()->size();

  // An obstacle stands on the straight line ahead of the robot, 2 m away: the repair
  // invalidates the edges it blocks, trims what hangs below them, and reconnects.
  const Pose2 robot{-6.0, 0.0, 0.0};
  const auto blocked = checkerWith(world, {obstacle("new", -3.0, 0.0, 1.5)});
  ASSERT_EQ(drrt.replan(PlanningProblem{robot, Point2{8.0, 0.0}, 4.0}, blocked, Termination{1000}),
            PlannerStatus::kSolved);
  const RepairReport& repair = drrt.lastRepair();
  EXPECT_FALSE(repair.rebuilt);
  EXPECT_GT(repair.invalidated, 0);
  EXPECT_GE(repair.trimmed, repair.invalidated);
  EXPECT_LT(repair.iterations, 1000) << "a repair stops when the robot is reached";
  EXPECT_GT(drrt.tree()->size(), grown / 4) << "most of the tree is kept";
  EXPECT_FALSE(firstContactOnPath(*blocked, robot, 4.0, drrt.path(), 1, 1e9).result.collides);
  // No edge of the repaired tree goes through the obstacle.
  EXPECT_TRUE(GoalTreeChecks(*drrt.tree(), *blocked, Point2{robot.x, robot.y}, 4.0, 8.0)
                  .collidingEdges()
                  .empty());
}

TEST(DynamicRrt, EveryRepairedPathIsFreeFromTheRobotsOwnPose) {
  // The robot hugs a block, facing along it, where most turns on the spot meet the block, and
  // the repair samples the robot's own position: the tree then has a node under the robot whose
  // edge leaves with another heading. Repairs check only the traffic along the tree's edges (they
  // are free of blocks), so the turn onto that edge is the connection's to check. Every path
  // handed out must be free from the robot's pose, against everything, all the way to the goal.
  const World world = loadWorld(std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/report.yaml");
  std::mt19937_64 rng(5);
  DynamicRrt drrt(PlannerParams{}, 8.0, rng);
  const Point2 goal{world.robot().goal.x, world.robot().goal.y};
  const auto traffic = checkerWith(world, {obstacle("far", 12.0, -12.0, 1.0)});
  ASSERT_EQ(
      drrt.replan(PlanningProblem{world.robot().start, goal, 0.0}, traffic, Termination{1000}),
      PlannerStatus::kSolved);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int repaired = 0;
  for (int i = 0; i < 300; ++i) {
    // Alongside a block's long side, 0.05-0.15 m clear of it with the margin.
    const OrientedBox& block = world.blocks[i % world.blocks.size()];
    const bool east = unit(rng) < 0.5;
    const double gap = kRobot.max_y + traffic->params().margin + 0.05 + 0.1 * unit(rng);
    const double x = block.center.x + (east ? 1.0 : -1.0) * (0.5 * block.size_x + gap);
    const double y = block.center.y + (unit(rng) - 0.5) * block.size_y;
    const Pose2 robot{x, y, unit(rng) < 0.5 ? M_PI / 2 : -M_PI / 2};
    if (traffic->checkPose(robot, 10.0).collides) continue;
    if (drrt.replan(PlanningProblem{robot, goal, 10.0}, traffic, Termination{1000}) !=
        PlannerStatus::kSolved) {
      continue;
    }
    ++repaired;
    const PathContact contact = firstContactOnPath(*traffic, robot, 10.0, drrt.path(), 1, 1e9);
    ASSERT_FALSE(contact.result.collides)
        << "repair " << i << " from (" << x << ", " << y << "): " << contact.result.obstacle
        << " on the edge to waypoint " << contact.waypoint;
  }
  EXPECT_GT(repaired, 100);
}

TEST(DynamicRrt, SameSeedSamePathAndProblemsAreStatuses) {
  const World world = emptyWorld();
  const PlanningProblem problem{Pose2{-8.0, 0.0, 0.0}, Point2{8.0, 0.0}, 0.0};
  std::vector<Pose2> paths[2];
  for (auto& path : paths) {
    std::mt19937_64 rng(11);
    DynamicRrt drrt(PlannerParams{}, 8.0, rng);
    ASSERT_EQ(drrt.replan(problem, checkerWith(world, {}), Termination{500}),
              PlannerStatus::kSolved);
    path = drrt.path();
  }
  ASSERT_EQ(paths[0].size(), paths[1].size());
  for (size_t i = 0; i < paths[0].size(); ++i) {
    EXPECT_EQ(paths[0][i].x, paths[1][i].x);
    EXPECT_EQ(paths[0][i].y, paths[1][i].y);
  }
  std::mt19937_64 rng(1);
  DynamicRrt drrt(PlannerParams{}, 8.0, rng);
  EXPECT_EQ(drrt.replan(PlanningProblem{Pose2{-8.0, 0.0, 0.0}, Point2{9.9, 0.0}, 0.0},
                        checkerWith(world, {}), Termination{100}),
            PlannerStatus::kGoalInCollision);
  EXPECT_EQ(drrt.replan(PlanningProblem{Pose2{-8.0, 0.0, NAN}, Point2{8.0, 0.0}, 0.0},
                        checkerWith(world, {}), Termination{100}),
            PlannerStatus::kInvalidInput);
  EXPECT_EQ(
      drrt.replan(problem, checkerWith(world, {obstacle("on", -8.0, 0.0, 1.0)}), Termination{100}),
      PlannerStatus::kStartInCollision);
  EXPECT_TRUE(drrt.path().empty());
  EXPECT_THROW(DynamicRrt(PlannerParams{}, 0.0, rng), std::invalid_argument);
}
