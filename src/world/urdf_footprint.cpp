#include "rrt_replanner/world/urdf_footprint.h"

#include <limits>
#include <stdexcept>

#include "rrt_replanner/world/one_line.h"
#include "rrt_replanner/world/urdf_robot.h"

namespace rrt_replanner {

Footprint footprintFromUrdf(const std::string& urdf_file) {
  return footprintOf(loadUrdfRobot(urdf_file));
}

Footprint footprintOf(const UrdfRobot& robot) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(kInf);
  Eigen::Vector3d upper = Eigen::Vector3d::Constant(-kInf);
  size_t shapes = 0;
  for (const UrdfLink& link : robot.links) {
    for (const UrdfShape& shape : link.shapes) {
      ++shapes;
      const Eigen::Vector3d half = shape.halfExtents();
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d local((corner & 1) ? half.x() : -half.x(),
                                    (corner & 2) ? half.y() : -half.y(),
                                    (corner & 4) ? half.z() : -half.z());
        const Eigen::Vector3d p = shape.pose * local;
        lower = lower.cwiseMin(p);
        upper = upper.cwiseMax(p);
      }
    }
  }
  const std::string urdf = oneLine("URDF '" + robot.file + "' ");
  if (shapes == 0) throw std::runtime_error(urdf + "has no collision geometry");
  if (!(lower.allFinite() && upper.allFinite())) {
    throw std::runtime_error(urdf + "has collision geometry too large to bound");
  }
  if (!(lower.x() < upper.x() && lower.y() < upper.y())) {
    throw std::runtime_error(urdf + "has collision geometry with no extent on the ground");
  }
  return Footprint{lower.x(), upper.x(), lower.y(), upper.y(), lower.z(), upper.z()};
}

}  // namespace rrt_replanner
