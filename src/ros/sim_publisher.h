// Translates the simulation core's state into standard ROS messages (doc/design.md,
// "ROS interface"): /clock, odom and odom -> base_link from wheel odometry, map -> odom so that
// map -> base_link is exact (REP 105, in the frames of RobotFrames), ground_truth/odom,
// joint_states, scan, world/markers, obstacles/ground_truth, ground_truth/clearance, collisions.
// No decisions here: the core makes them. Each robot's topics are a RobotTopics.
//
// Names. /clock and /tf are global, as ROS defines them (one clock; one tf tree, in which robots
// are told apart by their frames' prefix). The rest is relative to the node's namespace: the
// robot's topics (odom, scan, joint_states, ground_truth/odom, ground_truth/clearance, collisions)
// because a robot's nodes share its namespace; the world's (world/markers, obstacles/ground_truth)
// because a simulator simulates one world, which its namespace then names: two simulators side by
// side keep apart, and an rviz in that namespace finds both kinds. In a world of several robots
// each robot's topics are in its namespace within the node's (husky_1/odom, ...) and its frames
// are prefixed with that namespace (husky_1/odom, husky_1/base_link, husky_1/laser: inNamespace).
#pragma once

#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "robot_frames.h"
#include "robot_topics.h"
#include "rrt_replanner/sim/simulation.h"

namespace rrt_replanner {

class SimPublisher {
 public:
  // Topics relative to `nh`'s namespace (see above); `frames` are those of a single robot, and
  // those inNamespace() prefixes for each robot of a world of several.
  SimPublisher(ros::NodeHandle& nh, const Simulation& sim, const RobotFrames& frames);

  // The stamp of everything published now: sim time. Every robot's, each on its own topics.
  void publishClock(const ros::Time& now);
  void publishState(const Simulation& sim, const ros::Time& now);   // odom, tf, truth
  void publishJoints(const Simulation& sim, const ros::Time& now);  // the wheels
  void publishScans(Simulation& sim, const ros::Time& now);
  void publishObstacles(const Simulation& sim, const ros::Time& now);  // truth and markers
  // One sample of the ground-truth clearance; the node calls it every ClearanceStatsParams period.
  void publishClearance(const Simulation& sim, const ros::Time& now);
  // `offset`: sim time of the core's t = 0 (the node's clock goes on across resets).
  void publishCollisions(Simulation& sim, double offset);
  void publishStaticMarkers(const Simulation& sim);

  // Every publisher, for a check that their subscribers are connected.
  std::vector<const ros::Publisher*> publishers() const;
  std::vector<const ros::Publisher*> jointStates() const;  // each robot's

 private:
  const std::string global_frame_;
  std::vector<RobotTopics> robots_;
  ros::Publisher clock_, markers_, obstacles_, tf_;
  visualization_msgs::MarkerArray static_markers_;  // walls and blocks, sent with every update
                                                    // so the latched message is complete
};

}  // namespace rrt_replanner
