// A world of the package with its walls and blocks in a checker, and its start and goal as a
// planning problem: what the static planners' tests plan on.
#pragma once

#include <memory>
#include <string>

#include "rrt_replanner/collision/world_checker.h"
#include "rrt_replanner/planning/planner.h"
#include "rrt_replanner/world/world_loader.h"

namespace rrt_replanner {

inline const std::string kWorlds = std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/";

struct StaticWorld {
  World world;
  std::shared_ptr<const MotionChecker> checker;
  PlanningProblem problem;
  explicit StaticWorld(const std::string& file) : world(loadWorld(kWorlds + file)) {
    checker = std::make_shared<const MotionChecker>(
        makeWorldChecker(world, CheckerParams{}, WorldObstacles::kStaticOnly));
    problem =
        PlanningProblem{world.robot().start, Point2{world.robot().goal.x, world.robot().goal.y}};
  }
};

}  // namespace rrt_replanner
