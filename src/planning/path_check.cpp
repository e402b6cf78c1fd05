#include "rrt_replanner/planning/path_check.h"

namespace rrt_replanner {

PathContact firstContactOnPath(const MotionChecker& checker, const Pose2& pose, const double now,
                               const std::vector<Pose2>& waypoints, const size_t first,
                               const double horizon) {
  PathContact contact;
  Pose2 from = pose;
  double t = now;
  for (size_t i = first; i < waypoints.size() && t < now + horizon; ++i) {
    contact.result = checker.checkEdge(from, waypoints[i], t);
    if (contact.result.collides) {
      contact.waypoint = static_cast<int>(i);
      return contact;
    }
    t += checker.edgeDuration(from, waypoints[i]);
    from = waypoints[i];
  }
  contact.result = CheckResult{};
  return contact;
}

}  // namespace rrt_replanner
