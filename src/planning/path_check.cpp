#include "rrt_replanner/planning/path_check.h"

#include <cmath>

namespace rrt_replanner {

PathContact firstContactOnPath(const MotionChecker& checker, const Pose2& pose, const double now,
                               const std::vector<Pose2>& waypoints, const size_t first,
                               const double horizon, const Against against) {
  PathContact contact;
  Pose2 from = pose;
  double t = now;
  for (size_t i = first; i < waypoints.size() && t < now + horizon; ++i) {
    switch (against) {
      case Against::kEverything:
        contact.result = checker.checkEdge(from, waypoints[i], t);
        break;
      case Against::kStatic:
        contact.result = checker.checkStaticEdge(from, waypoints[i]);
        break;
      case Against::kMoving:
        contact.result = checker.checkMovingEdge(from, waypoints[i], t);
        break;
    }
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

std::vector<Pose2> shortcutPath(const MotionChecker& checker, const std::vector<Pose2>& path,
                                const double t0, const double horizon) {
  if (path.size() < 3) return path;
  std::vector<Pose2> result{path.front()};
  double t = t0;
  size_t i = 0;
  while (i + 1 < path.size()) {
    const Pose2& from = result.back();
    // The planner's own edge to the next waypoint, then as far on as straight edges stay free:
    // one check per waypoint skipped and one per waypoint kept (farthest-first would try every
    // pair, and a repair of Dynamic RRT takes less than those checks).
    size_t j = i + 1;
    Pose2 to = path[j];
    for (size_t k = i + 2; k < path.size(); ++k) {
      const Pose2 candidate{path[k].x, path[k].y,
                            std::atan2(path[k].y - from.y, path[k].x - from.x)};
      const bool predicted = t <= t0 + horizon;
      if ((predicted ? checker.checkEdge(from, candidate, t)
                     : checker.checkStaticEdge(from, candidate))
              .collides) {
        break;
      }
      j = k;
      to = candidate;
    }
    t += checker.edgeDuration(from, to);
    result.push_back(to);
    i = j;
  }
  // The planner's edges after a shortcut are driven earlier than it checked them: the whole
  // path again, and the planner's own when that fails.
  const double everything = std::numeric_limits<double>::infinity();
  if (firstContactOnPath(checker, result[0], t0, result, 1, everything).result.collides)
    return path;
  return result;
}

double remainingLength(const Pose2& pose, const std::vector<Pose2>& waypoints, const size_t first) {
  double length = 0.0;
  const Pose2* from = &pose;
  for (size_t i = first; i < waypoints.size(); ++i) {
    length += planarDistance(*from, waypoints[i]);
    from = &waypoints[i];
  }
  return length;
}

}  // namespace rrt_replanner
