#include "sim_publisher.h"

#include <rosgraph_msgs/Clock.h>
#include <rrt_replanner/ObstacleStates.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include "pose_messages.h"

namespace rrt_replanner {
namespace {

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

SimPublisher::SimPublisher(ros::NodeHandle& nh, const Simulation& sim, const RobotFrames& frames)
    : global_frame_(frames.global),
      clock_(nh.advertise<rosgraph_msgs::Clock>("/clock", 10)),
      markers_(nh.advertise<visualization_msgs::MarkerArray>("world/markers", 10, true)),
      obstacles_(nh.advertise<rrt_replanner::ObstacleStates>("obstacles/ground_truth", 10)),
      tf_(nh.advertise<tf2_msgs::TFMessage>("/tf", 100)) {
  const std::vector<RobotSpec>& specs = sim.world().robots;
  robots_.reserve(specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    ros::NodeHandle robot_nh = robotHandle(nh, specs[i]);
    robots_.emplace_back(robot_nh, i, inNamespace(frames, specs[i].ns));
  }
}

std::vector<const ros::Publisher*> SimPublisher::publishers() const {
  std::vector<const ros::Publisher*> all{&clock_, &markers_, &obstacles_, &tf_};
  for (const RobotTopics& robot : robots_) {
    for (const ros::Publisher* publisher : robot.publishers()) all.push_back(publisher);
  }
  return all;
}

std::vector<const ros::Publisher*> SimPublisher::jointStates() const {
  std::vector<const ros::Publisher*> all;
  for (const RobotTopics& robot : robots_) all.push_back(&robot.jointStates());
  return all;
}

void SimPublisher::publishClock(const ros::Time& now) {
  rosgraph_msgs::Clock clock;
  clock.clock = now;
  clock_.publish(clock);
}

void SimPublisher::publishState(const Simulation& sim, const ros::Time& now) {
  tf2_msgs::TFMessage tf;
  for (RobotTopics& robot : robots_) robot.publishState(sim, now, tf);
  tf_.publish(tf);
}

void SimPublisher::publishJoints(const Simulation& sim, const ros::Time& now) {
  for (RobotTopics& robot : robots_) robot.publishJoints(sim, now);
}

void SimPublisher::publishScans(Simulation& sim, const ros::Time& now) {
  for (RobotTopics& robot : robots_) robot.publishScan(sim, now);
}

void SimPublisher::publishClearance(const Simulation& sim, const ros::Time& now) {
  for (RobotTopics& robot : robots_) robot.publishClearance(sim, now);
}

void SimPublisher::publishCollisions(Simulation& sim, const double offset) {
  for (RobotTopics& robot : robots_) robot.publishCollisions(sim, offset);
}

void SimPublisher::publishObstacles(const Simulation& sim, const ros::Time& now) {
  rrt_replanner::ObstacleStates states;
  states.header.stamp = now;
  states.header.frame_id = global_frame_;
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
        boxMarker(global_frame_, "moving_obstacles", id++, Pose2{centre.x, centre.y, o.pose.yaw},
                  f.length(), f.width(), 0.3, 0.25, 0.9f, 0.5f, 0.1f);
    m.header.stamp = now;
    markers.markers.push_back(m);
  }
  obstacles_.publish(states);
  if (!states.names.empty()) markers_.publish(markers);
}

void SimPublisher::publishStaticMarkers(const Simulation& sim) {
  visualization_msgs::MarkerArray markers;
  int id = 0;
  for (const OrientedBox& wall : sim.world().walls()) {
    markers.markers.push_back(boxMarker(global_frame_, "walls", id++, wall.center, wall.size_x,
                                        wall.size_y, wall.height, 0.5 * wall.height, 0.4f, 0.4f,
                                        0.4f));
  }
  id = 0;
  for (const OrientedBox& block : sim.world().blocks) {
    markers.markers.push_back(boxMarker(global_frame_, "blocks", id++, block.center, block.size_x,
                                        block.size_y, block.height, 0.5 * block.height, 0.55f,
                                        0.42f, 0.3f));
  }
  static_markers_ = markers;
  markers_.publish(markers);
}

}  // namespace rrt_replanner
