#include "rrt_replanner/world/world.h"

#include <cmath>

namespace rrt_replanner {

std::vector<OrientedBox> Arena::walls() const {
  const double hx = 0.5 * size_x;
  const double hy = 0.5 * size_y;
  const double t = wall_thickness;
  const double h = wall_height;
  const double cx = center.x, cy = center.y;
  return {
      OrientedBox{"wall_north", Pose2{cx, cy + (hy + 0.5 * t), 0.0}, size_x + 2.0 * t, t, h},
      OrientedBox{"wall_south", Pose2{cx, cy + (-hy - 0.5 * t), 0.0}, size_x + 2.0 * t, t, h},
      OrientedBox{"wall_east", Pose2{cx + (hx + 0.5 * t), cy, 0.0}, t, size_y, h},
      OrientedBox{"wall_west", Pose2{cx + (-hx - 0.5 * t), cy, 0.0}, t, size_y, h},
  };
}

Box2 OrientedBox::bounds() const {
  const Rotation2 rotation(center.yaw);
  const double c = std::abs(rotation.c), s = std::abs(rotation.s);
  const double hx = 0.5 * (c * size_x + s * size_y);
  const double hy = 0.5 * (s * size_x + c * size_y);
  return Box2{center.x - hx, center.x + hx, center.y - hy, center.y + hy};
}

bool OrientedBox::contains(const Point2& p) const {
  return Box2::centered(size_x, size_y).contains(inFrame(center, p));
}

}  // namespace rrt_replanner
