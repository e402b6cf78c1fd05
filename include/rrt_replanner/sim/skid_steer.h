// Skid-steer drive and wheel odometry, as the Husky's controller does them: a (v, w) command is
// limited in speed and acceleration, stops after a timeout, and becomes left and right wheel
// speeds through an effective track (the real track times a wheel separation multiplier, 1.875
// in the Husky's control configuration: skidding wheels turn the robot less than ideal ones).
// Odometry integrates the wheel speeds with the same effective track, and drifts as a real
// robot's does. Plain math: no ODE here.
#pragma once

#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

struct DriveLimits {
  double max_linear{1.0};         // m/s
  double max_angular{2.0};        // rad/s
  double max_linear_accel{3.0};   // m/s^2
  double max_angular_accel{6.0};  // rad/s^2
  double command_timeout{0.25};   // s: an older command stops the robot
  double wheel_separation_multiplier{1.875};
};

struct WheelSpeeds {
  double left{0.0};   // rad/s
  double right{0.0};  // rad/s
};

class SkidSteerDrive {
 public:
  SkidSteerDrive(double track, double wheel_radius, const DriveLimits& limits);

  // A new command at time `now`. Returns false (and keeps the old one) for non-finite input.
  bool command(double linear, double angular, double now);
  // The wheel speeds to apply over the next dt, after limits, ramps and the timeout.
  WheelSpeeds update(double now, double dt);
  void stop();

  double linear() const { return linear_; }
  double angular() const { return angular_; }
  double effectiveTrack() const { return track_ * limits_.wheel_separation_multiplier; }
  double wheelRadius() const { return radius_; }

 private:
  double track_;
  double radius_;
  DriveLimits limits_;
  double target_linear_{0.0}, target_angular_{0.0};
  double command_time_{-1e300};
  double linear_{0.0}, angular_{0.0};  // ramped set points
};

// Dead reckoning from wheel speeds, in the odom frame (starts at the origin).
class WheelOdometry {
 public:
  WheelOdometry(double effective_track, double wheel_radius);
  // Left and right wheel speeds (rad/s, averaged per side) over dt.
  void update(double left, double right, double dt);
  void reset() { pose_ = Pose2{}, linear_ = angular_ = 0.0; }
  const Pose2& pose() const { return pose_; }
  double linear() const { return linear_; }
  double angular() const { return angular_; }

 private:
  double track_;
  double radius_;
  Pose2 pose_;
  double linear_{0.0}, angular_{0.0};
};

}  // namespace rrt_replanner
