// A skid-steer vehicle as the simulator builds it, read from its URDF: the chassis (base_link and
// every link rigidly attached, lumped into one body) and the four wheels on their continuous
// joints, found by the Husky's joint names (doc/design.md, "The Husky URDF").
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rrt_replanner/world/urdf_robot.h"

namespace rrt_replanner {

struct WheelSpec {
  std::string link;
  std::string joint;
  Eigen::Vector3d center{0, 0, 0};  // in base_link
  Eigen::Vector3d axis{0, 1, 0};    // joint axis in base_link
  double radius{0.0};
  double width{0.0};
  double mass{0.0};
  Eigen::Matrix3d inertia{Eigen::Matrix3d::Zero()};  // about the centre, base_link axes
  bool left{true};
};

struct VehicleModel {
  double chassis_mass{0.0};
  Eigen::Vector3d chassis_com{0, 0, 0};                      // in base_link
  Eigen::Matrix3d chassis_inertia{Eigen::Matrix3d::Zero()};  // about chassis_com
  std::vector<UrdfShape> chassis_shapes;                     // poses in base_link
  std::array<WheelSpec, 4> wheels;         // front_left, front_right, rear_left, rear_right
  std::optional<Eigen::Isometry3d> laser;  // the kLaserLink link in base_link, if any

  // Height of base_link above flat ground when the wheels touch it.
  double baseHeight() const { return wheels[0].radius - wheels[0].center.z(); }
  // Distance between the left and right wheel centres.
  double track() const;
};

// The link whose frame is the laser's.
inline constexpr char kLaserLink[] = "laser";

// The joint names, in the order of VehicleModel::wheels.
const std::array<const char*, 4>& huskyWheelJoints();

// Throws std::runtime_error with a one-line reason: a missing wheel joint, a wheel without a
// cylinder collision or with zero mass, a chassis with zero mass.
VehicleModel vehicleModelFromUrdf(const UrdfRobot& robot);

}  // namespace rrt_replanner
