// A robot's tf frames (REP 105: global -> odom -> base -> laser), read once from a node's private
// parameters: ~global_frame (map), ~odom_frame (odom), ~robot_base_frame (base_link), and
// ~frame_prefix (""), which names the robot's own frames (odom, base and laser) apart from another
// robot's in the one tf tree, as tf_prefix did: "husky_a/" gives husky_a/odom,
// husky_a/base_link and husky_a/laser. The global frame is the world's, shared by every robot: it
// is never prefixed.
#pragma once

#include <ros/node_handle.h>

#include <string>

namespace rrt_replanner {

struct RobotFrames {
  std::string global{"map"};
  std::string odom{"odom"};
  std::string base{"base_link"};
  // The simulated laser's (sim_node); planner_node takes each scan's frame from its header.
  std::string laser{"laser"};
};

// The parameters above, the prefix put before the robot's frames and before `laser_link` (the
// laser's link in the robot's URDF). Throws std::invalid_argument naming the parameter for a
// frame that is empty, starts with '/' (tf2 refuses such names) or is the global frame.
RobotFrames readRobotFrames(const ros::NodeHandle& pnh, const std::string& laser_link = "laser");

// The frames of the robot in namespace `ns` of a world of several robots (World::robots):
// `frames` with "ns/" before the robot's own (husky_1/odom, husky_1/base_link, husky_1/laser), so
// that every robot's frames keep apart in the one tf tree; the global frame is shared. An empty
// `ns` (a single-robot world's) leaves them as they are.
RobotFrames inNamespace(RobotFrames frames, const std::string& ns);

}  // namespace rrt_replanner
