#include "rrt_replanner/sim/driven_robot.h"

namespace rrt_replanner {
namespace {

SkidSteerDrive driveOf(const Vehicle& vehicle, const DriveLimits& limits) {
  const VehicleModel& model = vehicle.model();
  return SkidSteerDrive(model.track(), model.wheels[0].radius, limits);
}

}  // namespace

DrivenRobot::DrivenRobot(Vehicle& vehicle, const int owner, const LaserParams& laser,
                         const DriveLimits& limits, std::vector<dSpaceID> spaces)
    : vehicle_(vehicle),
      drive_(driveOf(vehicle, limits)),
      odometry_(drive_.effectiveTrack(), drive_.wheelRadius()),
      laser_(laser, std::move(spaces), owner) {}

void DrivenRobot::applyDrive(const double now, const double dt, const double motor_torque) {
  vehicle_.applyWheelSpeeds(drive_.update(now, dt), motor_torque);
}

void DrivenRobot::updateOdometry(const double dt) {
  const std::array<double, 4> rates = vehicle_.wheelRates();
  odometry_.update(0.5 * (rates[0] + rates[2]), 0.5 * (rates[1] + rates[3]), dt);
}

void DrivenRobot::reset(const Pose2& start, const double motor_torque) {
  drive_.stop();
  drive_.update(0.0, 1e9);  // ramps back to zero at once
  odometry_.reset();
  vehicle_.reset(start);
  vehicle_.applyWheelSpeeds(WheelSpeeds{}, motor_torque);
}

const std::vector<float>& DrivenRobot::scan() {
  return laser_.scan(vehicle_.basePose() * laserInBase());
}

Eigen::Isometry3d DrivenRobot::laserInBase() const {
  const auto& laser = vehicle_.model().laser;
  return laser ? *laser : Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.2));
}

}  // namespace rrt_replanner
