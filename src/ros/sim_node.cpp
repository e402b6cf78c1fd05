// sim_node: the ODE Husky simulator as a ROS node. A thin translator: parameters into SimParams,
// /cmd_vel into Simulation::command, the core's state into messages (SimPublisher). It drives
// the clock: /use_sim_time nodes follow /clock.
//
// Private parameters (defaults are the core's): world (file, required), physics_rate (1000 Hz),
// real_time_factor (1.0; 0 = as fast as possible), laser_rays (720), laser_fov (4.712 rad),
// laser_range_max (30 m), laser_rate (20 Hz), seed (0), state_rate (50 Hz: odom, tf, ground
// truth), joint_state_rate (10 Hz: the wheels, for robot_state_publisher, which asks the master
// for a parameter on every message: at 50 Hz and 12 times real time that was a quarter of a core),
// obstacle_rate (10 Hz), paused (false), lockstep (false), lockstep_period (0.05 s),
// lockstep_timeout (1.0 s of wall time: a period steps on without its answer only once nothing
// has published lockstep/cmd_vel for that long).
// Commands: cmd_vel (geometry_msgs/Twist), or in lockstep lockstep/cmd_vel
// (geometry_msgs/TwistStamped, the handshake of lockstep_server.h at every lockstep_period).
// ROS time is sim time plus kClockStart: /clock is never 0 (a zero time means "no time yet" to
// ROS), and the first period, at sim time 0, is stamped like every other.
// Services: ~reset (std_srvs/Empty), ~pause (std_srvs/SetBool), ~step (std_srvs/Trigger: one
// laser period while paused).
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <std_srvs/Empty.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>

#include "lockstep_server.h"
#include "node_params.h"
#include "rrt_replanner/sim/clearance_stats.h"
#include "rrt_replanner/sim/simulation.h"
#include "rrt_replanner/world/world_loader.h"
#include "sim_publisher.h"

namespace {

using rrt_replanner::param;
using rrt_replanner::Simulation;

constexpr double kClockStart = 1.0;  // s: ROS time at sim time 0

// Publishing schedule in ROS time: each stream at its own period.
struct Schedule {
  double period;
  double next{kClockStart};
  bool due(const double now) {
    if (now + 1e-9 < next) return false;
    next = std::max(next + period, now);
    return true;
  }
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");

  std::string world_file;
  if (!rrt_replanner::worldParam(pnh, "sim_node", "", world_file)) return 2;
  rrt_replanner::SimParams params;
  params.physics_rate = param(pnh, "physics_rate", params.physics_rate);
  params.laser.rays = param(pnh, "laser_rays", params.laser.rays);
  params.laser.fov = param(pnh, "laser_fov", params.laser.fov);
  params.laser.range_max = param(pnh, "laser_range_max", params.laser.range_max);
  params.laser.rate = param(pnh, "laser_rate", params.laser.rate);
  params.seed = static_cast<unsigned long>(param(pnh, "seed", 0));
  const double real_time_factor = param(pnh, "real_time_factor", 1.0);
  const double state_rate = param(pnh, "state_rate", 50.0);
  const double obstacle_rate = param(pnh, "obstacle_rate", 10.0);
  const double joint_state_rate = param(pnh, "joint_state_rate", 10.0);
  bool paused = param(pnh, "paused", false);
  const bool lockstep = param(pnh, "lockstep", false);
  const double lockstep_period = param(pnh, "lockstep_period", 0.05);
  const double lockstep_timeout = param(pnh, "lockstep_timeout", 1.0);
  if (lockstep && (!(lockstep_period > 0.0) || !(lockstep_timeout > 0.0))) {
    ROS_FATAL("sim_node: lockstep_period and lockstep_timeout must be > 0");
    return 2;
  }
  if (!(real_time_factor >= 0.0) || !(state_rate > 0.0) || !(obstacle_rate > 0.0) ||
      !(joint_state_rate > 0.0)) {
    ROS_FATAL(
        "sim_node: real_time_factor must be >= 0, state_rate, joint_state_rate and obstacle_rate "
        "> 0");
    return 2;
  }

  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(rrt_replanner::loadWorld(world_file), params);
  } catch (const std::exception& error) {
    ROS_FATAL("sim_node: %s", error.what());
    return 2;
  }
  rrt_replanner::SimPublisher publisher(nh, *sim);

