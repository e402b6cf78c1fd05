// sim_node's ROS interface: frames (REP 105), topics, and motion under cmd_vel. The topics are
// relative: the test's namespace is the simulator's.
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rrt_replanner/Clearance.h>
#include <rrt_replanner/ObstacleStates.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <limits>

namespace {

template <typename T>
typename T::ConstPtr waitFor(const std::string& topic, const double seconds = 20.0) {
  return ros::topic::waitForMessage<T>(topic, ros::Duration(seconds));
}

}  // namespace

TEST(SimNode, FramesAndTopics) {
  const auto odom = waitFor<nav_msgs::Odometry>("odom");
  ASSERT_TRUE(odom);
  EXPECT_EQ(odom->header.frame_id, "odom");
  EXPECT_EQ(odom->child_frame_id, "base_link");
  EXPECT_GT(odom->header.stamp.toSec(), 0.0) << "never time 0";
  const auto truth = waitFor<nav_msgs::Odometry>("ground_truth/odom");
  ASSERT_TRUE(truth);
  EXPECT_EQ(truth->header.frame_id, "map");
  EXPECT_NEAR(truth->pose.pose.position.x, -12.0, 0.05);  // report.yaml's start
  EXPECT_NEAR(truth->pose.pose.position.y, 12.0, 0.05);
  const auto scan = waitFor<sensor_msgs::LaserScan>("scan");
  ASSERT_TRUE(scan);
  EXPECT_EQ(scan->header.frame_id, "laser");
  EXPECT_EQ(scan->ranges.size(), 720u);
  EXPECT_NEAR(scan->angle_min, -0.75 * M_PI, 1e-5);
  EXPECT_NEAR(scan->angle_min + 719 * scan->angle_increment, scan->angle_max, 1e-5);
  // Facing +x from (-12, 12), 2.56 m from block_1's face at x = -7 (laser 0.44 m ahead).
  EXPECT_NEAR(scan->ranges[360], 4.56, 0.05);
  const auto joints = waitFor<sensor_msgs::JointState>("joint_states");
  ASSERT_TRUE(joints);
  ASSERT_EQ(joints->name.size(), 4u);
  EXPECT_EQ(joints->name[0], "front_left_wheel");
  const auto markers = waitFor<visualization_msgs::MarkerArray>("world/markers");
  ASSERT_TRUE(markers);
  int walls = 0, blocks = 0;
  for (const auto& m : markers->markers) {
    walls += m.ns == "walls";
    blocks += m.ns == "blocks";
  }
  EXPECT_EQ(walls, 4);
  EXPECT_EQ(blocks, 7);
  const auto obstacles = waitFor<rrt_replanner::ObstacleStates>("obstacles/ground_truth");
  ASSERT_TRUE(obstacles);
  ASSERT_EQ(obstacles->names.size(), 2u);
  EXPECT_EQ(obstacles->names[0], "husky_obs_1");
  const auto clearance = waitFor<rrt_replanner::Clearance>("ground_truth/clearance");
  ASSERT_TRUE(clearance);
  EXPECT_EQ(clearance->header.frame_id, "map");
  EXPECT_DOUBLE_EQ(clearance->period, 0.05) << "experiment episode's sample period";
  // At the start, (-12, 12) facing +x: the Husky's rear 2.5 m from the west wall's inside.
  EXPECT_EQ(clearance->obstacle, "wall_west");
  EXPECT_NEAR(clearance->distance, 2.5, 0.05);
}

TEST(SimNode, DrivesUnderCmdVelAndTfMatchesGroundTruth) {
  ros::NodeHandle nh;
  ros::Publisher cmd = nh.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  const auto start = waitFor<nav_msgs::Odometry>("ground_truth/odom");
  ASSERT_TRUE(start);
  const auto start_odom = waitFor<nav_msgs::Odometry>("odom");
  ASSERT_TRUE(start_odom);
  // A non-finite command is dropped, and the node goes on.
  geometry_msgs::Twist bad;
  bad.linear.x = std::numeric_limits<double>::quiet_NaN();
  cmd.publish(bad);
  geometry_msgs::Twist go;
  go.linear.x = 0.5;
  const ros::Time until = ros::Time::now() + ros::Duration(3.0);
  while (ros::ok() && ros::Time::now() < until) {
    cmd.publish(go);
    ros::WallDuration(0.02).sleep();
    ros::spinOnce();
  }
  const auto moved = waitFor<nav_msgs::Odometry>("ground_truth/odom");
  const auto moved_odom = waitFor<nav_msgs::Odometry>("odom");
  ASSERT_TRUE(moved && moved_odom);
  const double driven = moved->pose.pose.position.x - start->pose.pose.position.x;
  EXPECT_GT(driven, 0.8);
  EXPECT_LT(driven, 2.0);
  EXPECT_NEAR(moved_odom->pose.pose.position.x - start_odom->pose.pose.position.x, driven, 0.1)
      << "wheel odometry follows, with a little drift";
  // map -> base_link through odom is the ground truth.
  ros::WallDuration(0.3).sleep();
  const auto truth = waitFor<nav_msgs::Odometry>("ground_truth/odom");
  ASSERT_TRUE(truth);
  const geometry_msgs::TransformStamped t =
      buffer.lookupTransform("map", "base_link", truth->header.stamp, ros::Duration(2.0));
  EXPECT_NEAR(t.transform.translation.x, truth->pose.pose.position.x, 1e-3);
  EXPECT_NEAR(t.transform.translation.y, truth->pose.pose.position.y, 1e-3);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_node_topics");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
