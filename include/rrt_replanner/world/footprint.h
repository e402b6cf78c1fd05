// The planning footprint: the box that bounds a robot's collision geometry projected on the
// ground, in its base_link frame (doc/design.md, "Planning problem"), with the geometry's
// vertical extent.
#pragma once

#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

struct Footprint : Box2 {
  double min_z{0.0};  // vertical extent of the collision geometry in base_link, for the
  double max_z{0.0};  // simulator and markers (planning is planar)

  // The same footprint grown by `margin` on every side on the ground (a safety margin).
  Footprint inflated(double margin) const;

  // A footprint centred on base_link (used for `--footprint L,W`).
  static Footprint centered(double length, double width);
};

}  // namespace rrt_replanner
