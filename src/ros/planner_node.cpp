// planner_node: the navigation supervisor (navigation/supervisor.h, the code `experiment episode`
// runs) as a ROS node. A thin translator: parameters into PlannerSettings (planner_settings.h)
// and RobotFrames (robot_frames.h); scan (with the laser's pose from tf) into the tracker; odom
// and map -> odom into the robot's pose; goals from the move_base action and move_base_simple/goal
// (move_base_server.h); the core's command, path, tree, tracked obstacles and state out as
// cmd_vel, plan, ~tree, ~obstacles and ~status, and its settings once on ~config (latched). It
// follows /clock when /use_sim_time is set (every time below is ROS time). Names: the robot's
// topics are relative to the node's namespace (a robot's nodes share it), what only this node says
// is private (the node is `planner` in the launch files: /planner/status), /clock, /tf and
// /tf_static are global.
//
// The static map is the world file's (~map_source world, the default), a map_server map file's
// (file, ~map_file) or each nav_msgs/OccupancyGrid on `map` (topic: it waits for the first, and
// plans on each new one); ~unknown_cells (occupied; or free) says what unknown cells are. Without
// ~world the robot's footprint is ~urdf's (the package's husky.urdf) and there is no world goal.
//
// Private parameters (defaults are the core's): world (file with the static map and the robot),
// algorithm (modified_rrt_star; rrt, rrt_star, modified_informed_rrt_star, modified_bit_star,
// drrt, rrtx), iterations (1000 per plan), step_length (1.0 m), search_radius (5.0 m),
// goal_tolerance (0.5 m), margin (0.1 m), horizon (8.0 s), seed (0), control_rate (20 Hz),
// max_linear (1.0 m/s), max_angular (1.5 rad/s), use_world_goal (false: wait for a goal; true: the
// world's goal is the action's first), lockstep (false: cycles on sim_node's lockstep/period,
// answered on lockstep/cmd_vel; see ros_replanner.h), planner_patience (0 s: for ever; see
// move_base_server.h); the frames: global_frame (map), odom_frame (odom), robot_base_frame
// (base_link), frame_prefix ("", put before the robot's two); robot (in a world of several robots,
// which one: by default the one whose namespace the node runs in, whose frames then carry that
// namespace as sim_node's do).
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rrt_replanner/PlanningStatus.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <optional>

#include "connections.h"
#include "map_source.h"
#include "move_base_server.h"
#include "planner_messages.h"
#include "planner_settings.h"
#include "robot_frames.h"
#include "ros_replanner.h"
#include "rrt_replanner/navigation/supervisor.h"
#include "rrt_replanner/world/world_loader.h"

namespace {

using namespace rrt_replanner;

class PlannerNode {
 public:
  // On `initial` when there is one, else on the first map of the topic; for robot_world's
  // robots[robot].
  PlannerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const World& robot_world,
              const std::optional<World>& initial, const PlannerSettings& settings,
              const RobotFrames& frames, const std::size_t robot)
      : params_(settings.supervisor),
        robot_world_(robot_world),
        unknown_cells_(settings.unknown_cells),
        core_(makeCore(initial, withoutWorldGoal(settings), frames, robot)),
        goals_(nh, core_, settings.planner_patience, [this] { publishStatus(ros::Time::now()); }) {
    if (!initial) {
      map_ = nh.subscribe("map", 1, &PlannerNode::onMap, this);
      ROS_INFO("planner_node: waiting for a map on %s", map_.getTopic().c_str());
    }
    cmd_vel_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    if (settings.lockstep)
      cmd_vel_stamped_ = nh.advertise<geometry_msgs::TwistStamped>("lockstep/cmd_vel", 10);
    plan_ = nh.advertise<nav_msgs::Path>("plan", 1, true);
    tree_ = pnh.advertise<visualization_msgs::Marker>("tree", 1, true);
    obstacles_ = pnh.advertise<visualization_msgs::MarkerArray>("obstacles", 1);
    status_ = pnh.advertise<rrt_replanner::PlanningStatus>("status", 10, true);
    // Once, latched: a recording of the run then says how to replay it (`experiment replay`).
    config_ = pnh.advertise<rrt_replanner::PlannerConfig>("config", 1, true);
    config_.publish(toConfigMsg(settings));
    core_.setHandler([this](const ControlCycle& cycle) { publish(cycle); });
    // tf comes in through the core's own buffer, so that a period's cycle runs the moment its
    // last transform arrives (a TransformListener fills its buffer behind the core's back).
    tf_ = nh.subscribe<tf2_msgs::TFMessage>(
        "/tf", 100, [this](const tf2_msgs::TFMessage::ConstPtr& msg) { core_.onTf(*msg, false); });
    tf_static_ = nh.subscribe<tf2_msgs::TFMessage>(
        "/tf_static", 100, [this](const tf2_msgs::TFMessage::ConstPtr& msg) {
          static_transforms_seen_ = true;
          core_.onTf(*msg, true);
        });
    odom_ = nh.subscribe<nav_msgs::Odometry>(
        "odom", 10, [this](const nav_msgs::Odometry::ConstPtr& msg) { core_.onOdom(*msg); });
    scan_ = nh.subscribe<sensor_msgs::LaserScan>(
        "scan", 5, [this](const sensor_msgs::LaserScan::ConstPtr& msg) { core_.onScan(*msg); });
    if (settings.lockstep) {
      period_ = nh.subscribe<rrt_replanner::LockstepPeriod>(
          "lockstep/period", 10, [this](const rrt_replanner::LockstepPeriod::ConstPtr& msg) {
            periods_seen_ = true;
            core_.onPeriod(*msg);
          });
      ready_ = nh.createWallTimer(ros::WallDuration(0.05), &PlannerNode::sayReady, this);
    } else if (ros::Time::isSimTime()) {
      // With sim time, control ticks on /clock: roscpp's timers poll a simulated clock once per
      // millisecond of wall time, which at 12 times real time is 12 ms of sim time late.
      clock_ = nh.subscribe<rosgraph_msgs::Clock>(
          "/clock", 10,
          [this](const rosgraph_msgs::Clock::ConstPtr& msg) { core_.onClock(msg->clock); });
    } else {
      control_ = nh.createTimer(ros::Duration(settings.controlPeriod()),
                                [this](const ros::TimerEvent&) { core_.cycle(ros::Time::now()); });
    }
    publishStatus(ros::Time::now());  // up (and, in lockstep, waiting for the first period)
    if (settings.use_world_goal) {
      geometry_msgs::PoseStamped goal;
      goal.header.frame_id = frames.global;
      goal.pose = toPoseMsg(robot_world.robots[robot].goal);
      goals_.sendGoal(goal);
    }
  }

