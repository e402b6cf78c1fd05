#include "rrt_replanner/world/pose2.h"

namespace rrt_replanner {

double wrapAngle(const double angle) {
  const double two_pi = 2.0 * M_PI;
  double wrapped = std::fmod(angle + M_PI, two_pi);
  if (wrapped < 0.0) wrapped += two_pi;
  // fmod can return exactly two_pi after the correction above through rounding.
  if (wrapped >= two_pi) wrapped -= two_pi;
  return wrapped - M_PI;
}

double shortestRotation(const double from, const double to) { return wrapAngle(to - from); }

}  // namespace rrt_replanner
