#include "static_planning.h"

#include "rrt_replanner/collision/world_checker.h"
#include "rrt_replanner/world/world_loader.h"

namespace rrt_replanner::experiment {

std::set<std::string> staticPlanningOptions() {
  return {"world",         "start",     "goal",           "margin",       "step-length",
          "search-radius", "goal-bias", "goal-tolerance", "rewire-factor"};
}

StaticPlanning::StaticPlanning(const Arguments& arguments)
    : world(loadWorld(arguments.text("world"))) {
  checker_params.margin = arguments.number("margin", checker_params.margin);
  if (checker_params.margin < 0.0) throw UsageError("--margin must be >= 0");
  checker = std::make_shared<const MotionChecker>(
      makeWorldChecker(world, checker_params, WorldObstacles::kStaticOnly));
  problem.start = arguments.has("start") ? arguments.pose("start") : world.robot().start;
  if (arguments.has("goal")) {
    const std::vector<double> g = arguments.numbers("goal", 3);
    problem.goal = Point2{g[0], g[1]};
  } else {
    problem.goal = Point2{world.robot().goal.x, world.robot().goal.y};
  }
  params.step_length = arguments.number("step-length", params.step_length);
  params.search_radius = arguments.number("search-radius", params.search_radius);
  params.goal_bias = arguments.number("goal-bias", params.goal_bias);
  params.goal_tolerance = arguments.number("goal-tolerance", params.goal_tolerance);
  params.rewire_factor = arguments.number("rewire-factor", params.rewire_factor);
  try {
    params.validate();
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
}

OptimumReference StaticPlanning::optimum() const {
  return optimumReference(world, world.robot().footprint.inflated(checker_params.margin),
                          Point2{problem.start.x, problem.start.y}, problem.goal,
                          params.goal_tolerance);
}

long integerOption(const Arguments& arguments, const std::string& name, const long fallback,
                   const long minimum) {
  if (!arguments.has(name)) return fallback;
  const double value = arguments.number(name);
  if (!(value >= static_cast<double>(minimum) && value < 9e15) ||
      value != static_cast<double>(static_cast<long>(value))) {
    throw UsageError("--" + name + " must be an integer >= " + std::to_string(minimum) + ", got '" +
                     arguments.text(name) + "'");
  }
  return static_cast<long>(value);
}

}  // namespace rrt_replanner::experiment
