// The rrtx planner on the real checker: plans, reproducibility, edges blocked by a prediction on
// the path and freed when it moves on, improvement between replans, and the graph's cap.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "planning_worlds.h"
#include "rrt_replanner/planning/path_check.h"
#include "rrt_replanner/planning/rrtx.h"

using namespace rrt_replanner;

namespace {

const Point2 kGoal{8.0, 0.0};
const Pose2 kStart{-8.0, 0.0, 0.0};

double length(const std::vector<Pose2>& path) { return remainingLength(path.front(), path, 1); }

// Whether `path` is free from its first pose at `now`, against everything, to its end.
bool freeAllTheWay(const MotionChecker& checker, const std::vector<Pose2>& path, const double now) {
  return !firstContactOnPath(checker, path.front(), now, path, 1, 1e9).result.collides;
}

// How many edges of `path` the planner holds blocked.
int blockedOnPath(const Rrtx& rrtx, const std::vector<Pose2>& path) {
  int on_path = 0;
  for (const auto& [from, to] : rrtx.obstacles().blocked()) {
    const Point2& a = rrtx.graph().node(from).position;
    const Point2& b = rrtx.graph().node(to).position;
    for (size_t i = 1; i < path.size(); ++i) {
      on_path += planarDistance(path[i - 1], a) <= 1e-9 && planarDistance(path[i], b) <= 1e-9;
    }
  }
  return on_path;
}

}  // namespace