 private:
  // Lockstep's start: once every input has a connected publisher, the static transforms (the
  // laser's mount) are in and every subscriber of the commands is connected (a recorder: the run's
  // first commands must reach it too), a zero-stamped command tells the simulator it may publish
  // its first period, until one comes. Without static transforms kStaticWait after the clock
  // started it goes ahead anyway: a robot_state_publisher started after the clock stood still waits
  // for it to move; a subscriber of the commands still not connected after kConnectWait, too.
  void sayReady(const ros::WallTimerEvent& event) {
    if (periods_seen_) {
      ready_.stop();
      return;
    }
    if (ros::Time::now().isZero()) return;  // the simulation's clock has not started yet
    if (ready_since_.isZero()) ready_since_ = event.current_real;
    const bool waited = (event.current_real - ready_since_).toSec() > kStaticWait;
    if (waited && !static_transforms_seen_) {
      ROS_WARN_ONCE("planner_node: no /tf_static after %.0f s: scans wait for the laser's pose",
                    kStaticWait);
    }
    const bool connected = tf_.getNumPublishers() > 0 && (static_transforms_seen_ || waited) &&
                           odom_.getNumPublishers() > 0 && scan_.getNumPublishers() > 0 &&
                           period_.getNumPublishers() > 0 &&
                           cmd_vel_stamped_.getNumSubscribers() > 0 &&
                           commandsConnected(event.current_real);
    if (connected) cmd_vel_stamped_.publish(geometry_msgs::TwistStamped());
  }

  // Whether everyone the master lists as a subscriber of cmd_vel and lockstep/cmd_vel is linked,
  // or some have not been for kConnectWait (a subscriber that died without unregistering).
  bool commandsConnected(const ros::WallTime& now) {
    if (subscribersConnected({&cmd_vel_, &cmd_vel_stamped_})) {
      unconnected_since_ = ros::WallTime();
      return true;
    }
    if (unconnected_since_.isZero()) unconnected_since_ = now;
    if ((now - unconnected_since_).toSec() <= kConnectWait) return false;
    ROS_WARN_ONCE("planner_node: a subscriber of the commands is not connected after %.0f s: ready",
                  kConnectWait);
    return true;
  }

  // The world's goal comes in through the action server, as any goal does.
  static PlannerSettings withoutWorldGoal(PlannerSettings settings) {
    settings.use_world_goal = false;
    return settings;
  }

