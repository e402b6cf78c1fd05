#include "rrt_replanner/collision/swept_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rrt_replanner {

double firstContact(const Box2& robot, const double robot_radius, const Pose2& qa, const double ta,
                    const Pose2& qb, const double tb, const Box2& obstacle,
                    const SweepSettings& settings) {
  constexpr double kFree = std::numeric_limits<double>::quiet_NaN();
  const bool stationary = qa.x == qb.x && qa.y == qb.y && qa.yaw == qb.yaw;
  const double rotation = std::abs(qb.yaw - qa.yaw);

  std::array<Point2, 8> points{};
  const std::array<Point2, 4> a = placedCorners(robot, qa);
  std::copy(a.begin(), a.end(), points.begin());
  int n = 4;
  if (!stationary) {
    if (rotation == 0.0) {  // the same rectangle moved: no second sin and cos
      const double dx = qb.x - qa.x, dy = qb.y - qa.y;
      for (int i = 0; i < 4; ++i) points[4 + i] = Point2{a[i].x + dx, a[i].y + dy};
    } else {
      const std::array<Point2, 4> b = placedCorners(robot, qb);
      std::copy(b.begin(), b.end(), points.begin() + 4);
    }
    n = 8;
  }
  const double inflation = settings.contact_epsilon + robot_radius * rotation * rotation / 8.0;
  // The bounding box of the end positions first: most pieces are told apart by it alone, before
  // any hull is built.
  if (boundsApart(points.data(), n, inflation, obstacle)) return kFree;
  if (rotation == 0.0 && settings.overlaps == &polygonOverlapsRect) {
    // A translation (or standing still): the hull's edges are the rectangle's sides and the two
    // lines along the displacement, so its normals are known and the hull need not be built.
    // The rectangle's axes from its placed corners (corner 0 to 1 runs along its x axis).
    const Point2 axes[3] = {{a[1].x - a[0].x, a[1].y - a[0].y},
                            {a[0].y - a[1].y, a[1].x - a[0].x},
                            {qa.y - qb.y, qb.x - qa.x}};
    if (!hullOverlapsRectOnAxes(points.data(), n, axes, stationary ? 2 : 3, inflation, obstacle)) {
      return kFree;
    }
  } else {
    std::array<Point2, 8> hull{};
    const int hull_size = n == 4 ? 4 : convexHull(points.data(), n, hull.data());
    const Point2* polygon = n == 4 ? points.data() : hull.data();
    if (!settings.overlaps(polygon, hull_size, inflation, obstacle)) return kFree;
  }

  // The hull is exact for a translation: the contact is real, only its time is still to be
  // narrowed down. A robot standing still touches from the start.
  if (stationary) return ta;
  if (tb - ta <= settings.time_tolerance && rotation <= settings.max_leaf_rotation) return ta;
  if (!(tb > ta)) return ta;  // an instant: nothing left to split

  const double tm = 0.5 * (ta + tb);
  const Pose2 qm{0.5 * (qa.x + qb.x), 0.5 * (qa.y + qb.y), 0.5 * (qa.yaw + qb.yaw)};
  const double early = firstContact(robot, robot_radius, qa, ta, qm, tm, obstacle, settings);
  if (!std::isnan(early)) return early;
  return firstContact(robot, robot_radius, qm, tm, qb, tb, obstacle, settings);
}

}  // namespace rrt_replanner
