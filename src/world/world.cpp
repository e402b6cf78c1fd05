#include "rrt_replanner/world/world.h"

#include <cmath>

namespace rrt_replanner {

std::vector<OrientedBox> Arena::walls() const {
  const double hx = 0.5 * size_x;
  const double hy = 0.5 * size_y;
  const double t = wall_thickness;
  const double h = wall_height;
  return {
      OrientedBox{"wall_north", Pose2{0.0, hy + 0.5 * t, 0.0}, size_x + 2.0 * t, t, h},
      OrientedBox{"wall_south", Pose2{0.0, -hy - 0.5 * t, 0.0}, size_x + 2.0 * t, t, h},
      OrientedBox{"wall_east", Pose2{hx + 0.5 * t, 0.0, 0.0}, t, size_y, h},
      OrientedBox{"wall_west", Pose2{-hx - 0.5 * t, 0.0, 0.0}, t, size_y, h},
  };
}

bool boxContains(const OrientedBox& box, const Point2& p) {
  const double dx = p.x - box.center.x;
  const double dy = p.y - box.center.y;
  const double c = std::cos(box.center.yaw);
  const double s = std::sin(box.center.yaw);
  const double local_x = c * dx + s * dy;
  const double local_y = -s * dx + c * dy;
  return std::abs(local_x) <= 0.5 * box.size_x && std::abs(local_y) <= 0.5 * box.size_y;
}

}  // namespace rrt_replanner
