// RRT and RRT*: statuses, determinism, continuation, tree invariants, bad parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "rrt_replanner/collision/world_checker.h"
#include "rrt_replanner/planning/planner.h"
#include "rrt_replanner/planning/rrt_star.h"
#include "rrt_replanner/world/world_loader.h"
#include "static_world.h"

using namespace rrt_replanner;

namespace {

void expectTreeInvariants(const Tree& tree, const MotionChecker& checker) {
  ASSERT_FALSE(tree.empty());
  EXPECT_EQ(tree.node(0).parent, -1);
  for (int i = 1; i < tree.size(); ++i) {
    const TreeNode& n = tree.node(i);
    ASSERT_GE(n.parent, 0);
    const TreeNode& p = tree.node(n.parent);
    EXPECT_NEAR(n.cost, p.cost + planarDistance(p.pose, n.pose), 1e-9) << "node " << i;
    // The node's yaw is the heading of its edge, and the edge is free.
    EXPECT_NEAR(std::cos(n.pose.yaw), (n.pose.x - p.pose.x) / planarDistance(p.pose, n.pose), 1e-9);
    EXPECT_NEAR(n.time, p.time + checker.edgeDuration(p.pose, n.pose), 1e-9) << "node " << i;
    EXPECT_FALSE(checker.checkEdge(p.pose, n.pose, p.time).collides) << "edge into node " << i;
    // The parent lists it as a child.
    const auto& siblings = p.children;
    EXPECT_NE(std::find(siblings.begin(), siblings.end(), i), siblings.end());
    // No cycles: walking up reaches the root in fewer than size() steps.
    int steps = 0;
    for (int a = i; a != 0; a = tree.node(a).parent) ASSERT_LT(++steps, tree.size());
  }
}

}  // namespace

