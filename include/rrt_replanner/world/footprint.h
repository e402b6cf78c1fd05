// The planning footprint: the rectangle that bounds a robot's collision geometry projected on the
// ground, in its base_link frame (doc/design.md, "Planning problem").
#pragma once

namespace rrt_replanner {

struct Footprint {
  double min_x{0.0};
  double max_x{0.0};
  double min_y{0.0};
  double max_y{0.0};
  double min_z{0.0};  // vertical extent of the collision geometry in base_link, for the
  double max_z{0.0};  // simulator and markers (planning is planar)

  double length() const { return max_x - min_x; }
  double width() const { return max_y - min_y; }

  // The same rectangle grown by `margin` on every side (a safety margin).
  Footprint inflated(double margin) const;

  // Largest distance from the base_link origin (the rotation centre) to the rectangle.
  double circumscribedRadius() const;

  // A rectangle centred on base_link (used for `--footprint L,W`).
  static Footprint centered(double length, double width);
};

}  // namespace rrt_replanner
