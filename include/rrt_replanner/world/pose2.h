// A planar pose (REP 103: x forward, y left, yaw counter-clockwise from +x) and angle helpers.
#pragma once

#include <cmath>

namespace rrt_replanner {

struct Point2 {
  double x{0.0};
  double y{0.0};
};

struct Pose2 {
  double x{0.0};
  double y{0.0};
  double yaw{0.0};
};

// Wraps an angle to [-pi, pi).
double wrapAngle(double angle);

// Signed shortest rotation from `from` to `to`, in [-pi, pi).
double shortestRotation(double from, double to);

// Length of (x, y). std::hypot guards against overflow and underflow at several times the cost;
// our coordinates are metres, far from either, and this sits in the checker's inner loops.
inline double norm(const double x, const double y) { return std::sqrt(x * x + y * y); }

// `p` expressed in `frame`; the yaw is not wrapped, so that differences of yaws stay signed
// rotations.
inline Pose2 inFrame(const Pose2& frame, const Pose2& p) {
  const double c = std::cos(frame.yaw);
  const double s = std::sin(frame.yaw);
  const double dx = p.x - frame.x;
  const double dy = p.y - frame.y;
  return Pose2{c * dx + s * dy, -s * dx + c * dy, p.yaw - frame.yaw};
}

inline bool isFinite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}

}  // namespace rrt_replanner