TEST(Planners, BadParametersAreRefusedByName) {
  const StaticWorld s("report_static.yaml");
  std::mt19937_64 rng(1);
  for (const auto& [field, value] : std::vector<std::pair<std::string, double>>{
           {"step_length", 0.0}, {"search_radius", -1.0}, {"goal_tolerance", NAN}}) {
    PlannerParams params;
    if (field == "step_length") params.step_length = value;
    if (field == "search_radius") params.search_radius = value;
    if (field == "goal_tolerance") params.goal_tolerance = value;
    try {
      makePlanner("rrt_star", s.checker, s.problem, params, rng);
      FAIL() << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
  PlannerParams bias;
  bias.goal_bias = 1.0;
  EXPECT_THROW(makePlanner("rrt", s.checker, s.problem, bias, rng), std::invalid_argument);
  EXPECT_THROW(makePlanner("bogus", s.checker, s.problem, PlannerParams{}, rng),
               std::invalid_argument);
}

TEST(Planners, StatusesForBadProblems) {
  const StaticWorld s("report_static.yaml");
  std::mt19937_64 rng(1);
  // Every static planner gives the same status.
  const auto status = [&](const Pose2& start, const Point2& goal) {
    std::set<PlannerStatus> statuses;
    for (const std::string& algorithm : staticPlannerNames()) {
      statuses.insert(
          makePlanner(algorithm, s.checker, PlanningProblem{start, goal}, PlannerParams{}, rng)
              ->solve(Termination{100}));
    }
    EXPECT_EQ(statuses.size(), 1u);
    return *statuses.begin();
  };
  EXPECT_EQ(status(Pose2{-6, 10, 0}, Point2{12, 12}), PlannerStatus::kStartInCollision);
  EXPECT_EQ(status(Pose2{-12, 12, 0}, Point2{4, 12}), PlannerStatus::kGoalInCollision);
  EXPECT_EQ(status(Pose2{-20, 12, 0}, Point2{12, 12}), PlannerStatus::kOutOfBounds);
  EXPECT_EQ(status(Pose2{-12, 12, 0}, Point2{12, 40}), PlannerStatus::kOutOfBounds);
  EXPECT_EQ(status(Pose2{NAN, 12, 0}, Point2{12, 12}), PlannerStatus::kInvalidInput);
  // The robot touching the wall at the start.
  EXPECT_EQ(status(Pose2{-14.6, 0, 0}, Point2{12, 12}), PlannerStatus::kStartInCollision);
}

TEST(Planners, UnreachableGoalEndsWithNoSolution) {
  // The narrow gap closed by a big margin: the budget ends, no hang, no solution.
  const World world = loadWorld(kWorlds + "narrow_gap.yaml");
  CheckerParams params;
  params.margin = 0.2;  // 0.685 + 0.4 > 1.0 m gap
  auto checker = std::make_shared<const MotionChecker>(
      makeWorldChecker(world, params, WorldObstacles::kStaticOnly));
  std::mt19937_64 rng(3);
  auto planner =
      makePlanner("rrt_star", checker, PlanningProblem{world.robot().start, Point2{7, 0}},
                  PlannerParams{}, rng);
  EXPECT_EQ(planner->solve(Termination{3000}), PlannerStatus::kNoSolutionYet);
  EXPECT_TRUE(planner->bestPath().empty());
  EXPECT_TRUE(std::isinf(planner->bestCost()));
}

TEST(Planners, SameSeedSamePathBitForBit) {
  const StaticWorld s("report_static.yaml");
  for (const std::string& algorithm : staticPlannerNames()) {
    std::vector<Pose2> paths[2];
    for (auto& path : paths) {
      std::mt19937_64 rng(77);
      auto planner = makePlanner(algorithm, s.checker, s.problem, PlannerParams{}, rng);
      ASSERT_EQ(planner->solve(Termination{1500}), PlannerStatus::kSolved) << algorithm;
      path = planner->bestPath();
    }
    ASSERT_EQ(paths[0].size(), paths[1].size()) << algorithm;
    for (size_t i = 0; i < paths[0].size(); ++i) {
      EXPECT_EQ(paths[0][i].x, paths[1][i].x);
      EXPECT_EQ(paths[0][i].y, paths[1][i].y);
      EXPECT_EQ(paths[0][i].yaw, paths[1][i].yaw);
    }
  }
}

TEST(Planners, SecondSolveContinuesAndClearStartsOver) {
  const StaticWorld s("report_static.yaml");
  for (const std::string& algorithm : staticPlannerNames()) {
    SCOPED_TRACE(algorithm);
    std::mt19937_64 one_rng(5), two_rng(5);
    auto one = makePlanner(algorithm, s.checker, s.problem, PlannerParams{}, one_rng);
    auto two = makePlanner(algorithm, s.checker, s.problem, PlannerParams{}, two_rng);
    one->solve(Termination{2000});
    two->solve(Termination{1200});
    two->solve(Termination{800});
    EXPECT_EQ(two->iterations(), 2000);
    EXPECT_EQ(one->tree().size(), two->tree().size());
    EXPECT_EQ(one->bestCost(), two->bestCost());
    two->clear();
    EXPECT_EQ(two->iterations(), 0);
    EXPECT_TRUE(two->tree().empty());
    EXPECT_EQ(two->solve(Termination{3000}), PlannerStatus::kSolved);
  }
}

TEST(Planners, TreeInvariantsAndMonotoneCost) {
  const StaticWorld s("report_static.yaml");
  for (const std::string& algorithm : staticPlannerNames()) {
    SCOPED_TRACE(algorithm);
    std::mt19937_64 rng(9);
    auto planner = makePlanner(algorithm, s.checker, s.problem, PlannerParams{}, rng);
    double previous = std::numeric_limits<double>::infinity();
    for (int round = 0; round < 10; ++round) {
      planner->solve(Termination{300});
      EXPECT_LE(planner->bestCost(), previous) << "the best cost never increases";
      previous = planner->bestCost();
    }
    expectTreeInvariants(planner->tree(), *s.checker);
    // The path starts at the start, ends in the goal region, and costs what its edges add to.
    const std::vector<Pose2> path = planner->bestPath();
    ASSERT_GE(path.size(), 2u);
    EXPECT_EQ(path.front().x, s.problem.start.x);
    EXPECT_LE(std::hypot(path.back().x - 12.0, path.back().y - 12.0), 0.5);
    double length = 0.0;
    for (size_t i = 1; i < path.size(); ++i) length += planarDistance(path[i - 1], path[i]);
    EXPECT_NEAR(length, planner->bestCost(), 1e-9);
  }
}

TEST(Planners, RrtStarImprovesOnRrt) {
  const StaticWorld s("report_static_diagonal.yaml");
  double rrt = 0.0, star = 0.0;
  for (int seed = 0; seed < 5; ++seed) {
    std::mt19937_64 a(seed), b(seed);
    auto p = makePlanner("rrt", s.checker, s.problem, PlannerParams{}, a);
    auto q = makePlanner("rrt_star", s.checker, s.problem, PlannerParams{}, b);
    p->solve(Termination{3000});
    q->solve(Termination{3000});
    rrt += p->bestCost();
    star += q->bestCost();
  }
  EXPECT_LT(star, 0.9 * rrt);
}

TEST(Planners, PlansAroundMovingObstaclesAtTheTimesItMeetsThem) {
  // report.yaml with its two Huskies' exact trajectories in the checker: every edge is free at
  // the time the robot drives it, starting at t = 20 s.
  const World world = loadWorld(kWorlds + "report.yaml");
  auto checker = std::make_shared<const MotionChecker>(
      makeWorldChecker(world, CheckerParams{}, WorldObstacles::kWithMoving));
  PlanningProblem problem{Pose2{-6.0, 3.0, 0.0}, Point2{6.0, -3.0}, 20.0};
  for (const std::string& algorithm : staticPlannerNames()) {
    SCOPED_TRACE(algorithm);
    std::mt19937_64 rng(4);
    auto planner = makePlanner(algorithm, checker, problem, PlannerParams{}, rng);
    ASSERT_EQ(planner->solve(Termination{3000}), PlannerStatus::kSolved);
    EXPECT_DOUBLE_EQ(planner->tree().node(0).time, 20.0);
    expectTreeInvariants(planner->tree(), *checker);
  }
}
