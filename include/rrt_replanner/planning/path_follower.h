// A skid-steer path follower: turn on the spot towards the path when facing away from it, else
// pure pursuit (Coulter, "Implementation of the Pure Pursuit Path Tracking Algorithm", CMU-RI-TR-
// 92-01, 1992) towards a point a lookahead distance along the path; slow down near the goal and
// when told to (near obstacles); stop inside the goal tolerance. Outputs (v, w) commands within
// the robot's limits.
#pragma once

#include <vector>

#include "rrt_replanner/world/pose2.h"

namespace rrt_replanner {

struct FollowerParams {
  double max_linear{0.8};           // m/s (the Husky's limit is 1.0)
  double max_angular{1.5};          // rad/s (2.0)
  double lookahead{0.8};            // m
  double turn_in_place_above{0.6};  // rad of heading error
  double angular_gain{2.5};         // rad/s per rad, turning on the spot
  double goal_tolerance{0.5};       // m
  double slow_down_distance{1.5};   // m before the goal
  double min_linear{0.15};          // m/s, so that the goal is reached
};

struct FollowerCommand {
  double linear{0.0};
  double angular{0.0};
  bool reached{false};
};

class PathFollower {
 public:
  explicit PathFollower(const FollowerParams& params = {});

  // A new path (start first); following restarts at its beginning.
  void setPath(const std::vector<Pose2>& path);
  const std::vector<Pose2>& path() const { return path_; }
  // The command for the robot at `pose`; speed_scale in [0, 1] slows it (near obstacles).
  FollowerCommand update(const Pose2& pose, double speed_scale = 1.0);
  // The index of the path segment the robot is on (it only moves forward).
  size_t segment() const { return segment_; }

 private:
  Point2 lookaheadPoint(const Pose2& pose);

  FollowerParams params_;
  std::vector<Pose2> path_;
  size_t segment_{0};
};

}  // namespace rrt_replanner
