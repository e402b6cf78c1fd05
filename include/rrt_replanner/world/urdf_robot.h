// A robot's URDF read with urdfdom into what the footprint and the simulator need: every link
// placed at zero joint positions in the frame of base_link, with its inertial, its collision
// shapes and the joint that carries it. One reader for both, so that they agree.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace rrt_replanner {

struct UrdfShape {
  enum class Type { kBox, kCylinder, kSphere };
  Type type{Type::kBox};
  Eigen::Vector3d size{0, 0, 0};  // box: x, y, z; cylinder: radius, length (along its z); sphere:
                                  // radius
  Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};  // in base_link

  // Half extents of the shape's own bounding box.
  Eigen::Vector3d halfExtents() const;
};

struct UrdfLink {
  std::string name;
  Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};  // in base_link
  double mass{0.0};                                       // 0 when the link has no inertial
  Eigen::Vector3d com{0, 0, 0};                           // in base_link
  Eigen::Matrix3d inertia{Eigen::Matrix3d::Zero()};       // about com, base_link's axes
  std::vector<UrdfShape> shapes;
  std::string joint;       // the joint from its parent ("" for the root)
  std::string joint_type;  // "fixed", "continuous", "revolute", ...
  std::string parent;
  Eigen::Vector3d axis{0, 0, 0};  // joint axis in base_link
};

struct UrdfRobot {
  std::string file;
  std::vector<UrdfLink> links;
  const UrdfLink* link(const std::string& name) const;
  const UrdfLink* linkOfJoint(const std::string& joint) const;
};

// Throws std::runtime_error with a one-line reason for a missing or unparsable file, elements
// nested more than 100 deep, an inertial, visual or collision urdfdom cannot read (it would skip
// it), a missing base_link, mesh collision geometry (its bounds would be a guess), or a link's
// pose, inertial, axis or collision that is not finite.
UrdfRobot loadUrdfRobot(const std::string& file);

// The same from URDF text; `file` only names the source in errors and in UrdfRobot::file.
UrdfRobot parseUrdfRobot(const std::string& xml_text, const std::string& file);

}  // namespace rrt_replanner
