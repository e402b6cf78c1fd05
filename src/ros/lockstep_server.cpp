#include "lockstep_server.h"

#include <ros/callback_queue.h>
#include <rrt_replanner/LockstepPeriod.h>

#include <chrono>

#include "connections.h"

namespace rrt_replanner {

LockstepServer::LockstepServer(ros::NodeHandle& nh, Simulation& sim, const double timeout)
    : sim_(sim),
      timeout_(timeout),
      period_(nh.advertise<rrt_replanner::LockstepPeriod>("lockstep/period", 10)),
      command_(nh.subscribe("lockstep/cmd_vel", 10, &LockstepServer::onCommand, this)) {}

void LockstepServer::onCommand(const geometry_msgs::TwistStamped::ConstPtr& msg) {
  if (msg->header.stamp.isZero()) {
    controller_ready_ = true;
    return;
  }
  // An answer to an earlier period came after its timeout: the world has moved on without it.
  if (msg->header.stamp != awaited_) {
    ROS_WARN_THROTTLE(5.0,
                      "sim_node: lockstep: dropped a command for t = %.3f s (waiting for %.3f)",
                      msg->header.stamp.toSec(), awaited_.toSec());
    return;
  }
  if (!sim_.command(msg->twist.linear.x, msg->twist.angular.z)) {
    ROS_WARN_THROTTLE(5.0, "sim_node: dropped a non-finite lockstep/cmd_vel");
  }
  answered_ = msg->header.stamp;
}

void LockstepServer::awaitController(std::vector<const ros::Publisher*> publishers,
                                     const std::function<void()>& idle) {
  // Only a "ready" sent from now on counts: one from before (while paused) says nothing of the
  // nodes that subscribed since, a recorder of the controller's commands among them.
  controller_ready_ = false;
  ros::WallTime next_idle;
  while (!controller_ready_ && ros::ok()) {
    ROS_INFO_THROTTLE(5.0, "sim_node: lockstep: waiting for a controller on %s",
                      command_.getTopic().c_str());
    if (ros::WallTime::now() >= next_idle) {
      idle();
      next_idle = ros::WallTime::now() + ros::WallDuration(0.1);
    }
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
  }
  publishers.push_back(&period_);
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(kConnectTimeout);
  while (!subscribersConnected(publishers) && ros::ok()) {
    if (ros::WallTime::now() > give_up) {
      ROS_WARN("sim_node: lockstep: a subscriber is still not connected after %.0f s: starting",
               kConnectTimeout);
      return;
    }
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
  }
}

void LockstepServer::awaitStatePublisher(const ros::Publisher& joint_states) {
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(kConnectTimeout);
  while (joint_states.getNumSubscribers() == 0 && ros::ok()) {
    if (ros::WallTime::now() > give_up) {
      ROS_INFO("sim_node: lockstep: nothing subscribes to %s after %.0f s: starting the clock",
               joint_states.getTopic().c_str(), kConnectTimeout);
      return;
    }
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
  }
}

void LockstepServer::awaitCommand(const ros::Time& stamp, const ros::Time& last_scan) {
  awaited_ = stamp;
  rrt_replanner::LockstepPeriod period;
  period.header.stamp = stamp;
  period.last_scan = last_scan;
  period_.publish(period);
  const auto begin = std::chrono::steady_clock::now();
  const auto waited = [&begin] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  };
  while (answered_ != stamp && ros::ok()) {
    if (waited() > timeout_) {
      // A controller still connected is slow (a loaded machine, a long plan): stepping on without
      // its answer would make the run another one. One that has gone is not waited for.
      if (command_.getNumPublishers() == 0) {
        ROS_WARN_THROTTLE(10.0,
                          "sim_node: lockstep: nothing publishes %s for %.1f s: stepping on at "
                          "t = %.3f s",
                          command_.getTopic().c_str(), timeout_, stamp.toSec());
        ++timeouts_;
        break;
      }
      ROS_WARN_THROTTLE(5.0, "sim_node: lockstep: waiting %.0f s for the answer to t = %.3f s",
                        waited(), stamp.toSec());
    }
    // Wakes as soon as the command arrives.
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.001));
  }
  waited_ += waited();
  ++periods_;
}

}  // namespace rrt_replanner
