// planner_node: the replanning core (planning/replanner.h, the code `experiment episode` runs) as a
// ROS node. A thin translator: parameters into ReplannerParams; /scan (with the laser's pose from
// tf) into the tracker; /odom and map -> odom into the robot's pose; /move_base_simple/goal into
// a goal; the core's command, path, tree, tracked obstacles and state out as /cmd_vel, /plan,
// /planner/tree, /planner/obstacles and /planner/status. It follows /clock when /use_sim_time is
// set (every time below is ROS time).
//
// Private parameters (defaults are the core's): world (file with the static map, required),
// algorithm (modified_rrt_star; rrt, rrt_star, modified_informed_rrt_star, drrt), iterations
// (1000 per plan), step_length (1.0 m), search_radius (5.0 m), goal_tolerance (0.5 m), margin
// (0.1 m), horizon (8.0 s), seed (0), control_rate (20 Hz), max_linear (1.0 m/s), max_angular
// (1.5 rad/s), use_world_goal (false: wait for /move_base_simple/goal).
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <message_filters/subscriber.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rrt_replanner/PlanningStatus.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/message_filter.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "node_params.h"
#include "planner_messages.h"
#include "rrt_replanner/planning/replanner.h"
#include "rrt_replanner/world/world_loader.h"

namespace {

using namespace rrt_replanner;

// ReplannerParams from the private parameters; throws std::invalid_argument naming a bad one.
ReplannerParams readParams(const ros::NodeHandle& pnh) {
  ReplannerParams p;
  p.algorithm = param(pnh, "algorithm", p.algorithm);
  p.iterations = param(pnh, "iterations", static_cast<int>(p.iterations));
  p.planning.step_length = param(pnh, "step_length", p.planning.step_length);
  p.planning.search_radius = param(pnh, "search_radius", p.planning.search_radius);
  p.goal_tolerance = param(pnh, "goal_tolerance", p.goal_tolerance);
  p.checker.margin = param(pnh, "margin", p.checker.margin);
  p.horizon = param(pnh, "horizon", p.horizon);
  p.follower.max_linear = param(pnh, "max_linear", p.follower.max_linear);
  p.follower.max_angular = param(pnh, "max_angular", p.follower.max_angular);
  const auto positive = [](const double value, const char* name) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string("~") + name + " must be a positive number");
    }
  };
  if (p.iterations < 1) throw std::invalid_argument("~iterations must be positive");
  positive(p.horizon, "horizon");
  positive(p.follower.max_linear, "max_linear");
  positive(p.follower.max_angular, "max_angular");
  if (!(p.checker.margin >= 0.0) || !std::isfinite(p.checker.margin)) {
    throw std::invalid_argument("~margin must be a non-negative number");
  }
  return p;  // the rest is validated by the core (PlannerParams::validate, Replanner)
}

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle& nh, const ros::NodeHandle& pnh, const World& world,
              const ReplannerParams& params, unsigned long seed, double control_rate)
      : params_(params),
        control_period_(1.0 / control_rate),
        rng_(seed),
        replanner_(world, world.robot.footprint, params, rng_),
        tf_listener_(tf_buffer_),
        scan_(nh, "/scan", 5),
        scan_filter_(scan_, tf_buffer_, "map", 10, nh) {
    cmd_vel_ = nh.advertise<geometry_msgs::Twist>("/cmd_vel", 10);
    plan_ = nh.advertise<nav_msgs::Path>("/plan", 1, true);
    tree_ = nh.advertise<visualization_msgs::Marker>("/planner/tree", 1, true);
    obstacles_ = nh.advertise<visualization_msgs::MarkerArray>("/planner/obstacles", 1);
    status_ = nh.advertise<rrt_replanner::PlanningStatus>("/planner/status", 10, true);
    odom_ = nh.subscribe("/odom", 10, &PlannerNode::onOdom, this);
    // A scan waits until tf knows the laser's pose at its stamp: the pose of the moment before
    // or after would misplace walls, and walls misplaced become phantom obstacles.
    scan_filter_.registerCallback(&PlannerNode::onScan, this);
    goal_ = nh.subscribe("/move_base_simple/goal", 5, &PlannerNode::onGoal, this);
    if (param(pnh, "use_world_goal", false)) {
      replanner_.setGoal(Point2{world.robot.goal.x, world.robot.goal.y});
    }
    // With sim time, control ticks on /clock: roscpp's timers poll a simulated clock once per
    // millisecond of wall time, which at 12 times real time is 12 ms of sim time late. Ticks fall
    // on multiples of the period, where a lockstep simulator waits for them.
    if (ros::Time::isSimTime()) {
      clock_ = nh.subscribe("/clock", 10, &PlannerNode::onClock, this);
    } else {
      control_ = nh.createTimer(control_period_, &PlannerNode::onControl, this);
    }
  }

 private:
  void onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
    const Pose2 pose = toPose2(msg->pose.pose);
    if (!isFinite(pose)) {
      ROS_WARN_THROTTLE(5.0, "planner_node: ignored /odom with a non-finite pose");
      return;
    }
    odom_pose_ = pose;
    odom_frame_ = msg->header.frame_id;
    odom_stamp_ = msg->header.stamp;
  }

  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    if (!(msg->angle_increment != 0.0f) || !std::isfinite(msg->angle_min) ||
        !std::isfinite(msg->angle_increment)) {
      ROS_WARN_THROTTLE(5.0, "planner_node: ignored /scan with non-finite or zero angles");
      return;
    }
    geometry_msgs::TransformStamped sensor;  // the laser in the map at the scan's time
    try {
      sensor = tf_buffer_.lookupTransform("map", msg->header.frame_id, msg->header.stamp);
    } catch (const tf2::TransformException& error) {
      ROS_WARN_THROTTLE(5.0, "planner_node: no map -> %s for /scan yet: %s",
                        msg->header.frame_id.c_str(), error.what());
      return;
    }
    replanner_.onScan(toScanData(*msg, toPose2(sensor.transform)));
    ++scans_;
  }

  void onGoal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
    geometry_msgs::PoseStamped goal = *msg;
    if (!goal.header.frame_id.empty() && goal.header.frame_id != "map") {
      try {
        goal = tf_buffer_.transform(goal, "map", ros::Duration(0.1));
      } catch (const tf2::TransformException& error) {
        ROS_ERROR("planner_node: ignored a goal in frame '%s': %s", msg->header.frame_id.c_str(),
                  error.what());
        return;
      }
    }
    const Point2 point{goal.pose.position.x, goal.pose.position.y};
    if (!std::isfinite(point.x) || !std::isfinite(point.y)) {
      ROS_ERROR("planner_node: ignored a goal with a non-finite position");
      return;
    }
    ROS_INFO("planner_node: new goal (%.2f, %.2f)", point.x, point.y);
    replanner_.setGoal(point);
  }

  // The robot's pose in the map: odometry composed with map -> odom; false when there is none.
  bool robotPose(Pose2& pose) {
    if (odom_frame_.empty()) return false;
    try {
      const geometry_msgs::TransformStamped map_odom =
          tf_buffer_.lookupTransform("map", odom_frame_, ros::Time(0));
      pose = compose(toPose2(map_odom.transform), odom_pose_);
      return isFinite(pose);
    } catch (const tf2::TransformException& error) {
      ROS_WARN_THROTTLE(5.0, "planner_node: no map -> %s yet: %s", odom_frame_.c_str(),
                        error.what());
      return false;
    }
  }

  void onClock(const rosgraph_msgs::Clock::ConstPtr& msg) {
    if (msg->clock < next_tick_) return;
    const double period = control_period_.toSec();
    next_tick_.fromSec((std::floor(msg->clock.toSec() / period + 1e-6) + 1.0) * period);
    onControl(ros::TimerEvent());
  }

  void onControl(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    geometry_msgs::Twist twist;  // stop unless the core says otherwise
    Pose2 pose;
    const bool fresh = !odom_stamp_.isZero() && (now - odom_stamp_).toSec() < kStaleOdom;
    if (fresh && robotPose(pose)) {
      const FollowerCommand command = replanner_.control(pose, now.toSec());
      twist.linear.x = command.linear;
      twist.angular.z = command.angular;
      distance_to_goal_ = replanner_.hasGoal()
                              ? norm(replanner_.goal().x - pose.x, replanner_.goal().y - pose.y)
                              : kNaN;
    } else if (!odom_stamp_.isZero()) {
      ROS_WARN_THROTTLE(5.0, "planner_node: /odom is older than %.2f s: stopped", kStaleOdom);
    }
    cmd_vel_.publish(twist);
    publishPlanAndTree(now);
    if (scans_ != scans_shown_) {
      scans_shown_ = scans_;
      obstacles_.publish(
          obstacleMarkers(replanner_.tracker().predictions(), now.toSec(), params_.horizon, now));
    }
    publishStatus(now);
  }

  void publishPlanAndTree(const ros::Time& now) {
    const std::vector<Pose2>& path = replanner_.path();
    const bool changed = path.size() != shown_path_.size() ||
                         !std::equal(path.begin(), path.end(), shown_path_.begin(),
                                     [](const Pose2& a, const Pose2& b) {
                                       return a.x == b.x && a.y == b.y && a.yaw == b.yaw;
                                     });
    if (changed) {
      shown_path_ = path;
      plan_.publish(toPathMsg(path, now));
    }
    // The tree grows with every search: shown at most twice a second (it can be large).
    const long searches = replanner_.stats().replans + (replanner_.stats().first_plan_ms > 0);
    if ((changed || searches != tree_searches_) && (now - tree_stamp_).toSec() >= 0.5) {
      tree_searches_ = searches;
      tree_stamp_ = now;
      tree_.publish(treeMarker(replanner_.planner().tree(), now));
    }
  }

  void publishStatus(const ros::Time& now) {
    const ReplannerStats& stats = replanner_.stats();
    if (stats.replans != status_replans_) {
      status_replans_ = stats.replans;
      last_replan_time_ = now;
    }
    rrt_replanner::PlanningStatus status;
    status.header.stamp = now;
    status.header.frame_id = "map";
    status.state = toString(replanner_.state());
    status.algorithm = params_.algorithm;
    status.has_goal = replanner_.hasGoal();
    status.goal.x = replanner_.goal().x;
    status.goal.y = replanner_.goal().y;
    status.distance_to_goal = distance_to_goal_;
    status.replans = stats.replans;
    status.first_plan_ms = stats.first_plan_ms;
    status.last_replan_time = last_replan_time_;
    status.last_replan_ms = stats.replan_ms.empty() ? 0.0 : stats.replan_ms.back();
    status.last_replan_outcome =
        stats.replan_outcomes.empty() ? "" : toString(stats.replan_outcomes.back());
    status.reason = stats.last_reason;
    status.tracked_obstacles = static_cast<int>(replanner_.tracker().tracks().size());
    status_.publish(status);
  }

  static constexpr double kStaleOdom = 0.5;  // s
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  ReplannerParams params_;
  ros::Duration control_period_;
  std::mt19937_64 rng_;  // the seed's; declared before the replanner that holds it
  Replanner replanner_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Publisher cmd_vel_, plan_, tree_, obstacles_, status_;
  ros::Subscriber odom_, goal_, clock_;
  message_filters::Subscriber<sensor_msgs::LaserScan> scan_;
  tf2_ros::MessageFilter<sensor_msgs::LaserScan> scan_filter_;
  ros::Timer control_;
  ros::Time next_tick_;
  Pose2 odom_pose_;
  std::string odom_frame_;
  ros::Time odom_stamp_;
  long scans_{0}, scans_shown_{0};
  std::vector<Pose2> shown_path_;
  long tree_searches_{-1};
  ros::Time tree_stamp_;
  long status_replans_{0};
  ros::Time last_replan_time_;
  double distance_to_goal_{kNaN};
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "planner_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");

  std::string world_file;
  if (!rrt_replanner::worldParam(pnh, "planner_node", ", for the static map", world_file)) {
    return 2;
  }
  std::unique_ptr<PlannerNode> node;
  try {
    const ReplannerParams params = readParams(pnh);
    const int seed = param(pnh, "seed", 0);
    const double control_rate = param(pnh, "control_rate", 20.0);
    if (seed < 0) throw std::invalid_argument("~seed must be non-negative");
    if (!(control_rate > 0.0) || !std::isfinite(control_rate)) {
      throw std::invalid_argument("~control_rate must be a positive number");
    }
    node = std::make_unique<PlannerNode>(nh, pnh, loadWorld(world_file), params,
                                         static_cast<unsigned long>(seed), control_rate);
  } catch (const std::exception& error) {
    ROS_FATAL("planner_node: %s", error.what());
    return 2;
  }
  ros::spin();
  return 0;
}
