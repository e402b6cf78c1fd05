// How the robot moves along an edge (doc/design.md, "Planning problem"): rotate in place from the
// parent's yaw to the edge's direction, drive straight at that heading, and rotate to the child's
// yaw if it differs. Each phase is linear in time in (x, y, yaw), which is what makes the swept
// checks exact (translation) or tightly bounded (rotation).
#pragma once

#include <array>
#include <optional>

#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

// Speeds at which edges are timed: a time-parameterised edge is what the checker tests against
// moving obstacles.
struct EdgeTiming {
  double linear_speed{0.5};   // m/s
  double angular_speed{1.0};  // rad/s
};

// One phase: pose linear in time from `begin` to `end` over [t_begin, t_end]. The yaw of `end`
// is not wrapped, so end.yaw - begin.yaw is the signed rotation.
struct MotionPhase {
  double t_begin{0.0};
  double t_end{0.0};
  Pose2 begin;
  Pose2 end;

  Pose2 at(double t) const;
  double rotation() const { return end.yaw - begin.yaw; }
};

class EdgeMotion {
 public:
  // Natural timing: starts at t0 and takes as long as the speeds in `timing` need.
  EdgeMotion(const Pose2& from, const Pose2& to, double t0, const EdgeTiming& timing);
  // The same path stretched or compressed to [t0, t1]. If from == to, the robot waits there.
  // Throws std::invalid_argument if t1 < t0, or if t1 == t0 for a motion that moves.
  EdgeMotion(const Pose2& from, const Pose2& to, double t0, double t1, const EdgeTiming& timing);

  // Driving straight along from.yaw by `distance` (negative: backing) over [t0, t1], the yaw kept:
  // the one motion that is not an edge (recovery manoeuvres). Throws unless t1 > t0.
  static EdgeMotion straight(const Pose2& from, double distance, double t0, double t1);

  // Time the motion takes at the given speeds.
  static double naturalDuration(const Pose2& from, const Pose2& to, const EdgeTiming& timing);

  int phaseCount() const { return count_; }
  const MotionPhase& phase(int i) const { return phases_[i]; }
  double t0() const { return phases_[0].t_begin; }
  double t1() const { return phases_[count_ - 1].t_end; }
  Pose2 at(double t) const;

 private:
  EdgeMotion() = default;
  // The phases over [t0, t1], or over the natural duration from t0 without t1 (the shape of the
  // motion, its atan2 among others, computed once for both).
  void build(const Pose2& from, const Pose2& to, double t0, std::optional<double> t1,
             const EdgeTiming& timing);

  std::array<MotionPhase, 3> phases_{};
  int count_{0};
};

}  // namespace rrt_replanner
