// Narrow passages and long routes: every static planner solves the serpentine and the maze within
// 10,000 iterations, on every seed tried, with a path the independent oracle finds free; the
// bidirectional planners' joined paths, the meeting turn included, are exact under the checker.
#include <gtest/gtest.h>

#include <cmath>

#include "oracle.h"
#include "rrt_replanner/planning/bidirectional_planner.h"
#include "rrt_replanner/planning/optimum.h"
#include "static_world.h"

using namespace rrt_replanner;

namespace {

constexpr long kBudget = 10000;

// Edges of `path` (each driven from its waypoint's yaw, turning on the spot first) that the
// oracle finds colliding.
int oracleCollisions(const StaticWorld& s, const std::vector<Pose2>& path) {
  const std::vector<oracle::Obstacle> obstacles = oracle::obstaclesOf(s.world, false);
  int colliding = 0;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    colliding += oracle::check(oracle::Edge{path[i], path[i + 1]}, s.world.robot().footprint,
                               CheckerParams{}.margin, obstacles, s.world.arena, 0.01)
                     .collides;
  }
  return colliding;
}

// Every static planner on `file`, seeds 0 .. seeds-1: solved within the budget, the path from
// the start into the goal region, free under the checker and the oracle; the optimising planners'
// cost within 5 % of the achievable optimum.
void expectSolvedOnEverySeed(const std::string& file, const int seeds) {
  const StaticWorld s(file);
  const OptimumReference optimum = optimumReference(
      s.world, s.world.robot().footprint.inflated(CheckerParams{}.margin),
      Point2{s.problem.start.x, s.problem.start.y}, s.problem.goal, PlannerParams{}.goal_tolerance);
  for (const std::string& algorithm : staticPlannerNames()) {
    // RRT and RRT-Connect do not optimise: their cost has no bound.
    const bool optimising = algorithm != "rrt" && algorithm != "rrt_connect";
    for (int seed = 0; seed < seeds; ++seed) {
      SCOPED_TRACE(algorithm + " seed " + std::to_string(seed));
      std::mt19937_64 rng(seed);
      auto planner = makePlanner(algorithm, s.checker, s.problem, PlannerParams{}, rng);
      ASSERT_EQ(planner->solve(Termination{kBudget}), PlannerStatus::kSolved);
      if (optimising) {
        EXPECT_LE(planner->bestCost(), 1.05 * optimum.achievable);
      }
      const std::vector<Pose2> path = planner->bestPath();
      ASSERT_GE(path.size(), 2u);
      EXPECT_EQ(path.front().x, s.problem.start.x);
      EXPECT_LE(std::hypot(path.back().x - s.problem.goal.x, path.back().y - s.problem.goal.y),
                PlannerParams{}.goal_tolerance);
      for (size_t i = 0; i + 1 < path.size(); ++i) {
        EXPECT_FALSE(s.checker->checkEdge(path[i], path[i + 1]).collides) << "edge " << i;
      }
      EXPECT_EQ(oracleCollisions(s, path), 0);
    }
  }
}

}  // namespace

TEST(NarrowPassages, EveryStaticPlannerSolvesTheSerpentine) {
  expectSolvedOnEverySeed("serpentine.yaml", 10);
}

TEST(NarrowPassages, EveryStaticPlannerSolvesTheMaze) { expectSolvedOnEverySeed("maze.yaml", 5); }

const std::vector<std::string> kBidirectional{"rrt_connect", "birrt_star"};

TEST(Bidirectional, StatusesForBadProblems) {
  const StaticWorld s("report_static.yaml");
  for (const std::string& algorithm : kBidirectional) {
    SCOPED_TRACE(algorithm);
    std::mt19937_64 rng(1);
    const auto status = [&](const Pose2& start, const Point2& goal) {
      return makePlanner(algorithm, s.checker, PlanningProblem{start, goal}, PlannerParams{}, rng)
          ->solve(Termination{100});
    };
    EXPECT_EQ(status(Pose2{-6, 10, 0}, Point2{12, 12}), PlannerStatus::kStartInCollision);
    EXPECT_EQ(status(Pose2{-12, 12, 0}, Point2{4, 12}), PlannerStatus::kGoalInCollision);
    EXPECT_EQ(status(Pose2{-20, 12, 0}, Point2{12, 12}), PlannerStatus::kOutOfBounds);
    EXPECT_EQ(status(Pose2{NAN, 12, 0}, Point2{12, 12}), PlannerStatus::kInvalidInput);
  }
}

TEST(Bidirectional, JoinedPathsAreFreeWithTheMeetingTurn) {
  // The serpentine's bends: the trees meet in corridors where many turns collide.
  const StaticWorld s("serpentine.yaml");
  for (const std::string& algorithm : kBidirectional) {
    SCOPED_TRACE(algorithm);
    std::mt19937_64 rng(3);
    const auto planner = makePlanner(algorithm, s.checker, s.problem, PlannerParams{}, rng);
    ASSERT_EQ(planner->solve(Termination{kBudget}), PlannerStatus::kSolved);
    const auto* bidirectional = dynamic_cast<const BidirectionalPlanner*>(planner.get());
    ASSERT_NE(bidirectional, nullptr);
    EXPECT_GT(bidirectional->goalTree().size(), 1);
    EXPECT_EQ(bidirectional->goalTree().direction(), TreeDirection::kToRoot);
    const std::vector<Pose2> path = planner->bestPath();
    double length = 0.0;
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      length += planarDistance(path[i], path[i + 1]);
      // The turn on the spot at each waypoint, the meeting one included, then the drive.
      const Pose2 turned{path[i].x, path[i].y, heading(path[i], path[i + 1])};
      EXPECT_FALSE(s.checker->checkStaticEdge(path[i], turned).collides) << "turn at " << i;
      EXPECT_FALSE(s.checker->checkEdge(path[i], path[i + 1]).collides) << "edge " << i;
    }
    EXPECT_NEAR(length, planner->bestCost(), 1e-9);
    EXPECT_EQ(oracleCollisions(s, path), 0);
    planner->clear();
    EXPECT_TRUE(bidirectional->goalTree().empty());
    EXPECT_EQ(planner->iterations(), 0);
  }
}
