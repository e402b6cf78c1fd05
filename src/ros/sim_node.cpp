// sim_node: the ODE Husky simulator as a ROS node. A translator: parameters into SimParams and
// SimLoopParams, cmd_vel into Simulation::command, the services into SimClock, the core's state
// into messages (SimPublisher). SimClock decides what goes out before each physics step, when
// to wait for a lockstep controller, when the run is paused and how long to sleep; the node
// publishes, waits and sleeps. It drives the clock: /use_sim_time nodes follow /clock.
//
// Private parameters (defaults are the core's): world (file, required), physics_rate (1000 Hz),
// real_time_factor (1.0; 0 = as fast as possible), laser_rays (720), laser_fov (4.712 rad),
// laser_range_max (30 m), laser_rate (20 Hz), seed (0), state_rate (50 Hz: odom, tf, ground
// truth), joint_state_rate (10 Hz: the wheels, for robot_state_publisher, which asks the master
// for a parameter on every message: at 50 Hz and 12 times real time that was a quarter of a core),
// obstacle_rate (10 Hz), paused (false), lockstep (false), lockstep_period (0.05 s),
// lockstep_timeout (1.0 s of wall time: a period steps on without its answer only once nothing
// has published lockstep/cmd_vel for that long); the frames: global_frame (map), odom_frame
// (odom), robot_base_frame (base_link) and frame_prefix ("", put before the robot's frames, the
// laser's too: the URDF's laser link), robot_frames.h.
// Topics are relative to the node's namespace but /clock and /tf (sim_publisher.h).
// Commands: cmd_vel (geometry_msgs/Twist), or in lockstep lockstep/cmd_vel
// (geometry_msgs/TwistStamped, the handshake of lockstep_server.h at every lockstep_period).
// A world of several robots (`robots:`) has each robot's topics, commands and lockstep handshake
// in its namespace (husky_1/cmd_vel, husky_1/odom, ...), its frames prefixed with it
// (husky_1/base_link: robot_frames.h's inNamespace); the world's topics stay in the node's.
// ROS time is sim time plus SimClock::kStart, and goes on across resets (sim_clock.h).
// Services: ~reset (std_srvs/Empty), ~pause (std_srvs/SetBool), ~step (std_srvs/Trigger: one
// laser period while paused).
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <std_srvs/Empty.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "lockstep_server.h"
#include "node_params.h"
#include "robot_frames.h"
#include "robot_topics.h"
#include "rrt_replanner/sim/sim_clock.h"
#include "rrt_replanner/sim/simulation.h"
#include "rrt_replanner/sim/vehicle_model.h"
#include "rrt_replanner/world/world_loader.h"
#include "sim_publisher.h"

namespace rrt_replanner {
namespace {

struct NodeSettings {
  std::string world_file;
  SimParams sim;
  SimLoopParams loop;
  RobotFrames frames;
  double lockstep_timeout{1.0};  // s of wall time
};

// The private parameters, or nothing after a ROS_FATAL naming what is wrong.
std::optional<NodeSettings> readSettings(const ros::NodeHandle& pnh) {
  NodeSettings s;
  if (!worldParam(pnh, "sim_node", "", s.world_file)) return std::nullopt;
  s.sim.physics_rate = param(pnh, "physics_rate", s.sim.physics_rate);
  s.sim.laser.rays = param(pnh, "laser_rays", s.sim.laser.rays);
  s.sim.laser.fov = param(pnh, "laser_fov", s.sim.laser.fov);
  s.sim.laser.range_max = param(pnh, "laser_range_max", s.sim.laser.range_max);
  s.sim.laser.rate = param(pnh, "laser_rate", s.sim.laser.rate);
  s.sim.seed = static_cast<unsigned long>(param(pnh, "seed", 0));
  s.loop.real_time_factor = param(pnh, "real_time_factor", s.loop.real_time_factor);
  s.loop.state_rate = param(pnh, "state_rate", s.loop.state_rate);
  s.loop.joint_state_rate = param(pnh, "joint_state_rate", s.loop.joint_state_rate);
  s.loop.obstacle_rate = param(pnh, "obstacle_rate", s.loop.obstacle_rate);
  s.loop.paused = param(pnh, "paused", s.loop.paused);
  s.loop.lockstep = param(pnh, "lockstep", s.loop.lockstep);
  s.loop.lockstep_period = param(pnh, "lockstep_period", s.loop.lockstep_period);
  s.lockstep_timeout = param(pnh, "lockstep_timeout", s.lockstep_timeout);
  try {
    s.frames = readRobotFrames(pnh, kLaserLink);
    s.sim.validate();
    s.loop.validate();
    if (s.loop.lockstep && !(s.lockstep_timeout > 0.0)) {
      throw std::invalid_argument("lockstep_timeout must be > 0");
    }
  } catch (const std::invalid_argument& error) {
    ROS_FATAL("sim_node: %s", error.what());
    return std::nullopt;
  }
  return s;
}

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class SimNode {
 public:
  // Throws what Simulation's constructor throws.
  SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const NodeSettings& settings);
  void run();

 private:
  void turn();
  void publish(const Due& due, const ros::Time& stamp);
  void awaitController(const ros::Time& stamp);
  void onCmdVel(std::size_t robot, const geometry_msgs::Twist& msg);
  bool onReset(std_srvs::Empty::Request& req, std_srvs::Empty::Response& res);
  bool onPause(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);
  bool onStep(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);

