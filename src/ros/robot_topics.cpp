#include "robot_topics.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rrt_replanner/Clearance.h>
#include <rrt_replanner/Collision.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>

#include <utility>

#include "pose_messages.h"
#include "rrt_replanner/sim/clearance_stats.h"

namespace rrt_replanner {
namespace {

// `child`'s frame at `pose` in `parent`'s.
geometry_msgs::TransformStamped stamped(const Pose2& pose, const std::string& parent,
                                        const std::string& child, const ros::Time& now) {
  geometry_msgs::TransformStamped msg;
  msg.header.stamp = now;
  msg.header.frame_id = parent;
  msg.child_frame_id = child;
  msg.transform = toTransformMsg(pose);
  return msg;
}

}  // namespace

RobotTopics::RobotTopics(ros::NodeHandle& nh, const std::size_t robot, RobotFrames frames)
    : robot_(robot),
      frames_(std::move(frames)),
      odom_(nh.advertise<nav_msgs::Odometry>("odom", 10)),
      truth_(nh.advertise<nav_msgs::Odometry>("ground_truth/odom", 10)),
      joints_(nh.advertise<sensor_msgs::JointState>("joint_states", 10)),
      scan_(nh.advertise<sensor_msgs::LaserScan>("scan", 10)),
      collisions_(nh.advertise<rrt_replanner::Collision>("collisions", 100)),
      clearance_(nh.advertise<rrt_replanner::Clearance>("ground_truth/clearance", 100)) {}

std::vector<const ros::Publisher*> RobotTopics::publishers() const {
  return {&odom_, &truth_, &joints_, &scan_, &collisions_, &clearance_};
}

void RobotTopics::publishState(const Simulation& sim, const ros::Time& now,
                               tf2_msgs::TFMessage& tf) {
  const WheelOdometry& odometry = sim.odometry(robot_);
  nav_msgs::Odometry odom;
  odom.header.stamp = now;
  odom.header.frame_id = frames_.odom;
  odom.child_frame_id = frames_.base;
  odom.pose.pose = toPoseMsg(odometry.pose());
  odom.twist.twist.linear.x = odometry.linear();
  odom.twist.twist.angular.z = odometry.angular();
  odom_.publish(odom);

  const Pose2 truth = sim.robotPose(robot_);
  const PlanarTwist twist = sim.robotTwist(robot_);
  nav_msgs::Odometry ground;
  ground.header.stamp = now;
  ground.header.frame_id = frames_.global;
  ground.child_frame_id = frames_.base;
  ground.pose.pose = toPoseMsg(truth);
  // Twist in the child frame (REP 105 / nav_msgs convention).
  const Point2 velocity = Rotation2(truth.yaw).unrotate(Point2{twist.vx, twist.vy});
  ground.twist.twist.linear.x = velocity.x;
  ground.twist.twist.linear.y = velocity.y;
  ground.twist.twist.angular.z = twist.wz;
  truth_.publish(ground);

  // map -> odom makes map -> odom -> base_link equal the ground truth.
  tf.transforms.push_back(
      stamped(compose(truth, inverse(odometry.pose())), frames_.global, frames_.odom, now));
  tf.transforms.push_back(stamped(odometry.pose(), frames_.odom, frames_.base, now));
}

void RobotTopics::publishJoints(const Simulation& sim, const ros::Time& now) {
  sensor_msgs::JointState joints;
  joints.header.stamp = now;
  const auto angles = sim.wheelAngles(robot_);
  const auto rates = sim.wheelRates(robot_);
  for (size_t i = 0; i < 4; ++i) {
    joints.name.push_back(sim.wheelJoints()[i]);
    joints.position.push_back(angles[i]);
    joints.velocity.push_back(rates[i]);
  }
  joints_.publish(joints);
}

void RobotTopics::publishScan(Simulation& sim, const ros::Time& now) {
  const LaserParams& laser = sim.laser();
  sensor_msgs::LaserScan scan;
  scan.header.stamp = now;
  scan.header.frame_id = frames_.laser;
  scan.angle_min = static_cast<float>(laser.angleMin());
  scan.angle_max = static_cast<float>(laser.angleMin() + (laser.rays - 1) * laser.angleIncrement());
  scan.angle_increment = static_cast<float>(laser.angleIncrement());
  scan.time_increment = 0.0f;  // all rays at once
  scan.scan_time = static_cast<float>(1.0 / laser.rate);
  scan.range_min = static_cast<float>(laser.range_min);
  scan.range_max = static_cast<float>(laser.range_max);
  scan.ranges = sim.scan(robot_);
  scan_.publish(scan);
}

void RobotTopics::publishClearance(const Simulation& sim, const ros::Time& now) {
  const ObstacleClearance clearance = sim.clearance(robot_);
  rrt_replanner::Clearance msg;
  msg.header.stamp = now;
  msg.header.frame_id = frames_.global;
  msg.distance = clearance.distance;
  msg.obstacle = clearance.obstacle;
  msg.period = ClearanceStatsParams{}.period;
  clearance_.publish(msg);
}

void RobotTopics::publishCollisions(Simulation& sim, const double offset) {
  for (const CollisionEvent& e : sim.takeCollisionEvents(robot_)) {
    rrt_replanner::Collision msg;
    msg.header.stamp = ros::Time(offset + e.time);
    msg.header.frame_id = frames_.global;
    msg.obstacle = e.obstacle;
    msg.position.x = e.position.x;
    msg.position.y = e.position.y;
    collisions_.publish(msg);
  }
}

}  // namespace rrt_replanner
