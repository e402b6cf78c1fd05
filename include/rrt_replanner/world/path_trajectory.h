// The exact motion of a world file's moving obstacle: constant speed along a polyline, heading
// along the direction of travel (doc/design.md, "World file").
//
// - loop: the polyline is closed (last point back to the first) and driven round and round.
// - patrol: driven to the last point and back, and again; on the way back the obstacle drives
//   backwards, keeping the heading it had (a Husky reverses rather than turning round).
// At a corner the heading changes instantly; the checker treats that instant conservatively.
#pragma once

#include <string>
#include <vector>

#include "rrt_replanner/world/trajectory.h"

namespace rrt_replanner {

enum class PathMode { kLoop, kPatrol };

class PathTrajectory : public Trajectory {
 public:
  // Throws std::invalid_argument (message names the problem) for fewer than two points, a
  // zero-length segment, a non-finite point, a speed that is not positive and finite, or a
  // segment whose time at that speed is not (it overflows or rounds to zero).
  PathTrajectory(std::vector<Point2> path, PathMode mode, double speed);

  Pose2 pose(double t) const override;
  void breakpoints(double t0, double t1, std::vector<double>& out) const override;

  // Time for one full cycle (loop: once round; patrol: there and back).
  double period() const { return period_; }

 private:
  struct Segment {
    Point2 from;
    Point2 to;
    double yaw{0.0};         // heading while driving this segment
    double start_time{0.0};  // within one period
    double duration{0.0};
  };

  std::vector<Segment> segments_;
  double period_{0.0};
};

}  // namespace rrt_replanner
