// The navigation supervisor (navigation/supervisor.h) fed with ROS messages: what planner_node
// does with what it receives, and what `experiment replay` does with a bag, in one place. No ROS
// communication here: planner_node subscribes and publishes, the replay reads a bag, and both
// hand every message to this class in the order it came.
//
// A control cycle runs
// - without lockstep, on every multiple of the control period of the clock (onClock), or at once
//   on a wall-clock timer (cycle): the latest pose and scans, whatever has arrived;
// - in lockstep, once everything of a period announced on lockstep/period is in: the odometry
//   stamped with the period, tf's map -> odom at that stamp, and the latest scan the simulator
//   published.
// Frames (REP 105, robot_frames.h): the robot's pose is the global frame's -> odom frame's
// transform from tf composed with the odometry (odom frame -> base frame: other odometry is
// ignored); each scan's frame is its header's, placed in the global frame by tf at its stamp. The
// cycle then sees exactly what `experiment episode --latency zero` sees, in
//   whatever order the messages came.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <rrt_replanner/LockstepPeriod.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/buffer_core.h>
#include <tf2_msgs/TFMessage.h>

#include <deque>
#include <functional>
#include <optional>
#include <random>
#include <string>

#include "planner_settings.h"
#include "robot_frames.h"
#include "rrt_replanner/navigation/supervisor.h"

namespace rrt_replanner {

// What one control cycle came to.
struct ControlCycle {
  ros::Time stamp;            // the time the command is for
  FollowerCommand command;    // zero without a fresh pose
  std::optional<Pose2> pose;  // the robot's in the global frame, when fresh
  double distance_to_goal;    // m; NaN without a goal or a pose
};

// The command a cycle sends (/cmd_vel is its twist; lockstep/cmd_vel all of it): stamped with
// the cycle, linear x and angular z, zero elsewhere.
geometry_msgs::TwistStamped toTwistMsg(const ControlCycle& cycle);

class RosReplanner {
 public:
  using CycleHandler = std::function<void(const ControlCycle&)>;
  static constexpr double kStaleOdom = 0.5;      // s: older odometry stops the robot
  static constexpr std::size_t kScanQueue = 10;  // scans waiting for tf, as tf2's MessageFilter

  // With the world's goal when settings.use_world_goal (else the first goal message's).
  // For world.robots[robot]: its footprint, its world goal, and random numbers of its own
  // (robotSeed), as the episode's supervisor of that robot has.
  RosReplanner(const World& world, const PlannerSettings& settings, RobotFrames frames,
               std::size_t robot = 0);
  // Without a static map yet: cycles command a stop until setStaticMap(). With `goal` as if it
  // had come in a message.
  RosReplanner(const PlannerSettings& settings, RobotFrames frames, std::size_t robot,
               std::optional<Point2> goal);
  // world.robots[robot]'s goal when settings.use_world_goal, else none.
  static std::optional<Point2> worldGoal(const World& world, const PlannerSettings& settings,
                                         std::size_t robot);

  // A new static map (its walls and blocks; the robot's footprint): the supervisor starts over on
  // it, with the goal it had. Throws std::invalid_argument as the Supervisor does.
  void setStaticMap(const World& world);
  bool hasStaticMap() const { return supervisor_.has_value(); }

  void setHandler(CycleHandler handler) { handler_ = std::move(handler); }

  void onTf(const tf2_msgs::TFMessage& msg, bool is_static);
  void onOdom(const nav_msgs::Odometry& msg);
  // Waits in a queue until tf has the laser's pose at the scan's stamp: the pose of the moment
  // before or after would misplace walls, and walls misplaced become phantom obstacles.
  void onScan(const sensor_msgs::LaserScan& msg);
  // "" when the goal was taken, else why not (one line).
  std::string onGoal(const geometry_msgs::PoseStamped& msg);
  // No goal: the robot stands still from the next cycle on.
  void clearGoal() {
    goal_.reset();
    if (supervisor_) supervisor_->clearGoal();
  }
  // The goal failed for good (Supervisor::giveUp).
  void giveUp() {
    if (supervisor_) supervisor_->giveUp();
  }
  void onClock(const ros::Time& now);                       // without lockstep, under sim time
  void onPeriod(const rrt_replanner::LockstepPeriod& msg);  // in lockstep
  void cycle(const ros::Time& now);  // one control cycle now, on the latest pose

  bool lockstep() const { return lockstep_; }
  const RobotFrames& frames() const { return frames_; }
  // The core's time for a stamp: seconds since the first stamp the core was given (a double
  // holds an epoch's seconds to a quarter of a microsecond only; and a lockstep run's clock then
  // reads as its episode's: 0 at the first period).
  double coreTime(const ros::Time& stamp) const { return (stamp - origin_).toSec(); }
  const Supervisor& supervisor() const { return *supervisor_; }  // only with a static map
  long scans() const { return scans_; }

 private:
  void processScans();
  void tryPeriod();
  void runCycle(const ros::Time& now, const std::optional<Pose2>& pose);
  // The robot's pose in the map at `stamp` (zero: the latest) from odometry and tf.
  std::optional<Pose2> robotPose(const ros::Time& stamp) const;
  // Makes `stamp` the core's time 0 unless it has one.
  void startClock(const ros::Time& stamp);

  const double control_period_;
  const bool lockstep_;
  const RobotFrames frames_;
  const SupervisorParams params_;
  const std::size_t robot_;  // which of a world's robots this one is
  std::mt19937_64 rng_;      // the seed's; declared before the supervisor that holds it
  std::optional<Supervisor> supervisor_;
  std::optional<Point2> goal_;  // the latest goal taken, for a supervisor on a new map
  tf2::BufferCore tf_;
  CycleHandler handler_;
  std::deque<sensor_msgs::LaserScan> pending_scans_;
  long scans_{0};
  ros::Time last_scan_;  // stamp of the latest scan given to the tracker
  std::optional<nav_msgs::Odometry> odom_;
  std::optional<rrt_replanner::LockstepPeriod> period_;  // announced, its cycle not run yet
  ros::Time next_tick_;
  ros::Time origin_;  // zero until the first scan or cycle
};

}  // namespace rrt_replanner
