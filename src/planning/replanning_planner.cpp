#include "rrt_replanner/planning/replanning_planner.h"

#include <stdexcept>

#include "rrt_replanner/planning/dynamic_rrt.h"
#include "rrt_replanner/planning/modified_rrt_star.h"
#include "rrt_replanner/planning/rrtx.h"

namespace rrt_replanner {

std::vector<std::string> replanningPlannerNames() {
  return {"rrt",  "rrt_star", "modified_rrt_star", "modified_informed_rrt_star",
          "drrt", "rrtx",     "modified_bit_star"};
}

std::unique_ptr<ReplanningPlanner> makeReplanningPlanner(const std::string& algorithm,
                                                         const PlannerParams& params,
                                                         const double horizon,
                                                         std::mt19937_64& rng) {
  // "rrt_star" and "modified_rrt_star" are one algorithm: the report's name for RRT* planned
  // again from scratch, and the name a user of the static planners expects.
  if (algorithm == "rrt" || algorithm == "rrt_star" || algorithm == "modified_rrt_star") {
    const std::string inner = algorithm == "rrt" ? "rrt" : "rrt_star";
    return std::make_unique<ModifiedRrtStar>(algorithm, inner, params, rng);
  }
  if (algorithm == "modified_informed_rrt_star") {
    return std::make_unique<ModifiedRrtStar>(algorithm, "informed_rrt_star", params, rng);
  }
  if (algorithm == "modified_bit_star") {
    return std::make_unique<ModifiedRrtStar>(algorithm, "bit_star", params, rng);
  }
  if (algorithm == "drrt") return std::make_unique<DynamicRrt>(params, horizon, rng);
  if (algorithm == "rrtx") return std::make_unique<Rrtx>(params, horizon, rng);
  std::string known;
  for (const std::string& name : replanningPlannerNames()) {
    known += (known.empty() ? "" : ", ") + name;
  }
  throw std::invalid_argument("unknown replanning algorithm '" + algorithm + "' (known: " + known +
                              ")");
}

}  // namespace rrt_replanner
