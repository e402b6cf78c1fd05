#include "rrt_replanner/world/urdf_robot.h"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "rrt_replanner/world/one_line.h"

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

UrdfShape shapeOf(const urdf::Geometry& geometry, const std::string& link_name) {
  UrdfShape shape;
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      shape.type = UrdfShape::Type::kBox;
      shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      return shape;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      shape.type = UrdfShape::Type::kCylinder;
      shape.size = Eigen::Vector3d(cylinder.radius, cylinder.length, 0.0);
      return shape;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
      shape.type = UrdfShape::Type::kSphere;
      shape.size = Eigen::Vector3d(sphere.radius, 0.0, 0.0);
      return shape;
    }
    case urdf::Geometry::MESH:
    default:
      throw std::runtime_error("link '" + link_name +
                               "' has mesh collision geometry, which is not supported (use "
                               "boxes, cylinders or spheres)");
  }
}

// TinyXML, under urdfdom, parses nested elements by recursion with no depth limit: a file
// nesting some ten thousand elements overflows the stack. URDFs nest about five deep.
constexpr int kMaxXmlDepth = 100;

// The deepest element nesting in `xml`, as a recursive parser would meet it: comments, CDATA,
// declarations and quoted attribute values are skipped; a scan that stops early (text the
// parser rejects anyway) returns the depth so far.
int xmlNestingDepth(const std::string& xml) {
  const auto skipPast = [&xml](const size_t from, const char* end) {
    const size_t at = xml.find(end, from);
    return at == std::string::npos ? std::string::npos : at + std::strlen(end);
  };
  int depth = 0;
  int deepest = 0;
  size_t i = xml.find('<');
  while (i != std::string::npos && i < xml.size()) {
    if (xml.compare(i, 4, "<!--") == 0) {
      i = skipPast(i + 4, "-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      i = skipPast(i + 9, "]]>");
    } else if (xml.compare(i, 2, "<!") == 0 || xml.compare(i, 2, "<?") == 0) {
      i = skipPast(i + 2, ">");
    } else if (xml.compare(i, 2, "</") == 0) {
      depth = std::max(0, depth - 1);
      i = skipPast(i + 2, ">");
    } else {
      deepest = std::max(deepest, ++depth);
      // The start tag's '>', past quoted attribute values.
      size_t j = i + 1;
      while (j < xml.size() && xml[j] != '>') {
        j = (xml[j] == '"' || xml[j] == '\'') ? xml.find(xml[j], j + 1) : j;
        if (j == std::string::npos) return deepest;
        ++j;
      }
      if (j >= xml.size()) return deepest;
      if (xml[j - 1] == '/') --depth;
      i = j + 1;
    }
    if (i != std::string::npos) i = xml.find('<', i);
  }
  return deepest;
}

// urdfdom refuses "nan" and "inf" but not finite numbers whose sums overflow (joint origins of
// 1e308). The footprint's bounds would skip NaN corners silently, and ODE asserts on them.
void checkFinite(const UrdfLink& link, const std::string& file) {
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error("URDF '" + file + "': link '" + link.name + "' has a non-finite " +
                             what);
  };
  if (!link.pose.matrix().allFinite()) fail("pose (from its joint origins)");
  if (!(std::isfinite(link.mass) && link.com.allFinite() && link.inertia.allFinite())) {
    fail("inertial");
  }
  if (!link.axis.allFinite()) fail("joint axis");
  for (const UrdfShape& shape : link.shapes) {
    if (!(shape.size.allFinite() && shape.pose.matrix().allFinite())) {
      fail("collision size or origin");
    }
  }
}

size_t countChildren(const TiXmlElement& parent, const char* tag) {
  size_t count = 0;
  for (const TiXmlElement* child = parent.FirstChildElement(tag); child != nullptr;
       child = child->NextSiblingElement(tag)) {
    ++count;
  }
  return count;
}

// urdfdom 3 logs an <inertial>, <visual> or <collision> it cannot read (a missing or misspelt
// attribute, "nan", an unknown shape), skips the rest of that link, and loads the robot anyway: a
// Husky would lose a wheel from its footprint without a word. What urdfdom kept of each link is
// counted against the document, which it has just parsed, so it is well-formed. (An unreadable
// <inertial> on a link with no <visual> or <collision> leaves no trace to count.)
void checkNothingSkipped(const std::string& xml, const urdf::ModelInterface& model,
                         const std::string& file) {
  TiXmlDocument document;
  document.Parse(xml.c_str());
  const TiXmlElement* robot = document.FirstChildElement("robot");
  if (robot == nullptr) return;
  for (const TiXmlElement* link = robot->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    const urdf::LinkConstSharedPtr parsed = name == nullptr ? nullptr : model.getLink(name);
    if (!parsed) continue;
    if (countChildren(*link, "visual") != parsed->visual_array.size() ||
        countChildren(*link, "collision") != parsed->collision_array.size()) {
      throw std::runtime_error("URDF '" + file + "': link '" + name +
                               "' has an element urdfdom cannot read (a missing or non-numeric "
                               "attribute, or an unknown shape, in its inertial, visual or "
                               "collision)");
    }
  }
}

}  // namespace

Eigen::Vector3d UrdfShape::halfExtents() const {
  switch (type) {
    case Type::kBox:
      return 0.5 * size;
    case Type::kCylinder:
      return Eigen::Vector3d(size.x(), size.x(), 0.5 * size.y());
    case Type::kSphere:
      return Eigen::Vector3d::Constant(size.x());
  }
  return Eigen::Vector3d::Zero();
}

