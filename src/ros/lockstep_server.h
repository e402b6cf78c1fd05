// sim_node's half of the lockstep handshake. At every period the simulator announces the period
// (lockstep/period: its stamp and the stamp of the latest scan) once everything of that moment is
// published, and steps on only when the command that answers it has come (lockstep/cmd_vel, a
// TwistStamped whose stamp names the period). A controller that thinks for a long time then costs
// no sim time, however fast the simulation runs, and no message of a period can reach the
// controller after the command that answers it: the loop is the same as `experiment episode
// --latency zero`, message for message. Gazebo and PX4 call this lockstep too.
// The first period waits for the controller to say it is ready (a lockstep/cmd_vel with a zero
// stamp, sent once its own subscribers are connected, and sent again until the first period: only
// one that comes once the period is due counts) and for every subscriber of the simulator's topics
// to be connected, so that no message of the run, its commands included, is lost to a connection
// still being set up.
// In a world of several robots each robot has its own controller (its planner_node) and its own
// lockstep/period and lockstep/cmd_vel in its namespace; the simulation starts once every one is
// ready and steps on once every one has answered the period.
#pragma once

#include <geometry_msgs/TwistStamped.h>
#include <ros/ros.h>

#include <functional>
#include <memory>
#include <vector>

#include "rrt_replanner/sim/simulation.h"

namespace rrt_replanner {

class LockstepServer {
 public:
  // One controller per robot, its topics in `robot_handles`' namespaces (Simulation's robot order).
  // `timeout`: wall seconds after which a period steps on with a robot's last command when nothing
  // publishes its lockstep/cmd_vel any more; a connected controller is waited for as long as it
  // takes.
  LockstepServer(std::vector<ros::NodeHandle> robot_handles, Simulation& sim, double timeout);

  // Waits for every controller's "ready", sent from now on (for ever: a lockstep run without its
  // controllers does not start), saying so every few seconds, and calling `idle` every 0.1 s of
  // wall time meanwhile; then up to kConnectTimeout for the subscribers of `publishers` (and of
  // lockstep/period) to be connected.
  void awaitController(std::vector<const ros::Publisher*> publishers,
                       const std::function<void()>& idle);
  static constexpr double kConnectTimeout = 5.0;  // s of wall time
  // Before the first /clock: waits up to kConnectTimeout for each of `joint_states` to have a
  // subscriber. robot_state_publisher sends the robot's fixed transforms (the laser's mount) once,
  // from a timer of ROS time that it starts right after subscribing to joint states: started
  // before any clock, the timer fires at the first one; started after, only once the clock moves,
  // and in lockstep the clock waits for a controller that waits for the laser's mount. roslaunch
  // starts nodes in no set order. Without a subscriber (a set-up that sends the mount otherwise)
  // the clock starts after the timeout.
  void awaitStatePublisher(const std::vector<const ros::Publisher*>& joint_states);
  // Announces the period at `stamp` and waits until every robot's command has come (or its
  // controller has gone for the timeout).
  void awaitCommand(const ros::Time& stamp, const ros::Time& last_scan);

  long periods() const { return periods_; }
  double waitedSeconds() const { return waited_; }  // wall time spent in awaitCommand
  long timeouts() const { return timeouts_; }

 private:
  // One robot's controller.
  struct Channel {
    std::size_t robot;
    ros::Publisher period;
    ros::Subscriber command;
    ros::Time answered;  // the stamp of the last command taken
    bool ready{false};
  };
  void onCommand(Channel& channel, const geometry_msgs::TwistStamped& msg);
  bool allReady() const;
  // Waits until every channel answered `stamp`, or those that have not lost their controller.
  void awaitAnswers(const ros::Time& stamp);

  Simulation& sim_;
  const double timeout_;
  std::vector<std::unique_ptr<Channel>> channels_;  // at stable addresses for their callbacks
  ros::Time awaited_;                               // the period waiting for its commands
  long periods_{0}, timeouts_{0};
  double waited_{0.0};
};

}  // namespace rrt_replanner
