#include "sim_publisher.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <rrt_replanner/Clearance.h>
#include <rrt_replanner/Collision.h>
#include <rrt_replanner/ObstacleStates.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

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

visualization_msgs::Marker boxMarker(const std::string& frame, const std::string& ns, const int id,
                                     const Pose2& pose, const double sx, const double sy,
                                     const double sz, const double z, const float r, const float g,
                                     const float b) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.ns = ns;
  m.id = id;
  m.type = visualization_msgs::Marker::CUBE;
  m.action = visualization_msgs::Marker::ADD;
  m.pose = toPoseMsg(pose, z);
  m.scale.x = sx;
  m.scale.y = sy;
  m.scale.z = sz;
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = 1.0f;
  return m;
}

}  // namespace

SimPublisher::SimPublisher(ros::NodeHandle& nh, const Simulation& /*sim*/, RobotFrames frames)
    : frames_(std::move(frames)),
      clock_(nh.advertise<rosgraph_msgs::Clock>("/clock", 10)),
      odom_(nh.advertise<nav_msgs::Odometry>("odom", 10)),
      truth_(nh.advertise<nav_msgs::Odometry>("ground_truth/odom", 10)),
      joints_(nh.advertise<sensor_msgs::JointState>("joint_states", 10)),
      scan_(nh.advertise<sensor_msgs::LaserScan>("scan", 10)),
      markers_(nh.advertise<visualization_msgs::MarkerArray>("world/markers", 10, true)),
      obstacles_(nh.advertise<rrt_replanner::ObstacleStates>("obstacles/ground_truth", 10)),
      collisions_(nh.advertise<rrt_replanner::Collision>("collisions", 100)),
      clearance_(nh.advertise<rrt_replanner::Clearance>("ground_truth/clearance", 100)),
      tf_(nh.advertise<tf2_msgs::TFMessage>("/tf", 100)) {}

std::vector<const ros::Publisher*> SimPublisher::publishers() const {
  return {&clock_,   &odom_,      &truth_,      &joints_,    &scan_,
          &markers_, &obstacles_, &collisions_, &clearance_, &tf_};
}

void SimPublisher::publishClock(const ros::Time& now) {
  rosgraph_msgs::Clock clock;
  clock.clock = now;
  clock_.publish(clock);
}

void SimPublisher::publishState(const Simulation& sim, const ros::Time& now) {
  const WheelOdometry& odometry = sim.odometry();
  nav_msgs::Odometry odom;
  odom.header.stamp = now;
  odom.header.frame_id = frames_.odom;
  odom.child_frame_id = frames_.base;
  odom.pose.pose = toPoseMsg(odometry.pose());
  odom.twist.twist.linear.x = odometry.linear();
  odom.twist.twist.angular.z = odometry.angular();
  odom_.publish(odom);

  const Pose2 truth = sim.robotPose();
  const PlanarTwist twist = sim.robotTwist();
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
  tf2_msgs::TFMessage tf;
  tf.transforms = {
      stamped(compose(truth, inverse(odometry.pose())), frames_.global, frames_.odom, now),
      stamped(odometry.pose(), frames_.odom, frames_.base, now)};
  tf_.publish(tf);
}

void SimPublisher::publishJoints(const Simulation& sim, const ros::Time& now) {
  sensor_msgs::JointState joints;
  joints.header.stamp = now;
  const auto angles = sim.wheelAngles();
  const auto rates = sim.wheelRates();
  for (size_t i = 0; i < 4; ++i) {
    joints.name.push_back(sim.wheelJoints()[i]);
    joints.position.push_back(angles[i]);
    joints.velocity.push_back(rates[i]);
  }
  joints_.publish(joints);
}

void SimPublisher::publishScan(const std::vector<float>& ranges, const Simulation& sim,
                               const ros::Time& now) {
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
  scan.ranges = ranges;
  scan_.publish(scan);
}

void SimPublisher::publishObstacles(const Simulation& sim, const ros::Time& now) {
  rrt_replanner::ObstacleStates states;
  states.header.stamp = now;
  states.header.frame_id = frames_.global;
  visualization_msgs::MarkerArray markers = static_markers_;
  int id = 0;
  for (const ObstacleState& o : sim.obstacles()) {
    states.names.push_back(o.name);
    states.poses.push_back(toPoseMsg(o.pose));
    geometry_msgs::Twist twist;
    twist.linear.x = o.twist.vx;
    twist.linear.y = o.twist.vy;
    twist.angular.z = o.twist.wz;
    states.twists.push_back(twist);
    const MovingObstacle& spec = sim.world().moving_obstacles[id];
    const Footprint& f = spec.footprint;
    // The footprint box, centred where it is in the obstacle's base_link.
    const Point2 centre =
        apply(o.pose, Point2{0.5 * (f.min_x + f.max_x), 0.5 * (f.min_y + f.max_y)});
    visualization_msgs::Marker m =
        boxMarker(frames_.global, "moving_obstacles", id++, Pose2{centre.x, centre.y, o.pose.yaw},
                  f.length(), f.width(), 0.3, 0.25, 0.9f, 0.5f, 0.1f);
    m.header.stamp = now;
    markers.markers.push_back(m);
  }
  obstacles_.publish(states);
  if (!states.names.empty()) markers_.publish(markers);
}

void SimPublisher::publishClearance(const Simulation& sim, const ros::Time& now) {
  const ObstacleClearance clearance = sim.clearance();
  rrt_replanner::Clearance msg;
  msg.header.stamp = now;
  msg.header.frame_id = frames_.global;
  msg.distance = clearance.distance;
  msg.obstacle = clearance.obstacle;
  msg.period = ClearanceStatsParams{}.period;
  clearance_.publish(msg);
}

void SimPublisher::publishStaticMarkers(const Simulation& sim) {
  visualization_msgs::MarkerArray markers;
  int id = 0;
  for (const OrientedBox& wall : sim.world().walls()) {
    markers.markers.push_back(boxMarker(frames_.global, "walls", id++, wall.center, wall.size_x,
                                        wall.size_y, wall.height, 0.5 * wall.height, 0.4f, 0.4f,
                                        0.4f));
  }
  id = 0;
  for (const OrientedBox& block : sim.world().blocks) {
    markers.markers.push_back(boxMarker(frames_.global, "blocks", id++, block.center, block.size_x,
                                        block.size_y, block.height, 0.5 * block.height, 0.55f,
                                        0.42f, 0.3f));
  }
  static_markers_ = markers;
  markers_.publish(markers);
}

void SimPublisher::publishCollisions(const std::vector<CollisionEvent>& events,
                                     const double offset) {
  for (const CollisionEvent& e : events) {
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
