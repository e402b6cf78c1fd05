#include "rrt_replanner/world/input_resolution.h"

#include <cmath>
#include <cstdint>

namespace rrt_replanner {
namespace {

double rounded(const double value) { return std::round(value / kPoseResolution) * kPoseResolution; }

}  // namespace

Pose2 atInputResolution(const Pose2& pose) {
  double yaw = rounded(wrapAngle(pose.yaw));
  // -pi and pi are one heading: one grid point for both, whichever way it was wrapped.
  if (yaw > M_PI || yaw < -M_PI) yaw = -rounded(M_PI);
  return Pose2{rounded(pose.x), rounded(pose.y), yaw};
}

double atStampResolution(const double seconds) {
  const std::int64_t nanoseconds = std::llround(seconds * 1e9);
  const std::int64_t whole =
      nanoseconds >= 0 ? nanoseconds / 1000000000 : -((-nanoseconds + 999999999) / 1000000000);
  const std::int64_t rest = nanoseconds - whole * 1000000000;
  return static_cast<double>(whole) + 1e-9 * static_cast<double>(rest);
}

}  // namespace rrt_replanner
