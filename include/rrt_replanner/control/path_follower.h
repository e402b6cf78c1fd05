// A skid-steer path follower: turn on the spot towards the path when facing away from it, else
// pure pursuit (Coulter, "Implementation of the Pure Pursuit Path Tracking Algorithm", CMU-RI-TR-
// 92-01, 1992) towards a point a lookahead distance along the path; slow down near the goal and
// when told to (near obstacles); stop inside the goal tolerance. Outputs (v, w) commands within
// the robot's limits.
//
// Pure pursuit cuts the inside of a path's corners. Where that cut is not free, the follower can
// drive the path exactly as the planner checked it instead (kEdges: turn on the spot to the next
// waypoint, then straight), and rollout() predicts what it will drive, for the checker.
#pragma once

#include <vector>

#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

struct FollowerParams {
  double max_linear{1.0};           // m/s (the Husky's limit)
  double max_angular{1.5};          // rad/s (2.0)
  double lookahead{0.8};            // m
  double turn_in_place_above{0.6};  // rad of heading error
  double angular_gain{2.5};         // rad/s per rad, turning on the spot
  double goal_tolerance{0.5};       // m
  double slow_down_distance{1.5};   // m before the goal
  double min_linear{0.15};          // m/s, so that the goal is reached
  double edge_turn_above{0.05};     // rad of heading error: turn on the spot (kEdges)
  double edge_braking{2.0};         // m/s^2 before a waypoint (kEdges), below the robot's limit
  // The robot's acceleration limits (the Husky's velocity controller), for rollout().
  double max_linear_accel{3.0};   // m/s^2
  double max_angular_accel{6.0};  // rad/s^2
};

enum class Following {
  kPursuit,  // pure pursuit towards the lookahead point: smooth, cuts corners
  kEdges,    // to each waypoint in turn, turning on the spot first: the edges the planner checked
};

struct FollowerCommand {
  double linear{0.0};
  double angular{0.0};
  bool reached{false};
};

class PathFollower {
 public:
  explicit PathFollower(const FollowerParams& params = {});
  const FollowerParams& params() const { return params_; }

  // A new path (start first); following restarts at its beginning.
  void setPath(const std::vector<Pose2>& path);
  const std::vector<Pose2>& path() const { return path_; }
  // The command for the robot at `pose`; speed_scale in [0, 1] slows it (near obstacles).
  FollowerCommand update(const Pose2& pose, double speed_scale = 1.0,
                         Following mode = Following::kPursuit);
  // The index of the path segment the robot is on (it only moves forward).
  size_t segment() const { return segment_; }

 private:
  Point2 lookaheadPoint(const Pose2& pose);
  // Moves segment_ forward to the segment closest to `pose`.
  void advance(const Pose2& pose);

  FollowerParams params_;
  std::vector<Pose2> path_;
  size_t segment_{0};
};

// The poses a follower (copied: the caller's does not move) drives from `pose`, moving at
// `velocity` (linear, angular), in `duration` seconds at full speed: a unicycle that reaches each
// command within the acceleration limits, integrated every `step` seconds. poses[0] is `pose`, the
// last one where it stands still at the end of the path, or where the time ends.
std::vector<Pose2> rollout(PathFollower follower, const Pose2& pose,
                           const FollowerCommand& velocity, double duration, double step,
                           Following mode = Following::kPursuit);

}  // namespace rrt_replanner
