#include "rrt_replanner/sim/obstacle_driver.h"

#include <algorithm>
#include <cmath>

namespace rrt_replanner {

KinematicDriver::KinematicDriver(Vehicle& vehicle, const Trajectory& trajectory)
    : vehicle_(vehicle), trajectory_(trajectory) {}

void KinematicDriver::drive(const double time, const double dt) {
  const Pose2 now = trajectory_.pose(time);
  const Pose2 next = trajectory_.pose(time + dt);
  // Heading jumps at the path's corners happen between steps: no spin in the velocity.
  vehicle_.setKinematic(now, PlanarTwist{(next.x - now.x) / dt, (next.y - now.y) / dt, 0.0});
}

void KinematicDriver::reset() { vehicle_.reset(trajectory_.pose(0.0)); }

WheelDriver::WheelDriver(Vehicle& vehicle, const Trajectory& trajectory, const DriveLimits& limits,
                         const double motor_torque, const TrackingGains& gains)
    : vehicle_(vehicle),
      trajectory_(trajectory),
      drive_(vehicle.model().track(), vehicle.model().wheels[0].radius, limits),
      motor_torque_(motor_torque),
      gains_(gains) {}

void WheelDriver::drive(const double time, const double dt) {
  // No speed while the heading is off by more than 90 degrees: at a corner the obstacle turns on
  // the spot first, then catches up.
  const Pose2 now = trajectory_.pose(time);
  const Pose2 next = trajectory_.pose(time + dt);
  const Pose2 at = vehicle_.pose();
  const Transform2 obstacle(at);
  // In the obstacle's frame: the error along the track (x) and across it (y), and the path's speed.
  const Point2 error = obstacle.applyInverse(Point2{now.x, now.y});
  const Point2 velocity{(next.x - now.x) / dt, (next.y - now.y) / dt};
  const double along = obstacle.rotation.unrotate(velocity).x;  // < 0 on a patrol's way back
  const double heading_error = shortestRotation(at.yaw, now.yaw);
  const double direction = along >= 0.0 ? 1.0 : -1.0;
  const double alignment = std::max(0.0, std::cos(heading_error));
  const double linear = alignment * (along + gains_.along * error.x);
  const double angular = gains_.heading * heading_error + gains_.cross * direction * error.y;
  drive_.command(linear, angular, time);
  vehicle_.applyWheelSpeeds(drive_.update(time, dt), motor_torque_);
}

void WheelDriver::reset() {
  vehicle_.reset(trajectory_.pose(0.0));
  vehicle_.applyWheelSpeeds(WheelSpeeds{}, motor_torque_);
  drive_.stop();
  drive_.update(0.0, 1e9);  // ramps back to zero at once
}

std::unique_ptr<ObstacleDriver> makeObstacleDriver(const MovingObstacle& obstacle, Vehicle& vehicle,
                                                   const DriveLimits& limits,
                                                   const double motor_torque) {
  if (obstacle.drive == DriveMode::kWheels) {
    return std::make_unique<WheelDriver>(vehicle, *obstacle.trajectory, limits, motor_torque);
  }
  return std::make_unique<KinematicDriver>(vehicle, *obstacle.trajectory);
}

}  // namespace rrt_replanner
