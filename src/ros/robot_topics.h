// One simulated robot's topics, relative to its node handle's namespace (the robot's: sim_node's
// own for a single-robot world, sim_node's plus the robot's namespace in a world of several):
// odom, ground_truth/odom, joint_states, scan, ground_truth/clearance and collisions, in the
// robot's frames. No decisions here: the simulation core makes them.
#pragma once

#include <ros/ros.h>
#include <tf2_msgs/TFMessage.h>

#include <string>
#include <vector>

#include "robot_frames.h"
#include "rrt_replanner/sim/simulation.h"

namespace rrt_replanner {

// The handle of `spec`'s topics: `nh` for the root namespace, else its namespace within nh's.
inline ros::NodeHandle robotHandle(ros::NodeHandle& nh, const RobotSpec& spec) {
  return spec.ns.empty() ? nh : ros::NodeHandle(nh, spec.ns);
}

class RobotTopics {
 public:
  // Robot `robot` of the simulation (Simulation's index).
  RobotTopics(ros::NodeHandle& nh, std::size_t robot, RobotFrames frames);

  // Odometry and the ground truth, and into `tf` global -> odom -> base.
  void publishState(const Simulation& sim, const ros::Time& now, tf2_msgs::TFMessage& tf);
  void publishJoints(const Simulation& sim, const ros::Time& now);  // the wheels
  void publishScan(Simulation& sim, const ros::Time& now);
  // One sample of the ground-truth clearance; the node calls it every ClearanceStatsParams period.
  void publishClearance(const Simulation& sim, const ros::Time& now);
  // The collisions since the last call; `offset`: sim time of the core's t = 0 (the node's clock
  // goes on across resets).
  void publishCollisions(Simulation& sim, double offset);

  std::vector<const ros::Publisher*> publishers() const;
  const ros::Publisher& jointStates() const { return joints_; }
  const RobotFrames& frames() const { return frames_; }

 private:
  const std::size_t robot_;
  const RobotFrames frames_;
  ros::Publisher odom_, truth_, joints_, scan_, collisions_, clearance_;
};

}  // namespace rrt_replanner
