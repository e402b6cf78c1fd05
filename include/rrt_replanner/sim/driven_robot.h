// One controllable robot of the simulation: its Vehicle, the skid-steer drive that its (v, w)
// commands go through, its wheel odometry, and its Laser, which sees every geom but those of the
// robot carrying it (the other robots among them, as the moving obstacles).
#pragma once

#include <ode/ode.h>

#include <Eigen/Geometry>
#include <vector>

#include "rrt_replanner/sim/laser.h"
#include "rrt_replanner/sim/skid_steer.h"
#include "rrt_replanner/sim/vehicle.h"
#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

class DrivenRobot {
 public:
  // `vehicle` (driven, its geoms tagged with owner `owner`) must outlive the robot; the laser casts
  // against the geoms of `spaces`. Throws std::invalid_argument for bad laser parameters.
  DrivenRobot(Vehicle& vehicle, int owner, const LaserParams& laser, const DriveLimits& limits,
              std::vector<dSpaceID> spaces);

  // A (v, w) command at sim time `now`. False (ignored) when not finite.
  bool command(double linear, double angular, double now) {
    return drive_.command(linear, angular, now);
  }
  // Before the physics step from `now` over dt: the motors' set points.
  void applyDrive(double now, double dt, double motor_torque);
  // After the physics step of dt: dead reckoning from the wheels' rates.
  void updateOdometry(double dt);
  // Back at `start`, at rest, the command dropped and the odometry at its origin.
  void reset(const Pose2& start, double motor_torque);

  // One scan from the laser's pose now: ranges in rays' order.
  const std::vector<float>& scan();
  // The laser link in base_link (the URDF's `laser` link; 0.2 m above base_link without one).
  Eigen::Isometry3d laserInBase() const;

  const Vehicle& vehicle() const { return vehicle_; }
  const WheelOdometry& odometry() const { return odometry_; }
  const LaserParams& laser() const { return laser_.params(); }

 private:
  Vehicle& vehicle_;
  SkidSteerDrive drive_;
  WheelOdometry odometry_;
  Laser laser_;
};

}  // namespace rrt_replanner
