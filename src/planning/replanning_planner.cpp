#include "rrt_replanner/planning/replanning_planner.h"

#include <stdexcept>

#include "rrt_replanner/planning/dynamic_rrt.h"
#include "rrt_replanner/planning/modified_rrt_star.h"

namespace rrt_replanner {

std::vector<std::string> replanningPlannerNames() {
  return {"modified_rrt_star", "modified_informed_rrt_star", "drrt"};
}

std::unique_ptr<ReplanningPlanner> makeReplanningPlanner(const std::string& algorithm,
                                                         const PlannerParams& params,
                                                         const double horizon,
                                                         std::mt19937_64& rng) {
  if (algorithm == "modified_rrt_star") {
    return std::make_unique<ModifiedRrtStar>("rrt_star", params, rng);
  }
  if (algorithm == "modified_informed_rrt_star") {
    return std::make_unique<ModifiedRrtStar>("informed_rrt_star", params, rng);
  }
  if (algorithm == "drrt") return std::make_unique<DynamicRrt>(params, horizon, rng);
  std::string known;
  for (const std::string& name : replanningPlannerNames()) {
    known += (known.empty() ? "" : ", ") + name;
  }
  throw std::invalid_argument("unknown replanning algorithm '" + algorithm + "' (known: " + known +
                              ")");
}

}  // namespace rrt_replanner
