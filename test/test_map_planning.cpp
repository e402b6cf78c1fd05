// Planning on a map: the report world rasterised at 0.05 m plans as the world file does (the
// optimum reference, and RRT* over fixed seeds), and no plan on the map touches an occupied cell
// by the oracle's independent check against the cells themselves.
#include <gtest/gtest.h>

#include <algorithm>

#include "oracle.h"
#include "rrt_replanner/collision/world_checker.h"
#include "rrt_replanner/planning/optimum.h"
#include "rrt_replanner/planning/planner.h"
#include "rrt_replanner/world/occupancy_grid.h"
#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;

namespace {

const std::string kWorlds = std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/";
constexpr double kResolution = 0.05;
constexpr double kTolerance = 0.02;  // relative difference of costs

World onMap(const World& world, const OccupancyGrid& grid) {
  return withStaticMap(world, staticMapFromGrid(grid, GridRules{}, kMapObstacleHeight));
}

// The occupied cells near the edge, each an obstacle of its own for the oracle.
std::vector<oracle::Obstacle> cellsNear(const OccupancyGrid& grid, const Pose2& a, const Pose2& b,
                                        const double reach) {
  const Box2 around = Box2::around(Point2{a.x, a.y}).including(Point2{b.x, b.y}).grown(reach);
  const auto cell = [&](const double v, const double origin, const int count) {
    return std::clamp(static_cast<int>(std::floor((v - origin) / grid.resolution)), 0, count - 1);
  };
  std::vector<oracle::Obstacle> cells;
  for (int y = cell(around.min_y, grid.origin.y, grid.height);
       y <= cell(around.max_y, grid.origin.y, grid.height); ++y) {
    for (int x = cell(around.min_x, grid.origin.x, grid.width);
         x <= cell(around.max_x, grid.origin.x, grid.width); ++x) {
      if (!GridRules{}.occupied(grid.at(x, y))) continue;
      const Pose2 centre{grid.origin.x + (x + 0.5) * grid.resolution,
                         grid.origin.y + (y + 0.5) * grid.resolution, 0.0};
      cells.push_back(oracle::Obstacle{
          "cell", Footprint::centered(grid.resolution, grid.resolution), nullptr, centre});
    }
  }
  return cells;
}

// Edges of the path that the oracle finds touching an occupied cell (margin 0).
int misses(const std::vector<Pose2>& path, const OccupancyGrid& grid, const World& world) {
  const double reach = world.robot().footprint.circumradius() + grid.resolution;
  int count = 0;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const std::vector<oracle::Obstacle> cells = cellsNear(grid, path[i], path[i + 1], reach);
    count += oracle::check(oracle::Edge{path[i], path[i + 1]}, world.robot().footprint, 0.0, cells,
                           world.arena, 0.005)
                 .collides;
  }
  return count;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

double relativeDifference(const double a, const double b) { return std::abs(a - b) / b; }

}  // namespace

TEST(MapPlanning, TheOptimumReferenceIsTheWorldFilesWithin2Percent) {
  for (const std::string file : {"report_static.yaml", "report.yaml"}) {
    const World world = loadWorld(kWorlds + file);
    const World map = onMap(world, rasterise(world, kResolution));
    const Point2 start{world.robot().start.x, world.robot().start.y};
    const Point2 goal{world.robot().goal.x, world.robot().goal.y};
    const OptimumReference exact =
        optimumReference(world, world.robot().footprint, start, goal, 0.5);
    const OptimumReference on_map = optimumReference(map, map.robot().footprint, start, goal, 0.5);
    ASSERT_TRUE(std::isfinite(on_map.achievable)) << file;
    EXPECT_LE(relativeDifference(on_map.achievable, exact.achievable), kTolerance) << file;
    EXPECT_LE(relativeDifference(on_map.lower_bound, exact.lower_bound), kTolerance) << file;
  }
}

TEST(MapPlanning, RrtStarCostsAreTheWorldFilesWithin2PercentAndTouchNoCell) {
  const World world = loadWorld(kWorlds + "report_static.yaml");
  const OccupancyGrid grid = rasterise(world, kResolution);
  const World map = onMap(world, grid);
  const PlanningProblem problem{world.robot().start,
                                Point2{world.robot().goal.x, world.robot().goal.y}};
  const auto costs = [&](const World& w, const OccupancyGrid* cells) {
    const auto checker = std::make_shared<const MotionChecker>(
        makeWorldChecker(w, CheckerParams{}, WorldObstacles::kStaticOnly));
    std::vector<double> out;
    for (unsigned long seed = 1; seed <= 7; ++seed) {
      std::mt19937_64 rng(seed);
      const auto planner = makePlanner("rrt_star", checker, problem, PlannerParams{}, rng);
      EXPECT_EQ(planner->solve(Termination{4000}), PlannerStatus::kSolved) << seed;
      out.push_back(planner->bestCost());
      if (cells != nullptr) {
        EXPECT_EQ(misses(planner->bestPath(), *cells, w), 0) << seed;
      }
    }
    return out;
  };
  const double exact = median(costs(world, nullptr));
  const double on_map = median(costs(map, &grid));
  RecordProperty("median_cost_world", std::to_string(exact));
  RecordProperty("median_cost_map", std::to_string(on_map));
  EXPECT_LE(relativeDifference(on_map, exact), kTolerance) << on_map << " vs " << exact;
}