const UrdfLink* UrdfRobot::link(const std::string& name) const {
  for (const UrdfLink& l : links) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

const UrdfLink* UrdfRobot::linkOfJoint(const std::string& joint) const {
  for (const UrdfLink& l : links) {
    if (l.joint == joint) return &l;
  }
  return nullptr;
}

UrdfRobot loadUrdfRobot(const std::string& file) {
  std::ifstream stream(file);
  if (!stream) throw std::runtime_error(oneLine("cannot open URDF '" + file + "'"));
  std::stringstream text;
  text << stream.rdbuf();
  return parseUrdfRobot(text.str(), file);
}

namespace {

// The model urdfdom reads from the document, refused whole when it nests too deep for the parsers
// or urdfdom skipped part of it.
urdf::ModelInterfaceSharedPtr parseModel(const std::string& xml_text, const std::string& file) {
  if (xmlNestingDepth(xml_text) > kMaxXmlDepth) {
    throw std::runtime_error("URDF '" + file + "' nests elements more than " +
                             std::to_string(kMaxXmlDepth) + " deep");
  }
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml_text);
  if (!model) throw std::runtime_error("cannot parse URDF '" + file + "'");
  checkNothingSkipped(xml_text, *model, file);
  return model;
}

using PosesInRoot = std::map<std::string, Eigen::Isometry3d>;

// Poses in the root frame at zero joint positions: a joint's origin is the child link's frame in
// the parent's frame when the joint is at zero. urdfdom 3 accepts a link that is the child of two
// joints or its own parent: each link must be reached once, or this walk would loop forever or
// leave a link without a pose.
PosesInRoot posesInRoot(const urdf::ModelInterface& model, const std::string& file) {
  PosesInRoot in_root;
  std::vector<urdf::LinkConstSharedPtr> pending{model.getRoot()};
  in_root.emplace(model.getRoot()->name, Eigen::Isometry3d::Identity());
  while (!pending.empty()) {
    const urdf::LinkConstSharedPtr link = pending.back();
    pending.pop_back();
    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      const Eigen::Isometry3d pose =
          in_root.at(link->name) * toEigen(joint->parent_to_joint_origin_transform);
      if (!in_root.emplace(joint->child_link_name, pose).second) {
        throw std::runtime_error("URDF '" + file + "': link '" + joint->child_link_name +
                                 "' is the child of more than one joint, or of itself");
      }
    }
    for (const urdf::LinkSharedPtr& child : link->child_links) pending.push_back(child);
  }
  return in_root;
}

// Every link has a pose in the root frame: none hangs off a loop of joints.
void checkConnected(const std::vector<urdf::LinkSharedPtr>& links, const PosesInRoot& in_root,
                    const urdf::ModelInterface& model, const std::string& file) {
  for (const urdf::LinkSharedPtr& link : links) {
    if (in_root.count(link->name) == 0) {
      throw std::runtime_error("URDF '" + file + "': link '" + link->name +
                               "' is not connected to the root link '" + model.getRoot()->name +
                               "' (its joints make a loop)");
    }
  }
}

std::string jointTypeName(const int type) {
  switch (type) {
    case urdf::Joint::FIXED:
      return "fixed";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::REVOLUTE:
      return "revolute";
    default:
      return "other";
  }
}

// The link at `pose` in base_link: its inertial, collision shapes and joint in base_link.
UrdfLink linkInBase(const urdf::Link& link, const Eigen::Isometry3d& pose) {
  UrdfLink out;
  out.name = link.name;
  out.pose = pose;
  if (link.inertial) {
    out.mass = link.inertial->mass;
    const Eigen::Isometry3d inertial = out.pose * toEigen(link.inertial->origin);
    out.com = inertial.translation();
    const auto& i = *link.inertial;
    Eigen::Matrix3d local;
    local << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
    out.inertia = inertial.linear() * local * inertial.linear().transpose();
  }
  for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    UrdfShape shape = shapeOf(*collision->geometry, link.name);
    shape.pose = out.pose * toEigen(collision->origin);
    out.shapes.push_back(shape);
  }
  if (const urdf::JointConstSharedPtr joint = link.parent_joint) {
    out.joint = joint->name;
    out.parent = joint->parent_link_name;
    out.joint_type = jointTypeName(joint->type);
    out.axis = out.pose.linear() * Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
  }
  return out;
}

UrdfRobot readUrdfRobot(const std::string& xml_text, const std::string& file) {
  const urdf::ModelInterfaceSharedPtr model = parseModel(xml_text, file);
  const PosesInRoot in_root = posesInRoot(*model, file);
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  checkConnected(links, in_root, *model, file);
  const auto base = in_root.find("base_link");
  if (base == in_root.end()) {
    throw std::runtime_error("URDF '" + file + "' has no link named base_link");
  }
  const Eigen::Isometry3d root_in_base = base->second.inverse();

  UrdfRobot robot;
  robot.file = file;
  for (const urdf::LinkSharedPtr& link : links) {
    UrdfLink out = linkInBase(*link, root_in_base * in_root.at(link->name));
    checkFinite(out, file);
    robot.links.push_back(std::move(out));
  }
  return robot;
}

}  // namespace

UrdfRobot parseUrdfRobot(const std::string& xml_text, const std::string& file) {
  // Link names quoted in an error may hold line breaks; the error must stay one line.
  try {
    return readUrdfRobot(xml_text, file);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(oneLine(error.what()));
  }
}

}  // namespace rrt_replanner
