#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

double wrapAngle(const double angle) {
  // Most angles are at most one turn away: no fmod for them.
  if (angle >= -M_PI && angle < M_PI) return angle;
  if (angle >= M_PI && angle < 3.0 * M_PI) {
    const double wrapped = angle - 2.0 * M_PI;
    if (wrapped >= -M_PI && wrapped < M_PI) return wrapped;
  }
  if (angle < -M_PI && angle >= -3.0 * M_PI) {
    const double wrapped = angle + 2.0 * M_PI;
    if (wrapped >= -M_PI && wrapped < M_PI) return wrapped;
  }
  const double two_pi = 2.0 * M_PI;
  double wrapped = std::fmod(angle + M_PI, two_pi);
  if (wrapped < 0.0) wrapped += two_pi;
  // fmod can return exactly two_pi after the correction above through rounding.
  if (wrapped >= two_pi) wrapped -= two_pi;
  return wrapped - M_PI;
}

double shortestRotation(const double from, const double to) { return wrapAngle(to - from); }

}  // namespace rrt_replanner
