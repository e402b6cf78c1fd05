#include "rrt_replanner/planning/rrt.h"

namespace rrt_replanner {

void Rrt::iterate() {
  const Point2 target = sample();
  const int nearest = tree_.nearest(target);
  const Pose2 to = steer(tree_.node(nearest).pose, target, params().step_length);
  if (planarDistance(tree_.node(nearest).pose, to) <= 1e-9) return;  // a node already
  if (!edgeChecks(false).edgeFreeUnder(nearest, to)) return;
  noteNode(tree_.addNode(to, nearest));
}

}  // namespace rrt_replanner
