#include "rrt_replanner/sim/skid_steer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rrt_replanner {
namespace {

double ramp(const double current, const double target, const double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

}  // namespace

SkidSteerDrive::SkidSteerDrive(const double track, const double wheel_radius,
                               const DriveLimits& limits)
    : track_(track), radius_(wheel_radius), limits_(limits) {
  if (!(track > 0.0 && wheel_radius > 0.0)) {
    throw std::invalid_argument("skid steer needs a positive track and wheel radius");
  }
}

bool SkidSteerDrive::command(const double linear, const double angular, const double now) {
  if (!std::isfinite(linear) || !std::isfinite(angular)) return false;
  target_linear_ = std::clamp(linear, -limits_.max_linear, limits_.max_linear);
  target_angular_ = std::clamp(angular, -limits_.max_angular, limits_.max_angular);
  command_time_ = now;
  return true;
}

void SkidSteerDrive::stop() {
  target_linear_ = target_angular_ = 0.0;
  command_time_ = -1e300;
}

WheelSpeeds SkidSteerDrive::update(const double now, const double dt) {
  const bool fresh = now - command_time_ <= limits_.command_timeout;
  const double v = fresh ? target_linear_ : 0.0;
  const double w = fresh ? target_angular_ : 0.0;
  linear_ = ramp(linear_, v, limits_.max_linear_accel * dt);
  angular_ = ramp(angular_, w, limits_.max_angular_accel * dt);
  const double half = 0.5 * effectiveTrack();
  return WheelSpeeds{(linear_ - angular_ * half) / radius_, (linear_ + angular_ * half) / radius_};
}

WheelOdometry::WheelOdometry(const double effective_track, const double wheel_radius)
    : track_(effective_track), radius_(wheel_radius) {}

void WheelOdometry::update(const double left, const double right, const double dt) {
  linear_ = 0.5 * radius_ * (left + right);
  angular_ = radius_ * (right - left) / track_;
  // Midpoint integration: exact for constant speeds over the step up to second order.
  const double heading = pose_.yaw + 0.5 * angular_ * dt;
  pose_.x += linear_ * std::cos(heading) * dt;
  pose_.y += linear_ * std::sin(heading) * dt;
  pose_.yaw = wrapAngle(pose_.yaw + angular_ * dt);
}

}  // namespace rrt_replanner
