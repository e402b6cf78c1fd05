#include "rrt_replanner/world/footprint.h"

namespace rrt_replanner {

Footprint Footprint::inflated(const double margin) const {
  return Footprint{grown(margin), min_z, max_z};
}

Footprint Footprint::centered(const double length, const double width) {
  return Footprint{Box2::centered(length, width), 0.0, 0.0};
}

}  // namespace rrt_replanner
