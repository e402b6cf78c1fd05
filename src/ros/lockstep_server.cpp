#include "lockstep_server.h"

#include <ros/callback_queue.h>
#include <rrt_replanner/LockstepPeriod.h>

#include <algorithm>
#include <chrono>

#include "connections.h"

namespace rrt_replanner {

LockstepServer::LockstepServer(std::vector<ros::NodeHandle> robot_handles, Simulation& sim,
                               const double timeout)
    : sim_(sim), timeout_(timeout) {
  for (std::size_t i = 0; i < robot_handles.size(); ++i) {
    channels_.push_back(std::make_unique<Channel>());
    Channel& channel = *channels_.back();
    channel.robot = i;
    channel.period =
        robot_handles[i].advertise<rrt_replanner::LockstepPeriod>("lockstep/period", 10);
    channel.command = robot_handles[i].subscribe<geometry_msgs::TwistStamped>(
        "lockstep/cmd_vel", 10, [this, &channel](const geometry_msgs::TwistStamped::ConstPtr& msg) {
          onCommand(channel, *msg);
        });
  }
}

void LockstepServer::onCommand(Channel& channel, const geometry_msgs::TwistStamped& msg) {
  if (msg.header.stamp.isZero()) {
    channel.ready = true;
    return;
  }
  // An answer to an earlier period came after its timeout: the world has moved on without it.
  if (msg.header.stamp != awaited_) {
    ROS_WARN_THROTTLE(5.0,
                      "sim_node: lockstep: dropped a command on %s for t = %.3f s (waiting "
                      "for %.3f)",
                      channel.command.getTopic().c_str(), msg.header.stamp.toSec(),
                      awaited_.toSec());
    return;
  }
  if (!sim_.command(channel.robot, msg.twist.linear.x, msg.twist.angular.z)) {
    ROS_WARN_THROTTLE(5.0, "sim_node: dropped a non-finite %s", channel.command.getTopic().c_str());
  }
  channel.answered = msg.header.stamp;
}

bool LockstepServer::allReady() const {
  return std::all_of(channels_.begin(), channels_.end(),
                     [](const auto& channel) { return channel->ready; });
}

void LockstepServer::awaitController(std::vector<const ros::Publisher*> publishers,
                                     const std::function<void()>& idle) {
  // Only a "ready" sent from now on counts: one from before (while paused) says nothing of the
  // nodes that subscribed since, a recorder of the controller's commands among them.
  for (const auto& channel : channels_) channel->ready = false;
  ros::WallTime next_idle;
  while (!allReady() && ros::ok()) {
    for (const auto& channel : channels_) {
      if (channel->ready) continue;
      ROS_INFO_THROTTLE(5.0, "sim_node: lockstep: waiting for a controller on %s",
                        channel->command.getTopic().c_str());
      break;
    }
    if (ros::WallTime::now() >= next_idle) {
      idle();
      next_idle = ros::WallTime::now() + ros::WallDuration(0.1);
    }
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
  }
  for (const auto& channel : channels_) publishers.push_back(&channel->period);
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

void LockstepServer::awaitStatePublisher(const std::vector<const ros::Publisher*>& joint_states) {
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(kConnectTimeout);
  for (const ros::Publisher* joints : joint_states) {
    while (joints->getNumSubscribers() == 0 && ros::ok()) {
      if (ros::WallTime::now() > give_up) {
        ROS_INFO("sim_node: lockstep: nothing subscribes to %s after %.0f s: starting the clock",
                 joints->getTopic().c_str(), kConnectTimeout);
        return;
      }
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
    }
  }
}

void LockstepServer::awaitCommand(const ros::Time& stamp, const ros::Time& last_scan) {
  awaited_ = stamp;
  rrt_replanner::LockstepPeriod period;
  period.header.stamp = stamp;
  period.last_scan = last_scan;
  for (const auto& channel : channels_) channel->period.publish(period);
  const auto begin = std::chrono::steady_clock::now();
  awaitAnswers(stamp);
  waited_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  ++periods_;
}

void LockstepServer::awaitAnswers(const ros::Time& stamp) {
  const auto begin = std::chrono::steady_clock::now();
  const auto waited = [&begin] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  };
  std::vector<Channel*> waiting;
  for (const auto& channel : channels_) waiting.push_back(channel.get());
  while (!waiting.empty() && ros::ok()) {
    waiting.erase(std::remove_if(waiting.begin(), waiting.end(),
                                 [&stamp](const Channel* c) { return c->answered == stamp; }),
                  waiting.end());
    if (waiting.empty()) break;
    const Channel& late = *waiting.front();
    if (waited() > timeout_) {
      // A controller still connected is slow (a loaded machine, a long plan): stepping on without
      // its answer would make the run another one. One that has gone is not waited for.
      if (late.command.getNumPublishers() == 0) {
        ROS_WARN_THROTTLE(10.0,
                          "sim_node: lockstep: nothing publishes %s for %.1f s: stepping on at "
                          "t = %.3f s",
                          late.command.getTopic().c_str(), timeout_, stamp.toSec());
        ++timeouts_;
        waiting.erase(waiting.begin());
        continue;
      }
      ROS_WARN_THROTTLE(5.0,
                        "sim_node: lockstep: waiting %.0f s for the answer to t = %.3f s on %s",
                        waited(), stamp.toSec(), late.command.getTopic().c_str());
    }
    // Wakes as soon as a command arrives.
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.001));
  }
}

}  // namespace rrt_replanner