  Simulation sim_;
  SimClock clock_;
  SimPublisher publisher_;
  std::unique_ptr<LockstepServer> lockstep_;  // in lockstep only
  std::vector<ros::Subscriber> cmd_vel_;      // otherwise, one per robot
  ros::ServiceServer reset_, pause_, step_;
  ros::Time last_scan_;  // zero: none yet
  bool warned_unhealthy_{false};
};

SimNode::SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const NodeSettings& settings)
    : sim_(loadWorld(settings.world_file), settings.sim),
      clock_(settings.loop, settings.sim),
      publisher_(nh, sim_, settings.frames),
      reset_(pnh.advertiseService("reset", &SimNode::onReset, this)),
      pause_(pnh.advertiseService("pause", &SimNode::onPause, this)),
      step_(pnh.advertiseService("step", &SimNode::onStep, this)) {
  std::vector<ros::NodeHandle> robot_handles;
  for (const RobotSpec& spec : sim_.world().robots) robot_handles.push_back(robotHandle(nh, spec));
  if (settings.loop.lockstep) {
    lockstep_ = std::make_unique<LockstepServer>(robot_handles, sim_, settings.lockstep_timeout);
    return;
  }
  for (std::size_t i = 0; i < robot_handles.size(); ++i) {
    cmd_vel_.push_back(robot_handles[i].subscribe<geometry_msgs::Twist>(
        "cmd_vel", 10,
        [this, i](const geometry_msgs::Twist::ConstPtr& msg) { onCmdVel(i, *msg); }));
  }
}

void SimNode::onCmdVel(const std::size_t robot, const geometry_msgs::Twist& msg) {
  if (!sim_.command(robot, msg.linear.x, msg.angular.z)) {
    ROS_WARN_THROTTLE(5.0, "sim_node: dropped a non-finite %s", cmd_vel_[robot].getTopic().c_str());
  }
}

bool SimNode::onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  clock_.reset(sim_.time());
  sim_.reset();
  return true;
}

bool SimNode::onPause(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
  clock_.setPaused(req.data);
  res.success = true;
  return true;
}

bool SimNode::onStep(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  clock_.requestStep();
  res.success = true;
  return true;
}

void SimNode::run() {
  publisher_.publishStaticMarkers(sim_);
  if (lockstep_) lockstep_->awaitStatePublisher(publisher_.jointStates());
  while (ros::ok()) turn();
  if (lockstep_ && lockstep_->periods() > 0) {
    // After shutdown rosconsole may be gone: plain stderr.
    std::fprintf(stderr,
                 "sim_node: lockstep: waited %.3f s of wall time for commands in %ld periods (%ld "
                 "timed out)\n",
                 lockstep_->waitedSeconds(), lockstep_->periods(), lockstep_->timeouts());
  }
}

void SimNode::turn() {
  const std::optional<Due> due = clock_.turn(sim_.time(), wallNow());
  if (!due) {  // paused
    publisher_.publishClock(ros::Time(clock_.rosTime(sim_.time())));
    ros::WallDuration(SimClock::kIdle).sleep();
    ros::spinOnce();
    return;
  }
  const ros::Time stamp(clock_.rosTime(sim_.time()));
  if (due->clock) publisher_.publishClock(stamp);
  if (due->await_controller) awaitController(stamp);
  publish(*due, stamp);
  if (due->callbacks) ros::spinOnce();
  // Everything due now is out; the controller answers it with a command.
  if (due->lockstep) lockstep_->awaitCommand(stamp, last_scan_);
  if (!sim_.healthy() && !warned_unhealthy_) {
    ROS_ERROR("sim_node: the simulation produced a non-finite state; it is frozen");
    warned_unhealthy_ = true;
  }
  sim_.step();
  const double delay = clock_.delayAfterStep(sim_.time(), wallNow());
  if (delay > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(delay));
}

// The controller waits for a clock, robot_state_publisher for joint states: both again and
// again, for nodes whose subscriptions were not connected yet the first time.
void SimNode::awaitController(const ros::Time& stamp) {
  lockstep_->awaitController(publisher_.publishers(), [&] {
    publisher_.publishClock(stamp);
    publisher_.publishJoints(sim_, stamp);
  });
}

// What is due but the clock, which goes out before a wait for the controller.
void SimNode::publish(const Due& due, const ros::Time& stamp) {
  if (due.state) publisher_.publishState(sim_, stamp);
  if (due.joints) publisher_.publishJoints(sim_, stamp);
  if (due.scan) {
    publisher_.publishScans(sim_, stamp);
    last_scan_ = stamp;
  }
  if (due.obstacles) publisher_.publishObstacles(sim_, stamp);
  if (due.clearance) publisher_.publishClearance(sim_, stamp);
  publisher_.publishCollisions(sim_, clock_.offset());
}

}  // namespace
}  // namespace rrt_replanner

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  const std::optional<rrt_replanner::NodeSettings> settings = rrt_replanner::readSettings(pnh);
  if (!settings) return 2;
  std::unique_ptr<rrt_replanner::SimNode> node;
  try {
    node = std::make_unique<rrt_replanner::SimNode>(nh, pnh, *settings);
  } catch (const std::exception& error) {
    ROS_FATAL("sim_node: %s", error.what());
    return 2;
  }
  node->run();
  return 0;
}