TEST(Rrtx, PlansOnAStaticWorldAndEveryPathIsFreeFromTheRobotsPose) {
  const World world = loadWorld(std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/report.yaml");
  std::mt19937_64 rng(5);
  Rrtx rrtx(PlannerParams{}, 8.0, rng);
  const Point2 goal{world.robot().goal.x, world.robot().goal.y};
  const auto checker = checkerWith(world, {});
  ASSERT_EQ(
      rrtx.replan(PlanningProblem{world.robot().start, goal, 0.0}, checker, Termination{1000}),
      PlannerStatus::kSolved);
  EXPECT_TRUE(rrtx.lastReport().rebuilt);
  ASSERT_GE(rrtx.path().size(), 2u);
  EXPECT_LE(planarDistance(rrtx.path().back(), goal), 1e-9) << "ends at the root";
  EXPECT_TRUE(freeAllTheWay(*checker, rrtx.path(), 0.0));
  ASSERT_NE(rrtx.tree(), nullptr);
  EXPECT_EQ(rrtx.tree()->size(), rrtx.graph().size()) << "every node has a way to the goal";
  // From poses all over the arena, facing anywhere: the graph's edges are checked only against
  // the traffic once they are in, so turns at its nodes must be free of blocks whatever the parent.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int planned = 0;
  for (int i = 0; i < 60; ++i) {
    const Pose2 robot{-13.0 + 26.0 * unit(rng), -13.0 + 26.0 * unit(rng), M_PI * unit(rng)};
    if (checker->checkPose(robot).collides) continue;
    if (rrtx.replan(PlanningProblem{robot, goal, 0.0}, checker, Termination{1000}) !=
        PlannerStatus::kSolved) {
      continue;
    }
    ++planned;
    EXPECT_FALSE(rrtx.lastReport().rebuilt);
    ASSERT_TRUE(freeAllTheWay(*checker, rrtx.path(), 0.0))
        << "from (" << robot.x << ", " << robot.y << ")";
  }
  EXPECT_GT(planned, 40);
}

TEST(Rrtx, SameSeedSamePathAndProblemsAreStatuses) {
  const World world = emptyWorld();
  const PlanningProblem problem{kStart, kGoal, 0.0};
  std::vector<Pose2> paths[2];
  for (auto& path : paths) {
    std::mt19937_64 rng(11);
    Rrtx rrtx(PlannerParams{}, 8.0, rng);
    ASSERT_EQ(rrtx.replan(problem, checkerWith(world, {}), Termination{500}),
              PlannerStatus::kSolved);
    path = rrtx.path();
  }
  ASSERT_EQ(paths[0].size(), paths[1].size());
  for (size_t i = 0; i < paths[0].size(); ++i) {
    EXPECT_EQ(paths[0][i].x, paths[1][i].x);
    EXPECT_EQ(paths[0][i].y, paths[1][i].y);
  }
  std::mt19937_64 rng(1);
  Rrtx rrtx(PlannerParams{}, 8.0, rng);
  EXPECT_EQ(rrtx.replan(PlanningProblem{kStart, Point2{40.0, 0.0}, 0.0}, checkerWith(world, {}),
                        Termination{100}),
            PlannerStatus::kOutOfBounds);
  EXPECT_TRUE(rrtx.path().empty());
  EXPECT_THROW(Rrtx(PlannerParams{}, 0.0, rng), std::invalid_argument);
}

TEST(Rrtx, APredictionOnThePathBlocksItsEdgesAndFreesThemWhenItMovesOn) {
  const World world = emptyWorld();
  std::mt19937_64 rng(3);
  Rrtx rrtx(PlannerParams{}, 8.0, rng);
  ASSERT_EQ(
      rrtx.replan(PlanningProblem{kStart, kGoal, 0.0}, checkerWith(world, {}), Termination{1000}),
      PlannerStatus::kSolved);
  const double straight = length(rrtx.path());
  const int grown = rrtx.graph().size();

  // A 1.5 m obstacle stands on the straight line 3 m ahead of the robot: the edges it blocks
  // are blocked in the graph, which reroutes, and the robot reconnects without a new graph.
  const Pose2 robot{-6.0, 0.0, 0.0};
  const auto blocked = checkerWith(world, {obstacle("new", -3.0, 0.0, 1.5)});
  ASSERT_EQ(rrtx.replan(PlanningProblem{robot, kGoal, 4.0}, blocked, Termination{1000}),
            PlannerStatus::kSolved);
  EXPECT_FALSE(rrtx.lastReport().rebuilt);
  EXPECT_GT(rrtx.lastReport().update.blocked, 0);
  EXPECT_FALSE(rrtx.obstacles().blocked().empty());
  EXPECT_GE(rrtx.graph().size(), grown) << "nothing is trimmed";
  EXPECT_TRUE(freeAllTheWay(*blocked, rrtx.path(), 4.0)) << "goes round it";
  EXPECT_EQ(blockedOnPath(rrtx, rrtx.path()), 0);
  for (const auto& [from, to] : rrtx.obstacles().blocked()) {
    EXPECT_TRUE(rrtx.graph().blocked(from, to));
  }
  EXPECT_GE(rrtx.robotNode(), 0);

  // The obstacle has driven off: every edge it blocked is free again, and the way straight on
  // is back.
  const auto gone = checkerWith(world, {obstacle("new", -3.0, 9.0, 1.5)});
  const std::vector<std::pair<int, int>> were = rrtx.obstacles().blocked();
  ASSERT_EQ(rrtx.replan(PlanningProblem{robot, kGoal, 5.0}, gone, Termination{1000}),
            PlannerStatus::kSolved);
  EXPECT_TRUE(rrtx.obstacles().blocked().empty());
  int kept = 0;  // the others were culled with their node's ball, before or after being freed
  for (const auto& [from, to] : were) {
    if (rrtx.graph().findEdge(from, to) < 0) continue;
    ++kept;
    EXPECT_FALSE(rrtx.graph().blocked(from, to));
  }
  EXPECT_GT(kept, 0);
  EXPECT_GE(rrtx.lastReport().update.freed, kept);
  EXPECT_LT(length(rrtx.path()), straight - 1.0) << "from 2 m on, straight on again";
}

TEST(Rrtx, ImprovesThePathWhileTheRobotDrivesAndOnlyWithAShorterOne) {
  const World world = emptyWorld();
  std::mt19937_64 rng(7);
  Rrtx rrtx(PlannerParams{}, 8.0, rng);
  const auto checker = checkerWith(world, {obstacle("far", 8.0, -8.0, 1.0)});
  const PlanningProblem problem{kStart, kGoal, 0.0};
  // A small first plan leaves room to improve; each improvement draws a hundredth of 2000.
  ASSERT_EQ(rrtx.replan(problem, checker, Termination{200}), PlannerStatus::kSolved);
  double best = length(rrtx.path());
  const double first = best;
  int improved = 0;
  for (int cycle = 0; cycle < 200; ++cycle) {
    if (!rrtx.improve(problem, checker, Termination{2000}, best)) continue;
    ++improved;
    EXPECT_LT(length(rrtx.path()), best);
    ASSERT_TRUE(freeAllTheWay(*checker, rrtx.path(), 0.0));
    best = length(rrtx.path());
  }
  EXPECT_GT(improved, 0);
  EXPECT_LT(best, first);
  EXPECT_LT(best, 16.0 * 1.2) << "within a fifth of the straight line";
  // Nothing to beat: no path is handed out, and the one kept stays.
  EXPECT_FALSE(rrtx.improve(problem, checker, Termination{2000}, 0.0));
  EXPECT_EQ(length(rrtx.path()), best);
  // Another goal is replan's, not improve's.
  EXPECT_FALSE(rrtx.improve(PlanningProblem{kStart, Point2{0.0, 5.0}, 0.0}, checker,
                            Termination{2000}, 1e9));
}

TEST(Rrtx, TheGraphStaysWithinItsCap) {
  const World world = emptyWorld();
  std::mt19937_64 rng(2);
  Rrtx rrtx(PlannerParams{}, 8.0, rng);
  const auto checker = checkerWith(world, {});
  const Termination budget{100};
  ASSERT_EQ(rrtx.replan(PlanningProblem{kStart, kGoal, 0.0}, checker, budget),
            PlannerStatus::kSolved);
  for (int cycle = 0; cycle < 300; ++cycle) {
    rrtx.improve(PlanningProblem{kStart, kGoal, 0.0}, checker, budget, 0.0);
    rrtx.replan(PlanningProblem{kStart, kGoal, 0.0}, checker, budget);
  }
  EXPECT_LE(rrtx.graph().size(), Rrtx::kMaxGraphBudgets * budget.iterations);
  EXPECT_GT(rrtx.graph().size(), 2 * budget.iterations) << "it grew until then";
  EXPECT_EQ(rrtx.lastSamples(), 0) << "a full graph draws no samples";
}
