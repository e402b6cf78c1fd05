// What both nodes do with their private parameters: read one with the core's default, and read
// the world file they cannot start without.
#pragma once

#include <ros/ros.h>

#include <string>

namespace rrt_replanner {

template <typename T>
T param(const ros::NodeHandle& pnh, const std::string& name, const T fallback) {
  T value = fallback;
  pnh.param(name, value, fallback);
  return value;
}

// ~world, or false after a ROS_FATAL naming the node and what the file is for.
inline bool worldParam(const ros::NodeHandle& pnh, const std::string& node,
                       const std::string& what_for, std::string& world_file) {
  if (pnh.getParam("world", world_file)) return true;
  ROS_FATAL("%s: parameter ~world (a world file%s) is required", node.c_str(), what_for.c_str());
  return false;
}

}  // namespace rrt_replanner
