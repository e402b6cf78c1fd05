#include "rrt_replanner/world/urdf_footprint.h"

#include <urdf_parser/urdf_parser.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace rrt_replanner {
namespace {

Eigen::Isometry3d toEigen(const urdf::Pose& pose) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  transform.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return transform;
}

// Half extents of the axis-aligned box that bounds a collision geometry in its own frame.
Eigen::Vector3d halfExtents(const urdf::Geometry& geometry, const std::string& link_name) {
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      return 0.5 * Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
    }
    case urdf::Geometry::CYLINDER: {  // axis along z
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      return Eigen::Vector3d(cylinder.radius, cylinder.radius, 0.5 * cylinder.length);
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
      return Eigen::Vector3d::Constant(sphere.radius);
    }
    case urdf::Geometry::MESH:
    default:
      throw std::runtime_error("link '" + link_name +
                               "' has mesh collision geometry, which the footprint does not "
                               "support (use boxes, cylinders or spheres)");
  }
}

}  // namespace

Footprint footprintFromUrdf(const std::string& urdf_file) {
  std::ifstream stream(urdf_file);
  if (!stream) throw std::runtime_error("cannot open URDF '" + urdf_file + "'");
  std::stringstream text;
  text << stream.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (!model) throw std::runtime_error("cannot parse URDF '" + urdf_file + "'");

  // Poses of every link in the root frame at zero joint positions: a joint's origin is the child
  // link's frame in the parent's frame when the joint is at zero.
  std::map<std::string, Eigen::Isometry3d> link_in_root;
  std::vector<urdf::LinkConstSharedPtr> pending{model->getRoot()};
  link_in_root[model->getRoot()->name] = Eigen::Isometry3d::Identity();
  while (!pending.empty()) {
    const urdf::LinkConstSharedPtr link = pending.back();
    pending.pop_back();
    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      link_in_root[joint->child_link_name] =
          link_in_root[link->name] * toEigen(joint->parent_to_joint_origin_transform);
    }
    for (const urdf::LinkSharedPtr& child : link->child_links) pending.push_back(child);
  }
  const auto base = link_in_root.find("base_link");
  if (base == link_in_root.end()) {
    throw std::runtime_error("URDF '" + urdf_file + "' has no link named base_link");
  }
  const Eigen::Isometry3d root_in_base = base->second.inverse();

  constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(kInf);
  Eigen::Vector3d upper = Eigen::Vector3d::Constant(-kInf);
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  for (const urdf::LinkSharedPtr& link : links) {
    for (const urdf::CollisionSharedPtr& collision : link->collision_array) {
      if (!collision || !collision->geometry) continue;
      const Eigen::Vector3d half = halfExtents(*collision->geometry, link->name);
      const Eigen::Isometry3d geometry_in_base =
          root_in_base * link_in_root[link->name] * toEigen(collision->origin);
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d local((corner & 1) ? half.x() : -half.x(),
                                    (corner & 2) ? half.y() : -half.y(),
                                    (corner & 4) ? half.z() : -half.z());
        const Eigen::Vector3d p = geometry_in_base * local;
        lower = lower.cwiseMin(p);
        upper = upper.cwiseMax(p);
      }
    }
  }
  if (!(lower.x() < upper.x())) {
    throw std::runtime_error("URDF '" + urdf_file + "' has no collision geometry");
  }
  return Footprint{lower.x(), upper.x(), lower.y(), upper.y(), lower.z(), upper.z()};
}

}  // namespace rrt_replanner