  std::unique_ptr<rrt_replanner::LockstepServer> lock;
  ros::Subscriber cmd_vel;
  if (lockstep) {
    lock = std::make_unique<rrt_replanner::LockstepServer>(nh, *sim, lockstep_timeout);
  } else {
    cmd_vel = nh.subscribe<geometry_msgs::Twist>(
        "/cmd_vel", 10, [&sim](const geometry_msgs::Twist::ConstPtr& msg) {
          if (!sim->command(msg->linear.x, msg->angular.z)) {
            ROS_WARN_THROTTLE(5.0, "sim_node: dropped a non-finite /cmd_vel");
          }
        });
  }
  long step_request = 0;
  // ROS time never runs backwards: a reset restarts the simulation at 0, the clock goes on.
  double offset = kClockStart;
  const ros::ServiceServer reset =
      pnh.advertiseService<std_srvs::Empty::Request, std_srvs::Empty::Response>(
          "reset", [&sim, &offset](std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
            offset += sim->time();
            sim->reset();
            return true;
          });
  const ros::ServiceServer pause =
      pnh.advertiseService<std_srvs::SetBool::Request, std_srvs::SetBool::Response>(
          "pause", [&paused](std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
            paused = req.data;
            res.success = true;
            return true;
          });
  const ros::ServiceServer step =
      pnh.advertiseService<std_srvs::Trigger::Request, std_srvs::Trigger::Response>(
          "step", [&](std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
            step_request += std::max(1L, std::lround(params.physics_rate / params.laser.rate));
            res.success = true;
            return true;
          });

  publisher.publishStaticMarkers(*sim);
  if (lock) lock->awaitStatePublisher(publisher.jointStates());
  Schedule clock{0.01}, state{1.0 / state_rate}, joints{1.0 / joint_state_rate},
      scan{1.0 / params.laser.rate}, obstacles{1.0 / obstacle_rate}, callbacks{0.005},
      step_lock{lockstep_period};
  ros::Time last_scan;                                               // zero: none yet
  Schedule clearance{rrt_replanner::ClearanceStatsParams{}.period};  // as an episode samples it
  bool warned_unhealthy = false;
  auto wall_start = std::chrono::steady_clock::now();
  double paced_from = offset + sim->time();  // ROS time, as the target below
  while (ros::ok()) {
    if (paused && step_request == 0) {
      publisher.publishClock(ros::Time(offset + sim->time()));
      ros::WallDuration(0.01).sleep();
      ros::spinOnce();
      wall_start = std::chrono::steady_clock::now();  // pace from where the pause ended
      paced_from = offset + sim->time();
      continue;
    }
    if (step_request > 0) --step_request;
    const double now = offset + sim->time();
    const ros::Time stamp(now);
    if (clock.due(now)) publisher.publishClock(stamp);
    // In lockstep the state goes out at every wait too: the command then answers the pose of
    // this very moment, as in `experiment episode` (with odometry at 50 Hz it was up to 40 ms old).
    const bool lock_due = lockstep && step_lock.due(now);
    if (lock_due && lock->periods() == 0) {
      // The controller waits for a clock, robot_state_publisher for joint states: both again and
      // again, for nodes whose subscriptions were not connected yet the first time.
      lock->awaitController(publisher.publishers(), [&] {
        publisher.publishClock(stamp);
        publisher.publishJoints(*sim, stamp);
      });
    }
    if (state.due(now) || lock_due) publisher.publishState(*sim, stamp);
    if (joints.due(now)) publisher.publishJoints(*sim, stamp);
    if (scan.due(now)) {
      publisher.publishScan(sim->scan(), *sim, stamp);
      last_scan = stamp;
    }
    if (obstacles.due(now)) publisher.publishObstacles(*sim, stamp);
    if (clearance.due(now)) publisher.publishClearance(*sim, stamp);
    publisher.publishCollisions(sim->takeCollisionEvents(), offset);
    if (callbacks.due(now)) ros::spinOnce();
    // Everything due now is out; the controller answers it with a command.
    if (lock_due) lock->awaitCommand(stamp, last_scan);
    if (!sim->healthy() && !warned_unhealthy) {
      ROS_ERROR("sim_node: the simulation produced a non-finite state; it is frozen");
      warned_unhealthy = true;
    }
    sim->step();
    if (real_time_factor > 0.0) {
      // Keep sim time at real_time_factor times the wall time since the start.
      const double target = (offset + sim->time() - paced_from) / real_time_factor;
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      if (target > elapsed)
        std::this_thread::sleep_for(std::chrono::duration<double>(target - elapsed));
    }
  }
  if (lock && lock->periods() > 0) {
    // After shutdown rosconsole may be gone: plain stderr.
    std::fprintf(stderr,
                 "sim_node: lockstep: waited %.3f s of wall time for commands in %ld periods (%ld "
                 "timed out)\n",
                 lock->waitedSeconds(), lock->periods(), lock->timeouts());
  }
  return 0;
}