  static RosReplanner makeCore(const std::optional<World>& initial, const PlannerSettings& settings,
                               const RobotFrames& frames, const std::size_t robot) {
    if (initial) return RosReplanner(*initial, settings, frames, robot);
    return RosReplanner(settings, frames, robot, std::nullopt);
  }

  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    const std::string& global = core_.frames().global;
    if (!msg->header.frame_id.empty() && msg->header.frame_id != global) {
      ROS_ERROR("planner_node: ignored a map in frame '%s': maps are in the global frame '%s'",
                msg->header.frame_id.c_str(), global.c_str());
      return;
    }
    try {
      const OccupancyGrid grid = toGrid(*msg);
      World world = withStaticMap(
          robot_world_, staticMapFromGrid(grid, GridRules{unknown_cells_}, kMapObstacleHeight));
      const size_t boxes = world.blocks.size();
      core_.setStaticMap(world);
      ROS_INFO("planner_node: planning on a %d x %d map of %.3f m cells (%zu obstacle boxes)",
               grid.width, grid.height, grid.resolution, boxes);
      publishStatus(ros::Time::now());  // no longer waiting, even before the next cycle
    } catch (const std::invalid_argument& error) {
      ROS_ERROR("planner_node: ignored a map on %s: %s", map_.getTopic().c_str(), error.what());
    }
  }

  void publish(const ControlCycle& cycle) {
    const geometry_msgs::TwistStamped twist = toTwistMsg(cycle);
    cmd_vel_.publish(twist.twist);
    if (core_.lockstep()) cmd_vel_stamped_.publish(twist);
    distance_to_goal_ = cycle.distance_to_goal;
    if (!core_.hasStaticMap()) {
      publishStatus(cycle.stamp);
      return;
    }
    goals_.onCycle(cycle);
    publishPlanAndTree(cycle.stamp);
    if (core_.scans() != scans_shown_) {
      scans_shown_ = core_.scans();
      obstacles_.publish(obstacleMarkers(core_.supervisor().tracker().predictions(),
                                         core_.coreTime(cycle.stamp), params_.horizon, cycle.stamp,
                                         core_.frames().global));
    }
    publishStatus(cycle.stamp);
  }

  void publishPlanAndTree(const ros::Time& now) {
    const Supervisor& supervisor = core_.supervisor();
    const std::vector<Pose2>& path = supervisor.path();
    const bool changed = path.size() != shown_path_.size() ||
                         !std::equal(path.begin(), path.end(), shown_path_.begin(),
                                     [](const Pose2& a, const Pose2& b) {
                                       return a.x == b.x && a.y == b.y && a.yaw == b.yaw;
                                     });
    if (changed) {
      shown_path_ = path;
      plan_.publish(toPathMsg(path, now, core_.frames().global));
    }
    // The tree grows with every search: shown at most twice a second (it can be large).
    const long searches = supervisor.stats().replans + (supervisor.stats().first_plan_ms > 0);
    if ((changed || searches != tree_searches_) && (now - tree_stamp_).toSec() >= 0.5) {
      tree_searches_ = searches;
      tree_stamp_ = now;
      tree_.publish(treeMarker(supervisor.planner().tree(), now, core_.frames().global));
    }
  }

  void publishStatus(const ros::Time& now) {
    rrt_replanner::PlanningStatus status;
    status.header.stamp = now;
    status.header.frame_id = core_.frames().global;
    status.algorithm = params_.algorithm;
    if (!core_.hasStaticMap()) {
      status.state = "waiting_for_map";
      status_.publish(status);
      return;
    }
    const Supervisor& supervisor = core_.supervisor();
    const SupervisorStats& stats = supervisor.stats();
    if (stats.replans != status_replans_) {
      status_replans_ = stats.replans;
      last_replan_time_ = now;
    }
    status.state = toString(supervisor.state());
    status.has_goal = supervisor.hasGoal();
    status.goal.x = supervisor.goal().x;
    status.goal.y = supervisor.goal().y;
    status.distance_to_goal = distance_to_goal_;
    status.replans = stats.replans;
    status.first_plan_ms = stats.first_plan_ms;
    status.last_replan_time = last_replan_time_;
    status.last_replan_ms = stats.replan_ms.empty() ? 0.0 : stats.replan_ms.back();
    status.last_replan_outcome =
        stats.replan_outcomes.empty() ? "" : toString(stats.replan_outcomes.back());
    status.reason = stats.last_reason.toString();
    status.tracked_obstacles = static_cast<int>(supervisor.tracker().tracks().size());
    status_.publish(status);
  }

  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  static constexpr double kStaticWait = 3.0;   // s of wall time
  static constexpr double kConnectWait = 5.0;  // s of wall time

  SupervisorParams params_;
  const World robot_world_;  // the robot, and the world whose static part a map replaces
  const UnknownCells unknown_cells_;
  RosReplanner core_;
  MoveBaseServer goals_;
  ros::Publisher cmd_vel_, cmd_vel_stamped_, plan_, tree_, obstacles_, status_, config_;
  ros::Subscriber tf_, tf_static_, odom_, scan_, period_, clock_, map_;
  ros::Timer control_;
  ros::WallTimer ready_;
  ros::WallTime ready_since_, unconnected_since_;
  bool periods_seen_{false}, static_transforms_seen_{false};
  long scans_shown_{0};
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

  std::unique_ptr<PlannerNode> node;
  try {
    PlannerSettings settings = readPlannerSettings(pnh);
    const World robot_world = robotWorld(settings);
    const std::size_t robot = robotIndex(robot_world, settings, ros::this_node::getNamespace());
    settings.robot = robot_world.robots[robot].name;  // in the config: which robot a replay drives
    const RobotFrames frames = inNamespace(readRobotFrames(pnh), robot_world.robots[robot].ns);
    node = std::make_unique<PlannerNode>(nh, pnh, robot_world, initialWorld(robot_world, settings),
                                         settings, frames, robot);
  } catch (const std::exception& error) {
    ROS_FATAL("planner_node: %s", error.what());
    return 2;
  }
  ros::spin();
  return 0;
}
