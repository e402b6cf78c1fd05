// Whether every node that the master lists as a subscriber of a topic is connected to this node's
// publisher of it: a message published now reaches them all. roscpp only tells how many links a
// publisher has; the master tells who asked for one.
#pragma once

#include <ros/ros.h>

#include <vector>

namespace rrt_replanner {

// False when the master cannot be asked, or when a listed subscriber of any of `publishers` has
// no link yet.
bool subscribersConnected(const std::vector<const ros::Publisher*>& publishers);

}  // namespace rrt_replanner
