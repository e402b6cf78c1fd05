#include "ros_replanner.h"

#include <ros/console.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>
#include <limits>
#include <utility>

#include "planner_messages.h"
#include "rrt_replanner/world/input_resolution.h"

namespace rrt_replanner {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

geometry_msgs::TwistStamped toTwistMsg(const ControlCycle& cycle) {
  geometry_msgs::TwistStamped twist;
  twist.header.stamp = cycle.stamp;
  twist.twist.linear.x = cycle.command.linear;
  twist.twist.angular.z = cycle.command.angular;
  return twist;
}

RosReplanner::RosReplanner(const World& world, const PlannerSettings& settings, RobotFrames frames,
                           const std::size_t robot)
    : RosReplanner(settings, std::move(frames), robot, worldGoal(world, settings, robot)) {
  setStaticMap(world);
}

RosReplanner::RosReplanner(const PlannerSettings& settings, RobotFrames frames,
                           const std::size_t robot, std::optional<Point2> goal)
    : control_period_(settings.controlPeriod()),
      lockstep_(settings.lockstep),
      frames_(std::move(frames)),
      params_(settings.supervisor),
      robot_(robot),
      rng_(robotSeed(settings.seed, robot)),
      goal_(goal) {}

std::optional<Point2> RosReplanner::worldGoal(const World& world, const PlannerSettings& settings,
                                              const std::size_t robot) {
  if (!settings.use_world_goal) return std::nullopt;
  const Pose2& goal = world.robots.at(robot).goal;
  return Point2{goal.x, goal.y};
}

void RosReplanner::setStaticMap(const World& world) {
  supervisor_.reset();
  supervisor_.emplace(world, world.robots.at(robot_).footprint, params_, rng_);
  if (goal_) supervisor_->setGoal(*goal_);
}

void RosReplanner::onTf(const tf2_msgs::TFMessage& msg, const bool is_static) {
  for (const geometry_msgs::TransformStamped& transform : msg.transforms) {
    try {
      tf_.setTransform(transform, is_static ? "tf_static" : "tf", is_static);
    } catch (const tf2::TransformException& error) {
      ROS_WARN_THROTTLE(5.0, "planner_node: ignored a transform: %s", error.what());
    }
  }
  processScans();
  tryPeriod();
}

void RosReplanner::onOdom(const nav_msgs::Odometry& msg) {
  if (!isFinite(toPose2(msg.pose.pose))) {
    ROS_WARN_THROTTLE(5.0, "planner_node: ignored odometry with a non-finite pose");
    return;
  }
  if (msg.header.frame_id != frames_.odom || msg.child_frame_id != frames_.base) {
    ROS_WARN_THROTTLE(5.0,
                      "planner_node: ignored odometry of '%s' -> '%s': ~odom_frame is '%s', "
                      "~robot_base_frame '%s'",
                      msg.header.frame_id.c_str(), msg.child_frame_id.c_str(), frames_.odom.c_str(),
                      frames_.base.c_str());
    return;
  }
  odom_ = msg;
  tryPeriod();
}

void RosReplanner::onScan(const sensor_msgs::LaserScan& msg) {
  if (!(msg.angle_increment != 0.0f) || !std::isfinite(msg.angle_min) ||
      !std::isfinite(msg.angle_increment)) {
    ROS_WARN_THROTTLE(5.0, "planner_node: ignored a scan with non-finite or zero angles");
    return;
  }
  pending_scans_.push_back(msg);
  if (pending_scans_.size() > kScanQueue) {
    ROS_WARN_THROTTLE(5.0, "planner_node: dropped a scan: no %s -> %s at its stamp",
                      frames_.global.c_str(), pending_scans_.front().header.frame_id.c_str());
    pending_scans_.pop_front();
  }
  processScans();
  tryPeriod();
}

void RosReplanner::processScans() {
  while (!pending_scans_.empty()) {
    const sensor_msgs::LaserScan& scan = pending_scans_.front();
    if (!tf_.canTransform(frames_.global, scan.header.frame_id, scan.header.stamp)) return;
    const geometry_msgs::TransformStamped sensor =
        tf_.lookupTransform(frames_.global, scan.header.frame_id, scan.header.stamp);
    LaserScanData data = toScanData(scan, atInputResolution(toPose2(sensor.transform)));
    startClock(scan.header.stamp);
    data.time = coreTime(scan.header.stamp);
    if (supervisor_) supervisor_->onScan(data);
    last_scan_ = scan.header.stamp;
    ++scans_;
    pending_scans_.pop_front();
  }
}

std::string RosReplanner::onGoal(const geometry_msgs::PoseStamped& msg) {
  geometry_msgs::PoseStamped goal = msg;
  if (!goal.header.frame_id.empty() && goal.header.frame_id != frames_.global) {
    try {
      tf2::doTransform(msg, goal,
                       tf_.lookupTransform(frames_.global, msg.header.frame_id, ros::Time()));
    } catch (const tf2::TransformException& error) {
      return "a goal in frame '" + msg.header.frame_id + "': " + error.what();
    }
  }
  const Point2 point{goal.pose.position.x, goal.pose.position.y};
  if (!std::isfinite(point.x) || !std::isfinite(point.y))
    return "a goal with a non-finite position";
  goal_ = point;
  if (supervisor_) supervisor_->setGoal(point);
  return "";
}

void RosReplanner::onClock(const ros::Time& now) {
  if (lockstep_ || now < next_tick_) return;
  // Ticks fall on multiples of the period.
  next_tick_.fromSec((std::floor(now.toSec() / control_period_ + 1e-6) + 1.0) * control_period_);
  cycle(now);
}

void RosReplanner::cycle(const ros::Time& now) {
  const bool fresh = odom_ && (now - odom_->header.stamp).toSec() < kStaleOdom;
  if (odom_ && !fresh) {
    ROS_WARN_THROTTLE(5.0, "planner_node: odometry is older than %.2f s: stopped", kStaleOdom);
  }
  runCycle(now, fresh ? robotPose(ros::Time()) : std::nullopt);
}

void RosReplanner::onPeriod(const rrt_replanner::LockstepPeriod& msg) {
  if (!lockstep_) return;
  // A newer period replaces one whose inputs never came in (the simulator stepped on without it).
  period_ = msg;
  tryPeriod();
}

void RosReplanner::tryPeriod() {
  if (!period_ || !odom_) return;
  const ros::Time stamp = period_->header.stamp;
  if (odom_->header.stamp != stamp || last_scan_ < period_->last_scan) return;
  if (!tf_.canTransform(frames_.global, frames_.odom, stamp)) return;
  period_.reset();
  runCycle(stamp, robotPose(stamp));
}

std::optional<Pose2> RosReplanner::robotPose(const ros::Time& stamp) const {
  try {
    const Pose2 pose =
        compose(toPose2(tf_.lookupTransform(frames_.global, frames_.odom, stamp).transform),
                toPose2(odom_->pose.pose));
    if (isFinite(pose)) return pose;
  } catch (const tf2::TransformException& error) {
    ROS_WARN_THROTTLE(5.0, "planner_node: no %s -> %s yet: %s", frames_.global.c_str(),
                      frames_.odom.c_str(), error.what());
  }
  return std::nullopt;
}

void RosReplanner::startClock(const ros::Time& stamp) {
  if (origin_.isZero()) origin_ = stamp;
}

void RosReplanner::runCycle(const ros::Time& now, const std::optional<Pose2>& pose) {
  ControlCycle cycle;
  cycle.stamp = now;
  cycle.pose = pose;
  cycle.distance_to_goal = kNaN;
  if (pose && supervisor_) {
    startClock(now);
    cycle.command = supervisor_->control(atInputResolution(*pose), coreTime(now));
    if (supervisor_->hasGoal()) {
      cycle.distance_to_goal =
          norm(supervisor_->goal().x - pose->x, supervisor_->goal().y - pose->y);
    }
  }
  if (handler_) handler_(cycle);
}

}  // namespace rrt_replanner
