#include "rrt_replanner/planning/rrt_star.h"

namespace rrt_replanner {

RrtStar::RrtStar(std::shared_ptr<const MotionChecker> checker, const PlanningProblem& problem,
                 const PlannerParams& params, std::mt19937_64& rng)
    : TreePlanner(std::move(checker), problem, params, rng),
      // The report checks CollisionFree(x_nearest, x_new) first; lazily, the cheaper candidates
      // are tried first and the nearest node's edge only when none of them is free.
      step_(params.step_length,
            params.informed ? NearestRule::kCheckedLast : NearestRule::kCheckedFirst) {}

void RrtStar::iterate() {
  const Point2 target = sample();
  // Lazily, a new pose that is itself in collision is dropped before any edge.
  const int added =
      step_.extend(tree_, target, searchRadius(), edgeChecks(params().informed), edgeChecks(true));
  if (added >= 0) noteNode(added);
}

double RrtStar::searchRadius() const {
  if (!params().shrinking_radius) return params().search_radius;
  // Informed sampling raises the density where samples fall: the measure is that of the region
  // sampled, the ellipse once there is one.
  return shrinkingRadius(params(), samplingMeasure(), tree_.size());
}

}  // namespace rrt_replanner
