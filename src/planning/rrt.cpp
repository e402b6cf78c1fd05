#include "rrt_replanner/planning/rrt.h"

#include "rrt_replanner/planning/tree_extension.h"

namespace rrt_replanner {

void Rrt::iterate() {
  const Point2 target = sample();
  // New poses in collision are dropped before any edge: a blocked step looks for a detour.
  const StartTreeChecks checks = edgeChecks(true);
  extendTowards(tree_, target,
                Growth{params().step_length, params().search_radius, checks,
                       [this](const int n) { noteNode(n); }});
}

}  // namespace rrt_replanner
