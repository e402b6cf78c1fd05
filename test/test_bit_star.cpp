// BIT*: it solves the report world and the maze with paths the oracle finds free, its cost does
// not rise with more samples, it is deterministic per seed, a time limit pauses a batch's search
// and the next solve() resumes it, and bad parameters are refused.
// (test_planners.cpp runs the contract's common checks over every static planner, BIT* among
// them: statuses for bad problems, a second solve() continuing the first, tree invariants and
// moving obstacles.)
#include <gtest/gtest.h>

#include <cmath>

#include "oracle.h"
#include "rrt_replanner/collision/world_checker.h"
#include "rrt_replanner/planning/bit_star.h"
#include "rrt_replanner/planning/optimum.h"
#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;

namespace {

const std::string kWorlds = std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/";

struct Setting {
  World world;
  CheckerParams checker_params;
  std::shared_ptr<const MotionChecker> checker;
  PlanningProblem problem;
  explicit Setting(const std::string& file) : world(loadWorld(kWorlds + file)) {
    checker = std::make_shared<const MotionChecker>(
        makeWorldChecker(world, checker_params, WorldObstacles::kStaticOnly));
    problem =
        PlanningProblem{world.robot().start, Point2{world.robot().goal.x, world.robot().goal.y}};
  }
  double achievable() const {
    return optimumReference(world, world.robot().footprint.inflated(checker_params.margin),
                            Point2{problem.start.x, problem.start.y}, problem.goal, 0.5)
        .achievable;
  }
  std::unique_ptr<Planner> planner(std::mt19937_64& rng) const {
    return makePlanner("bit_star", checker, problem, PlannerParams{}, rng);
  }
};

// Edges of the path the oracle finds colliding, with the checker's margin.
int collidingEdges(const Setting& s, const std::vector<Pose2>& path) {
  const std::vector<oracle::Obstacle> obstacles = oracle::obstaclesOf(s.world, false);
  int count = 0;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    count += oracle::check(oracle::Edge{path[i], path[i + 1]}, s.world.robot().footprint,
                           s.checker_params.margin, obstacles, s.world.arena, 0.005)
                 .collides;
  }
  return count;
}

bool samePath(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].yaw != b[i].yaw) return false;
  }
  return true;
}

}  // namespace

TEST(BitStar, SolvesTheReportWorldNearTheOptimumWithAFreePath) {
  for (const std::string file : {"report_static.yaml", "report_static_diagonal.yaml"}) {
    SCOPED_TRACE(file);
    const Setting s(file);
    std::mt19937_64 rng(3);
    auto planner = s.planner(rng);
    ASSERT_EQ(planner->solve(Termination{2000}), PlannerStatus::kSolved);
    EXPECT_LE(planner->bestCost(), 1.02 * s.achievable());
    const std::vector<Pose2> path = planner->bestPath();
    ASSERT_GE(path.size(), 2u);
    EXPECT_EQ(collidingEdges(s, path), 0);
  }
}

TEST(BitStar, SolvesTheMazeWithin5PercentOfTheOptimum) {
  const Setting s("maze.yaml");
  std::mt19937_64 rng(1);
  auto planner = s.planner(rng);
  ASSERT_EQ(planner->solve(Termination{10000}), PlannerStatus::kSolved);
  EXPECT_LE(planner->bestCost(), 1.05 * s.achievable());
  EXPECT_EQ(collidingEdges(s, planner->bestPath()), 0);
}

TEST(BitStar, MoreSamplesNeverCostMore) {
  const Setting s("report_static_diagonal.yaml");
  std::mt19937_64 rng(8);
  auto planner = s.planner(rng);
  double previous = std::numeric_limits<double>::infinity();
  double first = previous;
  for (int round = 0; round < 10; ++round) {
    planner->solve(Termination{200});
    EXPECT_LE(planner->bestCost(), previous);
    previous = planner->bestCost();
    if (std::isinf(first)) first = previous;
  }
  EXPECT_LT(previous, first) << "the informed batches improve on the first solution";
  EXPECT_EQ(planner->iterations(), 2000);
}

TEST(BitStar, SameSeedSamePathOtherSeedsOtherPaths) {
  const Setting s("report_static.yaml");
  std::vector<std::vector<Pose2>> paths;
  for (const unsigned seed : {4u, 4u, 5u}) {
    std::mt19937_64 rng(seed);
    auto planner = s.planner(rng);
    ASSERT_EQ(planner->solve(Termination{1000}), PlannerStatus::kSolved);
    paths.push_back(planner->bestPath());
  }
  EXPECT_TRUE(samePath(paths[0], paths[1]));
  EXPECT_FALSE(samePath(paths[0], paths[2]));
}

TEST(BitStar, ATimeLimitPausesABatchsSearchAndTheNextSolveResumesIt) {
  // One batch of 5000 samples on the maze: its search takes far longer than 2 ms.
  const Setting s("maze.yaml");
  constexpr int kSamples = 5000;
  constexpr int kBatchSize = 3333;  // later batches; the first takes all kSamples
  static_assert(BitStar::firstBatchSize(kBatchSize) == kSamples);
  std::mt19937_64 whole_rng(1), sliced_rng(1);
  BitStar whole(s.checker, s.problem, PlannerParams{}, whole_rng, kBatchSize);
  BitStar sliced(s.checker, s.problem, PlannerParams{}, sliced_rng, kBatchSize);
  ASSERT_EQ(whole.solve(Termination{kSamples}), PlannerStatus::kSolved);
  // Slices that ended with every sample drawn and no solution yet: within the batch's search.
  int paused = 0;
  for (int slice = 0; slice < 1000; ++slice) {
    const PlannerStatus status = sliced.solve(Termination{kSamples - sliced.iterations(), 0.002});
    paused += sliced.iterations() == kSamples && status == PlannerStatus::kNoSolutionYet;
  }
  EXPECT_GT(paused, 0);
  EXPECT_EQ(sliced.iterations(), kSamples);
  EXPECT_EQ(sliced.tree().size(), whole.tree().size());
  EXPECT_EQ(sliced.bestCost(), whole.bestCost());
}

TEST(BitStar, BadParametersAreRefused) {
  const Setting s("report_static.yaml");
  std::mt19937_64 rng(1);
  PlannerParams bad;
  bad.rewire_factor = 0.0;
  EXPECT_THROW(makePlanner("bit_star", s.checker, s.problem, bad, rng), std::invalid_argument);
  PlannerParams bias;  // not used by BIT*, but still the caller's mistake
  bias.goal_bias = 1.0;
  EXPECT_THROW(makePlanner("bit_star", s.checker, s.problem, bias, rng), std::invalid_argument);
  EXPECT_THROW(BitStar(s.checker, s.problem, PlannerParams{}, rng, 0), std::invalid_argument);
}
