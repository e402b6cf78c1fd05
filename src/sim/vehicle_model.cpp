#include "rrt_replanner/sim/vehicle_model.h"

#include <set>
#include <stdexcept>

namespace rrt_replanner {

const std::array<const char*, 4>& huskyWheelJoints() {
  static const std::array<const char*, 4> names{"front_left_wheel", "front_right_wheel",
                                                "rear_left_wheel", "rear_right_wheel"};
  return names;
}

double VehicleModel::track() const { return std::abs(wheels[0].center.y() - wheels[1].center.y()); }

namespace {

// The wheel on `joint`, from its link: a cylinder collision and a positive mass.
WheelSpec wheelOf(const UrdfRobot& robot, const std::string& joint) {
  const UrdfLink* link = robot.linkOfJoint(joint);
  if (link == nullptr) {
    throw std::runtime_error("URDF '" + robot.file + "' has no wheel joint '" + joint + "'");
  }
  if (link->joint_type != "continuous" && link->joint_type != "revolute") {
    throw std::runtime_error("URDF '" + robot.file + "': wheel joint '" + joint +
                             "' is not continuous");
  }
  const UrdfShape* cylinder = nullptr;
  for (const UrdfShape& shape : link->shapes) {
    if (shape.type == UrdfShape::Type::kCylinder) cylinder = &shape;
  }
  if (cylinder == nullptr) {
    throw std::runtime_error("URDF '" + robot.file + "': wheel link '" + link->name +
                             "' needs a cylinder collision element");
  }
  if (!(link->mass > 0.0)) {
    throw std::runtime_error("URDF '" + robot.file + "': wheel link '" + link->name +
                             "' has no positive mass");
  }
  WheelSpec wheel;
  wheel.link = link->name;
  wheel.joint = joint;
  wheel.center = link->pose.translation();
  wheel.axis = link->axis.normalized();
  wheel.radius = cylinder->size.x();
  wheel.width = cylinder->size.y();
  wheel.mass = link->mass;
  wheel.inertia = link->inertia;
  wheel.left = wheel.center.y() > 0.0;
  return wheel;
}

// Everything but the wheels rides on the chassis: masses, centres and inertias lumped (parallel
// axes), and every collision shape.
void lumpChassis(const UrdfRobot& robot, const std::set<std::string>& wheel_links,
                 VehicleModel& model) {
  double mass = 0.0;
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (const UrdfLink& link : robot.links) {
    if (wheel_links.count(link.name) > 0) continue;
    mass += link.mass;
    weighted += link.mass * link.com;
    model.chassis_shapes.insert(model.chassis_shapes.end(), link.shapes.begin(), link.shapes.end());
    if (link.name == kLaserLink) model.laser = link.pose;
  }
  if (!(mass > 0.0)) {
    throw std::runtime_error("URDF '" + robot.file + "': the chassis has no positive mass");
  }
  model.chassis_mass = mass;
  model.chassis_com = weighted / mass;
  for (const UrdfLink& link : robot.links) {
    if (wheel_links.count(link.name) > 0 || link.mass <= 0.0) continue;
    const Eigen::Vector3d d = link.com - model.chassis_com;
    model.chassis_inertia +=
        link.inertia +
        link.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  if (model.chassis_shapes.empty()) {
    throw std::runtime_error("URDF '" + robot.file + "': the chassis has no collision geometry");
  }
}

}  // namespace

VehicleModel vehicleModelFromUrdf(const UrdfRobot& robot) {
  VehicleModel model;
  std::set<std::string> wheel_links;
  for (size_t i = 0; i < 4; ++i) {
    model.wheels[i] = wheelOf(robot, huskyWheelJoints()[i]);
    wheel_links.insert(model.wheels[i].link);
  }
  lumpChassis(robot, wheel_links, model);
  return model;
}

}  // namespace rrt_replanner
