// A prediction: an obstacle seen at `position` at time t0 moving at constant `velocity`
// (position linear in t, no breakpoints), heading along the velocity (or `yaw` when still).
#pragma once

#include <cmath>
#include <vector>

#include "rrt_replanner/world/trajectory.h"

namespace rrt_replanner {

class ConstantVelocityTrajectory : public Trajectory {
 public:
  ConstantVelocityTrajectory(const Point2& position, const Point2& velocity, double t0,
                             double still_yaw = 0.0)
      : position_(position), velocity_(velocity), t0_(t0), yaw_(still_yaw) {
    if (std::hypot(velocity.x, velocity.y) > 1e-3) yaw_ = std::atan2(velocity.y, velocity.x);
  }

  Pose2 pose(const double t) const override {
    return Pose2{position_.x + velocity_.x * (t - t0_), position_.y + velocity_.y * (t - t0_),
                 yaw_};
  }
  void breakpoints(double, double, std::vector<double>&) const override {}

 private:
  Point2 position_;
  Point2 velocity_;
  double t0_;
  double yaw_;
};

}  // namespace rrt_replanner
