#include "rrt_replanner/planning/rrt.h"

namespace rrt_replanner {

void Rrt::iterate() {
  const Point2 target = sample();
  const int nearest = tree_.nearest(target);
  const Pose2& from = tree_.node(nearest).pose;
  const Pose2 to = steer(from, target);
  if (planarDistance(from, to) <= 1e-9) return;  // the sample is a node already
  if (!edgeFree(from, to)) return;
  noteNode(tree_.addNode(to, nearest));
}

}  // namespace rrt_replanner
