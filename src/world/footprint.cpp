#include "rrt_replanner/world/footprint.h"

#include <algorithm>
#include <cmath>

namespace rrt_replanner {

Footprint Footprint::inflated(const double margin) const {
  return Footprint{min_x - margin, max_x + margin, min_y - margin, max_y + margin, min_z, max_z};
}

double Footprint::circumscribedRadius() const {
  const double dx = std::max(std::abs(min_x), std::abs(max_x));
  const double dy = std::max(std::abs(min_y), std::abs(max_y));
  return std::hypot(dx, dy);
}

Footprint Footprint::centered(const double length, const double width) {
  return Footprint{-0.5 * length, 0.5 * length, -0.5 * width, 0.5 * width, 0.0, 0.0};
}

}  // namespace rrt_replanner
