// Where an obstacle is at any time: the motion checker's trajectory source. The world's exact
// `pose(t)` of a moving obstacle is one (PathTrajectory); a tracker's prediction is another.
#pragma once

#include <vector>

#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

class Trajectory {
 public:
  virtual ~Trajectory() = default;

  // Pose at time t (seconds). Between two consecutive breakpoints the position must be linear in
  // t and the heading constant: the motion checker relies on it. At a breakpoint the pose is the
  // one after it (right-continuous); the position is continuous, the heading may jump.
  virtual Pose2 pose(double t) const = 0;

  // Appends, in increasing order, the times strictly inside (t0, t1) where velocity or heading
  // changes.
  virtual void breakpoints(double t0, double t1, std::vector<double>& out) const = 0;
};

}  // namespace rrt_replanner
