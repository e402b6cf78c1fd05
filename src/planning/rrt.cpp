#include "rrt_replanner/planning/rrt.h"

namespace rrt_replanner {

void Rrt::iterate() {
  int nearest = -1;
  Pose2 to;
  if (!sampleAndSteer(nearest, to)) return;
  if (!edgeFree(nearest, to)) return;
  noteNode(tree_.addNode(to, nearest));
}

}  // namespace rrt_replanner
